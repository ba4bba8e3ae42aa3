import numpy as np
import igl

from .. import _validate


def boundary_facets(F):
    """The boundary edges of a triangle mesh: the edges that belong to exactly one face.

    Parameters
    ----------
    F : (m, 3) array_like of int
        Triangles (0-based vertex indices; no vertex positions are needed).

    Returns
    -------
    E : (k, 2) int64
        One row per boundary edge, oriented as in its face (so that the mesh
        lies to the left of ``E[i, 0] -> E[i, 1]`` seen from the side the
        normals point to). A closed mesh gives a (0, 2) array. Unlike
        ``igl.boundary_facets`` (which in libigl 2.6.3 returns a tuple
        ``(E, J, K)``), only the edges are returned.

    Notes
    -----
    An edge shared by two faces is interior; an edge of a single face is on
    the boundary. Non-manifold edges (three or more faces) are rejected.
    """
    F, _ = _validate.triangles(F, "F")
    _validate.manifold_edges(F, "F")
    E = igl.boundary_facets(F)[0]
    return E.reshape(-1, 2).astype(np.int64, copy=False)
