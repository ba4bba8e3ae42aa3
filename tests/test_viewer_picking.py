"""Picking and the hover readout, headless: the browser's pick messages are delivered to the
Pickers as the comm would (widget.front_end_pick); tests/browser/test_browser_picking.py clicks."""

import numpy as np
import pytest

from _meshes import grid, icosphere
from igltut.viewer import Viewer, plot, subplot
from igltut.viewer.widget import front_end_pick

V, F = icosphere(2)  # 162 vertices, 320 faces


def on(p, w, f=17):
    """A point inside face f with barycentric weights w, and the corner it is nearest to."""
    P = V[F[f]]
    point = np.asarray(w) @ P
    return point, int(F[f][np.argmin(np.linalg.norm(P - point, axis=1))])


def click(p, f, point, oid=0, event="dblclick"):
    view = p._view
    front_end_pick(view.pickers[event], view.drawn[oid].nodes[0], f, point)


def test_on_click_gets_the_vertex_face_and_point_of_each_pick():
    p = plot(V, F, V[:, 0])
    got = []
    p.on_click(lambda vertex, face, point: got.append((vertex, face, point)))
    for f, w in ((17, [0.7, 0.2, 0.1]), (17, [0.1, 0.15, 0.75]), (300, [0.2, 0.5, 0.3])):
        point, nearest = on(p, w, f)
        click(p, f, point)
        vertex, face, pt = got[-1]
        assert (vertex, face) == (nearest, f) and vertex in F[f]
        np.testing.assert_allclose(pt, point, atol=1e-12)
    assert got[0][0] == F[17, 0] and got[1][0] == F[17, 2]
    click(p, 300, got[-1][2])  # the same spot again still calls back (no trait change needed)
    assert len(got) == 4 and got[-1][:2] == got[-2][:2]
    assert p.last_pick.oid == 0 and p.last_pick.face == 300


def test_callbacks_are_added_and_removed_like_button_on_click():
    p = plot(V, F)
    a, b = [], []
    fa, fb = (lambda **k: a.append(k["face"])), (lambda **k: b.append(k["face"]))
    p.on_click(fa)
    p.on_click(fb)
    click(p, 5, V[F[5]].mean(axis=0))
    p.on_click(fa, remove=True)
    click(p, 6, V[F[6]].mean(axis=0))
    assert a == [5] and b == [5, 6]
    with pytest.raises(ValueError, match="event"):
        p.on_click(fb, event="mousemove")
    with pytest.raises(TypeError, match="callback"):
        p.on_click("not a function")


def test_only_mesh_surfaces_are_pickable_and_they_follow_redraws():
    p = plot(V, F, V[:, 0], shading={"wireframe": True})
    p.add_lines(V, V * 1.1)
    p.add_points(V * 1.2)
    p.on_click(lambda **k: None, event="click")
    view = p._view
    picker = view.pickers["click"]
    assert picker.event == "click" and picker in view.renderer.controls
    assert view.controls in view.renderer.controls  # orbiting still works
    group = picker.controlling
    assert group.children == (view.drawn[0].nodes[0],)  # the surface, not its wireframe
    assert group in view.three_scene.children
    assert all(n in view.three_scene.children for n in view.drawn[0].nodes[1:] + view.drawn[1].nodes)
    # a pick message naming the lines (which pythreejs' ray would hit) calls nothing back
    got = []
    p.on_click(got.append)
    front_end_pick(picker, view.drawn[1].nodes[0], 0, V[0])
    assert got == [] and p.last_pick is None
    Vg, Fg = grid(4, 4)
    p.add_mesh(Vg + 3, Fg)
    p.update_object(0, vertices=V * 2, faces=F[::-1].copy())  # a new face buffer: redrawn nodes
    assert group.children == (view.drawn[0].nodes[0], view.drawn[3].nodes[0])
    p.remove_object(0)
    assert group.children == (view.drawn[3].nodes[0],)


def test_picking_asked_before_the_view_is_built():
    p = Viewer()
    p.add_mesh(V, F, c=V[:, 1])
    got = []
    p.on_click(lambda **k: got.append(k["vertex"]))
    assert p._built is None  # nothing built yet
    p.widget
    click(p, 9, V[F[9, 1]] * 0.98 + V[F[9, 0]] * 0.02)
    assert got == [F[9, 1]]


def test_readout_shows_the_interpolated_scalar_under_the_pointer():
    p = plot(V, F, V[:, 0] + 2 * V[:, 1])  # linear: the interpolated value is the formula at the point
    p.hover_readout()
    view = p._view
    assert view.readout in view.body.children and view.readout.layout is view.colorbar.layout
    point, _ = on(p, [0.3, 0.3, 0.4], 40)
    click(p, 40, point, event="mousemove")
    text = view.readout.value
    assert "igltut-readout" in text
    value = float(text.split(">")[1].split("<")[0])
    assert value == pytest.approx(point[0] + 2 * point[1], abs=5e-3)  # three significant digits
    assert p.scene.pick(0, 40, point).value == pytest.approx(point[0] + 2 * point[1], abs=1e-6)
    view.pickers["mousemove"].set_state({"point": [0, 0, 0], "faceIndex": None, "object": None})
    assert view.readout.value == ""  # off the mesh


def test_readout_of_per_face_scalars_and_of_rgb():
    values = np.arange(len(F), dtype=float)
    p = plot(V, F, values)
    p.hover_readout()
    click(p, 123, V[F[123]].mean(axis=0), event="mousemove")
    assert ">123<" in p._view.readout.value
    q = plot(V, F, np.abs(V))  # RGB: no value, and no colorbar
    q.on_click(lambda **k: None)
    click(q, 3, V[F[3]].mean(axis=0), event="mousemove")
    assert q._view.readout.value == "" and q._view.readout.layout.display == "none"
    assert q.scene.pick(0, 3, V[F[3]].mean(axis=0)).value is None
    assert q.scene.pick(0, len(F), V[0]) is None and q.scene.pick(7, 0, V[0]) is None


def test_picking_in_a_linked_grid_is_per_cell():
    g = subplot(V, F, V[:, 0], s=[1, 2, 0], link=True)
    subplot(V, F, V[:, 1], s=[1, 2, 1], data=g)
    got = []
    g[1].on_click(lambda **k: got.append(k["face"]))
    view = g[1]._view
    assert view.controls is g[0]._view.controls  # the shared orbit controls
    assert list(view.renderer.controls) == [view.controls, view.pickers["dblclick"], view.pickers["mousemove"]]
    assert g[0]._view.pickers == {}
    click(g[1], 12, V[F[12]].mean(axis=0))
    assert got == [12]
