"""igltut.operators._amg: the large solves by AMG-preconditioned CG, forced on small meshes by lowering
the threshold, agree with the direct solves; bad input still raises the same errors."""

import igl
import numpy as np
import pytest
import scipy.sparse as sp

import igltut
import igltut.operators as op
from igltut import _progress
from igltut.operators import _amg

from _meshes import grid

TOLERANCE = 1e-8  # of the solution's range; measured 6e-11 to 3e-10 here and at 16k to 1M vertices


@pytest.fixture(scope="module")
def disk():
    V, F = igltut.read_mesh(igltut.data_path("bump-domain.obj"))
    return V, F, igl.boundary_loop(F)


@pytest.fixture
def forced(monkeypatch):
    """Every solve of two rows or more takes the AMG path; the list records the solves that did
    (True: solved, False: gave up)."""
    monkeypatch.setattr(_amg, "FROM", 2)
    calls = []
    solve = _amg.solve

    def counted(*args, **kwargs):
        X = solve(*args, **kwargs)
        calls.append(X is not None)
        return X
    monkeypatch.setattr(_amg, "solve", counted)
    return calls


def direct(monkeypatch, fn, *args):
    """``fn(*args)`` on the direct solves (the threshold out of reach)."""
    with monkeypatch.context() as m:
        m.setattr(_amg, "FROM", 10**12)
        return fn(*args)


def close(a, b):
    return np.abs(a - b).max() <= TOLERANCE * np.ptp(b)


def test_the_threshold_keeps_small_meshes_on_the_direct_solves():
    assert not _amg.used(_amg.FROM - 1) and _amg.used(_amg.FROM) and _amg.FROM >= 50_000


def test_harmonic_parametrization_agrees_with_the_direct_solve(disk, forced, monkeypatch):
    V, F, b = disk
    uv = op.harmonic_parametrization(V, F)
    assert forced == [True] and close(uv, direct(monkeypatch, op.harmonic_parametrization, V, F))
    assert np.allclose(np.linalg.norm(uv[b], axis=1), 1, atol=1e-14)  # the boundary stays exactly on the circle


def test_harmonic_k1_agrees_and_k2_stays_direct(disk, forced):
    V, F, b = disk
    bc = np.column_stack([V[b, 0] ** 2, V[b, 1] - V[b, 0]])
    u = op.harmonic(V, F, b, bc, 1)
    assert forced == [True] and close(u, igl.harmonic(V, F, b, bc, 1))
    assert np.array_equal(u[b], bc)
    h = np.concatenate([b, [int(np.argmin(np.linalg.norm(V - V.mean(0), axis=1)))]])
    w = op.harmonic(V, F, h, V[h, 0] ** 2, 2)
    assert forced == [True]  # k = 2 never asks AMG: the same values as libigl's, to rounding
    assert np.abs(w - igl.harmonic(V, F, h, (V[h, 0] ** 2)[:, None], 2)[:, 0]).max() < 1e-12


def test_lscm_stays_direct(disk, forced):
    V, F, b = disk
    pins = b[[0, len(b) // 2]]
    uv = op.lscm(V, F, pins, [[0.0, 0.0], [1.0, 0.0]])
    assert forced == [] and np.abs(uv - igl.lscm(V, F, pins, np.array([[0.0, 0.0], [1.0, 0.0]]))[0]).max() < 1e-12


def test_min_quad_with_fixed_agrees_with_the_direct_solve(disk, forced, monkeypatch):
    V, F, b = disk
    L = op.cotangent_laplacian(V, F)
    z = op.min_quad_with_fixed(-L, None, b, V[b, 0] ** 2)
    assert forced == [True] and close(z, igl.harmonic(V, F, b, (V[b, 0] ** 2)[:, None], 1)[:, 0])
    # with an equality constraint, the mean of z fixed: one more column (Q_uu^-1 A_u')
    Aeq = np.full((1, len(V)), 1 / len(V))
    args = (-L, None, b[:10], V[b[:10], 0], Aeq, [0.25])
    z = op.min_quad_with_fixed(*args)
    assert forced == [True, True] and abs(z.mean() - 0.25) < 1e-9 and np.array_equal(z[b[:10]], V[b[:10], 0])
    assert close(z, direct(monkeypatch, op.min_quad_with_fixed, *args))


def test_bad_input_raises_the_same_errors_on_the_amg_path(disk, forced):
    V, F, b = disk
    L = op.cotangent_laplacian(V, F)
    with pytest.raises(ValueError, match="not positive definite"):  # nothing fixed: singular
        op.min_quad_with_fixed(-L, None, [], [])
    with pytest.raises(ValueError, match="not positive definite"):  # the wrong sign: negative definite
        op.min_quad_with_fixed(L, None, b, V[b, 0])
    assert forced and not any(forced)  # AMG gave up on both; the direct factorisation decided
    Vg, Fg = grid(4, 4)
    with pytest.raises(ValueError, match="in no face"):
        op.harmonic_parametrization(np.vstack([Vg, [[5, 5, 5]]]), Fg)
    with pytest.raises(ValueError, match="pinned repeats"):
        op.lscm(Vg, Fg, [0, 0], [[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="b"):
        op.harmonic(Vg, Fg, [0, 99], [0.0, 1.0])


def test_solve_reaches_its_residual_and_gives_up_on_what_it_cannot_solve():
    n = 400
    A = sp.diags([-np.ones(n - 1), 2.0 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1], format="csr")  # 1-D Dirichlet
    x = np.sin(np.linspace(0, 3, n)) + np.linspace(0, 1, n) ** 3
    X = _amg.solve(A, np.column_stack([A @ x, A @ (2 * x)]), "test")
    assert np.linalg.norm(A @ X[:, 0] - A @ x) <= _amg.TOLERANCE * np.linalg.norm(A @ x)
    assert np.allclose(X[:, 1], 2 * X[:, 0], rtol=0, atol=1e-8 * np.abs(X).max())
    assert _amg.solve(-A, A @ x, "test") is None  # negative definite: non-positive curvature at once
    assert np.array_equal(_amg.solve(A, np.zeros(n), "test"), np.zeros((n, 1)))


def test_a_long_solve_shows_its_progress(monkeypatch, capsys):
    monkeypatch.setenv("IGLTUT_PROGRESS", "1")
    monkeypatch.setattr(_progress, "SHOW_AFTER", 0.0)
    V, F = grid(30, 30)
    L = igl.cotmatrix(V, F)
    b = igl.boundary_loop(F)
    free = np.setdiff1d(np.arange(len(V)), b)
    _amg.solve(-L[free][:, free], -L[free][:, b] @ V[b, 0], "harmonic")
    err = capsys.readouterr().err
    assert "harmonic: " in err and "iterations" in err and "residual" in err
