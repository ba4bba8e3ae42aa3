import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate

_WEIGHTING = {
    "angle": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE,
    "area": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA,
    "uniform": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_UNIFORM,
}


@_validate.scale_normalized(0, finite=False)  # unit vectors; NaN in no face
def vertex_normals(V: ArrayLike, F: ArrayLike, weighting: str = "angle") -> np.ndarray:
    """Unit normal at every vertex: a weighted average of the adjacent face normals.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    weighting : {"angle", "area", "uniform"}
        Weight of each face: its corner angle at the vertex (Thürmer and
        Wüthrich 1998, the default), its area, or 1.

    Returns
    -------
    (n, 3) float64
        Unit vectors on the counter-clockwise side of the faces (outwards for
        a consistently oriented closed mesh). A vertex that belongs to no face
        gets NaN.
    """
    V, F = _validate.surface_cached(V, F)
    _validate.choice(weighting, "weighting", tuple(_WEIGHTING))
    N = igl.per_vertex_normals(V, F, _WEIGHTING[weighting])
    _validate.finite_result(N, "vertex_normals (of V, F)", rows=np.bincount(F.ravel(), minlength=len(V)) > 0,
                            why="the faces around that vertex have normals that cancel out "
                                "(inconsistently oriented or folded faces)")
    return N
