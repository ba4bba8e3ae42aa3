"""Chapters 5 and 6: ambient occlusion, mesh statistics, subdivision, smoothing, isolines, marching tets.

Analytic cases (a convex mesh is unoccluded, a sphere's isosurface lies on the
sphere, a linear function's isolines are straight), cross-checks (valences
against libigl's irregular flags, Loop's vertex rule written out) and
regression values on the shipped meshes.
"""

import numpy as np
import pytest
import scipy.sparse as sp

import igltut
from igltut import operators as op

import _meshes


def shipped(name):
    return igltut.read_mesh(igltut.data_path(name))


def edges_of(F):
    return np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])


def valence(F, n):
    E = np.unique(np.sort(edges_of(F), axis=1), axis=0)
    return np.bincount(E.ravel(), minlength=n)


def signed_volume(V, F):
    return np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6.0


def assert_closed_and_oriented(F):
    """Every directed edge appears once and its reverse once: closed, manifold, consistently oriented."""
    E = edges_of(F)
    directed, counts = np.unique(E, axis=0, return_counts=True)
    assert counts.max() == 1, "a directed edge is used twice: two faces disagree in orientation"
    present = {tuple(e) for e in directed}
    missing = [tuple(e) for e in directed if (e[1], e[0]) not in present]
    assert not missing, f"{len(missing)} edges have a face on one side only (a hole), e.g. {missing[:3]}"


def pit(n=40, width=0.1, depth=1.0):
    """A flat square (z = 0, normals up) with a deep narrow square pit in its middle."""
    V, F = _meshes.grid(n, n)
    inside = (np.abs(V[:, 0] - 0.5) < width / 2 + 1e-9) & (np.abs(V[:, 1] - 0.5) < width / 2 + 1e-9)
    V[inside, 2] = -depth
    return V, F, inside


# --- ambient occlusion ----------------------------------------------------------------


def test_convex_mesh_is_unoccluded_with_outward_normals():
    V, F = _meshes.icosphere(3)
    A = op.ambient_occlusion(V, F, samples=200)
    assert A.shape == (len(V),)
    assert A.max() == 0.0


def test_closed_mesh_is_fully_occluded_with_inward_normals():
    V, F = _meshes.icosphere(3)
    centers, normals = op.face_barycenters(V, F), op.face_normals(V, F)
    A = op.ambient_occlusion(V, F, samples=200, points=centers, normals=-normals)
    assert A.min() == 1.0
    # at the vertices, rays leave between the vertex normal's plane and the faces: almost all hit
    B = op.ambient_occlusion(V, F, samples=200, normals=-op.vertex_normals(V, F), points=V)
    assert B.mean() > 0.85


def test_bottom_of_a_deep_pit_is_more_occluded_than_the_flat_top():
    V, F, inside = pit()
    A = op.ambient_occlusion(V, F, samples=400)
    bottom = np.flatnonzero(inside & (np.abs(V[:, 0] - 0.5) < 1e-9) & (np.abs(V[:, 1] - 0.5) < 1e-9))
    far = np.flatnonzero((V[:, 0] < 0.2) & (V[:, 1] < 0.2))
    assert len(bottom) == 1
    assert A[far].max() == 0.0
    # the pit's opening (0.1 wide, 1 deep) leaves a cone of half-angle ~3 degrees open
    assert A[bottom[0]] > 0.95


def test_occlusion_does_not_depend_on_the_scale():
    """Embree skips hits closer than a fixed distance; the mesh is rescaled first."""
    V, F = _meshes.icosphere(3)
    for scale in (1e-3, 1e3):
        assert op.ambient_occlusion(V * scale, F, samples=100).max() == 0.0


def test_fertility_occlusion_regression_and_noise():
    V, F = shipped("fertility.off")
    a = op.ambient_occlusion(V, F, samples=200)
    b = op.ambient_occlusion(V, F, samples=200)
    assert not np.array_equal(a, b)  # random rays
    assert np.all((a >= 0) & (a <= 1))
    assert abs(a.mean() - b.mean()) < 0.01
    # per vertex the two estimates differ by about sqrt(2) sigma <= 0.05
    assert np.sqrt(np.mean((a - b) ** 2)) < 0.05
    assert 0.20 < a.mean() < 0.26
    # creases (concave: negative mean curvature) are darker
    H = op.mean_curvature(V, F)
    assert np.corrcoef(a, H)[0, 1] < -0.2


def test_ambient_occlusion_validates():
    V, F = _meshes.icosphere(1)
    with pytest.raises(ValueError, match="normals"):
        op.ambient_occlusion(V, F, points=V[:3])
    with pytest.raises(ValueError, match="normals"):
        op.ambient_occlusion(V, F, points=V[:3], normals=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="normals"):
        op.ambient_occlusion(V, F, points=V[:3], normals=V[:2])
    with pytest.raises(ValueError, match="samples"):
        op.ambient_occlusion(V, F, samples=0)
    with pytest.raises(TypeError, match="samples"):
        op.ambient_occlusion(V, F, samples=10.5)


# --- mesh statistics -------------------------------------------------------------------


def test_irregular_vertices_are_valence_other_than_six():
    V, F = shipped("bunny_small.off")
    irregular = op.irregular_vertices(F)
    assert irregular.dtype == bool and irregular.shape == (len(V),)
    np.testing.assert_array_equal(irregular, valence(F, len(V)) != 6)
    assert irregular.sum() == 2139


def test_irregular_vertices_icosphere_and_quads():
    V, F = _meshes.icosphere(2)
    irregular = op.irregular_vertices(F.astype(np.int32))
    np.testing.assert_array_equal(np.flatnonzero(irregular), np.arange(12))  # the icosahedron's corners
    # a 3 x 3 quad grid: boundary ignored, the 4 interior vertices have valence 4
    idx = np.arange(16).reshape(4, 4)
    Q = np.stack([idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()], 1)
    assert not op.irregular_vertices(Q).any()
    with pytest.raises(ValueError, match="F"):
        op.irregular_vertices(np.zeros((2, 5), dtype=int))
    with pytest.raises(ValueError, match="F"):
        op.irregular_vertices([[0, -1, 2]])


def test_internal_angles_sum_to_pi_and_match_gauss_bonnet():
    V, F = shipped("bunny_small.off")
    angles = op.internal_angles(V, F)
    assert angles.shape == F.shape
    np.testing.assert_allclose(angles.sum(axis=1), np.pi, atol=1e-12)
    defect = 2 * np.pi - np.bincount(F.ravel(), angles.ravel(), minlength=len(V))
    np.testing.assert_allclose(defect, op.gaussian_curvature(V, F), atol=1e-12)
    Ve = np.array([[0, 0, 0], [1, 0, 0], [0.5, np.sqrt(3) / 2, 0]])
    np.testing.assert_allclose(op.internal_angles(Ve, [[0, 1, 2]]), np.pi / 3, atol=1e-14)
    right = op.internal_angles([[0, 0, 0], [1, 0, 0], [0, 2, 0]], [[0, 1, 2]])[0]
    np.testing.assert_allclose(right, [np.pi / 2, np.arctan(2), np.arctan(0.5)], atol=1e-14)


def test_horse_quad_statistics_regression():
    V, F = shipped("horse_quad.obj")  # 2398 quads, split into 2 triangles each by read_mesh
    assert F.shape == (4796, 3)
    A = op.face_areas(V, F)
    assert A.min() > 0
    angles = np.degrees(op.internal_angles(V, F))
    assert 0 < angles.min() < angles.max() < 180


# --- subdivision ----------------------------------------------------------------------


@pytest.mark.parametrize("levels", [0, 1, 2])
def test_upsample_keeps_the_surface(levels):
    V, F = shipped("decimated-knight.off")
    U, G = op.upsample(V, F, levels)
    assert G.shape == (len(F) * 4 ** levels, 3)
    np.testing.assert_array_equal(U[:len(V)], V)
    # same piecewise-flat surface: area and volume unchanged, new vertices on old edges
    np.testing.assert_allclose(op.face_areas(U, G).sum(), op.face_areas(V, F).sum(), rtol=1e-12)
    np.testing.assert_allclose(signed_volume(U, G), signed_volume(V, F), rtol=1e-12)
    chi = len(U) - len(np.unique(np.sort(edges_of(G), axis=1), axis=0)) + len(G)
    assert chi == 2
    assert_closed_and_oriented(G)


def test_loop_subdivision_vertex_rule_and_shrinkage():
    V, F = shipped("decimated-knight.off")
    U, G = op.loop_subdivision(V, F, 1)
    assert G.shape == (4000, 3) and U.shape == (2002, 3)
    # an old vertex of valence k moves to (1 - k beta) v + beta * (sum of neighbours), Warren's beta
    E = np.unique(np.sort(edges_of(F), axis=1), axis=0)
    A = sp.coo_matrix((np.ones(2 * len(E)), (E.ravel(), E[:, ::-1].ravel())), shape=(len(V),) * 2).tocsr()
    k = valence(F, len(V))
    beta = np.where(k == 3, 3 / 16, 3 / (8 * k))
    np.testing.assert_allclose(U[:len(V)], (1 - k * beta)[:, None] * V + beta[:, None] * (A @ V), atol=1e-14)
    assert_closed_and_oriented(G)
    # smoothing a convex-ish closed shape shrinks it a little
    v0, v2 = signed_volume(V, F), signed_volume(*op.loop_subdivision(V, F, 2))
    assert 0.85 * v0 < v2 < v0


def test_subdivision_validates():
    V, F = _meshes.icosahedron()
    with pytest.raises(ValueError, match="levels"):
        op.loop_subdivision(V, F, -1)
    with pytest.raises(TypeError, match="levels"):
        op.upsample(V, F, 1.0)
    with pytest.raises(ValueError, match="manifold"):
        op.upsample(V, np.vstack([F, F[:1]]), 1)


# --- smoothing --------------------------------------------------------------------------


@pytest.mark.parametrize("energy", ["laplacian", "hessian", "curved_hessian"])
def test_smoothing_keeps_the_scale_of_the_data(energy):
    """The test the tutorial lacked: its right-hand side alpha M f shrinks u by ~alpha / (1 - alpha)."""
    V, F = _meshes.perturbed_grid(12, 9, height=0.05)
    c = np.full(len(V), 3.5)
    np.testing.assert_allclose(op.smooth_function(V, F, c, 1e-3, energy), 3.5, rtol=1e-8)
    rng = np.random.default_rng(1)
    f = 10.0 + rng.standard_normal(len(V))
    u = op.smooth_function(V, F, f, 1e-3, energy)
    assert abs(u.mean() - f.mean()) < 0.1 * f.std()
    assert u.std() < f.std()


@pytest.mark.parametrize("energy", ["laplacian", "hessian"])
def test_smoothing_preserves_the_integral(energy):
    V, F = shipped("decimated-knight.off")
    rng = np.random.default_rng(2)
    f = V[:, 1] + 0.1 * rng.standard_normal(len(V))
    u = op.smooth_function(V, F, f, 1e-2, energy)
    M = op.mass_matrix(V, F, kind="barycentric")
    np.testing.assert_allclose((M @ u).sum(), (M @ f).sum(), rtol=1e-8)


def test_hessian_energy_keeps_linear_functions_laplacian_does_not():
    """Stein et al. 2018: the Hessian energy's kernel holds the linear functions (natural boundary)."""
    V, F = _meshes.grid(15, 15)
    f = 2.0 * V[:, 0] - V[:, 1] + 0.5
    h = op.smooth_function(V, F, f, 0.5, "hessian")
    l = op.smooth_function(V, F, f, 0.5, "laplacian")
    np.testing.assert_allclose(h, f, atol=1e-8)
    assert np.abs(l - f).max() > 0.05


def test_smoothing_validates():
    V, F = _meshes.grid(4, 4)
    f = np.zeros(len(V))
    with pytest.raises(ValueError, match="alpha"):
        op.smooth_function(V, F, f, 1.0)
    with pytest.raises(ValueError, match="energy"):
        op.smooth_function(V, F, f, 0.1, "bilaplacian")
    with pytest.raises(ValueError, match="f"):
        op.smooth_function(V, F, f[:-1], 0.1)
    with pytest.raises(ValueError, match="f"):
        op.smooth_function(V, F, np.where(f == 0, np.nan, f), 0.1)


# --- isolines ---------------------------------------------------------------------------


def test_isolines_of_a_linear_function_are_straight_and_exact():
    V, F = _meshes.grid(10, 10)
    S = V[:, 0]
    values = [0.25, 0.55]
    iso = op.isolines(V, F, S, values)
    assert iso.edges.shape[1] == 2 and len(iso.value_index) == len(iso.edges)
    for i, c in enumerate(values):
        E = iso.edges[iso.value_index == i]
        np.testing.assert_allclose(iso.vertices[E.ravel(), 0], c, atol=1e-12)
        length = np.linalg.norm(iso.vertices[E[:, 0]] - iso.vertices[E[:, 1]], axis=1).sum()
        np.testing.assert_allclose(length, 1.0, rtol=1e-12)  # a straight cut across the unit square


def test_isolines_on_the_sphere_are_circles():
    V, F = _meshes.icosphere(4)
    iso = op.isolines(V, F, V[:, 2], [0.0, 0.5])
    for i, z in enumerate([0.0, 0.5]):
        P = iso.vertices[np.unique(iso.edges[iso.value_index == i])]
        np.testing.assert_allclose(P[:, 2], z, atol=1e-12)
        # on edges of an inscribed mesh: radius just inside sqrt(1 - z^2)
        r = np.linalg.norm(P[:, :2], axis=1)
        assert np.all(r <= np.sqrt(1 - z * z) + 1e-12) and r.min() > 0.99 * np.sqrt(1 - z * z)
    assert len(op.isolines(V, F, V[:, 2], [5.0]).edges) == 0


def test_isolines_validate():
    V, F = _meshes.grid(3, 3)
    with pytest.raises(ValueError, match="S"):
        op.isolines(V, F, V[:-1, 0], [0.5])
    with pytest.raises(ValueError, match="values"):
        op.isolines(V, F, V[:, 0], [])
    with pytest.raises(ValueError, match="values"):
        op.isolines(V, F, V[:, 0], [np.nan])


# --- tet grid and marching tets ----------------------------------------------------------


def tet_volumes(TV, TT):
    d1, d2, d3 = (TV[TT[:, k]] - TV[TT[:, 0]] for k in (1, 2, 3))
    return np.einsum("ij,ij->i", d1, np.cross(d2, d3)) / 6.0


@pytest.mark.parametrize("n", [1, 3])
def test_tet_grid_is_conforming_and_positive(n):
    TV, TT = op.tet_grid(n, lower=(0, 0, 0), upper=(1, 2, 3))
    assert TV.shape == ((n + 1) ** 3, 3) and TT.shape == (6 * n ** 3, 4)
    vol = tet_volumes(TV, TT)
    assert vol.min() > 0
    np.testing.assert_allclose(vol, 6.0 / (6 * n ** 3), rtol=1e-12)
    # conforming: each interior triangle is shared by exactly two tets, boundary ones by one,
    # and the boundary triangles tile the box's surface (area 2 (1*2 + 1*3 + 2*3) = 22)
    T = np.concatenate([TT[:, [1, 2, 3]], TT[:, [0, 3, 2]], TT[:, [0, 1, 3]], TT[:, [0, 2, 1]]])
    key, counts = np.unique(np.sort(T, axis=1), axis=0, return_counts=True)
    assert counts.max() == 2
    B = key[counts == 1]
    area = 0.5 * np.linalg.norm(np.cross(TV[B[:, 1]] - TV[B[:, 0]], TV[B[:, 2]] - TV[B[:, 0]]), axis=1).sum()
    np.testing.assert_allclose(area, 22.0, rtol=1e-12)


@pytest.mark.parametrize("n", [8, 16, 32])
def test_marching_tets_sphere_is_on_the_sphere_closed_and_oriented(n):
    TV, TT = op.tet_grid(n)
    r = 0.7
    V, F = op.marching_tets(TV, TT, np.linalg.norm(TV, axis=1) - r, 0.0)
    h = 2.0 / n
    err = np.abs(np.linalg.norm(V, axis=1) - r)
    assert err.max() < h * h / r  # linear interpolation of the distance: error O(h^2)
    assert_closed_and_oriented(F)
    chi = len(V) - len(np.unique(np.sort(edges_of(F), axis=1), axis=0)) + len(F)
    assert chi == 2
    vol = signed_volume(V, F)
    assert 0 < vol < 4 / 3 * np.pi * r ** 3  # normals point out; an inscribed polyhedron
    assert vol > 4 / 3 * np.pi * (r - h * h / r) ** 3


def test_marching_tets_torus_genus_one_and_orientation_follows_the_gradient():
    TV, TT = op.tet_grid(24)
    R, r = 0.6, 0.25
    x, y, z = TV.T
    S = (np.sqrt(x * x + y * y) - R) ** 2 + z * z - r * r
    V, F = op.marching_tets(TV, TT, S, 0.0)
    assert_closed_and_oriented(F)
    chi = len(V) - len(np.unique(np.sort(edges_of(F), axis=1), axis=0)) + len(F)
    assert chi == 0
    np.testing.assert_allclose(signed_volume(V, F), 2 * np.pi ** 2 * R * r * r, rtol=0.05)
    # the opposite function gives the same surface, turned inside out
    V2, F2 = op.marching_tets(TV, TT, -S, 0.0)
    np.testing.assert_allclose(signed_volume(V2, F2), -signed_volume(V, F), rtol=1e-6)


def test_marching_tets_single_tet_cases():
    TV = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    TT = np.array([[0, 1, 2, 3]])
    V, F = op.marching_tets(TV, TT, [-1, 1, 1, 1], 0.0)  # one corner inside: a triangle
    assert F.shape == (1, 3)
    np.testing.assert_allclose(np.sort(V, axis=0), np.sort(0.5 * TV[1:], axis=0))
    n = np.cross(V[F[0, 1]] - V[F[0, 0]], V[F[0, 2]] - V[F[0, 0]])
    assert n @ np.ones(3) > 0  # towards increasing S
    V, F = op.marching_tets(TV, TT[:, [1, 0, 2, 3]], [-1, -1, 1, 1], 0.0)  # two and two: a quad
    assert F.shape == (2, 3) and V.shape == (4, 3)
    V, F = op.marching_tets(TV, TT, [1, 1, 1, 1], 0.0)  # not crossed
    assert V.shape == (0, 3) and F.shape == (0, 3)


def test_marching_tets_and_tet_grid_validate():
    TV, TT = op.tet_grid(2)
    S = TV[:, 0]
    with pytest.raises(ValueError, match="TT"):
        op.marching_tets(TV, TT[:, :3], S)
    with pytest.raises(ValueError, match="TT"):
        op.marching_tets(TV, TT + len(TV), S)
    with pytest.raises(ValueError, match="TT"):
        op.marching_tets(TV, np.array([[0, 0, 1, 2]]), S)
    with pytest.raises(ValueError, match="S"):
        op.marching_tets(TV, TT, S[:-1])
    with pytest.raises(ValueError, match="isovalue"):
        op.marching_tets(TV, TT, S, [0.0, 1.0])
    with pytest.raises(ValueError, match="isovalue"):
        op.marching_tets(TV, TT, S, np.inf)
    with pytest.raises(ValueError, match="n"):
        op.tet_grid(0)
    with pytest.raises(ValueError, match="lower"):
        op.tet_grid(2, lower=(0, 0, 0), upper=(1, 0, 1))


def test_marching_tets_stays_closed_when_the_level_passes_through_grid_vertices():
    """On a 40-grid of [-1, 1]^3, the torus R = 0.6, r = 0.25 passes exactly through (0.85, 0, 0) etc."""
    TV, TT = op.tet_grid(40)
    x, y, z = TV.T
    S = (np.sqrt(x * x + y * y) - 0.6) ** 2 + z * z - 0.25 ** 2
    assert (S == 0).sum() > 0
    V, F = op.marching_tets(TV, TT, S, 0.0)
    assert_closed_and_oriented(F)
    # each grid vertex on the level set is one surface vertex (not one per edge reaching it)
    for p in TV[S == 0]:
        assert (V == p).all(axis=1).sum() == 1
    chi = len(V) - len(np.unique(np.sort(edges_of(F), axis=1), axis=0)) + len(F)
    assert chi == 0
