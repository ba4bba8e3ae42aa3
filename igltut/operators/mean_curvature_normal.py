import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate
from .mass_matrix import vertex_areas


@_validate.scale_normalized(-1, finite=False)  # a curvature: 1 / length
def mean_curvature_normal(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    r"""Mean curvature normal at every vertex, ``-M^{-1} L V``.

    The Laplace-Beltrami operator applied to the position is
    :math:`\Delta x = -2 H n`, so with libigl's negative semi-definite
    cotangent Laplacian ``L`` and the mixed Voronoi mass matrix ``M``

    .. math:: H\!N = -M^{-1} L V \approx 2 H n

    (Meyer, Desbrun, Schröder and Barr 2003). Its length is ``2 |H|``; on a
    sphere of radius r with outward normals it points outwards with length
    ``2 / r``. See :func:`mean_curvature` for the signed H itself.

    At boundary vertices the vector also contains the boundary's own
    curvature and is not a mean curvature. Rows of vertices in no face are NaN.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        No triangle may be thinner than 1e-6 (height over longest edge), as
        for :func:`cotangent_laplacian`.

    Returns
    -------
    HN : (n, 3) float64
    """
    V, F = _validate.surface_once(V, F, "mean_curvature_normal")  # with cotangents_defined, once per mesh
    L = igl.cotmatrix(V, F)
    area = vertex_areas(V, F, "voronoi")
    LV = L @ V
    HN = np.full_like(V, np.nan)
    np.divide(-LV, area[:, None], out=HN, where=area[:, None] > 0)
    _validate.finite_result(HN, "mean_curvature_normal", rows=area > 0)
    return HN
