"""ARAP deformation beside libigl's own arap_precomputation / arap_solve (issue 23): printed figures, not a test.

Run: python bench/bench_arap.py [repeats]

BLAS on one thread (set here before numpy is imported); best of ``repeats``
(default 3), igltut and libigl timed alternately in the same run, so that a
busy machine slows both. On the knight (chapter 3) and on larger meshes that
no test deforms (Loop-subdivided camel head and fertility; the bottom 5 % of
the longest axis fixed, the top 5 % moved):

- the global step's sparse solver, by measurement: factorization and one
  back-substitution of 3 right-hand sides, SciPy's SuperLU (two orderings),
  CHOLMOD through cholespy (what igltut uses) and libigl's
  min_quad_with_fixed;
- ARAP, one local-global iteration (``solve(iterations=1)`` against
  ``arap_solve`` with ``max_iter = 1``) and precomputation + 10 iterations,
  with the ratio igltut / libigl (goal <= 1.0);
- drift: how far 10 iterations move the rest pose (goal: igltut <= 1e-12 of
  the mesh's size; libigl's float rotations drift);
- the solve part of chapter 3's live slider step on the knight (8
  warm-started iterations; the goal for the whole step, with the viewer's
  vertex update, is 30 ms).

Measured on the 2-core development machine (load average 8 to 12 from other
work, so single figures scatter by 2x; the ratios are from one run each):

- solver, factor / solve of 3 right-hand sides, 64794 free vertices (45k
  camel head: 40917): SuperLU COLAMD 2383 / 89 ms (885 / 61), SuperLU
  MMD_AT_PLUS_A 2059 / 74 ms (5753 / 104), cholespy 1912 / 23 ms
  (665 / 7.5), libigl min_quad_with_fixed 1075 / 75 ms (511 / 50).
  cholespy: the fastest back-substitution, which every iteration runs;
- before (igltut at 949733f) and after, with libigl, in one run: one
  iteration on the 45k camel head 1079 -> 174 ms against libigl's 253
  (ratio 4.26 -> 0.69), on the 72k fertility 1593 -> 292 ms against 321
  (4.96 -> 0.91); precomputation + 10 iterations 2.05 -> 0.71 and 1.17 ->
  0.66; on the knight one iteration 1.9 ms against libigl's 0.6 (per-call
  numpy overhead; 22 -> 2.96) and precomputation + 10 iterations 2.03 ->
  1.06. The rest pose moves by at most 1.1e-13 of the size (libigl:
  7e-7 after 10 iterations).
"""

import os

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_name] = "1"

import sys  # noqa: E402
import time  # noqa: E402

import igl  # noqa: E402
import numpy as np  # noqa: E402
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402
from cholespy import CholeskySolverD, MatrixType  # noqa: E402

import igltut  # noqa: E402
from igltut import operators as op  # noqa: E402


def alternately(fns, repeats):
    """{name: fastest of ``repeats`` calls} for the callables in ``fns``, called in turn (one of each per round)."""
    times = {name: [] for name in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            t = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t)
    return {name: min(t) for name, t in times.items()}


def knight():
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    S = igltut.read_dmat(igltut.data_path("decimated-knight-selection.dmat"))
    b = np.flatnonzero(S >= 0)
    bc = V[b].copy()
    bc[S[b] == 0] += [0.0, 0.12, 0.05]
    return "decimated-knight.off", V, F, b, bc


def subdivided(name, levels):
    V, F = op.loop_subdivision(*igltut.read_mesh(igltut.data_path(name)), levels)
    axis = np.argmax(V.max(0) - V.min(0))
    lo, hi = np.quantile(V[:, axis], [0.05, 0.95])
    b = np.flatnonzero((V[:, axis] <= lo) | (V[:, axis] >= hi))
    bc = V[b].copy()
    bc[V[b, axis] >= hi] += 0.1 * np.linalg.norm(V.max(0) - V.min(0)) * np.array([0.0, 1.0, 0.5])
    return f"{name} Loop x{levels}", V, F, b, bc


def libigl_data(V, F, b, iterations):
    data = igl.ARAPData()
    data.max_iter = iterations
    igl.arap_precomputation(V, F, 3, b.astype(np.int32), data)
    return data


def solvers(V, F, b, repeats):
    """The global step's system (3 times the cotangent stiffness on the free vertices), factored four ways."""
    n = len(V)
    free = np.setdiff1d(np.arange(n), b)
    Q = (-igl.cotmatrix(V, F)).tocsc()
    A = (3 * Q[free][:, free]).tocsc()
    rhs = np.ascontiguousarray(A @ V[free])

    def cholespy_factor():
        return CholeskySolverD(A.shape[0], A.indptr.astype(np.int32), A.indices.astype(np.int32), A.data,
                               MatrixType.CSC)

    def cholespy_solve(f):
        x = np.empty_like(rhs)
        f.solve(rhs, x)
        return x

    def mqwf_factor():
        data = igl.min_quad_with_fixed_data()
        igl.min_quad_with_fixed_precompute(3 * Q, b.astype(np.int64), sp.csc_matrix((0, n)), True, data)
        return data

    B = np.zeros((n, 3))
    Y = V[b]
    cases = {
        "SuperLU, COLAMD (scipy default)": (lambda: spla.splu(A), lambda f: f.solve(rhs)),
        "SuperLU, MMD_AT_PLUS_A symmetric": (
            lambda: spla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options=dict(SymmetricMode=True)),
            lambda f: f.solve(rhs)),
        "CHOLMOD via cholespy (igltut)": (cholespy_factor, cholespy_solve),
        "libigl min_quad_with_fixed": (mqwf_factor, lambda f: igl.min_quad_with_fixed_solve(f, B, Y, np.zeros((0, 3)))),
    }
    factors = {name: factor() for name, (factor, _) in cases.items()}
    fact = alternately({name: factor for name, (factor, _) in cases.items()}, repeats)
    solve = alternately({name: (lambda s=s, f=factors[name]: s(f)) for name, (_, s) in cases.items()}, max(repeats, 5))
    x = cholespy_solve(factors["CHOLMOD via cholespy (igltut)"])
    print(f"  global step system ({len(free)} free vertices), factor / solve 3 right-hand sides "
          f"(cholespy's residual {np.abs(A @ x - rhs).max() / np.abs(rhs).max():.1e}):")
    for name in cases:
        print(f"    {name:34s} {fact[name] * 1e3:9.1f} ms  {solve[name] * 1e3:8.2f} ms")


def arap_case(name, V, F, b, bc, repeats):
    size = np.linalg.norm(V.max(0) - V.min(0))
    print(f"{name}: {len(V)} vertices, {len(F)} faces, {len(b)} handles")
    solvers(V, F, b, repeats)
    arap = op.ARAP(V, F, b)
    data1 = libigl_data(V, F, b, 1)
    U0 = V.copy()
    U0[b] = bc
    one = alternately({"igltut": lambda: arap.solve(bc, iterations=1),
                       "libigl": lambda: igl.arap_solve(bc, data1, U0)}, repeats)
    ten = alternately({"igltut": lambda: op.ARAP(V, F, b).solve(bc, iterations=10),
                       "libigl": lambda: igl.arap_solve(bc, libigl_data(V, F, b, 10), U0)}, repeats)
    print(f"  one iteration            igltut {one['igltut'] * 1e3:8.1f} ms   libigl {one['libigl'] * 1e3:8.1f} ms"
          f"   ratio {one['igltut'] / one['libigl']:5.2f}  (goal <= 1.0)")
    print(f"  precompute + 10 its      igltut {ten['igltut'] * 1e3:8.1f} ms   libigl {ten['libigl'] * 1e3:8.1f} ms"
          f"   ratio {ten['igltut'] / ten['libigl']:5.2f}  (goal <= 1.0)")
    rest = arap.solve(V[b], iterations=10)
    theirs = igl.arap_solve(V[b], libigl_data(V, F, b, 10), V)
    print(f"  rest pose after 10 its   igltut moves it {np.abs(rest - V).max() / size:.1e} of the size "
          f"({arap.stopped.split(':')[0]}), libigl {np.abs(theirs - V).max() / size:.1e}")


def live_step(repeats):
    """Chapter 3's slider: the three handle groups on circles, 8 warm-started iterations per step."""
    _, V, F, b, _ = knight()
    S = igltut.read_dmat(igltut.data_path("decimated-knight-selection.dmat"))[b]
    mid = (V.min(axis=0) + V.max(axis=0)) / 2
    r0, r1 = 0.25 * mid[0], 0.15 * mid[1]

    def handles_at(t):
        pos = V[b].copy()
        a0, a1, a2 = np.pi * t, 0.3 * np.pi * t, 0.7 * np.pi * t
        pos[S == 0] += [r0 * np.sin(a0), -r0 * (1 - np.cos(a0)), 0.0]
        pos[S == 1] += [0.0, r1 * (1 - np.cos(a1)), -r1 * np.sin(a1)]
        pos[S == 2] += [r1 * np.sin(a2), 0.0, r1 * (1 - np.cos(a2))]
        return pos
    arap = op.ARAP(V, F, b)
    state = {"U": V, "t": 0.0}

    def step():
        state["t"] = round(state["t"] + 0.05, 2) % 1
        state["U"] = arap.solve(handles_at(state["t"]), initial=state["U"], iterations=8)
    times = []
    for _ in range(max(repeats, 20)):
        t = time.perf_counter()
        step()
        times.append(time.perf_counter() - t)
    print(f"live ARAP slider on the knight, the solve part (8 warm-started iterations): best {min(times) * 1e3:.2f} ms, "
          f"median {np.median(times) * 1e3:.2f} ms over {len(times)} steps (goal for the whole step <= 30 ms)")


def main(repeats=3):
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}, BLAS threads 1, best of {repeats}")
    arap_case(*knight(), repeats)
    arap_case(*subdivided("camelhead.off", 1), repeats)
    arap_case(*subdivided("fertility.off", 2), repeats)
    live_step(repeats)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
