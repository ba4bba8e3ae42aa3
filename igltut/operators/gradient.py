import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _validate


@_validate.scale_normalized(-1)  # a gradient: 1 / length
def gradient(V: ArrayLike, F: ArrayLike) -> sp.csc_matrix:
    r"""The gradient operator of piecewise-linear functions, per face.

    A function ``u`` given at the vertices and linear in each triangle has a
    constant gradient in each triangle,

    .. math:: \nabla u|_f = \sum_{i \in f} u_i \nabla\phi_i,
              \qquad \nabla\phi_i = \frac{n_f \times e_i}{2 A_f},

    with :math:`e_i` the edge opposite corner *i* (counter-clockwise) and
    :math:`\phi_i` the hat function of vertex *i* (e.g. Botsch et al. 2010,
    "Polygon Mesh Processing").

    Stacking (libigl's ``grad``, checked numerically): the rows come in three
    blocks of ``m``, all x components, then all y, then all z, so
    ``(G @ u)[f]``, ``[m + f]`` and ``[2 m + f]`` are the x, y, z
    components on face ``f``. :func:`face_vectors` turns ``G @ u`` into an
    (m, 3) array.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Every face must have a positive area (the gradient divides by it).

    Returns
    -------
    G : (3 m, n) scipy.sparse.csc_matrix of float64
    """
    V, F = _validate.surface_cached(V, F)
    _validate.positive_areas_once(V, F, "gradient")
    return igl.grad(V, F)


def face_vectors(g: ArrayLike) -> np.ndarray:
    """Reshape a stacked per-face vector field, such as ``gradient(V, F) @ u``, to (m, 3).

    Parameters
    ----------
    g : (3 m,) array_like of float
        x components of all faces, then y, then z (the stacking of
        :func:`gradient`).

    Returns
    -------
    (m, 3) float64
        Row ``f`` is the vector on face ``f``.
    """
    g = _validate.matrix(g, "g")
    if g.ndim == 2 and g.shape[1] == 1:
        g = g[:, 0]
    if g.ndim != 1 or g.shape[0] % 3 != 0:
        raise ValueError(f"g must have shape (3 m,) as returned by gradient(V, F) @ u, got {g.shape}")
    return np.ascontiguousarray(g.reshape(3, -1).T)
