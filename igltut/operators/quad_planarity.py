import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # a ratio of lengths
def quad_planarity(V: ArrayLike, Q: ArrayLike) -> np.ndarray:
    r"""Non-planarity of each quad: the distance between its diagonals over their mean length.

    For a quad ``(a, b, c, d)`` the diagonals are the segments ``ac`` and
    ``bd``; they meet exactly when the four corners lie in one plane, so

    .. math:: p = \frac{\operatorname{dist}(ac, bd)}{\tfrac12 (|ac| + |bd|)}

    is 0 for a planar quad and grows with the twist; it does not change
    with scale. It is the absolute value of libigl's ``quad_planarity``,
    which is signed (the sign tells the direction of the twist) and returns
    0.5 for a quad with parallel diagonals.

    Parameters
    ----------
    V : (n, 3) array_like of float
    Q : (m, 4) array_like of int
        Quads, four distinct corners each, in cyclic order.

    Returns
    -------
    p : (m,) float64, >= 0
    """
    V, Q = _validate.quads(V, Q)
    return np.abs(igl.quad_planarity(V, Q))
