import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # unit vectors
def face_normals(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    """Unit normal of every triangle.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    (m, 3) float64
        ``(v1 - v0) x (v2 - v0)`` normalised: it points to the side from which
        the corners ``v0, v1, v2`` appear counter-clockwise. A face of zero
        area gets ``(0, 0, 0)``.
    """
    V, F = _validate.surface_cached(V, F)
    return igl.per_face_normals(V, F, np.zeros(3))
