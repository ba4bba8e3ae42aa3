from typing import NamedTuple

import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate


class PrincipalCurvature(NamedTuple):
    """Result of :func:`principal_curvature`; unpacks as ``d1, d2, k1, k2, bad``."""

    d1: np.ndarray
    """(n, 3) float64: unit direction of maximal curvature ``k1``."""
    d2: np.ndarray
    """(n, 3) float64: unit direction of minimal curvature ``k2``."""
    k1: np.ndarray
    """(n,) float64: maximal principal curvature, ``k1 >= k2``."""
    k2: np.ndarray
    """(n,) float64: minimal principal curvature."""
    bad: np.ndarray
    """(b,) int64: sorted vertices where the fit failed (their values are 0)."""


@_validate.scale_normalized((0, 0, -1, -1, None))  # unit directions, curvatures, indices
def principal_curvature(V: ArrayLike, F: ArrayLike, radius: int = 5) -> PrincipalCurvature:
    r"""Principal curvatures and directions by local quadric fitting.

    Around each vertex libigl gathers a neighbourhood (``radius`` rings of
    neighbours), fits a quadratic height function over the tangent plane and
    reads the curvatures off its second fundamental form (Panozzo, Puppo and
    Rocca 2010, "Efficient multi-scale curvature and crease estimation").

    Ordering, checked on libigl 2.6.3: ``k1 >= k2`` at every vertex, so
    ``k1``/``d1`` are the *maximal* and ``k2``/``d2`` the *minimal* curvature
    and direction. Sign: positive where the surface bends away from the
    normal of counter-clockwise faces, so a sphere with outward faces has
    ``k1 = k2 = +1 / r``; reversing the orientation flips the signs.
    ``(k1 + k2) / 2`` approximates :func:`mean_curvature`, ``k1 * k2`` the
    pointwise Gaussian curvature.

    libigl 2.6 returns five values (the libigl tutorial unpacks four and
    fails); here they come as a named tuple.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Every face must have a positive area, and the faces around each
        vertex must not have normals that cancel out (inconsistently oriented
        or folded faces): libigl 2.6.3 can crash on either, so both raise
        ``ValueError`` here.
    radius : int, 2 <= radius <= 2**31 - 1
        Size of the neighbourhood, in rings of vertices. libigl silently
        replaces values below 2 by 2 (printing a warning), so they are
        rejected here; it keeps the radius in a C ``int`` (2**31 wraps to a
        negative number and gives zeros, larger values a binding error), so
        larger values are rejected too. Any radius beyond the number of rings
        of the mesh gives the same result as that number.

    Returns
    -------
    PrincipalCurvature
        ``d1, d2`` (n, 3), ``k1, k2`` (n,), ``bad`` (b,) int64: vertices
        whose neighbourhood was too small to fit (tiny meshes, vertices in no
        face); their curvatures and directions are 0.
    """
    V, F = _validate.surface_cached(V, F)
    radius = _validate.integer(radius, "radius", 2, 2**31 - 1, " (libigl keeps it in a C int)")
    # libigl 2.6.3 segfaults where its vertex normals are NaN (found by fuzzing)
    _validate.positive_areas_once(V, F, "principal_curvature", normals=True)  # with vertex_normals_defined
    d1, d2, k1, k2, bad = _child.call("principal_curvature", igl.principal_curvature, V, F, radius=radius,
                                      long=len(V) >= 10_000)  # about half a second here
    return PrincipalCurvature(d1, d2, k1, k2, np.array(sorted(bad), dtype=np.int64))
