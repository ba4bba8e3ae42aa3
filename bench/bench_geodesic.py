"""Exact geodesics from one source: libigl, pygeodesic and igltut, and the click-to-redraw time.

Run: python bench/bench_geodesic.py [repeats]

Every figure is the median over ``repeats`` runs, the three libraries taking
turns (so that a busy machine slows them alike), in CPU seconds of this
process (``time.process_time``: the work, not the wait for a shared core);
wall-clock medians are printed beside them.

- libigl: ``igl.exact_geodesic(V, F, VS=[s], VT=all)``.
- pygeodesic: ``PyGeodesicAlgorithmExact(V, F).geodesicDistances([s])``, what a
  user of pygeodesic writes for the same result (its mesh is built each time).
- igltut first call: ``exact_geodesic(V, F, s)`` on a mesh it has not seen
  (checks + pygeodesic's mesh + propagation).
- igltut: ``exact_geodesic(V, F, s)`` again on the same mesh (the checks and
  pygeodesic's mesh are reused, as on every click after the first).

The click-to-redraw is the kernel's work for one pick on a plotted bunny:
the picker's message handled (face -> nearest vertex), the geodesic from it,
and ``update_object`` with the new colours (until the buffer is queued to the
front end).
"""

import statistics
import sys
import time

import igl
import numpy as np
from pygeodesic import geodesic as pygeodesic

import igltut
from igltut import operators as op
from igltut.operators import exact_geodesic as _module  # noqa: F401  (the module, for its cache)

_eg = sys.modules["igltut.operators.exact_geodesic"]


def timed(fn):
    c, w = time.process_time(), time.perf_counter()
    fn()
    return time.process_time() - c, time.perf_counter() - w


def geodesic_row(name, repeats):
    V, F = igltut.read_mesh(igltut.data_path(name))
    n = len(V)
    F32 = F.astype(np.int32)
    every = np.arange(n)
    rng = np.random.default_rng(0)
    runs = {"libigl": [], "pygeodesic": [], "igltut first call": [], "igltut": []}
    for _ in range(repeats):
        s = int(rng.integers(n))
        runs["libigl"].append(timed(lambda: igl.exact_geodesic(V, F, VS=np.array([s]), VT=every)))
        runs["pygeodesic"].append(timed(
            lambda: pygeodesic.PyGeodesicAlgorithmExact(V, F32).geodesicDistances(np.array([s], np.int32))))
        _eg._last.clear()
        runs["igltut first call"].append(timed(lambda: op.exact_geodesic(V, F, s)))
        runs["igltut"].append(timed(lambda: op.exact_geodesic(V, F, s)))
    cpu = {k: statistics.median(t[0] for t in v) for k, v in runs.items()}
    wall = {k: statistics.median(t[1] for t in v) for k, v in runs.items()}
    D = op.exact_geodesic(V, F, 0)
    err = float(np.abs(D - igl.exact_geodesic(V, F, VS=np.array([0]), VT=every)).max())
    print(f"{name} ({n} vertices), one source to all vertices, median of {repeats}, seconds CPU (wall):")
    for k in runs:
        print(f"  {k:18s} {cpu[k]:8.3f}  ({wall[k]:.3f})")
    print(f"  ratio libigl/pygeodesic {cpu['libigl'] / cpu['pygeodesic']:.2f}; "
          f"igltut/pygeodesic {cpu['igltut'] / cpu['pygeodesic']:.3f} "
          f"(first call {cpu['igltut first call'] / cpu['pygeodesic']:.3f}); "
          f"max |igltut - libigl| from vertex 0 = {err:.1e}")


def click_row(repeats):
    """Kernel time of one click on the bunny: pick -> geodesic -> update_object."""
    from igltut.viewer.widget import front_end_pick

    V, F = igltut.read_mesh(igltut.data_path("bunny_small.off"))
    viewer = igltut.plot(V, F, op.exact_geodesic(V, F, 0))
    redraws = []

    def move_source(vertex, face, point):
        viewer.update_object(colors=op.exact_geodesic(V, F, vertex))
        redraws.append(vertex)

    viewer.on_click(move_source)
    viewer.widget  # built, as when shown
    rng = np.random.default_rng(1)
    runs = []
    for _ in range(repeats):
        f = int(rng.integers(len(F)))
        point = V[F[f]].mean(axis=0)
        view = viewer._view
        runs.append(timed(lambda: front_end_pick(view.pickers["dblclick"], view.drawn[0].nodes[0], f, point)))
    assert len(redraws) == repeats
    cpu = statistics.median(t[0] for t in runs)
    wall = statistics.median(t[1] for t in runs)
    print(f"click-to-redraw on bunny_small.off (pick + exact_geodesic + update_object), median of "
          f"{repeats}: {1e3 * cpu:.1f} ms CPU ({1e3 * wall:.1f} ms wall); budget 200 ms")


def main(repeats=5):
    from importlib.metadata import version
    print(f"libigl {version('libigl')}, pygeodesic {version('pygeodesic')}")
    for name in ("camelhead.off", "bunny_small.off"):
        geodesic_row(name, repeats)
    click_row(max(repeats, 10))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
