"""Operators: analytic values, cross-checks between operators, regression values on the shipped meshes."""

import importlib

import numpy as np
import pytest

import igltut
from igltut import operators as op

import _meshes

CLOSED = ["bumpy.off", "bunny_small.off", "cheburashka.off", "cow.off"]


def shipped(name):
    return igltut.read_mesh(igltut.data_path(name))


def euler_characteristic(V, F):
    E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    return len(np.unique(F)) - len(E) + len(F)


def boundary_vertices(F):
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E, counts = np.unique(E, axis=0, return_counts=True)
    return np.unique(E[counts == 1])


# --- Gauss-Bonnet ---------------------------------------------------------

@pytest.mark.parametrize("name", CLOSED)
def test_gauss_bonnet_on_shipped_meshes(name):
    V, F = shipped(name)
    assert euler_characteristic(V, F) == 2  # bunny_small.off included: it is closed
    assert len(boundary_vertices(F)) == 0
    assert op.gaussian_curvature(V, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)


def test_gauss_bonnet_on_a_torus_is_zero():
    V, F = _meshes.torus()
    assert euler_characteristic(V, F) == 0
    assert op.gaussian_curvature(V, F).sum() == pytest.approx(0.0, abs=1e-9)


def test_boundary_vertices_get_two_pi_minus_the_angle_sum():
    """libigl uses 2 pi - sum at the boundary too: pi more than the geodesic curvature pi - sum."""
    V, F = _meshes.perturbed_grid()
    K = op.gaussian_curvature(V, F)
    b = boundary_vertices(F)
    # Gauss-Bonnet with boundary: sum_interior K + sum_boundary (pi - angles) = 2 pi chi = 2 pi
    assert K.sum() - np.pi * len(b) == pytest.approx(2 * np.pi, abs=1e-9)
    flat_V, flat_F = _meshes.grid(4, 4)
    Kf = op.gaussian_curvature(flat_V, flat_F)
    assert Kf[0] == pytest.approx(1.5 * np.pi)  # corner with one right angle
    assert Kf[1] == pytest.approx(np.pi)  # straight boundary
    assert Kf[6] == pytest.approx(0.0, abs=1e-12)  # interior of a plane


def test_pointwise_gaussian_curvature_of_a_sphere():
    r = 2.0
    V, F = _meshes.icosphere(4, r)
    k = op.gaussian_curvature(V, F) / op.mass_matrix(V, F, "voronoi").diagonal()
    np.testing.assert_allclose(k, 1 / r**2, rtol=2e-3)


# --- Laplacian and mass matrix -------------------------------------------

def test_laplacian_from_gradient_matches_cotangent_laplacian_on_cow():
    V, F = shipped("cow.off")
    L = op.cotangent_laplacian(V, F)
    diff = abs(L - op.laplacian_from_gradient(V, F)).max()
    assert diff < 1e-10


@pytest.mark.parametrize("name", ["icosphere", "torus", "perturbed_grid", "obtuse_fan", "obtuse_strip"])
def test_laplacian_from_gradient_matches_on_generated_meshes(name):
    V, F = _meshes.ALL[name]()
    diff = abs(op.cotangent_laplacian(V, F) - op.laplacian_from_gradient(V, F)).max()
    assert diff < 1e-10


@pytest.mark.parametrize("name", CLOSED)
def test_laplacian_rows_sum_to_zero_and_it_is_symmetric(name):
    V, F = shipped(name)
    L = op.cotangent_laplacian(V, F)
    assert L.shape == (len(V), len(V))
    scale = abs(L).max()
    assert np.abs(L.sum(axis=1)).max() < 1e-12 * scale * 10
    assert abs(L - L.T).max() < 1e-12 * scale
    assert (L.diagonal() < 0).all()  # libigl's sign: negative semi-definite


def test_laplacian_is_negative_semidefinite():
    V, F = _meshes.obtuse_strip()
    eig = np.linalg.eigvalsh(op.cotangent_laplacian(V, F).toarray())
    assert eig.max() < 1e-12
    assert abs(eig).min() < 1e-12  # constants are in the kernel


def test_laplacian_kills_linear_functions_on_a_flat_mesh():
    V, F = _meshes.perturbed_grid(height=0.0)
    L = op.cotangent_laplacian(V, F).toarray()
    u = 2 * V[:, 0] - 3 * V[:, 1]
    interior = np.setdiff1d(np.arange(len(V)), boundary_vertices(F))
    np.testing.assert_allclose((L @ u)[interior], 0.0, atol=1e-12)


@pytest.mark.parametrize("kind", ["voronoi", "barycentric"])
@pytest.mark.parametrize("name", CLOSED + ["perturbed_grid", "obtuse_strip"])
def test_trace_of_mass_matrix_is_surface_area(name, kind):
    V, F = shipped(name) if name.endswith(".off") else _meshes.ALL[name]()
    M = op.mass_matrix(V, F, kind)
    area = op.face_areas(V, F).sum()
    assert M.shape == (len(V), len(V))
    assert M.diagonal().sum() == pytest.approx(area, rel=1e-12)
    assert (M.diagonal() > 0).all()
    assert M.nnz == len(V)  # diagonal


def test_mass_matrix_has_size_n_when_last_vertices_are_unused():
    V, F = _meshes.icosphere(1)
    V2 = np.vstack([V, [[5.0, 5.0, 5.0]]])
    M = op.mass_matrix(V2, F)
    assert M.shape == (len(V2), len(V2))
    assert M.diagonal()[-1] == 0.0
    np.testing.assert_array_equal(M.diagonal()[:-1], op.mass_matrix(V, F).diagonal())


# --- Curvatures on a sphere and a cylinder ---------------------------------

@pytest.fixture(scope="module")
def sphere():
    r = 2.0
    V, F = _meshes.icosphere(4, r)
    return r, V, F


def test_principal_curvature_on_a_sphere(sphere):
    r, V, F = sphere
    pc = op.principal_curvature(V, F)
    assert isinstance(pc, op.PrincipalCurvature)
    d1, d2, k1, k2, bad = pc  # five values, unpackable
    assert bad.dtype == np.int64 and len(bad) == 0
    np.testing.assert_allclose(k1, 1 / r, rtol=0.04)
    np.testing.assert_allclose(k2, 1 / r, rtol=0.04)
    assert (k1 >= k2).all()
    n = V / r  # the directions are unit tangents
    np.testing.assert_allclose(np.linalg.norm(d1, axis=1), 1.0, atol=1e-9)
    np.testing.assert_allclose(np.einsum("ij,ij->i", d1, n), 0.0, atol=0.05)
    np.testing.assert_allclose(np.einsum("ij,ij->i", d1, d2), 0.0, atol=1e-9)


def test_principal_curvature_sign_follows_orientation(sphere):
    r, V, F = sphere
    flipped = op.principal_curvature(V, F[:, ::-1])
    np.testing.assert_allclose(flipped.k2, -1 / r, rtol=0.04)
    assert (flipped.k1 >= flipped.k2).all()


def test_mean_curvature_on_a_sphere(sphere):
    r, V, F = sphere
    H = op.mean_curvature(V, F)
    np.testing.assert_allclose(H, 1 / r, rtol=1e-4)
    assert op.mean_curvature(V, F[:, ::-1]).max() < 0  # flipped orientation, flipped sign


def test_mean_curvature_normal_is_two_h_n_on_a_sphere(sphere):
    r, V, F = sphere
    HN = op.mean_curvature_normal(V, F)
    n = V / r
    # |HN| = 2H = 1 here; the irregular icosphere adds a tangential error below 0.5 %
    np.testing.assert_allclose(HN, 2 * (1 / r) * n, atol=5e-3)
    np.testing.assert_allclose(np.einsum("ij,ij->i", HN, n), 2 / r, rtol=1e-4)


def cylinder(n=30, m=20, r=0.5, angle=2.0, length=1.0):
    """A polyhedral cylinder patch and its isometric unrolling (chord spacing)."""
    t = np.linspace(0.0, angle, n + 1)
    chord = 2 * r * np.sin((t[1] - t[0]) / 2)
    P, F = _meshes.grid(n, m, n * chord, length)  # the unrolled, flat strip
    column = np.rint(P[:, 0] / chord).astype(int)
    V = np.column_stack([r * np.sin(t[column]), P[:, 1], r * np.cos(t[column])])
    return V, F, P


def test_curvatures_of_a_cylinder():
    V, F, P = cylinder(n=60, m=20, r=0.5)
    r = 0.5
    inner = (P[:, 0] > 0.3 * P[:, 0].max()) & (P[:, 0] < 0.7 * P[:, 0].max()) & (P[:, 1] > 0.3) & (P[:, 1] < 0.7)
    pc = op.principal_curvature(V, F, radius=2)
    np.testing.assert_allclose(pc.k1[inner], 1 / r, rtol=0.03)
    np.testing.assert_allclose(pc.k2[inner], 0.0, atol=0.03)
    np.testing.assert_allclose(np.abs(pc.d2[inner][:, 1]), 1.0, atol=1e-3)  # along the axis
    H = op.mean_curvature(V, F)
    np.testing.assert_allclose(H[inner], 1 / (2 * r), rtol=2e-3)
    K = op.gaussian_curvature(V, F)
    np.testing.assert_allclose(K[inner], 0.0, atol=1e-12)  # developable


@pytest.mark.parametrize("name", ["cow.off", "bunny_small.off"])
def test_principal_curvature_ordering_on_shipped_meshes(name):
    V, F = shipped(name)
    pc = op.principal_curvature(V, F)
    assert (pc.k1 >= pc.k2).all()
    assert len(pc.bad) == 0
    assert pc.d1.shape == pc.d2.shape == V.shape


def test_principal_curvature_of_a_tiny_mesh_marks_every_vertex_bad():
    V, F = _meshes.grid(1, 1)
    pc = op.principal_curvature(V, F)
    np.testing.assert_array_equal(pc.bad, [0, 1, 2, 3])
    np.testing.assert_array_equal(pc.k1, 0.0)


# --- Gradient ---------------------------------------------------------------

def test_gradient_stacking_is_x_block_then_y_then_z():
    V, F = _meshes.grid(5, 4)
    m = len(F)
    G = op.gradient(V, F)
    assert G.shape == (3 * m, len(V))
    g = G @ (2 * V[:, 0] + 3 * V[:, 1])
    np.testing.assert_allclose(g[:m], 2.0, atol=1e-12)
    np.testing.assert_allclose(g[m:2 * m], 3.0, atol=1e-12)
    np.testing.assert_allclose(g[2 * m:], 0.0, atol=1e-12)
    np.testing.assert_allclose(op.face_vectors(g), np.tile([2.0, 3.0, 0.0], (m, 1)), atol=1e-12)


def test_gradient_of_a_linear_function_is_its_tangential_part():
    V, F = _meshes.icosphere(2)
    a = np.array([0.3, -1.2, 0.7])
    g = op.face_vectors(op.gradient(V, F) @ (V @ a))
    N = op.face_normals(V, F)
    expected = a - (N @ a)[:, None] * N
    np.testing.assert_allclose(g, expected, atol=1e-12)


# --- Mean curvature flow ----------------------------------------------------

def test_flow_frames_first_is_a_copy_of_input():
    V, F = shipped("cow.off")
    frames = op.mean_curvature_flow(V, F, steps=3, dt=1e-3)
    assert len(frames) == 4
    assert all(f.shape == V.shape and f.dtype == np.float64 for f in frames)
    np.testing.assert_array_equal(frames[0], V)
    frames[0][0, 0] += 1.0
    assert V[0, 0] != frames[0][0, 0]  # a copy, not the caller's array


def test_flow_shrinks_area_and_smooths_cow():
    V, F = shipped("cow.off")
    frames = op.mean_curvature_flow(V, F, steps=10, dt=1e-3)
    areas = [op.face_areas(U, F).sum() for U in frames]
    assert all(b < a for a, b in zip(areas, areas[1:]))
    assert np.isfinite(frames[-1]).all()


def test_flow_keeps_a_sphere_round_and_shrinks_it_at_rate_two_over_r():
    r, dt, steps = 1.0, 1e-3, 10
    V, F = _meshes.icosphere(3, r)
    frames = op.mean_curvature_flow(V, F, steps=steps, dt=dt)
    radius = np.linalg.norm(frames[-1], axis=1)
    assert radius.std() / radius.mean() < 1e-3
    # dr/dt = -2/r for mean curvature flow; backward Euler is close for small dt
    assert radius.mean() == pytest.approx(np.sqrt(r**2 - 4 * dt * steps), rel=1e-3)
    np.testing.assert_allclose(frames[-1].mean(axis=0), 0.0, atol=1e-9)


def test_flow_with_zero_steps_and_voronoi_mass():
    V, F = _meshes.icosphere(2)
    assert len(op.mean_curvature_flow(V, F, steps=0)) == 1
    a = op.mean_curvature_flow(V, F, steps=2, dt=1e-2, kind="voronoi")[-1]
    b = op.mean_curvature_flow(V, F, steps=2, dt=1e-2)[-1]
    assert np.abs(a - b).max() < 1e-2 and np.abs(a - b).max() > 0  # nearly, not exactly equal


# --- Exact geodesics ----------------------------------------------------------

def test_geodesics_on_a_flat_grid_are_euclidean():
    V, F = _meshes.grid(12, 8, 1.5, 1.0)
    for s in (0, 50, len(V) - 1):
        D = op.exact_geodesic(V, F, s)
        np.testing.assert_allclose(D, np.linalg.norm(V - V[s], axis=1), atol=1e-12)


def test_geodesics_on_an_irregular_flat_grid_are_euclidean():
    V, F = _meshes.perturbed_grid(height=0.0)
    D = op.exact_geodesic(V, F, [7], targets=np.arange(0, len(V), 3))
    np.testing.assert_allclose(D, np.linalg.norm(V[::3] - V[7], axis=1), atol=1e-12)


def test_geodesics_on_a_cylinder_are_distances_in_the_unrolled_strip():
    V, F, P = cylinder()
    D = op.exact_geodesic(V, F, 0)
    np.testing.assert_allclose(D, np.linalg.norm(P - P[0], axis=1), atol=1e-12)


def test_geodesics_on_a_sphere_approach_great_circles():
    V, F = _meshes.icosphere(4)
    D = op.exact_geodesic(V, F, 0)
    great = np.arccos(np.clip(V @ V[0], -1, 1))
    np.testing.assert_allclose(D, great, atol=3e-3)


def test_geodesics_on_bunny_small_from_vertex_0():
    V, F = shipped("bunny_small.off")
    D = op.exact_geodesic(V, F, sources=[0])
    assert D.shape == (len(V),)
    assert D[0] == 0.0
    assert D.max() == pytest.approx(0.1595855445009444, abs=1e-12)  # measured on libigl 2.6.3
    assert int(D.argmax()) == 2867


def test_geodesic_targets_subset_and_several_sources():
    V, F = _meshes.grid(10, 10)
    D = op.exact_geodesic(V, F, sources=[0, 120], targets=[0, 60, 120, 10])
    expected = np.minimum(np.linalg.norm(V[[0, 60, 120, 10]] - V[0], axis=1),
                          np.linalg.norm(V[[0, 60, 120, 10]] - V[120], axis=1))
    np.testing.assert_allclose(D, expected, atol=1e-12)


def test_geodesics_to_unreachable_vertices_are_infinite():
    V1, F1 = _meshes.icosphere(1)
    n = len(V1)
    V = np.vstack([V1, V1 + 3.0, [[9.0, 9.0, 9.0]]])
    F = np.vstack([F1, F1 + n])
    D = op.exact_geodesic(V, F, 0)
    assert np.isfinite(D[:n]).all() and D[0] == 0
    assert np.isinf(D[n:]).all()
    np.testing.assert_allclose(D[:n], op.exact_geodesic(V1, F1, 0), atol=1e-14)


eg = importlib.import_module("igltut.operators.exact_geodesic")  # the module (the package exports the function)


def libigl_geodesic(V, F, sources, targets):
    import igl
    return igl.exact_geodesic(V, F, VS=np.asarray(sources, np.int64), VT=np.asarray(targets, np.int64))


@pytest.mark.parametrize("name", ["bunny_small.off", pytest.param("cheburashka.off", marks=pytest.mark.slow), "cow.off"])
def test_pygeodesic_backend_equals_libigl_on_shipped_meshes(name):
    """The default backend (pygeodesic) and libigl run the same exact algorithm: equal to 1e-12.

    (Not on bumpy.off: see the next test.)
    """
    assert eg._pygeodesic() is not None  # a dependency: the fast backend is the one tested here
    V, F = shipped(name)
    n = len(V)
    every = np.arange(n)
    for s in (0, n // 2):
        D = op.exact_geodesic(V, F, s)
        assert D[s] == 0 and D.max() > 0
        np.testing.assert_allclose(D, libigl_geodesic(V, F, [s], every), rtol=0, atol=1e-12)
    sources, targets = [1, n // 3, n - 1], np.arange(0, n, 7)
    D = op.exact_geodesic(V, F, sources, targets)
    np.testing.assert_allclose(D, libigl_geodesic(V, F, sources, targets), rtol=0, atol=1e-12)
    # several sources: the distance to the nearest, i.e. the minimum over one-source runs
    each = np.min([op.exact_geodesic(V, F, s, targets) for s in sources], axis=0)
    np.testing.assert_allclose(D, each, rtol=0, atol=1e-12)


def test_on_bumpy_libigl_measures_traced_paths_and_pygeodesic_the_windows():
    """libigl 2.6.3 returns the length of the path it traces back from each target, which on the
    flat sides of bumpy.off comes out up to 3.3e-7 longer than the window distance pygeodesic
    returns, and differs between the two directions; pygeodesic's value is symmetric."""
    V, F = shipped("bumpy.off")
    s, t = 300, 546
    D = op.exact_geodesic(V, F, s)
    L = libigl_geodesic(V, F, [s], np.arange(len(V)))
    gap = L - D
    assert gap.min() > -1e-12  # libigl's path lengths are never shorter
    assert 2e-7 < gap.max() < 1e-6 and int(np.argmax(gap)) == t
    assert op.exact_geodesic(V, F, t, targets=s)[0] == pytest.approx(D[t], abs=1e-12)
    assert abs(libigl_geodesic(V, F, [t], [s])[0] - L[t]) > 1e-7
    assert np.count_nonzero(gap > 1e-12) < 0.01 * len(V)  # elsewhere they agree


@pytest.mark.slow
def test_pygeodesic_backend_equals_libigl_on_camelhead():
    """A mesh with a boundary (libigl takes about 2 s here)."""
    V, F = shipped("camelhead.off")
    D = op.exact_geodesic(V, F, 0)
    np.testing.assert_allclose(D, libigl_geodesic(V, F, [0], np.arange(len(V))), rtol=0, atol=1e-12)
    assert D.max() == pytest.approx(0.858759345263706, abs=1e-12)  # measured (pygeodesic 0.1.11)


def test_libigl_backend_when_pygeodesic_is_missing(monkeypatch):
    V, F = shipped("cow.off")
    fast = op.exact_geodesic(V, F, [5, 900], targets=np.arange(0, len(V), 3))
    calls = []
    libigl = eg.igl.exact_geodesic
    monkeypatch.setattr(eg, "_pygeodesic", lambda: None)
    monkeypatch.setattr(eg.igl, "exact_geodesic", lambda *a, **k: calls.append(1) or libigl(*a, **k))
    eg._last.clear()
    slow = op.exact_geodesic(V, F, [5, 900], targets=np.arange(0, len(V), 3))
    assert calls == [1]
    np.testing.assert_allclose(slow, fast, rtol=0, atol=1e-12)


def test_geodesic_set_up_is_reused_for_the_same_mesh_and_redone_for_a_changed_one():
    V, F = shipped("bumpy.off")
    D0 = op.exact_geodesic(V, F, 0)
    (mesh,) = eg._last.values()
    D1 = op.exact_geodesic(V, F, 17)
    assert list(eg._last.values()) == [mesh] and len(mesh._solvers) == 1  # same checks, same solver
    assert D1[17] == 0 and D1[0] == pytest.approx(D0[17], abs=1e-12)  # symmetric
    V *= 3.0  # changed in place: the cache compares contents, not identities
    # (not a power of two: the operator divides V by one, so 2 * V would be the same mesh to it)
    np.testing.assert_allclose(op.exact_geodesic(V, F, 0), 3 * D0, rtol=1e-12)
    assert list(eg._last.values()) != [mesh]


def test_geodesics_from_sources_in_two_components():
    V1, F1 = _meshes.icosphere(1)
    n = len(V1)
    V = np.vstack([V1, [[9.0, 9.0, 9.0]], V1 + 3.0])  # an isolated vertex between them
    F = np.vstack([F1, F1 + n + 1])
    D = op.exact_geodesic(V, F, [0, n + 1 + 4])
    single = op.exact_geodesic(V1, F1, 0)
    np.testing.assert_allclose(D[:n], single, atol=1e-14)
    np.testing.assert_allclose(D[n + 1:], op.exact_geodesic(V1, F1, 4), atol=1e-14)
    assert np.isinf(D[n])


def test_geodesics_that_stall_at_a_non_manifold_vertex_raise():
    """Faces meeting only at corners (found by the fuzz test, seed 209): pygeodesic leaves a
    connected target without a source, which igltut reports instead of a wrong number."""
    V = [[-0.35539281917646676, -1.4906312572267881, -0.14642892562190926],
         [-0.09627431717848736, -2.2812013824359996, -0.06684317161619481],
         [-1.2545595392330735, 0.5829623903081216, -0.8591506301003622],
         [-1.6705758440229825, 1.1507213593117955, 1.1980341169884747],
         [0.735548762636232, 0.30187174544744255, -1.1420317399172741],
         [0.5357604578114669, -1.8145554026987276, 0.5020206408466943],
         [0.19103149743130574, -0.013351743590225914, 0.34950745475816886],
         [-1.9018336733882797, 0.9466493807591259, -0.16984687385673536],
         [-1.0042124049296348, -0.16444788407865468, -0.6928853591104673]]
    F = [[7, 4, 8], [5, 3, 0], [4, 5, 3], [0, 2, 6], [0, 6, 5], [1, 8, 6]]
    with pytest.raises(ValueError, match="non-manifold vertex"):
        op.exact_geodesic(V, F, 7)


def test_a_bowtie_vertex_is_not_crossed():
    """Two triangles sharing only vertex 0: the exact front does not cross it, so the far corners
    are unreached although connected; that is an error, never inf (or 0, as libigl says)."""
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0.1], [0, -1, 0.2]], float)
    F = np.array([[0, 1, 2], [0, 3, 4]])
    for _ in range(5):  # pygeodesic reports this stall in two ways (an overflow or inf): both raise
        with pytest.raises(ValueError, match="non-manifold vertex"):
            op.exact_geodesic(V, F, 1)
    D = op.exact_geodesic(V, F, 1, targets=[0, 1, 2])  # the reached side alone is fine
    np.testing.assert_allclose(D, [1, 0, np.sqrt(2)], atol=1e-12)


# --- Helpers --------------------------------------------------------------------

def test_average_edge_length_of_bunny_small():
    V, F = shipped("bunny_small.off")
    assert op.average_edge_length(V, F) == pytest.approx(0.004661094877063719, rel=1e-15)


def test_average_edge_length_counts_each_edge_once():
    V, F = _meshes.grid(1, 1)  # 4 sides of length 1, one diagonal
    assert op.average_edge_length(V, F) == pytest.approx((4 + np.sqrt(2)) / 5, rel=1e-15)


def test_areas_normals_and_barycenters_of_a_unit_square():
    V, F = _meshes.grid(1, 1)
    np.testing.assert_allclose(op.face_areas(V, F), [0.5, 0.5])
    np.testing.assert_allclose(op.face_normals(V, F), [[0, 0, 1], [0, 0, 1]])
    np.testing.assert_allclose(op.vertex_normals(V, F), np.tile([0, 0, 1.0], (4, 1)))
    np.testing.assert_allclose(op.face_barycenters(V, F), [[2 / 3, 1 / 3, 0], [1 / 3, 2 / 3, 0]])


def test_sphere_vertex_normals_point_outwards():
    V, F = _meshes.icosphere(3)
    for weighting in ("angle", "area", "uniform"):
        N = op.vertex_normals(V, F, weighting=weighting)
        np.testing.assert_allclose(np.einsum("ij,ij->i", N, V), 1.0, atol=1e-3)


def test_surface_area_of_a_fine_sphere():
    V, F = _meshes.icosphere(5)
    assert op.face_areas(V, F).sum() == pytest.approx(4 * np.pi, rel=1e-3)


def test_int32_faces_float32_vertices_and_lists_give_the_same_results():
    V, F = _meshes.icosphere(1)
    K = op.gaussian_curvature(V, F)
    np.testing.assert_array_equal(op.gaussian_curvature(V, F.astype(np.int32)), K)
    np.testing.assert_array_equal(op.gaussian_curvature(V.tolist(), F.tolist()), K)
    np.testing.assert_array_equal(op.gaussian_curvature(V, F.astype(float)), K)
    np.testing.assert_allclose(op.gaussian_curvature(V.astype(np.float32), F), K, atol=1e-5)
