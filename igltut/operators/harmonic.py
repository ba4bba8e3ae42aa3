import igl
import numpy as np

from .. import _validate


def harmonic(V, F, b, bc, k=1):
    r"""k-harmonic interpolation: smooth values on a mesh that take given values at some vertices.

    Finds the function ``u`` that equals ``bc`` at the vertices ``b`` and
    minimises the discrete k-harmonic energy elsewhere, i.e. solves

    .. math:: (-M^{-1} L)^k\, u = 0 \ \text{at the free vertices}, \qquad u_b = \text{bc},

    with ``L`` the cotangent Laplacian and ``M`` the Voronoi mass matrix. For
    k = 1 this is the Laplace equation (a harmonic function: each value is a
    cotangent-weighted average of its neighbours, and a linear function on a
    flat mesh is reproduced exactly); k = 2 minimises the Laplacian energy
    :math:`\int (\Delta u)^2` (biharmonic: smooth also across the fixed
    region, Botsch & Kobbelt 2004; Jacobson et al. 2010, "Mixed finite
    elements for variational surface modeling"); larger k give ever smoother
    falloff. Applied to the three coordinates of a displacement, it is a
    deformation field: ``V + harmonic(V, F, b, D_b, k)`` follows handles moved
    by ``D_b``.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    b : (p,) array_like of int
        Indices of the fixed vertices, each once, at least one in every
        connected piece of the mesh (else the values there are not determined).
    bc : (p,) or (p, d) array_like of float
        Their values (d functions at once for a 2-D ``bc``).
    k : int, >= 1
        Power of the Laplacian (1 harmonic, 2 biharmonic, 3 triharmonic, ...).

    Returns
    -------
    u : (n,) or (n, d) float64
        The interpolating function, of the same number of columns as ``bc``;
        ``u[b] == bc``.
    """
    V, F = _validate.surface(V, F)
    b = _validate.distinct_vertex_ids(b, len(V), "b")
    bc = _validate.finite_matrix(bc, "bc", rows=len(b), ndim=(1, 2))
    k = _validate.integer(k, "k", 1)
    _validate.positive_areas(V, F, "harmonic")  # the mass matrix is inverted
    _validate.anchored_components(F, len(V), b, "harmonic")
    one = bc.ndim == 1
    u = igl.harmonic(V, F, b, bc[:, None] if one else bc, k)
    u = np.ascontiguousarray(u)
    return u[:, 0] if one else u
