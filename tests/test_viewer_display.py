"""The display convention: a view shows once, at the end of its cell, with its final contents."""

import numpy as np
import pytest

import igltut
from igltut.viewer import viewer as viewer_module
from igltut.viewer import config

from _meshes import icosphere

V, F = icosphere(1)


class _Events:
    def __init__(self):
        self.callbacks = {}

    def register(self, name, fn):
        self.callbacks.setdefault(name, []).append(fn)

    def trigger(self, name):
        for fn in self.callbacks.get(name, []):
            fn()


class _FakeShell:
    def __init__(self):
        self.events = _Events()

    def run_cell(self, body):
        """Run ``body`` as IPython runs a cell: pre_execute, the code, post_execute."""
        self.events.trigger("pre_execute")
        result = body()
        self.events.trigger("post_execute")
        return result


@pytest.fixture
def shell(monkeypatch):
    shown = []
    fake = _FakeShell()
    monkeypatch.setattr(viewer_module, "_shell", lambda: fake)
    monkeypatch.setattr(viewer_module, "_hooked", [])
    monkeypatch.setattr(viewer_module, "_pending", [])
    monkeypatch.setattr(config, "fallback", "none")
    import IPython.display

    def display(obj, raw=False, **kwargs):
        shown.append(obj["text/plain"] if isinstance(obj, dict) else type(obj).__name__)

    monkeypatch.setattr(IPython.display, "display", display)
    fake.shown = shown
    return fake


def test_plot_shows_its_final_contents_once_at_the_end_of_the_cell(shell):
    def cell():
        p = igltut.plot(V, F)
        assert shell.shown == []          # not yet: the cell is still adding to it
        p.add_points(V[:2])
        return p

    p = shell.run_cell(cell)
    assert shell.shown == ["Viewer 600x600: mesh 0 (42 vertices, 80 faces; #f2c84b); "
                           "points 1 (2 points, red)"]
    shell.run_cell(lambda: p.update_object(0, vertices=V * 2))   # later cells: widget only
    assert len(shell.shown) == 1


def test_an_explicit_display_replaces_the_one_at_the_end(shell):
    def cell():
        p = igltut.plot(V, F, V[:, 2])
        p._ipython_display_()             # `p` as the cell's last line
        return p

    p = shell.run_cell(cell)
    assert shell.shown == ["Viewer 600x600: mesh 0 (42 vertices, 80 faces; "
                           "per-vertex scalar -1..1, viridis)"]
    shell.run_cell(p._ipython_display_)   # shown again in a later cell: displays again
    assert len(shell.shown) == 2


def test_a_subplot_grid_shows_once_with_every_cell(shell):
    def cell():
        grid = igltut.subplot(V, F, s=[1, 2, 0])
        igltut.subplot(V + 3, F, V[:, 0], s=[1, 2, 1], data=grid)

    shell.run_cell(cell)
    assert len(shell.shown) == 1
    assert shell.shown[0].splitlines() == [
        "Subplot 1x2:",
        "  [0] Viewer 300x300: mesh 0 (42 vertices, 80 faces; #f2c84b)",
        "  [1] Viewer 300x300: mesh 0 (42 vertices, 80 faces; per-vertex scalar -1..1, viridis)"]


def test_the_output_carries_the_fallback_page_when_configured(shell, monkeypatch):
    monkeypatch.setattr(config, "fallback", "html")
    p = igltut.plot(V, F, V[:, 0])
    bundle = p._repr_mimebundle_()
    assert set(bundle) == {"text/plain", "application/vnd.jupyter.widget-view+json", "text/html"}
    assert bundle["text/html"].startswith("<div class=\"igltut-fallback\"><iframe")
    monkeypatch.setattr(config, "fallback", "none")
    assert "text/html" not in p._repr_mimebundle_()


def test_animation_player_sits_below_the_view_and_ships_bytes_per_frame(shell):
    frames = [V * (1 + 0.1 * k) for k in range(4)]

    def cell():
        p = igltut.plot(V, F, V[:, 0])
        player = p.add_animation(vertices=frames, colors=[V[:, 0] * k for k in range(4)])
        return p, player

    p, player = shell.run_cell(cell)
    assert p.widget.children[1] is player
    assert player.player.count == 4
    assert player.frame_bytes == len(V) * (6 + 2)       # uint16-quantised positions + a colour code and its NaN flag
    assert "animated over 4 frames" in shell.shown[0]
    # frame 0 is what the view shows; the shared range covers every frame (-3..3)
    assert p.scene.objects[0].color.vmin == pytest.approx(-3.0, abs=1e-6)
    np.testing.assert_allclose(p.scene.objects[0].vertices, frames[0], rtol=1e-6)


def test_animating_a_view_shown_in_an_earlier_cell_shows_the_player_now(shell):
    p = shell.run_cell(lambda: igltut.plot(V, F))
    shell.run_cell(lambda: p.add_animation(vertices=[V, V * 2]))
    assert shell.shown[-1] == "FramePlayerBox"
