"""Animations of several objects of a view, and of a whole grid under one slider (chapter 7's skinning grid)."""

import numpy as np
import pytest

pytest.importorskip("pythreejs")
pytest.importorskip("anywidget")

import igltut  # noqa: E402
from igltut.viewer import html  # noqa: E402

import _meshes  # noqa: E402
from test_html_export import array, decode_views  # noqa: E402

K = 5


@pytest.fixture
def sphere():
    return _meshes.icosphere(2)


def skeleton(k):
    """Two segments that move with frame k."""
    b = np.array([[0.0, 0, 0], [0, 1, 0]]) + 0.1 * k
    e = np.array([[0, 1, 0], [1, 1, 0]]) + 0.1 * k
    return b, e


def test_viewer_animates_mesh_and_lines_with_one_player(sphere):
    V, F = sphere
    p = igltut.Viewer()
    mesh = p.add_mesh(V, F, c=V[:, 0])
    lines = p.add_lines(*skeleton(0))
    player = p.add_animation(frames={mesh: {"vertices": [V + 0.1 * k for k in range(K)],
                                            "colors": [V[:, 0] * k for k in range(K)]},
                                     lines: {"vertices": [skeleton(k) for k in range(K)]}})
    fp = player.player
    assert fp.count == K and len(fp.targets) == 3           # mesh position, mesh colour codes, line positions
    assert fp.frame_bytes == len(V) * 8 + 4 * 6             # uint16-quantised xyz + 2 bytes (code, NaN flag) per mesh vertex, xyz per line end
    assert fp.geometry is p._view.drawn[mesh].geometry and fp.others == [p._view.drawn[lines].geometry]
    assert p.widget.children[1] is player
    text = p.summary()
    assert text.count(f"animated over {K} frames") == 2
    # the saved page: both animations in the view, driven by the view's slider
    [(meta, blob)] = decode_views(html.page([p.scene]))
    anims = meta["views"][0]["animations"]
    assert [a["oid"] for a in anims] == [mesh, lines] and not any(a["grid"] for a in anims)
    ends = array(blob, anims[1]["vertices"])
    assert ends.shape == (K, 4, 3)
    np.testing.assert_allclose(ends[3][[0, 2]], skeleton(3)[0], atol=1e-6)
    assert meta["grid_frames"] == 0


def test_viewer_old_call_still_animates_one_object(sphere):
    V, F = sphere
    p = igltut.Viewer()
    p.add_mesh(V, F, c=V[:, 0])
    player = p.add_animation(colors=[V[:, 1] * k for k in range(K)])
    assert player.player.count == K and player.player.frame_bytes == 2 * len(V)


def test_bad_multi_object_frames_change_nothing(sphere):
    V, F = sphere
    p = igltut.Viewer()
    mesh = p.add_mesh(V, F)
    lines = p.add_lines(*skeleton(0))
    with pytest.raises(ValueError, match="same number of frames"):
        p.add_animation(frames={mesh: {"vertices": [V] * 3}, lines: {"vertices": [skeleton(0)] * 4}})
    assert p.scene.animations == {}
    np.testing.assert_array_equal(p.scene.objects[mesh].vertices, V.astype(np.float32))
    with pytest.raises(ValueError, match="no object with id 7"):
        p.add_animation(frames={7: {"vertices": [V]}})
    with pytest.raises(ValueError, match="either"):
        p.add_animation(vertices=[V], frames={mesh: {"vertices": [V]}})
    with pytest.raises(ValueError, match="keys"):
        p.add_animation(frames={mesh: {"positions": [V]}})


def test_subplot_one_slider_drives_every_cell(sphere):
    V, F = sphere
    grid = igltut.subplot(V, F, s=[1, 3, 0], link=True)
    for i in (1, 2):
        igltut.subplot(V, F, s=[1, 3, i], data=grid)
    bones = [grid[i].add_lines(*skeleton(0)) for i in range(3)]
    frames = {}
    for i in range(3):
        frames[(i, 0)] = {"vertices": [V * (1 + 0.1 * i) + 0.05 * k for k in range(K)]}
        frames[(i, bones[i])] = {"vertices": [skeleton(k) for k in range(K)]}
    player = grid.add_animation(frames)
    fp = player.player
    assert fp.count == K and len(fp.targets) == 6 and len(fp.geometries) == 2 and len(fp.others) == 3
    assert fp.frame_bytes == 3 * (6 * len(V) + 6 * 4)        # uint16-quantised positions
    assert grid.widget.children == (grid._grid, player)
    assert grid.summary().splitlines()[0] == f"Subplot 1x3 (linked cameras), one slider over {K} frames for the whole grid:"
    meta, blob = html.payload(grid.scenes(), grid=grid.shape, link_cameras=True)
    assert meta["grid_frames"] == K
    for v in meta["views"]:
        assert [a["grid"] for a in v["animations"]] == [True, True]
        assert v["box"][1] == 300   # no per-cell controls: the slider is the grid's
    assert meta["size"][1] == 300 + 2 * html._LAYOUT["pad"] + html._LAYOUT["controls"]
    got = array(blob, meta["views"][2]["animations"][0]["vertices"])
    np.testing.assert_allclose(got[4], V * 1.2 + 0.2, atol=1e-6)


def test_subplot_animation_errors(sphere):
    V, F = sphere
    grid = igltut.subplot(V, F, s=[1, 2, 0])
    with pytest.raises(ValueError, match="empty"):
        grid.add_animation({(1, 0): {"vertices": [V]}})
    with pytest.raises(ValueError, match="outside"):
        grid.add_animation({(5, 0): {"vertices": [V]}})
    with pytest.raises(ValueError, match=r"\(cell, oid\)"):
        grid.add_animation({0: {"vertices": [V]}})
    igltut.subplot(V, F, s=[1, 2, 1], data=grid)
    with pytest.raises(ValueError, match="same number of frames"):
        grid.add_animation({(0, 0): {"vertices": [V] * 2}, (1, 0): {"vertices": [V] * 3}})
    assert all(not c.scene.animations for c in grid.cells)
