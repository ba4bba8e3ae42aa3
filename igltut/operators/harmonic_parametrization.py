import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate
from . import _amg


@_validate.scale_normalized(0)  # the unit disk, whatever the mesh's size
def harmonic_parametrization(V: ArrayLike, F: ArrayLike) -> np.ndarray:
    r"""Harmonic (Tutte-Floater style) parametrization of a disk onto the unit disk.

    The boundary loop is placed on the unit circle, its vertices spaced by
    arc length (the angle between consecutive boundary vertices is
    proportional to the length of the edge joining them), and the interior
    vertices solve the discrete Laplace equation with cotangent weights,

    .. math:: \sum_{j \sim i} \tfrac12 (\cot\alpha_{ij} + \cot\beta_{ij})\,(u_j - u_i) = 0
              \quad \text{for every interior vertex } i,

    i.e. ``(L uv)_i = 0`` with ``L`` from :func:`cotangent_laplacian`: each
    coordinate is the harmonic function with those boundary values (Eck et
    al. 1995, "Multiresolution analysis of arbitrary meshes"; Floater 2003
    for the convex-boundary embedding theorem, which holds for positive
    weights; cotangent weights can be negative at obtuse angles, so a flip is
    possible in principle). The map is neither conformal nor area preserving:
    the interior is squeezed towards the middle where the surface bulges.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A topological disk: one boundary loop, connected, every vertex in a face.

    Returns
    -------
    uv : (n, 2) float64
        Boundary vertices on the unit circle (counter-clockwise when ``F`` is
        counter-clockwise seen from its normals), interior vertices inside.

    Notes
    -----
    From 100k vertices (``igltut.operators._amg.FROM``) the linear solve is
    conjugate gradients preconditioned by algebraic multigrid, to a relative
    residual of 1e-10, instead of libigl's sparse factorisation, whose time
    grows like n**1.5 (``bench/bench_amg.py``).
    """
    V, F, boundary = _validate.disk_once(V, F, "harmonic_parametrization")
    circle = igl.map_vertices_to_circle(np.asfortranarray(V), boundary.astype(np.int32))
    circle = np.ascontiguousarray(circle)
    uv = _amg.harmonic(V, F, boundary, circle, "harmonic_parametrization")  # from 100k vertices: AMG-CG
    if uv is None:  # smaller, or CG gave up: libigl's direct solve
        uv = _child.call("harmonic_parametrization", igl.harmonic, V, F, boundary, circle, 1,
                         long=len(V) >= _child.SOLVE_FROM)
    return np.ascontiguousarray(uv)
