"""The style contract (igltut/viewer/style.py): values, and both backends reading it."""

import math
import re
import types

import numpy as np
import pytest

from igltut.viewer import colors, html, style
from igltut.viewer.colors import ColorSpec
from igltut.viewer.scene import Camera, Scene

JS = (html.STATIC / "igltut-view.js").read_text()


def _cam(projection="perspective", fov=30.0, height=2.0):
    return Camera(position=(0, 0, 5), target=(0, 0, 0), up=(0, 1, 0), fov=fov, near=0.1, far=100,
                  projection=projection, height=height)


@pytest.mark.parametrize("fov", [20.0, 30.0, 60.0])
def test_perspective_point_spans_its_scene_size(fov):
    # three.js r97 with sizeAttenuation: pixels = size * (H / 2) / depth; a segment of s units at
    # that depth spans s * H / (2 depth tan(fov / 2)) pixels
    s, H, depth = 0.12, 240, 3.7
    size, att = style.point_size_rule(s, _cam(fov=fov), H)
    assert att is True
    drawn = size * (H / 2) / depth
    spanned = s * H / (2 * depth * math.tan(math.radians(fov) / 2))
    assert drawn == pytest.approx(spanned, rel=1e-12)
    if fov == 30.0:  # the factor the live view used to lack
        assert size / s == pytest.approx(3.7320508, rel=1e-6)


def test_orthographic_point_is_fixed_pixels():
    size, att = style.point_size_rule(0.1, _cam("orthographic", height=4.0), 300)
    assert att is False and size == pytest.approx(0.1 * 300 / 4.0)


def _sample(texture, uv):
    """What nearest filtering with clamp-to-edge reads from ``texture`` (h, w, 4) at float uv (k, 2)."""
    h, w = texture.shape[:2]
    i = np.clip(np.floor(uv[:, 0] * w), 0, w - 1).astype(int)
    j = np.clip(np.floor(uv[:, 1] * h), 0, h - 1).astype(int)
    return texture[j, i]


def test_code_uv_reads_level_c_and_nan_from_its_own_row():
    c = np.arange(256, dtype=np.uint8)
    uv = style.code_uv(c)
    assert uv.dtype == np.uint8 and uv.shape == (256, 2)
    assert uv[:, 0].tolist() == c.tolist() and uv[:255, 1].tolist() == [0] * 255 and uv[255, 1] == 255
    table = colors.lut("viridis", "#ff00ff")
    tex = style.code_texture(table)
    assert tex.shape == (2, 256, 4) and tex.dtype == np.uint8
    np.testing.assert_array_equal(_sample(tex, uv.astype(np.float64) / 255), table)


def test_no_finite_corner_values_reach_the_nan_colour():
    # three finite corners: v = 0 everywhere on the face, whatever u does: interpolated,
    # rounded, or extrapolated past the last level (what multisampling does at an edge)
    table = colors.lut("viridis", "#ff00ff")
    tex = style.code_texture(table)
    u = np.concatenate([np.linspace(-0.5, 1.5, 20001), 254 / 255 + np.linspace(-1e-4, 1e-2, 1001)])
    got = _sample(tex, np.stack([u, np.zeros_like(u)], -1))
    nan = table[colors.NAN_CODE]
    assert not (got == nan).all(axis=1).any()
    # every value a sample reads is a colormap level; past the ends, the end levels
    assert {tuple(r) for r in got} <= {tuple(r) for r in table[:colors.LEVELS]}
    np.testing.assert_array_equal(_sample(tex, np.array([[1.5, 0.0]]))[0], table[254])
    np.testing.assert_array_equal(_sample(tex, np.array([[-0.5, 0.0]]))[0], table[0])
    # NaN from v >= 1/2 on: half way along an edge to a NaN corner
    v = np.array([0.0, 0.499, 0.5, 1.0, 1.2])
    got = _sample(tex, np.stack([np.full(5, 0.3), v], -1))
    assert (got == nan).all(axis=1).tolist() == [False, False, True, True, True]


def test_lights_are_ambient_plus_headlight():
    g = int(style.HEMI_GROUND[1:3], 16) / 255
    # I * mix(ground, 1, (1 + cos) / 2) at cos = 0 and cos = 1
    side = style.HEMI_INTENSITY * (g + 1) / 2
    front = style.HEMI_INTENSITY
    assert side == pytest.approx(style.AMBIENT, abs=0.01)
    assert front - side == pytest.approx(style.HEADLIGHT, abs=0.01)


def test_passes_and_opacity():
    def mesh(**st):  # an explicit side: drawn_side reads only the style
        return types.SimpleNamespace(kind="mesh", style=st)
    assert style.mesh_passes(mesh(opacity=1.0, side="double")) == [("double", 1)]
    assert style.mesh_passes(mesh(opacity=0.5, side="double")) == [("back", 0), ("front", 1)]
    assert style.mesh_passes(mesh(opacity=0.5, side="front")) == [("front", 1)]
    assert style.opacity({"opacity": 0.5}) == {"opacity": 0.5, "transparent": True, "depthWrite": False}
    assert style.opacity({"opacity": 1}) == {"opacity": 1.0, "transparent": False, "depthWrite": True}


def test_colorbar_ticks_keep_clear_of_the_ends():
    spec = ColorSpec(kind="scalar", location="vertex", vmin=0.0, vmax=1.0, codes=np.zeros(1, np.uint8))
    ticks = style.colorbar_ticks(spec, 224)
    assert ticks[:2] == [[0.0, "0", True], [1.0, "1", True]]
    inner = [t[0] for t in ticks[2:]]
    assert inner == pytest.approx([0.25, 0.5, 0.75]) and not any(t[2] for t in ticks[2:])
    flat = ColorSpec(kind="scalar", location="vertex", vmin=2.0, vmax=2.0, codes=np.zeros(1, np.uint8))
    assert style.colorbar_ticks(flat, 224) == [[0.5, "2", True]]


def test_page_payload_carries_the_contract():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    s = Scene()
    s.add_mesh(V, np.array([[0, 1, 2]]), c=np.array([0.5]), shading={"opacity": 0.5, "side": "double"})
    s.add_points(V, shading={"point_size": 0.2})
    meta, _ = html.payload(s)
    assert meta["style"] == style.page_contract()
    mesh, pts = meta["views"][0]["objects"]
    assert mesh["draw"]["per_face"] is True and mesh["draw"]["passes"] == [["back", 0], ["front", 1]]
    size, att = style.point_size_rule(0.2, s.view_camera(), s.options["height"])
    assert pts["draw"]["point_size"] == pytest.approx(size) and pts["draw"]["size_attenuation"] is att


def test_page_javascript_has_no_copy_of_the_constants():
    code = re.sub(r"//[^\n]*|/\*.*?\*/", "", JS, flags=re.S)
    for constant in ("1e12", "0.55", "#0c0c0c", "/ 256", "0.5) /", "polygonOffsetFactor: 1",
                     "worldSize"):
        assert constant not in code, constant


def test_live_view_draws_the_passes_in_order():
    import igltut
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    p = igltut.plot(V, np.array([[0, 1, 2]]), c=V[:, 0], opacity=0.5, side="double")
    d = p._view.drawn[0]
    assert [(n.material.side, n.renderOrder) for n in d.nodes] == [("BackSide", 0), ("FrontSide", 1)]
    assert d.surface is d.nodes[1] and p._view._surfaces() == {0: d.nodes[1]}
    assert all(n.material.depthWrite is False and not n.material.polygonOffset for n in d.nodes)  # nothing over it
    q = igltut.plot(V, c="red", point_size=0.2, camera="orthographic")
    m = q._view.drawn[0].nodes[0].material
    cam = q.scene.view_camera()
    assert m.sizeAttenuation is False
    assert m.size == pytest.approx(0.2 * q.scene.options["height"] / cam.height)


def test_both_colorbars_show_the_same_ticks():
    import igltut
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    p = igltut.plot(V, np.array([[0, 1, 2]]), c=np.array([-1.0, 0.3, 4.5]))
    live = re.findall(r"<i style=bottom:([0-9.e+-]+)%>([^<]*)</i>", p._view.colorbar_ticks.value)
    meta, _ = html.payload(p.scene)
    saved = meta["views"][0]["colorbar"]["ticks"]
    saved = sorted(saved)  # the live labels read bottom to top
    assert [label for _, label in live] == [t[1] for t in saved]
    assert [float(f) / 100 for f, _ in live] == pytest.approx([t[0] for t in saved], abs=1e-3)
    assert {t[1] for t in saved if t[2]} == {"-1", "4.5"}


def test_surface_offset_only_when_something_is_drawn_over_the_surface():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    F = np.array([[0, 1, 2]])

    def scene(*adds, **shading):
        s = Scene()
        s.add_mesh(V, F, shading=shading)
        for add in adds:
            add(s)
        return s

    cases = {
        "lone mesh": (scene(), False),
        "two meshes": (scene(lambda s: s.add_mesh(V + 1, F)), False),
        "text": (scene(lambda s: s.add_text(V, ["a", "b", "c"])), False),
        "wireframe": (scene(wireframe=True), True),
        "bbox": (scene(bbox=True), True),
        "edges": (scene(lambda s: s.add_edges(V, np.array([[0, 1]]))), True),
        "lines": (scene(lambda s: s.add_lines(V[:1], V[1:2])), True),
        "points": (scene(lambda s: s.add_points(V)), True),
    }
    for name, (s, expected) in cases.items():
        assert style.surface_offset(s.objects.values()) is expected, name
        # the saved page: every mesh of the view carries the same decision, with the contract's values
        meta, _ = html.payload(s)
        meshes = [o for o in meta["views"][0]["objects"] if o["kind"] == "mesh"]
        assert meshes and all(o["draw"]["polygon_offset"] is expected for o in meshes), name
        assert meta["style"]["polygon_offset"] == list(style.POLYGON_OFFSET)
    assert style.polygon_offset(True) == {"polygonOffset": True, "polygonOffsetFactor": 1.0,
                                          "polygonOffsetUnits": 1.0}
    assert style.polygon_offset(False)["polygonOffset"] is False
    # the page's renderer reads the decision from o.draw, the values from the contract
    assert "polygonOffset: o.draw.polygon_offset," in JS
    assert "polygonOffsetFactor: STYLE.polygon_offset[0], polygonOffsetUnits: STYLE.polygon_offset[1]" in JS


def _surface_offsets(p):
    view = p._view
    return [n.material.polygonOffset for oid, d in sorted(view.drawn.items()) for n in d.passes]


def test_live_view_switches_the_polygon_offset_with_the_overlays():
    import igltut
    from tests.widget_bytes import recorded_messages

    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    F = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2]])
    p = igltut.plot(V, F, c=V[:, 0])
    m = p._view.drawn[0].surface.material
    assert (m.polygonOffset, m.polygonOffsetFactor, m.polygonOffsetUnits) == (False, 1.0, 1.0)
    assert _surface_offsets(p) == [False]
    # with an overlay from the start (a see-through two-sided mesh: both passes)
    q = igltut.plot(V, F, wireframe=True, opacity=0.5, side="double")
    assert _surface_offsets(q) == [True, True]
    assert igltut.plot(V, F, bbox=True)._view.drawn[0].surface.material.polygonOffset is True
    # an overlay added after display: the shown mesh's material switches, one trait message,
    # and a mesh added later starts with it
    with recorded_messages() as log:
        edges = p.add_edges(V, np.array([[0, 1], [1, 2]]))
    switched = [msg for _, msg, _ in log if msg.get("method") == "update"
                and msg.get("state", {}).get("polygonOffset") is True]
    assert len(switched) == 1 and switched[0]["state"] == {"polygonOffset": True}
    assert _surface_offsets(p) == [True]
    p.add_mesh(V + 2, F)
    assert _surface_offsets(p) == [True, True]
    pts = p.add_points(V)
    p.remove_object(edges)
    assert _surface_offsets(p) == [True, True]   # the points are still over the surfaces
    p.remove_object(pts)
    assert _surface_offsets(p) == [False, False]
    p.add_text(V[:1], ["label"])                  # page text: not drawn in depth
    assert _surface_offsets(p) == [False, False]
    # the same decision as the saved page's, view by view
    meta, _ = html.payload(p.scene)
    assert [o["draw"]["polygon_offset"] for o in meta["views"][0]["objects"] if o["kind"] == "mesh"] \
        == [False, False]


# -- sides: side='auto' culls the faces turned away from an opaque, closed, oriented mesh
from _meshes import grid, icosphere, torus  # noqa: E402
from igltut.viewer.mesh import VOLUME_EPS, closed_oriented, signed_volume  # noqa: E402


def _mesh(V, F, **options):
    s = Scene()
    s.add_mesh(V, F, shading=options)
    return s, s.objects[0]


def test_signed_volume_of_a_sphere_and_its_mirror():
    V, F = icosphere(3)  # inscribed in the unit sphere: a bit less than 4 pi / 3
    vol, diagonal = signed_volume(V, F)
    assert 4.0 < vol < 4 * math.pi / 3 and diagonal == pytest.approx(2 * math.sqrt(3), rel=1e-6)
    assert signed_volume(V, F[:, ::-1])[0] == pytest.approx(-vol, rel=1e-12)
    # about the box centre: a far translation does not cancel the volume away
    assert signed_volume(V + 1e9, F)[0] == pytest.approx(vol, rel=1e-6)


@pytest.mark.parametrize("make, closed", [(lambda: icosphere(2), True), (lambda: torus(), True),
                                          (lambda: grid(), False)])
def test_closed_oriented_by_shape(make, closed):
    V, F = make()
    assert closed_oriented(F, len(V)) is closed
    assert closed_oriented(F[:, ::-1], len(V)) is closed  # reversing every face keeps it oriented


def test_closed_oriented_refuses_a_hole_a_flipped_face_a_repeat_and_two_sheets():
    V, F = icosphere(2)
    n = len(V)
    assert not closed_oriented(F[1:], n)                     # a hole
    flipped = F.copy()
    flipped[7] = flipped[7, ::-1]
    assert not closed_oriented(flipped, n)                   # one face against its neighbours
    assert not closed_oriented(np.vstack([F, F[:1], F[:1, ::-1]]), n)  # a face twice, both ways
    assert closed_oriented(np.vstack([F, F + n]), 2 * n)    # two closed spheres are closed
    assert not closed_oriented(np.zeros((0, 3), np.int64), 0)


def test_orientation_sign_scale_and_flat_sheets():
    V, F = icosphere(2)
    assert _mesh(V, F)[1].orientation() == 1
    assert _mesh(V, F[:, ::-1])[1].orientation() == -1
    for scale in (1e-30, 1e30):  # float32 vertices: the volume test is taken relative to the box
        assert _mesh(V * scale, F)[1].orientation() == 1
    # a closed but flat surface (a triangle pair glued back to back) has no inside
    T = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    assert closed_oriented(np.array([[0, 1, 2], [0, 2, 1]]), 3)
    assert _mesh(T, np.array([[0, 1, 2], [0, 2, 1]]))[1].orientation() == 0
    assert VOLUME_EPS < 1e-6


@pytest.mark.parametrize("shape, options, side", [
    ("sphere", {}, "front"), ("inward", {}, "back"), ("open", {}, "double"),
    ("sphere", {"opacity": 0.5}, "double"), ("sphere", {"side": "double"}, "double"),
    ("open", {"side": "front"}, "front"), ("inward", {"side": "DoubleSide"}, "double"),
])
def test_drawn_side(shape, options, side):
    V, F = icosphere(2)
    F = {"sphere": F, "inward": F[:, ::-1], "open": F[1:]}[shape]
    scene, obj = _mesh(V, F, **options)
    assert style.drawn_side(obj) == side
    # the saved page gets the same decision, in its passes
    meta, _ = html.payload(scene)
    passes = meta["views"][0]["objects"][0]["draw"]["passes"]
    assert [p[0] for p in passes] == (["back", "front"] if side == "double" and "opacity" in options
                                      else [side])


def test_orientation_is_cached_for_the_faces_and_redone_when_they_change():
    import igltut
    V, F = icosphere(2)
    p = igltut.plot(V, F)
    assert [n.material.side for n in p._view.drawn[0].passes] == ["FrontSide"]
    d = p._view.drawn[0]
    p.update_object(vertices=V * 2)             # still outward: the buffers are patched, no redraw
    assert p._view.drawn[0] is d and d.passes[0].material.side == "FrontSide"
    p.update_object(vertices=-V)                # a vertex update keeps the side (a slider's frame)
    assert p._view.drawn[0] is d and d.passes[0].material.side == "FrontSide"
    np.testing.assert_array_equal(d.attrs["position"].array, (-V).astype(np.float32))
    p.update_object(vertices=-V, faces=F)       # faces given again, the same: decided again
    assert [n.material.side for n in p._view.drawn[0].passes] == ["BackSide"]
    assert html.payload(p.scene)[0]["views"][0]["objects"][0]["draw"]["passes"] == [["back", 1]]
    p.update_object(vertices=V[:-1], faces=F[np.all(F < len(V) - 1, axis=1)])  # a hole: both sides
    assert [n.material.side for n in p._view.drawn[0].passes] == ["DoubleSide"]
    assert style.drawn_side(p.scene.objects[0]) == "double"


def test_orientation_is_not_recomputed_on_vertex_updates_only_when_faces_change(monkeypatch):
    from igltut.viewer import scene as scene_module
    V, F = icosphere(2)
    s, obj = _mesh(V, F)
    calls = {"closed": 0, "volume": 0}
    real_closed, real_volume = scene_module.closed_oriented, scene_module.signed_volume

    def closed(*a):
        calls["closed"] += 1
        return real_closed(*a)

    def volume(*a):
        calls["volume"] += 1
        return real_volume(*a)

    monkeypatch.setattr(scene_module, "closed_oriented", closed)
    monkeypatch.setattr(scene_module, "signed_volume", volume)
    assert [obj.orientation() for _ in range(3)] == [1, 1, 1] and calls == {"closed": 1, "volume": 1}
    for k in range(5):                     # a slider's frames, one mirrored among them
        s.update_object(0, vertices=V * (1 + 0.1 * k) if k != 3 else -V)
        assert obj.orientation() == 1
    assert calls == {"closed": 1, "volume": 1}
    s.update_object(0, vertices=-V, faces=F)  # new faces (the same ones): decided again, inward now
    assert obj.orientation() == -1 and calls == {"closed": 2, "volume": 2}
    s.update_object(0, colors=V[:, 0])     # a colour update keeps it too
    assert obj.orientation() == -1 and calls == {"closed": 2, "volume": 2}


def test_an_inside_out_mesh_given_new_faces_draws_its_outer_side():
    import igltut
    V, F = icosphere(2)
    p = igltut.plot(V, F[:, ::-1])             # faces turned inward: their back side is the outside
    assert [n.material.side for n in p._view.drawn[0].passes] == ["BackSide"]
    p.update_object(faces=F)                    # the same surface, faces outward now
    assert [n.material.side for n in p._view.drawn[0].passes] == ["FrontSide"]
    W, G = icosphere(1)                         # another mesh, new vertices and faces, inward
    p.update_object(vertices=W, faces=G[:, ::-1])
    assert [n.material.side for n in p._view.drawn[0].passes] == ["BackSide"]
    assert style.drawn_side(p.scene.objects[0]) == "back"
    passes = html.payload(p.scene)[0]["views"][0]["objects"][0]["draw"]["passes"]
    assert passes == [["back", 1]]             # the saved page draws the same side
    p.update_object(vertices=W * 3)             # a vertex update keeps it
    assert [n.material.side for n in p._view.drawn[0].passes] == ["BackSide"]


# -- issue 20: one rule for both backends ------------------------------------------
def test_vertex_normals_of_a_sphere_point_outward():
    from igltut.viewer.mesh import vertex_normals
    V, F = icosphere(3)
    N = vertex_normals(V, F)
    assert N.dtype == np.float32 and N.shape == V.shape
    np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1.0, rtol=1e-6)
    # on a unit sphere the smooth normal is the position, to within the mesh's faceting
    assert np.min(np.sum(N * V / np.linalg.norm(V, axis=1, keepdims=True), axis=1)) > 0.99
    np.testing.assert_allclose(vertex_normals(V, F[:, ::-1]), -N, atol=1e-6)


def test_per_face_colours_keep_smooth_normals_and_given_normals():
    s = Scene()
    V, F = icosphere(2)
    s.add_mesh(V, F, c=np.arange(len(F), dtype=float), flat=False)
    s.add_mesh(V, F, c=np.arange(len(F), dtype=float), n=np.tile([0.0, 0.0, 1.0], (len(V), 1)))
    s.add_mesh(V, F, c=np.arange(len(F), dtype=float))
    smooth, given, flat = (s.objects[k] for k in sorted(s.objects))
    from igltut.viewer.mesh import vertex_normals
    np.testing.assert_allclose(style.shading_normals(smooth), vertex_normals(V, F), atol=1e-6)
    assert np.array_equal(style.shading_normals(given)[:, 2], np.ones(len(V)))
    assert style.shading_normals(flat) is None


@pytest.mark.parametrize("height", [40, 57, 120, 240, 600])
def test_colorbar_layout_is_one_rule(height):
    bar, pad = style.colorbar_layout(height)
    assert bar == max(int(0.7 * height), 40) and pad == (height - bar) // 2
    s = Scene()
    V, F = icosphere(1)
    s.add_mesh(V, F, c=V[:, 0])
    s.options["height"] = height
    meta, _ = html.payload([s])
    cb = meta["views"][0]["colorbar"]
    assert (cb["bar"], cb["pad"], cb["width"]) == (bar, pad, style.COLORBAR_WIDTH)
    assert cb["ticks"] == style.colorbar_ticks(s.colorbar(), bar)
    from igltut.viewer import widget
    assert widget.COLORBAR_WIDTH == html._LAYOUT["colorbar"] == style.COLORBAR_WIDTH
    assert f"height:{bar}px" in widget.colorbar_html(s.colorbar(), height)


def test_texture_filter_is_one_rule():
    assert style.texture_smooth(np.zeros((16, 16, 4))) is False
    assert style.texture_smooth(np.zeros((32, 16, 4))) is False
    assert style.texture_smooth(np.zeros((32, 32, 4))) is True


def test_zoom_range_values():
    # target 1 from the sphere's centre, radius 2: the scene lies within reach 3 of the target
    near, far, closest, farthest = style.zoom_range((0, 0, 13), (0, 0, 1), (0, 0, 0), 2.0)
    assert closest == pytest.approx(3 * style.ZOOM_IN_ROOM) and farthest == pytest.approx(120.0)
    assert near == pytest.approx(closest / style.NEAR_SHARE) and far == pytest.approx(123.0)
    assert far / near < 5e4   # the depth buffer keeps surfaces apart
    # a camera already closer than the room: it cannot zoom in further, near stays positive
    near, far, closest, farthest = style.zoom_range((0, 0, 0.01), (0, 0, 0), (0, 0, 0), 2.0)
    assert closest == pytest.approx(0.01) and near == pytest.approx(0.01 / style.NEAR_SHARE)
    assert farthest == pytest.approx(0.1) and far == pytest.approx(2.1)


@pytest.mark.parametrize("share", [0.0, 0.1, 1.0])
def test_no_zoom_from_outside_the_scene_clips_it(share):
    # every point of the sphere, seen from any direction at any allowed distance outside the
    # scene's reach (3), lies in [near, far]
    near, far, closest, farthest = style.zoom_range((0, 0, 13), (0, 0, 1), (0, 0, 0), 2.0)
    distance = 3 + near + share * (farthest - 3 - near)
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(2000, 3))
    pts = 2.0 * pts / np.linalg.norm(pts, axis=1, keepdims=True)
    for view in rng.normal(size=(20, 3)):
        view /= np.linalg.norm(view)
        eye = np.array([0, 0, 1.0]) + distance * view
        depth = (pts - eye) @ -view
        assert depth.min() >= near and depth.max() <= far


def test_zoomed_into_the_scene_far_never_clips_and_near_cuts_a_thin_slab():
    near, far, closest, farthest = style.zoom_range((0, 0, 13), (0, 0, 1), (0, 0, 0), 2.0)
    assert near == pytest.approx(closest / style.NEAR_SHARE)
    pts = np.random.default_rng(1).normal(size=(4000, 3))
    pts = 2.0 * pts / np.linalg.norm(pts, axis=1, keepdims=True)
    for view in np.random.default_rng(2).normal(size=(20, 3)):
        view /= np.linalg.norm(view)
        for distance in (closest, farthest):
            depth = (pts - (np.array([0, 0, 1.0]) + distance * view)) @ -view
            assert depth.max() <= far
        # as close as the controls allow: of what lies in front of the camera, near cuts little
        depth = (pts - (np.array([0, 0, 1.0]) + closest * view)) @ -view
        ahead = depth[depth > 0]
        assert (ahead < near).mean() < 0.01


def test_both_backends_read_the_zoom_range():
    import igltut
    from igltut.viewer.cameras import zoom_bounds
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    for projection in ("perspective", "orthographic"):
        p = igltut.plot(V, np.array([[0, 1, 2]]), camera=projection)
        p.set_camera(position=(0.5, 0.5, 20.0), target=(0.5, 0.5, 0.0))
        cam = p.scene.view_camera()
        lo, hi = p.scene.bounds()
        near, far, closest, farthest = style.zoom_range(cam.position, cam.target, (lo + hi) / 2,
                                                        np.linalg.norm(hi - lo) / 2)
        assert (cam.near, cam.far, cam.min_distance, cam.max_distance) == pytest.approx((near, far, closest, farthest))
        live = p._view.camera, p._view.controls
        assert (live[0].near, live[0].far) == pytest.approx((near, far))
        assert live[1].minDistance == pytest.approx(closest) and live[1].maxDistance == pytest.approx(farthest)
        assert live[1].minZoom == pytest.approx(20.0 / farthest) and live[1].maxZoom == pytest.approx(20.0 / closest)
        assert zoom_bounds(cam)["maxZoom"] == pytest.approx(20.0 / closest)
        page = html.payload(p.scene)[0]["views"][0]["camera"]
        assert (page["near"], page["far"], page["min_distance"], page["max_distance"]) == pytest.approx(
            (near, far, closest, farthest))
    # the page keeps near and far and clamps the distance instead of rescaling them
    assert "this.near * k" not in JS and "cam.near = this.near; cam.far = this.far;" in JS
