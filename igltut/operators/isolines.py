from typing import NamedTuple

import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


class Isolines(NamedTuple):
    """Level curves of a function on a mesh, as a line drawing.

    vertices : (k, 3) float64, points on mesh edges
    edges : (e, 2) int64, segments between rows of ``vertices`` (one per
        crossed triangle and value)
    value_index : (e,) int64, which of the requested values each segment belongs to
    """

    vertices: np.ndarray
    edges: np.ndarray
    value_index: np.ndarray


@_validate.scale_normalized((1, None, None))  # points on the edges; indices
def isolines(V: ArrayLike, F: ArrayLike, S: ArrayLike, values: ArrayLike) -> Isolines:
    r"""Curves where a piecewise-linear function takes given values (a line overlay).

    ``S`` is linear on each triangle, so the set ``S = c`` inside a triangle is
    a straight segment; its ends are on the two edges ``(a, b)`` where
    ``S - c`` changes sign, at

    .. math:: p = a + t\,(b - a), \qquad t = \frac{c - S_a}{S_b - S_a} .

    Joined over the triangles they form polylines (closed, or ending on the
    boundary). libigl's ``isolines`` computes them (it returns three arrays
    in libigl 2.6: points, segments and the value of each segment).

    Draw them over the pseudocolour with ``viewer.add_edges(iso.vertices,
    iso.edges)``, or as segments with ``add_lines(iso.vertices[iso.edges[:, 0]],
    iso.vertices[iso.edges[:, 1]])``.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    S : (n,) array_like of float
        The function, one value per vertex.
    values : float or (l,) array_like of float
        The levels to draw.

    Returns
    -------
    Isolines
        ``(vertices, edges, value_index)``; empty arrays if no value is crossed.
    """
    V, F = _validate.mesh(V, F)
    S = _validate.vertex_field(S, V.shape[0], "S")
    values = _validate.finite_values(values, "values")
    P, E, I = igl.isolines(V, F, S, values)
    P = np.asarray(P, dtype=np.float64).reshape(-1, 3)
    E = np.asarray(E, dtype=np.int64).reshape(-1, 2)
    return Isolines(P, E, np.asarray(I, dtype=np.int64).reshape(-1))
