"""Chapter 8b's operators: decimate, signed_distance, marching_cubes, mesh_boolean (issue 22).

Values: face counts and Hausdorff distances of decimation, the signed distance
of a sphere, marching cubes of a sphere within the grid spacing, the volume
identities of booleans on two cubes. Inputs that make libigl or CGAL crash,
hang or fail silently are run in a subprocess, so that a crash fails the test
instead of killing pytest.
"""

import subprocess
import sys
import textwrap

import igl
import numpy as np
import pytest

import igltut
from igltut import _validate
from igltut import operators as op

import _meshes


def volume(V, F):
    return _validate.signed_volume(V, F)


def cube(size=1.0, corner=(0.0, 0.0, 0.0)):
    """An axis-aligned cube, outward oriented."""
    V = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float) * size + corner
    F = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return V, F


def grid(n, lo=-1.0, hi=1.0):
    x = np.linspace(lo, hi, n)
    return x, np.stack(np.meshgrid(x, x, x, indexing="ij"), -1).transpose(2, 1, 0, 3).reshape(-1, 3)


# -- decimate ----------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def fertility():
    return igltut.read_mesh(igltut.data_path("fertility.off"))


@pytest.mark.parametrize("method", ["shortest_edge", "qslim"])
@pytest.mark.parametrize("target", [4000, 1000, 300])
def test_decimate_reaches_the_face_count_and_stays_close(fertility, method, target):
    V, F = fertility
    U, G = op.decimate(V, F, target, method)
    assert target - 2 <= len(G) <= target  # a closed mesh loses two faces per collapse
    assert np.array_equal(np.unique(G), np.arange(len(U)))  # every vertex used
    # closed, same genus: Euler characteristic of fertility (genus 4) is -6
    assert len(U) - len(G) * 3 // 2 + len(G) == len(V) - len(F) * 3 // 2 + len(F) == -6
    _validate.oriented_manifold(G, closed=True)
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    h = igl.hausdorff(V, F, U, G) / diagonal
    assert h < {4000: 0.01, 1000: 0.05, 300: 0.1}[target] * (3 if method == "shortest_edge" else 1)


def test_qslim_is_closer_than_shortest_edge(fertility):
    V, F = fertility
    h = {m: igl.hausdorff(V, F, *op.decimate(V, F, 1000, m)) for m in ("shortest_edge", "qslim")}
    assert h["qslim"] < 0.5 * h["shortest_edge"]


def test_decimate_above_the_face_count_returns_the_mesh_unchanged():
    V, F = _meshes.icosphere(2)
    U, G = op.decimate(V, F, len(F))
    assert np.array_equal(U, V) and np.array_equal(G, F)


def test_decimate_warns_when_the_target_cannot_be_reached():
    V, F = _meshes.icosahedron()
    with pytest.warns(RuntimeWarning, match="more than max_faces=2"):
        U, G = op.decimate(V, F, 2)
    assert len(G) == 4  # a closed genus-0 mesh keeps at least a tetrahedron's 4 faces


def test_decimate_is_exact_under_powers_of_two():
    V, F = _meshes.icosphere(3)
    U, G = op.decimate(V, F, 200, "qslim")
    U2, G2 = op.decimate(V * 2.0**-40, F, 200, "qslim")
    assert np.array_equal(G, G2) and np.array_equal(U2, U * 2.0**-40)


def test_decimate_keeps_a_boundary():
    V, F = _meshes.grid(20, 20)
    U, G = op.decimate(V, F, 100)
    assert 98 <= len(G) <= 100 and np.allclose(U[:, 2], 0)
    assert (U[:, :2] >= 0).all() and (U[:, :2] <= 1).all()  # midpoints of edges stay in the square
    assert 0.75 < op.face_areas(U, G).sum() <= 1.0  # collapsed boundary edges cut its corners a little
    assert len(_validate._boundary_loops(G, len(U))) == 1


# -- signed_distance ---------------------------------------------------------------------------

@pytest.mark.parametrize("sign", ["winding", "pseudonormal"])
def test_signed_distance_of_a_sphere(sign):
    r = 0.8
    V, F = _meshes.icosphere(4, r)
    sag = r * (1 - np.cos(np.max(np.arccos(np.clip(np.sum(V[F[:, 0]] * V[F[:, 1]], 1) / r**2, -1, 1)))))
    P = np.random.default_rng(1).uniform(-1.5, 1.5, (2000, 3))
    d, C = op.signed_distance(P, V, F, sign)
    exact = np.linalg.norm(P, axis=1) - r
    assert np.abs(d - exact).max() <= sag  # the mesh lies between r - sag and r
    inside = np.linalg.norm(P, axis=1) < r - sag
    assert (d[inside] < 0).all() and (d[np.linalg.norm(P, axis=1) > r] > 0).all()
    assert np.allclose(np.linalg.norm(P - C, axis=1), np.abs(d))
    assert (np.abs(np.linalg.norm(C, axis=1) - r) <= sag + 1e-12).all()


def test_both_signs_agree_on_a_closed_mesh():
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    P = np.random.default_rng(2).uniform(V.min(0), V.max(0), (3000, 3))
    d1, C1 = op.signed_distance(P, V, F, "winding")
    d2, C2 = op.signed_distance(P, V, F, "pseudonormal")
    assert (d1 < 0).sum() > 100 and np.allclose(d1, d2, atol=1e-12)


def test_winding_sign_does_not_shrink_distances_near_a_hole():
    """libigl multiplies by 1 - 2|w| in winding mode; igltut returns the true distance."""
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    F = F[:-300]
    P = np.random.default_rng(3).uniform(V.min(0), V.max(0), (500, 3))
    d, C = op.signed_distance(P, V, F)
    unsigned = igl.signed_distance(P, V, F, igl.SIGNED_DISTANCE_TYPE_UNSIGNED)[0]
    libigl = igl.signed_distance(P, V, F, igl.SIGNED_DISTANCE_TYPE_WINDING_NUMBER)[0]
    assert np.allclose(np.abs(d), unsigned, atol=1e-15)
    assert np.abs(np.abs(libigl) - unsigned).max() > 1e-3  # the trap is real


def test_pseudonormal_needs_a_closed_mesh():
    V, F = _meshes.icosphere(2)
    with pytest.raises(ValueError, match="not closed"):
        op.signed_distance(V * 2, V, F[:-1], "pseudonormal")
    assert op.signed_distance(V * 2, V, F[:-1])[0].min() > 0  # the winding sign works there


# -- marching_cubes ----------------------------------------------------------------------------

def test_marching_cubes_of_a_sphere_within_the_grid_spacing():
    r, n = 0.7, 25
    x, G = grid(n)
    h = x[1] - x[0]
    V, F = op.marching_cubes(np.linalg.norm(G, axis=1) - r, G, (n, n, n))
    assert (np.abs(np.linalg.norm(V, axis=1) - r) < h).all()
    assert np.abs(np.linalg.norm(V, axis=1) - r).max() < 0.05 * h  # linear interpolation of a smooth function
    assert volume(V, F) == pytest.approx(4 / 3 * np.pi * r**3, rel=0.03)  # outward: positive
    _validate.oriented_manifold(F, closed=True)


def test_marching_cubes_follows_libigl_order_x_fastest():
    """An ellipsoid with different axes along x, y and z: its extents come out on the right axes."""
    nx, ny, nz = 21, 25, 29
    G = np.stack(np.meshgrid(np.linspace(-1, 1, nx), np.linspace(-1, 1, ny), np.linspace(-1, 1, nz),
                             indexing="ij"), -1).transpose(2, 1, 0, 3).reshape(-1, 3)
    axes = np.array([0.9, 0.6, 0.3])
    V, F = op.marching_cubes(np.linalg.norm(G / axes, axis=1) - 1, G, (nx, ny, nz))
    assert np.allclose(V.max(0), axes, atol=0.02)


def test_marching_cubes_refuses_a_grid_in_another_order():
    x, G = grid(6)
    zfastest = np.stack(np.meshgrid(x, x, x, indexing="ij"), -1).reshape(-1, 3)
    with pytest.raises(ValueError, match="libigl's order"):
        op.marching_cubes(np.linalg.norm(zfastest, axis=1) - 0.5, zfastest[::-1], (6, 6, 6))
    with pytest.raises(ValueError, match="nx\\*ny\\*nz = 216"):
        op.marching_cubes(np.zeros(216), G[:-1], (6, 6, 6))
    with pytest.raises(ValueError, match="values must hold one value per vertex"):
        op.marching_cubes(np.zeros(215), G, (6, 6, 6))


def test_marching_cubes_of_an_uncrossed_level_is_empty():
    x, G = grid(5)
    V, F = op.marching_cubes(np.ones(125), G, (5, 5, 5))
    assert V.shape == (0, 3) and F.shape == (0, 3)


# -- mesh_boolean ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def cubes():
    return cube(), cube(1.0, (0.5, 0.5, 0.5))


@pytest.mark.parametrize("operation, expected", [("union", 2 - 0.125), ("intersection", 0.125),
                                                 ("difference", 1 - 0.125), ("xor", 2 - 0.25)])
def test_boolean_volumes_of_two_cubes(cubes, operation, expected):
    (A, FA), (B, FB) = cubes
    V, F = op.mesh_boolean(A, FA, B, FB, operation)
    assert volume(V, F) == pytest.approx(expected, abs=1e-12)
    if operation != "xor":  # xor's two parts touch along edges
        _validate.oriented_manifold(F, closed=True)


def test_boolean_volume_identities_on_two_spheres():
    A, FA = _meshes.icosphere(3)
    B, FB = A + [0.7, 0.3, 0.1], FA
    vol = {o: volume(*op.mesh_boolean(A, FA, B, FB, o)) for o in ("union", "intersection", "difference", "xor")}
    a, b = volume(A, FA), volume(B, FB)
    assert vol["union"] + vol["intersection"] == pytest.approx(a + b, rel=1e-12)
    assert vol["difference"] == pytest.approx(a - vol["intersection"], rel=1e-12)
    assert vol["xor"] == pytest.approx(vol["union"] - vol["intersection"], rel=1e-12)
    assert 0 < vol["intersection"] < a


def test_boolean_of_disjoint_solids(cubes):
    (A, FA), _ = cubes
    V, F = op.mesh_boolean(A, FA, A + 3, FA, "intersection")
    assert V.shape == (0, 3) and F.shape == (0, 3)
    V, F = op.mesh_boolean(A, FA, A + 3, FA, "union")
    assert volume(V, F) == pytest.approx(2.0)


# -- inputs the libraries do not forgive: each in a subprocess ---------------------------------

PRELUDE = """
import numpy as np, igltut
from igltut import operators as op
def cube(size=1.0, corner=(0.0, 0.0, 0.0)):
    V = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float) * size + corner
    F = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return V, F
A, FA = cube(); B, FB = cube(1.0, (0.5, 0.5, 0.5))
K, FK = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
x = np.linspace(-1, 1, 6)
G = np.stack(np.meshgrid(x, x, x, indexing="ij"), -1).transpose(2, 1, 0, 3).reshape(-1, 3)
"""

# (what libigl / CGAL does with it, the call, the message igltut gives instead)
BAD = {
    "boolean inf (CGAL aborts)": ("Ai = A.copy(); Ai[0, 0] = np.inf; op.mesh_boolean(Ai, FA, B, FB)", "non-finite"),
    "boolean open (CGAL fails)": ("op.mesh_boolean(A, FA[:-1], B, FB)", "not closed"),
    "boolean self-intersecting (meaningless)":
        ("op.mesh_boolean(np.vstack([A, B + 0.1]), np.vstack([FA, FB + 8]), B, FB)", "intersects itself"),
    "boolean inside out (meaningless)": ("op.mesh_boolean(A, FA[:, ::-1], B, FB)", "inside out"),
    "boolean duplicate face (CGAL fails)": ("op.mesh_boolean(A, np.vstack([FA, FA[:1]]), B, FB)", "not edge-manifold"),
    "boolean non-manifold edge": ("op.mesh_boolean(np.vstack([A, A + [1, 1, 0]]), np.vstack([FA, FA + 8, [[0, 1, 12]]]), B, FB)",
                                  "not edge-manifold"),
    "boolean repeated corner": ("op.mesh_boolean(A, np.vstack([FA, [[0, 0, 1]]]), B, FB)", "repeat a vertex"),
    "boolean unknown operation": ("op.mesh_boolean(A, FA, B, FB, 'resolve')", "operation must be one of"),
    "decimate one face flipped (libigl never returns)":
        ("FF = FK.copy(); FF[0] = FF[0, ::-1]; op.decimate(K, FF, 200)", "not consistently oriented"),
    "decimate non-manifold edge (libigl returns nothing)":
        ("op.decimate(K, np.vstack([FK, [[FK[0, 0], FK[0, 1], FK[5, 2]]]]), 200)", "not edge-manifold"),
    "decimate non-manifold vertex (libigl returns nothing)": ("op.decimate(K, FK[:-10], 200)", "not vertex-manifold"),
    "decimate max_faces 0": ("op.decimate(K, FK, 0)", "max_faces must be an integer >= 1"),
    "decimate index past the end": ("op.decimate(K, FK + 1, 200)", "outside 0..501"),
    "signed_distance index past the end (libigl crashes)": ("op.signed_distance(K, K, FK + 1)", "outside 0..501"),
    "signed_distance 2-D points (libigl answers garbage)": ("op.signed_distance(K[:, :2], K, FK)", "shape"),
    "signed_distance NaN point": ("P = K.copy(); P[3, 1] = np.nan; op.signed_distance(P, K, FK)", "non-finite"),
    "marching_cubes shape 0 (libigl crashes)": ("op.marching_cubes(np.zeros(216), G, (0, 6, 6))", "shape\\[0\\] must be an integer >= 2"),
    "marching_cubes too few values (libigl reads past the end)":
        ("op.marching_cubes(np.zeros(200), G, (6, 6, 6))", "one value per vertex"),
    "marching_cubes shape larger than the grid (libigl reads past the end)":
        ("op.marching_cubes(np.zeros(216), G, (12, 6, 6))", "one value per vertex"),
    "marching_cubes NaN value": ("S = np.zeros(216); S[7] = np.nan; op.marching_cubes(S, G, (6, 6, 6))", "non-finite"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_raises_a_clear_error_and_the_process_survives(case):
    call, message = BAD[case]
    code = PRELUDE + textwrap.dedent(f"""
    import re
    try:
        {call}
    except (ValueError, TypeError) as e:
        assert re.search({message!r}, str(e)), str(e)
        print("RAISED", type(e).__name__)
    else:
        print("NO ERROR")
    """)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"{case}: exit {run.returncode}\n{run.stderr[-2000:]}"
    assert "RAISED" in run.stdout, run.stdout + run.stderr[-2000:]
