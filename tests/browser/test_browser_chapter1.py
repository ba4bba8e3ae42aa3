"""Chapter 1 (notebooks/chapter1.ipynb) in JupyterLab and Notebook 7: it runs
clean and every view draws something coloured.

A first pass: view-by-view expectations (which views are pseudocoloured, which
carry red/green lines, the 1 x 4 strip, the flow slider) are for the lead to
pin to the notebook's cells once it settles; see the igltut tests for the checks.
"""

import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT

CHAPTER1 = REPO_ROOT / "notebooks" / "chapter1.ipynb"


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
def test_chapter1_runs_and_every_view_draws(frontend, run_notebook):
    if not CHAPTER1.exists():
        pytest.skip("notebooks/chapter1.ipynb does not exist yet")
    # subdir keeps ../data reachable (the server root links data/ to the repo's).
    run = run_notebook(CHAPTER1, frontend=frontend, subdir="notebooks", timeout=300,
                       frame_timeout=60)
    run.assert_clean()
    assert run.views, "chapter 1 shows no 3-D view"
    for v in run.views:
        img = v.screenshot(f"cell{v.cell}-view{v.index}")
        px.assert_not_blank(img, what=f"cell {v.cell} view {v.index} ({v.kind})")
    print(f"[browser] chapter 1 in {frontend}: {len(run.views)} views, timings {run.timings}")
