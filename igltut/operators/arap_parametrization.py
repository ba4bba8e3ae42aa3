import time

import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _progress, _validate

#: a round that moves no uv by more than this (in units of the mesh's size) is a fixed point
FIXED_POINT = 1e-13


def arap_parametrization(V: ArrayLike, F: ArrayLike, initial_uv: ArrayLike, iterations: int = 20) -> np.ndarray:
    r"""As-rigid-as-possible parametrization: a flat map whose triangles are as close to rigid copies as possible.

    Starting from ``initial_uv`` (usually :func:`harmonic_parametrization`),
    alternate a *local* step, which finds for every triangle ``t`` the
    rotation ``R_t`` closest to the Jacobian ``J_t`` of the current map (from
    the SVD of ``J_t``, reflections excluded), and a *global* step, which
    solves the cotangent-weighted Poisson system for the uv that best fits
    those rotations,

    .. math:: \sum_{t \ni ij} \tfrac12 \cot\theta^t_{ij}\,(u_i - u_j)
              = \sum_{t \ni ij} \tfrac12 \cot\theta^t_{ij}\, R_t (x^t_i - x^t_j)
              \quad \text{for every vertex } i,

    with ``x^t`` the triangle's corners in a flat frame of its own plane.
    Neither step can raise

    .. math:: E(u, R) = \sum_t A_t \, \| J_t(u) - R_t \|_F^2

    (Liu, Zhang, Xu, Gotsman and Gortler 2008, "A local/global approach to
    mesh parameterization", the ARAP variant). Lengths are kept, not only
    angles, so the result is at the scale of the surface (unlike the unit
    disk of the harmonic map) and its boundary is free. The energy does not
    change under rigid motions; vertex 0 is held where ``initial_uv`` puts it,
    which fixes the translation. Nothing prevents flipped triangles where the
    surface is far from developable. This is libigl's
    ``arap_precomputation`` / ``arap_solve`` with ``dim=2`` (per-triangle
    energy) and no dynamics; ``tests/test_parametrization.py`` checks it
    against a numpy implementation of the two steps.

    Traps: the tutorial's ``igl.ARAP`` class is gone in libigl 2.6 (the two
    functions take an ``igl.ARAPData`` object instead), and with no pinned
    vertex at all, as in the tutorial, ``arap_precomputation`` raises
    "failed" on some meshes (a flat grid in the xy plane), its system being
    singular along translations.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A topological disk, triangles of positive area.
    initial_uv : (n, 2) array_like of float
        The starting map; its triangles should not be flipped.
    iterations : int, 1 <= iterations < 2**31
        At most this many local/global rounds; the work stops early at a
        fixed point (a round that moves no uv by more than 1e-13 of the
        mesh's size). The rounds run in chunks of libigl calls: the
        kernel's interrupt stops the call within a chunk (about 0.2 s), and
        a call that runs longer than 1.5 s shows its progress.

    Returns
    -------
    uv : (n, 2) float64

    Notes
    -----
    The map has the surface's lengths: scaling ``V`` by ``s`` scales
    ``uv - uv[0]`` by ``s`` (``uv[0]`` stays at ``initial_uv[0]``), and
    rotating or moving ``V`` changes nothing. Only the directions of the
    starting map matter (its rotations start the first local step), so
    ``initial_uv`` may be at any scale. The solve runs on ``V`` and
    ``initial_uv`` divided by the same power of two near the mesh's size,
    so any size from 1e-150 to 1e150 works.
    """
    V, e = _validate.normalize(V)  # lengths in units of 2**e, uv too (the map keeps lengths)
    V, F, _ = _validate.disk_once(V, F, "arap_parametrization")
    start = _validate.uv_coordinates(initial_uv, len(V), "initial_uv")
    start = _validate.rescale(start, e, -1, "initial_uv / size")
    iterations = _validate.integer(iterations, "iterations", 1, 2**31 - 1, " (libigl keeps it in a C int)")
    data = igl.ARAPData()
    data.with_dynamics = False
    igl.arap_precomputation(V, F, 2, np.zeros(1, dtype=np.int32), data)
    # Without dynamics a round of arap_solve depends only on the current uv, so the rounds run in
    # chunks of libigl calls (the same result as one call): the kernel's interrupt is heard between
    # them, progress is shown, and a fixed point ends the work early.
    uv, done, step = start, 0, 1
    with _progress.Progress("arap_parametrization", iterations) as bar:
        while done < iterations:
            data.max_iter = take = min(step, iterations - done)
            t0 = time.monotonic()
            new = np.ascontiguousarray(igl.arap_solve(start[:1], data, uv))
            moved = float(np.abs(new - uv).max()) if np.isfinite(new).all() else np.inf
            uv, done = new, done + take
            if moved <= FIXED_POINT or not np.isfinite(moved):
                break
            step = _progress.chunk_size((time.monotonic() - t0) / take, hi=1 << 16)
            bar.update(done, f"largest move {moved:.2g}")
    if not np.isfinite(uv).all():
        raise ValueError("arap_parametrization: the solve produced non-finite uv (degenerate mesh?)")
    return _validate.rescale(uv, e, 1, "arap_parametrization")
