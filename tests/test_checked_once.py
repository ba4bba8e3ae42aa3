"""Issue 23: the mesh checks kept per mesh content (``_validate.checked_once``) give the same results
as checking every time, and are redone when a byte of the mesh changes."""

import collections

import igl
import numpy as np
import pytest

from igltut import _validate
from igltut import operators as op

from _meshes import icosphere, perturbed_grid


@pytest.fixture(autouse=True)
def fresh_cache():
    _validate._CHECKED.clear()
    yield
    _validate._CHECKED.clear()


def test_a_check_runs_once_per_content_and_again_after_a_change():
    V, F = perturbed_grid()
    calls = []

    def check():
        calls.append(1)
        return np.arange(3)
    a = _validate.checked_once("t", (V, F), check)
    b = _validate.checked_once("t", (V.copy(), F.copy()), check)  # equal bytes, other arrays
    assert len(calls) == 1 and a is b and a.tolist() == [0, 1, 2]
    assert not a.flags.writeable  # no caller can change the verdict for the next one
    V[3, 2] += 1e-9
    _validate.checked_once("t", (V, F), check)
    assert len(calls) == 2
    _validate.checked_once("t", (V, F.astype(np.int32)), check)  # another dtype is another content
    assert len(calls) == 3


def test_a_failing_check_is_not_kept():
    V, F = perturbed_grid()
    calls = []

    def check():
        calls.append(1)
        raise ValueError("bad")
    for _ in range(2):
        with pytest.raises(ValueError, match="bad"):
            _validate.checked_once("t", (V, F), check)
    assert len(calls) == 2 and not _validate._CHECKED


def test_the_cache_keeps_a_bounded_number_of_verdicts():
    V, F = perturbed_grid()
    for i in range(_validate.CHECKED_MESHES + 5):
        _validate.checked_once("t", (V + i, F), lambda: None)
    assert len(_validate._CHECKED) == _validate.CHECKED_MESHES


def test_cached_parametrizations_equal_the_uncached_ones_and_libigl():
    V, F = perturbed_grid(20, 17)
    first = op.harmonic_parametrization(V, F)
    assert len(_validate._CHECKED) == 1
    again = op.harmonic_parametrization(V, F)
    np.testing.assert_array_equal(first, again)
    b = igl.boundary_loop(F)
    ref = igl.harmonic(V, F, b, igl.map_vertices_to_circle(V, b), 1)
    z, w = first[:, 0] + 1j * first[:, 1], ref[:, 0] + 1j * ref[:, 1]
    rot = np.vdot(z, w) / np.vdot(z, z)  # the loops may start at other vertices: a rotation apart
    assert abs(abs(rot) - 1) < 1e-12 and np.abs(w - rot * z).max() < 1e-12
    pins, uv = [b[0], b[len(b) // 2]], [[0.0, 0.0], [1.0, 0.0]]
    l1, l2 = op.lscm(V, F, pins, uv), op.lscm(V, F, pins, uv)
    np.testing.assert_array_equal(l1, l2)
    np.testing.assert_allclose(l1, igl.lscm(V, F, np.array(pins), np.array(uv))[0], atol=1e-12)
    a1, a2 = op.arap_parametrization(V, F, first, 3), op.arap_parametrization(V, F, first, 3)
    np.testing.assert_array_equal(a1, a2)


def test_a_mesh_changed_in_place_is_checked_again():
    V, F = perturbed_grid(12, 9)
    op.harmonic_parametrization(V, F)
    i, j, k = F[0]
    V[k] = (V[i] + V[j]) / 2  # the first triangle collapses onto its edge ij
    with pytest.raises(ValueError, match="zero area"):
        op.harmonic_parametrization(V, F)
    V, F = perturbed_grid(12, 9)
    op.lscm(V, F, [0, 11], [[0, 0], [1, 0]])
    F[0] = F[1]  # a duplicated face: not a disk any more
    with pytest.raises(ValueError, match="edge-manifold"):
        op.lscm(V, F, [0, 11], [[0, 0], [1, 0]])


def test_harmonic_checks_anchoring_for_every_b_with_cached_pieces():
    V1, F1 = icosphere(2)
    V = np.vstack([V1, V1 + [3.0, 0, 0]])
    F = np.vstack([F1, F1 + len(V1)])  # two spheres
    both = [0, len(V1)]
    u = op.harmonic(V, F, both, [0.0, 1.0], 2)
    np.testing.assert_allclose(u[:len(V1)], 0, atol=1e-12)  # constants are reproduced on each piece
    np.testing.assert_allclose(u[len(V1):], 1, atol=1e-12)
    np.testing.assert_array_equal(u, op.harmonic(V, F, both, [0.0, 1.0], 2))
    with pytest.raises(ValueError, match="no fixed vertex"):
        op.harmonic(V, F, [0, 1], [0.0, 1.0], 2)  # the second sphere has none: still refused
    np.testing.assert_allclose(op.harmonic(V1, F1, [0, 5], [0.0, 1.0], 2),
                               igl.harmonic(V1, F1, np.array([0, 5]), np.array([[0.0], [1.0]]), 2)[:, 0],
                               atol=1e-12)


def test_min_quad_with_fixed_symmetry_verdict_follows_the_matrix_content():
    V, F = perturbed_grid(12, 9)
    Q = (-igl.cotmatrix(V, F)).tocsc()
    b = igl.boundary_loop(F)
    z1 = op.min_quad_with_fixed(Q, None, b, V[b, 2])
    z2 = op.min_quad_with_fixed(Q, None, b, V[b, 2])
    np.testing.assert_array_equal(z1, z2)
    np.testing.assert_allclose(z1, igl.min_quad_with_fixed(Q, np.zeros((len(V), 1)), b, V[b, 2:])[:, 0],
                               atol=1e-12)
    i = int(np.flatnonzero(Q.indices[Q.indptr[5]:Q.indptr[6]] != 5)[0]) + Q.indptr[5]
    Q.data[i] += 0.5  # one off-diagonal entry changed in place: Q is no longer symmetric
    for _ in range(2):
        with pytest.raises(ValueError, match="symmetric"):
            op.min_quad_with_fixed(Q, None, b, V[b, 2])


def test_each_cached_check_follows_the_mesh_content():
    """The per-mesh verdicts of cotangent_laplacian, gradient, principal_curvature, upsample and
    decimate are kept under the content of V and F: a mesh changed in place is checked again."""
    V, F = icosphere(2)
    np.testing.assert_allclose(op.cotangent_laplacian(V, F).toarray(), igl.cotmatrix(V, F).toarray(), atol=1e-15)
    np.testing.assert_allclose(op.gradient(V, F).toarray(), igl.grad(V, F).toarray(), atol=1e-15)
    op.principal_curvature(V, F)
    np.testing.assert_array_equal(op.upsample(V, F)[1], igl.upsample(V, F)[1])
    assert len(op.decimate(V, F, 40)[1]) <= 40
    i, j, k = F[0]
    V[k] = V[i] + 1e-9 * (V[j] - V[i]) + 1e-9 * (V[k] - V[i])   # a needle: height ~1e-9 of its edge
    with pytest.raises(ValueError, match="too thin"):
        op.cotangent_laplacian(V, F)
    V[k] = (V[i] + V[j]) / 2                                      # collinear corners: zero area
    for call in (op.gradient, op.principal_curvature):
        with pytest.raises(ValueError, match="zero area"):
            call(V, F)
    V, F = icosphere(2)
    G = np.vstack([F, F[:1]])                                     # a face twice: three faces on an edge
    with pytest.raises(ValueError, match="edge-manifold"):
        op.upsample(V, G)
    F[0] = F[0, [0, 2, 1]]                                        # one face turned over, in place
    with pytest.raises(ValueError, match="orient"):
        op.decimate(V, F, 40)


def test_surface_screen_passes_distinct_positions_with_equal_screen_values():
    """surface() screens faces with one number per vertex; distinct positions that give the same
    number (here w1 * w0 and w0 * w1) go to the exact test and pass, equal positions still fail."""
    w = _validate._SCREEN
    V = np.array([[w[1], 0.0, 0.0], [0.0, w[0], 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    h = V @ np.array(w)
    assert h[0] == h[1]                                           # the screen cannot tell them apart
    np.testing.assert_allclose(op.face_areas(V, F), igl.doublearea(V, F) / 2, rtol=1e-15)
    V[3] = V[0]
    with pytest.raises(ValueError, match=r"F\[1\] = \[0, 2, 3\] has two corners at the same position"):
        op.face_areas(V, F)


def test_finite_result_sums_first_and_still_names_the_bad_row():
    huge = np.full((4, 3), 1e308)                                 # finite, but their sum overflows
    _validate.finite_result(huge, "t")
    assert _validate._all_finite(huge) and not _validate._all_finite([1.0, np.nan])
    bad = np.ones((5, 3))
    bad[3, 1] = np.inf
    with pytest.raises(ValueError, match="1 row.*first row 3"):
        _validate.finite_result(bad, "t")
    L = igl.cotmatrix(*icosphere(1)).tocsc()
    L.data[L.indptr[2]] = np.nan                                  # sparse: the row of the bad entry
    with pytest.raises(ValueError, match=f"first row {int(L.indices[L.indptr[2]])}"):
        _validate.finite_result(L, "t")


def test_irregular_vertices_without_loose_vertices_is_libigls():
    V, F = icosphere(2)
    np.testing.assert_array_equal(op.irregular_vertices(F), np.asarray(igl.is_irregular_vertex(F), bool))
    assert op.irregular_vertices(F).sum() == 12                   # the icosahedron's valence-5 corners


def test_arap_checks_each_mesh_content_and_every_handle_set():
    V, F = icosphere(2)
    handles = [0, 5]
    U = op.ARAP(V, F, handles).solve(V[handles], iterations=3)
    np.testing.assert_allclose(U, V, atol=1e-12)                  # the rest pose stays put
    np.testing.assert_array_equal(U, op.ARAP(V, F, handles).solve(V[handles], iterations=3))
    V2, F2 = np.vstack([V, V + [3.0, 0, 0]]), np.vstack([F, F + len(V)])
    with pytest.raises(ValueError, match="no fixed vertex"):      # the second sphere has no handle
        op.ARAP(V2, F2, handles)
    i, j, k = F[0]
    V[k] = (V[i] + V[j]) / 2                                      # changed in place: checked again
    with pytest.raises(ValueError, match="zero area"):
        op.ARAP(V, F, handles)


@pytest.mark.parametrize("call", [op.face_areas, op.face_normals, op.face_barycenters, op.gaussian_curvature,
                                  op.internal_angles, op.average_edge_length, lambda V, F: op.mass_matrix(V, F)])
def test_the_cached_distinct_corner_screen_follows_the_mesh_content(call):
    V, F = icosphere(1)
    first = call(V, F)
    again = call(V.copy(), F.copy())                              # the verdict comes from the cache
    np.testing.assert_array_equal(getattr(first, "toarray", lambda: first)(),
                                  getattr(again, "toarray", lambda: again)())
    i, j = F[5, 0], F[5, 2]
    V[j] = V[i]                                                   # in place: two corners of F[5] meet
    for _ in range(2):                                            # a failing verdict is not kept
        with pytest.raises(ValueError, match=r"F\[\d+\] = .* has two corners at the same position"):
            call(V, F)


def test_disk_counts_the_faces_at_an_edge_beyond_three():
    """disk() counts both directions of an edge in one sparse sum; five faces on an edge,
    four of them running against the first, are still five (six on the diagonal: named as before)."""
    V, F = perturbed_grid(4, 4)
    G = np.vstack([F] + [F[:1, [1, 0, 2]]] * 4)
    counts = collections.Counter(tuple(sorted(e)) for f in G.tolist() for e in zip(f, f[1:] + f[:1]))
    most = max(counts.values())
    edge = min(e for e, c in counts.items() if c == most)      # the first in sorted order
    assert most == 6 and counts[tuple(sorted(F[0, :2]))] == 5   # the diagonal also has the next face
    with pytest.raises(ValueError, match=rf"edge \[{edge[0]}, {edge[1]}\] is shared by 6 faces"):
        op.harmonic_parametrization(V, G)


def test_boundary_loops_start_at_the_first_boundary_edge_and_walk_each_loop():
    V, F = perturbed_grid(5, 4)                                   # one loop
    D = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    keys = set(map(tuple, D.tolist()))
    first = next(e for e in D.tolist() if (e[1], e[0]) not in keys)
    (loop,) = _validate._boundary_loops(F, len(V))
    assert loop[:2] == first
    assert sorted(loop) == sorted(igl.boundary_loop(F).tolist())
    A = np.array([[0, 1, 2], [0, 2, 3], [0, 4, 5], [0, 5, 6]])    # two fans pinched at vertex 0
    assert _validate._boundary_loops(A, 7) is None
    two = np.vstack([F, F + len(V)])                              # two loops, in order of their first edges
    loops = _validate._boundary_loops(two, 2 * len(V))
    assert len(loops) == 2 and loops[0][:2] == first and loops[1][:2] == [first[0] + len(V), first[1] + len(V)]
