"""Issue 21's sections of the C++ tutorial: 201 corner normals, 806 heat geodesics, 709 SLIM (values asserted)."""

import importlib

import igl
import numpy as np
import pytest

import igltut
from igltut import operators as op
from igltut.operators.uv_distortion import face_jacobians

import _meshes

_cholmod_module = importlib.import_module("igltut.operators._cholmod")  # where HeatGeodesic finds cholespy


def cube():
    """The unit cube, 8 vertices and 12 outward triangles (two per side)."""
    V = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    F = np.array([t for a, b, c, d in quads for t in ([a, b, c], [a, c, d])])
    return V, F


def fandisk():
    return igltut.read_mesh(igltut.data_path("fandisk.off"))


def signed_areas(uv, F):
    a, b = uv[F[:, 1]] - uv[F[:, 0]], uv[F[:, 2]] - uv[F[:, 0]]
    return a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]


# --- 201 corner normals ----------------------------------------------------------

def test_corner_normals_of_a_flat_shaded_cube_are_its_face_normals():
    V, F = cube()
    FN = op.face_normals(V, F)
    centre = op.face_barycenters(V, F) - 0.5
    np.testing.assert_allclose(FN, np.round(2 * centre), atol=1e-15)  # outward, along an axis
    N = op.corner_normals(V, F)
    assert N.shape == (12, 3, 3) and N.dtype == np.float64
    np.testing.assert_allclose(N, np.repeat(FN[:, None], 3, axis=1), atol=1e-15)
    np.testing.assert_allclose(op.corner_normals(V, F, crease_angle=89), N, atol=1e-15)


def test_corner_normals_at_180_degrees_are_the_area_weighted_vertex_normals():
    V, F = cube()
    N = op.corner_normals(V, F, crease_angle=180)
    np.testing.assert_allclose(N, op.vertex_normals(V, F, "area")[F], atol=1e-15)
    V, F = fandisk()
    np.testing.assert_allclose(op.corner_normals(V, F, 180), op.vertex_normals(V, F, "area")[F], atol=1e-12)


def test_corner_normals_average_faces_exactly_at_the_crease_angle_unlike_libigl():
    """The threshold is inclusive: a cube's faces meet at exactly 90 degrees, so at 90 every corner
    averages its vertex's three sides; a hair below, none. libigl 2.6.3 leaves them out at 90."""
    V, F = cube()
    FN = np.repeat(op.face_normals(V, F)[:, None], 3, axis=1)
    np.testing.assert_allclose(op.corner_normals(V, F, 90.0), op.vertex_normals(V, F, "area")[F], atol=1e-15)
    np.testing.assert_allclose(op.corner_normals(V, F, 90.0 - 1e-9), FN, atol=1e-15)
    np.testing.assert_allclose(igl.per_corner_normals(V, F, 90.0).reshape(-1, 3, 3), FN, atol=1e-15)  # the trap
    V, F = fandisk()  # its faces meet the flat sides at 90 degrees too
    N, L = op.corner_normals(V, F, 90.0), igl.per_corner_normals(V, F, 90.0).reshape(-1, 3, 3)
    assert np.abs(N - L).max() > 0.5


def test_corner_normals_of_rough_and_smooth_vertices_follow_the_pairwise_rule():
    """Each corner averages exactly the faces around its vertex within the angle of its own face,
    checked face pair by face pair on a noisy sphere (vertices on both sides of the shortcut)."""
    V, F = _meshes.icosphere(2)
    V = V * (1 + 0.05 * np.random.default_rng(3).standard_normal((len(V), 1)))
    FN, A = op.face_normals(V, F), op.face_areas(V, F)
    for angle in (5.0, 12.0, 30.0):
        N = op.corner_normals(V, F, angle)
        for f in range(0, len(F), 7):
            for j in range(3):
                around = np.flatnonzero((F == F[f, j]).any(axis=1))
                near = around[FN[around] @ FN[f] >= np.cos(np.radians(angle)) - 1e-12]
                s = (A[near, None] * FN[near]).sum(0)
                np.testing.assert_allclose(N[f, j], s / np.linalg.norm(s), atol=1e-14)


def test_corner_normals_equal_libigl_per_corner_normals_on_fandisk():
    V, F = fandisk()
    for angle in (20.0, 45.0):
        expected = igl.per_corner_normals(V, F, angle).reshape(-1, 3, 3)
        np.testing.assert_allclose(op.corner_normals(V, F, angle), expected, atol=1e-12)


def test_corner_normals_keep_fandisk_creases_and_are_smooth_below_the_angle():
    V, F = fandisk()
    N = op.corner_normals(V, F, 20.0)
    nv = op.vertex_normals(V, F, "area")
    FN = op.face_normals(V, F)
    corner_vertex, corner_face = F.ravel(), np.repeat(np.arange(len(F)), 3)
    # smooth vertices: every face normal within 10 degrees of the vertex normal, so any two within 20
    spread = np.ones(len(V))
    np.minimum.at(spread, corner_vertex, np.einsum("ij,ij->i", FN[corner_face], nv[corner_vertex]))
    smooth = spread >= np.cos(np.radians(10))
    assert 6000 < smooth.sum() < len(V)
    np.testing.assert_allclose(N[smooth[F]], nv[F][smooth[F]], atol=1e-12)
    # at a crease the corners of one vertex point apart: fandisk has sharp edges of 60 degrees and more
    Nc = N.reshape(-1, 3)
    lowest = np.ones(len(V))
    np.minimum.at(lowest, corner_vertex, np.einsum("ij,ij->i", Nc, nv[corner_vertex]))
    assert (lowest < np.cos(np.radians(20))).sum() > 500
    assert np.degrees(np.arccos(lowest.min())) > 60
    # the corner normals of a crease are face normals of their own side: within 20 degrees of them
    assert np.einsum("fjk,fk->fj", N, FN).min() >= np.cos(np.radians(20)) - 1e-12


def test_corner_normals_at_zero_degrees_are_the_face_normals_unlike_libigl():
    V, F = cube()
    np.testing.assert_allclose(op.corner_normals(V, F, 0), np.repeat(op.face_normals(V, F)[:, None], 3, 1),
                               atol=1e-15)
    V, F = fandisk()
    assert (np.linalg.norm(igl.per_corner_normals(V, F, 0.0), axis=1) == 0).any()  # the trap
    N = op.corner_normals(V, F, 0)
    np.testing.assert_allclose(N, np.repeat(op.face_normals(V, F)[:, None], 3, 1), atol=1e-5)
    np.testing.assert_allclose(np.linalg.norm(N, axis=2), 1, atol=1e-14)


@pytest.mark.parametrize("angle", [-1, 180.5, float("nan"), "20", None])
def test_corner_normals_reject_a_bad_crease_angle(angle):
    V, F = cube()
    with pytest.raises(ValueError, match="crease_angle"):
        op.corner_normals(V, F, angle)


def test_corner_normals_reject_bad_faces_before_libigl():
    V, F = cube()
    with pytest.raises(ValueError, match="F has index 8"):
        op.corner_normals(V, np.vstack([F, [0, 1, 8]]))
    W = np.vstack([V, [0.5, 0, 0]])
    with pytest.raises(ValueError, match="zero area"):
        op.corner_normals(W, np.vstack([F, [0, 8, 4]]))


# --- 806 heat geodesics ----------------------------------------------------------

def test_heat_geodesic_on_a_flat_grid_is_close_to_euclidean_distance():
    V, F = _meshes.grid(40, 40)  # the unit square, 1681 vertices
    c = int(np.argmin(np.linalg.norm(V - [0.5, 0.5, 0], axis=1)))
    heat = op.HeatGeodesic(V, F)
    assert heat.t == pytest.approx(op.average_edge_length(V, F) ** 2, rel=1e-12)  # Crane et al.'s t = h**2
    D = heat.distance(c)
    E = np.linalg.norm(V - V[c], axis=1)
    assert D.shape == (len(V),) and D.dtype == np.float64 and D[c] == 0
    err = np.abs(D - E)
    assert err.mean() < 0.01 and err.max() < 0.05  # measured 0.0062 and 0.031
    assert err.mean() > 1e-3  # an approximation: not the exact distance


def test_heat_geodesic_on_a_sphere_against_exact_geodesic():
    V, F = _meshes.icosphere(4)  # unit sphere, 2562 vertices
    exact = op.exact_geodesic(V, F, 0)
    arc = np.arccos(np.clip(V @ V[0], -1, 1))
    assert np.abs(exact - arc).max() < 3e-3  # the polyhedron is close to the sphere
    h2 = op.average_edge_length(V, F) ** 2
    errors = [np.abs(op.HeatGeodesic(V, F, k * h2).distance(0) - exact).mean() for k in (0.25, 1, 4)]
    assert errors[1] < 0.015 and max(errors) < 0.025  # measured 0.020, 0.012, 0.0099 (mean over vertices)
    assert errors[0] > errors[1] > errors[2]  # on this sphere a longer time smooths away mesh noise


def test_heat_geodesic_reuses_its_factorization_and_matches_libigl():
    V, F = _meshes.icosphere(3)
    heat = op.HeatGeodesic(V, F)
    data = igl.HeatGeodesicsData()
    igl.heat_geodesics_precompute(V, F, heat.t, data)
    for s in ([3], [0, 40], [17]):
        np.testing.assert_allclose(heat.distance(s), igl.heat_geodesics_solve(data, np.array(s)), atol=1e-12)


@pytest.mark.parametrize("cholmod", [True, False])
def test_heat_geodesic_gives_inf_where_no_source_reaches_unlike_libigl(cholmod, monkeypatch):
    if not cholmod:
        monkeypatch.setattr(_cholmod_module, "CholeskySolverD", None)  # libigl's solver
    V, F = _meshes.icosphere(2)
    W = np.vstack([V, V + [3.0, 0, 0], [[9.0, 9, 9]]])  # two spheres and a vertex in no face
    G = np.vstack([F, F + len(V)])
    heat = op.HeatGeodesic(W, G)
    assert (heat._solver is not None) == cholmod
    D = heat.distance(0)
    assert np.isinf(D[len(V):]).all() and np.isfinite(D[:len(V)]).all()
    np.testing.assert_allclose(D[:len(V)], op.HeatGeodesic(V, F).distance(0), atol=1e-12)
    data = igl.HeatGeodesicsData()
    igl.heat_geodesics_precompute(W[:-1], G, data)
    assert np.isfinite(igl.heat_geodesics_solve(data, np.array([0]))[len(V):]).all()  # the trap


@pytest.mark.parametrize("sources, words", [([], "empty"), ([-1], "index -1"), ([42], "index 42"),
                                            ([[0, 1]], "1-D"), ([0.5], "integer")])
def test_heat_geodesic_rejects_bad_sources(sources, words):
    V, F = _meshes.icosphere(1)
    heat = op.HeatGeodesic(V, F)
    with pytest.raises((ValueError, TypeError), match="sources") as e:
        heat.distance(sources)
    assert words in str(e.value)


@pytest.mark.parametrize("t", [0.0, -1.0, float("nan"), float("inf"), "1"])
def test_heat_geodesic_rejects_a_bad_t(t):
    V, F = _meshes.icosphere(1)
    with pytest.raises((ValueError, TypeError), match="t must be"):
        op.HeatGeodesic(V, F, t)


# --- 709 SLIM ----------------------------------------------------------------------

def symmetric_dirichlet(V, F, uv):
    """Area-weighted mean of sigma1**2 + sigma2**2 + sigma1**-2 + sigma2**-2 (4 for an isometry)."""
    s = np.linalg.svd(face_jacobians(V, F, uv), compute_uv=False)
    A = op.face_areas(V, F)
    return float((A * (s**2 + s**-2).sum(axis=1)).sum() / A.sum())


def test_slim_keeps_an_isometric_start():
    V, F = _meshes.grid(6, 5, width=2.0, height=1.0)  # flat: the xy coordinates are an isometry
    uv = op.slim(V, F, V[:, :2], iterations=3)
    assert uv.shape == (len(V), 2) and uv.dtype == np.float64
    assert symmetric_dirichlet(V, F, uv) == pytest.approx(4.0, abs=1e-9)
    np.testing.assert_allclose(uv - uv.mean(0), V[:, :2] - V[:, :2].mean(0), atol=1e-6)


def test_slim_lowers_the_energy_at_every_iteration_without_flips():
    V, F = _meshes.perturbed_grid()
    uv = op.harmonic_parametrization(V, F)
    energies = [symmetric_dirichlet(V, F, uv)]
    for _ in range(4):
        uv = op.slim(V, F, uv, iterations=1)
        energies.append(symmetric_dirichlet(V, F, uv))
        assert (signed_areas(uv, F) > 0).all()
    assert all(b < a for a, b in zip(energies, energies[1:])), energies
    assert energies[-1] - 4 < 0.2 * (energies[0] - 4)  # 4 is an isometry's; measured 9.9 -> 4.97
    np.testing.assert_allclose(op.slim(V, F, op.harmonic_parametrization(V, F), iterations=4), uv, atol=1e-9)


def test_slim_on_camelhead_flips_nothing_where_arap_flips_about_3_percent():
    V, F = igltut.read_mesh(igltut.data_path("camelhead.off"))
    start = op.harmonic_parametrization(V, F)
    assert (signed_areas(start, F) > 0).all()
    arap = op.arap_parametrization(V, F, start, iterations=20)
    assert 0.02 < np.mean(signed_areas(arap, F) < 0) < 0.04  # measured 3.2%
    uv = op.slim(V, F, start, iterations=2)
    assert (signed_areas(uv, F) > 0).all()
    assert symmetric_dirichlet(V, F, uv) < 0.1 * symmetric_dirichlet(V, F, start)


def test_slim_rejects_what_would_crash_or_spoil_libigl():
    V, F = _meshes.perturbed_grid()
    uv = op.harmonic_parametrization(V, F)
    with pytest.raises(ValueError, match=r"initial_uv must have shape \(n, 2\)"):
        op.slim(V, F, np.column_stack([uv, np.zeros(len(V))]))  # libigl crashes on this
    flipped = uv.copy()
    i = F[len(F) // 2]
    flipped[i[0]] = 2 * flipped[i[1:]].mean(0) - flipped[i[0]]  # reflect a corner across its opposite edge
    with pytest.raises(ValueError, match=r"initial_uv turns \d+ of \d+ triangle"):
        op.slim(V, F, flipped)
    with pytest.raises(ValueError, match="initial_uv is mirrored"):
        op.slim(V, F, uv * [1, -1])
    with pytest.raises(ValueError, match="energy must be one of"):
        op.slim(V, F, uv, energy="dirichlet")
    with pytest.raises(ValueError, match="iterations must be an integer >= 1"):
        op.slim(V, F, uv, iterations=0)
    with pytest.raises(ValueError, match="one row per vertex"):
        op.slim(V, F, uv[:-1])
    with pytest.raises(ValueError, match="in no face"):
        op.slim(np.vstack([V, [5.0, 5, 5]]), F, np.vstack([uv, [0.1, 0.1]]))


@pytest.mark.parametrize("energy", ["arap", "log_arap", "conformal", "exp_conformal", "exp_symmetric_dirichlet"])
def test_slim_other_energies_keep_every_triangle(energy):
    V, F = _meshes.perturbed_grid()
    uv = op.slim(V, F, op.harmonic_parametrization(V, F), iterations=2, energy=energy)
    assert (signed_areas(uv, F) > 0).all() and np.isfinite(uv).all()


def test_heat_geodesic_factors_a_mesh_where_libigl_2_6_3_fails():
    V, F = _meshes.perturbed_grid()
    data = igl.HeatGeodesicsData()
    with pytest.raises(RuntimeError, match="Precomputation failed"):
        igl.heat_geodesics_precompute(V, F, 0.01, data)  # libigl's Cholesky of its Poisson system fails
    exact = op.exact_geodesic(V, F, 0)
    for intrinsic in (False, True):
        heat = op.HeatGeodesic(V, F, intrinsic_delaunay=intrinsic)
        assert heat.intrinsic_delaunay == intrinsic
        D = heat.distance(0)
        assert D[0] == 0 and np.abs(D - exact).max() < 0.1 * exact.max()  # measured 0.096 and 0.094
    heat = op.HeatGeodesic(V, F)
    for s in ([0], [5, 60]):
        np.testing.assert_allclose(heat.distance(s), dense_heat_method(V, F, heat.t, s), rtol=0, atol=1e-10)


def test_heat_geodesic_without_cholmod_raises_where_libigl_fails(monkeypatch):
    V, F = _meshes.perturbed_grid()
    monkeypatch.setattr(_cholmod_module, "CholeskySolverD", None)  # as if cholespy were not installed
    with pytest.raises(ValueError, match="intrinsic_delaunay=True"):
        op.HeatGeodesic(V, F)
    heat = op.HeatGeodesic(V, F, intrinsic_delaunay=True)
    assert heat._solver is None
    D, exact = heat.distance(0), op.exact_geodesic(V, F, 0)
    assert D[0] == 0 and np.abs(D - exact).max() < 0.1 * exact.max()


def dense_heat_method(V, F, t, sources):
    """libigl 2.6.3's heat_geodesics_solve written out with dense matrices (a reference for the
    tests): Neumann and Dirichlet heat averaged, unit field, then the Poisson system's KKT matrix
    with libigl's constraint diag(M)' phi = 0, solved by LU; shifted to mean 0 at the sources."""
    n = len(V)
    L = igl.cotmatrix(V, F).toarray()
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_DEFAULT).diagonal()
    G, a = igl.grad(V, F).toarray(), igl.doublearea(V, F)
    Q = np.diag(M) - t * L
    delta = np.zeros(n)
    delta[sources] = 1
    u = np.linalg.solve(Q, delta)
    b = np.unique(igl.boundary_facets(F)[0])
    if len(b):
        i = np.setdiff1d(np.arange(n), b)
        uD = np.zeros(n)
        uD[i] = np.linalg.solve(Q[np.ix_(i, i)], delta[i])
        u = (u + uD) / 2
    g = (G @ u).reshape(3, -1)
    X = -g / np.linalg.norm(g, axis=0)
    K = np.block([[-L, M[:, None]], [M[None, :], np.zeros((1, 1))]])
    phi = np.linalg.solve(K, np.append(0.5 * G.T @ (np.tile(a, 3) * X.ravel()), 0.0))[:n]
    phi -= phi[sources].mean()
    return -phi if phi.mean() < 0 else phi


@pytest.mark.parametrize("name, boundary", [("bumpy.off", False), ("camelhead.off", True)])
@pytest.mark.parametrize("intrinsic", [False, True])
def test_heat_geodesic_cholmod_solve_equals_libigls(name, boundary, intrinsic, monkeypatch):
    V, F = igltut.read_mesh(igltut.data_path(name))
    heat = op.HeatGeodesic(V, F, intrinsic_delaunay=intrinsic)
    assert heat._solver is not None and (heat._solver.boundary is not None) == boundary
    data = igl.HeatGeodesicsData()
    data.use_intrinsic_delaunay = intrinsic
    igl.heat_geodesics_precompute(V, F, heat.t, data)
    for s in ([0], [10, 400, 999]):
        D, ref = heat.distance(s), igl.heat_geodesics_solve(data, np.array(s))
        assert np.abs(D - ref).max() < 1e-10 * np.abs(ref).max()  # measured 2e-14 .. 1e-13
    monkeypatch.setattr(_cholmod_module, "CholeskySolverD", None)  # without cholespy: libigl's solve
    slow = op.HeatGeodesic(V, F, intrinsic_delaunay=intrinsic)
    assert slow._solver is None
    np.testing.assert_allclose(slow.distance([10, 400, 999]), heat.distance([10, 400, 999]),
                               rtol=0, atol=1e-10 * np.abs(ref).max())


def test_heat_geodesic_on_a_small_mesh_equals_the_dense_formula():
    V, F = _meshes.grid(8, 6)  # with boundary: Neumann and Dirichlet heat averaged
    V[:, 2] = 0.3 * np.sin(3 * V[:, 0]) * V[:, 1]
    heat = op.HeatGeodesic(V, F, t=0.02)
    for s in ([0], [7, 30]):
        np.testing.assert_allclose(heat.distance(s), dense_heat_method(V, F, 0.02, s), rtol=0, atol=1e-12)


def test_heat_geodesic_is_zero_at_the_source_of_each_piece():
    V, F = _meshes.icosphere(2)
    W, G = np.vstack([V, V + [5.0, 0, 0]]), np.vstack([F, F + len(V)])  # two spheres apart
    D = op.HeatGeodesic(W, G).distance([3, len(V) + 40])
    one = op.HeatGeodesic(V, F)
    assert D[3] == 0 and D[len(V) + 40] == 0  # each piece shifted by its own source
    np.testing.assert_allclose(D[:len(V)], one.distance(3), atol=1e-12)
    np.testing.assert_allclose(D[len(V):], one.distance(40), atol=1e-12)


# --- the viewer takes per-corner normals ------------------------------------------------

def test_the_scene_draws_per_corner_normals_with_the_corners_apart():
    from igltut.viewer.scene import Scene
    V, F = cube()
    N = op.corner_normals(V, F)
    scene = Scene()
    obj = scene.objects[scene.add_mesh(V, F, c=V[:, 0], n=N, flat=False)]
    assert obj.vertices.shape == (36, 3) and obj.faces.tolist() == np.arange(36).reshape(12, 3).tolist()
    np.testing.assert_array_equal(obj.vertices, V[F.ravel()].astype(np.float32))
    np.testing.assert_array_equal(obj.normals, N.reshape(-1, 3).astype(np.float32))
    assert obj.color.location == "vertex" and len(obj.color.codes) == 36  # the colours followed the corners
    with pytest.raises(ValueError, match=r"n with one normal per corner must have shape \(m, 3, 3\)"):
        scene.add_mesh(V, F, n=N[:5])
