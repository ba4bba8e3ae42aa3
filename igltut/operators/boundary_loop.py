import igl
import numpy as np

from .. import _validate


def boundary_loop(F):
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
        arrays, longest first. A closed mesh: an empty (0,) array.

    Notes
    -----
    ``igl.boundary_loop`` returns only the longest loop; this function
    returns all of them (``igl.boundary_loop_all``) and checks manifoldness
    first, because on a "bowtie" vertex, where two loops touch, libigl
    returns wrong loops without a warning.
    """
    F, _ = _validate.triangles(F, "F")
    _validate.manifold_boundary(F, "F")
    loops = sorted((np.array(loop, dtype=np.int64) for loop in igl.boundary_loop_all(F)),
                   key=len, reverse=True)
    if not loops:
        return np.zeros(0, dtype=np.int64)
    return loops[0] if len(loops) == 1 else loops
