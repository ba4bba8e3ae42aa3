"""Chapter 3: harmonic / polyharmonic interpolation and as-rigid-as-possible deformation."""

import igl
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import igltut
from igltut import operators as op

import _meshes


def shipped(name):
    return igltut.read_mesh(igltut.data_path(name))


def size(V):
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


ROTATION = Rotation.from_rotvec([0.3, 0.5, -0.2]).as_matrix()
SHIFT = np.array([0.2, -0.1, 0.4])


# --- harmonic ------------------------------------------------------------------

@pytest.mark.parametrize("perturb", [0.0, 0.3])
def test_harmonic_k1_reproduces_a_linear_function_on_a_flat_mesh(perturb):
    V, F = _meshes.grid(12, 9)
    rng = np.random.default_rng(3)
    inner = (V[:, 0] > 1e-9) & (V[:, 0] < 1 - 1e-9) & (V[:, 1] > 1e-9) & (V[:, 1] < 1 - 1e-9)
    V[inner, :2] += perturb / 12 * rng.uniform(-1, 1, (inner.sum(), 2))  # irregular but flat
    f = 2 * V[:, 0] - 3 * V[:, 1] + 0.5
    b = np.flatnonzero(~inner)
    u = op.harmonic(V, F, b, f[b], k=1)
    assert u.shape == (len(V),)
    np.testing.assert_allclose(u, f, atol=1e-12)
    # several columns at once
    U = op.harmonic(V, F, b, np.column_stack([f[b], -f[b]]), k=1)
    np.testing.assert_allclose(U, np.column_stack([f, -f]), atol=1e-12)


@pytest.mark.parametrize("k, tolerance", [(1, 1e-12), (2, 1e-10), (3, 1e-8), (4, 1e-6)])
def test_harmonic_keeps_constants_to_the_conditioning_of_k(k, tolerance):
    """Constants are k-harmonic; the power of L M^-1 loses about 2.5 digits per k (measured)."""
    V, F = shipped("bump-domain.obj")
    b = np.flatnonzero(np.linalg.norm(V, axis=1) > 1 - 1e-9)
    u = op.harmonic(V, F, b, np.full(len(b), 2.5), k=k)
    np.testing.assert_allclose(u, 2.5, rtol=0, atol=tolerance)


def test_polyharmonic_bump_gets_smoother_with_k():
    """Outer circle 0, inner circle 1: the peak is flat-topped for k = 1 and rounder with k."""
    V, F = shipped("bump-domain.obj")
    r = np.linalg.norm(V[:, :2], axis=1)
    b = np.flatnonzero((r > 1 - 1e-9) | (r < 0.15 + 1e-9))
    bc = (r[b] < 0.5).astype(float)
    Z = [op.harmonic(V, F, b, bc, k=k) for k in (1, 2, 3, 4)]
    for z in Z:
        np.testing.assert_allclose(z[b], bc, atol=1e-12)
    assert Z[0].min() >= -1e-12 and Z[0].max() <= 1 + 1e-12  # k = 1: the maximum principle
    mid = np.flatnonzero(np.abs(r - 0.5) < 0.05)
    means = [z[mid].mean() for z in Z]
    assert means[0] < means[1] < means[2] < means[3]  # the bump widens as k grows
    # regression values on the shipped mesh
    np.testing.assert_allclose(means, [0.3637, 0.5269, 0.5725, 0.6056], atol=1e-4)


def test_biharmonic_field_of_a_translation_is_that_translation_exactly():
    V, F = shipped("decimated-max.obj")
    S = igltut.read_dmat(igltut.data_path("decimated-max-selection.dmat"))
    b = np.flatnonzero(S >= 0)
    D = op.harmonic(V, F, b, np.tile([0.1, -0.2, 0.3], (len(b), 1)), k=2)
    np.testing.assert_allclose(D, np.tile([0.1, -0.2, 0.3], (len(V), 1)), atol=1e-10 * size(V))


def test_harmonic_matches_libigl_and_validates():
    V, F = _meshes.icosphere(2)
    b = np.array([0, 5, 17])
    assert np.array_equal(op.harmonic(V, F, b, [0.0, 1.0, 2.0], k=2),
                          igl.harmonic(V, F, b, np.array([[0.0], [1.0], [2.0]]), 2)[:, 0])
    with pytest.raises(ValueError, match="bc"):
        op.harmonic(V, F, b, [0.0, 1.0])
    with pytest.raises(ValueError, match="b "):
        op.harmonic(V, F, [0, 0, 1], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="b"):
        op.harmonic(V, F, [0, 999], [0.0, 1.0])
    with pytest.raises(ValueError, match="k"):
        op.harmonic(V, F, b, [0.0, 1.0, 2.0], k=0)
    with pytest.raises(ValueError, match="bc"):
        op.harmonic(V, F, b, [0.0, np.nan, 2.0])


# --- ARAP ------------------------------------------------------------------------

def knight():
    V, F = shipped("decimated-knight.off")
    S = igltut.read_dmat(igltut.data_path("decimated-knight-selection.dmat"))
    return V, F, S


@pytest.mark.parametrize("energy", ["spokes_and_rims", "elements"])
def test_arap_rest_pose_is_a_fixed_point(energy):
    V, F, S = knight()
    b = np.flatnonzero(S >= 0)
    arap = op.ARAP(V, F, b, energy=energy)
    U = arap.solve(V[b], iterations=20)
    assert np.abs(U - V).max() <= 1e-12 * size(V)
    assert arap.energies[-1] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("energy", ["spokes_and_rims", "spokes"])
def test_arap_rigid_motion_of_the_handles_moves_the_mesh_rigidly(energy):
    """(Per-face rotations, "elements", converge much more slowly: 0.1 off after 150 iterations.)"""
    V, F = _meshes.icosphere(2)
    b = np.arange(0, len(V), 9)
    target = V @ ROTATION.T + SHIFT
    arap = op.ARAP(V, F, b, energy=energy)
    U = arap.solve(target[b], iterations=150)
    assert np.abs(U - target).max() <= 1e-6 * size(V)
    assert arap.energies[-1] <= 1e-12


@pytest.mark.parametrize("energy", ["spokes_and_rims", "spokes", "elements"])
def test_arap_energy_decreases_monotonically(energy):
    V, F, S = knight()
    b = np.flatnonzero(S >= 0)
    bc = V[b].copy()
    bc[S[b] == 0] += [0.0, 0.12, 0.05]
    arap = op.ARAP(V, F, b, energy=energy)
    arap.solve(bc, iterations=30)
    E = np.array(arap.energies)
    assert len(E) == 31
    assert E[-1] < E[0]
    if energy == "spokes":
        # negative cotangent weights make the paper's energy indefinite on the knight:
        # measured, it rises by about 1e-4 of its size once; documented in ARAP's docstring
        assert np.diff(E).max() <= 2e-4 * abs(E).max()
    else:
        assert np.all(np.diff(E) <= 1e-12 * E[0])


def test_arap_matches_libigl_arap_solve():
    """Same energy, same steps: libigl's solver (float-precision rotations) agrees to ~1e-5."""
    V, F, S = knight()
    b = np.flatnonzero(S >= 0)
    bc = V[b].copy()
    bc[S[b] == 2] += [0.0, 0.1, 0.0]
    ours = op.ARAP(V, F, b).solve(bc, iterations=10)
    data = igl.ARAPData()
    data.energy = igl.ARAP_ENERGY_TYPE_SPOKES_AND_RIMS
    data.max_iter = 10
    igl.arap_precomputation(V, F, 3, b.astype(np.int32), data)
    U0 = V.copy()
    U0[b] = bc
    theirs = igl.arap_solve(bc, data, U0)
    assert np.abs(ours - theirs).max() <= 1e-4 * size(V)


def test_arap_warm_start_continues_the_iterations():
    V, F, S = knight()
    b = np.flatnonzero(S >= 0)
    bc = V[b] + [0.05, 0.0, 0.0] * (S[b] == 1)[:, None]
    arap = op.ARAP(V, F, b)
    once = arap.solve(bc, iterations=6)
    twice = arap.solve(bc, initial=arap.solve(bc, iterations=3), iterations=3)
    np.testing.assert_allclose(twice, once, atol=1e-12)
    np.testing.assert_array_equal(once[b], bc)


def _reference_arap_step(V, F, b, U, energy):
    """One local-global ARAP iteration from U, written term by term (the paper's formulation).

    Terms: the three edges of each face, weight half the cotangent of the opposite angle; each
    group's rotation from an SVD of its covariance; the global step solved with SciPy's spsolve on
    -g times libigl's cotangent Laplacian. Returns (new U, E(U)).
    """
    import scipy.sparse.linalg as spla
    n = len(V)
    terms = []                                     # (start, end, weight, groups)
    for f, (i, j, k) in enumerate(F):
        for o, a, c in ((i, j, k), (j, k, i), (k, i, j)):     # corner o, edge a -> c
            x, y = V[a] - V[o], V[c] - V[o]
            w = 0.5 * np.dot(x, y) / np.linalg.norm(np.cross(x, y))
            groups = {"spokes_and_rims": [i, j, k], "spokes": [a, c], "elements": [n + f]}[energy]
            terms.append((a, c, w, groups))
    S = {}
    for a, c, w, groups in terms:
        for r in groups:
            S[r] = S.get(r, np.zeros((3, 3))) + w * np.outer(V[c] - V[a], U[c] - U[a])
    R = {}
    for r, Sr in S.items():
        P, _, Qt = np.linalg.svd(Sr)
        d = np.sign(np.linalg.det(Qt.T @ P.T))
        R[r] = Qt.T @ np.diag([1, 1, d]) @ P.T     # maximises trace(R S_r)
    E = sum(w * np.sum(((U[c] - U[a]) - R[r] @ (V[c] - V[a])) ** 2) for a, c, w, groups in terms for r in groups)
    rhs = np.zeros((n, 3))
    for a, c, w, groups in terms:
        v = w * sum(R[r] for r in groups) @ (V[c] - V[a])
        rhs[c] += v
        rhs[a] -= v
    K = (-len(terms[0][3]) * igl.cotmatrix(V, F)).tocsr()
    free = np.setdiff1d(np.arange(n), b)
    out = U.copy()
    out[free] = spla.spsolve(K[free][:, free].tocsc(), rhs[free] - K[free][:, b] @ U[b])
    return out, E


@pytest.mark.parametrize("energy", ["spokes_and_rims", "spokes", "elements"])
def test_arap_iterations_equal_the_term_by_term_formulation(energy):
    """The sparse-matrix local step and the Cholesky global step give the paper's iteration to 1e-10."""
    V, F = _meshes.icosphere(1)
    V = V * [1.0, 0.8, 1.3]                        # some obtuse angles, so negative weights too
    b = np.array([0, 3, 7, 20])
    bc = V[b] + [[0.0, 0.0, 0.3], [0.1, 0.0, 0.0], [0.0, -0.2, 0.0], [0.0, 0.0, 0.0]]
    arap = op.ARAP(V, F, b, energy=energy)
    U = V.copy()
    U[b] = bc
    for k in range(1, 4):
        ours = arap.solve(bc, iterations=k)
        U, E = _reference_arap_step(V, F, b, U, energy)
        assert np.abs(ours - U).max() <= 1e-10 * size(V)
        assert arap.energies[k - 1] == pytest.approx(E, rel=1e-10, abs=1e-12)
    _, E = _reference_arap_step(V, F, b, U, energy)
    assert arap.energies[-1] == pytest.approx(E, rel=1e-10, abs=1e-12)   # the last one, computed when read


def test_arap_last_energy_is_the_energy_of_the_result():
    V, F, S = knight()
    b = np.flatnonzero(S >= 0)
    bc = V[b] + [0.0, 0.05, 0.0] * (S[b] == 0)[:, None]
    arap = op.ARAP(V, F, b)
    U = arap.solve(bc, iterations=4)
    E = arap.energies
    assert len(E) == 5 and arap.energies is E and len(arap.energies) == 5   # read twice: not appended twice
    assert E[-1] == pytest.approx(arap.energy(U), rel=1e-12)
    assert E[-1] < E[0]


def test_arap_rest_pose_of_a_larger_mesh_is_a_fixed_point():
    """11381 vertices, thin faces included: the rotations at rest are the identity to rounding."""
    V, F = shipped("camelhead.off")
    b = np.flatnonzero(V[:, 1] < np.quantile(V[:, 1], 0.05))
    arap = op.ARAP(V, F, b)
    U = arap.solve(V[b], iterations=5)
    assert np.abs(U - V).max() <= 1e-12 * size(V)
    # E(1.1 V) = 0.01 sum g c |e|^2: the scale of the energy's terms, which cancel at rest
    assert abs(arap.energies[0]) <= 1e-12 * arap.energy(1.1 * V) / 0.01


def test_polar_rotations_agree_with_the_svd_formula():
    """Newton where det > 0, the SVD elsewhere; more than one block of 8192, every kind of matrix."""
    from igltut.operators._rotations import _svd_rotations, polar_rotations
    rng = np.random.default_rng(5)
    A = rng.standard_normal((9000, 3, 3))
    A[:1000] *= [1.0, 1e-5, 1e-10]                 # ill-conditioned (columns scaled)
    A[1000:1100] *= [1.0, 1.0, 0.0]                # singular
    A[1100:1200] = 0.0
    A[1200:2000] = np.eye(3) + 1e-3 * A[1200:2000]  # near the identity
    A[2000:2100] = -np.eye(3)                       # det < 0: the rotation is not the polar factor
    R = polar_rotations(A.transpose(1, 2, 0)).transpose(2, 0, 1)
    np.testing.assert_allclose(np.einsum("kji,kjl->kil", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-13)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-13)
    good = np.r_[0:1000, 1200:9000]                 # where the SVD's answer is unique
    np.testing.assert_allclose(R[good], _svd_rotations(A[good]), atol=1e-11)
    # the rotation maximises trace(R^T A): no better one nearby
    P = Rotation.from_rotvec(1e-3 * rng.standard_normal((len(A), 3))).as_matrix() @ R
    assert np.all(np.einsum("kij,kij->k", R, A) >= np.einsum("kij,kij->k", P, A) - 1e-12)


def test_arap_global_step_solver_and_its_fallback():
    """Cholesky for a positive definite matrix; LU when the factorization finds it is not."""
    import scipy.sparse as sp
    from igltut.operators.arap import _factor
    for M in ([[4.0, 1.0], [1.0, 3.0]], [[1.0, 2.0], [2.0, 1.0]]):
        A = sp.csr_matrix(np.array(M))
        b = np.array([[3.0, 1.0, 0.0], [3.0, -1.0, 2.0]])
        np.testing.assert_allclose(A @ _factor(A)(b), b, atol=1e-14)


def test_arap_validates():
    V, F, S = knight()
    b = np.flatnonzero(S >= 0)
    with pytest.raises(ValueError, match="energy"):
        op.ARAP(V, F, b, energy="rims")
    with pytest.raises(ValueError, match="handles"):
        op.ARAP(V, F, [1, 1])
    arap = op.ARAP(V, F, b)
    with pytest.raises(ValueError, match="handle_positions"):
        arap.solve(V[b[:-1]])
    with pytest.raises(ValueError, match="handle_positions"):
        arap.solve(np.full((len(b), 3), np.nan))
    with pytest.raises(ValueError, match="initial"):
        arap.solve(V[b], initial=V[:10])
    with pytest.raises(ValueError, match="iterations"):
        arap.solve(V[b], iterations=0)
