import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _validate
from .min_quad_with_fixed import solve

#: largest ``max_iterations`` (a problem with n bounded variables converges in far fewer)
MAX_ITERATIONS = 100_000


def quadratic_program(Q: ArrayLike | sp.spmatrix, B: ArrayLike | None, known: ArrayLike, known_values: ArrayLike,
                      lower: ArrayLike, upper: ArrayLike, Aeq: ArrayLike | sp.spmatrix | None = None,
                      Beq: ArrayLike | None = None, max_iterations: int = 200) -> np.ndarray:
    r"""Minimise a quadratic energy with fixed values, linear equalities and bounds.

    .. math::

        \min_z \; \tfrac12 z^\top Q z + z^\top B
        \quad\text{subject to}\quad z_{\text{known}} = y,\quad A_{eq} z = B_{eq},\quad
        \ell \le z \le h.

    Solved by a primal-dual active-set method (Hintermüller, Ito & Kunisch,
    *SIAM J. Optim.* 13(3), 2002): guess which variables sit on a bound, fix
    them there and solve the equality-constrained problem with
    :func:`min_quad_with_fixed`; then compute each fixed variable's bound
    multiplier from the gradient of the Lagrangian,
    :math:`g = Q z + B + A_{eq}^\top \mu` (a variable held at its lower bound
    has multiplier :math:`g_i`, at its upper bound :math:`-g_i`), release the
    ones whose multiplier is negative and fix the free ones that left their
    bounds. When the guess no longer changes, the KKT conditions hold:
    stationarity on the free variables, :math:`\ell \le z \le h` (exactly:
    fixed variables equal their bound, free ones were checked), multipliers
    :math:`\ge 0`, complementarity.

    Why not ``igl.active_set``: in libigl 2.6.3 it returns the solution of
    the equality-constrained problem with no bound enforced (on the
    tutorial's ``cheburashka.off`` problem, -1.08 .. 1.41 for bounds 0 .. 1,
    for any ``max_iter``). Its loop tests convergence by comparing the new
    solution with the previous one, but the previous one is only recorded
    once a solution exists, so at the second iteration it compares with an
    empty vector; the size-0 difference has norm 0 and the loop stops after
    a single solve. With that test disabled (``solution_diff_threshold=-1``)
    it does iterate, but its multiplier estimate :math:`-(Qz + B)_i/2` leaves
    out :math:`A_{eq}^\top \mu`, so with an equality constraint it drops and
    re-adds bounds and is still outside them after 100 iterations (minimum
    -0.065). This method uses the full multiplier.

    Parameters
    ----------
    Q, B, known, known_values, Aeq, Beq
        As for :func:`min_quad_with_fixed`, with one right-hand side: ``B``,
        ``known_values`` and ``Beq`` are 1-D (or one column). ``Q`` must be
        positive definite on every set of free variables the method visits
        (a positive definite ``Q``, or one such as the bi-Laplacian that is
        positive definite once the known values are fixed).
    lower, upper : float or (n,) array_like of float
        Bounds; ``-inf`` / ``inf`` for none. ``lower <= upper``; where
        ``lower == upper`` (finite) the variable is fixed there, as a known value.
    max_iterations : int, 1 <= max_iterations <= 100000, default 200
        Each iteration is one sparse factorisation.

    Returns
    -------
    z : (n,) float64
        The minimiser; ``lower <= z <= upper`` holds exactly.

    Raises
    ------
    ValueError
        Bad arguments (as for :func:`min_quad_with_fixed`), a known value
        outside its bounds, or constraints that cannot hold together.
    RuntimeError
        No convergence within ``max_iterations`` (the active-set guess kept
        changing); the message says how many bounds were still changing.
    """
    Q, B, known, Y, Aeq, Beq, columns = _validate.quadratic_problem(Q, B, known, known_values, Aeq, Beq)
    if columns not in (None, 1):
        raise ValueError(f"quadratic_program solves one problem at a time: B, known_values and Beq "
                         f"must be 1-D, got {columns} columns")
    n = Q.shape[0]
    lower, upper = _validate.bounds(lower, upper, n)
    max_iterations = _validate.integer(max_iterations, "max_iterations", 1, MAX_ITERATIONS,
                                       " (each iteration is one sparse factorisation)")
    outside = (Y[:, 0] < lower[known]) | (Y[:, 0] > upper[known])
    if outside.any():
        i = int(np.flatnonzero(outside)[0])
        raise ValueError(f"known_values[{i}] = {Y[i, 0]} is outside its bounds "
                         f"[{lower[known[i]]}, {upper[known[i]]}] (variable {known[i]})")
    # lower == upper fixes a variable: it is a known value, not a bound to activate and release
    # (a multiplier of exactly 0 would release it and the free solve could land 1e-16 past it)
    pinned = (lower == upper) & ~np.isin(np.arange(n), known)
    if np.isinf(lower[pinned]).any():
        i = int(np.flatnonzero(pinned & np.isinf(lower))[0])
        raise ValueError(f"lower[{i}] == upper[{i}] == {lower[i]}: a variable cannot be fixed at infinity")
    if pinned.any():
        known = np.concatenate([known, np.flatnonzero(pinned)])
        Y = np.concatenate([Y, lower[pinned][:, None]])
    no_bound = np.zeros(n, dtype=bool)
    return active_set_loop(Q, B, known, Y, Aeq, Beq, lower, upper, no_bound, no_bound, max_iterations)


def active_set_loop(Q, B, known, Y, Aeq, Beq, lower, upper, at_lower, at_upper, max_iterations):
    """The active-set loop of :func:`quadratic_program` on validated input, from a first guess.

    ``at_lower`` / ``at_upper`` (n,) bool: the variables first held at their lower / upper bound
    (``quadratic_program`` starts with none; ``bench/bench_chapter2.py`` measures other starts).
    Returns ``z`` (n,); raises RuntimeError after ``max_iterations`` solves without convergence.
    """
    n = Q.shape[0]
    is_known = np.zeros(n, dtype=bool)
    is_known[known] = True
    at_lower, at_upper = at_lower & ~is_known, at_upper & ~is_known
    changing = 0
    for _ in range(max_iterations):
        held = np.flatnonzero(at_lower | at_upper)
        fixed = np.concatenate([known, held])
        values = np.concatenate([Y[:, 0], np.where(at_lower[held], lower[held], upper[held])])
        Z, mu = solve(Q, B, fixed, values[:, None], Aeq, Beq)
        z = Z[:, 0]
        g = Q @ z + B[:, 0] + Aeq.T @ mu[:, 0]
        free = ~(is_known | at_lower | at_upper)
        # a multiplier of exactly 0 keeps its bound (releasing it changes nothing but the active set)
        new_lower = (at_lower & (g >= 0)) | (free & (z < lower))
        new_upper = (at_upper & (g <= 0)) | (free & (z > upper))
        if np.array_equal(new_lower, at_lower) and np.array_equal(new_upper, at_upper):
            return z
        changing = int((new_lower != at_lower).sum() + (new_upper != at_upper).sum())
        at_lower, at_upper = new_lower, new_upper
    raise RuntimeError(f"quadratic_program did not converge in {max_iterations} iterations "
                       f"({changing} bounds were still changing); raise max_iterations")
