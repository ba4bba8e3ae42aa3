"""The harness against notebooks that use pythreejs directly, in JupyterLab.

One notebook (the "gallery") runs once for the module; each test looks at one of
its views. These pin down what the chapter tests rely on: screenshots contain
the rendered image, pseudocolour and line overlays are recognised, grids are
measured, dragging and sliders redraw, linked cameras follow.
"""

import numpy as np
import pytest

import browser_pixels as px
import nbcode
from browser_harness import drag, make_notebook

GALLERY = [nbcode.SETUP, nbcode.PSEUDOCOLOUR, nbcode.STRIP, nbcode.SLIDER, nbcode.LINKED]
C_PSEUDO, C_STRIP, C_SLIDER, C_LINKED = 1, 2, 3, 4


@pytest.fixture(scope="module")
def gallery(notebook_runner, tmp_path_factory):
    path = make_notebook(tmp_path_factory.mktemp("nb") / "gallery.ipynb", GALLERY)
    run = notebook_runner.run(path, frontend="lab", label="pythreejs-lab")
    yield run
    notebook_runner.close(run)


def test_notebook_ran_clean(gallery):
    gallery.assert_clean()
    assert "setup (3200, 3) (6162, 3)" in gallery.outputs_text(0)
    # 1 + 4 + 1 + 2 renderers, all live WebGL canvases (pythreejs pools 8 contexts).
    assert len(gallery.views) == 8
    assert [v.kind for v in gallery.views] == ["canvas"] * 8
    assert set(gallery.timings["first_frame"]) == set(range(8)), gallery.timings


def test_pseudocolour_with_lines(gallery):
    (v,) = gallery.views_in_cell(C_PSEUDO)
    img = v.screenshot("pseudocolour")
    assert img.size[0] >= 270 and img.size[1] >= 230  # the canvas, not a thumbnail
    px.assert_not_blank(img, min_fraction=0.2)
    s = px.assert_pseudocolour(img)
    px.assert_colour_present(img, (255, 0, 0), tol=40)
    px.assert_colour_present(img, (0, 255, 0), tol=40)
    print(f"pseudocolour: {s}")


def test_pseudocolour_follows_viridis(gallery):
    # The mesh of the strip's first view has no overlay: all its coloured
    # pixels are shaded viridis.
    v = gallery.views_in_cell(C_STRIP)[0]
    img = v.screenshot("strip0")
    frac = px.assert_colormap(img, "viridis", min_fraction=0.9)
    assert px.colormap_fraction(img, "plasma") < 0.5 * frac  # a different map does not fit
    assert px.colour_pixels(img, (255, 0, 0), tol=40) == 0


def test_strip_is_one_row_of_four(gallery):
    views = gallery.views_in_cell(C_STRIP)
    assert len(views) == 4
    px.assert_grid(gallery.boxes(views), rows=1, cols=4)
    imgs = [v.screenshot(f"strip{i}") for i, v in enumerate(views)]
    for i, img in enumerate(imgs):
        px.assert_not_blank(img, what=f"strip view {i}")
        px.assert_pseudocolour(img, what=f"strip view {i}")
    # Four different fields: no two panels identical.
    for i in range(4):
        for j in range(i + 1, 4):
            assert px.changed_fraction(imgs[i], imgs[j]) > 0.05, (i, j)


def test_drag_turns_the_view(gallery):
    (v,) = gallery.views_in_cell(C_PSEUDO)
    before = v.screenshot("pseudocolour-before-drag")
    drag(gallery.page, v.surface, dx=80, dy=0)
    after = v.wait_changed(before)
    frac = px.assert_changed(before, after, min_fraction=0.05)
    px.assert_pseudocolour(after)
    print(f"drag changed {frac:.1%} of the pixels")


def test_slider_redraws_and_camera_stays(gallery):
    (v,) = gallery.views_in_cell(C_SLIDER)
    page = gallery.page
    first = v.screenshot("slider-0")
    # Turn the view first: the redraw must keep the turned camera.
    drag(page, v.surface, dx=60, dy=0)
    turned = v.wait_changed(first)
    assert px.mask_iou(first, turned) < 0.95  # the silhouette of the ellipsoid moved
    readout = gallery.move_slider(C_SLIDER, presses=2)
    assert readout == "2"
    stepped = v.wait_changed(turned)
    px.assert_changed(turned, stepped, min_fraction=0.05)
    px.assert_pseudocolour(stepped)
    iou = px.mask_iou(turned, stepped)
    assert iou > 0.97, f"the camera moved on a colour update (silhouette IoU {iou:.3f})"


def test_linked_cameras_follow(gallery):
    a, b = gallery.views_in_cell(C_LINKED)
    px.assert_grid(gallery.boxes([a, b]), rows=1, cols=2)
    a0, b0 = a.screenshot("linked-a0"), b.screenshot("linked-b0")
    drag(gallery.page, a.surface, dx=60, dy=0)
    a1 = a.wait_changed(a0)
    b1 = b.wait_changed(b0)
    px.assert_changed(a0, a1, min_fraction=0.05, what="dragged view")
    px.assert_changed(b0, b1, min_fraction=0.05, what="linked view")
    # With raw pythreejs the linked view does not always end up with the same
    # pose: after the first drag the camera model gets the new position but
    # a stale quaternion (pythreejs 2.4.2's OrbitControls sync), so jslink
    # copies a wrong orientation. igltut's linked subplot is held to the strict
    # version of this check (test_browser_igltut.py); here it is only reported.
    print(f"linked views: silhouette IoU {px.mask_iou(a1, b1):.3f} (1.0 = same pose)")


def test_pixel_helpers_on_synthetic_images():
    white = np.full((50, 60, 3), 255, np.uint8)
    with pytest.raises(AssertionError, match="blank"):
        px.assert_not_blank(white)
    shaded_blue = white.copy()
    shaded_blue[10:40, 10:50] = (np.linspace(0.3, 1, 40)[None, :, None] * [40, 90, 230]).astype(np.uint8)
    px.assert_not_blank(shaded_blue)
    with pytest.raises(AssertionError, match="not pseudocoloured"):
        px.assert_pseudocolour(shaded_blue)
    from matplotlib import colormaps
    ramp = white.copy()
    ramp[10:40, 10:50] = (colormaps["viridis"](np.linspace(0, 1, 40))[None, :, :3] * 255).astype(np.uint8)
    px.assert_pseudocolour(ramp)
    assert px.colormap_fraction(ramp, "viridis") > 0.95
    boxes = [{"x": 10 + 110 * i, "y": 5, "width": 100, "height": 80} for i in range(4)]
    px.assert_grid(boxes, 1, 4)
    with pytest.raises(AssertionError):
        px.assert_grid(boxes, 2, 2)
    two_by_two = [{"x": 10 + 110 * (i % 2), "y": 5 + 90 * (i // 2), "width": 100, "height": 80}
                  for i in range(4)]
    px.assert_grid(two_by_two, 2, 2)
