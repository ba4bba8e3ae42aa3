"""Chapter 4: harmonic, LSCM and ARAP parametrizations, their distortion, quad planarity."""

import igl
import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import igltut
from igltut import operators as op
from igltut.operators.uv_distortion import face_jacobians, local_frames

from _meshes import grid, icosphere, perturbed_grid


@pytest.fixture(scope="module")
def camel():
    V, F = igltut.read_mesh(igltut.data_path("camelhead.off"))
    return V, F, op.harmonic_parametrization(V, F)


@pytest.fixture(scope="module")
def quads():
    return igltut.read_mesh(igltut.data_path("inspired_mesh_quads_Conjugate.off"), polygons=True)


def boundary(F):
    return igl.boundary_loop(np.asarray(F, dtype=np.int64))


def areas(V, F):
    return op.face_areas(V, F)


def energy(V, F, uv):
    """Area-weighted mean of the isometric distortion: the ARAP energy over the total area."""
    A = areas(V, F)
    return float((A * op.uv_distortion(V, F, uv, "isometric")).sum() / A.sum())


def best_scaled(V, F, uv):
    """uv scaled by the factor c that minimises the ARAP energy of c * uv (closed form)."""
    s = np.linalg.svd(face_jacobians(V, F, uv), compute_uv=False)
    A = areas(V, F)
    return uv * (A * s.sum(axis=1)).sum() / (A * (s ** 2).sum(axis=1)).sum()


# -- harmonic ------------------------------------------------------------------------
def test_harmonic_boundary_on_unit_circle_spaced_by_arc_length(camel):
    V, F, uv = camel
    b = boundary(F)
    assert np.abs(np.linalg.norm(uv[b], axis=1) - 1).max() < 1e-12
    # the angle between consecutive boundary vertices is proportional to their edge's length
    angles = np.angle(uv[b, 0] + 1j * uv[b, 1])
    steps = np.mod(np.diff(np.append(angles, angles[0])), 2 * np.pi)
    lengths = np.linalg.norm(V[np.roll(b, -1)] - V[b], axis=1)
    assert steps.sum() == pytest.approx(2 * np.pi, abs=1e-9)  # once around, one direction
    assert np.abs(steps / (2 * np.pi) - lengths / lengths.sum()).max() < 1e-12


def test_harmonic_is_harmonic_inside(camel):
    V, F, uv = camel
    L = op.cotangent_laplacian(V, F)
    interior = np.setdiff1d(np.arange(len(V)), boundary(F))
    assert np.abs((L @ uv)[interior]).max() < 1e-10
    assert np.abs(L @ uv).max() > 1e-3  # not at the boundary: the test above is not vacuous


def test_harmonic_map_of_camelhead_has_no_flipped_triangle(camel):
    V, F, uv = camel
    det = np.linalg.det(face_jacobians(V, F, uv))
    assert (det > 0).all()
    assert np.linalg.norm(uv, axis=1).max() <= 1 + 1e-12


def flat_polar_disk(rings=5, sectors=24):
    """A flat disk of concentric rings (radius 1 outside), Delaunay triangulated, counter-clockwise."""
    from scipy.spatial import Delaunay

    t = 2 * np.pi * np.arange(sectors) / sectors
    P = np.vstack([[0.0, 0.0]] + [np.column_stack([r * np.cos(t + r), r * np.sin(t + r)])
                                  for r in np.linspace(0, 1, rings + 1)[1:]])
    F = Delaunay(P).simplices.astype(np.int64)
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    cw = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0] < 0
    F[cw] = F[cw][:, [0, 2, 1]]
    return np.column_stack([P, np.zeros(len(P))]), F


def test_harmonic_map_of_a_flat_disk_with_a_regular_boundary_is_a_rotation():
    # the boundary is a regular polygon on the unit circle: arc-length spacing keeps it up to a
    # rotation, and linear functions are harmonic for the cotangent Laplacian of a flat mesh,
    # so the whole map is that rotation
    V, F = flat_polar_disk()
    uv = op.harmonic_parametrization(V, F)
    z, w = V[:, 0] + 1j * V[:, 1], uv[:, 0] + 1j * uv[:, 1]
    b = boundary(F)
    rotation = w[b[0]] / z[b[0]]
    assert abs(abs(rotation) - 1) < 1e-12
    assert np.abs(w - rotation * z).max() < 1e-12


# -- LSCM ------------------------------------------------------------------------------
def test_lscm_keeps_its_pins_on_camelhead(camel):
    V, F, uv_h = camel
    b = boundary(F)
    pinned = [b[0], b[len(b) // 2]]
    uv = op.lscm(V, F, pinned, [[0.0, 0.0], [1.0, 0.0]])
    assert np.abs(uv[pinned] - [[0, 0], [1, 0]]).max() < 1e-10
    # LSCM keeps angles better than the harmonic map (area-weighted mean of sigma1 / sigma2)
    A = areas(V, F)
    ang_l = np.average(op.uv_distortion(V, F, uv, "angle"), weights=A)
    ang_h = np.average(op.uv_distortion(V, F, uv_h, "angle"), weights=A)
    assert ang_l < ang_h
    assert ang_l == pytest.approx(1.0735, abs=5e-4)
    assert ang_h == pytest.approx(1.0835, abs=5e-4)


@pytest.mark.parametrize("pins", [(0, 50), (3, 77, 120)])
def test_lscm_reproduces_a_flat_mesh_up_to_a_similarity(pins):
    V, F = perturbed_grid(height=0.0)  # flat, irregular
    z = V[:, 0] + 1j * V[:, 1]
    s = 2.5 * np.exp(0.7j)  # scale 2.5, rotation 0.7 rad
    w = s * z + (0.3 - 1.2j)
    pinned = list(pins)
    uv = op.lscm(V, F, pinned, np.column_stack([w.real, w.imag])[pinned])
    assert np.abs(uv[:, 0] + 1j * uv[:, 1] - w).max() < 1e-10
    assert np.abs(op.uv_distortion(V, F, uv, "angle") - 1).max() < 1e-8  # zero conformal energy


def test_lscm_result_does_not_carry_the_sparse_matrix():
    V, F = perturbed_grid()
    uv = op.lscm(V, F, [0, 10], [[0, 0], [1, 0]])
    assert isinstance(uv, np.ndarray) and uv.shape == (len(V), 2) and uv.dtype == np.float64


# -- ARAP ------------------------------------------------------------------------------
def test_arap_lowers_the_distortion_of_its_harmonic_start(camel):
    V, F, uv_h = camel
    uv = op.arap_parametrization(V, F, uv_h, 10)
    e_arap, e_harm = energy(V, F, uv), energy(V, F, best_scaled(V, F, uv_h))
    assert e_arap <= e_harm
    assert e_arap == pytest.approx(0.6100, abs=1e-3)
    assert e_harm == pytest.approx(1.2280, abs=1e-3)
    # ARAP keeps areas far better than the harmonic map (mean |log2 area ratio|)
    A = areas(V, F)
    area_a = np.average(np.abs(op.uv_distortion(V, F, uv, "area")), weights=A)
    area_h = np.average(np.abs(op.uv_distortion(V, F, uv_h, "area")), weights=A)
    assert area_a < 0.25 * area_h


def test_arap_of_a_flat_mesh_is_an_isometry():
    V, F = perturbed_grid(height=0.0)
    uv = op.arap_parametrization(V, F, op.harmonic_parametrization(V, F), 200)
    assert energy(V, F, uv) < 1e-10
    # and then lengths are kept: every edge has its 3-D length in uv
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    l3 = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    l2 = np.linalg.norm(uv[E[:, 0]] - uv[E[:, 1]], axis=1)
    assert np.abs(l2 - l3).max() < 1e-5


def numpy_arap(V, F, uv, iterations):
    """An independent local/global ARAP (Liu et al. 2008) in numpy, one vertex held fixed."""
    n = len(V)
    X = local_frames(V, F)
    a, b = np.roll(X, -1, axis=1) - X, np.roll(X, -2, axis=1) - X
    w = 0.5 * np.einsum("tkd,tkd->tk", a, b) / np.abs(a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0])
    i, j = np.roll(F, -1, axis=1).ravel(), np.roll(F, -2, axis=1).ravel()
    K = sp.csc_matrix((np.concatenate([-w.ravel(), -w.ravel(), w.ravel(), w.ravel()]),
                       (np.concatenate([i, j, i, j]), np.concatenate([j, i, i, j]))), shape=(n, n))
    solve = spla.factorized(K[1:, 1:].tocsc())
    edge = np.roll(X, -1, axis=1) - np.roll(X, -2, axis=1)
    for _ in range(iterations):
        U, _s, Vt = np.linalg.svd(face_jacobians(V, F, uv))
        U[np.linalg.det(U @ Vt) < 0, :, 1] *= -1
        R = U @ Vt
        rot = (w[..., None] * np.einsum("tab,tkb->tka", R, edge)).reshape(-1, 2)
        rhs = np.zeros((n, 2))
        np.add.at(rhs, i, rot)
        np.add.at(rhs, j, -rot)
        rhs = rhs[1:] - K[1:, [0]].toarray() @ uv[[0]]
        uv = np.vstack([uv[[0]], np.column_stack([solve(rhs[:, 0]), solve(rhs[:, 1])])])
    return uv


@pytest.mark.parametrize("iterations", [1, 5])
def test_arap_matches_a_numpy_local_global_implementation(iterations):
    V, F = perturbed_grid(height=0.3)  # curved: ARAP cannot be exact
    start = op.harmonic_parametrization(V, F)
    uv = op.arap_parametrization(V, F, start, iterations)
    ref = numpy_arap(V, F, start, iterations)
    # both hold vertex 0 where the start puts it
    assert np.abs(uv - ref).max() < 1e-8
    assert energy(V, F, uv) > 1e-4


# -- distortion ------------------------------------------------------------------------
def test_distortion_of_analytic_maps():
    V, F = perturbed_grid(height=0.0)
    same = V[:, :2]
    stretched = V[:, :2] * [2.0, 1.0]
    assert np.abs(op.uv_distortion(V, F, same, "angle") - 1).max() < 1e-12
    assert np.abs(op.uv_distortion(V, F, same, "area")).max() < 1e-12
    assert np.abs(op.uv_distortion(V, F, same, "isometric")).max() < 1e-12
    assert np.abs(op.uv_distortion(V, F, stretched, "angle") - 2).max() < 1e-12
    assert np.abs(op.uv_distortion(V, F, stretched, "area")).max() < 1e-12  # uniform: no area distortion
    assert np.abs(op.uv_distortion(V, F, stretched, "isometric") - 1).max() < 1e-12
    # a regular grid, its left half stretched twice in x: the left faces get 2 / 1.5 of their
    # share of the domain, the right faces 1 / 1.5
    V, F = grid(10, 10)
    x = V[:, 0]
    warped = np.column_stack([np.where(x < 0.5, 2 * x, x + 0.5), V[:, 1]])
    d = op.uv_distortion(V, F, warped, "area")
    left = op.face_barycenters(V, F)[:, 0] < 0.5
    assert np.abs(d[left] - np.log2(4 / 3)).max() < 1e-12
    assert np.abs(d[~left] - np.log2(2 / 3)).max() < 1e-12


# -- quads -----------------------------------------------------------------------------
def twisted_quad(h):
    return np.array([[0, 0, 0], [1, 0, 0], [1, 1, h], [0, 1, 0]], float), np.array([[0, 1, 2, 3]])


@pytest.mark.parametrize("h", [0.0, 0.1, -0.4])
def test_quad_planarity_of_a_twisted_square(h):
    V, Q = twisted_quad(h)
    # diagonals (0,0,0)-(1,1,h) and (1,0,0)-(0,1,0): distance |h| / sqrt(h^2 + 2) ... over mean length
    d1, d2 = np.sqrt(2 + h * h), np.sqrt(2)
    n = np.cross([1, 1, h], [-1, 1, 0])
    dist = abs(n @ np.array([1, 0, 0])) / np.linalg.norm(n)
    assert op.quad_planarity(V, Q)[0] == pytest.approx(dist / (0.5 * (d1 + d2)), abs=1e-15)
    assert op.quad_planarity(V * 7.0, Q)[0] == pytest.approx(op.quad_planarity(V, Q)[0], abs=1e-15)


def test_quad_planarity_of_the_shipped_quad_mesh(quads):
    V, Q = quads
    assert V.shape == (1749, 3) and Q.shape == (1633, 4)
    p = op.quad_planarity(V, Q)
    assert (p >= 0).all()
    assert p.max() == pytest.approx(0.013730, abs=1e-6)
    assert p.mean() == pytest.approx(0.002799, abs=1e-6)


def random_quad_grid(nx=8, ny=6, noise=0.1, seed=0):
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.arange(nx + 1), np.arange(ny + 1), indexing="ij")
    V = np.column_stack([x.ravel(), y.ravel(), noise * rng.standard_normal(x.size)]).astype(float)
    k = np.arange((nx + 1) * (ny + 1)).reshape(nx + 1, ny + 1)
    Q = np.stack([k[:-1, :-1], k[1:, :-1], k[1:, 1:], k[:-1, 1:]], axis=-1).reshape(-1, 4)
    return V, Q


@pytest.mark.parametrize("tolerance", [1e-2, 1e-4])
def test_planarization_meets_its_tolerance_on_a_noisy_grid(tolerance):
    V, Q = random_quad_grid()
    before = op.quad_planarity(V, Q).max()
    W = op.planarize_quad_mesh(V, Q, 200, tolerance)
    after = op.quad_planarity(W, Q).max()
    assert before > 0.1
    assert after <= tolerance
    assert np.abs(W - V).max() < 0.5  # it moved vertices, not the whole thing far away


def test_planarization_of_the_shipped_quad_mesh_lowers_max_nonplanarity(quads):
    V, Q = quads
    W = op.planarize_quad_mesh(V, Q, 100, 0.005)   # libigl's default tolerance (chapter 4)
    before, after = op.quad_planarity(V, Q), op.quad_planarity(W, Q)
    assert after.max() <= 0.005 < before.max()
    assert after.mean() < before.mean()


@pytest.mark.parametrize("iterations", [1, 4, pytest.param(15, marks=pytest.mark.slow)])
def test_planarization_takes_libigls_rounds(quads, iterations):
    # the same Shape-Up rounds as igl.planarize_quad_mesh (which rebuilds its matrices every
    # round and is about 20 times slower), to rounding
    V, Q = quads
    ours = op.planarize_quad_mesh(V, Q, iterations, 1e-9)
    theirs = igl.planarize_quad_mesh(V, Q.astype(np.int64), iterations, 1e-9)
    assert np.abs(ours - theirs).max() < 1e-10 * np.ptp(V)
    assert op.quad_planarity(ours, Q).max() < op.quad_planarity(V, Q).max()


def test_planarization_of_two_pieces_and_a_loose_vertex_keeps_each_in_place():
    V1, Q1 = random_quad_grid(4, 3, seed=1)
    V2, Q2 = random_quad_grid(3, 3, seed=2)
    V = np.vstack([V1, V2 + [20.0, 0, 0], [[5.0, 5.0, 5.0]]])
    Q = np.vstack([Q1, Q2 + len(V1)])
    W = op.planarize_quad_mesh(V, Q, 300, 1e-6)
    assert op.quad_planarity(W, Q).max() < 1e-6
    # each piece stays near where it was (its translation is not free to drift)
    assert np.abs(W[: len(V1)].mean(0) - V1.mean(0)).max() < 0.5
    assert np.abs(W[len(V1):-1].mean(0) - (V2 + [20.0, 0, 0]).mean(0)).max() < 0.5
    # the mean of all vertices is kept, as libigl does
    assert np.allclose(W.mean(0), V.mean(0), atol=1e-12)


# -- validation ------------------------------------------------------------------------
def test_parametrizations_reject_meshes_that_are_not_disks():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="0 boundary loops.*harmonic_parametrization"):
        op.harmonic_parametrization(V, F)
    V, F = grid(4, 4)
    keep = np.ones(len(F), bool)
    keep[[5, 5 + 16]] = False  # the two triangles of one inner cell: a hole
    with pytest.raises(ValueError, match="2 boundary loops.*lscm"):
        op.lscm(V, F[keep], [0, 1], [[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="in no face"):
        op.harmonic_parametrization(np.vstack([V, [[5, 5, 5]]]), F)


def test_parametrization_arguments_are_checked():
    V, F = grid(4, 4)
    with pytest.raises(ValueError, match="at least 2"):
        op.lscm(V, F, [0], [[0, 0]])
    with pytest.raises(ValueError, match="pinned_uv must have one row"):
        op.lscm(V, F, [0, 1], [[0, 0]])
    with pytest.raises(ValueError, match="same point"):
        op.lscm(V, F, [0, 1], [[1, 1], [1, 1]])
    with pytest.raises(ValueError, match="pinned repeats"):
        op.lscm(V, F, [0, 0], [[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="pinned has index 99"):
        op.lscm(V, F, [0, 99], [[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="initial_uv must have one row"):
        op.arap_parametrization(V, F, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="initial_uv must have shape"):
        op.arap_parametrization(V, F, V)
    with pytest.raises(ValueError, match="iterations must be"):
        op.arap_parametrization(V, F, V[:, :2], 0)
    with pytest.raises(ValueError, match="kind must be one of"):
        op.uv_distortion(V, F, V[:, :2], "conformal")


def test_quad_arguments_are_checked():
    V, Q = random_quad_grid(2, 2)
    with pytest.raises(ValueError, match=r"Q must have shape \(m, 4\)"):
        op.quad_planarity(V, Q[:, :3])
    bad = Q.copy()
    bad[0, 2] = bad[0, 0]
    with pytest.raises(ValueError, match="repeat a vertex"):
        op.planarize_quad_mesh(V, bad)
    with pytest.raises(ValueError, match="tolerance"):
        op.planarize_quad_mesh(V, Q, 10, 0.0)
    with pytest.raises(ValueError, match="Q has index"):
        op.quad_planarity(V, Q + 100)


def test_int32_float32_and_lists_give_the_same_parametrization():
    V, F = perturbed_grid()
    V32 = V.astype(np.float32)
    a = op.harmonic_parametrization(V32.astype(np.float64), F)
    b = op.harmonic_parametrization(V32, F.astype(np.int32))
    c = op.lscm(V32.tolist(), F.tolist(), [0, 5], [[0, 0], [1, 0]])
    assert np.array_equal(a, b)
    assert np.abs(c - op.lscm(V32.astype(np.float64), F, [0, 5], [[0, 0], [1, 0]])).max() == 0
