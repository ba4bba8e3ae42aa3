import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike
from scipy.sparse.linalg import splu

from .. import _child, _validate
from . import _amg

_PIVOT_RATIO = 1e-12  # a pivot below this fraction of the largest counts as zero (singular)


def min_quad_with_fixed(Q: ArrayLike | sp.spmatrix, B: ArrayLike | None, known: ArrayLike, known_values: ArrayLike,
                        Aeq: ArrayLike | sp.spmatrix | None = None, Beq: ArrayLike | None = None) -> np.ndarray:
    r"""Minimise a quadratic energy with some values fixed and linear equality constraints.

    .. math::

        \min_z \; \tfrac12 z^\top Q z + z^\top B
        \quad\text{subject to}\quad z_{\text{known}} = y, \qquad A_{eq} z = B_{eq}.

    The known values are substituted, which leaves the free variables *u*
    with :math:`Q_{uu} z_u = -(B_u + Q_{uk} y)`; the equality constraints add
    Lagrange multipliers :math:`\mu`, giving the KKT system

    .. math::

        \begin{pmatrix} Q_{uu} & A_u^\top \\ A_u & 0 \end{pmatrix}
        \begin{pmatrix} z_u \\ \mu \end{pmatrix} =
        \begin{pmatrix} -B_u - Q_{uk} y \\ B_{eq} - A_k y \end{pmatrix},

    solved here by the Schur complement :math:`S = A_u Q_{uu}^{-1} A_u^\top`
    with one sparse Cholesky factorisation of :math:`Q_{uu}` (libigl's, the
    solver ``igl.min_quad_with_fixed`` uses; its result is checked, and any
    doubt is settled by SuperLU in symmetric mode with diagonal pivots,
    whose pivots show whether :math:`Q_{uu}` is positive definite: see
    ``positive_definite_solve``). See Nocedal & Wright, *Numerical Optimization*
    (2006), section 16.1; libigl's ``min_quad_with_fixed`` solves the same
    problem. Each column of ``B`` / ``known_values`` / ``Beq`` is an
    independent problem sharing the factorisation.

    Parameters
    ----------
    Q : (n, n) scipy.sparse matrix or array_like of float
        Symmetric. ``Q`` restricted to the free variables must be positive
        definite (a cotangent Laplacian ``-L`` with at least one known value
        per connected piece; the bi-Laplacian with enough known values).
    B : (n,) or (n, d) array_like of float, or None
        Linear term; None is zero.
    known : (k,) array_like of int
        Indices of the fixed variables (may be empty), each at most once.
    known_values : (k,) or (k, d) array_like of float
        Their values.
    Aeq : (m, n) scipy.sparse matrix or array_like of float, optional
    Beq : (m,) or (m, d) array_like of float, optional
        Linear equality constraints ``Aeq @ z = Beq`` (give both or neither).
        Redundant consistent rows are allowed.

    Returns
    -------
    z : (n,) or (n, d) float64
        2-D when ``known_values``, ``B`` or ``Beq`` is 2-D, else 1-D.

    Raises
    ------
    ValueError
        Bad shapes, non-finite values, a non-symmetric ``Q``; ``Q`` not
        positive definite on the free variables (the minimum does not exist
        or is not unique); constraints that contradict each other or the
        known values.
    """
    Q, B, known, Y, Aeq, Beq, columns = _validate.quadratic_problem(Q, B, known, known_values, Aeq, Beq)
    Z, _ = solve(Q, B, known, Y, Aeq, Beq)
    Z += 0.0  # -0.0 (from negating a zero right-hand side) prints as 0.0
    return Z if columns is not None else Z[:, 0]


def solve(Q, B, known, Y, Aeq, Beq):
    """Solve validated input (shapes as returned by ``_validate.quadratic_problem``); return ``(Z, mu)``.

    ``Z`` is (n, d); ``mu`` (m, d) are the multipliers of ``Aeq`` in
    ``Q Z + B + Aeq' mu = 0`` on the free rows.
    """
    n, d = B.shape
    free = np.ones(n, dtype=bool)
    free[known] = False
    Z = np.empty((n, d))
    Z[known] = Y
    Au, Ak = Aeq[:, free], Aeq[:, known]
    c = Beq - Ak @ Y
    if not free.any():
        mu = np.zeros((Aeq.shape[0], d))
        _check_consistent(Aeq @ Z - Beq, Aeq, Z, Beq)
        return Z, mu
    Qf = Q[free]
    rhs = -(B[free] + Qf[:, known] @ Y)
    Au = Au.tocsc()
    # every solve with Q_uu at once: the right-hand sides, then Q_uu^-1 A_u' for the Schur complement
    solved = positive_definite_solve(Qf[:, free], np.hstack([rhs, Au.T.toarray()]))
    X, W = solved[:, :d], solved[:, d:]   # W = Q_uu^-1 A_u', (n_free, m)
    if Aeq.shape[0] == 0:
        Z[free] = X
        return Z, np.zeros((0, d))
    S = np.atleast_2d(Au @ W)
    mu = np.linalg.lstsq(S, Au @ X - c, rcond=None)[0]  # lstsq: redundant rows are fine
    Z[free] = X - W @ mu
    _check_consistent(Au @ Z[free] - c, Aeq, Z, Beq)
    return Z, mu


_NOT_POSITIVE_DEFINITE = (
    "Q is not positive definite on the free variables (the minimum does not exist or is not "
    "unique): fix more values (a Laplacian needs a known value in every connected piece) or "
    "check the sign of Q (libigl's cotangent Laplacian L is negative semi-definite: use -L)"
)
_PROBE_RATIO = 1e10  # a probe with r'A^-1 r / r'r above this over max diag(A): let the pivots decide
_RESIDUAL = 1e-9     # relative residual a solve must reach, else the pivots decide


def positive_definite_solve(A, rhs):
    """``A^-1 rhs`` for a symmetric sparse ``A`` (k, k) and rhs (k, c), raising ValueError unless A is positive definite.

    Fast path: libigl's ``min_quad_with_fixed`` with nothing known and no
    constraints, i.e. one sparse Cholesky factorisation (Eigen's
    SimplicialLLT) of ``A``; libigl raises when a pivot is not positive.
    A Cholesky factorisation of a singular ``A`` can still succeed on
    rounding-level pivots, and then returns huge values, so the result is
    checked: it must be finite, solve ``A x = rhs`` to a relative residual
    of 1e-9, and an extra fixed pseudo-random probe column ``r`` must give
    ``r' A^-1 r / r' r`` positive and below 1e10 / max diag(A) (a singular
    or nearly singular ``A`` gives a huge or non-positive value). If libigl
    fails or any check fails, the answer is recomputed by
    :func:`positive_definite_factor`, whose pivots decide (and raise the
    clear error). A diagonal ``A`` is solved by division (exactly). From
    :data:`igltut.operators._amg.FROM` rows, AMG-preconditioned conjugate
    gradients replace libigl's factorisation (the same checks; the probe to
    a relative residual of 1e-6).
    """
    k = A.shape[0]
    A = sp.csc_matrix(A)
    diagonal = A.diagonal()
    if A.count_nonzero() == np.count_nonzero(diagonal):  # a diagonal A: division is exact
        if diagonal.min() <= _PIVOT_RATIO * np.abs(diagonal).max():
            raise ValueError(_NOT_POSITIVE_DEFINITE)
        return rhs / diagonal[:, None]
    probe = np.random.default_rng(12345).standard_normal(k)
    B = -np.column_stack([rhs, probe])
    # large: AMG-CG (igltut/operators/_amg.py), checked below like libigl's; the probe needs few digits
    X = _amg.solve(A, -B, "min_quad_with_fixed", tolerance=[_amg.TOLERANCE] * rhs.shape[1] + [1e-6]) \
        if _amg.used(k) else None
    if X is None:  # small, or CG gave up
        try:
            X = _child.call("min_quad_with_fixed", igl.min_quad_with_fixed, A, B, np.zeros(0, dtype=np.int64),
                            np.zeros((0, B.shape[1])), sp.csc_matrix((0, k)), np.zeros((0, B.shape[1])), True,
                            long=k >= _child.SOLVE_FROM)
        except RuntimeError:  # "Optimization failed": a pivot of the Cholesky factorisation was not positive
            X = None
    if X is not None and np.isfinite(X).all():
        quotient = probe @ X[:, -1] / (probe @ probe)
        X = X[:, :-1]
        scale = abs(A).max() * np.abs(X).max(initial=0) + np.abs(rhs).max(initial=0)
        residual = np.abs(A @ X - rhs).max(initial=0)
        if 0 < quotient * diagonal.max() < _PROBE_RATIO and residual <= _RESIDUAL * scale:
            return X
    return _child.call("min_quad_with_fixed", _factor_and_solve, A, rhs, long=k >= _child.SOLVE_FROM)


def _factor_and_solve(A, rhs):
    return positive_definite_factor(A).solve(rhs)


def positive_definite_factor(A):
    """Factor a symmetric sparse matrix, raising ValueError unless it is positive definite.

    SuperLU in symmetric mode with a zero pivot threshold keeps the diagonal
    pivots (the same permutation of rows and columns), so ``U``'s diagonal
    holds the pivots of an LDL' factorisation: by Sylvester's law of inertia
    they are all positive exactly when ``A`` is positive definite.
    """
    error = ValueError(_NOT_POSITIVE_DEFINITE)
    try:
        factor = splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                      options={"SymmetricMode": True})
    except RuntimeError:  # "Factor is exactly singular"
        raise error from None
    pivots = factor.U.diagonal()
    if not np.array_equal(factor.perm_r, factor.perm_c) or pivots.min() <= _PIVOT_RATIO * np.abs(pivots).max():
        raise error
    return factor


def _check_consistent(residual, Aeq, Z, Beq):
    scale = abs(Aeq).max() * np.abs(Z).max() + np.abs(Beq).max() if Aeq.nnz else 1.0
    if residual.size and np.abs(residual).max() > 1e-9 * max(scale, 1e-300):
        raise ValueError(
            f"the constraints contradict each other or the known values: Aeq z = Beq cannot hold "
            f"(max residual {np.abs(residual).max():.3g} after the best fit)"
        )
