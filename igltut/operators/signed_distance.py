import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate

_SIGNS = {"winding": igl.SIGNED_DISTANCE_TYPE_WINDING_NUMBER,
          "pseudonormal": igl.SIGNED_DISTANCE_TYPE_PSEUDONORMAL}


def signed_distance(points: ArrayLike, V: ArrayLike, F: ArrayLike,
                    sign: str = "winding") -> tuple[np.ndarray, np.ndarray]:
    r"""Distance from each point to a triangle mesh, negative inside.

    The unsigned part is the distance to the closest point of the surface,
    :math:`d(p) = \min_{x \in M} |p - x|`, found with an AABB tree. The sign
    says which side of the surface the point is on:

    - ``"winding"``: negative where the generalized winding number
      :math:`w(p) = \frac{1}{4\pi}\sum_f \Omega_f(p)` (the solid angles of
      the faces seen from ``p``) has :math:`|w| > 1/2` (Jacobson et al. 2013,
      "Robust inside-outside segmentation using generalized winding
      numbers"). Works for open, non-manifold and self-intersecting meshes;
      blind to orientation (an inside-out mesh has the same inside).
    - ``"pseudonormal"``: the sign of :math:`(p - c)\cdot n` with ``c`` the
      closest point and ``n`` the angle-weighted pseudonormal of the face,
      edge or vertex that ``c`` lies on (Bærentzen & Aanæs 2005, "Signed
      distance computation using the angle weighted pseudonormal"). Fast,
      and exact for a closed, consistently oriented, edge-manifold mesh,
      which it requires here; it follows the orientation.

    On a closed, outward-oriented mesh both give the same values. libigl's
    ``signed_distance`` multiplies the distance by :math:`1 - 2|w|` in winding
    mode, which shrinks distances near holes of an open mesh; here the
    distance is always :math:`|p - c|`, only its sign comes from ``w``.
    Computed on coordinates divided by a power of two near their size, so
    any size from 1e-150 to 1e150 works.

    Parameters
    ----------
    points : (k, 3) array_like of float
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    sign : {"winding", "pseudonormal"}

    Returns
    -------
    distances : (k,) float64
        Signed distances, negative inside.
    closest_points : (k, 3) float64
        The closest point of the surface to each point.
    """
    points = _validate.query_points(points)
    V, F = _validate.surface(V, F)
    sign = _validate.choice(sign, "sign", tuple(_SIGNS))
    if sign == "pseudonormal":
        _validate.oriented_manifold(F, closed=True)
    e = _validate.exponent(np.concatenate([V.reshape(-1), points.reshape(-1)]))
    P, U = np.ldexp(points, -e), np.ldexp(V, -e)
    S, _, C, _ = _child.call("signed_distance", igl.signed_distance, P, U, F, _SIGNS[sign],
                             long=len(P) + len(F) >= 200_000)
    d = np.linalg.norm(P - C, axis=1)
    d = np.where(S < 0, -d, d)
    _validate.finite_result(d, "signed_distance")
    return _validate.rescale(d, e, 1, "signed_distance"), _validate.rescale(C, e, 1, "signed_distance")
