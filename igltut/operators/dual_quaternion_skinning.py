import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def dual_quaternion_skinning(V: ArrayLike, W: ArrayLike, T: ArrayLike) -> np.ndarray:
    r"""Dual-quaternion skinning (DQS): blend the bones' rigid motions as unit dual quaternions.

    Each bone's rigid transform ``x -> R x + t`` is written as a unit dual
    quaternion :math:`\hat q = q_0 + \varepsilon\, q_\varepsilon` with ``q_0``
    the unit quaternion of ``R`` and :math:`q_\varepsilon = \tfrac12 (0, t)\, q_0`.
    A vertex blends its bones' dual quaternions with its weights and
    normalises the sum,

    .. math:: \hat b_i = \sum_b W_{ib}\, s_{ib}\, \hat q_b, \qquad
              \hat c_i = \hat b_i / \lVert b_{i,0} \rVert,

    where the signs :math:`s_{ib} = \pm 1` put every :math:`q_{b,0}` in the
    hemisphere of the vertex's heaviest bone (q and -q are the same
    rotation). The normalised blend is again a rigid motion (rotation
    :math:`c_0`, translation :math:`2\, c_\varepsilon c_0^*`), which moves
    the vertex: :math:`v_i' = c_0 v_i c_0^* + 2\, c_\varepsilon c_0^*`. So
    a twist keeps the skin's volume where linear blend skinning collapses
    ("candy wrapper"), at the price of a slight bulge at bent joints
    (Kavan, Collins, Žára, O'Sullivan, "Geometric skinning with approximate
    dual quaternion blending", ACM TOG 27(4), 2008).

    Parameters
    ----------
    V : (n, 3) array_like of float
        Rest positions.
    W : (n, B) array_like of float
        Skinning weights, each row summing to one (checked).
    T : (B, 3, 4) array_like of float
        One rigid transform ``[R | t]`` per bone (a rest point x goes to
        R x + t), as for :func:`linear_blend_skinning`. Each R must be a
        rotation (orthonormal within 1e-6, determinant +1): a dual quaternion
        holds no scaling or shear.

    Returns
    -------
    U : (n, 3) float64
        Posed positions.

    Notes
    -----
    A vertex whose bones all share one transform moves by exactly that
    transform, so a rigid pose (the same T for every bone) is reproduced.
    A blend whose rotation part cancels (two bones rotated by 180 degrees
    from each other, equal weights) has no direction and raises
    ``ValueError``. libigl's C++ ``igl::dqs`` is not bound in its Python
    package 2.6.3; this is numpy. A similarity of the rest mesh with every
    bone transform conjugated moves ``U`` by the same similarity.
    """
    V, W, T = _validate.skinning_inputs(V, W, T)
    _validate.rotations(T[:, :, :3], "T")
    q0 = _quaternions(T[:, :, :3])                      # (B, 4): w, x, y, z
    qe = 0.5 * _product(np.column_stack([np.zeros(len(T)), T[:, :, 3]]), q0)
    pivot = q0[np.argmax(W, axis=1)]                    # each vertex's heaviest bone
    signed = W * np.sign(pivot @ q0.T + (pivot @ q0.T == 0))   # (n, B), q0 flipped into its hemisphere
    b0, be = signed @ q0, signed @ qe
    norm = np.linalg.norm(b0, axis=1)
    scale = np.abs(W).sum(axis=1)
    if (norm <= 1e-12 * scale).any():
        i = int(np.argmin(norm / scale))
        raise ValueError(f"dual_quaternion_skinning: the rotations blended at vertex {i} cancel "
                         "(its bones turn by opposite half-turns): the blend has no rotation")
    c0, ce = b0 / norm[:, None], be / norm[:, None]
    w, u = c0[:, :1], c0[:, 1:]
    rotated = V + 2 * np.cross(u, np.cross(u, V) + w * V)       # c0 v c0*
    moved = 2 * (w * ce[:, 1:] - ce[:, :1] * u + np.cross(u, ce[:, 1:]))  # vector part of 2 ce c0*
    U = rotated + moved
    _validate.finite_result(U, "dual_quaternion_skinning", why="the translations times the positions exceed float64")
    return U


def _product(p, q):
    """Hamilton products of quaternion rows (w, x, y, z): (k, 4) x (k, 4) -> (k, 4)."""
    pw, pv, qw, qv = p[:, :1], p[:, 1:], q[:, :1], q[:, 1:]
    return np.column_stack([pw * qw - np.sum(pv * qv, axis=1, keepdims=True),
                            pw * qv + qw * pv + np.cross(pv, qv)])


def _quaternions(R):
    """Unit quaternions (w, x, y, z) of rotation matrices (k, 3, 3), from the largest of the four
    candidates 4 w^2 = 1 + tr R, 4 x^2 = 1 + R_xx - R_yy - R_zz, ... (Shepperd 1978: no cancellation)."""
    d = np.stack([np.trace(R, axis1=1, axis2=2), R[:, 0, 0], R[:, 1, 1], R[:, 2, 2]], axis=1)
    big = np.stack([1 + d[:, 0], 1 + 2 * d[:, 1] - d[:, 0], 1 + 2 * d[:, 2] - d[:, 0],
                    1 + 2 * d[:, 3] - d[:, 0]], axis=1)           # 4 w^2, 4 x^2, 4 y^2, 4 z^2
    k = np.argmax(big, axis=1)
    r = np.sqrt(big[np.arange(len(R)), k])                        # 2 |largest component|
    sx, sy, sz = R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]  # 4 w x, 4 w y, 4 w z
    pxy, pxz, pyz = R[:, 0, 1] + R[:, 1, 0], R[:, 0, 2] + R[:, 2, 0], R[:, 1, 2] + R[:, 2, 1]  # 4 x y, ...
    rows = np.array([[r * r, sx, sy, sz], [sx, r * r, pxy, pxz], [sy, pxy, r * r, pyz], [sz, pxz, pyz, r * r]])
    q = rows[k, :, np.arange(len(R))] / (2 * r[:, None])          # (4 c_k c_j) / (4 |c_k|)
    return q / np.linalg.norm(q, axis=1, keepdims=True)
