import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def boundary_loop(F: ArrayLike) -> np.ndarray | list[np.ndarray]:
    """The boundary of a triangle mesh as ordered loops of vertex indices.

    Parameters
    ----------
    F : (m, 3) array_like of int
        Triangles (0-based vertex indices), a manifold mesh: every edge in at
        most two faces and every boundary vertex on exactly one loop.

    Returns
    -------
    loop : (k,) int64, or list of (k_i,) int64
        One boundary loop (a disk such as ``camelhead.off``): its vertices in
        order, each consecutive pair (and the last with the first) a boundary
        edge. Several loops (an annulus, a mesh with holes): a list of such
        arrays, longest first (ties: by smallest vertex). A closed mesh: an
        empty (0,) array. Each loop starts at its smallest vertex index and
        follows the boundary edge leaving it in its face's orientation, so on
        a consistently oriented mesh the surface lies to the left of the loop.

    Notes
    -----
    ``igl.boundary_loop`` returns only the longest loop (``igl.boundary_loop_all``
    returns all of them, without checking that the boundary is made of simple
    loops: on a "bowtie" vertex, where two loops touch, it returns wrong loops
    without a warning). Here the mesh is checked first, then each loop is
    traced along the boundary edges.
    """
    F, _ = _validate.triangles(F, "F")
    F, used = _validate.compact_faces(F)  # memory in proportion to F, whatever its largest index
    E = _validate.boundary_edges(F, "F", simple_loops=True, ids=used)
    if len(E) == 0:
        return np.zeros(0, dtype=np.int64)
    n = len(used)
    # each boundary vertex has exactly two boundary neighbours: nb[v] holds them. Sorting the
    # half-edges by their first vertex puts a vertex's two side by side (a face flipped against
    # its neighbours gives a vertex two outgoing boundary edges: no direction is assumed here)
    src, dst = np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]]
    order = np.argsort(src, kind="stable")
    nb = np.full((n, 2), -1, dtype=np.int64)
    nb[src[order][::2]] = dst[order].reshape(-1, 2)
    outgoing = np.full(n, -1, dtype=np.int64)
    outgoing[E[:, 0]] = E[:, 1]
    seen = np.zeros(n, dtype=bool)
    loops = []
    for start in np.unique(E):
        if seen[start]:
            continue
        loop = [int(start)]
        seen[start] = True
        prev, v = int(start), int(outgoing[start]) if outgoing[start] >= 0 else int(nb[start].min())
        while v != start:
            loop.append(v)
            seen[v] = True
            a, b = nb[v]
            prev, v = v, int(b if a == prev else a)
        loops.append(used[np.array(loop, dtype=np.int64)])
    loops.sort(key=len, reverse=True)  # stable: equal lengths stay by smallest vertex
    return loops[0] if len(loops) == 1 else loops
