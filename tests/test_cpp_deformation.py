"""The C++ tutorial's sections 403, 404, 407 and 409: bounded biharmonic weights, dual-quaternion
skinning, biharmonic coordinates and Kelvinlets. Values: bounds, partition of unity, handle values,
a cross-check against libigl's solver, rigid motions reproduced, the volume under a twist, linear
precision, the Kelvinlet's value at its centre, its decay, and a finite-difference check of the
matrix brushes against the grab brush."""

import igl
import numpy as np
import pytest

import igltut
from igltut import operators as op

import _meshes


# -- bounded biharmonic weights ------------------------------------------------------------------
def _grid_problem():
    """A flat 13 x 13 grid; three handle vertices with one-hot weights."""
    V, F = _meshes.grid(12, 12)
    handles = np.array([0, 6 * 13 + 6, len(V) - 1])   # two corners and the centre
    return V, F, handles, np.eye(3)


def _tet_problem():
    TV, TT = op.tet_grid(5)
    x = TV[:, 0]
    left, right = np.flatnonzero(x == x.min()), np.flatnonzero(x == x.max())
    b = np.concatenate([left, right])
    bc = np.zeros((len(b), 2))
    bc[: len(left), 0] = 1
    bc[len(left):, 1] = 1
    return TV, TT, b, bc


@pytest.mark.parametrize("problem", [_grid_problem, _tet_problem], ids=["triangles", "tetrahedra"])
def test_bbw_are_bounded_a_partition_of_unity_and_take_the_handle_values(problem):
    V, E, b, bc = problem()
    W = op.bounded_biharmonic_weights(V, E, b, bc)
    assert W.shape == (len(V), bc.shape[1]) and W.dtype == np.float64
    assert W.min() >= 0 and W.max() <= 1
    np.testing.assert_allclose(W.sum(axis=1), 1, atol=1e-14)
    np.testing.assert_array_equal(W[b], bc)


def test_bbw_on_triangles_break_the_bounds_without_them():
    """The unbounded biharmonic weights (harmonic, k = 2) leave [0, 1]: the bounds do something."""
    V, F, b, bc = _grid_problem()
    unbounded = op.harmonic(V, F, b, bc, k=2)
    assert unbounded.min() < -1e-3
    W = op.bounded_biharmonic_weights(V, F, b, bc)
    assert np.abs(W - unbounded).max() > 1e-3


def test_bbw_match_libigl_where_its_active_set_converges():
    """On a small tet grid libigl's igl.bbw (given iterations enough) reaches the same minimiser."""
    V, T, b, bc = _tet_problem()
    ours = op.bounded_biharmonic_weights(V, T, b, bc, tolerance=1e-10)
    theirs = igl.bbw(V, T, b, bc, partition_unity=False, max_iter=200)
    theirs = theirs / theirs.sum(axis=1, keepdims=True)
    assert np.abs(ours - theirs).max() < 1e-6


@pytest.mark.slow
def test_bbw_on_the_hand_are_valid():
    """hand.mesh and its skeleton (libigl tutorial 403), loose tolerance to keep the test short."""
    V, T, _ = igl.readMESH(str(igltut.data_path("hand.mesh")))
    C, BE = igltut.read_tgf(igltut.data_path("hand.tgf"))
    b, bc = igl.boundary_conditions(V, T, C, np.zeros(0, np.int64), BE)
    W = op.bounded_biharmonic_weights(V, T, b, bc, tolerance=1e-3)
    assert W.shape == (7234, 20)
    assert W.min() >= 0 and W.max() <= 1
    np.testing.assert_allclose(W.sum(axis=1), 1, atol=1e-13)
    np.testing.assert_array_equal(W[b], bc)


@pytest.mark.parametrize("change, message", [
    (lambda V, E, b, bc: (V, E, b, bc * 0.5), "sum to 1"),
    (lambda V, E, b, bc: (V, E, b, bc * 2 - 0.5), r"\[0, 1\]"),
    (lambda V, E, b, bc: (V, E, np.concatenate([b[:1], b[:-1]]), bc), "more than once"),
    (lambda V, E, b, bc: (V, E[:, :2], b, bc), r"\(m, 3\)"),
    (lambda V, E, b, bc: (V, E, b, bc[:-1]), "rows"),
    (lambda V, E, b, bc: (V, np.vstack([E, [[0, 1, 1]]]), b, bc), "repeat a vertex"),
])
def test_bbw_reject_bad_input_naming_it(change, message):
    V, E, b, bc = change(*_grid_problem())
    with pytest.raises(ValueError, match=message):
        op.bounded_biharmonic_weights(V, E, b, bc)


def test_bbw_reject_a_flat_tetrahedron():
    V, T, b, bc = _tet_problem()
    V = V.copy()
    V = np.vstack([V, V[T[0, :3]].mean(axis=0)])   # a new vertex in the plane of a face
    T = np.vstack([T, [T[0, 0], T[0, 1], T[0, 2], len(V) - 1]])
    with pytest.raises(ValueError, match="flat"):
        op.bounded_biharmonic_weights(V, T, b, bc)


# -- dual-quaternion skinning ---------------------------------------------------------------------
def _rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _random_rotations(k, seed=0):
    q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((k, 3, 3)))
    return q * np.sign(np.linalg.det(q))[:, None, None]


def test_dqs_reproduces_a_rigid_pose_exactly():
    rng = np.random.default_rng(1)
    V = rng.standard_normal((200, 3))
    W = rng.random((200, 4))
    W /= W.sum(axis=1, keepdims=True)
    R, t = _random_rotations(1)[0], np.array([0.3, -2.0, 1.5])
    T = np.tile(np.hstack([R, t[:, None]]), (4, 1, 1))
    expected = V @ R.T + t
    assert np.abs(op.dual_quaternion_skinning(V, W, T) - expected).max() < 1e-12
    assert np.abs(op.linear_blend_skinning(V, W, T) - expected).max() < 1e-12


def test_dqs_with_one_bone_per_vertex_is_rigid_skinning():
    rng = np.random.default_rng(2)
    V = rng.standard_normal((100, 3))
    W = np.eye(3)[rng.integers(0, 3, 100)]
    T = np.concatenate([_random_rotations(3, 3), rng.standard_normal((3, 3, 1))], axis=2)
    assert np.abs(op.dual_quaternion_skinning(V, W, T) - op.rigid_skinning(V, W, T)).max() < 1e-12


def test_dqs_quaternions_survive_half_turns():
    """Rotations by nearly 180 degrees (trace near -1) are converted without cancellation."""
    V = np.random.default_rng(4).standard_normal((20, 3))
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 2, 3]):
        for angle in (np.pi, np.pi - 1e-9, 0.0, 1e-9, 2.0):
            R = _rotation(axis, angle)
            T = np.hstack([R, [[0.0], [1.0], [2.0]]])[None]
            U = op.dual_quaternion_skinning(V, np.ones((20, 1)), T)
            assert np.abs(U - (V @ R.T + [0, 1, 2])).max() < 1e-12


def _cylinder(n_around=32, n_along=60, length=4.0, radius=0.5):
    """A closed tube along x (ends capped by fans), outward oriented."""
    a = np.linspace(0, 2 * np.pi, n_around, endpoint=False)
    x = np.linspace(0, length, n_along)
    V = np.array([[xi, radius * np.cos(t), radius * np.sin(t)] for xi in x for t in a])
    F = []
    for i in range(n_along - 1):
        for j in range(n_around):
            p, q = i * n_around + j, i * n_around + (j + 1) % n_around
            F += [[p, p + n_around, q], [q, p + n_around, q + n_around]]
    V = np.vstack([V, [[0, 0, 0], [length, 0, 0]]])
    c0, c1 = len(V) - 2, len(V) - 1
    last = (n_along - 1) * n_around
    for j in range(n_around):
        F += [[c0, j, (j + 1) % n_around], [c1, last + (j + 1) % n_around, last + j]]
    return V, np.array(F)[:, [0, 2, 1]]


def _volume(V, F):
    return np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6


def test_dqs_keeps_the_volume_of_a_twist_where_lbs_collapses():
    V, F = _cylinder()
    w = np.clip((V[:, 0] - 1.5) / 1.0, 0, 1)   # blend over the middle of the tube
    W = np.column_stack([1 - w, w])
    T = np.array([np.eye(3, 4), np.hstack([_rotation([1, 0, 0], np.radians(160)), np.zeros((3, 1))])])
    rest = _volume(V, F)
    assert rest > 0
    dqs = _volume(op.dual_quaternion_skinning(V, W, T), F) / rest
    lbs = _volume(op.linear_blend_skinning(V, W, T), F) / rest
    assert abs(dqs - 1) < 0.01
    assert lbs < 0.85


def test_dqs_rejects_transforms_that_are_not_rigid():
    V = np.zeros((2, 3))
    W = np.ones((2, 1))
    with pytest.raises(ValueError, match="rigid"):
        op.dual_quaternion_skinning(V, W, [np.hstack([2 * np.eye(3), np.zeros((3, 1))])])
    with pytest.raises(ValueError, match="rigid"):
        op.dual_quaternion_skinning(V, W, [np.hstack([-np.eye(3), np.zeros((3, 1))])])
    with pytest.raises(ValueError, match="sum to 1"):
        op.dual_quaternion_skinning(V, np.full((2, 1), 0.5), [np.eye(3, 4)])


# -- biharmonic coordinates ----------------------------------------------------------------------
def _tets_and_controls():
    TV, TT = op.tet_grid(4)
    controls = np.flatnonzero((np.abs(TV) == 1).sum(axis=1) >= 2)   # the box's edges
    return TV, TT, controls


def test_biharmonic_coordinates_have_linear_precision():
    TV, TT, c = _tets_and_controls()
    W = op.biharmonic_coordinates(TV, TT, c)
    assert W.shape == (len(TV), len(c))
    np.testing.assert_allclose(W[c], np.eye(len(c)), atol=1e-12)
    A = np.array([[1.2, 0.3, -0.4], [0.1, 0.8, 0.5], [-0.2, 0.6, 1.5]])
    t = np.array([3.0, -1.0, 0.5])
    assert np.abs(W @ (TV[c] @ A.T + t) - (TV @ A.T + t)).max() < 1e-10
    assert np.abs(W.sum(axis=1) - 1).max() < 1e-10


def test_biharmonic_coordinates_turn_inverted_tetrahedra_over():
    TV, TT, c = _tets_and_controls()
    flipped = TT.copy()
    flipped[::2] = flipped[::2][:, [1, 0, 2, 3]]
    np.testing.assert_allclose(op.biharmonic_coordinates(TV, flipped, c), op.biharmonic_coordinates(TV, TT, c),
                               atol=1e-12)


def test_biharmonic_coordinates_reject_too_few_or_coplanar_controls():
    TV, TT, c = _tets_and_controls()
    with pytest.raises(ValueError, match="controls"):
        op.biharmonic_coordinates(TV, TT, c[:3])
    flat = np.flatnonzero(TV[:, 2] == -1)
    with pytest.raises(ValueError, match="plane"):
        op.biharmonic_coordinates(TV, TT, flat)
    with pytest.raises(ValueError, match=r"\(m, 4\)"):
        op.biharmonic_coordinates(*_meshes.grid(3, 3), [0, 1, 2, 3])


# -- Kelvinlets ----------------------------------------------------------------------------------
def _ab(nu):
    a = 1 / (4 * np.pi)
    return a, a / (4 * (1 - nu))


@pytest.mark.parametrize("nu", [0.0, 0.25, 0.4, 0.5])
def test_grab_moves_the_centre_by_the_analytic_value(nu):
    a, b = _ab(nu)
    c, f, eps = np.array([0.5, -1.0, 2.0]), np.array([0.3, 0.1, -0.7]), 0.25
    U = op.kelvinlet([c], c, f, eps, "grab", poisson_ratio=nu)
    np.testing.assert_allclose(U[0] - c, (3 * a - 2 * b) / (2 * eps) * f, rtol=1e-14)


def test_grab_decays_like_one_over_distance():
    a, b = _ab(0.4)
    f, eps = np.array([0.0, 0.0, 1.0]), 0.1
    for R in (1e3, 1e4):
        P = np.array([[R, 0.0, 0.0]])     # perpendicular to f: u -> (a - b) / R f
        u = op.kelvinlet(P, np.zeros(3), f, eps)[0] - P[0]
        np.testing.assert_allclose(u, (a - b) / R * f, rtol=1e-6)


@pytest.mark.parametrize("brush, force", [
    ("twist", [0.2, -0.4, 0.9]), ("scale", 0.7), ("pinch", np.diag([1.0, -1.0, 0.0])),
    ("pinch", [[0.3, 0.2, 0.0], [0.2, -0.1, 0.4], [0.0, 0.4, 0.5]])])
def test_matrix_brushes_are_the_grab_brush_differentiated(brush, force):
    """u_F = -sum_k d_k K F[:, k], checked by central differences of grab brushes at c +- h e_k."""
    rng = np.random.default_rng(5)
    V = rng.standard_normal((50, 3))
    c, eps, h = np.array([0.1, 0.2, -0.1]), 0.6, 1e-4
    F = igltut._validate.kelvinlet_force(force, brush)
    expected = np.zeros_like(V)
    for k in range(3):
        e = np.eye(3)[k] * h
        expected += (op.kelvinlet(V, c + e, F[:, k], eps) - op.kelvinlet(V, c - e, F[:, k], eps)) / (2 * h)
    u = op.kelvinlet(V, c, force, eps, brush) - V
    assert np.abs(u - expected).max() < 1e-6 * np.abs(u).max()


def test_twist_turns_and_scale_pushes_along_the_offset():
    a, _ = _ab(0.4)
    c, eps, q = np.zeros(3), 0.5, np.array([0.0, 0.0, 0.3])
    V = np.random.default_rng(6).standard_normal((30, 3))
    u = op.kelvinlet(V, c, q, eps, "twist") - V
    assert np.abs(np.einsum("ij,ij->i", u, V)).max() < 1e-15     # perpendicular to the offset
    assert np.abs(u[:, 2]).max() < 1e-15                           # about the z axis only
    tiny = np.array([[1e-6, 0, 0]])   # near the centre: a rotation at rate 5 a / (2 eps^3) |q|
    np.testing.assert_allclose(op.kelvinlet(tiny, c, q, eps, "twist") - tiny,
                               5 * a / (2 * eps**3) * np.cross(q, tiny), rtol=1e-9)
    s = op.kelvinlet(V, c, 0.2, eps, "scale") - V
    assert np.abs(np.cross(s, V)).max() < 1e-15 and (np.einsum("ij,ij->i", s, V) > 0).all()


def test_kelvinlet_rejects_bad_brushes_and_forces():
    V = np.zeros((1, 3))
    with pytest.raises(ValueError, match="brush"):
        op.kelvinlet(V, np.zeros(3), [1, 0, 0], 1.0, "smudge")
    with pytest.raises(ValueError, match="force"):
        op.kelvinlet(V, np.zeros(3), [1, 0], 1.0)
    with pytest.raises(ValueError, match="symmetric"):
        op.kelvinlet(V, np.zeros(3), [[0, 1, 0], [0, 0, 0], [0, 0, 0]], 1.0, "pinch")
    with pytest.raises(ValueError, match="number"):
        op.kelvinlet(V, np.zeros(3), [1, 2, 3], 1.0, "scale")
    with pytest.raises(ValueError, match="epsilon"):
        op.kelvinlet(V, np.zeros(3), [1, 0, 0], 0.0)
    with pytest.raises(ValueError, match="poisson_ratio"):
        op.kelvinlet(V, np.zeros(3), [1, 0, 0], 1.0, poisson_ratio=0.6)
    with pytest.raises(ValueError, match="center"):
        op.kelvinlet(V, [np.nan, 0, 0], [1, 0, 0], 1.0)
