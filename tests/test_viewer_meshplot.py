"""meshplot's public API, call by call: each works in igltut or raises saying what to use instead.

meshplot (0.4) offers ``plot``, ``subplot``, ``jupyter``, ``offline``, ``website``,
``Viewer(settings)`` with ``add_mesh``, ``add_lines``, ``add_edges``,
``add_points``, ``add_text``, ``update_object``, ``remove_object``, ``reset``,
``to_html`` and ``save``, and the shading keys listed in SHADING below.
"""

import warnings
from pathlib import Path

import numpy as np
import pytest

import igltut
from _meshes import icosphere
from igltut.viewer import Viewer, config, html, options as opts, plot, subplot

V, F = icosphere(1)  # 42 vertices, 80 faces

#: meshplot's shading keys (its defaults), settings included
SHADING = {"flat": True, "wireframe": False, "wire_width": 0.03, "wire_color": "black",
           "side": "DoubleSide", "colormap": "viridis", "normalize": [None, None], "bbox": False,
           "roughness": 0.5, "metalness": 0.25, "reflectivity": 1.0, "line_width": 1.0,
           "line_color": "black", "point_color": "red", "point_size": 0.01, "point_shape": "circle",
           "width": 600, "height": 600, "antialias": True, "scale": 1.5, "background": "#ffffff",
           "fov": 30}


@pytest.fixture(autouse=True)
def jupyter_mode():
    yield
    config.mode = "jupyter"


def test_every_meshplot_shading_key_is_accepted_with_its_default():
    assert set(SHADING) - set(opts.OPTIONS) == set()  # text_color belongs to add_text
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # meshplot's defaults warn about nothing
        p = plot(V, F, V[:, 0], shading=dict(SHADING))
    mesh = p.scene.objects[0].style
    assert mesh["side"] == "double" and mesh["wire_width"] == 0.03
    p.add_points(V[:4], shading=dict(SHADING))
    assert p.scene.objects[1].style["point_shape"] == "circle"
    p.close()


@pytest.mark.parametrize("spelling, side", [("DoubleSide", "double"), ("FrontSide", "front"),
                                            ("BackSide", "back"), ("front", "front")])
def test_side_takes_three_js_names(spelling, side):
    p = plot(V, F, side=spelling)
    assert p.scene.objects[0].style["side"] == side
    assert p._view.drawn[0].nodes[0].material.side == {"double": "DoubleSide", "front": "FrontSide",
                                                      "back": "BackSide"}[side]
    meta, _ = html.payload([p.scene])
    assert meta["views"][0]["objects"][0]["style"]["side"] == side
    p.close()


def test_bbox_draws_the_twelve_edges_of_the_box_in_both_backends():
    p = plot(V * [1, 2, 3], F, bbox=True, wire_color="blue")
    nodes = p._view.drawn[0].nodes
    box = nodes[-1]
    corners = box.geometry.attributes["position"].array
    assert type(box).__name__ == "LineSegments" and box.material.color == "#0000ff"
    np.testing.assert_allclose(corners.min(axis=0), (V * [1, 2, 3]).min(axis=0), rtol=1e-6)
    np.testing.assert_allclose(corners.max(axis=0), (V * [1, 2, 3]).max(axis=0), rtol=1e-6)
    edges = box.geometry.index.array.reshape(-1, 2)
    lengths = np.linalg.norm(corners[edges[:, 0]] - corners[edges[:, 1]], axis=1)
    extent = corners.max(axis=0) - corners.min(axis=0)
    assert sorted(np.round(lengths, 5)) == sorted(np.round(np.repeat(extent, 4), 5))  # 4 edges per axis
    p.update_object(0, vertices=V * 2)  # the box follows the vertices
    np.testing.assert_allclose(p._view.drawn[0].attrs["bbox"].array.max(axis=0), (V * 2).max(axis=0), rtol=1e-6)
    meta, _ = html.payload([p.scene])
    o = meta["views"][0]["objects"][0]
    assert len(o["bbox"]["corners"]) == 24 and len(o["bbox"]["edges"]) == 24 and o["style"]["wire_color"] == "#0000ff"
    p.close()


def test_point_shape_circle_uses_a_disc_sprite():
    p = Viewer()
    p.add_points(V, point_shape="circle")
    p.add_points(V + 3)
    mat = p._view.drawn[0].nodes[0].material
    assert mat.alphaTest == 0.5 and mat.map is not None
    disc = mat.map.data
    assert disc.shape == (32, 32, 4) and disc[16, 16, 3] == 255 and disc[0, 0, 3] == 0
    assert p._view.drawn[1].nodes[0].material.map is None  # 'square' (igltut's default)
    objs = html.payload([p.scene])[0]["views"][0]["objects"]
    assert objs[0]["style"]["point_shape"] == "circle" and objs[0]["sprite"]["shape"] == [32, 32, 4]
    assert objs[1]["sprite"] is None
    with pytest.raises(ValueError, match="option 'point_shape' must be one of \\('square', 'circle'\\)"):
        p.add_points(V, point_shape="star")
    p.close()


def test_antialias_and_wire_width_reach_both_backends():
    p = plot(V, F, antialias=False, wireframe=True, wire_width=0.5)
    assert p.renderer._antialias is False
    assert p._view.drawn[0].nodes[1].material.wireframeLinewidth == 0.5
    meta, _ = html.payload([p.scene])
    assert meta["antialias"] is False and meta["views"][0]["objects"][0]["style"]["wire_width"] == 0.5
    assert html.payload([plot(V, F).scene])[0]["antialias"] is True
    p.close()


def test_scale_moves_the_camera_like_meshplot():
    d = {}
    for scale in (1.5, 3.0):
        p = plot(V, F, scale=scale)
        cam = p.scene.view_camera()
        d[scale] = np.linalg.norm(np.subtract(cam.position, cam.target))
        p.close()
    assert d[3.0] == pytest.approx(2 * d[1.5])


def test_texture_data_is_drawn_live_and_saved():
    uv = (V[:, :2] + 1) / 2
    img = np.zeros((3, 5, 3))
    img[0] = [1, 0, 0]        # the top row (imread's row 0) is red
    p = plot(V, F, uv=uv, texture_data=img)
    tex = p.scene.objects[0].texture
    assert tex.shape == (4, 8, 4)  # resampled to powers of two (WebGL 1 repeats only those)
    assert tuple(tex[-1, 0]) == (255, 0, 0, 255) and tuple(tex[0, 0]) == (0, 0, 0, 255)  # top = v near 1
    mat = p._view.drawn[0].nodes[0].material
    assert mat.map.data is tex and mat.map.wrapS == "RepeatWrapping" and mat.color == "#ffffff"
    np.testing.assert_array_equal(p._view.drawn[0].attrs["uv"].array, uv.astype(np.float32))
    meta, blob = html.payload([p.scene])
    o = meta["views"][0]["objects"][0]
    assert (o["texture"]["width"], o["texture"]["height"]) == (8, 4)
    ref = o["texture"]["data"]
    np.testing.assert_array_equal(np.frombuffer(blob, np.uint8, ref["length"], ref["offset"]), tex.reshape(-1))
    assert o["uv"]["shape"] == [len(V), 2]
    p.close()


def test_uv_without_texture_shows_the_checkerboard_in_both_backends():
    p = plot(V, F, uv=V[:, :2])
    tex = p.scene.objects[0].texture
    assert tex.shape == (8, 8, 4) and set(np.unique(tex[..., 0])) == {90, 230}
    assert html.payload([p.scene])[0]["views"][0]["objects"][0]["texture"]["smooth"] is False
    p.close()


@pytest.mark.parametrize("kwargs, message", [
    ({"texture_data": np.zeros((4, 4, 3))}, "texture_data needs uv="),
    ({"uv": V[:, :2], "c": V[:, 0], "texture_data": np.zeros((4, 4, 3))}, "either c= or texture_data="),
    ({"uv": V[:, :2], "texture_data": np.zeros((4, 4, 2))}, r"must have shape \(h, w\), \(h, w, 3\)"),
    ({"uv": V[:, :2], "texture_data": np.full((4, 4), np.nan)}, "non-finite"),
    ({"uv": V[:, :2], "texture_data": np.zeros((4, 4)) + 1j}, "complex"),
    ({"uv": V[:, :2], "texture_data": np.full((2, 2, 3), 300)}, "0..255"),
])
def test_bad_textures_name_the_argument(kwargs, message):
    with pytest.raises((ValueError, TypeError), match=message):
        plot(V, F, **kwargs)


def test_to_html_page_and_fragments():
    p = plot(V, F, V[:, 0])
    page = p.to_html()
    assert page.startswith("<!DOCTYPE html>") and page == html.page([p.scene])
    first = p.to_html(html_frame=False)
    later = plot(V, F).to_html(imports=False, html_frame=False)
    assert first.startswith('<div class="igltut-view"') and "igltutView" in first and "THREE" in first
    assert "THREE" not in later and len(later) < len(first) / 5 and "igltutView.boot()" in later
    with pytest.raises(ValueError, match="html_frame=False too"):
        p.to_html(imports=False)
    grid = subplot(V, F, s=[1, 2, 0])
    assert grid.to_html().startswith("<!DOCTYPE html>")
    p.close()
    grid.close()


def test_plot_filename_writes_the_page(tmp_path):
    p = plot(V, F, filename=str(tmp_path / "mesh"))
    assert (tmp_path / "mesh.html").read_text(encoding="utf-8") == html.page([p.scene])
    assert p.save(tmp_path / "again") == tmp_path / "again.html"
    with pytest.raises(ValueError, match="save\\(\\) needs a file name"):
        p.save()
    p.close()


def test_offline_mode_writes_files_and_shows_nothing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    shown = []
    monkeypatch.setattr(Viewer, "show", lambda self: shown.append(self))
    igltut.offline()
    p = plot(V, F, return_plot=False)
    assert p is None and shown == []
    plot(V, F)
    assert sorted(f.name for f in tmp_path.iterdir()) == ["igltut-plot-1.html", "igltut-plot-2.html"]
    assert "igltut-plot-2.html" in capsys.readouterr().out
    igltut.website()
    v = plot(V, F, return_plot=False)  # website mode returns the view, writes nothing
    assert isinstance(v, Viewer) and shown == [] and len(list(tmp_path.iterdir())) == 2
    g = subplot(V, F, s=[1, 2, 0])
    assert g.summary().startswith("Subplot 1x2") and shown == []
    igltut.jupyter()
    plot(V, F)
    assert len(shown) == 1


def test_tetrahedra_draw_their_four_faces():
    T = np.array([[0, 1, 2, 3]])
    P = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    p = plot(P, T)
    faces = p.scene.objects[0].faces
    assert faces.shape == (4, 3)
    n = np.cross(P[faces[:, 1]] - P[faces[:, 0]], P[faces[:, 2]] - P[faces[:, 0]])
    outward = (P[faces].mean(axis=1) - P.mean(axis=0))
    assert (np.einsum("ij,ij->i", n, outward) > 0).all()  # each face seen from outside
    p.close()


def test_obj_parent_argument_says_what_to_use():
    p = Viewer()
    for call in (lambda: p.add_points(V, obj=object()), lambda: p.add_lines(V, V, obj=object()),
                 lambda: p.add_edges(V, [[0, 1]], obj=object())):
        with pytest.raises(TypeError, match="obj= .* not supported.*bbox"):
            call()


def test_one_point_as_a_vector():
    p = Viewer()
    p.add_points(np.array([1.0, 2.0, 3.0]))
    p.add_points([1.0, 2.0])
    assert p.scene.objects[0].vertices.shape == (1, 3) and p.scene.objects[1].vertices[0, 2] == 0


def test_meshplot_utils():
    from igltut.viewer import gen_checkers, get_colors, utils
    img = gen_checkers(4, 2, width=8, height=6)
    assert img.shape == (8, 6, 3) and img.dtype == np.float32
    np.testing.assert_array_equal(img[0, 0], np.float32([1, 0.874, 0]))
    np.testing.assert_array_equal(img[2, 0], [0, 0, 0])   # next square along x
    np.testing.assert_array_equal(img[0, 3], [0, 0, 0])   # next square along y
    assert utils.gen_checkers is gen_checkers
    x = np.array([0.0, 0.5, 1.0, 2.0])
    import matplotlib
    viridis = matplotlib.colormaps["viridis"]
    np.testing.assert_allclose(get_colors(x), viridis(x / 2)[:, :3])
    np.testing.assert_allclose(get_colors(x, vmin=0, vmax=1), viridis(np.clip(x, 0, 1))[:, :3])
    np.testing.assert_allclose(get_colors(x, normalize=False, vmin=0, vmax=1), viridis(x / 2)[:, :3])
    # the viewer draws the same colours, up to its 255 levels
    p = plot(V, F, V[:, 0], normalize=[-0.5, 0.5])
    spec = p.scene.objects[0].color
    drawn = spec.lut()[spec.codes, :3] / 255
    np.testing.assert_allclose(drawn, get_colors(V[:, 0], vmin=-0.5, vmax=0.5), atol=0.02)
    p.close()
