"""Byte-identical buffers are stored once (igltut.viewer.widget.BufferStore), headless.

Two views of one mesh reference ONE BufferAttribute model per identical
array, in the kernel and in the widget state a notebook saves; an update
gives the updated view a buffer of its own (copy on write); a frame
player's targets belong to their view alone; a removed object gives its
uses back. (tests/conftest.py gives every test an empty store.)
"""

import base64

import numpy as np
from ipywidgets.embed import dependency_state

from _meshes import icosphere
from igltut.viewer import plot, subplot
from igltut.viewer import widget

V, F = icosphere(3)  # 642 vertices, 1280 faces


def buffer_models(*viewers):
    """model id -> state of every BufferAttribute in the saved widget state of ``viewers``."""
    state = dependency_state([v.widget for v in viewers], drop_defaults=True)
    return {k: s for k, s in state.items() if s["model_name"] == "BufferAttributeModel"}


def attrs(viewer, oid=0):
    d = viewer._view.drawn[oid]
    return {**d.geometry.attributes, "index": d.geometry.index}


def test_two_views_of_one_mesh_share_positions_and_index_in_the_widget_state():
    a = plot(V, F)                    # position, index
    b = plot(V, F, c=V[:, 2])         # the same position and index, plus colour codes (uv)
    assert len(buffer_models(a)) == 2 and len(buffer_models(b)) == 3
    shared = buffer_models(a, b)
    assert len(shared) == 3           # not 5: position and index are stored once
    assert attrs(a)["position"] is attrs(b)["position"] and attrs(a)["index"] is attrs(b)["index"]
    assert widget.buffers.uses(attrs(a)["position"]) == 2
    # the saved bytes are those of one buffer each: 642 x 3 float32, 3840 uint16, 642 x 2 uint8
    saved = sum(len(base64.b64decode(b["data"])) for s in shared.values() for b in s["buffers"])
    assert saved == 642 * 12 + 1280 * 3 * 2 + 642 * 2


def test_other_bytes_are_not_shared():
    a = plot(V, F)
    b = plot(V * 2, F)                # other positions, same faces
    c = plot(V.astype(np.float64) + 0.0, F)  # float64 input: the same float32 bytes
    assert attrs(a)["position"] is not attrs(b)["position"]
    assert attrs(a)["index"] is attrs(b)["index"] is attrs(c)["index"]
    assert attrs(a)["position"] is attrs(c)["position"]
    assert len(buffer_models(a, b, c)) == 3


def test_a_subplot_grid_of_one_mesh_stores_it_once():
    grid = subplot(V, F, c=V[:, 0], s=[1, 3, 0])
    subplot(V, F, c=V[:, 1], s=[1, 3, 1], data=grid)
    subplot(V, F, c=V[:, 0], s=[1, 3, 2], data=grid)   # the same colours as cell 0
    state = dependency_state([grid.widget], drop_defaults=True)
    kinds = [s["model_name"] for s in state.values()]
    assert kinds.count("BufferAttributeModel") == 4    # position, index, two colour arrays (not 9)


def test_update_of_a_shared_buffer_is_copy_on_write():
    a = plot(V, F, c=V[:, 0])
    b = plot(V, F, c=V[:, 0])
    pos, index = attrs(b)["position"], attrs(b)["index"]
    assert attrs(a)["position"] is pos                      # both drawn (views are built on first use)
    a.update_object(vertices=V * 1.5)
    # a shows the new positions in a buffer of its own; b keeps its buffer and its bytes
    assert attrs(a)["position"] is not pos
    np.testing.assert_array_equal(attrs(a)["position"].array, (V * 1.5).astype(np.float32))
    assert attrs(b)["position"] is pos
    np.testing.assert_array_equal(pos.array, V.astype(np.float32))
    assert widget.buffers.uses(pos) == 1
    # the unchanged buffers are still shared, and the wireframe-free scene holds a's new mesh
    assert attrs(a)["index"] is index and attrs(a)["uv"] is attrs(b)["uv"]
    assert a._view.drawn[0].nodes[0] in a._view.three_scene.children
    # colours too: b's codes stay
    codes = attrs(b)["uv"].array.copy()
    a.update_object(colors=-V[:, 0])
    np.testing.assert_array_equal(attrs(b)["uv"].array, codes)
    assert not np.array_equal(attrs(a)["uv"].array, codes)


def test_update_of_an_unshared_buffer_patches_it_in_place_and_leaves_the_store():
    a = plot(V, F)
    pos = attrs(a)["position"]
    a.update_object(vertices=V * 3)
    assert attrs(a)["position"] is pos                      # patched, not redrawn
    np.testing.assert_array_equal(pos.array, (V * 3).astype(np.float32))
    b = plot(V, F)                                          # V again: not a's buffer, it holds 3 V
    assert attrs(b)["position"] is not pos
    np.testing.assert_array_equal(attrs(b)["position"].array, V.astype(np.float32))
    c = plot(V * 3, F)                                      # nor is a's buffer handed out for 3 V:
    assert attrs(c)["position"] is not pos                  # its content may change again
    assert attrs(b)["index"] is attrs(a)["index"] is attrs(c)["index"]


def test_frame_player_targets_belong_to_their_view():
    still = plot(V, F)
    moving = plot(V, F)
    assert attrs(moving)["position"] is attrs(still)["position"]
    box = moving.add_animation(vertices=[V, V * 1.2, V * 1.4])
    target = box.player.targets[0]
    # the player rewrites its target in the browser: never the still view's buffer
    assert target is attrs(moving)["position"] and target is not attrs(still)["position"]
    assert widget.buffers.uses(target) == 0                 # out of the store
    assert widget.buffers.uses(attrs(still)["position"]) == 1
    assert attrs(moving)["index"] is attrs(still)["index"]  # faces do not move: still shared
    later = plot(V, F)                                      # a later view never gets the target
    assert attrs(later)["position"] is attrs(still)["position"]


def test_removed_objects_give_their_uses_back():
    a = plot(V, F)
    b = plot(V, F)
    attrs(a)
    b.add_points(V)                                         # the same positions once more
    pos = attrs(a)["position"]
    assert attrs(b, 1)["position"] is pos and widget.buffers.uses(pos) == 3
    b.remove_object(1)
    assert widget.buffers.uses(pos) == 2
    b.reset()
    assert widget.buffers.uses(pos) == 1
    a.remove_object(0)
    assert widget.buffers.uses(pos) == 0 and len(widget.buffers) == 0


def is_open(w):
    return w.comm is not None


def test_closing_one_view_leaves_the_buffers_another_view_uses():
    a = plot(V, F, c=V[:, 0])
    b = plot(V, F)
    pos, index, codes = attrs(a)["position"], attrs(a)["index"], attrs(a)["uv"]
    assert pos is attrs(b)["position"] and index is attrs(b)["index"]
    a.close()
    # a's own buffer (its colour codes) is closed; the shared ones stay open for b, one use each
    assert not is_open(codes)
    assert is_open(pos) and is_open(index)
    assert widget.buffers.uses(pos) == 1 and widget.buffers.uses(index) == 1
    assert len(buffer_models(b)) == 2          # b still saves both buffers
    b.close()
    assert not is_open(pos) and not is_open(index) and len(widget.buffers) == 0
    # a new view of the same mesh gets fresh, open buffers (not the closed ones)
    c = plot(V, F)
    assert is_open(attrs(c)["position"]) and attrs(c)["position"] is not pos


def test_copy_on_write_and_remove_then_close_keep_the_other_views_buffers():
    a = plot(V, F)
    b = plot(V, F)
    pos, index = attrs(b)["position"], attrs(b)["index"]
    assert attrs(a)["position"] is pos and widget.buffers.uses(pos) == 2
    a.update_object(vertices=V * 2)              # copy on write: a draws again
    assert is_open(pos) and widget.buffers.uses(pos) == 1 and widget.buffers.uses(index) == 2
    mine = attrs(a)["position"]
    a.remove_object(0)                           # a's own positions closed, the index stays
    assert not is_open(mine) and is_open(index) and widget.buffers.uses(index) == 1
    a.close()
    assert is_open(pos) and is_open(index)
    b.close()
    assert not is_open(pos) and not is_open(index)


def test_closing_an_animated_view_closes_its_own_targets_only():
    still = plot(V, F)
    moving = plot(V, F)
    assert attrs(still)["position"] is attrs(moving)["position"]
    box = moving.add_animation(vertices=[V, V * 1.2])
    target, pos = box.player.targets[0], attrs(still)["position"]
    moving.close()
    assert not is_open(target) and not is_open(box.player)
    assert is_open(pos) and is_open(attrs(still)["index"])
    still.close()
    assert not is_open(pos) and len(widget.buffers) == 0


def test_plot_and_close_in_a_loop_keeps_the_store_and_the_registry_flat():
    from igltut.viewer.widget import live_widgets

    keep = plot(V, F)                            # a view that stays, sharing every buffer
    attrs(keep)                                  # (built on first use)
    start = len(live_widgets())
    for k in range(20):
        p = plot(V, F, c=V[:, k % 3])
        p.close()
    assert len(live_widgets()) == start and len(widget.buffers) == 2
    assert widget.buffers.uses(attrs(keep)["position"]) == 1


def test_a_lone_buffer_is_never_hashed(monkeypatch):
    hashed = []
    real = widget.BufferStore.digest
    monkeypatch.setattr(widget.BufferStore, "digest", staticmethod(lambda a: hashed.append(a.shape) or real(a)))
    a = plot(V, F)
    attrs(a)
    assert hashed == []                          # nothing else of that dtype and shape: no hash
    a.update_object(vertices=V * 2)              # an update patches in place: no hash
    assert hashed == []
    b = plot(V, F)
    attrs(b)                                     # same groups as a's buffers (detached positions
    assert hashed == [(3840,), (3840,)]          # left the store): the index is hashed, both copies
    assert attrs(b)["index"] is attrs(a)["index"]
