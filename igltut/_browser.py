"""Launching Debian's headless Chromium with WebGL, for screenshots and browser tests.

:func:`render_in_browser` opens a page in it from a worker thread (so that it also
works inside a running asyncio loop, as in a Jupyter kernel): ``Viewer.screenshot``
and the export tests use it.

WebGL without a GPU goes through SwiftShader; the network flags keep Chromium
from calling home on a closed network.
"""

import os
import shutil
from pathlib import Path

CHROMIUM_ARGS = [
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--no-sandbox",
    "--disable-background-networking",
    "--no-first-run",
    "--disable-component-update",
    "--disable-sync",
]


def chromium_path():
    """Path of a Chromium executable, or None. ``IGLTUT_CHROMIUM`` overrides the search."""
    env = os.environ.get("IGLTUT_CHROMIUM")
    if env:
        return env if Path(env).exists() else None
    for candidate in ("/usr/bin/chromium", "/usr/bin/chromium-browser"):
        if Path(candidate).exists():
            return candidate
    return shutil.which("chromium")


def launch(playwright, **kwargs):
    """Launch headless Chromium through a Playwright instance; raise RuntimeError if none is installed."""
    path = chromium_path()
    if path is None:
        raise RuntimeError(
            "No Chromium found: install it (Debian: apt-get install chromium) "
            "or set IGLTUT_CHROMIUM to its path"
        )
    args = CHROMIUM_ARGS + list(kwargs.pop("args", []))
    return playwright.chromium.launch(executable_path=path, headless=True, args=args, **kwargs)


class ScreenshotUnavailable(RuntimeError):
    """Raised by screenshots when playwright or Chromium is missing; says what to install."""


def _require_browser():
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        raise ScreenshotUnavailable(
            "screenshots render the view in headless Chromium through Playwright: "
            "pip install playwright (igltut uses the system Chromium, so `playwright install` "
            "is not needed), and install Chromium (Debian/Ubuntu: apt-get install chromium)") from None
    if chromium_path() is None:
        raise ScreenshotUnavailable(
            "screenshots need Chromium: install it (Debian/Ubuntu: apt-get install chromium) "
            "or set IGLTUT_CHROMIUM to a Chromium executable")


def render_in_browser(page_html, out_png=None, timeout=30.0, action=None):
    """Open ``page_html`` from a temporary file:// URL in headless Chromium, every network request refused.

    Waits for the views to draw (``document.body.dataset.ready``), runs
    ``action(page)`` if given, writes a PNG of the view to ``out_png`` when
    given and returns ``(png_bytes_or_None, refused_urls)``. Runs in a worker
    thread so that it also works inside a running asyncio loop (a Jupyter kernel).
    """
    import tempfile
    import threading
    _require_browser()
    result = {}

    def work():
        from playwright.sync_api import sync_playwright
        refused, errors = [], []
        try:
            with tempfile.TemporaryDirectory(prefix="igltut-") as tmp:
                f = Path(tmp) / "view.html"
                f.write_text(page_html, encoding="utf-8")
                with sync_playwright() as p:
                    browser = launch(p)
                    try:
                        pg = browser.new_page(device_scale_factor=1, viewport={"width": 1280, "height": 800})

                        def route(r):
                            url = r.request.url
                            if url.startswith(("file:", "data:", "blob:", "about:")):
                                r.continue_()
                            else:
                                refused.append(url)
                                r.abort()
                        pg.route("**/*", route)
                        pg.on("pageerror", lambda e: errors.append(str(e)))
                        pg.goto(f.as_uri())
                        pg.wait_for_function("document.body && (document.body.dataset.ready === '1'"
                                             " || document.body.dataset.error !== undefined)",
                                             timeout=timeout * 1000)
                        err = pg.evaluate("document.body.dataset.error || null")
                        if err or errors:
                            raise RuntimeError(f"the view failed to draw: {err or errors[0]}")
                        if action is not None:
                            action(pg)
                        png = pg.locator(".igltut-view").first.screenshot(path=out_png and str(out_png))
                        result["value"] = (png, refused)
                    finally:
                        browser.close()
        except BaseException as e:  # re-raised in the caller's thread
            result["error"] = e

    t = threading.Thread(target=work, name="igltut-screenshot")
    t.start()
    t.join()
    if "error" in result:
        raise result["error"]
    return result["value"]
