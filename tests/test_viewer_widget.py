"""The pythreejs backend and the meshplot-compatible API, headless (no kernel, no browser).

Bytes are measured as a front end receives them (tests/widget_bytes.py).
"""

import subprocess
import sys
import types
from pathlib import Path

import ipywidgets
import numpy as np
import pytest
import pythreejs as three

import igltut
from _meshes import grid, icosphere
from igltut.viewer import Subplot, Viewer, colors, interact, plot, subplot
from igltut.viewer import viewer as viewer_module
from igltut.viewer.widget import HEAD_DISTANCE

ROOT = Path(__file__).resolve().parents[1]
import widget_bytes as bench  # noqa: E402  (tests/widget_bytes.py, shared with bench/bench_viewer.py)

V, F = icosphere(2)  # 162 vertices, 320 faces


def drawn(viewer, oid=0):
    return viewer._view.drawn[oid]


def test_plot_returns_a_viewer_whose_text_is_the_summary():
    p = plot(V, F, V[:, 0])
    assert isinstance(p, Viewer)
    text = "Viewer 600x600: mesh 0 (162 vertices, 320 faces; per-vertex scalar -1..1, viridis)"
    assert repr(p) == text and p.summary() == text
    bundle = p._repr_mimebundle_()
    assert bundle["text/plain"] == text
    assert bundle["application/vnd.jupyter.widget-view+json"]["model_id"] == p.widget.model_id
    assert plot(V, F, return_plot=False) is None
    assert igltut.plot is plot and igltut.Viewer is Viewer and igltut.interact is ipywidgets.interact
    assert interact is ipywidgets.interact


def test_scalar_mesh_ships_positions_index_and_two_byte_codes_no_normals():
    p = plot(V, F, V[:, 0])
    d = drawn(p)
    attrs = d.geometry.attributes
    assert set(attrs) == {"position", "uv"}  # no normals, no colours
    assert attrs["position"].array.dtype == np.float32 and attrs["position"].array.shape == (162, 3)
    assert d.geometry.index.array.dtype == np.uint16 and d.geometry.index.array.shape == (960,)
    assert d.geometry.index.array.tolist() == F.reshape(-1).tolist()
    uv = attrs["uv"]
    assert uv.array.dtype == np.uint8 and uv.array.shape == (162, 2) and uv.normalized is True
    assert uv.array[:, 0].tolist() == p.scene.get(0).color.codes.tolist()
    assert not uv.array[:, 1].any()  # no NaN
    material = d.nodes[0].material
    assert isinstance(material, three.MeshStandardMaterial) and material.flatShading is True
    tex = material.map
    assert isinstance(tex, three.DataTexture)
    assert tex.data.shape == (2, 256, 4) and np.array_equal(tex.data[0, :255], colors.lut("viridis")[:255])
    assert np.array_equal(tex.data[1], np.tile(colors.lut("viridis")[255], (256, 1)))
    assert (tex.magFilter, tex.minFilter) == ("NearestFilter", "NearestFilter")
    assert material.color == "#ffffff"


def test_per_face_scalars_are_unindexed():
    p = plot(V, F, np.arange(320.0))
    d = drawn(p)
    assert d.geometry.index is None
    assert d.geometry.attributes["position"].array.shape == (960, 3)
    assert np.array_equal(d.geometry.attributes["position"].array[3:6], V[F[1]].astype(np.float32))
    codes = d.geometry.attributes["uv"].array
    assert codes.shape == (960, 2) and codes[:3, 0].tolist() == [0, 0, 0] and codes[-1, 0] == 254


def test_rgb_and_uniform_colours():
    rgb = np.zeros((162, 3))
    rgb[:, 0] = 1
    d = drawn(plot(V, F, rgb))
    col = d.geometry.attributes["color"]
    assert col.array.dtype == np.uint8 and col.array.shape == (162, 3) and col.normalized
    assert d.nodes[0].material.vertexColors == "VertexColors"
    u = drawn(plot(V, F, "red"))
    assert set(u.geometry.attributes) == {"position"} and u.nodes[0].material.color == "#ff0000"
    assert drawn(plot(V, F)).nodes[0].material.color == "#f2c84b"


def test_wrong_colour_length_raises_with_the_accepted_sizes():
    with pytest.raises(ValueError, match=r"expected 162 \(one per vertex\) or 320 \(one per face\)"):
        plot(V, F, np.zeros(7))


def test_wireframe_shares_the_geometry():
    p = plot(V, F, V[:, 0], shading={"wireframe": True, "wire_color": "blue"})
    d = drawn(p)
    assert len(d.nodes) == 2 and d.nodes[1].geometry is d.nodes[0].geometry
    assert d.nodes[1].material.wireframe is True and d.nodes[1].material.color == "#0000ff"


def test_options_opacity_side_smooth_and_no_leak():
    p = plot(V, F, opacity=0.4, side="back", flat=False, wireframe=True)
    m = drawn(p).nodes[0].material
    assert (m.opacity, m.transparent, m.side, m.flatShading) == (0.4, True, "BackSide", False)
    q = plot(V, F)
    m = drawn(q).nodes[0].material
    assert (m.opacity, m.transparent, m.side, m.flatShading, len(drawn(q).nodes)) == \
        (1.0, False, "FrontSide", True, 1)  # side='auto' on the closed sphere: its outer side
    with pytest.raises(ValueError, match="unknown option 'opactiy'; did you mean 'opacity'"):
        plot(V, F, opactiy=0.5)
    with pytest.raises(ValueError, match="did you mean 'wireframe'"):
        plot(V, F, shading={"wirefram": True})


def test_f_none_draws_points_and_two_columns_draw_edges():
    p = plot(V, c=V[:, 2], point_size=0.1)
    node = drawn(p).nodes[0]
    # point_size is in scene units: 0.1 / tan(fov / 2) for three.js's attenuated points (igltut.viewer.style)
    fov = p.scene.view_camera().fov
    assert isinstance(node, three.Points) and node.material.sizeAttenuation is True
    assert node.material.size == pytest.approx(0.1 / np.tan(np.radians(fov) / 2), rel=1e-12)
    assert node.geometry.attributes["color"].array.shape == (162, 3)
    E = np.array([[0, 1], [1, 2], [2, 3]])
    q = plot(V, E)
    assert isinstance(drawn(q).nodes[0], three.LineSegments)
    assert q.summary() == "Viewer 600x600: lines 0 (3 segments, red)"


def test_add_methods_return_ids_and_lines_take_colour_and_width():
    p = Viewer()
    assert p.add_mesh(V, F) == 0
    assert p.add_lines(V, V * 1.2, c=np.arange(162.0), shading={"line_width": 3}) == 1
    assert p.add_edges(V, [[0, 1]], c="blue") == 2
    assert p.add_points(V[:4], c="green") == 3
    lines = drawn(p, 1).nodes[0]
    assert lines.material.linewidth == 3.0
    col = lines.geometry.attributes["color"].array
    assert col.shape == (324, 3) and col[0].tolist() == colors.lut("viridis")[0, :3].tolist()
    assert col[-1].tolist() == colors.lut("viridis")[254, :3].tolist()
    assert drawn(p, 2).nodes[0].material.color == "#0000ff"


def test_colour_update_ships_two_bytes_per_vertex_and_the_colorbar_follows():
    V6, F6 = icosphere(5)  # 10242 vertices
    n = len(V6)
    p = plot(V6, F6, V6[:, 0])
    assert ">-1</i>" in p._view.colorbar_ticks.value
    with bench.recorded_messages() as log:
        p.update_object(colors=V6[:, 1] ** 2 * 5)
    assert sum(entry[2] for entry in log) == 2 * n  # the code and its NaN flag, per vertex
    assert sum(entry[0] for entry in log) <= 1.02 * 2 * n  # with the JSON and the colorbar's ticks
    assert ">4.5</i>" in p._view.colorbar_ticks.value  # new range in the tick labels
    assert p.scene.get(0).color.vmax == pytest.approx(5.0)
    with bench.recorded_messages() as log:  # the same codes again: nothing travels
        p.update_object(colors=V6[:, 1] ** 2 * 5)
    assert log == []
    assert drawn(p).geometry.attributes["uv"].array[:, 0].tolist() == p.scene.get(0).color.codes.tolist()


def test_vertex_update_ships_float32_positions_and_leaves_the_camera():
    V6, F6 = icosphere(5)
    n = len(V6)
    p = plot(V6, F6, V6[:, 0])
    p._view.camera.position = (1.0, 2.0, 9.0)  # as if the user had turned the view
    with bench.recorded_messages() as log:
        p.update_object(vertices=V6 * 1.5)
    assert sum(entry[2] for entry in log) == 12 * n
    assert sum(entry[0] for entry in log) <= 12 * n + 500
    senders = {entry[1].get("state", {}).get("array") is not None for entry in log}
    assert senders == {True}  # only the position buffer, nothing for the camera
    assert p._view.camera.position == (1.0, 2.0, 9.0)
    assert np.allclose(drawn(p).geometry.attributes["position"].array, V6 * 1.5)
    assert drawn(p).geometry.attributes["position"].array.dtype == np.float32


def test_vertex_update_sends_only_when_the_positions_change(monkeypatch):
    from igltut.viewer import _fast_widgets, style as style_module
    V6, F6 = icosphere(5)  # 10242 vertices: more than _fast_widgets._HEAD elements
    n = len(V6)
    assert 3 * n > _fast_widgets._HEAD
    p = plot(V6, F6, V6[:, 0])
    uv = drawn(p).attrs["uv"]
    monkeypatch.setattr(style_module, "code_uv", lambda *a: pytest.fail("colour codes rebuilt"))
    with bench.recorded_messages() as log:   # the same positions, a new array: nothing travels
        p.update_object(vertices=V6.copy())
    assert log == []
    W = V6.copy()
    W[-1] *= 2                                # only the last vertex moves (beyond the compared head)
    with bench.recorded_messages() as log:
        p.update_object(vertices=W)
    assert sum(entry[2] for entry in log) == 12 * n
    np.testing.assert_array_equal(drawn(p).attrs["position"].array[-1], W[-1].astype(np.float32))
    with bench.recorded_messages() as log:   # every vertex moves
        p.update_object(vertices=V6 * 0.5)
    assert sum(entry[2] for entry in log) == 12 * n
    assert drawn(p).attrs["uv"] is uv        # the colour buffer is untouched


def test_first_display_bytes_within_five_percent_of_the_floor():
    V7, F7 = icosphere(6)  # 40962 vertices, 81920 faces
    n, m = len(V7), len(F7)
    p = plot(V7, F7, V7[:, 1])
    total, js, buf, count = bench.shipped_bytes(p.widget)
    # positions, index (uint16: n < 65536), codes with their NaN flags, the code texture
    assert buf == 12 * n + 6 * m + 2 * n + 2048
    assert total <= 1.05 * (12 * n + 6 * m + 2 * n)


def test_smooth_vertex_update_recomputes_normals_in_the_browser():
    p = plot(V, F, flat=False)
    p.widget  # built (plot() builds it when it displays; outside IPython on first use)
    with bench.recorded_messages() as log:
        p.update_object(vertices=V * 2)
    calls = [e[1]["content"] for e in log if e[1].get("method") == "custom"]
    assert all(c["type"] == "exec_three_obj_method" for c in calls)
    assert [c["method_name"] for c in calls] == ["computeVertexNormals"]


def test_faces_update_redraws_with_the_new_index():
    p = plot(V, F, V[:, 0], wireframe=True)
    old = drawn(p).geometry
    G, T = grid(4, 4)
    p.update_object(0, vertices=G, faces=T, colors=G[:, 0])
    d = drawn(p)
    assert d.geometry is not old and d.geometry.index.array.shape == (3 * len(T),)
    assert d.nodes[1].geometry is d.geometry
    assert set(p._view.three_scene.children[1:]) == set(d.nodes)


def test_update_lines_and_points_like_meshes():
    p = Viewer()
    a = p.add_lines(V[:3], V[:3] * 2)
    b = p.add_points(V[:3], c=np.arange(3.0))
    p.update_object(a, vertices=(V[:3] * 3, V[:3] * 4))
    assert np.allclose(drawn(p, a).geometry.attributes["position"].array[1], 4 * V[0])
    p.update_object(a, colors=np.arange(3.0))  # uniform -> per segment: new layout
    assert drawn(p, a).geometry.attributes["color"].array.shape == (6, 3)
    p.update_object(b, colors=[2.0, 1.0, 0.0])
    assert drawn(p, b).geometry.attributes["color"].array[0].tolist() == \
        colors.lut("viridis")[254, :3].tolist()
    with pytest.raises(ValueError, match="vertices has 2 rows but the object has 3"):
        p.update_object(b, vertices=V[:2])


def test_remove_and_reset_update_the_three_scene():
    p = plot(V, F)
    p.add_points(V)
    assert len(p._view.three_scene.children) == 3  # camera (with the head light), mesh, points
    p.remove_object(0)
    assert len(p._view.three_scene.children) == 2 and p.summary().endswith("points 1 (162 points, red)")
    p.reset()
    assert len(p._view.three_scene.children) == 1 and p.summary() == "Viewer 600x600: empty"
    with pytest.raises(ValueError, match=r"no object with id 5; ids in this view: \[\]"):
        p.remove_object(5)


def test_colorbar_only_for_scalar_views():
    assert plot(V, F)._view.colorbar.layout.display == "none"
    p = plot(V, F, np.where(V[:, 0] > 0.5, np.nan, V[:, 0]), colormap="magma")
    html = p._view.colorbar_bar.value
    assert p._view.colorbar.layout.display is None
    assert "linear-gradient" in html and "magma" in html and "NaN" in html
    lut = colors.lut("magma")
    assert f"#{lut[0, 0]:02x}{lut[0, 1]:02x}{lut[0, 2]:02x} 0%" in html
    assert plot(V, F, V[:, 0], colorbar=False)._view.colorbar.layout.display == "none"


def test_camera_frames_the_scene_and_is_settable():
    p = plot(V * 1000 + 5000, F)
    cam = p._view.camera
    assert np.allclose(p._view.controls.target, (5000, 5000, 5000))
    assert cam.near > 1 and cam.far < 1e5 and cam.far > np.linalg.norm(np.subtract(cam.position, 5000))
    p.set_camera(position=(5000, 5000, 20000), target=(5000, 5000, 5000), up=(0, 1, 0))
    assert cam.position == (5000.0, 5000.0, 20000.0) and tuple(p._view.controls.target) == (5000, 5000, 5000)
    assert cam.quaternion == pytest.approx((0, 0, 0, 1))
    p.add_points(V * 10)  # after set_camera the view stays
    assert cam.position == (5000.0, 5000.0, 20000.0)
    q = plot(V, F)
    q.set_camera(position=(0, 10, 0), up=(0, 0, 1))
    # looking down -y with z up: the camera's -z axis must map to -y
    x, y, z, w = q._view.camera.quaternion
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    assert R @ [0, 0, -1] == pytest.approx([0, -1, 0], abs=1e-9)
    assert R @ [0, 1, 0] == pytest.approx([0, 0, 1], abs=1e-9)


def test_plot_onto_an_existing_viewer():
    p = plot(V, F)
    assert plot(V * 2, F, plot=p) is p
    assert list(p.scene.objects) == [0, 1]
    with pytest.raises(TypeError, match="plot= must be a Viewer"):
        plot(V, F, plot="nope")


def test_subplot_grid():
    d = subplot(V, F, V[:, 0], s=[1, 4, 0])
    assert isinstance(d, Subplot) and d.shape == (1, 4)
    for i in range(1, 4):
        assert subplot(V, F, V[:, i % 3] * i, s=[1, 4, i], data=d) is d
    grid_box = d.widget
    assert isinstance(grid_box, ipywidgets.GridBox)
    assert grid_box.layout.grid_template_columns == "repeat(4, max-content)"
    assert list(grid_box.children) == [c.widget for c in d.cells]
    assert d[0].scene.options["width"] == 300
    assert d.summary().splitlines() == [
        "Subplot 1x4:",
        "  [0] Viewer 300x300: mesh 0 (162 vertices, 320 faces; per-vertex scalar -1..1, viridis)",
        "  [1] Viewer 300x300: mesh 0 (162 vertices, 320 faces; per-vertex scalar -1..1, viridis)",
        "  [2] Viewer 300x300: mesh 0 (162 vertices, 320 faces; per-vertex scalar -2..2, viridis)",
        "  [3] Viewer 300x300: mesh 0 (162 vertices, 320 faces; per-vertex scalar -3..3, viridis)",
    ]
    assert repr(d) == d.summary()
    with pytest.raises(ValueError, match=r"subplot index 4 is outside the 1x4 grid \(valid: 0..3\)"):
        subplot(V, F, s=[1, 4, 4], data=d)
    with pytest.raises(ValueError, match=r"does not match the grid's shape \(1, 4\)"):
        subplot(V, F, s=[2, 2, 0], data=d)
    with pytest.raises(ValueError, match="outside the 2x2 grid"):
        subplot(V, F, s=[2, 2, -1])


def test_subplot_empty_cells_and_linked_cameras():
    d = subplot(V, F, s=[2, 2, 3], link=True)
    assert d.summary().splitlines()[:2] == ["Subplot 2x2 (linked cameras):", "  [0] empty"]
    subplot(V * 3, F, s=[2, 2, 0], data=d)
    # linked views start from one camera framing the union of the cells
    assert d[0]._view.camera.position == d[3]._view.camera.position
    assert d[0]._view.camera.position[2] > 3 * 2
    # one camera and one set of controls for every cell (the browser moves one three.js camera)
    a, b = d[0]._view, d[3]._view
    assert a.camera is b.camera and a.controls is b.controls
    assert a.renderer.camera is b.renderer.camera and a.renderer.controls == b.renderer.controls
    # the camera is in no scene; each cell has its own head light on a rig following the camera
    for view in (a, b):
        assert view.camera not in view.three_scene.children and view.rig in view.three_scene.children
        assert view.rig.children == (view.light,) and view.light.position == (0.0, 0.0, HEAD_DISTANCE)
        assert [(link.source, link.target) for link in view.links] == [
            ((view.camera, "position"), (view.rig, "position")),
            ((view.camera, "quaternion"), (view.rig, "quaternion"))]
        assert view.rig.position == view.camera.position
        assert view.rig.quaternion == view.camera.quaternion
    # get_camera / set_camera act on the one camera
    d[3].set_camera(position=(0, 0, 20), target=(0, 0, 0))
    assert d[0].get_camera()[0] == (0.0, 0.0, 20.0) and a.rig.position == (0.0, 0.0, 20.0)
    assert a.rig.quaternion == a.camera.quaternion
    with pytest.raises(ValueError, match="same width:height ratio"):
        subplot(V, F, s=[2, 2, 1], data=d, width=400, height=300)
    d2 = subplot(V, F, s=[1, 2, 0], link=True, width=200, height=150)
    subplot(V, F, s=[1, 2, 1], data=d2, width=400, height=300)  # same ratio: fine
    assert d2[1]._view.renderer.width == 400 and d2[0]._view.camera.aspect == pytest.approx(4 / 3)
    # unlinked cells keep their own camera (with the head light as its child)
    d3 = subplot(V, F, s=[1, 2, 0])
    subplot(V, F, s=[1, 2, 1], data=d3)
    assert d3[0]._view.camera is not d3[1]._view.camera
    assert d3[0]._view.camera.children == (d3[0]._view.light,)


def test_save_and_screenshot_delegate_to_the_html_backend(monkeypatch):
    calls = []
    fake = types.ModuleType("igltut.viewer.html")
    fake.save = lambda path, scenes, grid, link_cameras: calls.append(("save", path, scenes, grid))
    fake.screenshot = lambda path, scenes, grid, link_cameras: calls.append(("png", path, scenes, grid))
    monkeypatch.setitem(sys.modules, "igltut.viewer.html", fake)
    import igltut.viewer as pkg
    monkeypatch.setattr(pkg, "html", fake, raising=False)
    p = plot(V, F)
    p.save("a.html")
    p.screenshot("a.png")
    d = subplot(V, F, s=[1, 2, 1])
    d.save("g.html")
    assert calls[0] == ("save", "a.html", [p.scene], (1, 1))
    assert calls[1] == ("png", "a.png", [p.scene], (1, 1))
    assert calls[2] == ("save", "g.html", [None, d[1].scene], (1, 2))


def test_works_in_a_plain_script_without_a_kernel():
    code = ("import sys; sys.path.insert(0, 'tests'); import numpy as np, igltut, _meshes\n"
            "V, F = _meshes.icosphere(1)\n"
            "p = igltut.plot(V, F, V[:, 0]); p.add_lines(V, V * 2)\n"
            "p.update_object(0, colors=V[:, 1])\n"
            "d = igltut.subplot(V, F, s=[1, 2, 0]); igltut.subplot(V, F, s=[1, 2, 1], data=d)\n"
            "print(p); print(d)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[0] == ("Viewer 600x600: mesh 0 (42 vertices, 80 faces; per-vertex "
                                          "scalar -1..1, viridis); lines 1 (42 segments, red)")
    assert out.stdout.splitlines()[1] == "Subplot 1x2:"


def test_viewer_does_not_import_the_operators():
    code = "import sys, igltut.viewer; print('igltut.operators' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=120)
    assert out.stdout.strip() == "False", out.stderr


def _views_of_every_kind():
    yield plot(V, F, V[:, 0])
    yield plot(V, F, V[:, 0], wireframe=True, title="t", flat=False, colormap="magma")
    yield plot(V, F, np.linspace(0, 1, len(F)))
    yield plot(V, F, np.random.default_rng(0).random((len(V), 3)))
    p = plot(V, F)
    p.add_lines(V[:5], V[5:10], c="red")
    p.add_points(V, c=V[:, 1])
    yield p
    d = subplot(V, F, s=[1, 2, 0], link=True)
    subplot(V, F, V[:, 2], s=[1, 2, 1], data=d)
    yield d


def _reachable(widget):
    from ipywidgets.widgets.widget import _instances
    return [_instances[mid] for mid in bench.reachable_states(widget)]


def _upstream_models(widget):
    """The reachable widgets that stand for a pythreejs or ipywidgets model: all but igltut's
    own anywidgets (RenderNow beside each renderer, labels, frame players)."""
    from igltut.viewer.animation import _Base
    return [w for w in _reachable(widget) if not isinstance(w, _Base)]


def test_widget_states_equal_upstreams_key_for_key():
    # _FastState takes untouched defaults from a per-class cache: the state must be
    # exactly what ipywidgets' own get_state computes, for every widget, on repeated builds
    from ipywidgets import Widget
    for _ in range(2):
        for v in _views_of_every_kind():
            for w in _upstream_models(v.widget):
                assert w.get_state() == Widget.get_state(w), type(w).__name__
                assert w.keys == list(w.traits(sync=True)), type(w).__name__
    # and after a trait changed, a state (and a partial one) still follows it
    p = plot(V, F, V[:, 0])
    mesh = drawn(p).nodes[0]
    mesh.position = (1.0, 2.0, 3.0)
    assert mesh.get_state()["position"] == [1.0, 2.0, 3.0] == Widget.get_state(mesh)["position"]
    assert mesh.get_state("position") == {"position": [1.0, 2.0, 3.0]}


def test_widgets_are_pythreejs_models():
    from igltut.viewer.widget import BufferAttribute
    p = plot(V, F, V[:, 0])
    for w in _upstream_models(p.widget):
        base = next(c for c in type(w).__mro__ if c.__module__.split(".")[0] in ("pythreejs", "ipywidgets"))
        assert isinstance(w, base) and w._model_name == base._model_name.default_value
        assert type(w).__name__ == base.__name__
    assert isinstance(drawn(p).attrs["position"], three.BufferAttribute)
    assert isinstance(drawn(p).attrs["position"], BufferAttribute)


def test_buffer_attribute_does_not_compare_its_array_with_itself(monkeypatch):
    from igltut.viewer.widget import BufferAttribute
    calls = []
    real = np.array_equal
    monkeypatch.setattr(np, "array_equal", lambda a, b, *k, **kw: calls.append(a is b) or real(a, b, *k, **kw))
    a = np.arange(12, dtype=np.float32).reshape(4, 3)
    attr = BufferAttribute(array=a)
    assert True not in calls and attr.array is a
    # an update still compares (and an equal array sends nothing)
    with bench.recorded_messages() as log:
        attr.array = a.copy()
    assert log == []
    with bench.recorded_messages() as log:
        attr.array = a + 1
    assert len(log) == 1 and log[0][2] == 48


def test_one_hemisphere_light_is_ambient_plus_head_light():
    from igltut.viewer import widget as W
    p = plot(V, F, V[:, 0])
    view = p._view
    (light,) = view.camera.children
    assert isinstance(light, three.HemisphereLight) and light.position == (0.0, 0.0, W.HEAD_DISTANCE)
    assert not any(isinstance(c, (three.AmbientLight, three.PointLight)) for c in view.three_scene.children)
    g = int(light.groundColor[1:3], 16) / 255
    # irradiance I * mix(ground, sky, (1 + cos) / 2) = AMBIENT + HEADLIGHT * cos (to a grey level)
    assert light.color == "#ffffff"
    assert light.intensity * (1 + g) / 2 == pytest.approx(W.AMBIENT, abs=2e-3)
    assert light.intensity * (1 - g) / 2 == pytest.approx(W.HEADLIGHT, abs=2e-3)
    assert len(bench.reachable_states(p.widget)) == 20  # 19 and the view's RenderNow


def test_every_view_has_a_render_now_beside_its_renderer():
    from igltut.viewer.render_now import RenderNow
    p = plot(V, F, V[:, 0])
    view = p._view
    (now,) = [w for w in view.body.children if isinstance(w, RenderNow)]
    assert now.renderer is view.renderer and now.layout is view.renderer.layout  # no Layout of its own
    assert "igltut-render-now" in now._esm and "export default { render }" in now._esm
    assert not [line for line in now._esm.splitlines() if line.lstrip().startswith("//")]  # stored per view
    assert now.get_state()["renderer"] == "IPY_MODEL_" + view.renderer.model_id
    g = subplot(V, F, V[:, 0], s=[1, 2, 0])
    subplot(V, F, V[:, 1], s=[1, 2, 1], data=g)
    g.widget  # builds the cells' views
    views = [c._view for c in g.cells]
    assert len(views) == 2 and all(v is not None for v in views)
    for cell in views:  # one per cell, beside the cell's own renderer
        assert [w.renderer for w in cell.body.children if isinstance(w, RenderNow)] == [cell.renderer]
    # closed with its view
    comm = now.comm
    p.close()
    assert now.comm is None and comm is not None


def _grid(rows, cols):
    y, x = np.mgrid[0:rows, 0:cols]
    verts = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)]).astype(float)
    k = (np.arange(rows - 1)[:, None] * cols + np.arange(cols - 1)[None, :]).ravel()
    faces = np.concatenate([np.column_stack([k, k + 1, k + cols]),
                            np.column_stack([k + 1, k + cols + 1, k + cols])])
    return verts, faces


@pytest.mark.parametrize("rows, dtype", [(256, np.uint16), (257, np.uint32)])
def test_index_is_uint16_up_to_65536_vertices_then_uint32(rows, dtype):
    verts, faces = _grid(rows, 256)  # 65536 vertices (largest index 65535), then 65792
    d = drawn(plot(verts, faces))
    index = d.geometry.index.array
    assert index.dtype == dtype
    assert np.array_equal(index.astype(np.int64), faces.reshape(-1))
    p = plot(verts, faces)
    oid = p.add_edges(verts, faces[:, :2])
    seg = drawn(p, oid).geometry.index.array
    assert seg.dtype == dtype and np.array_equal(seg.astype(np.int64), faces[:, :2].reshape(-1))


def test_front_end_version_reports_are_stored_not_echoed():
    # the front end reports a version each time it maps a buffer or texture into three.js; an
    # echo of it made pythreejs map (and upload) every array of a new view a second time
    p = plot(V, F, V[:, 0])
    d = drawn(p)
    lut = d.surface.material.map
    for model in (d.attrs["position"], d.attrs["uv"], lut):
        with bench.recorded_messages() as log:
            model.set_state({"version": 7})
        assert model.version == 7
        assert [msg for _, msg, _ in log if msg.get("method") == "echo_update"] == []
    # other traits are still echoed (ipywidgets' default)
    with bench.recorded_messages() as log:
        d.surface.set_state({"visible": False})
    assert [msg["state"] for _, msg, _ in log if msg.get("method") == "echo_update"] == [{"visible": False}]


def test_per_face_colours_ship_corner_normals_when_smooth_or_given():
    # issue 20: live, computeVertexNormals on the un-indexed copy made flat=False flat, and
    # n= was dropped; the page expands the indexed mesh's normals to the corners
    from igltut.viewer.mesh import vertex_normals
    c = np.arange(len(F), dtype=float)
    d = drawn(plot(V, F, c, flat=False))
    normal = d.geometry.attributes["normal"].array
    assert normal.shape == (3 * len(F), 3)
    np.testing.assert_allclose(normal, vertex_normals(V, F)[F.reshape(-1)], atol=1e-6)
    NZ = np.tile([0.0, 0.0, 1.0], (len(V), 1))
    d = drawn(plot(V, F, c, n=NZ))
    np.testing.assert_array_equal(d.geometry.attributes["normal"].array[:, 2], np.ones(3 * len(F)))
    assert "normal" not in drawn(plot(V, F, c)).geometry.attributes  # flat: the shader's derivatives
