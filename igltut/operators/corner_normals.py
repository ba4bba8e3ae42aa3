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
    numpy: libigl 2.6.3 returns a flat (3m, 3) array, and at a threshold of 0
    returns zero rows for some corners instead of the face normal.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles of positive area.
    crease_angle : float, 0 <= crease_angle <= 180
        Largest angle in degrees between two face normals that are averaged.

    Returns
    -------
    N : (m, 3, 3) float64
        ``N[f, j]`` is the unit normal of corner ``j`` of face ``f`` (on the
        counter-clockwise side of ``f``).
    """
    V, F = _validate.surface_cached(V, F)
    theta = _validate.number_in(crease_angle, "crease_angle", 0, 180, "degrees")
    _validate.positive_areas_once(V, F, "corner_normals")
    cross = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    double_area = np.linalg.norm(cross, axis=1)
    unit = cross / double_area[:, None]
    corner_vertex = F.ravel()  # corner c = 3 f + j
    order = np.argsort(corner_vertex, kind="stable")  # corners grouped by vertex
    count = np.bincount(corner_vertex, minlength=len(V))
    start = np.concatenate([[0], np.cumsum(count)[:-1]])
    # every pair (corner c, face g around c's vertex)
    k = count[corner_vertex]
    corner = np.repeat(np.arange(len(corner_vertex)), k)
    within = np.arange(len(corner)) - np.repeat(np.cumsum(k) - k, k)
    face = order[start[corner_vertex[corner]] + within] // 3
    cosine = np.einsum("ij,ij->i", unit[corner // 3], unit[face])
    keep = (cosine >= np.cos(np.radians(theta)) - 1e-12) | (face == corner // 3)
    corner, face = corner[keep], face[keep]
    weighted = cross[face]  # A_g n_g, up to the common factor 2
    N = np.stack([np.bincount(corner, weighted[:, d], minlength=len(corner_vertex)) for d in range(3)], axis=1)
    N /= np.linalg.norm(N, axis=1, keepdims=True)  # type: ignore[misc]  # stubs: bincount is int
    return N.reshape(len(F), 3, 3)
