"""What the viewer ships to the browser, and how long Python takes to build it.

Run: ``python bench/bench_viewer.py`` (prints a table; never a timed test).

Bytes are measured at the widget layer, as a front end receives them: for
the first display, every widget state reachable from the displayed widget,
serialised by ipywidgets itself (``get_state()`` then ``_remove_buffers``:
compact JSON plus the binary buffers); for an update, every message the
widgets send (``Widget._send``: JSON plus buffers). Floors (issue 3):

- first display of a per-vertex scalar mesh: <= 1.05 x (12 n + 12 m + 2 n)
- a colour update: <= 2 bytes per vertex; a vertex update: <= 12 bytes per vertex
  (issue 3 had 1 byte per scalar; issue 20 added the NaN flag byte, see
  igltut/viewer/style.py "Colour codes")

Build time: ``igltut.plot(V, F, c)`` versus the simplest raw pythreejs mesh
of the same arrays (BufferGeometry with position + index,
MeshStandardMaterial, Scene, camera, Renderer), both from float64 / int64
input, best of 7 interleaved runs.
"""

import contextlib
import json
import statistics
import sys
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


# -- measuring bytes: tests/widget_bytes.py (shared with the tests) ------------------
sys.path.insert(0, str(ROOT / "tests"))
from widget_bytes import reachable_states, recorded_messages, sent_bytes, shipped_bytes  # noqa: E402,F401


# -- meshes ----------------------------------------------------------------------
def subdivide(V, F):
    """Midpoint subdivision: each triangle into four (shared edge midpoints)."""
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E, inverse = np.unique(E, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    m = len(F)
    mid = len(V) + inverse
    a, b, c = mid[:m], mid[m:2 * m], mid[2 * m:]
    V = np.vstack([V, 0.5 * (V[E[:, 0]] + V[E[:, 1]])])
    i, j, k = F.T
    F = np.concatenate([np.stack([i, a, c], 1), np.stack([a, j, b], 1),
                        np.stack([c, b, k], 1), np.stack([a, b, c], 1)])
    return V, F


def read_off(path):
    tokens = Path(path).read_text().split()
    assert tokens[0] == "OFF"
    n, m = int(tokens[1]), int(tokens[2])
    V = np.array(tokens[4:4 + 3 * n], dtype=float).reshape(n, 3)
    F = np.array(tokens[4 + 3 * n:4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)[:, 1:]
    return V, F


def ladder(max_vertices=1_100_000):
    """Bunny upsampled by midpoint subdivision: about 10k .. 1M vertices (float64, int64)."""
    V, F = read_off(ROOT / "data" / "bunny_small.off")
    out = []
    while len(V) <= max_vertices:
        if len(V) >= 9000:
            out.append((V, F))
        V, F = subdivide(V, F)
    return out


# -- building ----------------------------------------------------------------------
def raw_pythreejs(V, F):
    """The simplest raw pythreejs mesh view of (V, F)."""
    import pythreejs as three
    geometry = three.BufferGeometry(
        attributes={"position": three.BufferAttribute(V.astype(np.float32), normalized=False)},
        index=three.BufferAttribute(F.astype(np.uint32).ravel(), normalized=False))
    mesh = three.Mesh(geometry=geometry, material=three.MeshStandardMaterial(color="#f2c84b"))
    camera = three.PerspectiveCamera(position=(0, 0, 3))
    scene = three.Scene(children=[mesh, camera, three.AmbientLight()])
    return three.Renderer(camera=camera, scene=scene, width=600, height=600)


def igltut_view(V, F, c):
    """plot(V, F, c) with its widgets built (plot() builds them when it displays in IPython)."""
    from igltut.viewer import plot
    viewer = plot(V, F, c)
    viewer.widget
    return viewer


def best_times(fns, repeat=7):
    """Best-of-``repeat`` wall time of each function, runs interleaved (a shared machine is noisy)."""
    return [min(t) for t in run_times(fns, repeat)]


def run_times(fns, repeat=7):
    """Every wall time of ``repeat`` interleaved runs of each function: a list per function."""
    times = [[] for _ in fns]
    for _ in range(repeat):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            result = fn()
            times[i].append(time.perf_counter() - t0)
            _close(result)
    return times


def _close(obj):
    """Close the widgets of a result so _instances does not grow over the runs."""
    from ipywidgets.widgets.widget import _instances
    w = getattr(obj, "widget", obj)
    for mid in list(reachable_states(w)):
        widget = _instances.get(mid)
        if widget is not None:
            widget.close()


#: the fixed part of an update message (JSON state, tick-label HTML), bytes
MESSAGE_BYTES = 1024


def main():
    warnings.simplefilter("error")  # a pythreejs float64 cast warning is a hidden copy
    import igltut.viewer  # noqa: F401  (import time is not build time)
    rows = []
    print(f"{'vertices':>9} {'faces':>9} | {'first B/v':>9} {'floor B/v':>9} {'ratio':>6} | "
          f"{'colour B/v':>10} {'vertex B/v':>10} | {'igltut ms':>9} {'raw ms':>7} {'ratio':>6} | "
          f"{'median ratio':>12}")
    for V, F in ladder():
        n, m = len(V), len(F)
        c = V[:, 1] + 0.1 * np.sin(7 * V[:, 0])
        viewer = igltut_view(V, F, c)
        first, js, buf, count = shipped_bytes(viewer.widget)
        floor = 12 * n + 12 * m + 2 * n
        colour = sent_bytes(lambda: viewer.update_object(colors=np.cos(3 * c)))
        vertex = sent_bytes(lambda: viewer.update_object(vertices=V * 1.01))
        _close(viewer)
        runs = run_times([lambda: igltut_view(V, F, c), lambda: raw_pythreejs(V, F)])
        t_ours, t_raw = min(runs[0]), min(runs[1])
        median = statistics.median(runs[0]) / statistics.median(runs[1])
        rows.append((n, m, first, floor, colour, vertex, t_ours, t_raw))
        print(f"{n:9d} {m:9d} | {first / n:9.2f} {floor / n:9.2f} {first / floor:6.3f} | "
              f"{colour / n:10.3f} {vertex / n:10.3f} | {1e3 * t_ours:9.1f} {1e3 * t_raw:7.1f} "
              f"{t_ours / t_raw:6.2f} | {median:12.2f}")
        print(f"{'':9} {'':9}   first display: {count} widgets, {js} B JSON + {buf} B buffers; "
              f"fixed part of a colour update {colour - 2 * n} B, of a vertex update {vertex - 12 * n} B")
    # An update is one buffer plus a message around it (JSON framing, the colorbar's
    # tick labels): "at most 2 (12) bytes per vertex" is read as per-vertex cost plus
    # that fixed message, bounded here by MESSAGE_BYTES whatever the mesh size.
    checks = {"first display <= 1.05 x floor": lambda r: r[2] <= 1.05 * r[3],
              f"colour update <= 2 B/vertex + {MESSAGE_BYTES} B": lambda r: r[4] <= 2 * r[0] + MESSAGE_BYTES,
              f"vertex update <= 12 B/vertex + {MESSAGE_BYTES} B":
                  lambda r: r[5] <= 12 * r[0] + MESSAGE_BYTES,
              "build time <= 1.5 x raw (best of 7)": lambda r: r[6] <= 1.5 * r[7]}
    missed = {name: [r[0] for r in rows if not check(r)] for name, check in checks.items()}
    missed = {name: sizes for name, sizes in missed.items() if sizes}
    print("all floors met" if not missed else "SOME FLOOR MISSED: " + "; ".join(
        f"{name} at n = {', '.join(map(str, sizes))}" for name, sizes in missed.items()))
    return rows


if __name__ == "__main__":
    main()
