import igl
import numpy as np

from .. import _validate


@_validate.scale_normalized(1)  # positions (the tolerance is a ratio of lengths: no unit)
def planarize_quad_mesh(V, Q, iterations=100, tolerance=0.005):
    r"""Move the vertices of a quad mesh so that every quad becomes (nearly) planar.

    Each round fits, for every quad, the closest planar quad to its current
    corners (a local projection), then solves one sparse least-squares
    system for vertex positions that agree with those planar quads while
    staying close to the current positions (a global step); it stops when
    the largest :func:`quad_planarity` falls below ``tolerance`` or after
    ``iterations`` rounds (Bouaziz, Deuss, Schwartzburg, Weise and Pauly
    2012, "Shape-Up: shaping discrete geometry with projections"; libigl's
    ``planarize_quad_mesh``). Planar quads matter in architecture: a flat
    glass panel can only fill a planar quad.

    Parameters
    ----------
    V : (n, 3) array_like of float
    Q : (m, 4) array_like of int
    iterations : int, 1 <= iterations < 2**31
    tolerance : float, > 0
        Target for the largest planarity (distance between diagonals over
        their mean length).

    Returns
    -------
    V_planar : (n, 3) float64
        Check the result with ``quad_planarity(V_planar, Q).max()``: when
        ``iterations`` run out first, it may stay above ``tolerance``.
    """
    V, Q = _validate.quads(V, Q)
    iterations = _validate.integer(iterations, "iterations", 1, 2**31 - 1, " (libigl keeps it in a C int)")
    tolerance = _validate.positive_float(tolerance, "tolerance")
    return np.ascontiguousarray(igl.planarize_quad_mesh(V, Q, iterations, tolerance))
