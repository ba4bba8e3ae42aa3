import numpy as np
from numpy.typing import ArrayLike

from .. import _validate

# the six edges of a tetrahedron (corner pairs)
_EDGES = np.array([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]])


def _edge_of(a, b):
    return int(np.flatnonzero(((_EDGES[:, 0] == min(a, b)) & (_EDGES[:, 1] == max(a, b))))[0])


def _case_table():
    """For each of the 16 inside/outside patterns, the triangles as triples of tet-edge numbers."""
    table = {}
    for code in range(1, 15):
        inside = [c for c in range(4) if code >> c & 1]
        outside = [c for c in range(4) if not code >> c & 1]
        if len(inside) in (1, 3):  # one corner cut off: one triangle
            lone, others = (inside[0], outside) if len(inside) == 1 else (outside[0], inside)
            table[code] = [[_edge_of(lone, o) for o in others]]
        else:  # two and two: a quadrilateral a-c, a-d, b-d, b-c split into two triangles
            (a, b), (c, d) = inside, outside
            q = [_edge_of(a, c), _edge_of(a, d), _edge_of(b, d), _edge_of(b, c)]
            table[code] = [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    return table


_TABLE = _case_table()


def marching_tets(TV: ArrayLike, TT: ArrayLike, S: ArrayLike, isovalue: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    r"""Extract the surface ``S = isovalue`` from a function on a tetrahedral mesh.

    ``S`` is interpolated linearly in each tetrahedron, so there the level
    set is a plane piece: a triangle when one corner is on the other side
    from the three others, a quadrilateral (cut into two triangles) when two
    are on each side (Doi and Koide 1991, "An efficient method of
    triangulating equi-valued surfaces by using tetrahedral cells"). Its
    corners are where the level crosses the tetrahedron's edges,

    .. math:: p = a + t\,(b - a), \qquad t = \frac{c - S_a}{S_b - S_a} ,

    computed once per mesh edge and shared by the tetrahedra around it, so
    the output is one connected (welded) mesh: closed wherever the level set
    does not reach the mesh's boundary. A corner with ``S >= isovalue`` counts
    as outside; where ``S`` equals the isovalue exactly at a vertex, the
    crossings of all edges reaching it are that one vertex, and the triangles
    that collapse there are dropped, so the surface stays closed (a crossing
    that only rounds onto a corner stays a point of its own). Every
    triangle is oriented so that its normal points from the corners with
    ``S < isovalue`` to the others (towards increasing ``S``); for ``S`` negative inside a closed level set, normals point
    out and the enclosed volume is positive.

    Written in numpy: libigl 2.6's Python bindings have no ``marching_tets``.
    The crossings are computed on ``TV`` divided by a power of two near its
    size (exactly) and scaled back, so any size from 1e-150 to 1e150 works;
    the surface moves with a similarity of ``TV`` and does not change when
    ``S`` and ``isovalue`` are multiplied by the same positive number.

    Parameters
    ----------
    TV : (n, 3) array_like of float
        Tetrahedral mesh vertices.
    TT : (t, 4) array_like of int
        Tetrahedra (any orientation).
    S : (n,) array_like of float
        The function at the vertices.
    isovalue : float

    Returns
    -------
    V : (k, 3) float64
        Surface vertices, on edges of the tet mesh.
    F : (m, 3) int64
        Triangles; empty (0, 3) if the level is not crossed.
    """
    TV, e = _validate.normalize(TV, "TV")  # positions in units of 2**e (exact), scaled back at the end
    TV, TT = _validate.tet_mesh(TV, TT)
    S = _validate.vertex_field(S, TV.shape[0], "S")
    if np.ndim(isovalue) != 0:
        raise ValueError(f"isovalue must be one number, got {np.asarray(isovalue).tolist()}")
    isovalue = float(_validate.finite_values(isovalue, "isovalue")[0])

    inside = S[TT] < isovalue  # (t, 4)
    code = inside @ (1 << np.arange(4))
    cut = (code != 0) & (code != 15)
    tets, code = TT[cut], code[cut]
    empty = (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))  # (no unit to restore)
    if len(tets) == 0:
        return empty

    # the crossed edges of the cut tets, numbered once per mesh edge
    ends = tets[:, _EDGES]  # (t, 6, 2)
    key = np.sort(ends, axis=2).reshape(-1, 2)
    unique, local = np.unique(key, axis=0, return_inverse=True)
    local = local.reshape(-1, 6)
    a, b = unique[:, 0], unique[:, 1]
    crossed = (S[a] < isovalue) != (S[b] < isovalue)
    a, b = a[crossed], b[crossed]
    t = (isovalue - S[a]) / (S[b] - S[a])
    # where the outside corner has S == isovalue exactly, the crossing is that corner itself
    # (t = 0 or 1): all the edges that reach it share one point, numbered by the vertex
    point = np.where(S[a] == isovalue, a, np.where(S[b] == isovalue, b, len(TV) + np.arange(len(a))))
    point_of_edge = np.unique(point, return_inverse=True)[1].reshape(-1)
    first = np.unique(point_of_edge, return_index=True)[1]
    V = TV[a[first]] + t[first, None] * (TV[b[first]] - TV[a[first]])
    at_vertex = point[first] < len(TV)
    V[at_vertex] = TV[point[first][at_vertex]]  # exactly the corner, not a + 1 * (b - a)
    number = np.full(len(unique), -1)
    number[crossed] = point_of_edge

    faces, corner_parts, owner_parts = [], [], []
    for c, triangles in _TABLE.items():
        rows = np.flatnonzero(code == c)
        for tri in triangles:
            faces.append(number[local[rows][:, tri]])
            corner_parts.append(np.broadcast_to(tri, (len(rows), 3)))
            owner_parts.append(rows)
    F = np.concatenate(faces)
    corner_edges = np.concatenate(corner_parts)
    owner = np.concatenate(owner_parts)

    # orientation from the triangle through the midpoints of the same tet edges: it has the
    # same sense as the real one (both separate the inside corners from the outside ones) and
    # never degenerates, even where crossings coincide at a corner with S == isovalue
    T = tets[owner]
    ends = TV[T[np.arange(len(T))[:, None, None], _EDGES[corner_edges]]]  # (f, 3, 2, 3)
    mid = ends.mean(axis=2)
    normal = np.cross(mid[:, 1] - mid[:, 0], mid[:, 2] - mid[:, 0])
    side = inside[cut][owner]  # from the inside corners' centroid to the outside ones'
    w = np.where(side, -1.0 / side.sum(axis=1, keepdims=True), 1.0 / (~side).sum(axis=1, keepdims=True))
    towards_outside = np.einsum("ij,ijk->ik", w, TV[T])
    flip = np.einsum("ij,ij->i", normal, towards_outside) < 0
    F[flip] = F[flip][:, ::-1]
    keep = (F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 2] != F[:, 0])  # collapsed at a corner
    F = F[keep]
    return _validate.rescale(V, e, 1, "marching_tets", coordinates="TV"), np.ascontiguousarray(F, dtype=np.int64)
