import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import splu

from .. import _progress, _validate

#: a round that moves no vertex by more than this (in units of the mesh's size) is a fixed point
FIXED_POINT = 1e-13


def _shape_up(V, Q, iterations, tolerance, report=lambda done, text: None):
    """libigl's planarize_quad_mesh iteration, vectorised, with the global matrix factorised once.

    Local step: centre each quad's corners and project them onto their best-fit plane (the
    two largest principal directions). Global step: the positions whose centred quads are
    closest to those projections, K x = sum_q N^T p_q with K = sum_q N^T N and N = I - 11^T/4
    on the quad's corners; K is the same for every round (factorised once here; libigl
    rebuilds a selection matrix of all vertices per quad and round, which makes it slow).
    K is singular only by translations (one per connected piece), which the projections do
    not see: one vertex per piece is held, and the mean is put back at the end, as libigl does.
    """
    n, m = len(V), len(Q)
    N = np.eye(4) - 0.25
    rows = np.repeat(Q, 4, axis=1).ravel()
    cols = np.tile(Q, (1, 4)).ravel()
    K = sp.csr_matrix((np.tile(N.ravel(), m), (rows, cols)), shape=(n, n))
    used = np.zeros(n, bool)
    used[Q.ravel()] = True
    _, piece = connected_components(K, directed=False)
    held = np.zeros(n, bool)
    held[~used] = True                                   # vertices of no quad stay where they are
    first = np.unique(piece[used], return_index=True)[1]
    held[np.flatnonzero(used)[first]] = True             # one vertex per piece fixes its translation
    free = np.flatnonzero(~held)
    solve = splu(K[free][:, free].tocsc()).solve
    X = V.copy()
    gather = sp.csr_matrix((np.ones(4 * m), (Q.ravel(), np.arange(4 * m))), shape=(n, 4 * m))[free]
    held_part = K[free][:, held] @ X[held]               # the held vertices never move
    size = float(np.abs(V).max()) or 1.0
    for done in range(iterations):
        if np.abs(igl.quad_planarity(X, Q)).max() < tolerance:
            break
        C = X[Q] - X[Q].mean(axis=1, keepdims=True)      # (m, 4, 3) centred corners
        normal = np.linalg.eigh(np.einsum("qci,qcj->qij", C, C))[1][:, :, 0]
        P = C - np.einsum("qc,qi->qci", np.einsum("qci,qi->qc", C, normal), normal)
        new = solve(gather @ (P - P.mean(axis=1, keepdims=True)).reshape(-1, 3) - held_part)
        moved = float(np.abs(new - X[free]).max()) if len(free) else 0.0
        X[free] = new
        report(done + 1, f"largest move {moved:.2g}")
        if moved <= FIXED_POINT * size:                  # a fixed point: further rounds change nothing
            break
    return X + (V.mean(axis=0) - X.mean(axis=0))


@_validate.scale_normalized(1)  # positions (the tolerance is a ratio of lengths: no unit)
def planarize_quad_mesh(V: ArrayLike, Q: ArrayLike, iterations: int = 100, tolerance: float = 0.005) -> np.ndarray:
    r"""Move the vertices of a quad mesh so that every quad becomes (nearly) planar.

    Each round fits, for every quad, the closest planar quad to its current
    corners (a local projection), then solves one sparse least-squares
    system for vertex positions that agree with those planar quads
    (a global step); it stops when the largest :func:`quad_planarity` falls
    below ``tolerance`` or after ``iterations`` rounds (Bouaziz, Deuss,
    Schwartzburg, Weise and Pauly 2012, "Shape-Up: shaping discrete geometry
    with projections"). It is libigl's ``planarize_quad_mesh`` (the same
    rounds, the same result to rounding), with the global system's matrix,
    which does not change between rounds, factorised once. Planar quads
    matter in architecture: a flat glass panel can only fill a planar quad.

    Parameters
    ----------
    V : (n, 3) array_like of float
    Q : (m, 4) array_like of int
    iterations : int, 1 <= iterations < 2**31
        At most this many rounds. The work stops early once the largest
        planarity is below ``tolerance``, or once a round moves no vertex by
        more than 1e-13 of the mesh's size (a fixed point: ``tolerance`` is
        then out of reach). It runs in chunks of rounds: the kernel's
        interrupt stops it within a chunk (about 0.2 s), and a call that runs
        longer than 1.5 s shows its progress.
    tolerance : float, > 0
        Target for the largest planarity (distance between diagonals over
        their mean length).

    Returns
    -------
    V_planar : (n, 3) float64
        Check the result with ``quad_planarity(V_planar, Q).max()``: when
        ``iterations`` run out first, it may stay above ``tolerance``. The
        mean of the vertices is that of ``V``.
    """
    V, Q = _validate.quads(V, Q)
    iterations = _validate.integer(iterations, "iterations", 1, 2**31 - 1, " (libigl keeps it in a C int)")
    tolerance = _validate.positive_float(tolerance, "tolerance")
    # each round is a few numpy calls, so the kernel's interrupt is heard between rounds, progress
    # is shown for long runs, and a fixed point (no vertex moving) ends the work early
    with _progress.Progress("planarize_quad_mesh", iterations) as bar:
        X = _shape_up(np.asarray(V, np.float64), np.asarray(Q, np.int64), iterations, tolerance, bar.update)
    return np.ascontiguousarray(X)
