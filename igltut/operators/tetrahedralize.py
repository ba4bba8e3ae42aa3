import os
import tempfile

import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate

# the four faces of a positively oriented tetrahedron (a, b, c, d), each seen from outside
_TET_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


def tetrahedralize(V: ArrayLike, F: ArrayLike, max_volume: float | None = None, quality: bool = True,
                   keep_surface: bool | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""Fill a closed surface with tetrahedra (TetGen).

    TetGen first builds a constrained Delaunay tetrahedralization of the
    surface's vertices that contains every surface triangle, then (with
    ``quality``) refines it by Delaunay refinement: it inserts points until
    no tetrahedron has a radius-edge ratio (circumradius over shortest edge)
    above 1.414, and none a volume above ``max_volume`` (Si 2015, "TetGen,
    a Delaunay-based quality tetrahedral mesh generator", ACM TOMS 41).
    Either way the enclosed volume is conserved: the tetrahedra's volumes
    add up to the surface's signed volume
    :math:`\frac16 \sum_f (v_0 \times v_1) \cdot v_2`, because inserted
    boundary points lie on the surface's (flat) triangles.

    Validated first (TetGen fails, or aborts the process, otherwise): every
    face has three distinct corners at distinct positions and a positive
    area, every vertex is in a face and no two are equal, every edge is in
    exactly two faces (closed, edge-manifold, no duplicated faces) and no
    two faces intersect (CGAL's exact test, about 0.1 s for 9,000 faces).
    A failure that TetGen still reports becomes a ``ValueError``. TetGen
    runs on the surface moved to the origin and divided by a power of two
    near its size, in a temporary directory (it writes ``tetgen-tmpfile``
    files into the current one when it fails).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A closed surface (either orientation).
    max_volume : float > 0, optional
        The largest tetrahedron volume asked for, in the units of ``V`` cubed
        (at most ten million tetrahedra in the bounding box). TetGen treats it
        as a target, not a hard limit: measured, under 1 % of the
        tetrahedra exceed it, by at most 1.35 times (the knight at 1e-5).
    quality : bool
        Refine to radius-edge ratio 1.414 (``True``, the default) or return
        the constrained Delaunay tetrahedralization as it is (``False``:
        fewest points, some slivers).
    keep_surface : bool or None
        ``True``: keep the surface's triangles as they are (TetGen's ``Y``
        switch, as libigl's tutorial does), so the boundary ``TF`` is
        exactly ``F``; points are then only inserted where they do not
        crowd the surface, so the quality and volume bounds hold away from
        it only (a cube stays 6 tetrahedra). ``False``: TetGen may split
        the surface's triangles (in their planes), and both bounds hold
        everywhere. ``None`` (default): ``True`` unless ``max_volume`` is given.

    Returns
    -------
    TV : (p, 3) float64
        Vertices: ``V`` first, unchanged and in order, then the inserted points.
    TT : (t, 4) int64
        Tetrahedra, positively oriented: ``det[b - a, c - a, d - a] > 0``.
    TF : (f, 3) int64
        The boundary triangles of ``TT``, oriented outwards (with
        ``keep_surface``, the faces of ``F``, possibly in another order and
        orientation).
    """
    import igl.copyleft.tetgen

    V, F = _validate.mesh(V, F)
    lo, hi = V.min(axis=0), V.max(axis=0)
    center = (lo + hi) / 2
    e = _validate.exponent(hi - lo)
    U = np.ldexp(V - center, -e)
    U, F = _validate.closed_surface(U, F, "tetrahedralize")
    quality = _validate.boolean(quality, "quality")
    keep_surface = max_volume is None if keep_surface is None else _validate.boolean(keep_surface, "keep_surface")
    max_volume = _validate.element_bound(max_volume, "max_volume", np.ldexp(hi - lo, -e), e, 3, "the units of V, cubed")
    flags = "pQ" + ("Y" if keep_surface else "") + ("q1.414" if quality else "")
    if max_volume is not None:
        flags += f"a{max_volume:.40f}"  # fixed point, as for Triangle
    here = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="igltut-tetgen-") as scratch:
        os.chdir(scratch)
        try:
            out = _child.call("tetrahedralize", igl.copyleft.tetgen.tetrahedralize, U, F, flags=flags,
                              long=len(F) >= 10_000)
        except RuntimeError as error:
            raise ValueError(f"TetGen could not tetrahedralize the surface: {error}") from None
        finally:
            os.chdir(here)
    TV, TT = out[0], np.asarray(out[1], dtype=np.int64)
    if len(TT) == 0 or len(TV) < len(V):
        raise ValueError("TetGen returned no tetrahedra for this surface")
    TV = np.ldexp(TV, e) + center
    TV[: len(V)] = V  # TetGen keeps the input points first: return them exactly
    a, b, c, d = (TV[TT[:, i]] for i in range(4))
    negative = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) < 0
    TT[negative] = TT[negative][:, [0, 2, 1, 3]]
    return np.ascontiguousarray(TV), np.ascontiguousarray(TT), _boundary(TT)


def _boundary(TT):
    """The triangles of the (t, 4) positive tets that belong to one tet only, oriented outwards."""
    faces = TT[:, _TET_FACES].reshape(-1, 3)
    _, first, counts = np.unique(np.sort(faces, axis=1), axis=0, return_index=True, return_counts=True)
    return np.ascontiguousarray(faces[np.sort(first[counts == 1])], dtype=np.int64)
