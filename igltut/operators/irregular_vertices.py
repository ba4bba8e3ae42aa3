import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def irregular_vertices(F: ArrayLike) -> np.ndarray:
    """Which vertices have an irregular valence: not 6 (triangles) or not 4 (quads).

    The valence of a vertex is the number of edges that meet there. A
    regular triangle mesh (the triangular lattice) has valence 6 everywhere,
    a regular quad mesh (the square lattice) valence 4; by Euler's formula a
    closed mesh of genus ``g`` cannot be regular everywhere unless ``g = 1``,
    so irregular vertices measure how far a remesher had to deviate.
    Boundary vertices are never counted as irregular. Calls libigl's
    ``is_irregular_vertex``, which takes only ``F`` (its docstring says
    "valence > 6"; it flags every valence other than 6, or 4 for quads).

    Parameters
    ----------
    F : (m, 3) or (m, 4) array_like of int
        Triangles or quads (indices from 0).

    Returns
    -------
    (n,) bool
        ``n = F.max() + 1``; True at irregular interior vertices.
    """
    F = _validate.triangles_or_quads(F)
    n = int(F.max()) + 1
    _validate.allocation(n, "F", f"its largest index {n - 1} (a result of {n} flags)")
    if not _validate.unreferenced(F, n).any():  # every vertex in a face: nothing to renumber
        return np.asarray(igl.is_irregular_vertex(F), dtype=bool)
    G, used = _validate.compact_faces(F)  # libigl sees only the vertices the faces use
    out = np.zeros(n, dtype=bool)
    out[used] = np.asarray(igl.is_irregular_vertex(G), dtype=bool)
    return out
