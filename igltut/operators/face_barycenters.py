import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(1)  # positions
def face_barycenters(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    """Centroid of every triangle.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    (m, 3) float64
        ``(v0 + v1 + v2) / 3`` for each face.
    """
    V, F = _validate.surface_cached(V, F)
    return igl.barycenter(V, F)
