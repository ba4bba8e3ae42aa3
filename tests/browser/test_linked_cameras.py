"""Linked cameras in a subplot grid, in JupyterLab: dragging ANY cell turns ALL cells
(every cell's pixels change, none goes blank, all turn alike), and a plain view that
was turned stays turned after update_object.

The grid's cells share one pythreejs camera and one OrbitControls (see
igltut.viewer.widget.SharedCamera), so the browser moves one three.js camera and
every renderer view redraws on the controls' change events.
"""

import pytest

import browser_pixels as px
from browser_harness import drag, make_notebook

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

SETUP = r'''
import sys; sys.path.insert(0, %r)
import numpy as np, _meshes, igltut
V, F = _meshes.icosphere(3)
V = V * [1.8, 1.0, 0.7]   # an ellipsoid: its silhouette shows how it is turned
'''

GRID = r'''
d = igltut.subplot(V, F, V[:, 0], s=[1, 3, 0], link=True)
for i in (1, 2):
    igltut.subplot(V, F, V[:, i], s=[1, 3, i], data=d)
'''

PLOT = r'''
p = igltut.plot(V + 10, F, V[:, 0])
'''


@pytest.fixture(scope="module")
def run(notebook_runner, tmp_path_factory):
    from browser_harness import REPO_ROOT
    cells = [SETUP % str(REPO_ROOT / "tests"), GRID, PLOT]
    path = make_notebook(tmp_path_factory.mktemp("nb") / "linked.ipynb", cells)
    r = notebook_runner.run(path, frontend="lab", label="linked-cameras")
    yield r
    notebook_runner.close(r)


def _shots(views, tag):
    return [v.screenshot(f"{tag}{i}") for i, v in enumerate(views)]


def test_grid_runs_clean(run):
    run.assert_clean()
    assert len(run.views_in_cell(1)) == 3 and len(run.views_in_cell(2)) == 1
    for i, img in enumerate(_shots(run.views_in_cell(1), "grid-start")):
        px.assert_coloured_view(img, what=f"cell {i} at start")


@pytest.mark.parametrize("dragged", [0, 1, 2])
def test_dragging_any_cell_turns_all(run, dragged):
    cells = run.views_in_cell(1)
    before = _shots(cells, f"d{dragged}-before")
    drag(run.page, cells[dragged].surface, dx=70 if dragged != 1 else -70, dy=25)
    after = [v.wait_changed(b, name=f"d{dragged}-after{i}") for i, (v, b) in enumerate(zip(cells, before))]
    for i in range(3):
        px.assert_changed(before[i], after[i], min_fraction=0.02,
                          what=f"cell {i} after dragging cell {dragged}")
        px.assert_not_blank(after[i], what=f"cell {i} after dragging cell {dragged}")
        px.assert_coloured_view(after[i], what=f"cell {i} after dragging cell {dragged}")
    # the same camera: the same silhouette in every cell (same mesh, different colours)
    for i in range(3):
        iou = px.mask_iou(after[dragged], after[i])
        assert iou > 0.95, f"cell {i} is not turned like cell {dragged} (silhouette IoU {iou:.3f})"
    # the kernel heard of the turn: every cell reports the same camera
    out = run.kernel_execute("print(len({d[i].get_camera() for i in range(3)}))")
    assert out.strip() == "1"


def test_turned_view_stays_turned_after_update(run):
    (v,) = run.views_in_cell(2)
    first = v.screenshot("plot-first")
    drag(run.page, v.surface, dx=0, dy=90)
    turned = v.wait_changed(first, name="plot-turned")
    assert px.mask_iou(first, turned) < 0.95, "the drag did not turn the view"
    run.kernel_execute("p.update_object(0, colors=V[:, 1])\np.update_object(0, vertices=V * 1.02 + 10)")
    updated = v.wait_changed(turned, name="plot-updated")
    px.assert_changed(turned, updated, min_fraction=0.01, what="view after update_object")
    iou = px.mask_iou(turned, updated)
    assert iou > 0.93, f"update_object moved the camera (silhouette IoU {iou:.3f})"


def test_set_camera_from_code_moves_the_linked_grid(run):
    cells = run.views_in_cell(1)
    before = _shots(cells, "setcam-before")
    run.kernel_execute("d[1].set_camera(position=(0, 12, 0.01), target=(0, 0, 0), up=(0, 0, -1))")
    after = [v.wait_changed(b, name=f"setcam-after{i}") for i, (v, b) in enumerate(zip(cells, before))]
    for i in range(3):
        px.assert_changed(before[i], after[i], min_fraction=0.02, what=f"cell {i} after set_camera")
        px.assert_coloured_view(after[i], what=f"cell {i} after set_camera")
