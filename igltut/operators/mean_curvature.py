import numpy as np
from numpy.typing import ArrayLike

from .. import _validate
from .mean_curvature_normal import mean_curvature_normal
from .vertex_normals import vertex_normals


@_validate.scale_normalized(-1, finite=False)  # a curvature: 1 / length
def mean_curvature(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    r"""Signed mean curvature ``H = (k1 + k2) / 2`` at every vertex.

    .. math:: H_i = \tfrac12 \, H\!N_i \cdot n_i

    with ``HN`` from :func:`mean_curvature_normal` (``-M^{-1} L V``, Meyer et
    al. 2003) and ``n`` the angle-weighted vertex normals. Projecting on the
    normal (rather than taking ``|HN| / 2`` as the libigl tutorial does) keeps
    the sign and drops the small tangential error of irregular meshes.

    Sign: positive where the surface bends away from its normal, so a sphere
    with outward (counter-clockwise seen from outside) faces has
    ``H = +1 / r``, the same sign convention as :func:`principal_curvature`.
    Reversing the faces' orientation flips the sign. Values at boundary
    vertices are not mean curvatures; vertices in no face get NaN.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        No triangle may be thinner than 1e-6 (height over longest edge), as
        for :func:`cotangent_laplacian`.

    Returns
    -------
    H : (n,) float64
    """
    V, F = _validate.surface_cached(V, F)
    HN = mean_curvature_normal(V, F)
    N = vertex_normals(V, F)
    H = 0.5 * np.einsum("ij,ij->i", HN, N)
    _validate.finite_result(H, "mean_curvature", rows=np.bincount(F.ravel(), minlength=len(V)) > 0)
    return H
