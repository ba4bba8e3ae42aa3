import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # an angle: the same at every scale
def gaussian_curvature(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    r"""Integrated Gaussian curvature at every vertex: the angle defect.

    .. math:: K_i = 2\pi - \sum_{f \ni i} \theta_i^f

    where :math:`\theta_i^f` is the corner angle of face *f* at vertex *i*
    (Meyer, Desbrun, Schröder and Barr 2003, "Discrete differential-geometry
    operators for triangulated 2-manifolds"). The value is an *integral* of
    curvature over a neighbourhood of the vertex, not curvature itself.

    Pointwise curvature: divide by the area that the vertex stands for, the
    mixed Voronoi area of :func:`mass_matrix` (Meyer 2003)::

        k = gaussian_curvature(V, F) / mass_matrix(V, F, "voronoi").diagonal()

    On a sphere of radius r this gives about ``1 / r**2``.

    Gauss-Bonnet: on a closed mesh the values sum to ``2 * pi * chi`` exactly
    (up to rounding), where ``chi = #V - #E + #F`` (4 pi for a sphere-like mesh).

    Boundary vertices: libigl subtracts the angle sum from ``2 pi`` at every
    vertex, including boundary vertices, where the geometric quantity would be
    the geodesic curvature of the boundary, ``pi - sum``. There the value is
    therefore ``pi`` too large (a vertex on a straight edge of a flat grid gets
    ``pi``, a corner ``3 pi / 2``) and is not a curvature: mask boundary
    vertices before plotting. A vertex that belongs to no face gets ``2 pi``.

    Parameters
    ----------
    V : (n, 3) array_like of float
        Vertex positions.
    F : (m, 3) array_like of int
        Triangles, 0-based indices into ``V``.

    Returns
    -------
    K : (n,) float64
        Angle defect at each vertex, in radians.
    """
    V, F = _validate.surface_cached(V, F)
    return igl.gaussian_curvature(V, F)
