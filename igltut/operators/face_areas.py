import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(2)  # areas
def face_areas(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    """Area of every triangle.

    Parameters
    ----------
    V : (n, 3) array_like of float
        Vertex positions.
    F : (m, 3) array_like of int
        Triangles, 0-based indices into ``V``.

    Returns
    -------
    (m,) float64
        ``|(v1 - v0) x (v2 - v0)| / 2`` for each face (libigl's ``doublearea`` halved).
    """
    V, F = _validate.surface_cached(V, F)
    return igl.doublearea(V, F) / 2.0
