import igl
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(1)  # a length
def average_edge_length(V: ArrayLike, F: ArrayLike) -> float:
    """Mean length of the mesh's edges.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    float
        The mean of ``|v_i - v_j|`` over the undirected edges ``{i, j}``, each
        edge counted once even when two faces share it (libigl's
        ``avg_edge_length``). A common length scale, for example to size
        arrows or a time step.
    """
    V, F = _validate.surface_cached(V, F)
    return float(igl.avg_edge_length(V, F))
