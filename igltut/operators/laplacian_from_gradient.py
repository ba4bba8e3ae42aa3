import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # (1 / length)**2 times areas: the same at every scale
def laplacian_from_gradient(V: ArrayLike, F: ArrayLike) -> sp.csc_matrix:
    r"""The cotangent Laplacian assembled from the gradient: ``-G^T T G``.

    ``G`` is :func:`gradient` and ``T`` the (3 m, 3 m) diagonal matrix of face
    areas, repeated for the x, y and z blocks. For piecewise-linear ``u``,
    ``u^T (G^T T G) u = \int |\nabla u|^2`` (the Dirichlet energy), whose
    matrix is minus the cotangent Laplacian; so this equals
    :func:`cotangent_laplacian` up to rounding (Jacobson 2013, PhD thesis,
    "Algorithms and interfaces for real-time deformation of 2D and 3D
    shapes"; Pinkall and Polthier 1993).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Every face must have a positive area (the gradient divides by it).

    Returns
    -------
    L : (n, n) scipy.sparse.csc_matrix of float64
    """
    V, F = _validate.surface_cached(V, F)
    _validate.positive_areas_once(V, F, "laplacian_from_gradient")
    G = igl.grad(V, F)
    area = igl.doublearea(V, F) / 2.0
    T = sp.diags(np.tile(area, 3))
    return sp.csc_matrix(-(G.T @ T @ G))
