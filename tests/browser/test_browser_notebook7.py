"""The same checks in Notebook 7 (the /notebooks page of the same server)."""

import pytest

import browser_pixels as px
import nbcode
from browser_harness import drag, make_notebook


@pytest.fixture(scope="module")
def nb7(notebook_runner, tmp_path_factory):
    cells = [nbcode.SETUP, nbcode.PSEUDOCOLOUR, nbcode.STRIP, nbcode.SLIDER]
    path = make_notebook(tmp_path_factory.mktemp("nb") / "gallery_nb7.ipynb", cells)
    run = notebook_runner.run(path, frontend="notebook", label="pythreejs-nb7")
    yield run
    notebook_runner.close(run)


def test_notebook7_runs_and_renders(nb7):
    nb7.assert_clean()
    assert len(nb7.views) == 6
    (v,) = nb7.views_in_cell(1)
    img = v.screenshot("pseudocolour")
    px.assert_coloured_view(img, min_fraction=0.2)
    px.assert_colour_present(img, (255, 0, 0), tol=40)
    px.assert_colour_present(img, (0, 255, 0), tol=40)
    strip = nb7.views_in_cell(2)
    px.assert_grid(nb7.boxes(strip), rows=1, cols=4)
    for i, s in enumerate(strip):
        px.assert_coloured_view(s.screenshot(f"strip{i}"), what=f"strip view {i}")


def test_notebook7_drag_and_slider(nb7):
    (v,) = nb7.views_in_cell(3)
    first = v.screenshot("slider-0")
    drag(nb7.page, v.surface, dx=60, dy=0)
    turned = v.wait_changed(first)
    px.assert_changed(first, turned, min_fraction=0.05, what="dragged view")
    assert nb7.move_slider(3, presses=1) == "1"
    stepped = v.wait_changed(turned)
    px.assert_changed(turned, stepped, min_fraction=0.05, what="view after the slider moved")
    assert px.mask_iou(turned, stepped) > 0.97
