import igl
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(0)  # cotangents of angles: the same at every scale
def cotangent_laplacian(V: ArrayLike, F: ArrayLike) -> sp.csc_matrix:
    r"""The cotangent Laplacian (stiffness matrix), with libigl's sign convention.

    .. math::

        L_{ij} = \tfrac12 (\cot\alpha_{ij} + \cot\beta_{ij}) \quad (i \ne j),
        \qquad L_{ii} = -\sum_{j \ne i} L_{ij},

    where :math:`\alpha_{ij}, \beta_{ij}` are the angles opposite the edge
    *ij* in its one or two faces (Pinkall and Polthier 1993; Meyer et al.
    2003). ``L`` is symmetric and negative semi-definite, its rows sum to
    zero, and ``M^{-1} L`` (``M`` from :func:`mass_matrix`) approximates the
    Laplace-Beltrami operator. It is *integrated*: ``(L u)_i`` is an integral
    over the area of vertex *i*. Obtuse angles make some off-diagonal entries
    negative.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        No triangle may be thinner than 1e-6 (height over longest edge):
        libigl's cotangents of such needles lose their digits, then turn NaN,
        so they raise ``ValueError`` (see
        :func:`igltut._validate.cotangents_defined` for the measurements).

    Returns
    -------
    L : (n, n) scipy.sparse.csc_matrix of float64
    """
    V, F = _validate.surface_once(V, F, "cotangent_laplacian")  # with cotangents_defined, once per mesh
    return igl.cotmatrix(V, F)
