import signal

import igl
import igl.embree
import numpy as np
from numpy.typing import ArrayLike

from .. import _progress, _validate
from .vertex_normals import vertex_normals

#: how far above the surface (along the normal, in bounding-box diagonals) rays start
OFFSET = 1e-5
#: most rays per point: the Monte Carlo error 0.5 / sqrt(samples) is 5e-4 there
MAX_SAMPLES = 2**20
#: rays per libigl call (about 0.05 to 0.1 s on one idle core): the interrupt's delay
RAYS_PER_CHUNK = 1 << 16
#: libigl's peak memory per sample of one call (measured: 138 MB for 4e6 samples)
BYTES_PER_SAMPLE = 40


def ambient_occlusion(V: ArrayLike, F: ArrayLike, samples: int = 500, points: ArrayLike | None = None,
                      normals: ArrayLike | None = None) -> np.ndarray:
    r"""Fraction of the hemisphere above each sample point that the mesh hides (ray casting).

    From every sample point ``p`` with normal ``n``, ``samples`` rays leave in
    random directions ``d`` of the hemisphere ``d . n > 0``; the occlusion is
    the fraction of them that hit the mesh:

    .. math:: A(p) \approx \frac{1}{K}\sum_{k=1}^{K} [\text{ray } p + t\,d_k \text{ hits the mesh}],

    a Monte Carlo estimate of the visibility integral of Zhukov, Iones and
    Kronin (1998), "An ambient light illumination model". Rays are cast with
    libigl's Embree binding (``igl.embree.ambient_occlusion``). 0 means
    fully open to the sky, 1 fully hidden; multiply a colour by ``1 - A`` to
    darken creases.

    The directions are random: libigl draws one stratified set of
    ``samples`` directions per call with C's unseeded ``rand()`` and uses it
    for every point (flipped into each point's hemisphere). So a fresh
    process repeats the same values, two calls in one process differ, and
    other C libraries give other values. The error of one value is at most
    ``0.5 / sqrt(samples)`` (one standard deviation); the errors of
    different points are correlated (they share the directions), so a mean
    over many points is much noisier than independent rays would make it. Embree skips hits closer than a fixed distance, so
    the mesh is moved and scaled to a unit bounding-box diagonal before the
    rays are cast (occlusion does not depend on the scale); without that a
    mesh measured in thousands of units occludes itself (and before that
    ``V`` is divided by a power of two near its size, so that coordinates
    from 1e-150 to 1e150 give the same occlusion). The rays also
    start a little (``OFFSET`` = 1e-5 of the diagonal) above each point along
    its normal: from a point exactly on the surface, Embree's single-precision
    arithmetic lets a few grazing rays hit the faces around it.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    samples : int, 1 <= samples <= 2**20
        Rays per sample point. The rays are cast in chunks (about 1e5 rays
        each): the kernel's interrupt stops the call within a chunk, and a
        call that runs longer than 1.5 s shows its progress.
    points : (k, 3) array_like of float, optional
        Where to measure; default: the vertices ``V``.
    normals : (k, 3) array_like of float, optional
        The side to look at from each point (need not be unit length);
        default: the angle-weighted vertex normals (only with ``points=None``;
        a vertex in no face has none, and gets NaN).

    Returns
    -------
    A : (k,) float64
        Occlusion in [0, 1], a multiple of ``1 / samples``.
    """
    V, e = _validate.normalize(V)  # divided by a power of two first, so the normals and the diagonal fit
    V, F = _validate.surface(V, F)
    samples = _validate.integer(samples, "samples", 1, MAX_SAMPLES,
                                f" (the error 0.5 / sqrt(samples) is already {0.5 / MAX_SAMPLES**0.5:.1g} there)")
    loose = None
    if points is None:
        points = V  # already in V's new unit
        if normals is None:
            _validate.vertex_normals_defined(V, F, "ambient_occlusion with default normals")
            normals = vertex_normals(V, F)
            # a vertex in no face has no normal (NaN): its occlusion is NaN, the others are measured
            loose = _validate.unreferenced(F, len(V))
            if loose.all():
                raise ValueError("F uses no vertex")  # unreachable: faces have corners
            normals = np.where(loose[:, None], 1.0, normals)
    elif normals is None:
        raise ValueError("normals is required when points is given (one normal per point)")
    else:
        points = np.ldexp(_validate.vertices(points, "points"), -e)  # in V's new unit
    P, N = _validate.point_normals(points, normals)
    center = 0.5 * (V.min(axis=0) + V.max(axis=0))
    scale = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    if scale == 0:
        raise ValueError("V: all vertices coincide; there is nothing to occlude")
    origins = (P - center) / scale + OFFSET * N
    A = _cast(((V - center) / scale), F, origins, N, samples)
    if loose is not None:
        A[loose] = np.nan
    return A


def _cast(V, F, origins, N, samples):
    """Occlusion by rays cast in chunks of about RAYS_PER_CHUNK: libigl's call, a part at a time.

    Points are split into groups and a point's samples into parts of at most
    RAYS_PER_CHUNK; the occlusion of a point is its hits over all parts
    divided by ``samples`` (a multiple of ``1 / samples``, as in one call).
    Between chunks the kernel's interrupt is heard and progress is shown;
    libigl's peak memory, measured at about 36 bytes per sample of one call
    (``bench/bench_long_work.py``), is checked before the first chunk.
    """
    part = min(samples, RAYS_PER_CHUNK)
    _validate.allocation(BYTES_PER_SAMPLE * part + 64 * len(origins), "samples",
                         f"casting {part} rays per point")
    per_chunk = max(1, RAYS_PER_CHUNK // part)   # points per chunk
    hits = np.zeros(len(origins))
    total = len(origins) * samples
    done = 0
    device = _embree_device()      # held for the whole loop: one set of worker threads
    with _progress.Progress("ambient_occlusion", total, "rays") as bar:
        for a in range(0, len(origins), per_chunk):
            b = min(a + per_chunk, len(origins))
            left = samples
            while left:
                s = min(part, left)
                A = np.asarray(igl.embree.ambient_occlusion(V, F, origins[a:b], N[a:b], s), dtype=np.float64)
                hits[a:b] += np.rint(A * s)
                left -= s
                done += (b - a) * s
                bar.update(done)
    del device
    return hits / samples


def _embree_device():
    """An Embree intersector on one triangle, whose life keeps libigl's Embree device alive.

    libigl releases its Embree device (and Embree its worker threads) when the
    last intersector goes, so each chunk's call would start and join a thread
    per core again. Holding one intersector keeps the device, and its workers
    are started here with SIGINT blocked: they inherit the mask, and the
    kernel's interrupt always reaches Python's main thread between chunks.
    """
    keep = igl.embree.EmbreeIntersector()
    triangle = np.eye(3, dtype=np.float32), np.array([[0, 1, 2]], dtype=np.int32)
    if not hasattr(signal, "pthread_sigmask"):   # Windows: no signal masks
        keep.init(*triangle)
        return keep
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        keep.init(*triangle)
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
    return keep
