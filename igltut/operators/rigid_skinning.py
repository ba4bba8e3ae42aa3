import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def rigid_skinning(V: ArrayLike, W: ArrayLike, T: ArrayLike) -> np.ndarray:
    r"""Rigid skinning: each vertex moves with the one bone of largest weight.

    .. math:: v_i' = R_{b(i)} v_i + t_{b(i)}, \qquad b(i) = \arg\max_b W_{ib}

    The simplest skinning (Magnenat-Thalmann et al. 1988 call it rigid
    binding): every part of the mesh is rigid, and the surface tears at the
    boundaries between bones. Ties go to the lower bone index.

    Parameters
    ----------
    V : (n, 3) array_like of float
        Rest positions.
    W : (n, B) array_like of float
        Skinning weights, each row summing to one (checked).
    T : (B, 3, 4) array_like of float
        One affine transform ``[R | t]`` per bone: a rest point x goes to R x + t.

    Returns
    -------
    U : (n, 3) float64
        Posed positions.

    Notes
    -----
    A similarity ``S: x -> s R x + t`` applied to ``V``, with every bone
    transform conjugated (``S T_b S^-1``), moves ``U`` by ``S``. Only
    products and sums of the inputs are formed (no squared lengths), so any
    size from 1e-150 to 1e150 works without rescaling; a result beyond
    float64's range raises instead of returning inf.
    """
    V, W, T = _validate.skinning_inputs(V, W, T)
    b = np.argmax(W, axis=1)
    U = np.einsum("nxy,ny->nx", T[b, :, :3], V) + T[b, :, 3]
    _validate.finite_result(U, "rigid_skinning", why="the transforms times the positions exceed float64")
    return U
