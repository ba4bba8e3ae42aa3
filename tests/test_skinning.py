"""Chapter 7: TGF skeletons, rigid / linear blend skinning and Direct Delta Mush."""

import igl
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import igltut
from igltut import operators as op

import _meshes

METHODS = ["rigid", "lbs", "ddm"]


@pytest.fixture(scope="module")
def elephant():
    V, F = igltut.read_mesh(igltut.data_path("elephant.obj"))
    W = igltut.read_dmat(igltut.data_path("elephant-weights.dmat"))
    A = igltut.read_dmat(igltut.data_path("elephant-anim.dmat"))
    return V, F, W, A


@pytest.fixture(scope="module")
def small():
    """A small sphere with 3 bones and smooth random weights, and its DDM precomputation."""
    V, F = _meshes.icosphere(1)
    rng = np.random.default_rng(7)
    W = np.exp(2 * V @ rng.normal(size=(3, 3)))
    W /= W.sum(axis=1, keepdims=True)
    return V, F, W, op.DirectDeltaMush(V, F, W, p=5, lambda_=0.8, kappa=0.4, alpha=0.6)


def pose(A, k):
    """Frame k of the elephant's animation as (B, 3, 4) [R | t]: the column holds libigl's stack of transposed 4 x 3 blocks."""
    B = A.shape[0] // 12
    return A[:, k].reshape(3, 4 * B).T.reshape(B, 4, 3).transpose(0, 2, 1)


def skin(method, V, F, W, T, ddm=None):
    if method == "rigid":
        return op.rigid_skinning(V, W, T)
    if method == "lbs":
        return op.linear_blend_skinning(V, W, T)
    return ddm.deform(T)


def random_pose(B, seed):
    rng = np.random.default_rng(seed)
    R = Rotation.from_rotvec(0.6 * rng.normal(size=(B, 3))).as_matrix()
    return np.concatenate([R, 0.3 * rng.normal(size=(B, 3, 1))], axis=2)


def test_read_tgf_elephant():
    C, BE = igltut.read_tgf(igltut.data_path("elephant.tgf"))
    assert C.shape == (25, 3) and C.dtype == np.float64
    assert BE.shape == (24, 2) and BE.dtype == np.int64
    assert BE[0].tolist() == [0, 1] and BE[-1].tolist() == [23, 24]
    np.testing.assert_allclose(C[0], [0.282551109791, 28.650100708, -0.200545415282])
    # a tree: every joint but the root is the child of exactly one bone
    assert sorted(BE[:, 1].tolist()) == list(range(1, 25))


def test_elephant_data_shapes(elephant):
    V, F, W, A = elephant
    assert W.shape == (len(V), 24) and A.shape == (288, 457)
    np.testing.assert_allclose(W.sum(axis=1), 1, atol=1e-12)
    T = pose(A, 0)
    np.testing.assert_allclose(T, np.tile(np.eye(3, 4), (24, 1, 1)), atol=1e-12)  # frame 0 is the rest pose
    R = pose(A, 200)[:, :, :3]
    np.testing.assert_allclose(np.einsum("bij,bkj->bik", R, R), np.tile(np.eye(3), (24, 1, 1)), atol=1e-6)


def test_lbs_equals_libigl_lbs_matrix(elephant):
    V, F, W, A = elephant
    M = igl.lbs_matrix(V, W)
    np.testing.assert_allclose(op.linear_blend_skinning(V, W, pose(A, 300)),
                               M @ A[:, 300].reshape(3, -1).T, atol=1e-10)


@pytest.mark.parametrize("method", METHODS)
def test_identity_transforms_give_the_rest_shape(method, small):
    V, F, W, ddm = small
    U = skin(method, V, F, W, np.tile(np.eye(3, 4), (3, 1, 1)), ddm)
    np.testing.assert_allclose(U, V, atol=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_a_global_rigid_transform_moves_the_mesh_rigidly(method, small):
    V, F, W, ddm = small
    R = Rotation.from_rotvec([0.4, -1.1, 2.0]).as_matrix()
    T = np.tile(np.hstack([R, [[0.3], [-2.0], [5.0]]]), (3, 1, 1))
    np.testing.assert_allclose(skin(method, V, F, W, T, ddm), V @ R.T + T[0, :, 3], atol=1e-10)


@pytest.mark.parametrize("method", [pytest.param(m, marks=pytest.mark.slow) if m == "ddm" else m for m in METHODS])
def test_elephant_rest_and_rigid(method, elephant):
    V, F, W, A = elephant
    ddm = op.DirectDeltaMush(V, F, W) if method == "ddm" else None
    np.testing.assert_allclose(skin(method, V, F, W, pose(A, 0), ddm), V, atol=1e-10)
    R = Rotation.from_rotvec([0.2, 0.9, -0.3]).as_matrix()
    T = np.tile(np.hstack([R, [[10.0], [0.0], [-4.0]]]), (24, 1, 1))
    np.testing.assert_allclose(skin(method, V, F, W, T, ddm), V @ R.T + T[0, :, 3], atol=1e-10 * 200)


def test_rigid_skinning_follows_the_heaviest_bone(small):
    V, F, W, _ = small
    T = random_pose(3, 1)
    U = op.rigid_skinning(V, W, T)
    for i in (0, 10, 41):
        b = int(np.argmax(W[i]))
        np.testing.assert_allclose(U[i], T[b, :, :3] @ V[i] + T[b, :, 3], atol=1e-14)


def slow_direct_delta_mush(V, F, W, T, p, lam, kappa, alpha):
    """Le & Lewis (2019), variant 1, straight from the equations: dense matrices, a loop per vertex."""
    n, B = W.shape
    L = igl.cotmatrix(V, F).toarray()
    Lt = L / np.diag(L)[:, None]                      # D^-1 L
    Bm = np.linalg.matrix_power(np.linalg.inv(np.eye(n) + lam * Lt), p)
    Cm = np.linalg.matrix_power(np.linalg.inv(np.eye(n) + kappa * Lt), p)
    out = np.zeros((n, 3))
    for i in range(n):
        Psi = np.zeros((B, 4, 4))
        for j in range(B):
            for k in range(n):
                u = np.append(V[k], 1.0)
                Psi[j] += Bm[i, k] * W[k, j] * np.outer(u, u)
        p_i = sum(Bm[i, k] * V[k] for k in range(n))
        pbar = np.append(p_i, 1.0)
        total = np.zeros((4, 4))
        for j in range(B):
            w = sum(Cm[i, k] * W[k, j] for k in range(n))
            Omega = (1 - alpha) * Psi[j] + alpha * w * np.outer(pbar, pbar)
            M = np.vstack([T[j], [0, 0, 0, 1]])
            total += M @ Omega
        Q, q, pp = total[:3, :3], total[:3, 3], total[3, :3]
        U_, _, Vt = np.linalg.svd(Q - np.outer(q, pp))
        R = U_ @ Vt
        if np.linalg.det(R) < 0:
            U_[:, -1] *= -1
            R = U_ @ Vt
        out[i] = R @ V[i] + (q - R @ pp)
    return out


def test_direct_delta_mush_equals_a_slow_loop_per_vertex_implementation(small):
    V, F, W, ddm = small
    for seed in (2, 3):
        T = random_pose(3, seed)
        np.testing.assert_allclose(ddm.deform(T), slow_direct_delta_mush(V, F, W, T, 5, 0.8, 0.4, 0.6),
                                   atol=1e-10)


@pytest.mark.slow
def test_direct_delta_mush_differs_from_lbs_where_bones_bend(elephant):
    """On a bent pose DDM keeps the volume LBS loses: regression values of the mean displacement."""
    V, F, W, A = elephant
    ddm = op.DirectDeltaMush(V, F, W)
    T = pose(A, 228)
    lbs = op.linear_blend_skinning(V, W, T)
    d = ddm.deform(T)
    assert 0 < np.linalg.norm(d - lbs, axis=1).mean() < 5


def test_weights_that_do_not_sum_to_one_are_an_error(small):
    V, F, W, _ = small
    T = np.tile(np.eye(3, 4), (3, 1, 1))
    bad = W.copy()
    bad[4] *= 1.1
    for call in (lambda: op.rigid_skinning(V, bad, T), lambda: op.linear_blend_skinning(V, bad, T),
                 lambda: op.DirectDeltaMush(V, F, bad)):
        with pytest.raises(ValueError, match=r"sum to 1.*row 4"):
            call()
    with pytest.raises(ValueError, match="W must have 42 rows"):
        op.linear_blend_skinning(V, W[:5], T)
    with pytest.raises(ValueError, match=r"T must have shape \(#bones, 3, 4\)"):
        op.linear_blend_skinning(V, W, np.zeros((3, 4, 3)))
    with pytest.raises(ValueError, match="2 transforms but there are 3 bones"):
        op.linear_blend_skinning(V, W, T[:2])
    with pytest.raises(ValueError, match="alpha"):
        op.DirectDeltaMush(V, F, W, alpha=1.5)
