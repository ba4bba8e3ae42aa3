"""What a newcomer sees: a clean clone, ``make lab`` (or ``make notebook``), every chapter opened as committed.

No help from the harness: the repository is cloned into a scratch folder (the
committed tree, plus the checkout's uncommitted edits to tracked files, so that
a change is tested before it is committed; nothing untracked, nothing ignored),
and the server is started there by ``make lab``'s own recipe (``make
notebook``'s for Notebook 7), read with ``make -n``, for a user whose Jupyter
directories are empty: nothing is signed but what the recipe signs. The recipe
gets only ``--no-browser`` and ``expose_app_in_browser`` (so the test can find
the notebook panel), and the page keeps the front end's default settings.

* The first screen: the page ``make lab`` opens shows chapter 0, and no
  "get notified about official Jupyter news?" prompt covers it.
* Every ``notebooks/chapter*.ipynb``, opened unsigned and run not at all, in
  JupyterLab and in Notebook 7: every widget output renders from the saved
  state (no "model not found"), every igltut view of the stored outputs has a
  renderer on the page, and each shows shaded pixels after the kernel (started
  by the front end, never asked to run anything) is shut down, centred on its
  target (not on the origin, where pythreejs aims a reopened camera). The pixels are
  read in the page (``NotebookRun.pixel_stats``); a view that fails there is
  judged again on a screenshot.

Before ``make lab`` signed the chapters, they opened untrusted and drew 0 views:
each output showed its text summary. The live runs of the chapters (cells
executed, sliders moved) are in test_browser_chapter*.py.
"""

from __future__ import annotations

import json
import re
import subprocess
import time

import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT, MakeServer, open_notebook

CHAPTERS = sorted((REPO_ROOT / "notebooks").glob("chapter*.ipynb"))
VENV = REPO_ROOT / ".venv"
# what the test adds to the recipe: no desktop browser, and window.jupyterapp in the page
ARGS = "--no-browser --LabApp.expose_app_in_browser=True --JupyterNotebookApp.expose_app_in_browser=True"
TARGET = {"lab": "lab", "notebook": "notebook"}  # the make target of each front end

_JS_SHUTDOWN = """
async (id) => {
  const w = Array.from(window.jupyterapp.shell.widgets('main')).find(x => x.id === id);
  await w.sessionContext.shutdown();
}
"""

# Code cells of the panel whose stored outputs hold a widget view, and how many of them
# the front end holds untrusted (an untrusted cell shows its text/plain instead).
_JS_TRUST = """
(id) => {
  const w = Array.from(window.jupyterapp.shell.widgets('main')).find(x => x.id === id);
  const cells = w.content.widgets.map(c => c.model).filter(m => m.type === 'code' &&
      m.outputs.toJSON().some(o => o.data && o.data['application/vnd.jupyter.widget-view+json']));
  return { views: cells.length, untrusted: cells.filter(m => !m.trusted).length };
}
"""


def expected_views(path) -> int:
    """Renderers the stored outputs show: one per Viewer, rows x cols per Subplot (from the summaries)."""
    n = 0
    nb = json.loads(path.read_text())
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if "application/vnd.jupyter.widget-view+json" not in data:
                continue
            text = "".join(data.get("text/plain", ""))
            if text.startswith("Viewer "):
                n += 1
            elif m := re.match(r"Subplot (\d+)x(\d+)\b", text):
                n += len(re.findall(r"^\s+\[\d+\] Viewer ", text, re.M)) or int(m[1]) * int(m[2])
    return n


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    """A fresh clone of this checkout in a scratch folder, with its uncommitted edits."""
    if not (VENV / "bin" / "jupyter").exists():
        pytest.fail(f"no {VENV}/bin/jupyter: run make check once to create the venv", pytrace=False)
    dest = tmp_path_factory.mktemp("newcomer") / "igltut"
    subprocess.run(["git", "clone", "--quiet", str(REPO_ROOT), str(dest)], check=True)
    diff = subprocess.run(["git", "diff", "HEAD", "--binary"], cwd=REPO_ROOT, check=True,
                          capture_output=True).stdout
    if diff:
        subprocess.run(["git", "apply", "--whitespace=nowarn"], cwd=dest, input=diff, check=True)
    return dest


@pytest.fixture(scope="module")
def newcomer(clone, tmp_path_factory):
    """newcomer("lab" | "notebook") -> the server ``make lab`` / ``make notebook`` started in
    the clone (one per front end, started on first use, stopped after the module)."""
    servers = {}

    def get(frontend):
        if frontend not in servers:
            home = tmp_path_factory.mktemp(f"home-{frontend}")
            t0 = time.monotonic()
            servers[frontend] = MakeServer(TARGET[frontend], clone, VENV, home, ARGS).start()
            print(f"\n[browser] make {TARGET[frontend]} in a clean clone: ready in "
                  f"{time.monotonic() - t0:.1f} s: {servers[frontend].commands}")
        return servers[frontend]

    yield get
    for s in servers.values():
        s.stop()


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
def test_first_screen_is_chapter0_without_news_prompt(frontend, newcomer, browser):
    server = newcomer(frontend)
    # the defaults the front end gets (overrides.json applied to the schema); no user settings
    notification = server.api("GET", "/lab/api/settings/@jupyterlab/apputils-extension:notification")
    defaults = {k: v.get("default") for k, v in notification["schema"]["properties"].items()}
    assert defaults["fetchNews"] == "false" and not notification["settings"], (defaults, notification["raw"])
    context = browser.new_context(viewport={"width": 1600, "height": 1000})
    context.route(re.compile(r"^(?!http://127\.0\.0\.1:%d/).*" % server.port), lambda r: r.abort())
    try:
        page = context.new_page()
        url = server.open_url()
        page.goto(url, wait_until="domcontentloaded")
        page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60_000)
        page.evaluate("async () => { await window.jupyterapp.restored; }")
        # JupyterLab opens the URL's document after restoring its layout
        path = page.wait_for_function("""() => {
            const w = window.jupyterapp.shell.currentWidget;
            return w && w.context && w.context.path;
        }""", timeout=60_000).json_value()
        assert path == "chapter0.ipynb", f"{url} opens {path!r}, not chapter 0"
        # JupyterLab asks about the news as soon as it has restored its layout (its toast
        # module loads on demand): look for the question for a few seconds
        news = page.get_by_text("official Jupyter news")
        for _ in range(20):
            assert not news.count(), f"{frontend}: {news.all_inner_texts()} covers the first screen"
            # a fixed pause on purpose: what is checked is an absence, which no marker signals
            page.wait_for_timeout(250)
    finally:
        context.close()


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
@pytest.mark.parametrize("path", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_chapter_opened_by_a_newcomer_shows_every_view(path, frontend, newcomer, browser, record_timing):
    server = newcomer(frontend)
    want = expected_views(path)
    t0 = time.monotonic()
    run = open_notebook(browser, server, path.name, frontend=frontend,
                        label=f"{path.stem}-{frontend}-newcomer")
    try:
        deadline = time.monotonic() + 90
        while True:
            run.refresh()
            trust = run.page.evaluate(_JS_TRUST, run.panel_id)
            if trust["untrusted"] or run.widget_errors or (len(run.views) >= want and not run.pending_widgets):
                break
            assert time.monotonic() < deadline, (
                f"{len(run.views)} of {want} views from the saved state; "
                f"pending {run.pending_widgets[:3]}")
            time.sleep(0.3)
        assert not trust["untrusted"], (
            f"{path.name} in {frontend}: {len(run.views)} of {want} views drawn; "
            f"{trust['untrusted']} of the {trust['views']} cells with a stored view are untrusted "
            f"and show their text summary instead")
        assert not run.widget_errors, f"{path.name} in {frontend}: {run.widget_errors[:3]}"
        assert len(run.views) == want, f"{len(run.views)} views on the page, {want} in the outputs"
        # The fresh kernel the front end started has never run a cell: stop it, so that
        # nothing below can come from a kernel.
        # (A kernel still starting on a loaded machine can outlast the front end's request:
        # after 10 s the server is asked too.)
        run.page.evaluate(_JS_SHUTDOWN, run.panel_id)
        t_stop, asked = time.monotonic(), False
        while server.api("GET", "/api/kernels"):
            waited = time.monotonic() - t_stop
            assert waited < 60, "the kernel is still running"
            if waited > 10 and not asked:
                server.shutdown_kernels()
                asked = True
            time.sleep(0.2)
        run.wait_frames(timeout=60)
        record_timing(f"{path.stem} opened by a newcomer in {frontend}, every view drawn",
                      time.monotonic() - t0)
        # Every view's pixels read in the page in one call (the same figures as from a
        # screenshot); a view that looks blank or flat there is judged on a real screenshot.
        stats = run.pixel_stats()
        for v in run.views:
            st = stats.get(v.index, {})
            if st.get("visible") and st["foreground"] >= 0.01 and st["colours"] >= 3:
                continue
            img = v.screenshot(f"cell{v.cell}-view{v.index}")
            px.assert_not_blank(img, what=f"{path.name} cell {v.cell} view {v.index} ({frontend})")
            assert px.distinct_colours(img) >= 3, \
                f"{path.name} cell {v.cell} view {v.index} ({frontend}): flat, not shaded"
        # ... and each looks at its target: the camera frames the scene's box about the
        # target, so the drawn pixels are about the middle of the view. (Before
        # render-now re-aimed reopened views, pythreejs left every camera aimed at the
        # origin: drawn boxes 0.2-0.4 of the view off centre, chapter1b's blank.) A frame
        # player's first frame may fill only part of the box framed for all frames.
        animated = {i for i, c in enumerate(json.loads(path.read_text())["cells"])
                    if "animated over" in json.dumps(c.get("outputs", []))}
        for v in run.views:
            st = stats[v.index]
            if v.cell in animated or not st.get("box"):
                continue
            x0, y0, x1, y1 = st["box"]
            off = ((x0 + x1) / 2 / st["width"] - 0.5, (y0 + y1) / 2 / st["height"] - 0.5)
            assert (off[0] ** 2 + off[1] ** 2) ** 0.5 < 0.2, (
                f"{path.name} cell {v.cell} view {v.index} ({frontend}): the picture's middle is "
                f"({off[0]:+.2f}, {off[1]:+.2f}) of the view from its centre: not aimed at its target")
        assert not run.other_console_errors, run.other_console_errors[:3]
    finally:
        run.close()
        server.shutdown_kernels()
