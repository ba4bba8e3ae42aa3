import time

import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _progress, _validate

_ENERGIES = {
    "symmetric_dirichlet": igl.MappingEnergyType.SYMMETRIC_DIRICHLET,
    "arap": igl.MappingEnergyType.ARAP,
    "log_arap": igl.MappingEnergyType.LOG_ARAP,
    "conformal": igl.MappingEnergyType.CONFORMAL,
    "exp_conformal": igl.MappingEnergyType.EXP_CONFORMAL,
    "exp_symmetric_dirichlet": igl.MappingEnergyType.EXP_SYMMETRIC_DIRICHLET,
}


def slim(V: ArrayLike, F: ArrayLike, initial_uv: ArrayLike, iterations: int = 10,
         energy: str = "symmetric_dirichlet") -> np.ndarray:
    r"""Scalable locally injective map: a flat map that never turns a triangle over (SLIM).

    Rabinovich, Poranne, Panozzo and Sorkine-Hornung (2017), "Scalable
    locally injective mappings". With ``J_t`` the Jacobian of the map on
    triangle ``t`` and :math:`\sigma_1, \sigma_2` its singular values, the
    default energy is the symmetric Dirichlet energy

    .. math:: E(u) = \sum_t A_t\,\bigl(\sigma_1^2 + \sigma_2^2
                     + \sigma_1^{-2} + \sigma_2^{-2}\bigr),

    which is smallest (4 per unit area) for an isometry and grows without
    bound as a triangle degenerates, so a descent that starts from a map
    without flips can never flip one: the barrier stops it first. Each
    iteration is a local/global step like ARAP's, but the local step fits,
    per triangle, a weighted rotation chosen so that the global quadratic
    matches the true energy's local curvature (a reweighted proxy), and
    a line search along the result, capped where the first triangle would
    degenerate, keeps every iterate injective triangle by triangle. This is
    libigl's ``slim_precompute`` / ``slim_solve`` (the C++ tutorial's
    section 709) with no fixed vertices.

    Traps of libigl 2.6.3 that this function removes: ``slim_precompute``
    wants Fortran-ordered float64 ``V`` and int32 ``F``, and crashes the
    process on an initial uv of shape (n, 3); a start with a flipped or
    degenerate triangle makes its energy infinite and its iterates
    meaningless, so it is rejected here.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles whose cotangents are defined; every vertex in a face.
    initial_uv : (n, 2) array_like of float
        The starting map, in the units of ``V`` (the energy is not scale
        invariant: a start the size of a unit disk takes more iterations).
        Every triangle must keep its orientation (positive signed area):
        :func:`harmonic_parametrization` of a disk is a good start.
    iterations : int, 1 <= iterations < 2**31
        At most this many SLIM iterations. They run in chunks of about
        0.2 s (the kernel's interrupt stops the call between two; progress
        shows after 1.5 s), and stop early at a fixed point: a chunk that
        moves no coordinate by more than 1e-13 of the mesh's size.
    energy : {"symmetric_dirichlet", "arap", "log_arap", "conformal", "exp_conformal", "exp_symmetric_dirichlet"}
        The distortion energy (libigl's ``MappingEnergyType``).

    Returns
    -------
    uv : (n, 2) float64
        Every triangle keeps a positive signed area.

    Notes
    -----
    Scaling ``V`` and ``initial_uv`` by ``s`` scales the result by ``s``;
    rotating or moving ``V`` changes nothing. The solve runs on both
    divided by the same power of two near the mesh's size.
    """
    V, e = _validate.normalize(V)
    V, F = _validate.surface(V, F)
    _validate.cotangents_defined(V, F, "slim")
    _validate.every_vertex_in_a_face(F, len(V), "slim")
    start = _validate.uv_coordinates(initial_uv, len(V), "initial_uv")
    start = _validate.rescale(start, e, -1, "initial_uv / size")
    _validate.orientation_kept(start, F, "initial_uv")
    iterations = _validate.integer(iterations, "iterations", 1, 2**31 - 1, " (libigl keeps it in a C int)")
    _validate.choice(energy, "energy", tuple(_ENERGIES))
    data = igl.slim_precompute(np.asfortranarray(V), np.asfortranarray(F, dtype=np.int32),
                               np.asfortranarray(start), _ENERGIES[energy],
                               np.zeros(0, dtype=np.int32), np.zeros((0, 2), order="F"), 0.0)
    uv = _iterate(data, iterations)
    _validate.finite_result(uv, "slim", why="the energy overflowed (try 'symmetric_dirichlet', or a start "
                                            "closer to the surface's size)")
    return _validate.rescale(uv, e, 1, "slim")


#: a chunk of iterations that moves no uv coordinate by more than this (in units of the mesh's
#: size) is a fixed point: the next ones would give the same map
FIXED_POINT = 1e-13


def _iterate(data, iterations):
    """Up to ``iterations`` of ``igl.slim_solve`` on ``data``, in timed chunks (the same iterates as
    one call: each call continues from the last)."""
    done, chunk, uv = 0, 1, None
    with _progress.Progress("slim", iterations) as bar:
        while done < iterations:
            chunk = min(chunk, iterations - done)
            start = time.perf_counter()
            new = np.array(igl.slim_solve(data, chunk), dtype=np.float64)
            done += chunk
            moved = np.inf if uv is None else np.abs(new - uv).max()
            uv = new
            bar.update(done)
            if moved <= FIXED_POINT * max(np.abs(uv).max(), 1.0):
                break
            chunk = _progress.chunk_size((time.perf_counter() - start) / chunk)
    return uv
