import igl
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla
from numpy.typing import ArrayLike

from .. import _child, _progress, _validate

MAX_ITERATIONS = 100  # active-set rounds per weight (measured: up to 27 on hand.mesh at tolerance 1e-6)


@_validate.scale_normalized(0)  # weights have no unit; the energy's scale does not move its minimiser
def bounded_biharmonic_weights(V: ArrayLike, elements: ArrayLike, handles: ArrayLike, handle_values: ArrayLike,
                               tolerance: float = 1e-6) -> np.ndarray:
    r"""Bounded biharmonic weights (BBW): smooth skinning weights in [0, 1] that interpolate the handles.

    One weight function per column of ``handle_values``. Each minimises the
    discrete Laplacian energy (the squared Laplacian integrated over the
    shape) under bounds, taking the given values at the handle vertices:

    .. math:: \min_{w_j} \tfrac12 w_j^T L^T M^{-1} L\, w_j \quad \text{s.t.}\quad
              w_j(\text{handles}) = \text{handle\_values}_{:,j}, \qquad 0 \le w_j \le 1,

    with ``L`` the cotangent Laplacian and ``M`` the lumped mass matrix of
    the triangles or tetrahedra. Then the rows are divided by their sums,
    so the weights form a partition of unity (Jacobson, Baran, Popović,
    Sorkine, "Bounded biharmonic weights for real-time deformation", ACM TOG
    30(4), SIGGRAPH 2011; the paper's optional partition-of-unity
    constraint is replaced by this normalisation, as in libigl's tutorial).
    On a volume mesh (tetrahedra) the weights fall off through the interior,
    so a bone influences what is near it in space, not along the surface.

    Each bounded problem is solved exactly by a primal-dual active-set
    method (Hintermüller, Ito, Kunisch, SIAM J. Optim. 13(3), 2002): solve
    with the current active bounds as equalities, activate the bounds the
    solution breaks, release those whose multiplier has the wrong sign,
    until the sets repeat. The first solve is shared by all weights; after
    it each weight only solves on its own support.

    Parameters
    ----------
    V : (n, 3) array_like of float
    elements : (m, 3) or (m, 4) array_like of int
        Triangles or tetrahedra, none flat; every vertex in one.
    handles : (p,) array_like of int
        The vertices with prescribed weights (e.g. those on the bones, from
        ``igl.boundary_conditions``), each once.
    handle_values : (p, k) array_like of float
        Their weights: in [0, 1], each row summing to 1, each column 1 at
        some handle vertex.
    tolerance : float in (0, 0.01]
        When the active-set iteration stops: when no value breaks a bound by
        more than ``tolerance`` and no active bound's multiplier has the wrong
        sign by more than ``tolerance`` times the size of the gradient. The
        values left within ``tolerance`` outside [0, 1] are then clipped.
        (The weights are nearly 0 over wide regions where the multipliers are
        nearly 0 too, so an exact rule would keep swapping vertices whose
        weights are -1e-7.)

    Returns
    -------
    W : (n, k) float64
        Rows summing to 1, values in [0, 1], ``W[handles] == handle_values``.

    Notes
    -----
    ``W`` does not change when the shape is moved, rotated or scaled (the
    energy is multiplied by a power of the scale). libigl's ``igl.bbw``
    (2.6.3) solves the same problem with an active-set loop that, on
    hand.mesh with its tutorial's 8 iterations, stops with weights in
    -0.005..1.004 and rows summing to 0.96..1.56; see bench/.
    """
    V, E = _validate.simplices(V, elements)
    b = _validate.distinct_vertex_ids(handles, len(V), "handles")
    bc = _validate.handle_weights(handle_values, len(b))
    tolerance = _validate.number_in(tolerance, "tolerance", 1e-12, 1e-2)
    if len(b) == len(V):
        return bc.copy()
    L = igl.cotmatrix(V, E)
    mass = igl.massmatrix(V, E, igl.MASSMATRIX_TYPE_BARYCENTRIC).diagonal()
    _validate.finite_result(L, "bounded_biharmonic_weights", why="an element is too thin for cotangent weights")
    Q = (L.T @ sp.diags(1.0 / mass) @ L).tocsr()
    Q = 0.5 * (Q + Q.T)
    free = np.setdiff1d(np.arange(len(V)), b)
    Qff = Q[free][:, free].tocsc()
    Qfb = Q[free][:, b]
    first = _solve(Qff, -(Qfb @ bc))                    # the unbounded biharmonic weights, all at once
    W = np.empty((len(V), bc.shape[1]))
    W[b] = bc
    with _progress.Progress("bounded_biharmonic_weights", bc.shape[1], "weights") as bar:
        for j in range(bc.shape[1]):
            W[free, j] = _bounded(Qff, Qfb @ bc[:, j], first[:, j], j, tolerance)
            bar.update(j + 1)
    sums = W.sum(axis=1)
    if (sums <= 1e-12).any():
        i = int(np.argmin(sums))
        raise ValueError(f"bounded_biharmonic_weights: every weight is 0 at vertex {i} (a piece of the mesh "
                         "with no handle?): give every connected piece a handle")
    return W / sums[:, None]


def _solve(A, rhs):
    """A^-1 rhs for a symmetric positive definite sparse A: SuperLU with a symmetric ordering and
    diagonal pivots (measured on hand.mesh: a quarter of the time and half the fill of the default),
    in a child process from a quarter of igltut._child.SOLVE_FROM rows on (a bi-Laplacian; the
    kernel's interrupt stops it)."""
    return _child.call("bounded_biharmonic_weights", _factor_and_solve, A, rhs,
                       long=A.shape[0] >= _child.SOLVE_FROM // 4)


def _factor_and_solve(A, rhs):
    lu = sla.splu(A.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))
    return lu.solve(rhs)


def _bounded(Q, g, x, column, tolerance):
    """min 1/2 x^T Q x + g^T x with 0 <= x <= 1, from the unbounded minimiser x (primal-dual active set)."""
    lower = x < 0
    upper = x > 1
    scale = np.abs(g).max()   # the size of the multipliers (the gradient at x = 0)
    for _ in range(MAX_ITERATIONS):
        active = lower | upper
        inactive = np.flatnonzero(~active)
        x = np.where(upper, 1.0, 0.0)
        if inactive.size:
            rhs = -(g[inactive] + Q[inactive][:, np.flatnonzero(upper)] @ np.ones(int(upper.sum())))
            x[inactive] = _solve(Q[inactive][:, inactive], rhs)
        gradient = Q @ x + g                               # the multipliers of the active bounds
        slack = tolerance * scale
        new_lower = (~active & (x < -tolerance)) | (lower & (gradient >= -slack))
        new_upper = (~active & (x > 1 + tolerance)) | (upper & (gradient <= slack))
        if np.array_equal(new_lower, lower) and np.array_equal(new_upper, upper):
            return np.clip(x, 0.0, 1.0)   # what is left outside [0, 1] is within the tolerance
        lower, upper = new_lower, new_upper
    raise RuntimeError(f"bounded_biharmonic_weights: the active set of weight {column} did not settle in "
                       f"{MAX_ITERATIONS} rounds")
