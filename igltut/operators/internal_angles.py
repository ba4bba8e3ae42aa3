import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # angles: the same at every scale
def internal_angles(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    r"""The three corner angles of every triangle, in radians.

    .. math:: \theta_0 = \arccos\frac{(v_1 - v_0)\cdot(v_2 - v_0)}{\|v_1 - v_0\|\,\|v_2 - v_0\|}

    and likewise at corners 1 and 2 (libigl's ``internal_angles``, which uses
    the law of cosines on the edge lengths). They add up to ``pi`` in every
    triangle; an equilateral triangle has ``pi / 3`` at each corner.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    (m, 3) float64
        Column ``k`` is the angle at corner ``F[:, k]``.
    """
    V, F = _validate.surface_cached(V, F)
    return np.asarray(igl.internal_angles(V, F), dtype=np.float64)
