import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate


@_validate.scale_normalized(0)  # coordinates have no unit
def biharmonic_coordinates(V: ArrayLike, T: ArrayLike, controls: ArrayLike) -> np.ndarray:
    r"""Biharmonic coordinates: each vertex as a fixed linear combination of some control vertices.

    The coordinates ``W`` (one column per control) minimise the squared
    Laplacian energy of every column over the tetrahedral mesh, each
    column equal to 1 at its control and 0 at the others:

    .. math:: \min_W \operatorname{tr}\big(W^T A\, W\big) \quad\text{s.t.}\quad W_{c_j, l} = \delta_{jl},

    with ``A`` libigl's discrete squared-Laplacian energy, built so that it
    vanishes on linear functions (the Laplacian is taken with the boundary
    terms that keep linear functions harmonic up to the boundary). So every
    affine function of the positions is reproduced: ``W @ (V[controls] @ A.T
    + t) == V @ A.T + t`` for any matrix ``A`` and vector ``t``, and in
    particular rows sum to 1 and ``W @ V[controls] == V`` (linear precision).
    Moving the controls to ``P`` moves the mesh to ``W @ P``: a smooth
    deformation driven by a few points, one matrix product per frame (Wang,
    Jacobson, Deng, Kavan, "Linear subspace design for real-time shape
    deformation", ACM TOG 34(4), SIGGRAPH 2015). Unlike bounded biharmonic
    weights they are not confined to [0, 1] (the price of linear precision).

    Parameters
    ----------
    V : (n, 3) array_like of float
    T : (m, 4) array_like of int
        Tetrahedra, none flat; every vertex in one.
    controls : (k,) array_like of int
        The control vertices, each once, k >= 4 and not all in one plane
        (affine functions of space are fixed by four points).

    Returns
    -------
    W : (n, k) float64
        ``W[controls] == I``; rows sum to 1; ``W @ V[controls] == V``.

    Notes
    -----
    Invariant under similarities of ``V``. libigl's ``igl.biharmonic_coordinates``
    takes a list of lists (a singleton per point control; longer lists are
    region controls that add columns), and on a mesh with inverted
    (negatively oriented) tetrahedra it returns an empty array without a
    word; inverted tetrahedra are turned over here (two corners swapped).
    """
    V, T = _validate.simplices(V, T, "T")
    if T.shape[1] != 4:
        raise ValueError(f"T must have shape (m, 4): biharmonic coordinates are computed on tetrahedra, got {T.shape}")
    c = _validate.distinct_vertex_ids(controls, len(V), "controls")
    spread = V[c] - V[c].mean(axis=0)
    if len(c) < 4 or np.linalg.matrix_rank(spread, tol=1e-9 * np.abs(spread).max()) < 3:
        raise ValueError(f"controls: need at least 4 vertices not all in one plane for linear precision, got {len(c)}")
    T = _validate.positively_oriented(V, T)
    W = _child.call("biharmonic_coordinates", igl.biharmonic_coordinates, V, T, [[int(i)] for i in c], 2,
                    long=len(V) >= _child.SOLVE_FROM // 4)  # a bi-Laplacian
    W = np.ascontiguousarray(W)
    if W.shape != (len(V), len(c)):
        raise ValueError("biharmonic_coordinates: libigl's solve failed (a piece of the mesh without controls?)")
    return W
