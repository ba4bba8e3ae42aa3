"""Issue 21's sections: heat geodesics (806), corner normals (201) and SLIM (709) beside libigl's own calls.

Run: python bench/bench_heat_geodesic.py [repeats]

Figures are the fastest of ``repeats`` runs, in CPU seconds of this process
(``time.process_time``: the work, not the wait for a core that other
processes share) with wall-clock seconds beside them.

- Heat geodesics on fandisk.off Loop-subdivided twice (115,634 vertices,
  closed): ``HeatGeodesic(V, F)`` once and ``.distance(s)`` per click, with
  CHOLMOD's factors (igltut now) and with libigl's solver (igltut before issue
  21, as without cholespy), against ``igl.heat_geodesics_solve`` itself; the
  calls take turns. The goal: at most 50 ms of kernel time per click. Then the
  kernel side of a whole click on a plotted mesh coloured by the distance
  (``front_end_pick``: the picker's message, ``Scene.pick``, the ``on_click``
  callback's ``distance`` and ``update_object(colors=...)``), and the largest
  gap between the two solvers' distances. potpourri3d's
  ``MeshHeatMethodDistanceSolver`` when it is installed (not a dependency).
  On fandisk.off itself (7,229 vertices), one exact geodesic beside them.
  Then camelhead.off subdivided once (45,465 vertices, with boundary: three
  back-substitutions a click).
- corner_normals (numpy) against ``igl.per_corner_normals`` on fandisk.off.
- slim, 5 iterations on camelhead.off, against ``igl.slim_precompute`` +
  ``slim_solve`` directly.

Measured (December 2026, 2 cores shared with other work, load average about
5; repeats 5; two runs, each figure compared within its run): one click's
distance 36.8-39.2 ms CPU with CHOLMOD against 56.1-57.0 ms for libigl's
heat_geodesics_solve (ratio 0.66-0.69) and 56.5-58.0 ms for igltut before;
the whole kernel side of a click 40.2-44.8 ms (distance 38.2-42.7,
update_object 1.5, the pick 0.5) against 60.8-63.8 ms before: the 50 ms goal
is met, with little margin on a busy machine (the two CHOLMOD
back-substitutions are ~30 ms of it; an earlier run with 8 busy processes had
libigl's solve at 68 ms). The factorization 3.5-4.4 s CPU, 0.82-1.05 of
before. The two solvers' distances differ by at most 2.9e-13 of the largest.
With boundary (45k vertices): 17.5-21.0 ms against 23.9-31.3 (0.67-0.73), the
factorization 1.36-1.44 of before (CHOLMOD factors three matrices, with the
reference BLAS that cholespy ships). On fandisk.off, one heat solve 1.4-1.8
ms against 242-363 ms for one exact geodesic. corner_normals 29-44 ms CPU
against libigl's 3.9-7.1 ms (numpy, on 14,454 faces). slim, 5 iterations:
1.33 s CPU against libigl's 1.29 s.
"""

import sys
import time

import igl
import numpy as np

import igltut
from igltut import operators as op

_heat = sys.modules["igltut.operators.heat_geodesic"]

REPEATS = int(sys.argv[1]) if len(sys.argv) > 1 else 3


def best(fn, repeats=REPEATS):
    """(CPU seconds, wall seconds, result): the fastest of ``repeats`` calls."""
    cpu, wall, out = [], [], None
    for _ in range(repeats):
        c, w = time.process_time(), time.perf_counter()
        out = fn()
        cpu.append(time.process_time() - c)
        wall.append(time.perf_counter() - w)
    return min(cpu), min(wall), out


def line(what, cpu, wall):
    print(f"  {what:58} {cpu * 1e3:9.1f} ms CPU  ({wall * 1e3:9.1f} ms wall)")


def turns(fns, repeats=REPEATS):
    """{name: (CPU seconds, wall seconds)}: the fastest of ``repeats`` rounds in which the calls
    take turns (so that a busy machine slows them alike)."""
    cpu = {k: [] for k in fns}
    wall = {k: [] for k in fns}
    for _ in range(repeats):
        for k, fn in fns.items():
            c, w = time.process_time(), time.perf_counter()
            fn()
            cpu[k].append(time.process_time() - c)
            wall[k].append(time.perf_counter() - w)
    return {k: (min(cpu[k]), min(wall[k])) for k in fns}


def without_cholespy(fn):
    """``fn()`` with HeatGeodesic built as if cholespy were missing: libigl's solver (igltut before issue 21)."""
    saved = _heat.CholeskySolverD
    _heat.CholeskySolverD = None
    try:
        return fn()
    finally:
        _heat.CholeskySolverD = saved


def click_time(V, F, heat, repeats):
    """(total, distance, update) CPU seconds, fastest of ``repeats``: one double click on a plotted
    mesh coloured by ``heat.distance`` as the kernel handles it (the picker's message, Scene.pick,
    the on_click callback: the distance from the picked vertex and ``update_object`` of the colours,
    until the buffer is queued to the front end)."""
    from igltut.viewer.widget import front_end_pick

    viewer = igltut.plot(V, F, heat.distance(0))
    inner = {"distance": [], "update": []}

    def move_source(vertex, face, point):
        c = time.process_time()
        D = heat.distance(vertex)
        inner["distance"].append(time.process_time() - c)
        c = time.process_time()
        viewer.update_object(colors=D)
        inner["update"].append(time.process_time() - c)

    viewer.on_click(move_source)
    _ = viewer.widget  # built, as when shown
    view = viewer._view
    rng = np.random.default_rng(1)
    total = []
    for _ in range(repeats):
        f = int(rng.integers(len(F)))
        point = V[F[f]].mean(axis=0)
        c = time.process_time()
        front_end_pick(view.pickers["dblclick"], view.drawn[0].nodes[0], f, point)
        total.append(time.process_time() - c)
    assert len(inner["distance"]) == repeats
    viewer.close()
    return min(total), min(inner["distance"]), min(inner["update"])


def heat():
    V0, F0 = igltut.read_mesh(igltut.data_path("fandisk.off"))
    V, F = op.loop_subdivision(V0, F0, 2)
    print(f"heat geodesics, fandisk.off Loop-subdivided twice: {len(V)} vertices, {len(F)} faces (closed)")
    cpu, wall, fast = best(lambda: op.HeatGeodesic(V, F), 1)
    line("igltut HeatGeodesic(V, F), CHOLMOD (once)", cpu, wall)
    cpu0, wall0, slow = best(lambda: without_cholespy(lambda: op.HeatGeodesic(V, F)), 1)
    line("igltut HeatGeodesic(V, F), libigl's solver (before)", cpu0, wall0)
    print(f"  precomputation ratio CHOLMOD / libigl's: {cpu / cpu0:.2f}")
    data = slow._data  # libigl's heat_geodesics_precompute, run inside the constructor above
    sources = iter(range(0, len(V), 997))
    t = turns({"igltut .distance(s), CHOLMOD": lambda: fast.distance(next(sources)),
               "igltut .distance(s), libigl's solver (before)": lambda: slow.distance(next(sources)),
               "libigl heat_geodesics_solve(data, [s])": lambda: igl.heat_geodesics_solve(data, np.array([5]))})
    for k, (c, w) in t.items():
        line(k, c, w)
    new, old = t["igltut .distance(s), CHOLMOD"][0], t["libigl heat_geodesics_solve(data, [s])"][0]
    print(f"  one click's distance: igltut / libigl {new / old:.2f}; goal <= 50 ms of kernel time "
          f"({'met' if new <= 0.05 else 'NOT met'} here)")
    gap = max(float(np.abs(fast.distance(s) - (ref := slow.distance(s))).max() / np.abs(ref).max())
              for s in (5, [100, 50000], 115000))
    print(f"  max |CHOLMOD - libigl| / max distance over 3 source sets: {gap:.1e}")
    clicks = max(REPEATS, 5)
    for name, solver in (("CHOLMOD", fast), ("libigl's solver, before", slow)):
        total, dist, update = click_time(V, F, solver, clicks)
        print(f"  click-to-redraw, kernel side ({name}), fastest of {clicks}: {total * 1e3:.1f} ms CPU "
              f"(distance {dist * 1e3:.1f}, update_object {update * 1e3:.1f}, pick and the rest "
              f"{(total - dist - update) * 1e3:.1f})")
    try:
        import potpourri3d as pp3d
    except ImportError:
        print("  potpourri3d: not installed (pip install potpourri3d to compare)")
    else:
        cpu, wall, pp = best(lambda: pp3d.MeshHeatMethodDistanceSolver(V, F), 1)
        line("potpourri3d MeshHeatMethodDistanceSolver (once)", cpu, wall)
        cpu, wall, _ = best(lambda: pp.compute_distance(5))
        line("potpourri3d compute_distance(s)", cpu, wall)
    heat0 = op.HeatGeodesic(V0, F0)
    cpu, wall, _ = best(lambda: heat0.distance(123))
    line(f"fandisk.off ({len(V0)} vertices): heat .distance(s)", cpu, wall)
    cpu, wall, _ = best(lambda: op.exact_geodesic(V0, F0, 123), 1)
    line(f"fandisk.off ({len(V0)} vertices): exact_geodesic(V, F, s)", cpu, wall)
    heat_boundary()


def heat_boundary():
    """A mesh with boundary (three back-substitutions a click): camelhead.off subdivided once."""
    V, F = op.loop_subdivision(*igltut.read_mesh(igltut.data_path("camelhead.off")), 1)
    print(f"heat geodesics, camelhead.off Loop-subdivided once: {len(V)} vertices (with boundary)")
    cpu, wall, fast = best(lambda: op.HeatGeodesic(V, F), 1)
    line("igltut HeatGeodesic(V, F), CHOLMOD (once)", cpu, wall)
    cpu0, wall0, slow = best(lambda: without_cholespy(lambda: op.HeatGeodesic(V, F)), 1)
    line("igltut HeatGeodesic(V, F), libigl's solver (before)", cpu0, wall0)
    sources = iter(range(0, len(V), 997))
    t = turns({"CHOLMOD": lambda: fast.distance(next(sources)),
               "libigl": lambda: slow.distance(next(sources))})
    line("igltut .distance(s), CHOLMOD", *t["CHOLMOD"])
    line("igltut .distance(s), libigl's solver (before)", *t["libigl"])
    ref = slow.distance(5)
    print(f"  ratio {t['CHOLMOD'][0] / t['libigl'][0]:.2f}; max |CHOLMOD - libigl| / max distance "
          f"{np.abs(fast.distance(5) - ref).max() / np.abs(ref).max():.1e}")


def normals():
    V, F = igltut.read_mesh(igltut.data_path("fandisk.off"))
    print(f"corner normals, fandisk.off: {len(F)} faces")
    line("igltut corner_normals(V, F, 20)", *best(lambda: op.corner_normals(V, F, 20.0))[:2])
    line("libigl per_corner_normals(V, F, 20)", *best(lambda: igl.per_corner_normals(V, F, 20.0))[:2])


def slim():
    V, F = igltut.read_mesh(igltut.data_path("camelhead.off"))
    uv = op.harmonic_parametrization(V, F)
    print(f"SLIM, camelhead.off: {len(V)} vertices, 5 iterations from the harmonic map")
    line("igltut slim(V, F, uv, iterations=5)", *best(lambda: op.slim(V, F, uv, iterations=5), 1)[:2])

    def direct():
        data = igl.slim_precompute(np.asfortranarray(V), np.asfortranarray(F, dtype=np.int32),
                                   np.asfortranarray(uv), igl.MappingEnergyType.SYMMETRIC_DIRICHLET,
                                   np.zeros(0, np.int32), np.zeros((0, 2), order="F"), 0.0)
        return igl.slim_solve(data, 5)
    line("libigl slim_precompute + slim_solve(5)", *best(direct, 1)[:2])


if __name__ == "__main__":
    heat()
    normals()
    slim()
