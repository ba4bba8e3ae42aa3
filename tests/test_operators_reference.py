"""The operators against independent pure-numpy implementations, on generated meshes.

Each reference below is written from the formula (Meyer et al. 2003 for the
angle defect, cotangent weights and mixed Voronoi areas), loops over faces in
plain numpy, and shares no code with igltut or libigl.
"""

import numpy as np
import pytest

from igltut import operators as op

import _meshes

MESHES = dict(_meshes.ALL)
MESHES["icosahedron"] = _meshes.icosahedron
MESHES["flat_perturbed_grid"] = lambda: _meshes.perturbed_grid(height=0.0, seed=3)


def corner_vectors(V, F, k):
    """Edge vectors leaving corner k of each face: (to the next corner, to the previous corner)."""
    a = V[F[:, k]]
    return V[F[:, (k + 1) % 3]] - a, V[F[:, (k + 2) % 3]] - a


def corner_angles(V, F):
    """(m, 3) interior angle at each corner."""
    out = np.empty(F.shape)
    for k in range(3):
        u, w = corner_vectors(V, F, k)
        cos = np.einsum("ij,ij->i", u, w) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
        out[:, k] = np.arccos(np.clip(cos, -1.0, 1.0))
    return out


def corner_cotangents(V, F):
    """(m, 3) cotangent of the angle at each corner, cot = (u . w) / |u x w|."""
    out = np.empty(F.shape)
    for k in range(3):
        u, w = corner_vectors(V, F, k)
        out[:, k] = np.einsum("ij,ij->i", u, w) / np.linalg.norm(np.cross(u, w), axis=1)
    return out


def ref_face_areas(V, F):
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def ref_angle_defect(V, F):
    K = np.full(len(V), 2 * np.pi)
    np.subtract.at(K, F.ravel(), corner_angles(V, F).ravel())
    return K


def ref_cotangent_laplacian(V, F):
    """Dense L: for the edge opposite corner k, add cot(angle at k) / 2 to both off-diagonal entries."""
    n = len(V)
    L = np.zeros((n, n))
    cot = corner_cotangents(V, F)
    for f in range(len(F)):
        for k in range(3):
            i, j = F[f, (k + 1) % 3], F[f, (k + 2) % 3]
            L[i, j] += 0.5 * cot[f, k]
            L[j, i] += 0.5 * cot[f, k]
    L[np.diag_indices(n)] = -L.sum(axis=1)
    return L


def ref_mixed_voronoi_areas(V, F):
    """Meyer et al. 2003, Fig. 4: Voronoi area in non-obtuse triangles, A/2 or A/4 otherwise."""
    A = np.zeros(len(V))
    area = ref_face_areas(V, F)
    angles = corner_angles(V, F)
    cot = corner_cotangents(V, F)
    for f, (tri, ang) in enumerate(zip(F, angles)):
        for k in range(3):
            i, j, l = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            if ang.max() <= np.pi / 2:  # Voronoi region of corner i inside the triangle
                e_ij = np.sum((V[j] - V[i]) ** 2)
                e_il = np.sum((V[l] - V[i]) ** 2)
                # the edge ij is opposite corner l, the edge il opposite corner j
                A[i] += (e_ij * cot[f, (k + 2) % 3] + e_il * cot[f, (k + 1) % 3]) / 8
            elif ang[k] > np.pi / 2:
                A[i] += area[f] / 2
            else:
                A[i] += area[f] / 4
    return A


def ref_barycentric_areas(V, F):
    A = np.zeros(len(V))
    np.add.at(A, F.ravel(), np.repeat(ref_face_areas(V, F) / 3, 3))
    return A


def ref_gradient(V, F, u):
    """(m, 3) gradient of the linear interpolant: sum_i u_i (n x e_i) / (2 A), e_i opposite corner i."""
    p0, p1, p2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    N = np.cross(p1 - p0, p2 - p0)
    twice_area = np.linalg.norm(N, axis=1)[:, None]
    n = N / twice_area
    opposite = [p2 - p1, p0 - p2, p1 - p0]  # counter-clockwise edge opposite each corner
    return sum(u[F[:, k]][:, None] * np.cross(n, opposite[k]) for k in range(3)) / twice_area


def ref_angle_weighted_normals(V, F):
    p0, p1, p2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    N = np.cross(p1 - p0, p2 - p0)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    out = np.zeros_like(V)
    ang = corner_angles(V, F)
    for k in range(3):
        np.add.at(out, F[:, k], ang[:, k][:, None] * N)
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def ref_average_edge_length(V, F):
    E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    return np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean()


@pytest.fixture(params=sorted(MESHES))
def mesh(request):
    return MESHES[request.param]()


def test_meshes_cover_obtuse_triangles_and_boundaries():
    obtuse = [n for n, f in MESHES.items() if (corner_angles(*f()) > np.pi / 2).any()]
    assert {"torus", "perturbed_grid", "obtuse_fan", "obtuse_strip"} <= set(obtuse)


def test_face_areas(mesh):
    V, F = mesh
    np.testing.assert_allclose(op.face_areas(V, F), ref_face_areas(V, F), rtol=1e-12)


def test_angle_defect(mesh):
    V, F = mesh
    np.testing.assert_allclose(op.gaussian_curvature(V, F), ref_angle_defect(V, F), atol=1e-12)


def test_cotangent_laplacian(mesh):
    V, F = mesh
    L = op.cotangent_laplacian(V, F).toarray()
    R = ref_cotangent_laplacian(V, F)
    np.testing.assert_allclose(L, R, atol=1e-12 * np.abs(R).max())


def test_laplacian_from_gradient(mesh):
    V, F = mesh
    R = ref_cotangent_laplacian(V, F)
    np.testing.assert_allclose(op.laplacian_from_gradient(V, F).toarray(), R, atol=1e-10 * np.abs(R).max())


def test_voronoi_mass_matrix_is_meyers_mixed_area(mesh):
    V, F = mesh
    M = op.mass_matrix(V, F, kind="voronoi")
    np.testing.assert_allclose(M.diagonal(), ref_mixed_voronoi_areas(V, F), rtol=1e-12)


def test_barycentric_mass_matrix(mesh):
    V, F = mesh
    M = op.mass_matrix(V, F, kind="barycentric")
    np.testing.assert_allclose(M.diagonal(), ref_barycentric_areas(V, F), rtol=1e-12)


def test_gradient_per_face(mesh):
    V, F = mesh
    u = np.random.default_rng(7).standard_normal(len(V))
    g = op.face_vectors(op.gradient(V, F) @ u)
    np.testing.assert_allclose(g, ref_gradient(V, F, u), atol=1e-10 * np.abs(u).max() / np.sqrt(ref_face_areas(V, F).min()))


def test_mean_curvature_normal(mesh):
    V, F = mesh
    expected = -(ref_cotangent_laplacian(V, F) @ V) / ref_mixed_voronoi_areas(V, F)[:, None]
    np.testing.assert_allclose(op.mean_curvature_normal(V, F), expected, atol=1e-9 * np.abs(expected).max())


def test_mean_curvature_is_half_the_normal_component(mesh):
    V, F = mesh
    HN = -(ref_cotangent_laplacian(V, F) @ V) / ref_mixed_voronoi_areas(V, F)[:, None]
    H = 0.5 * np.einsum("ij,ij->i", HN, ref_angle_weighted_normals(V, F))
    np.testing.assert_allclose(op.mean_curvature(V, F), H, atol=1e-9 * np.abs(HN).max())


def test_vertex_normals(mesh):
    V, F = mesh
    np.testing.assert_allclose(op.vertex_normals(V, F), ref_angle_weighted_normals(V, F), atol=1e-12)


def test_face_normals_and_barycenters(mesh):
    V, F = mesh
    N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    np.testing.assert_allclose(op.face_normals(V, F), N / np.linalg.norm(N, axis=1, keepdims=True), atol=1e-12)
    np.testing.assert_allclose(op.face_barycenters(V, F), V[F].mean(axis=1), atol=1e-14)


def test_average_edge_length(mesh):
    V, F = mesh
    assert op.average_edge_length(V, F) == pytest.approx(ref_average_edge_length(V, F), rel=1e-13)


def test_one_flow_step_solves_the_linear_system(mesh):
    V, F = mesh
    dt = 1e-3
    M = np.diag(ref_barycentric_areas(V, F))
    expected = np.linalg.solve(M - dt * ref_cotangent_laplacian(V, F), M @ V)
    frames = op.mean_curvature_flow(V, F, steps=1, dt=dt)
    np.testing.assert_allclose(frames[1], expected, atol=1e-10)


def test_flow_keeps_l_fixed_and_recomputes_m():
    V, F = _meshes.torus(16, 8)
    dt = 2e-2
    L = ref_cotangent_laplacian(V, F)
    U = V.copy()
    for _ in range(3):
        M = np.diag(ref_barycentric_areas(U, F))
        U = np.linalg.solve(M - dt * L, M @ U)
    np.testing.assert_allclose(op.mean_curvature_flow(V, F, steps=3, dt=dt)[-1], U, atol=1e-10)
