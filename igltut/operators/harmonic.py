from numpy.typing import ArrayLike
import igl
import numpy as np

from .. import _child, _validate
from . import _amg


# Largest power of the Laplacian: the system's condition number grows like cond(L)**k. Measured on
# flat grids of 17**2 to 81**2 vertices, where a linear function is k-harmonic, libigl reproduces it to
# 3e-6 (relative) at k = 5, to 2e-4 at k = 6 and is 35 to 67 % off at k = 8.
MAX_K = 5


@_validate.scale_normalized(0)  # u does not depend on the mesh's size (it is in the units of bc)
def harmonic(V: ArrayLike, F: ArrayLike, b: ArrayLike, bc: ArrayLike, k: int = 1) -> np.ndarray:
    r"""k-harmonic interpolation: smooth values on a mesh that take given values at some vertices.

    Finds the function ``u`` that equals ``bc`` at the vertices ``b`` and
    minimises the discrete k-harmonic energy elsewhere, i.e. solves

    .. math:: (-M^{-1} L)^k\, u = 0 \ \text{at the free vertices}, \qquad u_b = \text{bc},

    with ``L`` the cotangent Laplacian and ``M`` the Voronoi mass matrix. For
    k = 1 this is the Laplace equation (a harmonic function: each value is a
    cotangent-weighted average of its neighbours, and a linear function on a
    flat mesh is reproduced exactly); k = 2 minimises the Laplacian energy
    :math:`\int (\Delta u)^2` (biharmonic: smooth also across the fixed
    region, Botsch & Kobbelt 2004; Jacobson et al. 2010, "Mixed finite
    elements for variational surface modeling"); larger k give ever smoother
    falloff. Applied to the three coordinates of a displacement, it is a
    deformation field: ``V + harmonic(V, F, b, D_b, k)`` follows handles moved
    by ``D_b``.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    b : (p,) array_like of int
        Indices of the fixed vertices, each once, at least one in every
        connected piece of the mesh (else the values there are not determined).
    bc : (p,) or (p, d) array_like of float
        Their values (d functions at once for a 2-D ``bc``).
    k : int, 1 <= k <= 5
        Power of the Laplacian (1 harmonic, 2 biharmonic, 3 triharmonic, ...).

    Returns
    -------
    u : (n,) or (n, d) float64
        The interpolating function, of the same number of columns as ``bc``;
        ``u[b] == bc``.

    Notes
    -----
    ``u`` does not change when the mesh is scaled, rotated or moved (the
    cotangent weights and the mass matrix's ratios only see its shape), and
    it is linear in ``bc`` and reproduces constants: for ``bc`` the handles'
    positions, a similarity of the mesh and the handles moves ``u`` by the
    same similarity. The solve runs on ``V`` and ``bc`` each divided by a
    power of two near its size, so any size from 1e-150 to 1e150 works.
    From 100k vertices (``igltut.operators._amg.FROM``) the solve for k = 1
    is conjugate gradients preconditioned by algebraic multigrid, to a
    relative residual of 1e-10, instead of libigl's sparse factorisation,
    whose time grows like n**1.5 (``bench/bench_amg.py``); larger k stay
    direct (AMG needs hundreds of iterations on L**k).
    """
    V, F = _validate.surface_once(V, F, "harmonic")  # with cotangents_defined: the Laplacian and M^-1
    b = _validate.distinct_vertex_ids(b, len(V), "b")
    bc = _validate.finite_matrix(bc, "bc", rows=len(b), ndim=(1, 2))
    bc, e = _validate.normalize_values(bc, "bc")  # u is linear in bc: solve for bc / 2**e, multiply back
    k = _validate.integer(k, "k", 1, MAX_K, " (each power of the Laplacian multiplies the condition "
                          "number of the system by that of L: beyond k = 5 the solve loses its digits)")
    _validate.anchored_components_once(F, len(V), b, "harmonic", "b")
    one = bc.ndim == 1
    bc = bc[:, None] if one else bc
    u = _amg.harmonic(V, F, b, bc, "harmonic") if k == 1 else None
    if u is None:  # small, k > 1 (AMG needs hundreds of iterations on L^k: bench/bench_amg.py) or AMG gave up
        u = _child.call("harmonic", igl.harmonic, V, F, b, bc, k,
                        long=len(V) * k >= _child.SOLVE_FROM)  # L^k: k times denser
    u = np.ascontiguousarray(u)
    u = _validate.rescale(u, e, 1, "harmonic")
    return u[:, 0] if one else u
