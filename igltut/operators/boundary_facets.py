import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def boundary_facets(F: ArrayLike) -> np.ndarray:
    """The boundary edges of a triangle mesh: the edges that belong to exactly one face.

    Parameters
    ----------
    F : (m, 3) array_like of int
        Triangles (0-based vertex indices; no vertex positions are needed).
        Every edge in at most two faces.

    Returns
    -------
    E : (k, 2) int64
        One row per boundary edge, oriented as in its face (with faces
        oriented counter-clockwise, the mesh lies to the left of
        ``E[i, 0] -> E[i, 1]``), in the order of the faces. A closed mesh gives
        a (0, 2) array. The same edges as ``igl.boundary_facets``, which in
        libigl 2.6.3 returns a tuple ``(E, J, K)``; only the edges are
        returned here.

    Notes
    -----
    An edge shared by two faces is interior; an edge of a single face is on
    the boundary. The edges are found by the same pass that checks that no
    edge is in three or more faces (:func:`igltut._validate.boundary_edges`).
    """
    F, _ = _validate.triangles(F, "F")
    G, used = _validate.compact_faces(F)  # memory in proportion to F, whatever its largest index
    return used[_validate.boundary_edges(G, "F", ids=used)]
