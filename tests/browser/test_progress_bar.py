"""Long work shows a progress bar in Jupyter while it runs, and removes it when it ends (issue 19).

A notebook runs one subdivision level of 2 million faces out: one libigl call,
forked (igltut._child), so the kernel's process only waits and updates the bar.
An init script samples the page every 50 ms and keeps each distinct text shown
beside an ipywidgets progress bar (its description, then the line); the test reads them after the run.
"""

from __future__ import annotations

import re

import pytest

from browser_harness import make_notebook

CELLS = [
    # the suite's kernels start with IGLTUT_PROGRESS=0; a user's have it on
    "import os\nos.environ['IGLTUT_PROGRESS'] = '1'\n"
    "import numpy as np\nimport igltut.operators as op\nfrom igltut import _progress\n"
    "_progress.SHOW_AFTER = 0.3   # show it early: the call is about 2 s here\n"
    "V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)\n"
    "F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])\n"
    "V, F = op.upsample(V, F, 8)   # 524288 faces",
    "U, G = op.loop_subdivision(V, F, 1)\nprint('faces out:', len(G))",
]

WATCH = """
window.__igltutProgress = [];
setInterval(() => {
  const texts = [...document.querySelectorAll('.widget-hprogress')].map(
    (bar) => (bar.parentElement ? bar.parentElement.innerText : '').trim().replace(/\s+/g, ' '));
  const now = texts.join(' | ');
  const log = window.__igltutProgress;
  if (!log.length || log[log.length - 1] !== now) log.push(now);
}, 50);
"""


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
def test_a_long_call_shows_a_progress_bar_and_removes_it(run_notebook, tmp_path, frontend):
    path = make_notebook(tmp_path / f"progress-{frontend}.ipynb", CELLS)
    run = run_notebook(path, frontend=frontend, timeout=240, init_script=WATCH)
    run.assert_clean()
    assert "faces out: 2097152" in run.outputs_text(1)
    shown = [t for t in run.page.evaluate("window.__igltutProgress") if t]
    line = re.compile(r"^loop_subdivision 0/1 levels, \d+\.\d s, running in a child process$")
    assert any(line.search(t) for t in shown), shown
    seconds = sorted({float(m) for t in shown for m in re.findall(r"levels, (\d+\.\d) s", t)})
    assert len(seconds) >= 3, f"the bar's time did not advance: {shown}"   # it updates while it waits
    assert run.page.locator(".widget-hprogress").count() == 0, "the bar is still on the page after the call"
    assert "Error" not in run.outputs_text(1) and "not found" not in run.outputs_text(1)
