import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate


def winding_number(V: ArrayLike, F: ArrayLike, points: ArrayLike, exact: bool = True) -> np.ndarray:
    r"""The generalized winding number of a triangle mesh at query points.

    .. math:: w(p) = \frac{1}{4\pi} \sum_{f \in F} \Omega_f(p) ,

    the signed solid angles :math:`\Omega_f` that the triangles subtend at
    ``p``, each computed in closed form (Van Oosterom and Strackee 1983),
    divided by the full sphere's :math:`4\pi`. For a closed, outward
    oriented surface this is 1 inside and 0 outside (k inside a region
    wrapped k times); for a surface with holes it varies smoothly between
    them, and thresholding it at 1/2 still separates inside from outside
    robustly (Jacobson, Kavan and Sorkine-Hornung 2013, "Robust
    inside-outside segmentation using generalized winding numbers"). On the
    surface itself it jumps and is not defined. libigl's hierarchical
    evaluation (``igl.winding_number``) replaces far-away parts of the mesh
    by their boundary, which is exact for closed parts. ``exact=False``
    uses libigl's fast winding number instead (Barill et al. 2018, "Fast
    winding numbers for soups and clouds"): far-away triangles are lumped
    into dipole expansions, about 5 times faster for 30,000 points, with
    errors of about 0.005 (harmless for a threshold at 1/2).

    The value has no unit: it does not change when ``V`` and ``points``
    move by the same similarity (a scaling by a negative number, a
    reflection, flips its sign).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles, oriented (open, non-manifold and degenerate faces are fine).
    points : (k, 3) array_like of float
        Query points.
    exact : bool
        Sum every triangle's solid angle (default) or use the fast
        approximation.

    Returns
    -------
    w : (k,) float64
    """
    import igl

    V, F = _validate.mesh(V, F)
    Q = _validate.query_points(points, "points")
    e = _validate.exponent(np.concatenate([V.ravel(), Q.ravel()]))
    exact = _validate.boolean(exact, "exact")
    wn = igl.winding_number if exact else igl.fast_winding_number
    work = len(Q) * len(F) / 1000 if exact else len(Q) + len(F)  # the exact sum visits every face
    w = _child.call("winding_number", wn, np.ldexp(V, -e), F, np.ldexp(Q, -e), long=work >= 200_000)
    w = np.ascontiguousarray(w, dtype=np.float64)
    _validate.finite_result(w, "winding_number", why="a query point is on a corner of the mesh")
    return w
