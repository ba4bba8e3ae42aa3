"""Every committed chapter, reopened as stored, shows its views without a kernel in JupyterLab and Notebook 7.

The notebooks carry each view once, as saved widget state (no HTML fallback:
see igltut/viewer/config.py). This test proves that is enough, for every
``notebooks/chapter*.ipynb``: the file is opened as committed (nothing is
run), and every widget output must render from the saved state (no
"model not found"), every igltut view in the stored outputs must have a
renderer on the page, and each renderer must show pixels after the kernel
(started by the front end, never asked to run anything) is shut down. This is the only
Notebook 7 pass of a chapter; the live run of a chapter (cells executed,
sliders moved) is in JupyterLab (test_browser_chapter1.py and its siblings).
"""

from __future__ import annotations

import json
import time

import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT, open_notebook

CHAPTERS = sorted((REPO_ROOT / "notebooks").glob("chapter*.ipynb"))

_JS_SHUTDOWN = """
async (id) => {
  const w = Array.from(window.jupyterapp.shell.widgets('main')).find(x => x.id === id);
  await w.sessionContext.shutdown();
}
"""


def expected_views(path) -> int:
    """Renderers the stored outputs show: one per Viewer, rows x cols per Subplot (from the summaries)."""
    import re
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


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
@pytest.mark.parametrize("path", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_reopened_chapter_shows_every_view_without_kernel(path, frontend, browser, jupyter_server,
                                                          record_timing):
    want = expected_views(path)
    rel = jupyter_server.add_notebook(path, subdir="notebooks")
    t0 = time.monotonic()
    run = open_notebook(browser, jupyter_server, rel, frontend=frontend,
                        label=f"{path.stem}-{frontend}-reopened")
    try:
        deadline = time.monotonic() + 90
        while True:
            run.refresh()
            if run.widget_errors or (len(run.views) >= want and not run.pending_widgets):
                break
            assert time.monotonic() < deadline, (
                f"{len(run.views)} of {want} views from the saved state; "
                f"pending {run.pending_widgets[:3]}")
            time.sleep(0.3)
        assert not run.widget_errors, f"{path.name} in {frontend}: {run.widget_errors[:3]}"
        assert len(run.views) == want, f"{len(run.views)} views on the page, {want} in the outputs"
        # The fresh kernel the front end started has never run a cell: stop it, so that
        # nothing below can come from a kernel.
        run.page.evaluate(_JS_SHUTDOWN, run.panel_id)
        deadline = time.monotonic() + 30
        while jupyter_server.api("GET", "/api/kernels"):
            assert time.monotonic() < deadline, "the kernel is still running"
            time.sleep(0.2)
        run.wait_frames(timeout=60)
        record_timing(f"{path.stem} reopened in {frontend}, every view drawn", time.monotonic() - t0)
        for v in run.views:
            img = v.screenshot(f"cell{v.cell}-view{v.index}")
            px.assert_not_blank(img, what=f"{path.name} cell {v.cell} view {v.index} ({frontend})")
            assert px.distinct_colours(img) >= 3, \
                f"{path.name} cell {v.cell} view {v.index} ({frontend}): flat, not shaded"
        assert not run.other_console_errors, run.other_console_errors[:3]
    finally:
        run.close()
        jupyter_server.shutdown_kernels()
