import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # unit vectors
def corner_normals(V: ArrayLike, F: ArrayLike, crease_angle: float = 20.0) -> np.ndarray:
    r"""Unit normal at every corner of every face, smooth across gentle edges and sharp across creases.

    Corner ``j`` of face ``f`` sits at vertex ``v = F[f, j]``. Its normal is
    the area-weighted average of the unit normals ``n_g`` of the faces ``g``
    around ``v`` whose normal is within ``crease_angle`` degrees of ``n_f``,

    .. math:: N_{fj} = \frac{\sum_{g \ni v,\ n_g \cdot n_f \ge \cos\theta} A_g n_g}
                            {\bigl\|\sum_{g \ni v,\ n_g \cdot n_f \ge \cos\theta} A_g n_g\bigr\|},

    so one vertex gets as many normals as there are smooth sheets meeting
    there: a renderer that interpolates them shades a crease sharply and the
    rest smoothly. The face ``f`` itself always counts, so
    ``crease_angle=0`` gives the face normals at its three corners and
    ``crease_angle=180`` the area-weighted vertex normals at every corner.
    This is libigl's ``per_corner_normals`` (the C++ tutorial's section 201;
    Botsch et al. 2010, "Polygon Mesh Processing", section 3.2) computed in
    numpy: libigl 2.6.3 returns a flat (3m, 3) array, at a threshold of 0
    returns zero rows for some corners instead of the face normal, and leaves
    out a face exactly at the threshold (a cube at 90 degrees), which counts
    here (to 1e-12 in the cosine).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles of positive area.
    crease_angle : float, 0 <= crease_angle <= 180
        Largest angle in degrees between two face normals that are averaged
        (inclusive: two faces exactly ``crease_angle`` apart are averaged).

    Returns
    -------
    N : (m, 3, 3) float64
        ``N[f, j]`` is the unit normal of corner ``j`` of face ``f`` (on the
        counter-clockwise side of ``f``).
    """
    V, F = _validate.surface_cached(V, F)
    theta = _validate.number_in(crease_angle, "crease_angle", 0, 180, "degrees")
    _validate.positive_areas_once(V, F, "corner_normals")
    P = [_take(V, F[:, k]) for k in range(3)]
    cross = np.cross(P[1] - P[0], P[2] - P[0])  # A_f n_f, up to the common factor 2
    unit = _unit_rows(cross)
    corner_vertex = F.ravel()  # corner c = 3 f + j
    n = len(V)
    # A vertex whose face normals are all within theta / 2 of its area-weighted normal (less a margin
    # for rounding) has every pair within theta: all its corners get that sum, added in face order as
    # the pairwise rule adds it. The other ("rough") vertices' corners take the pairwise rule.
    S = np.stack([np.bincount(corner_vertex, np.repeat(cross[:, d], 3), minlength=n) for d in range(3)], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):  # a zero sum: NaN, and the vertex is rough
        spread = np.einsum("ij,ij->i", np.repeat(unit, 3, axis=0), _take(_unit_rows(S), corner_vertex))
    rough = np.bincount(corner_vertex[~(spread >= np.cos(np.radians(theta) / 2) + 1e-9)], minlength=n) > 0
    N = _take(S, corner_vertex)
    corners = np.flatnonzero(rough[corner_vertex])
    if len(corners):
        N[corners] = _pairwise(cross, unit, corner_vertex, corners, np.cos(np.radians(theta)) - 1e-12)
    return _unit_rows(N).reshape(len(F), 3, 3)


def _take(a, i):
    return np.take(a, i, axis=0)  # rows: about 3x faster than a[i]


def _unit_rows(a):
    """Rows over their length sqrt(x*x + y*y + z*z), summed in np.linalg.norm's order."""
    return a / np.sqrt(a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2])[:, None]


def _pairwise(cross, unit, corner_vertex, corners, cos_min):
    """(len(corners), 3) sums of ``cross[g]`` over the faces ``g`` at each corner's vertex with
    ``unit[g] . unit[f] >= cos_min``, ``f`` the corner's own face (which always counts)."""
    vertex = corner_vertex[corners]
    order = corners[np.argsort(vertex, kind="stable")]  # the corners grouped by vertex
    count = np.bincount(vertex)
    start = np.cumsum(count) - count
    # every pair (corner, face g around the corner's vertex)
    k = count[vertex]
    local = np.repeat(np.arange(len(corners)), k)
    within = np.arange(len(local)) - np.repeat(np.cumsum(k) - k, k)
    face = order[start[vertex[local]] + within] // 3
    own = corners[local] // 3
    cosine = np.einsum("ij,ij->i", _take(unit, own), _take(unit, face))
    keep = (cosine >= cos_min) | (face == own)
    local, face = local[keep], face[keep]
    weighted = _take(cross, face)
    return np.stack([np.bincount(local, weighted[:, d], minlength=len(corners)) for d in range(3)], axis=1)
