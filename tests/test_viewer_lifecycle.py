"""Viewer.close() and Subplot.close() release every widget; grids have an upper size."""

import time

import numpy as np
import pytest

from _meshes import icosphere
from igltut.viewer import Viewer, plot, subplot
from igltut.viewer.subplot import MAX_CELLS, Subplot
from igltut.viewer.widget import live_widgets

V, F = icosphere(2)


def _cycle():
    """One plot with everything a view can own (objects, wireframe, bbox, texture, colorbar,
    a frame player, a removed and a redrawn object), then a linked grid; both closed."""
    p = plot(V, F, V[:, 0], wireframe=True, bbox=True, title="t")
    p.add_points(V[:10], point_shape="circle")
    p.add_lines(V[:5], V[5:10])
    p.add_mesh(V, F, uv=V[:, :2], texture_data=np.random.default_rng(0).random((8, 8, 3)))
    p.add_animation(colors=[V[:, 0], V[:, 1]])
    p.widget  # the box with the frame player
    p.update_object(0, colors=V[:, 2])
    p.update_object(1, colors=V[:10, 0])  # a new buffer layout: the object is redrawn
    p.remove_object(2)
    p.close()
    g = subplot(V, F, s=[1, 2, 0], link=True)
    subplot(V, F, V[:, 1], s=[1, 2, 1], data=g)
    g.widget
    g.close()


def test_a_view_left_open_keeps_its_widgets_and_close_releases_them():
    before = len(live_widgets())
    p = plot(V, F, V[:, 0], wireframe=True)
    p.widget
    made = len(live_widgets()) - before
    assert made >= 15  # renderer, camera, controls, light, buffers, materials, colorbar, layouts
    p.close()
    assert len(live_widgets()) == before
    # the scene stays: the view can still be saved, summarised and shown again (new widgets)
    assert p.summary().startswith("Viewer 600x600: mesh 0 (162 vertices")
    p.widget
    assert len(live_widgets()) - before == made
    p.close()
    assert len(live_widgets()) == before


def test_every_part_of_a_view_is_released():
    for _ in range(2):
        _cycle()
    widgets0 = len(live_widgets())
    for _ in range(10):
        _cycle()
    assert len(live_widgets()) == widgets0


_CYCLES = """
import gc, sys, tracemalloc
sys.path.insert(0, {tests!r})
from _meshes import icosphere
from igltut.viewer import plot
from igltut.viewer.widget import live_widgets
V, F = icosphere(2)

def cycle():
    p = plot(V, F, V[:, 0], wireframe=True)
    p.add_points(V[:10])
    p.widget
    p.close()

tracemalloc.start()
for _ in range(30):  # warm caches (colormap tables, widget class plans, interned names)
    cycle()
gc.collect()
widgets0, mem0 = len(live_widgets()), tracemalloc.get_traced_memory()[0]
for _ in range(200):
    cycle()
gc.collect()
widgets1, mem1 = len(live_widgets()), tracemalloc.get_traced_memory()[0]
print(widgets0, widgets1, mem1 - mem0)
"""


@pytest.mark.slow
def test_200_plot_close_cycles_keep_widgets_and_memory_flat():
    """Measured in a fresh interpreter, so that what other tests left in this process (a
    test worker's registries and caches keep growing) is not counted as igltut's."""
    import subprocess
    import sys
    from pathlib import Path
    tests = str(Path(__file__).parent)
    out = subprocess.run([sys.executable, "-c", _CYCLES.format(tests=tests)], capture_output=True,
                         text=True, timeout=300, check=True).stdout.split()
    widgets0, widgets1, grown = (int(x) for x in out[-3:])
    print(f"200 cycles: live widgets {widgets0} -> {widgets1}, traced memory {grown / 1024:+.1f} KiB")
    assert widgets1 == widgets0
    # one view left alive per cycle would be 200 x ~25 widgets, several MB
    assert grown < 200_000


def test_removed_and_redrawn_objects_close_their_widgets():
    p = plot(V, F, V[:, 0])
    p.widget
    n = len(live_widgets())
    oid = p.add_points(V[:10])
    added = len(live_widgets()) - n
    assert added >= 4  # geometry, position buffer, material, points
    p.update_object(oid, colors=V[:10, 0])  # uniform -> scalar: a new buffer layout, redrawn
    assert len(live_widgets()) - n == added + 1  # the colour buffer is the one more widget
    p.remove_object(oid)
    assert len(live_widgets()) == n
    p.reset()
    assert len(live_widgets()) < n
    p.close()


def test_grids_have_an_upper_size():
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=r"a 3000x3000 grid has 9000000 cells; at most 64"):
        subplot(V, F, s=[3000, 3000, 0])
    assert time.perf_counter() - t0 < 0.5  # at once, nothing built
    with pytest.raises(ValueError, match="at most 64"):
        Subplot(9, 8)
    g = subplot(V, F, s=[8, 8, 63])
    assert len(g) == MAX_CELLS == 64
    g.close()


def test_closing_one_view_leaves_the_others_alone():
    a = plot(V, F, V[:, 0])
    b = plot(V, F, V[:, 1], wireframe=True)
    b.add_animation(colors=[V[:, 0], V[:, 2]])
    a.widget, b.widget
    g = subplot(V, F, s=[1, 2, 0], link=True)
    subplot(V, F, s=[1, 2, 1], data=g)
    g.widget
    kept = {w.model_id for w in b._built.owned.widgets + b._owned.widgets}
    kept |= {w.model_id for c in g.cells for w in c._built.owned.widgets}
    kept |= {w.model_id for w in g._owned.widgets}
    a.close()
    g[0].close()  # one cell of a linked grid: the shared camera and the other cell stay
    live = set(live_widgets())
    assert {w.model_id for w in b._built.owned.widgets} <= live
    assert g._shared.camera.model_id in live and g[1]._built.renderer.model_id in live
    b.close()
    g.close()
    assert not (kept & set(live_widgets()))
