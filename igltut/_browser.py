"""Launching Debian's headless Chromium with WebGL, for screenshots and browser tests.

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
