"""A view of about 1M faces renders (pythreejs users report empty renders above
about 60k vertices with some geometry types) and how long its first frame takes.

The mesh is a deterministic height field, 708 x 708 vertices = 999,698 faces,
per-vertex viridis colours, uint32 indices. The time from "run all" to the
first non-blank frame is printed and written to build/browser/timings.txt; it
is not asserted.
"""


import browser_pixels as px
import nbcode
from browser_harness import make_notebook

N = 708  # 2 (N - 1)^2 = 999,698 faces


def _check_large(run, record_timing, what):
    run.assert_clean()
    (v,) = run.views
    img = v.screenshot("large")
    px.assert_coloured_view(img, min_fraction=0.2, what=what)
    first = run.timings["first_frame_from_run"].get(v.index)
    assert first is not None, f"{what}: no frame within the timeout"
    record_timing(f"{what}: time to first frame (run all -> first non-blank frame)", first)
    record_timing(f"{what}: run all -> every view settled", run.timings["stable_from_run"])
    return img


def test_million_faces_pythreejs(run_notebook, tmp_path, record_timing):
    path = make_notebook(tmp_path / "large.ipynb", [nbcode.SETUP, nbcode.LARGE.format(n=N)])
    run = run_notebook(path, frontend="lab", timeout=300, frame_timeout=180)
    assert "501264 vertices, 999698 faces" in run.outputs_text(1)
    _check_large(run, record_timing, "pythreejs 999,698 faces")


def test_million_faces_igltut_plot(run_notebook, tmp_path, record_timing):
    code = nbcode.SETUP + r'''
import igltut
BV, BF, BN, BZ = big_grid(%d)
view = igltut.plot(BV.astype(float), BF.astype("int64"), BZ)
''' % N
    path = make_notebook(tmp_path / "large_igltut.ipynb", [code])
    run = run_notebook(path, frontend="lab", timeout=300, frame_timeout=180)
    assert "999698 faces" in run.outputs_text(0)
    _check_large(run, record_timing, "igltut.plot 999,698 faces")
