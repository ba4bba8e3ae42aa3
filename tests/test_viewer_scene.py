"""The scene model: objects, dtypes, updates, camera framing, summary (no widgets)."""

import numpy as np
import pytest

from _meshes import grid, icosphere
from igltut.viewer.scene import Scene, box, frame

V, F = icosphere(1)  # 42 vertices, 80 faces


def test_add_mesh_stores_float32_uint32_and_returns_ids():
    s = Scene()
    assert s.add_mesh(V, F, c=V[:, 0]) == 0
    assert s.add_mesh(V.astype(np.float32), F.astype(np.int32)) == 1
    mesh = s.get(0)
    assert mesh.vertices.dtype == np.float32 and mesh.vertices.shape == (42, 3)
    assert mesh.faces.dtype == np.uint32 and mesh.faces.shape == (80, 3)
    assert mesh.color.location == "vertex"


def test_two_dimensional_vertices_get_z_zero():
    G, T = grid(2, 2)
    s = Scene()
    s.add_mesh(G[:, :2], T)
    assert s.get(0).vertices[:, 2].tolist() == [0.0] * 9


def test_bad_input_names_the_argument():
    s = Scene()
    with pytest.raises(ValueError, match=r"f has index 42 outside 0..41"):
        s.add_mesh(V, np.array([[0, 1, 42]]))
    with pytest.raises(ValueError, match=r"v has non-finite coordinates"):
        s.add_mesh(np.array([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]]), [[0, 1, 2]])
    with pytest.raises(ValueError, match=r"v must have shape \(n, 2\) or \(n, 3\), got \(3, 4\)"):
        s.add_mesh(np.zeros((3, 4)), [[0, 1, 2]])


def test_lines_edges_points():
    s = Scene()
    a = s.add_lines(V[:5], V[:5] * 2, c="blue")
    lines = s.get(a)
    assert lines.vertices.shape == (10, 3) and lines.segments.tolist()[:2] == [[0, 1], [2, 3]]
    assert np.allclose(lines.vertices[1], 2 * V[0])
    b = s.add_edges(V, [[0, 1], [1, 2]], c=[0.0, 1.0])
    assert s.get(b).color.location == "segment" and s.get(b).segments.dtype == np.uint32
    c = s.add_points(V[:7], c=np.arange(7.0))
    assert s.get(c).color.location == "point" and s.get(c).color.codes[-1] == 254
    with pytest.raises(ValueError, match="beginning and ending must have the same shape"):
        s.add_lines(V[:5], V[:4])


def test_summary_is_deterministic_text():
    s = Scene()
    s.add_mesh(V, F, c=V[:, 2] * 0.2)
    s.add_lines(V, V * 1.1, line_color="red")
    s.add_points(V[:3], c=[[1, 0, 0]] * 3)
    assert s.summary() == ("Viewer 600x600: mesh 0 (42 vertices, 80 faces; per-vertex scalar -0.2..0.2, "
                           "viridis); lines 1 (42 segments, red); points 2 (3 points, per-point rgb)")
    assert Scene(width=300, height=200, title="T").summary() == "Viewer 300x200 'T': empty"


def test_options_per_object_do_not_leak():
    s = Scene()
    s.add_mesh(V, F, shading={"wireframe": True, "colormap": "magma"})
    s.add_mesh(V, F)
    assert s.get(0).style["wireframe"] is True and s.get(0).style["colormap"] == "magma"
    assert s.get(1).style["wireframe"] is False and s.get(1).style["colormap"] == "viridis"
    with pytest.raises(ValueError, match="did you mean 'wireframe'"):
        s.add_mesh(V, F, wirefame=True)


def test_update_vertices_colors_faces():
    s = Scene()
    oid = s.add_mesh(V, F, c=V[:, 0])
    assert s.update_object(oid, vertices=V * 2) == {"vertices"}
    assert np.allclose(s.get(oid).vertices, V * 2)
    assert s.update_object(oid, colors=V[:, 0] * 10) == {"colors"}
    assert (s.get(oid).color.vmin, s.get(oid).color.vmax) == pytest.approx((-10.0, 10.0))
    G, T = grid(3, 3)
    assert s.update_object(oid, vertices=G, faces=T, colors=G[:, 0]) == {"vertices", "faces", "colors"}
    assert s.get(oid).faces.shape == (18, 3)


def test_update_validates_shapes():
    s = Scene()
    oid = s.add_mesh(V, F, c=V[:, 0])
    with pytest.raises(ValueError, match="vertices has 10 rows but the object has 42"):
        s.update_object(oid, vertices=V[:10])
    with pytest.raises(ValueError, match="c has 5 entries"):
        s.update_object(oid, colors=np.zeros(5))
    G, T = grid(3, 3)
    with pytest.raises(ValueError, match="no longer fit; pass colors="):
        s.update_object(oid, vertices=G, faces=T)
    with pytest.raises(ValueError, match=r"no object with id 7; ids in this view: \[0\]"):
        s.update_object(7, vertices=V)


def test_update_lines_and_points():
    s = Scene()
    a = s.add_lines(V[:4], V[:4] * 2, c=np.arange(4.0))
    s.update_object(a, vertices=(V[:4] * 3, V[:4] * 4), colors=np.arange(4.0) * 2)
    assert np.allclose(s.get(a).vertices[1], 4 * V[0]) and s.get(a).color.vmax == 6.0
    p = s.add_points(V[:4])
    s.update_object(p, vertices=V[:4] + 1)
    assert np.allclose(s.get(p).vertices, V[:4] + 1)
    with pytest.raises(ValueError, match="faces= does not apply to points"):
        s.update_object(p, faces=[[0, 1, 2]])


def test_remove_and_reset():
    s = Scene()
    s.add_mesh(V, F)
    s.add_points(V)
    s.remove_object(0)
    assert list(s.objects) == [1]
    with pytest.raises(ValueError, match=r"no object with id 0"):
        s.remove_object(0)
    s.reset()
    assert s.objects == {} and s.add_points(V) == 0


def test_bounds_and_box_cache():
    s = Scene()
    assert [a.tolist() for a in s.bounds()] == [[0, 0, 0], [1, 1, 1]]
    s.add_points([[0, 0, 0], [1, 2, 3]])
    s.add_points([[-1, 5, 0]])
    lo, hi = s.bounds()
    assert lo.tolist() == [-1, 0, 0] and hi.tolist() == [1, 5, 3]
    a = np.array([[1.0, 2, 3], [4, 5, 6]], dtype=np.float32)
    assert box(a)[1].tolist() == [4, 5, 6]
    b = a * 2  # a new array: never confused with a cached one
    assert box(b)[1].tolist() == [8, 10, 12]


def test_frame_fits_the_box_and_sets_near_far_from_size():
    for scale in (1e-4, 1.0, 1e4):
        cam = frame(np.full(3, -scale), np.full(3, scale))
        radius = np.sqrt(3) * scale
        d = np.linalg.norm(np.subtract(cam.position, cam.target))
        assert cam.target == pytest.approx((0, 0, 0), abs=1e-12 * scale)
        assert d * np.sin(np.radians(15)) == pytest.approx(1.05 * radius)
        assert cam.near < d - radius and cam.far > d + radius and cam.near > 0
        assert cam.far / cam.near < 5e4   # the depth buffer keeps surfaces apart (style.NEAR_SHARE)


def test_scene_camera_frames_objects_and_set_camera():
    s = Scene(fov=40)
    s.add_points([[10, 10, 10], [12, 12, 12]])
    cam = s.frame_camera()
    assert cam.target == pytest.approx((11, 11, 11)) and cam.fov == 40
    cam = s.set_camera(position=(11, 11, 30), up=(0, 2, 0))
    assert cam.position == (11, 11, 30) and cam.target == pytest.approx((11, 11, 11))
    assert cam.up == pytest.approx((0, 1, 0))
    assert 0 < cam.near < 19 - np.sqrt(3) and cam.far > 19 + np.sqrt(3)
    assert s.view_camera() is cam
    with pytest.raises(ValueError, match="position and target must differ"):
        s.set_camera(position=(11, 11, 11))
    with pytest.raises(ValueError, match="up must be non-zero and not parallel"):
        s.set_camera(position=(11, 11, 30), up=(0, 0, 1), target=(11, 11, 0))
    with pytest.raises(ValueError, match="position must be 3 finite numbers"):
        s.set_camera(position=(1, 2))


def test_point_size_default_is_one_percent_of_the_diagonal():
    s = Scene()
    oid = s.add_points([[0, 0, 0], [3, 4, 0]])
    assert s.point_size(s.get(oid)) == pytest.approx(0.05)
    big = s.add_points([[0, 0, 0]], point_size=0.5)
    assert s.point_size(s.get(big)) == 0.5


def test_colorbar_follows_the_last_scalar_object():
    s = Scene()
    assert s.colorbar() is None
    s.add_mesh(V, F, c=V[:, 0])
    s.add_mesh(V, F, c="red")
    assert s.colorbar() is s.get(0).color
    s.add_points(V, c=V[:, 1] * 3)
    assert s.colorbar().vmax == pytest.approx(3.0)
    assert Scene(colorbar=False).colorbar() is None


def test_add_animation_shares_one_range():
    s = Scene()
    oid = s.add_mesh(V, F, c=V[:, 0])
    anim = s.add_animation(colors=[V[:, 0], 3 * V[:, 0]], vertices=[V, 2 * V], oid=oid)
    assert anim.frames == 2
    assert [(c.vmin, c.vmax) for c in anim.colors] == [pytest.approx((-3, 3))] * 2
    assert anim.colors[0].codes.max() < 200 and anim.colors[1].codes.max() == 254
    assert s.summary().endswith("animated over 2 frames")
    with pytest.raises(ValueError, match="vertices has 2 frames but colors has 1"):
        s.add_animation(vertices=[V, V], colors=[V[:, 0]], oid=oid)
