"""Chapter 4's views without a browser: the uv checkerboard and its density, the orthographic camera."""

import numpy as np
import pythreejs as three
import pytest

from _meshes import grid
from igltut.viewer import plot, subplot
from igltut.viewer import scene as scene_module
from igltut.viewer.scene import Scene, frame
from test_html_export import decode_views
from igltut.viewer import html

V, F = grid(4, 4, width=2.0, height=1.0)  # uv extent 2 x 1
UV = V[:, :2].copy()


def test_checker_size_default_is_a_sixteenth_of_the_uv_extent():
    s = Scene()
    s.add_mesh(V, F, uv=UV)
    obj = s.get(0)
    assert obj.checker_size() == pytest.approx(2.0 / 16)
    # the 8 x 8 texture repeats every 8 squares: texture coordinate = uv / (8 * size)
    assert np.allclose(obj.texture_coordinates(), UV / (8 * 2.0 / 16), atol=1e-6)
    assert "uv checkerboard, squares of 0.125" in s.summary()


def test_checker_size_option_sets_the_density_and_is_checked():
    s = Scene()
    s.add_mesh(V, F, uv=UV, shading={"checker_size": 0.5})
    assert np.allclose(s.get(0).texture_coordinates(), UV / 4.0, atol=1e-6)
    for bad in (0, -1, "big", True, float("inf")):
        with pytest.raises(ValueError, match="checker_size"):
            Scene().add_mesh(V, F, uv=UV, shading={"checker_size": bad})
    with pytest.raises(ValueError, match="did you mean 'checker_size'"):
        Scene().add_mesh(V, F, uv=UV, shading={"checker_sise": 1})


def test_colours_win_over_the_checkerboard():
    s = Scene()
    s.add_mesh(V, F, c=V[:, 0], uv=UV)
    assert not s.get(0).shows_checker()
    assert "scalar" in s.summary()


def test_widget_ships_the_scaled_uv_and_a_two_grey_repeating_texture():
    p = plot(V, F, uv=UV, shading={"checker_size": 0.25})
    d = p._view.drawn[0]
    assert np.allclose(d.geometry.attributes["uv"].array, UV / 2.0, atol=1e-6)
    tex = d.nodes[0].material.map
    assert (tex.wrapS, tex.wrapT) == ("RepeatWrapping", "RepeatWrapping")
    grey = tex.data[..., 0]
    n = scene_module.CHECKER_SQUARES
    assert grey.shape == (n, n)
    assert set(np.unique(grey)) == {scene_module.CHECKER_LIGHT, scene_module.CHECKER_DARK}
    assert (grey[:, 1:] != grey[:, :-1]).all() and (grey[1:] != grey[:-1]).all()  # alternating
    assert d.nodes[0].material.color == "#ffffff"


def test_orthographic_frame_fits_a_flat_box_seen_from_its_normal():
    lo, hi = np.array([0.0, 0.0, 0.0]), np.array([2.0, 1.0, 0.0])
    wide = frame(lo, hi, projection="orthographic", aspect=1.0)
    assert wide.projection == "orthographic"
    assert wide.height == pytest.approx(2.0 * (1 + 2 * scene_module.ORTHO_MARGIN))  # the width decides
    tall = frame(lo, hi, projection="orthographic", aspect=4.0)
    assert tall.height == pytest.approx(1.0 * (1 + 2 * scene_module.ORTHO_MARGIN))  # the height decides
    assert tall.target == (1.0, 0.5, 0.0) and tall.position[:2] == (1.0, 0.5)


def test_widget_builds_an_orthographic_camera_with_that_frustum():
    p = plot(np.column_stack([UV, np.zeros(len(UV))]), F, c=np.arange(len(F), dtype=float),
             shading={"camera": "orthographic", "width": 400, "height": 200})
    cam = p._view.camera
    assert isinstance(cam, three.OrthographicCamera)
    h = p.scene.view_camera().height / 2
    assert (cam.left, cam.right, cam.top, cam.bottom) == pytest.approx((-2 * h, 2 * h, h, -h))
    assert h == pytest.approx(0.5 * (1 + 2 * scene_module.ORTHO_MARGIN))
    assert p.summary().startswith("Viewer 400x200 orthographic:")
    # set_camera keeps the projection and the frustum
    p.set_camera(position=(1, 0.5, 3), target=(1, 0.5, 0))
    assert isinstance(p._view.camera, three.OrthographicCamera) and p._view.camera.top == pytest.approx(h)


def test_camera_option_is_checked_and_perspective_stays_the_default():
    with pytest.raises(ValueError, match="'camera' must be one of"):
        Scene(camera="fisheye")
    assert isinstance(plot(V, F)._view.camera, three.PerspectiveCamera)


def test_side_by_side_cells_have_their_own_projection():
    sp = subplot(V, F, uv=UV, s=[1, 2, 0])
    subplot(np.column_stack([UV, np.zeros(len(UV))]), F, c=np.ones(len(F)), s=[1, 2, 1], data=sp,
            shading={"camera": "orthographic"})
    sp.widget  # the grid builds its cells' widgets on first use
    cams = [c._built.camera for c in sp.cells]
    assert isinstance(cams[0], three.PerspectiveCamera) and isinstance(cams[1], three.OrthographicCamera)


def test_saved_page_carries_the_checker_and_the_projection():
    s = Scene(camera="orthographic")
    s.add_mesh(V, F, uv=UV, shading={"checker_size": 0.25})
    [(meta, blob)] = decode_views(html.page([s]))
    view = meta["views"][0]
    assert view["camera"]["projection"] == "orthographic"
    assert view["camera"]["height"] == pytest.approx(s.view_camera().height)
    obj = view["objects"][0]
    t = obj["texture"]  # the checkerboard ships as the texture image both backends draw
    assert (t["width"], t["height"], t["smooth"]) == (8, 8, False)
    ref = t["data"]
    img = np.frombuffer(blob, dtype=np.uint8, count=ref["length"], offset=ref["offset"]).reshape(8, 8, 4)
    assert set(np.unique(img[..., :3])) == {230, 90} and img[0, 0, 0] != img[0, 1, 0]
    ref = obj["uv"]
    uv = np.frombuffer(blob, dtype="<f4", count=ref["length"], offset=ref["offset"]).reshape(ref["shape"])
    assert np.allclose(uv, UV / 2.0, atol=1e-6)
