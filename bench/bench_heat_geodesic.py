"""Issue 21's sections: heat geodesics (806), corner normals (201) and SLIM (709) beside libigl's own calls.

Run: python bench/bench_heat_geodesic.py [repeats]

Figures are the fastest of ``repeats`` runs, in CPU seconds of this process
(``time.process_time``: the work, not the wait for a core that other
processes share) with wall-clock seconds beside them.

- Heat geodesics on fandisk.off Loop-subdivided twice (115,634 vertices):
  ``HeatGeodesic(V, F)`` (libigl's ``heat_geodesics_precompute``) once, then
  ``.distance(s)`` per click, against ``igl.heat_geodesics_solve`` directly
  (the goal: at most 50 ms of kernel time per click); potpourri3d's
  ``MeshHeatMethodDistanceSolver`` when it is installed (not a dependency).
  On fandisk.off itself (7,229 vertices), one exact geodesic beside them.
- corner_normals (numpy) against ``igl.per_corner_normals`` on fandisk.off.
- slim, 5 iterations on camelhead.off, against ``igl.slim_precompute`` +
  ``slim_solve`` directly.

Measured (December 2026, 2 cores shared by 8 busy processes, so wall clock was
about 6x CPU; repeats 3): one click 68.1 ms CPU (libigl's own solve 67.8,
potpourri3d 93.3), the factorization 5.9 s CPU once (libigl 5.6, potpourri3d
6.0): the 50 ms goal is NOT met on this machine; igltut adds nothing
measurable to libigl's solve. On fandisk.off, one heat solve 2.0 ms against
266 ms for one exact geodesic. corner_normals 35 ms CPU against libigl's
3.9 ms (numpy, on 14,454 faces). slim, 5 iterations: 1.18 s CPU against
libigl's 1.27 s. While choosing the solver, a factorization with cholespy
(CHOLMOD) solved a click in 0.17-0.21 s wall against libigl's 0.08-0.12 s
on the same machine, so HeatGeodesic wraps libigl.
"""

import sys
import time

import igl
import numpy as np

import igltut
from igltut import operators as op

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


def heat():
    V0, F0 = igltut.read_mesh(igltut.data_path("fandisk.off"))
    V, F = op.loop_subdivision(V0, F0, 2)
    print(f"heat geodesics, fandisk.off subdivided: {len(V)} vertices, {len(F)} faces")
    cpu, wall, solver = best(lambda: op.HeatGeodesic(V, F), 1)
    line("igltut HeatGeodesic(V, F) (factorization, once)", cpu, wall)
    sources = iter(range(0, len(V), 997))
    cpu, wall, D = best(lambda: solver.distance(next(sources)))
    line("igltut .distance(s) (one click)", cpu, wall)
    data = igl.HeatGeodesicsData()
    cpu, wall, _ = best(lambda: igl.heat_geodesics_precompute(V, F, solver.t, data), 1)
    line("libigl heat_geodesics_precompute", cpu, wall)
    cpu, wall, D_igl = best(lambda: igl.heat_geodesics_solve(data, np.array([5])))
    line("libigl heat_geodesics_solve", cpu, wall)
    print(f"  goal: one click <= 50 ms of kernel time (CPU above)")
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
