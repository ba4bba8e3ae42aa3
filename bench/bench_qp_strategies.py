"""Active-set strategies tried on chapter 2's bounded QP (issue 23's 0.5 s goal), measured in one run (not a test).

Run: python bench/bench_qp_strategies.py

The problem: bi-Laplacian energy on cheburashka (6669 vertices), z[2556] = 1,
mass-weighted integral 0.08, 0 <= z <= 1. Each line: solves (= sparse
factorisations), wall time, and whether the answer equals quadratic_program's
bit for bit. None reaches 0.5 s robustly; quadratic_program keeps the plain method
(the damped rows swing between 19 and 50 solves with theta and are not adopted).

1. today's loop (primal-dual active set with the equality's multiplier mu in each solve);
2. idea "mu as an outer unknown": the inner bound-constrained problem alone, at the
   converged mu and from no held bound, already takes about twice today's solves
   (the release of an over-held region moves about one ring a step, since deep inside
   the held region the multiplier is mu * m_i > 0 and only the edge rows see the change),
   so an outer secant on mu cannot beat the joint loop;
3. other first guesses / damped additions (hold only the violations >= theta * the worst);
4. idea "reuse a factorisation": the cost of one cholespy factorisation against one solve
   with it, and against libigl's factorisation (the PCG / Schur-complement economics);
5. that idea measured: each step of today's path solved by conjugate gradients (to 1e-10)
   preconditioned by the previous step's cholespy factor (on the rows free in both; the
   diagonal on the newly released rows).
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import sys  # noqa: E402
import time

import igl
import numpy as np
import scipy.sparse as sp

from igltut import operators as op
from bench_chapter2 import tutorial_qp

qp = sys.modules["igltut.operators.quadratic_program"]


def loop(Q, B, known, Y, Aeq, Beq, at_lower, at_upper, theta=0.0, damped_steps=0, max_steps=200):
    """Today's update, except that for the first ``damped_steps`` steps only the free variables whose
    bound violation is >= theta * the largest are newly held. Returns (z, solves)."""
    n = Q.shape[0]
    lower, upper = np.zeros(n), np.ones(n)
    is_known = np.zeros(n, bool)
    is_known[known] = True
    for step in range(max_steps):
        held = np.flatnonzero(at_lower | at_upper)
        fixed = np.concatenate([known, held])
        values = np.concatenate([Y[:, 0], np.where(at_lower[held], lower[held], upper[held])])
        Z, mu = qp.solve(Q, B, fixed, values[:, None], Aeq, Beq)
        z = Z[:, 0]
        g = Q @ z + B[:, 0] + Aeq.T @ mu[:, 0]
        free = ~(is_known | at_lower | at_upper)
        below, above = np.where(free, lower - z, 0), np.where(free, z - upper, 0)
        cut = theta * max(below.max(), above.max(), 0) if step < damped_steps else 0.0
        new_lower = (at_lower & (g >= 0)) | ((below > 0) & (below >= cut))
        new_upper = (at_upper & (g <= 0)) | ((above > 0) & (above >= cut))
        if np.array_equal(new_lower, at_lower) and np.array_equal(new_upper, at_upper):
            return z, step + 1
        at_lower, at_upper = new_lower, new_upper
    raise RuntimeError("no convergence")


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def main():
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    L, m, Q, Aeq = tutorial_qp()
    n = Q.shape[0]
    known, Y, Beq, B = np.array([2556]), np.array([[1.0]]), np.array([[0.08]]), np.zeros((n, 1))
    none = np.zeros(n, bool)

    t_ours, zq = timed(lambda: op.quadratic_program(Q, None, [2556], [1.0], 0.0, 1.0, Aeq, [0.08]))
    t_igl, _ = timed(lambda: igl.active_set(Q, np.zeros(n), known, np.array([1.0]), Aeq, np.array([0.08]),
                                            sp.csc_matrix((0, n)), np.zeros(0), np.zeros(n), np.ones(n), max_iter=8))
    print(f"quadratic_program {t_ours * 1e3:.0f} ms, igl.active_set (wrong) {t_igl * 1e3:.0f} ms, "
          f"ratio {t_ours / t_igl:.2f}")

    def row(name, fn):
        t, (z, solves) = timed(fn)
        print(f"  {name:62s} {solves:4d} solves {t * 1e3:7.0f} ms  ({t / t_igl:.2f}x igl)  "
              f"{'same answer' if np.array_equal(z, zq) else f'max |difference| {np.abs(z - zq).max():.1e}'}")

    row("1. today's loop, no first guess", lambda: loop(Q, B, known, Y, Aeq, Beq, none, none))
    # the multiplier of the integral at the answer, from the stationarity of the free rows
    inner = (zq > 0) & (zq < 1)
    mu = -np.linalg.lstsq(m[inner, None], (Q @ zq)[inner], rcond=None)[0]
    row(f"2. bounds only, mu fixed at the answer's {mu[0]:.1f}, no first guess",
        lambda: loop(Q, B + mu[0] * m[:, None], known, Y, sp.csc_matrix((0, n)), np.zeros((0, 1)), none, none))
    Z0, _ = qp.solve(Q, B, known, Y, Aeq, Beq)
    below = (Z0[:, 0] < 0) & (np.arange(n) != 2556)
    row("3. first guess: the lower violations of the unbounded solution (+1)",
        lambda: (lambda r: (r[0], r[1] + 1))(loop(Q, B, known, Y, Aeq, Beq, below, none)))
    for theta, k in ((0.3, 1), (0.5, 1), (0.9, 1), (0.5, 2), (0.7, 2), (0.5, 200)):
        row(f"3. damped additions theta {theta}, for the first {k} steps",
            lambda theta=theta, k=k: loop(Q, B, known, Y, Aeq, Beq, none, none, theta, k))
    try:
        from cholespy import CholeskySolverD, MatrixType
    except ImportError:
        return
    print("  4. one factorisation against one solve (ms):")
    for name, keep in (("all free", np.arange(n) != 2556), ("the answer's free", inner)):
        K = sp.csc_matrix(Q[keep][:, keep])
        K.sort_indices()
        k = K.shape[0]
        b = np.ones((k, 1))
        t1, _ = timed(lambda: igl.min_quad_with_fixed(K, -b, np.zeros(0, np.int64), np.zeros((0, 1)),
                                                      sp.csc_matrix((0, k)), np.zeros((0, 1)), True))
        t2, s = timed(lambda: CholeskySolverD(k, K.indptr.astype(np.int32), K.indices.astype(np.int32),
                                              K.data.copy(), MatrixType.CSC))
        x = np.empty_like(b)
        t3, _ = timed(lambda: s.solve(b, x))
        print(f"     {name:20s} {k:5d} rows: libigl factor+solve {t1 * 1e3:6.1f}, cholespy factor {t2 * 1e3:6.1f}, "
              f"cholespy solve {t3 * 1e3:5.2f}")
    rows = pcg_with_previous_factor(Q, known, Y, Aeq, Beq, CholeskySolverD, MatrixType)
    print("  5. CG preconditioned by the previous step's factor, by rows changed since it (300 = no convergence):")
    for lo, hi in ((0, 10), (10, 100), (100, 300), (300, n)):
        band = [(c, i, t) for c, i, t in rows if lo <= c < hi]
        if band:
            its, ms = [i for _, i, _ in band], [t * 1e3 for _, _, t in band]
            print(f"     {lo:4d}-{hi:<4d} changed: {len(band):2d} steps, {min(its)}-{max(its)} iterations, "
                  f"{min(ms):.0f}-{max(ms):.0f} ms a step (a refactorisation: see 4)")


def pcg_with_previous_factor(Q, known, Y, Aeq, Beq, CholeskySolverD, MatrixType):
    """Section 5: per step of today's path, (rows that changed, CG iterations, ms) on the equality-free
    right-hand side, the previous step's factor as the preconditioner."""
    n = Q.shape[0]
    path, solve = [], qp.solve

    def recording(Qq, B, fixed, values, A, b):
        path.append((fixed, values))
        return solve(Qq, B, fixed, values, A, b)

    qp.solve = recording
    try:
        op.quadratic_program(Q, None, known, Y[:, 0], 0.0, 1.0, Aeq, Beq[:, 0])
    finally:
        qp.solve = solve
    Q = Q.tocsr()
    rows = []
    for (fixed0, _), (fixed1, values1) in zip(path, path[1:]):
        free0, free1 = np.ones(n, bool), np.ones(n, bool)
        free0[fixed0], free1[fixed1] = False, False
        K0 = sp.csc_matrix(Q[free0][:, free0])
        K0.sort_indices()
        factor = CholeskySolverD(K0.shape[0], K0.indptr.astype(np.int32), K0.indices.astype(np.int32),
                                 K0.data.copy(), MatrixType.CSC)
        where0 = np.cumsum(free0) - 1  # position of a free variable among free0's
        idx1 = np.flatnonzero(free1)
        both = free0[idx1]
        K1 = Q[idx1][:, idx1]
        diagonal = K1.diagonal()
        rhs = -(Q[idx1][:, fixed1] @ values1[:, 0])
        buf, out = np.zeros((K0.shape[0], 1)), np.zeros((K0.shape[0], 1))

        def precondition(v, both=both, where=where0[idx1[both]], buf=buf, out=out, factor=factor, d=diagonal):
            buf[:] = 0
            buf[where, 0] = v[both]
            factor.solve(buf, out)
            y = v / d
            y[both] = out[where, 0]
            return y

        t = time.perf_counter()
        x, r = np.zeros(len(idx1)), rhs.copy()
        p = precondition(r)
        rz, its = r @ p, 0
        while np.linalg.norm(r) > 1e-10 * np.linalg.norm(rhs) and its < 300:
            Kp = K1 @ p
            step = rz / (p @ Kp)
            x += step * p
            r -= step * Kp
            zz = precondition(r)
            rz, rz_old = r @ zz, rz
            p = zz + (rz / rz_old) * p
            its += 1
        rows.append((int((free0 != free1).sum()), its, time.perf_counter() - t))
    return rows


if __name__ == "__main__":
    main()
