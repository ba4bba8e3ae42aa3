import warnings

import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate

_METHODS = ("shortest_edge", "qslim")


@_validate.scale_normalized((1, None))  # positions; faces
def decimate(V: ArrayLike, F: ArrayLike, max_faces: int, method: str = "shortest_edge"
             ) -> tuple[np.ndarray, np.ndarray]:
    r"""Simplify a triangle mesh by edge collapses until it has at most ``max_faces`` faces.

    Each collapse merges the two ends of an edge into one vertex and removes
    the two faces on that edge (one on a boundary). The edges are taken in
    order of a cost kept in a priority queue:

    - ``"shortest_edge"``: the cost is the edge's length and the new vertex
      is its midpoint (libigl's ``decimate``);
    - ``"qslim"``: quadric error metrics (Garland & Heckbert 1997, "Surface
      simplification using quadric error metrics"). Each vertex carries the
      quadric :math:`Q = \sum_p p p^T` of the planes :math:`p = (n, -n\cdot x)`
      of its faces; an edge's cost is :math:`\min_x \bar x^T (Q_a + Q_b) \bar x`,
      the summed squared distance of the best new position :math:`x` to the
      planes of both ends, and :math:`x` is that minimiser (libigl's ``qslim``).

    Collapses that would make the mesh non-manifold are skipped, so a closed
    mesh stays closed with the same genus; the result can therefore keep
    more than ``max_faces`` faces when no allowed collapse is left (a warning
    says so). With ``max_faces >= len(F)`` the mesh is returned unchanged
    (libigl itself would still collapse two faces).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        An edge-manifold, vertex-manifold, consistently oriented mesh
        (boundaries allowed).
    max_faces : int, >= 1
    method : {"shortest_edge", "qslim"}

    Returns
    -------
    U : (n', 3) float64
        Positions of the remaining vertices.
    G : (m', 3) int64
        Triangles, ``m' <= max_faces`` unless the warning says otherwise.
    """
    V, F, max_faces = _validate.decimation_inputs(V, F, max_faces)
    method = _validate.choice(method, "method", _METHODS)
    if max_faces >= len(F):
        return V.copy(), F.copy()
    collapse = igl.decimate if method == "shortest_edge" else igl.qslim
    U, G, _, _ = _child.call("decimate", collapse, np.asfortranarray(V), np.asfortranarray(F, dtype=np.int32),
                             max_faces, long=len(F) >= 200_000)
    if len(G) == 0:  # libigl's way of saying it gave up
        raise ValueError(f"libigl's {collapse.__name__} failed on this mesh (it returned no faces)")
    if len(G) > max_faces:
        warnings.warn(f"decimate: {len(G)} faces remain, more than max_faces={max_faces}: no further "
                      f"collapse keeps the mesh manifold", RuntimeWarning, stacklevel=3)
    return np.ascontiguousarray(U, dtype=np.float64), np.ascontiguousarray(G, dtype=np.int64)
