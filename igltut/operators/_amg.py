r"""Large symmetric positive definite solves by conjugate gradients with an algebraic multigrid preconditioner.

A sparse direct factorisation of a 2-D mesh's Laplacian fills in: nested
dissection needs :math:`O(n^{1.5})` time and :math:`O(n \log n)` memory.
Conjugate gradients (Hestenes & Stiefel 1952) preconditioned by one V-cycle
of smoothed aggregation multigrid (Vaněk, Mandel & Brezina 1996; pyamg,
Bell, Olson & Schroder 2022) needs a number of iterations that barely grows
with ``n``, each one a few sparse products: close to :math:`O(n)` time and
memory. From :data:`FROM` rows the Laplacian solves of ``harmonic``
(k = 1), ``harmonic_parametrization`` and ``min_quad_with_fixed`` take this
path; smaller systems keep the direct solves (and their values to the last
digits). ``bench/bench_amg.py`` measured both. Not here: ``lscm``'s system
(CG needs 57 iterations at 16k and 65k vertices, over 200 at 261k: no gain)
and the bi-Laplacian of ``harmonic`` k = 2 (hundreds of iterations at 16k).

The loop runs in Python, so Jupyter's interrupt stops it between two
iterations (no child process is needed), and it shows its progress.
"""

import igl
import numpy as np
import scipy.sparse as sp

from .. import _progress

#: rows from which a solve takes this path (bench/bench_amg.py: libigl's direct solve is still
#: faster at 65k rows, AMG-CG twice as fast at 261k, four times at 1M)
FROM = 100_000
#: relative residual ||A x - b|| / ||b|| at which the iteration stops
TOLERANCE = 1e-10
#: iterations after which it gives up (the callers then fall back to their direct solve); the
#: Laplacians of bench/bench_amg.py take 15 to 22 from 16k to 1M rows, camelhead's 60
MAX_ITERATIONS = 200
#: after this many iterations, a column whose residual has not fallen at the rate that reaches
#: TOLERANCE within MAX_ITERATIONS is given up early (a bi-Laplacian: hundreds of iterations)
CHECK_AT = 25


def used(rows):
    """Whether a system of ``rows`` rows is solved here."""
    return rows >= FROM


def solve(A, rhs, label, near_null=None, blocksize=1, tolerance=TOLERANCE):
    """``A^-1 rhs`` for a sparse symmetric positive definite ``A`` (k, k) and ``rhs`` (k, d), or None.

    ``near_null`` (k, c) are vectors that ``A`` nearly annihilates (default:
    the constant), the ones the coarse levels must represent; ``blocksize``
    unknowns in a row belong to one vertex (aggregated together);
    ``tolerance`` is the relative residual each column must reach (a number,
    or one per column). Returns None when a column did not reach it within
    :data:`MAX_ITERATIONS` or the iteration met a direction of non-positive
    curvature (``A`` is not positive definite): the caller decides with its
    direct solve.
    """
    A = sp.csr_matrix(A)
    rhs = np.asarray(rhs, dtype=np.float64).reshape(A.shape[0], -1)
    with _progress.Progress(label, rhs.shape[1] * MAX_ITERATIONS, "iterations") as bar:
        try:
            return _solve(A, rhs, near_null, blocksize, np.broadcast_to(tolerance, rhs.shape[1]), bar)
        except RuntimeError:  # SuperLU found the coarsest level singular (then so is A)
            return None


def _solve(A, rhs, near_null, blocksize, tolerances, bar):
    import pyamg  # only the large solves need it

    smoother = ("gauss_seidel", {"sweep": "symmetric"})  # symmetric: the V-cycle is an SPD preconditioner
    blocks = A if blocksize == 1 else sp.bsr_matrix(A, blocksize=(blocksize, blocksize))  # BSR's 1x1 smoother: 6x slower
    hierarchy = pyamg.smoothed_aggregation_solver(blocks,
                                                  B=near_null, symmetry="symmetric", max_coarse=500,
                                                  presmoother=smoother, postsmoother=smoother,
                                                  coarse_solver="splu")  # pinv's SVD: cubic in size
    preconditioner = hierarchy.aspreconditioner(cycle="V")
    X = np.empty_like(rhs)
    for j in range(rhs.shape[1]):
        x, _ = _cg(A, rhs[:, j], preconditioner, tolerances[j], bar, j * MAX_ITERATIONS)
        if x is None:
            return None
        X[:, j] = x
    return X


def _cg(A, b, preconditioner, tolerance, bar, done):
    """Preconditioned conjugate gradients from x = 0 until ||b - A x|| <= tolerance ||b|| (true residual).

    Returns ``(x, iterations)``; x is None if it did not get there.
    """
    x = np.zeros_like(b)
    size = np.linalg.norm(b)
    goal = tolerance * size
    slow = TOLERANCE ** (CHECK_AT / MAX_ITERATIONS) * size  # the residual the rate needs at CHECK_AT
    if goal == 0:
        return x, 0
    r = b.copy()
    z = preconditioner @ r
    p = z.copy()
    rz = r @ z
    for i in range(MAX_ITERATIONS):
        q = A @ p
        curvature = p @ q
        if not curvature > 0:  # A is not positive definite (or p vanished): let the direct solve decide
            return None, i
        alpha = rz / curvature
        x += alpha * p
        r -= alpha * q
        residual = np.linalg.norm(r)
        if residual <= goal:
            r = b - A @ x  # the recurrence drifts from the true residual: check that one
            residual = np.linalg.norm(r)
            if residual <= goal:
                return x, i + 1
        if i + 1 == CHECK_AT and residual > slow:
            return None, i + 1
        z = preconditioner @ r
        rz, previous = r @ z, rz
        p *= rz / previous
        p += z
        bar.update(done + i + 1, f"residual {residual / size:.1e}")
    return None, MAX_ITERATIONS


def harmonic(V, F, fixed, values, label):
    """The harmonic function (k = 1) with ``u[fixed] = values`` (k, d) on a validated mesh of
    :data:`FROM` vertices or more, by :func:`fixed_values` on ``-L``; None below that size or
    when CG gave up (the caller then runs libigl's direct solve)."""
    if not used(len(V)):
        return None
    return fixed_values(-igl.cotmatrix(V, F), fixed, values, label)


def fixed_values(Q, fixed, values, label, near_null=None, blocksize=1):
    """Minimise ``z' Q z / 2`` with ``z[fixed] = values``: solve ``Q_ff z_f = -Q_fk values``; (n, d) or None.

    ``Q`` (n, n) sparse, symmetric, positive definite on the free rows;
    ``fixed`` (k,) distinct ids, ``values`` (k, d); ``near_null`` and
    ``blocksize`` as in :func:`solve` (on the free rows). None: :func:`solve` gave up.
    """
    Q = sp.csr_matrix(Q)
    free = np.ones(Q.shape[0], dtype=bool)
    free[fixed] = False
    rows = Q[free]
    Z = np.empty((Q.shape[0], values.shape[1]))
    Z[fixed] = values
    X = solve(rows[:, free], -(rows[:, fixed] @ values), label, near_null, blocksize)
    if X is None:
        return None
    Z[free] = X
    return Z

