import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _validate

_KINDS = {
    "voronoi": igl.MASSMATRIX_TYPE_VORONOI,
    "barycentric": igl.MASSMATRIX_TYPE_BARYCENTRIC,
}


@_validate.scale_normalized(2)  # areas
def mass_matrix(V: ArrayLike, F: ArrayLike, kind: str = "voronoi") -> sp.csc_matrix:
    r"""Diagonal mass (area) matrix: the surface area each vertex stands for.

    ``kind="barycentric"``: every triangle gives a third of its area to each
    corner, :math:`M_{ii} = \sum_{f \ni i} A_f / 3`.

    ``kind="voronoi"``: the *mixed* Voronoi area of Meyer, Desbrun, Schröder
    and Barr (2003). In a triangle without an obtuse angle, vertex *i* gets
    the part of the triangle closer to *i* than to the other corners,

    .. math:: \frac{1}{8}\left(|e_{ij}|^2 \cot\gamma_k + |e_{ik}|^2 \cot\gamma_j\right),

    with :math:`\gamma_j, \gamma_k` the angles at the other two corners. In an
    obtuse triangle the obtuse corner gets :math:`A_f/2` and the two others
    :math:`A_f/4` each, so the areas stay positive.

    Either way the diagonal sums to the surface area.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    kind : {"voronoi", "barycentric"}

    Returns
    -------
    M : (n, n) scipy.sparse.csc_matrix of float64, diagonal
        Vertices in no face get 0. (libigl 2.6.3 sizes its matrix by the
        largest index in ``F``; it is padded here to ``n``.)
    """
    V, F = _validate.surface_cached(V, F)
    _validate.choice(kind, "kind", tuple(_KINDS))
    return sp.diags(vertex_areas(V, F, kind), format="csc")


def vertex_areas(V, F, kind):
    """The (n,) diagonal of the mass matrix, for already validated ``V, F``."""
    area = np.zeros(len(V))
    diagonal = igl.massmatrix(V, F, _KINDS[kind]).diagonal()
    area[: len(diagonal)] = diagonal
    return area
