"""Chapter 2's operators beside the direct libigl / SciPy call, and beside an independent solver (not a test).

Run: python bench/bench_chapter2.py [repeats]

Each line: igltut's time, the direct call's time and their ratio (igltut's
checks and conversions; the goal is <= 1.10). The direct calls get arrays
that are already in the dtypes libigl wants. Times are the best of
``repeats`` runs. Set OPENBLAS_NUM_THREADS=1 on a busy machine: ARPACK's small
dense operations slow down many times when OpenBLAS threads compete for cores.
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # BLAS on one thread, set before numpy / scipy load it
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import sys  # noqa: E402

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh, splu

import igl
import igltut
from igltut import operators as op
from _timing import best_with_result


def kkt_residuals(Q, B, Aeq, Beq, known, z, lower, upper):
    """The KKT residuals of a QP's answer ``z`` (bounds, equalities: absolute; the rest relative to
    |Q| |z| + |B|). The multipliers are recovered from ``z``: ``mu`` of ``Aeq`` by least squares on
    the variables strictly inside their bounds, then the bound multipliers ``r = Qz + B + Aeq' mu``.
    """
    n = len(z)
    lower, upper = np.broadcast_to(lower, (n,)), np.broadcast_to(upper, (n,))
    g = Q @ z + B
    free = np.ones(n, bool)
    free[known] = False
    at_lo, at_hi = free & (z <= lower), free & (z >= upper)
    inner = free & ~at_lo & ~at_hi
    A = sp.csr_matrix(Aeq)
    mu = np.linalg.lstsq(A[:, inner].T.toarray(), -g[inner], rcond=None)[0]
    r = g + A.T @ mu
    scale = abs(Q).max() * np.abs(z).max() + np.abs(B).max()
    gap = np.minimum(z - lower, upper - z)[free]
    return {
        "stationarity": np.abs(r[inner]).max(initial=0) / scale,
        "bounds": max(0.0, (lower - z).max(), (z - upper).max()),
        "equality": np.abs(A @ z - Beq).max(initial=0),
        "multiplier sign": max(0.0, -r[at_lo].min(initial=0), r[at_hi].max(initial=0)) / scale,
        "complementarity": np.abs(r[free] * np.maximum(gap, 0)).max(initial=0) / (scale * np.abs(z).max()),
    }


def line(name, ours, theirs, other_name):
    print(f"{name:44s} {ours * 1e3:10.2f} {theirs * 1e3:10.2f}   {ours / theirs:6.2f}   ({other_name})")


def direct_mqwf(Q, known, values):
    """SuperLU on the free block (igltut's fallback when the Cholesky result is in doubt): reduce, factor, solve."""
    n = Q.shape[0]
    free = np.ones(n, dtype=bool)
    free[known] = False
    Qf = Q[free]
    lu = splu(Qf[:, free].tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
              options={"SymmetricMode": True})
    z = np.empty(n)
    z[known] = values
    z[free] = lu.solve(-(Qf[:, known] @ values))
    return z


def tutorial_qp():
    """Chapter 2's bounded problem: the bi-Laplacian ``Q = L^T M^-1 L`` of cheburashka (Voronoi
    mass ``m``), z[2556] = 1, the integral ``m . z = 0.08``, 0 <= z <= 1: ``(L, m, Q, Aeq)``."""
    V, F = igltut.read_mesh(igltut.data_path("cheburashka.off"))
    L = igl.cotmatrix(V, F)
    m = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
    return L, m, (L.T @ sp.diags(1 / m) @ L).tocsc(), sp.csc_matrix(m[None, :])


def piqp_result(piqp, Q, Aeq, m):
    """piqp's result for :func:`tutorial_qp`'s problem, z[2556] eliminated (eps 1e-8): ``x`` and the
    lower bounds' multipliers ``z_bl`` over the other variables."""
    n = Q.shape[0]
    free = np.arange(n) != 2556
    solver = piqp.SparseSolver()
    solver.settings.verbose = False
    solver.settings.eps_abs = solver.settings.eps_rel = 1e-8
    solver.setup(Q[free][:, free].tocsc(), Q[free][:, [2556]].toarray()[:, 0], Aeq[:, free].tocsc(),
                 np.array([0.08 - m[2556]]), None, None, None, np.zeros(n - 1), np.ones(n - 1))
    solver.solve()
    return solver.result


def warm_starts(Q, Aeq, m, L, zq, qp_module, repeats):
    """How many active-set steps the same loop takes from first guesses near the answer ``zq``:
    its own active set (one step: the certificate), that set grown or shrunk by one ring of mesh
    neighbours, and piqp's answer (when installed) rounded to an active set."""
    n = len(zq)
    known, Y, Beq, B = np.array([2556]), np.array([[1.0]]), np.array([[0.08]]), np.zeros((n, 1))
    lower, upper = np.zeros(n), np.ones(n)
    ring = (L != 0).astype(np.int32).tocsr()
    contact = zq == 0
    guesses = {
        "its own active set": contact,
        "that set grown by one ring": contact | (ring @ contact.astype(np.int32) > 0),
        "that set shrunk by one ring": contact & ~(ring @ (~contact).astype(np.int32) > 0),
    }
    try:
        import piqp
    except ImportError:
        piqp = None
    else:
        free = np.arange(n) != 2556
        result = piqp_result(piqp, Q, Aeq, m)
        x, multiplier = np.zeros(n), np.zeros(n)
        x[free], multiplier[free] = result.x, result.z_bl
        guesses["piqp's answer (eps 1e-8)"] = free & (x < multiplier)  # nearer its bound than its multiplier is to 0
    print("  the same active-set loop from a first guess near the answer (no guess: 40 steps):")
    for name, guess in guesses.items():
        steps, solve = [], qp_module.solve
        qp_module.solve = lambda *a: steps.append(1) or solve(*a)
        try:
            t, z = best_with_result(lambda: qp_module.active_set_loop(
                Q, B, known, Y, Aeq, Beq, lower, upper, guess, np.zeros(n, bool), 200), 1)
        finally:
            qp_module.solve = solve
        print(f"    {name:40s} {int((guess != contact).sum()):5d} wrong, {len(steps):3d} steps, {t * 1e3:8.2f} ms, "
              f"same answer {np.array_equal(z, zq)}")


def main(repeats=3):
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}, "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}")
    print(f"{'case':44s} {'igltut ms':>10s} {'direct ms':>10s}   {'ratio':>6s}")
    V, F = igltut.read_mesh(igltut.data_path("camelhead.off"))
    t1, loop = best_with_result(lambda: op.boundary_loop(F), repeats)
    t2, loops = best_with_result(lambda: igl.boundary_loop_all(F), repeats)
    assert sorted(loops[0]) == sorted(loop.tolist())
    line("boundary_loop camelhead", t1, t2, "igl.boundary_loop_all; ours: numpy, no libigl call")
    t1, E = best_with_result(lambda: op.boundary_facets(F), repeats)
    t2, E2 = best_with_result(lambda: igl.boundary_facets(F), repeats)
    assert {tuple(e) for e in E.tolist()} == {tuple(e) for e in E2[0].tolist()}
    line("boundary_facets camelhead", t1, t2, "igl.boundary_facets; ours: numpy, no libigl call")

    L = igl.cotmatrix(V, F)
    Q = (-L).tocsc()
    g = V[loop, 2]
    t1, z = best_with_result(lambda: op.min_quad_with_fixed(Q, None, loop, g), repeats)
    t2, z2 = best_with_result(lambda: igl.min_quad_with_fixed(Q, np.zeros((len(V), 1)), loop, g[:, None]), repeats)
    assert np.allclose(z, z2[:, 0], atol=1e-12)
    line("min_quad_with_fixed Laplace camelhead", t1, t2, "igl.min_quad_with_fixed, the Cholesky solve it wraps")
    t3, z3 = best_with_result(lambda: direct_mqwf(Q, loop, g), repeats)
    print(f"{'  scipy splu, symmetric mode (the fallback)':44s} {'':10s} {t3 * 1e3:10.2f}   "
          f"{t1 / t3:6.2f}   (max |difference| {np.abs(z3 - z).max():.1e})")

    L, m, Q, Aeq = tutorial_qp()
    n = Q.shape[0]
    qp_module = sys.modules["igltut.operators.quadratic_program"]
    steps, solve = [], qp_module.solve

    def ours():
        steps.clear()
        qp_module.solve = lambda *a: steps.append(1) or solve(*a)  # counts the active-set steps
        try:
            return op.quadratic_program(Q, None, [2556], [1.0], 0.0, 1.0, Aeq, [0.08])
        finally:
            qp_module.solve = solve

    def libigl():
        return igl.active_set(Q, np.zeros(n), np.array([2556]), np.array([1.0]), Aeq, np.array([0.08]),
                              sp.csc_matrix((0, n)), np.zeros(0), np.zeros(n), np.ones(n), max_iter=8)

    qp_repeats = max(repeats, 3)
    t1 = t2 = np.inf
    for _ in range(qp_repeats):  # interleaved, so that both see the same load
        t, zq = best_with_result(ours, 1)
        t1 = min(t1, t)
        t, za = best_with_result(libigl, 1)
        t2 = min(t2, t)
    print(f"quadratic_program cheburashka (tutorial QP)  {t1 * 1e3:10.2f} {t2 * 1e3:10.2f}   {t1 / t2:6.2f}   "
          f"(igl.active_set, max_iter=8, wrong; best of {qp_repeats}, interleaved; goal: <= 500 ms)")
    print(f"  ours: {len(steps)} active-set steps; z in [{zq.min():.3g}, {zq.max():.3g}], integral {m @ zq:.6f}, "
          f"{int((zq == 0).sum())} at the lower bound, {int((zq == 1).sum())} at the upper")
    r = kkt_residuals(Q, np.zeros(n), Aeq, [0.08], [2556], zq, 0.0, 1.0)
    print("  ours, KKT: " + ", ".join(f"{k} {v:.1e}" for k, v in r.items()))
    r = kkt_residuals(Q, np.zeros(n), Aeq, [0.08], [2556], za, 0.0, 1.0)
    print(f"  igl.active_set: z in [{za.min():.3g}, {za.max():.3g}]; KKT: "
          + ", ".join(f"{k} {v:.1e}" for k, v in r.items()))
    try:
        import clarabel
    except ImportError:
        print("  clarabel not installed: no independent solver to compare with (pip install clarabel)")
    else:
        free = np.arange(n) != 2556
        Qf = Q[free][:, free].tocsc()
        q = Q[free][:, [2556]].toarray()[:, 0]
        A = sp.vstack([Aeq[:, free], sp.eye(n - 1), -sp.eye(n - 1)]).tocsc()
        rhs = np.concatenate([[0.08 - m[2556]], np.ones(n - 1), np.zeros(n - 1)])
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        cones = [clarabel.ZeroConeT(1), clarabel.NonnegativeConeT(2 * (n - 1))]
        t3, sol = best_with_result(lambda: clarabel.DefaultSolver(sp.triu(Qf).tocsc(), q, A, rhs, cones,
                                                         settings).solve(), 1)
        x = np.array(sol.x)
        print(f"  clarabel {clarabel.__version__} (interior point)          {t3 * 1e3:10.2f} ms; "
              f"{sol.status}, max |difference| {np.abs(x - zq[free]).max():.1e}, "
              f"bounds violated by {max(0, -x.min(), x.max() - 1):.1e}")

    try:
        import osqp
    except ImportError:
        print("  osqp not installed: no operator-splitting solver to compare with (pip install osqp)")
    else:
        A = sp.vstack([Aeq, sp.eye(n)]).tocsc()  # OSQP's l <= A z <= u: the integral, then the bounds
        lo, hi = np.concatenate([[0.08], np.zeros(n)]), np.concatenate([[0.08], np.ones(n)])
        lo[1 + 2556] = 1.0
        for eps in (1e-3, 1e-6):
            def run():
                solver = osqp.OSQP()
                solver.setup(sp.triu(Q).tocsc(), np.zeros(n), A, lo, hi, verbose=False, eps_abs=eps,
                             eps_rel=eps, polishing=True, max_iter=100_000)
                return solver.solve()
            t3, sol = best_with_result(run, 1)
            x = np.asarray(sol.x)
            print(f"  osqp {osqp.__version__} eps {eps:.0e} (ADMM, polished)  {t3 * 1e3:10.2f} ms; "
                  f"{sol.info.iter} iterations, max |difference| {np.abs(x - zq).max():.1e}, "
                  f"bounds violated by {max(0, -x.min(), x.max() - 1):.1e}")
    try:
        import piqp
    except ImportError:
        print("  piqp not installed: no sparse interior-point solver with box bounds to compare with (pip install piqp)")
    else:
        free = np.arange(n) != 2556
        t3, res = best_with_result(lambda: piqp_result(piqp, Q, Aeq, m), 1)
        x = np.asarray(res.x)
        print(f"  piqp (proximal interior point, box bounds)  {t3 * 1e3:10.2f} ms; {res.info.iter} iterations, "
              f"max |difference| {np.abs(x - zq[free]).max():.1e}, bounds violated by {max(0, -x.min(), x.max() - 1):.1e}")
    warm_starts(Q, Aeq, m, L, zq, qp_module, repeats)
    print("  cholespy / SuperLU per active-set step: see bench_solvers.py (both slower than libigl's LLT)")

    V, F = igltut.read_mesh(igltut.data_path("beetle.off"))
    t1, (lam, U) = best_with_result(lambda: op.eigen_decomposition(V, F, 10), repeats)

    def plain():
        K = (-igl.cotmatrix(V, F)).tocsc()
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).tocsc()
        sigma = -1e-8 * K.diagonal().sum() / M.diagonal().sum()
        return eigsh(K, k=10, M=M, sigma=sigma, which="LM")

    t2, (lam2, _) = best_with_result(plain, repeats)
    line("eigen_decomposition beetle k=10", t1, t2, "scipy eigsh shift-invert, default LU")
    print(f"  eigenvalues agree to {np.abs(np.sort(lam2) - lam).max():.1e}; "
          f"|U'MU - I| = {np.abs(U.T @ (op.mass_matrix(V, F) @ U) - np.eye(10)).max():.1e}")
    print("  gpytoolbox: not compared (its wheel requires scikit-image and scs)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
