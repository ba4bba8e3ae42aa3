"""Chapter 2's operators: boundaries, constrained quadratic minimisation, the bounded QP, eigenmodes."""

import sys

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import igltut
from igltut import operators as op

import _meshes


def shipped(name):
    return igltut.read_mesh(igltut.data_path(name))


def edge_set(E):
    return {tuple(sorted(e)) for e in np.asarray(E).tolist()}


# --- boundary_facets, boundary_loop -------------------------------------------------

def test_boundary_of_a_grid():
    V, F = _meshes.grid(4, 3)  # 5 x 4 vertices
    E = op.boundary_facets(F)
    assert E.shape == (14, 2) and E.dtype == np.int64
    on_edge = np.flatnonzero((V[:, 0] == 0) | (V[:, 0] == 1) | (V[:, 1] == 0) | (V[:, 1] == 1))
    assert set(np.unique(E)) == set(on_edge)
    loop = op.boundary_loop(F)
    assert loop.shape == (14,) and loop.dtype == np.int64 and set(loop) == set(on_edge)
    assert edge_set(np.column_stack([loop, np.roll(loop, -1)])) == edge_set(E)  # consecutive = edges
    directed = {tuple(e) for e in E.tolist()}
    assert {tuple(e) for e in np.column_stack([loop, np.roll(loop, -1)]).tolist()} == directed  # face orientation
    assert loop[0] == 0


def test_boundary_facets_keep_the_face_orientation():
    V, F = _meshes.grid(2, 2)
    directed = {tuple(e) for f in F.tolist() for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
    assert {tuple(e) for e in op.boundary_facets(F).tolist()} <= directed


def test_closed_mesh_has_no_boundary():
    V, F = _meshes.icosphere(2)
    assert op.boundary_facets(F).shape == (0, 2)
    loop = op.boundary_loop(F)
    assert loop.shape == (0,) and loop.dtype == np.int64


def test_annulus_has_two_loops_longest_first():
    V, F = _meshes.annulus(n=24, rings=3)
    F = F[np.linalg.norm(V[F].mean(axis=1), axis=1) > 0]  # all faces
    V[:24] *= 0.5  # keep the inner circle the shorter one in length, same count
    loops = op.boundary_loop(F)
    assert isinstance(loops, list) and [len(l) for l in loops] == [24, 24]
    assert {frozenset(l.tolist()) for l in loops} == {frozenset(range(24)), frozenset(range(72, 96))}
    _, F2 = _meshes.disk(6)
    hole = F2[np.linalg.norm(_meshes.disk(6)[0][F2].mean(axis=1), axis=1) > 0.4]
    loops = op.boundary_loop(hole)
    assert len(loops) == 2 and len(loops[0]) == 36 > len(loops[1])


def test_camelhead_boundary_regression():
    import igl

    V, F = shipped("camelhead.off")
    loop = op.boundary_loop(F)
    assert loop.shape == (56,)
    assert sorted(loop.tolist()) == sorted(igl.boundary_loop(F).tolist())
    E = op.boundary_facets(F)
    assert {tuple(e) for e in E.tolist()} == {tuple(e) for e in igl.boundary_facets(F)[0].tolist()}
    assert edge_set(op.boundary_facets(F)) == edge_set(np.column_stack([loop, np.roll(loop, -1)]))


@pytest.mark.parametrize("fn", [op.boundary_loop, op.boundary_facets])
def test_boundary_operators_reject_bad_faces(fn):
    with pytest.raises(ValueError, match="F"):
        fn([[0, 1, 2], [0, 1, 3], [0, 1, 4]])  # an edge in three faces
    with pytest.raises(ValueError, match="repeats"):
        fn([[0, 1, 1]])
    with pytest.raises(ValueError, match="start at 0"):
        fn([[0, 1, -2]])
    with pytest.raises(ValueError, match=r"\(m, 3\)"):
        fn([[0, 1]])
    with pytest.raises(TypeError, match="F"):
        fn([[0, 1, 2.5]])
    assert fn(np.array([[0, 1, 2]], dtype=np.int32)).size == (3 if fn is op.boundary_loop else 6)


def test_boundary_loop_of_a_face_flipped_against_its_neighbours():
    # a fan of 6 triangles around vertex 0 (a hexagon); the first face flipped gives vertex 2 two
    # outgoing boundary edges. This hung: the neighbour table assumed one outgoing edge a vertex
    F = np.array([[0, i, i % 6 + 1] for i in range(1, 7)])
    F[0] = F[0, ::-1]
    loop = op.boundary_loop(F)
    assert sorted(loop.tolist()) == [1, 2, 3, 4, 5, 6]
    assert edge_set(np.column_stack([loop, np.roll(loop, -1)])) == edge_set(op.boundary_facets(F))


def test_boundary_loop_rejects_a_bowtie():
    with pytest.raises(ValueError, match="vertex 0"):
        op.boundary_loop([[0, 1, 2], [0, 3, 4]])


# --- min_quad_with_fixed ----------------------------------------------------------

def random_problem(n=40, m=2, seed=0):
    rng = np.random.default_rng(seed)
    R = sp.random(n, n, density=0.1, random_state=seed)
    Q = (R @ R.T + sp.eye(n)).tocsc()
    return Q, rng.standard_normal(n), rng.standard_normal((m, n)), rng.standard_normal(m), rng


def kkt_solve(Q, B, known, Y, Aeq, Beq):
    """The full KKT system with the known values as extra equality rows, one direct sparse solve."""
    n = Q.shape[0]
    C = sp.vstack([sp.csr_matrix((np.ones(len(known)), (np.arange(len(known)), known)), shape=(len(known), n)),
                   sp.csr_matrix(Aeq)])
    K = sp.bmat([[Q, C.T], [C, None]], format="csc")
    return spla.spsolve(K, np.concatenate([-B, Y, Beq]))[:n]


def test_min_quad_with_fixed_equals_a_direct_kkt_solve():
    Q, B, Aeq, Beq, rng = random_problem()
    known, Y = np.array([3, 17, 30]), rng.standard_normal(3)
    z = op.min_quad_with_fixed(Q, B, known, Y, Aeq, Beq)
    assert z.shape == (40,) and z.dtype == np.float64
    np.testing.assert_allclose(z, kkt_solve(Q, B, known, Y, Aeq, Beq), rtol=0, atol=1e-10)
    np.testing.assert_array_equal(z[known], Y)
    np.testing.assert_allclose(Aeq @ z, Beq, atol=1e-12)
    z0 = op.min_quad_with_fixed(Q, B, known, Y)
    np.testing.assert_allclose(z0, kkt_solve(Q, B, known, Y, np.zeros((0, 40)), np.zeros(0)), atol=1e-10)


def test_min_quad_with_fixed_columns_are_independent_problems():
    Q, B, Aeq, Beq, rng = random_problem()
    known, Y = [0, 5], rng.standard_normal((2, 3))
    Bm, Beqm = rng.standard_normal((40, 3)), rng.standard_normal((2, 3))
    Z = op.min_quad_with_fixed(Q, Bm, known, Y, Aeq, Beqm)
    assert Z.shape == (40, 3)
    for j in range(3):
        np.testing.assert_allclose(Z[:, j], op.min_quad_with_fixed(Q, Bm[:, j], known, Y[:, j], Aeq, Beqm[:, j]),
                                   atol=1e-12)
    Z0 = op.min_quad_with_fixed(Q, None, known, Y)  # B=None is zero, shape from known_values
    np.testing.assert_allclose(Z0, op.min_quad_with_fixed(Q, np.zeros((40, 3)), known, Y), atol=0)


def test_laplace_equation_on_a_flat_disk():
    """Boundary values of a linear function are reproduced exactly; x^2 - y^2 to discretisation error."""
    errors = []
    for rings in (8, 16):
        V, F = _meshes.disk(rings)
        L = op.cotangent_laplacian(V, F)
        b = op.boundary_loop(F)
        x, y = V[:, 0], V[:, 1]
        linear = 1 + 2 * x - 3 * y
        z = op.min_quad_with_fixed(-L, None, b, linear[b])
        np.testing.assert_allclose(z, linear, atol=1e-12)
        harmonic = x ** 2 - y ** 2
        z = op.min_quad_with_fixed(-L, None, b, harmonic[b])
        errors.append(np.abs(z - harmonic).max())
    assert errors[0] < 2e-3 and errors[1] < errors[0] / 3  # second order: about 4x smaller per halving


def test_a_quadratic_with_identity_is_a_projection():
    c = np.array([0.3, -2.0, 5.0, 1.0])
    z = op.min_quad_with_fixed(sp.eye(4), -c, [3], [7.0])
    np.testing.assert_array_equal(z, [0.3, -2.0, 5.0, 7.0])
    z = op.min_quad_with_fixed(np.eye(4), -c, [], [], np.ones((1, 4)), [0.0])  # dense Q, dense Aeq
    np.testing.assert_allclose(z, c - c.mean(), atol=1e-15)


def test_redundant_but_consistent_constraints_are_fine():
    Q, B, Aeq, Beq, rng = random_problem(m=1)
    z = op.min_quad_with_fixed(Q, B, [1], [0.5], np.vstack([Aeq, 2 * Aeq]), np.concatenate([Beq, 2 * Beq]))
    np.testing.assert_allclose(z, op.min_quad_with_fixed(Q, B, [1], [0.5], Aeq, Beq), atol=1e-10)


def test_min_quad_with_fixed_int32_float32_lists():
    Q, B, *_ = random_problem()
    Q32 = Q.astype(np.float32)
    z = op.min_quad_with_fixed(Q32, B.astype(np.float32).tolist(),
                               np.array([2, 4], dtype=np.int32), np.array([1, 2], dtype=np.float32))
    expected = op.min_quad_with_fixed(Q32.astype(np.float64), B.astype(np.float32).astype(np.float64),
                                      [2, 4], [1.0, 2.0])
    np.testing.assert_array_equal(z, expected)


@pytest.mark.parametrize("case, error, words", [
    ("indefinite", ValueError, ["not positive definite"]),
    ("singular", ValueError, ["not positive definite"]),
    ("inconsistent", ValueError, ["contradict"]),
    ("known vs Aeq", ValueError, ["contradict"]),
    ("asymmetric", ValueError, ["symmetric"]),
    ("nan", ValueError, ["B", "non-finite"]),
    ("duplicate", ValueError, ["known", "more than once"]),
    ("range", ValueError, ["known", "index 9"]),
    ("count", ValueError, ["known_values", "one row per known"]),
    ("columns", ValueError, ["columns"]),
    ("aeq alone", ValueError, ["Aeq and Beq"]),
    ("aeq shape", ValueError, ["Aeq", "(m, 5)"]),
    ("Q none", TypeError, ["Q"]),
    ("Q shape", ValueError, ["square"]),
])
def test_min_quad_with_fixed_errors(case, error, words):
    n = 5
    T = sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1], format="csc")
    args = dict(Q=T, B=None, known=[0], known_values=[1.0])
    one = np.zeros((1, n))
    one[0, 1] = 1
    args.update({
        "indefinite": dict(Q=-T),
        "singular": dict(Q=T - sp.diags([1.0, 0, 0, 0, 1.0]), known=[], known_values=[]),
        "inconsistent": dict(Aeq=np.vstack([one, one]), Beq=[1.0, 2.0]),
        "known vs Aeq": dict(known=[1], Aeq=one, Beq=[3.0]),
        "asymmetric": dict(Q=T + sp.csc_matrix(([0.5], ([0], [1])), shape=(n, n))),
        "nan": dict(B=[0, np.nan, 0, 0, 0]),
        "duplicate": dict(known=[0, 0], known_values=[1.0, 1.0]),
        "range": dict(known=[9]),
        "count": dict(known_values=[1.0, 2.0]),
        "columns": dict(known_values=[[1.0, 2.0]], B=np.zeros((n, 3))),
        "aeq alone": dict(Aeq=one),
        "aeq shape": dict(Aeq=np.zeros((1, 3)), Beq=[0.0]),
        "Q none": dict(Q=None),
        "Q shape": dict(Q=np.zeros((2, 3))),
    }[case])
    with pytest.raises(error) as e:
        op.min_quad_with_fixed(**args)
    for w in words:
        assert w in str(e.value)


# --- quadratic_program ------------------------------------------------------------

def kkt_residuals(Q, B, Aeq, Beq, known, z, lower, upper):
    """Bound violation, then the relative KKT residuals with the multipliers recovered from z:
    stationarity, multiplier sign, equality feasibility and complementarity (|r_i| times the
    distance of z_i to its nearer bound, which must vanish on every free variable)."""
    n = len(z)
    g = Q @ z + B
    free = np.ones(n, bool)
    free[known] = False
    at_lo, at_hi = free & (z == lower), free & (z == upper)
    inner = free & ~at_lo & ~at_hi
    A = sp.csr_matrix(Aeq)
    mu = np.linalg.lstsq(A[:, inner].T.toarray(), -g[inner], rcond=None)[0] if A.shape[0] else np.zeros(0)
    r = g + A.T @ mu  # = bound multipliers (lower: >= 0, upper: <= 0), 0 on the inner variables
    scale = abs(Q).max() * np.abs(z).max() + np.abs(B).max() + 1e-300
    stationarity = np.abs(r[inner]).max() / scale
    sign = max(0.0, -r[at_lo].min(initial=0), r[at_hi].max(initial=0)) / scale
    feasibility = np.abs(A @ z - Beq).max(initial=0)
    bounds = max(0.0, (lower - z).max(), (z - upper).max())
    gap = np.maximum(np.minimum(z - lower, upper - z), 0)
    complementarity = np.abs(r[free] * gap[free]).max() / (scale * np.abs(z).max() + 1e-300)
    return bounds, stationarity, sign, feasibility, complementarity


def test_quadratic_program_with_identity_is_clipping():
    c = np.array([-1.0, 0.2, 0.7, 3.0, 0.5])
    z = op.quadratic_program(sp.eye(5), -c, [], [], 0.0, 1.0)
    np.testing.assert_array_equal(z, np.clip(c, 0, 1))


def test_quadratic_program_projection_onto_the_simplex():
    """min |z - c|^2 subject to sum z = 1, z >= 0: the closed form of Held, Wolfe & Crowder (1974)."""
    c = np.random.default_rng(2).standard_normal(30)
    u = np.sort(c)[::-1]
    css = np.cumsum(u) - 1
    rho = np.flatnonzero(u - css / np.arange(1, 31) > 0)[-1]
    expected = np.maximum(c - css[rho] / (rho + 1), 0)
    z = op.quadratic_program(sp.eye(30), -c, [], [], 0, np.inf, np.ones((1, 30)), [1.0])
    np.testing.assert_allclose(z, expected, atol=1e-14)
    assert z.min() == 0


def cheburashka_problem():
    V, F = shipped("cheburashka.off")
    L = op.cotangent_laplacian(V, F)
    M = op.mass_matrix(V, F)
    Q = (L.T @ sp.diags(1 / M.diagonal()) @ L).tocsc()
    return Q, M.diagonal()[None, :], len(V)


def count_steps(monkeypatch):
    """A list that gets one entry per active-set step (one equality-constrained solve) of quadratic_program."""
    module = sys.modules["igltut.operators.quadratic_program"]
    steps, solve = [], module.solve
    monkeypatch.setattr(module, "solve", lambda *a: steps.append(1) or solve(*a))
    return steps


def test_quadratic_program_on_cheburashka_keeps_bounds_and_kkt(monkeypatch):
    """The tutorial's problem: bi-Laplacian energy, z = 1 on the belly, mass-weighted integral 0.08, 0 <= z <= 1."""
    Q, Aeq, n = cheburashka_problem()
    steps = count_steps(monkeypatch)
    z = op.quadratic_program(Q, None, [2556], [1.0], 0.0, 1.0, Aeq, [0.08])
    # regression: the active-set method's path on this problem (bench/bench_chapter2.py prints it)
    assert len(steps) == 40 and (z == 0).sum() == 3201 and (z == 1).sum() == 1
    bounds, stationarity, sign, feasibility, complementarity = kkt_residuals(
        Q, np.zeros(n), Aeq, [0.08], [2556], z, 0.0, 1.0)
    assert bounds <= 1e-10 and z.min() == 0.0 and z.max() == 1.0
    assert stationarity <= 1e-8 and sign <= 1e-8 and feasibility <= 1e-12 and complementarity <= 1e-12
    assert z[2556] == 1.0
    unbounded = op.min_quad_with_fixed(Q, None, [2556], [1.0], Aeq, [0.08])
    assert unbounded.min() < -1 and unbounded.max() > 1.4  # what igl.active_set returns
    energy = lambda x: 0.5 * x @ (Q @ x)
    assert energy(unbounded) < energy(z)
    assert 0.3 < (z == 0).mean() < 0.7  # a large part of the surface sits on the lower bound


def test_quadratic_program_with_many_active_bounds_on_both_sides(monkeypatch):
    """Bi-Laplacian energy on a 25 x 25 grid with z = 0 on the boundary, pushed up and down by an
    oscillating load, within -0.002 <= z <= 0.002: a third of the variables end on a bound."""
    clarabel = pytest.importorskip("clarabel")
    V, F = _meshes.grid(24, 24)
    L = op.cotangent_laplacian(V, F)
    m = op.mass_matrix(V, F).diagonal()
    Q = (L.T @ sp.diags(1 / m) @ L).tocsc()
    B = -m * 2000 * np.sin(3 * np.pi * V[:, 0]) * np.sin(3 * np.pi * V[:, 1])
    rim = op.boundary_loop(F)
    steps = count_steps(monkeypatch)
    z = op.quadratic_program(Q, B, rim, np.zeros(len(rim)), -0.002, 0.002)
    unbounded = op.min_quad_with_fixed(Q, B, rim, np.zeros(len(rim)))
    assert unbounded.min() < -0.03 and unbounded.max() > 0.09  # the bounds matter
    assert (z == -0.002).sum() == 92 and (z == 0.002).sum() == 113 and len(steps) == 7  # regression
    bounds, stationarity, sign, feasibility, complementarity = kkt_residuals(
        Q, B, sp.csc_matrix((0, len(z))), np.zeros(0), rim, z, -0.002, 0.002)
    assert bounds == 0 and stationarity < 1e-10 and sign < 1e-10 and complementarity < 1e-12
    assert np.all(z[rim] == 0)
    # the same minimiser from an interior-point solver (bounds as two cones of inequalities)
    inside = np.setdiff1d(np.arange(len(z)), rim)
    k = len(inside)
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = settings.tol_feas = 1e-12
    x = np.array(clarabel.DefaultSolver(sp.triu(Q[inside][:, inside]).tocsc(), B[inside],
                                        sp.vstack([sp.eye(k), -sp.eye(k)]).tocsc(), np.full(2 * k, 0.002),
                                        [clarabel.NonnegativeConeT(2 * k)], settings).solve().x)
    np.testing.assert_allclose(z[inside], x, atol=1e-8)


def test_quadratic_program_agrees_with_an_interior_point_solver():
    clarabel = pytest.importorskip("clarabel")
    Q, B, Aeq, Beq, rng = random_problem(n=60, m=2, seed=4)
    B = 3 * B
    z = op.quadratic_program(Q, B, [0], [0.25], -0.5, 0.5, Aeq, Beq * 0.1)
    free = np.arange(1, 60)
    A = sp.vstack([sp.csc_matrix(Aeq[:, free]), sp.eye(59), -sp.eye(59)]).tocsc()
    rhs = np.concatenate([Beq * 0.1 - Aeq[:, 0] * 0.25, 0.5 * np.ones(59), 0.5 * np.ones(59)])
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = settings.tol_feas = 1e-12
    Qf = Q[free][:, free]
    q = B[free] + Q[free][:, [0]].toarray()[:, 0] * 0.25
    x = np.array(clarabel.DefaultSolver(sp.triu(Qf).tocsc(), q, A,
                                        rhs, [clarabel.ZeroConeT(2), clarabel.NonnegativeConeT(118)],
                                        settings).solve().x)
    np.testing.assert_allclose(z[free], x, atol=1e-7)
    bounds, stationarity, sign, feasibility, complementarity = kkt_residuals(Q, B, Aeq, Beq * 0.1, [0], z, -0.5, 0.5)
    assert bounds == 0 and stationarity < 1e-10 and sign < 1e-10 and feasibility < 1e-12 and complementarity < 1e-12


@pytest.mark.parametrize("kwargs, error, words", [
    (dict(lower=1.0, upper=0.0), ValueError, ["lower > upper"]),
    (dict(lower=[0.0, 0.0], upper=1.0), ValueError, ["lower", "(5,)"]),
    (dict(lower=np.nan, upper=1.0), ValueError, ["lower", "NaN"]),
    (dict(known_values=[2.0]), ValueError, ["outside its bounds"]),
    (dict(known_values=[[0.5, 0.5]]), ValueError, ["one problem"]),
    (dict(max_iterations=0), ValueError, ["max_iterations"]),
])
def test_quadratic_program_errors(kwargs, error, words):
    n = 5
    T = sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1], format="csc")
    args = dict(Q=T, B=None, known=[0], known_values=[0.5], lower=0.0, upper=1.0)
    args.update(kwargs)
    with pytest.raises(error) as e:
        op.quadratic_program(**args)
    for w in words:
        assert w in str(e.value)


def test_quadratic_program_reports_non_convergence():
    c = np.linspace(-1, 2, 20)
    with pytest.raises(RuntimeError, match="did not converge in 1 iterations"):
        op.quadratic_program(sp.eye(20), -c, [], [], 0.0, 1.0, max_iterations=1)


# --- eigen_decomposition ----------------------------------------------------------

def test_sphere_eigenvalues():
    """On a sphere of radius r: 0 once, then 2 / r^2 three times (spherical harmonics of degree 1)."""
    r = 2.0
    V, F = _meshes.icosphere(3, r)
    lam, U = op.eigen_decomposition(V, F, 5)
    assert lam.shape == (5,) and U.shape == (len(V), 5)
    assert abs(lam[0]) < 1e-10
    np.testing.assert_allclose(lam[1:4], 2 / r ** 2, rtol=1e-3)
    assert lam[4] > 1.4 * 2 / r ** 2  # degree 2: 6 / r^2
    M = op.mass_matrix(V, F)
    np.testing.assert_allclose(U.T @ M @ U, np.eye(5), atol=1e-10)
    np.testing.assert_allclose(U[:, 0], 1 / np.sqrt(M.diagonal().sum()), rtol=1e-8)  # constant
    # the degree-1 eigenspace is spanned by x, y, z: projecting them onto it leaves almost nothing
    X = V - (U[:, 1:4] @ (U[:, 1:4].T @ (M @ V)))
    assert np.sqrt(np.diag(X.T @ M @ X) / np.diag(V.T @ M @ V)).max() < 1e-2


def test_eigenpairs_solve_the_generalised_problem_and_follow_the_sign_rule():
    V, F = shipped("cow.off")
    lam, U = op.eigen_decomposition(V, F, 8)
    L, M = op.cotangent_laplacian(V, F), op.mass_matrix(V, F)
    R = L @ U + (M @ U) * lam
    assert np.abs(R).max() < 1e-8 * np.abs(L @ U).max()
    assert np.all(np.diff(lam) > 0)
    assert np.all(U[np.argmax(np.abs(U), axis=0), np.arange(8)] > 0)
    lam2, U2 = op.eigen_decomposition(2 * V, F, 8)  # eigenvalues scale as 1 / length^2
    np.testing.assert_allclose(lam2[1:], lam[1:] / 4, rtol=1e-9)
    np.testing.assert_allclose(U2, U / 2, atol=1e-8 * np.abs(U).max())


def test_beetle_eigenvalues_regression():
    V, F = shipped("beetle.off")
    lam, U = op.eigen_decomposition(V, F, 4)
    np.testing.assert_allclose(lam, [0, 7.509883, 14.607449, 19.299779], atol=1e-5)


def test_eigen_decomposition_errors():
    V, F = _meshes.icosphere(1)
    with pytest.raises(ValueError, match="k must be smaller"):
        op.eigen_decomposition(V, F, len(V))
    with pytest.raises(ValueError, match="k"):
        op.eigen_decomposition(V, F, 0)
    with pytest.raises(TypeError, match="k"):
        op.eigen_decomposition(V, F, 2.0)
    with pytest.raises(ValueError, match="no face"):
        op.eigen_decomposition(np.vstack([V, [[5, 5, 5]]]), F, 3)
