import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def linear_blend_skinning(V: ArrayLike, W: ArrayLike, T: ArrayLike) -> np.ndarray:
    r"""Linear blend skinning (LBS): each vertex moves by the weighted average of its bones' transforms.

    .. math:: v_i' = \Big(\sum_b W_{ib} \, [R_b \mid t_b]\Big) \begin{pmatrix} v_i \\ 1 \end{pmatrix}

    (Magnenat-Thalmann et al. 1988; Lewis et al. 2000). It is linear in the
    transforms, hence fast: the posed mesh is one product ``M T`` of an
    (n, 4B) matrix of weights times rest coordinates (libigl's
    ``lbs_matrix``) with the (4B, 3) stack of transposed transforms. An
    average of rotations is not a rotation: where bones twist or bend
    strongly, the blend shrinks the volume ("candy wrapper", collapsing
    elbows).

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
    blended = (W @ T.reshape(len(T), 12)).reshape(-1, 3, 4)   # each vertex's averaged transform
    U = np.einsum("nxy,ny->nx", blended[:, :, :3], V) + blended[:, :, 3]
    _validate.finite_result(U, "linear_blend_skinning", why="the transforms times the positions exceed float64")
    return U
