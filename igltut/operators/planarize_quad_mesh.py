import time

import igl
import numpy as np

from .. import _progress, _validate

#: a round that moves no vertex by more than this (in units of the mesh's size) is a fixed point
FIXED_POINT = 1e-13


@_validate.scale_normalized(1)  # positions (the tolerance is a ratio of lengths: no unit)
def planarize_quad_mesh(V, Q, iterations=100, tolerance=0.005):
    r"""Move the vertices of a quad mesh so that every quad becomes (nearly) planar.

    Each round fits, for every quad, the closest planar quad to its current
    corners (a local projection), then solves one sparse least-squares
    system for vertex positions that agree with those planar quads while
    staying close to the current positions (a global step); it stops when
    the largest :func:`quad_planarity` falls below ``tolerance`` or after
    ``iterations`` rounds (Bouaziz, Deuss, Schwartzburg, Weise and Pauly
    2012, "Shape-Up: shaping discrete geometry with projections"; libigl's
    ``planarize_quad_mesh``). Planar quads matter in architecture: a flat
    glass panel can only fill a planar quad.

    Parameters
    ----------
    V : (n, 3) array_like of float
    Q : (m, 4) array_like of int
    iterations : int, 1 <= iterations < 2**31
        At most this many rounds. The work stops early once the largest
        planarity is below ``tolerance``, or once a round moves no vertex by
        more than 1e-13 of the mesh's size (a fixed point: ``tolerance`` is
        then out of reach). It runs in chunks of rounds: the kernel's
        interrupt stops it within a chunk (about 0.2 s), and a call that runs
        longer than 1.5 s shows its progress.
    tolerance : float, > 0
        Target for the largest planarity (distance between diagonals over
        their mean length).

    Returns
    -------
    V_planar : (n, 3) float64
        Check the result with ``quad_planarity(V_planar, Q).max()``: when
        ``iterations`` run out first, it may stay above ``tolerance``.
    """
    V, Q = _validate.quads(V, Q)
    iterations = _validate.integer(iterations, "iterations", 1, 2**31 - 1, " (libigl keeps it in a C int)")
    tolerance = _validate.positive_float(tolerance, "tolerance")
    # libigl's rounds depend only on the current positions (and it moves their mean back to the
    # input's), so running them in chunks gives the same result as one call; between chunks the
    # kernel's interrupt is heard, progress is shown, and a fixed point ends the work early
    U, done, step = V, 0, 1
    with _progress.Progress("planarize_quad_mesh", iterations) as bar:
        while done < iterations:
            take = min(step, iterations - done)
            start = time.monotonic()
            W = np.ascontiguousarray(igl.planarize_quad_mesh(U, Q, take, tolerance))
            moved = float(np.abs(W - U).max())
            U, done = W, done + take
            if moved <= FIXED_POINT:  # below tolerance (libigl stopped) or no longer moving
                break
            step = _progress.chunk_size((time.monotonic() - start) / take, hi=1 << 16)
            bar.update(done, f"largest move {moved:.2g}")
    return U
