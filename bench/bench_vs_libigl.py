"""Every igltut operator with a libigl counterpart, beside libigl's own call on the same input (not a test).

Run: python bench/bench_vs_libigl.py [repeats] [--only=NAME,NAME]

Each line: igltut's time, libigl's time on arrays already in the dtypes libigl
wants, their ratio (goal <= 1.0, issue 23), and how far apart the results are.
igltut and libigl are called in turn (interleaved), best of ``repeats``
(default 5; up to 200 rounds for calls under 10 ms, at most 3 for calls over
a second), BLAS on one thread, after one untimed call each (igltut's
per-mesh checks cached, as on a student's second run). Meshes no test uses:
``arm.obj`` subdivided once by upsample (closed, 33k vertices),
``bump-domain.obj`` subdivided once (a disk, 16k), and chapter 3's knight
(502 vertices) for ARAP, as in ``bench_arap.py``. Operators where libigl is
wrong, or that libigl lacks, are listed at the end with the reason.
"""

import os

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_name] = "1"

import sys  # noqa: E402
import time  # noqa: E402

import igl  # noqa: E402
import numpy as np  # noqa: E402

import igltut  # noqa: E402
from igltut import operators as op  # noqa: E402
from bench_solvers import cases as solver_cases, gap, handles, load  # noqa: E402
from bench_parametrization import rotation_gap  # noqa: E402
from bench_arap import knight, libigl_data  # noqa: E402

SKIPPED = {
    "quadratic_program": "libigl's active_set breaks its bounds on chapter 2's problem (another helper's file)",
    "bounded_biharmonic_weights": "libigl 2.6.3's bbw stops early, outside its bounds",
    "corner_normals at 0 degrees": "libigl returns zero rows for some corners at a threshold of 0",
    "corner_normals at 90 degrees": "libigl leaves out faces exactly at the threshold (a cube's sides)",
    "eigen_decomposition, smooth_function, mean_curvature_flow, kelvinlet, dual_quaternion_skinning, "
    "direct delta mush, uv_distortion, planarize/quad_planarity, marching_tets, tet_grid":
        "no single libigl call (bench_chapter*.py compare them with SciPy / peers)",
}


def uv_gap(a, b):
    """:func:`gap` of two parametrizations up to a rotation of the plane."""
    return rotation_gap(a, b) / np.abs(b).max()


def cases():
    """name -> (igltut call, libigl call, compare(ours, theirs) -> float)."""
    V, F = load("arm.obj")
    VD, FD = load("bump-domain.obj")
    VX, FX = igltut.read_mesh(igltut.data_path("fandisk.off"))  # creases: many corners take the pairwise rule
    _, VK, FK, bK, bcK = knight()
    F32 = F.astype(np.int32)
    ring = handles(V, F)
    hbc = V[ring] + np.array([0.0, 0.0, 0.1])
    rng = np.random.default_rng(0)
    P = V.min(0) + rng.random((2000, 3)) * (V.max(0) - V.min(0))
    Vs, Fs = igltut.read_mesh(igltut.data_path("arm.obj"))  # for the exact (quadratic) winding number
    S = V[:, 2].copy()
    levels = np.linspace(S.min(), S.max(), 12)[1:-1]
    arapK = op.ARAP(VK, FK, bK)
    U0 = VK.copy()
    U0[bK] = bcK
    data1 = libigl_data(VK, FK, bK, 1)
    heat = op.HeatGeodesic(V, F)
    heat_data = igl.HeatGeodesicsData()
    igl.heat_geodesics_precompute(V, F, heat_data)

    def igl_heat_precompute():
        d = igl.HeatGeodesicsData()
        igl.heat_geodesics_precompute(V, F, d)
        return d

    def corner(a, b):
        return gap(np.asarray(a).reshape(-1, 3), b)

    def loops_as_sets(a, b):  # the same loop may start elsewhere
        return 0.0 if sorted(a) == sorted(b) else 1.0

    def edge_sets(a, b):
        return 0.0 if {tuple(sorted(e)) for e in a.tolist()} == {tuple(sorted(e)) for e in np.asarray(b).tolist()} else 1.0

    def first(a, b):
        return gap(a[0], b[0])

    c = {
        "cotangent_laplacian": (lambda: op.cotangent_laplacian(V, F), lambda: igl.cotmatrix(V, F), gap),
        "mass_matrix voronoi": (lambda: op.mass_matrix(V, F, "voronoi"),
                                lambda: igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI), gap),
        "mass_matrix barycentric": (lambda: op.mass_matrix(V, F, "barycentric"),
                                    lambda: igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_BARYCENTRIC), gap),
        "gaussian_curvature": (lambda: op.gaussian_curvature(V, F), lambda: igl.gaussian_curvature(V, F), gap),
        "principal_curvature": (lambda: op.principal_curvature(V, F), lambda: igl.principal_curvature(V, F, 5),
                                lambda a, b: gap(a.k1, b[2])),
        "gradient": (lambda: op.gradient(V, F), lambda: igl.grad(V, F), gap),
        "vertex_normals (angle)": (lambda: op.vertex_normals(V, F),
                                   lambda: igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE),
                                   gap),
        "corner_normals (20 degrees)": (lambda: op.corner_normals(V, F, 20.0), lambda: igl.per_corner_normals(V, F, 20.0),
                                        corner),
        "corner_normals (fandisk, 20 deg)": (lambda: op.corner_normals(VX, FX, 20.0),
                                             lambda: igl.per_corner_normals(VX, FX, 20.0), corner),
        "face_normals": (lambda: op.face_normals(V, F), lambda: igl.per_face_normals(V, F, np.zeros(3)), gap),
        "face_areas": (lambda: op.face_areas(V, F), lambda: igl.doublearea(V, F) / 2.0, gap),
        "face_barycenters": (lambda: op.face_barycenters(V, F), lambda: igl.barycenter(V, F), gap),
        "internal_angles": (lambda: op.internal_angles(V, F), lambda: igl.internal_angles(V, F), gap),
        "average_edge_length": (lambda: op.average_edge_length(V, F), lambda: igl.avg_edge_length(V, F), gap),
        "boundary_loop (disk)": (lambda: op.boundary_loop(FD), lambda: igl.boundary_loop(FD), loops_as_sets),
        "boundary_facets (disk)": (lambda: op.boundary_facets(FD), lambda: igl.boundary_facets(FD)[0], edge_sets),
        "irregular_vertices": (lambda: op.irregular_vertices(F), lambda: igl.is_irregular_vertex(F),
                               lambda a, b: float(np.any(a != np.asarray(b, bool)))),
        "upsample": (lambda: op.upsample(V, F), lambda: igl.upsample(V, F), first),
        "loop_subdivision": (lambda: op.loop_subdivision(V, F), lambda: igl.loop(V, F), first),
        "isolines (z, 10 values)": (lambda: op.isolines(V, F, S, levels), lambda: igl.isolines(V, F, S, levels), first),
        "harmonic k=1": (lambda: op.harmonic(V, F, ring, hbc, 1), lambda: igl.harmonic(V, F, ring, hbc, 1), gap),
        # bench_solvers.cases: harmonic_parametrization, lscm, arap_parametrization x20,
        # min_quad_with_fixed (Laplace), harmonic k=2 (biharmonic)
        **{name: (ours, theirs, uv_gap if name == "harmonic_parametrization" else gap)
           for name, (ours, theirs) in solver_cases(V, F, (VD, FD), ring).items()},
        "ARAP knight, 1 iteration": (lambda: arapK.solve(bcK, iterations=1), lambda: igl.arap_solve(bcK, data1, U0),
                                     gap),
        "ARAP knight, precompute + 10": (lambda: op.ARAP(VK, FK, bK).solve(bcK, iterations=10),
                                         lambda: igl.arap_solve(bcK, libigl_data(VK, FK, bK, 10), U0), gap),
        "HeatGeodesic precompute": (lambda: op.HeatGeodesic(V, F), igl_heat_precompute, lambda a, b: 0.0),
        "HeatGeodesic.distance": (lambda: heat.distance([5]), lambda: igl.heat_geodesics_solve(heat_data, np.array([5])),
                                  gap),
        "exact_geodesic (all from 0)": (lambda: op.exact_geodesic(VD, FD, [0]),
                                        lambda: igl.exact_geodesic(VD, FD, np.array([0]), np.zeros(0, np.int64),
                                                                   np.arange(len(VD)), np.zeros(0, np.int64)), gap),
        "signed_distance (2000 points)": (lambda: op.signed_distance(P, V, F)[0],
                                          lambda: igl.signed_distance(P, V, F, igl.SIGNED_DISTANCE_TYPE_WINDING_NUMBER)[0],
                                          gap),
        "winding_number exact (arm)": (lambda: op.winding_number(Vs, Fs, P), lambda: igl.winding_number(Vs, Fs, P), gap),
        "winding_number fast": (lambda: op.winding_number(V, F, P, exact=False),
                                lambda: igl.fast_winding_number(V, F, P), gap),
        "decimate shortest_edge (1/4)": (lambda: op.decimate(V, F, len(F) // 4)[1],
                                         lambda: igl.decimate(V, F32, len(F) // 4)[1],
                                         lambda a, b: abs(len(a) - len(b)) / len(b)),
        "decimate qslim (1/4)": (lambda: op.decimate(V, F, len(F) // 4, "qslim")[1],
                                 lambda: igl.qslim(V, F32, len(F) // 4)[1], lambda a, b: abs(len(a) - len(b)) / len(b)),
    }
    return c


def main(repeats=5, only=None):
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}, BLAS threads "
          f"{os.environ['OPENBLAS_NUM_THREADS']}, best of {repeats}, interleaved, ms")
    print(f"{'operator':34s} {'igltut':>9s} {'libigl':>9s} {'ratio':>6s}   max relative difference")
    for name, (ours, theirs, compare) in cases().items():
        if only and not any(o in name for o in only):
            continue
        t = time.perf_counter()
        a, b = ours(), theirs()  # warm: caches, imports, first-touch
        once = time.perf_counter() - t
        # more rounds for quick calls (a busy machine's pauses hit single ones), fewer for long ones
        rounds = max(2, min(200, int(2.0 / max(once, 1e-6)))) if once < 2.0 else min(repeats, 3)
        rounds = max(rounds, repeats) if once < 2.0 else rounds
        t_ours, t_igl = [], []
        for _ in range(rounds):
            t = time.perf_counter()
            a = ours()
            t_ours.append(time.perf_counter() - t)
            t = time.perf_counter()
            b = theirs()
            t_igl.append(time.perf_counter() - t)
        to, ti = min(t_ours), min(t_igl)
        print(f"{name:34s} {to * 1e3:9.3f} {ti * 1e3:9.3f} {to / ti:6.2f}   {compare(a, b):.1e}", flush=True)
    print("\nnot compared:")
    for name, why in SKIPPED.items():
        print(f"  {name}: {why}")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    only = next((a.split("=", 1)[1].split(",") for a in sys.argv if a.startswith("--only=")), None)
    main(int(args[0]) if args else 5, only)
