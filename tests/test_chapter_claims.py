"""The formulas and claims about libigl that the chapters' prose states, evaluated.

Each test computes what a sentence of a chapter says (an energy identity, a sign, a ratio, a
fact about libigl 2.6.3), so that a wrong formula or a changed library fails here as well as in
the notebook. The chapter and cell are named in each test.
"""

import subprocess
import sys

import igl
import numpy as np
import pytest
import scipy.sparse as sp

import igltut
from igltut import operators as op
from _meshes import grid, perturbed_grid


def _read(name):
    return igltut.read_mesh(igltut.data_path(name))


def _signed_areas(uv, F):
    e1, e2 = uv[F[:, 1]] - uv[F[:, 0]], uv[F[:, 2]] - uv[F[:, 0]]
    return 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])


# -- chapter 2 ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def cheburashka():
    V, F = _read("cheburashka.off")
    L = op.cotangent_laplacian(V, F)
    M = op.mass_matrix(V, F, kind="voronoi")
    Q = (L.T @ sp.diags(1 / M.diagonal()) @ L).tocsc()
    return V, F, L, Q


def test_ch2_biharmonic_interpolation_overshoots_where_harmonic_cannot(cheburashka):
    V, F, L, Q = cheburashka
    known, values = np.array([4331, 5957]), np.array([1.0, -1.0])
    z = op.min_quad_with_fixed(Q, None, known, values)
    assert z.max() == pytest.approx(1.574, abs=5e-4) and z.min() == pytest.approx(-1.017, abs=5e-4)
    assert np.mean(np.abs(z) > 1) > 0.1           # a colour range of [-1, 1] saturates much of it
    assert np.abs(z).max() < 1.6                  # the chapter's symmetric range holds all of it
    h = op.min_quad_with_fixed(-L, None, known, values)
    assert -1 - 1e-12 <= h.min() and h.max() <= 1 + 1e-12   # maximum principle


def test_ch2_the_tutorials_pair_constraint_makes_two_values_equal(cheburashka):
    V, F, L, Q = cheburashka
    c, d = 6074, 6523
    Aeq = sp.csr_matrix(([1.0, -1.0], ([0, 0], [c, d])), shape=(1, len(V)))
    free = op.min_quad_with_fixed(Q, None, [4331, 5957], [1.0, -1.0])
    z = op.min_quad_with_fixed(Q, None, [4331, 5957], [1.0, -1.0], Aeq, [0.0])
    assert abs(free[c] - free[d]) > 0.05
    assert abs(z[c] - z[d]) < 1e-12
    assert z @ (Q @ z) > free @ (Q @ free)        # the constraint costs energy


def test_ch2_igl_spectra_eigs_exists_and_agrees_with_scipy():
    import igl.spectra
    assert not hasattr(igl, "eigs")
    V, F = perturbed_grid(14, 12)
    lam, U = op.eigen_decomposition(V, F, 6)
    M = op.mass_matrix(V, F)
    U2, lam2 = igl.spectra.eigs((-op.cotangent_laplacian(V, F)).tocsc(), M.tocsc(), 6, igl.spectra.EIGS_TYPE_SM)
    assert np.all(np.diff(lam2) < 0)              # libigl: largest first
    order = np.argsort(lam2)
    assert np.allclose(lam2[order], lam, rtol=1e-6, atol=1e-6)
    assert np.all(np.abs(np.einsum("ik,ik->k", U, M @ U2[:, order])) > 1 - 1e-8)


# -- chapter 3 ---------------------------------------------------------------------------
def _polyharmonic_energy(L, m, z, k, sign=True):
    s = -1.0 if sign else 1.0
    y = s * (L @ z)
    for _ in range(k - 1):
        y = s * (L @ (y / m))
    return float(z @ y)


@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_ch3_harmonic_minimises_the_signed_polyharmonic_energy(k):
    V, F = perturbed_grid(16, 14, height=0.0)
    L, m = op.cotangent_laplacian(V, F), op.mass_matrix(V, F).diagonal()
    r = np.linalg.norm(V[:, :2] - V[:, :2].mean(0), axis=1)
    b = np.flatnonzero((r > 0.45) | (r < 0.1))
    bc = (r[b] < 0.2).astype(float)
    z = op.harmonic(V, F, b, bc, k=k)
    E = _polyharmonic_energy(L, m, z, k)
    assert E > 0
    # without (-1)^k the quadratic form is <= 0 for odd k (libigl's L is negative semi-definite)
    assert np.sign(_polyharmonic_energy(L, m, z, k, sign=False)) == (-1) ** k
    free = np.setdiff1d(np.arange(len(V)), b)
    rng = np.random.default_rng(k)
    for _ in range(3):
        dz = np.zeros(len(V))
        dz[free] = 1e-3 * rng.standard_normal(len(free))
        assert _polyharmonic_energy(L, m, z + dz, k) > E


def test_ch3_bump_domain_is_a_square_disk_with_an_inner_fixed_disk():
    V, F = _read("bump-domain.obj")
    assert np.allclose(V.min(0), [-1.1, -1.1, 0]) and np.allclose(V.max(0), [1.1, 1.1, 0])
    assert len(op.boundary_loop(F)) == len(op.boundary_facets(F))   # one loop holds every boundary edge
    r = np.linalg.norm(V[:, :2], axis=1)
    assert r[op.boundary_loop(F)].min() > 1.0                       # the loop is the square's edge
    assert (r <= 0.15 + 1e-9).sum() == 77                           # a filled inner disk, no hole


def test_ch3_max_labels_are_back_chin_and_nose():
    V, F = _read("decimated-max.obj")
    S = igltut.read_dmat(igltut.data_path("decimated-max-selection.dmat")).astype(int)
    assert np.ptp(V[:, 1]) == max(np.ptp(V, axis=0))                # the bust stands along y
    assert S[np.argmin(V[:, 2])] == 2                               # the nose tip (front is -z)
    assert V[S == 1, 1].mean() < V[S == 2, 1].mean()                # the chin below the nose
    assert V[S == 0, 2].mean() > V[S == 2, 2].mean() + 100          # label 0 at the back


def test_ch3_igl_ARAP_is_a_mapping_energy_type():
    assert igl.ARAP == igl.MappingEnergyType.ARAP
    assert "ARAP_ENERGY_TYPE_SPOKES_AND_RIMS" in dir(igl.ARAPEnergyType)


# -- chapter 4 ---------------------------------------------------------------------------
def test_ch4_lscm_identity_has_the_factor_two():
    V, F = perturbed_grid(12, 9, amplitude=0.2, height=0.3)
    b = op.boundary_loop(F)
    uv = op.lscm(V, F, [b[0], b[len(b) // 2]], [[0.0, 0.0], [1.0, 0.0]])
    A, m = op.face_areas(V, F), len(F)
    G = op.gradient(V, F)
    gu, gv = [(G @ uv[:, i]).reshape(3, m).T for i in (0, 1)]
    lhs = (A * np.sum((gv - np.cross(op.face_normals(V, F), gu)) ** 2, axis=1)).sum()
    E_D = 0.5 * np.einsum("ij,ij->", uv, -(op.cotangent_laplacian(V, F) @ uv))
    area = _signed_areas(uv, F).sum()
    assert lhs == pytest.approx(2 * (E_D - area), rel=1e-9)
    assert lhs > 1e-6                              # a curved surface: not exactly conformal
    assert abs(lhs - (E_D - area)) > 0.4 * lhs     # the formula without the 2 is wrong


# -- chapter 5 ---------------------------------------------------------------------------
AO_SCRIPT = """
import sys, numpy as np, igltut
from igltut import operators as op
V, F = igltut.read_mesh(igltut.data_path("fertility.off"))
a, b = op.ambient_occlusion(V, F, samples=20), op.ambient_occlusion(V, F, samples=20)
sys.stdout.write(repr((a.tobytes().hex()[:4000], bool(np.array_equal(a, b)))))
"""


@pytest.mark.slow
def test_ch5_libigl_rays_repeat_in_a_fresh_process_and_continue_within_one():
    runs = [subprocess.run([sys.executable, "-c", AO_SCRIPT], capture_output=True, text=True, check=True).stdout
            for _ in range(2)]
    (first, same_within), (second, _) = eval(runs[0]), eval(runs[1])
    assert first == second          # unseeded rand(): a fresh process starts the same sequence
    assert not same_within          # the next call continues it


def test_ch5_per_vertex_errors_are_correlated():
    V, F = _read("fertility.off")
    K = 20
    runs = np.array([op.ambient_occlusion(V, F, samples=K) for _ in range(8)])
    A = runs.mean(axis=0)
    independent = np.sqrt(np.mean(A * (1 - A)) / (K * len(V)))
    assert runs.mean(axis=1).std(ddof=1) > 3 * independent


# -- chapter 6 ---------------------------------------------------------------------------
def test_ch6_loop_subdivision_uses_warrens_vertex_weights():
    V, F = _read("decimated-knight.off")
    U, _ = op.loop_subdivision(V, F, 1)
    A = sp.csr_matrix((np.ones(6 * len(F)), (F[:, [0, 1, 2, 1, 2, 0]].ravel(), F[:, [1, 2, 0, 0, 1, 2]].ravel())),
                      shape=(len(V), len(V)))
    A.data[:] = 1.0
    k = np.asarray(A.sum(axis=1)).ravel()
    beta = np.where(k == 3, 3 / 16, 3 / (8 * k))
    expected = (1 - k * beta)[:, None] * V + beta[:, None] * (A @ V)
    assert np.abs(U[: len(V)] - expected).max() < 1e-12


def test_ch6_valence_defect_sums_to_six_chi():
    V, F = _read("bunny_small.off")
    val = np.bincount(np.unique(np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), 1), axis=0).ravel())
    assert (6 - val).sum() == 6 * 2


# -- chapter 7 ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def elephant():
    V, F = _read("elephant.obj")
    W = igltut.read_dmat(igltut.data_path("elephant-weights.dmat"))
    A = igltut.read_dmat(igltut.data_path("elephant-anim.dmat"))
    n = W.shape[1]
    T = A[:, 300].reshape(3, 4 * n).T.reshape(n, 4, 3).transpose(0, 2, 1)
    return V, F, W, T


def _areas(U, F):
    return 0.5 * np.linalg.norm(np.cross(U[F[:, 1]] - U[F[:, 0]], U[F[:, 2]] - U[F[:, 0]]), axis=1)


def test_ch7_rigid_skinning_keeps_areas_inside_bones_not_at_seams(elephant):
    V, F, W, T = elephant
    ratio = _areas(op.rigid_skinning(V, W, T), F) / _areas(V, F)
    owner = W.argmax(axis=1)[F]
    inside = (owner[:, 0] == owner[:, 1]) & (owner[:, 1] == owner[:, 2])
    assert np.abs(ratio[inside] - 1).max() < 1e-9
    assert np.percentile(ratio, 1) == pytest.approx(0.75, abs=0.005)
    assert ratio[~inside].min() < 0.5


@pytest.mark.slow
def test_ch7_direct_delta_mush_shrinks_less_than_lbs_but_does_shrink(elephant):
    V, F, W, T = elephant
    lbs = np.percentile(_areas(op.linear_blend_skinning(V, W, T), F) / _areas(V, F), 1)
    ddm = np.percentile(_areas(op.DirectDeltaMush(V, F, W).deform(T), F) / _areas(V, F), 1)
    assert lbs == pytest.approx(0.29, abs=0.005)
    assert ddm == pytest.approx(0.43, abs=0.005)


def test_ch2_igl_min_quad_with_fixed_with_nothing_fixed_fails_or_returns_garbage(cheburashka):
    V, F, L, Q = cheburashka
    n = len(V)
    empty = (np.zeros(0, np.int64), np.zeros((0, 1)), sp.csc_matrix((0, n)), np.zeros((0, 1)), True)
    with pytest.raises(RuntimeError, match="Optimization failed"):
        igl.min_quad_with_fixed(Q, np.zeros((n, 1)), *empty)
    Vs, Fs = _read("2triangles.off")
    Ls = igl.cotmatrix(Vs, Fs)
    z = igl.min_quad_with_fixed((-Ls).tocsc(), np.ones((4, 1)), *empty[:2], sp.csc_matrix((0, 4)), *empty[3:])
    assert np.abs(z).max() > 1e10      # no error, no NaN: garbage
    with pytest.raises(ValueError, match="not positive definite"):
        op.min_quad_with_fixed(Q, None, [], [])
