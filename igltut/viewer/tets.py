"""Cut-away views of tetrahedral meshes: the tets on one side of a plane, as a triangle surface.

``plot(V, T)`` with (t, 4) tetrahedra draws all four faces of every tet, so
only the outside shows. :func:`cut_away` keeps the tets whose barycentre is
below a plane and returns the surface that bounds them: the mesh's boundary
on that side plus the faces of the tets cut open, so the inside shows as a
staircase of whole tets (no tet is sliced). :func:`cut_away_frames` makes one
such surface per plane position in a form that :meth:`Viewer.add_animation`
can switch in the browser (frames may only change vertex positions, so
every frame is drawn with the same triangles: each triangle has its own
three corners, and the triangles absent from a frame are collapsed onto one
point, where they draw nothing).
"""

import numpy as np
from numpy.typing import ArrayLike

from .. import _validate

# the four faces of a tet (a, b, c, d), each seen from outside when det[b - a, c - a, d - a] > 0
_TET_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


def _plane(normal, offset):
    n = _validate.vertices(np.reshape(np.asarray(normal, dtype=float), (1, 3)), "normal")[0]
    length = np.linalg.norm(n)
    if length == 0:
        raise ValueError("normal must not be zero")
    return n / length, float(_validate.finite_values(offset, "offset")[0])


def _oriented(V, T) -> tuple[np.ndarray, np.ndarray]:
    V, T = _validate.tet_mesh(V, T, names=("V", "T"))
    if len(V) > 2_000_000:
        raise ValueError(f"V has {len(V)} vertices; cut-away views take at most 2 million")
    a, b, c, d = (V[T[:, i]] for i in range(4))
    negative = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) < 0
    T = T.copy()
    T[negative] = T[negative][:, [0, 2, 1, 3]]
    return V, T


def _key(faces, n):
    """One int64 per row of (m, 3) indices below n (n**3 < 2**63: n up to 2 million)."""
    return (faces[:, 0] * n + faces[:, 1]) * n + faces[:, 2]


def _surface_of(T, keep, n):
    """Outward triangles of the kept tets that no other kept tet shares."""
    faces = T[keep][:, _TET_FACES].reshape(-1, 3)
    _, first, counts = np.unique(_key(np.sort(faces, axis=1), n), return_index=True, return_counts=True)
    return faces[np.sort(first[counts == 1])]


def cut_away(V: ArrayLike, T: ArrayLike, normal: ArrayLike = (1.0, 0.0, 0.0),
             offset: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The surface of the tets whose barycentre ``x`` has ``normal . x <= offset``.

    Parameters
    ----------
    V : (n, 3) array_like of float
    T : (t, 4) array_like of int
        Tetrahedra (either orientation).
    normal : (3,) array_like of float
        The cutting plane's normal (any nonzero length); the tets on its
        negative side are kept.
    offset : float
        The plane is ``normal . x = offset`` (with ``normal`` made unit length).

    Returns
    -------
    V : (n, 3) float64
        The input vertices (all of them, so the camera frames the whole mesh).
    F : (m, 3) int64
        The kept tets' outer triangles, oriented outwards; (0, 3) if none is kept.
    """
    V, T = _oriented(V, T)
    n, d = _plane(normal, offset)
    keep = V[T].mean(axis=1) @ n <= d
    return V, np.ascontiguousarray(_surface_of(T, keep, len(V)), dtype=np.int64)


def cut_away_frames(V: ArrayLike, T: ArrayLike, normal: ArrayLike = (1.0, 0.0, 0.0), offsets: ArrayLike | None = None,
                    steps: int = 8) -> tuple[list[np.ndarray], np.ndarray, np.ndarray]:
    """One :func:`cut_away` per plane position, as frames of one triangle soup for ``add_animation``.

    Parameters
    ----------
    V, T, normal : as for :func:`cut_away`
    offsets : (k,) array_like of float, optional
        The plane positions; default ``steps`` positions from the middle of
        the mesh to beyond its far end (the last frame shows every tet).
    steps : int, 2 <= steps <= 64

    Returns
    -------
    frames : list of k (3 m, 3) float32 arrays
        Corner positions per frame; a triangle absent from a frame has its
        three corners on one point.
    F : (m, 3) int64
        ``[[0, 1, 2], [3, 4, 5], ...]``: every triangle that some frame shows.
    offsets : (k,) float64

    Examples
    --------
    >>> frames, F, offsets = cut_away_frames(TV, TT, normal=(0, 0, 1))   # doctest: +SKIP
    >>> view = igltut.plot(frames[0], F, shading={"flat": True})         # doctest: +SKIP
    >>> view.add_animation(vertices=frames)                              # doctest: +SKIP
    """
    V, T = _oriented(V, T)
    n, _ = _plane(normal, 0.0)
    height = V[T].mean(axis=1) @ n
    if offsets is None:
        steps = _validate.integer(steps, "steps", 2, 64)
        lo, hi = float(height.min()), float(height.max())
        offsets = np.linspace((lo + hi) / 2 - 0.25 * (hi - lo), hi, steps)
    offsets = _validate.finite_values(np.atleast_1d(np.asarray(offsets, dtype=float)), "offsets")
    if offsets.ndim != 1 or not 1 <= len(offsets) <= 64:
        raise ValueError(f"offsets must be 1 to 64 plane positions, got shape {offsets.shape}")
    shown = [_surface_of(T, height <= d, len(V)) for d in offsets]
    every = np.concatenate(shown)
    _, first, inverse = np.unique(_key(every, len(V)), return_index=True, return_inverse=True)
    every = every[first]  # each oriented triangle once
    parts = np.split(inverse.reshape(-1), np.cumsum([len(s) for s in shown])[:-1])
    corners = V[every].astype(np.float32)  # (m, 3, 3)
    frames = []
    for part in parts:
        frame = np.repeat(corners[:, :1], 3, axis=1)  # all collapsed onto their first corner
        frame[part] = corners[part]
        frames.append(frame.reshape(-1, 3))
    F = np.arange(3 * len(every), dtype=np.int64).reshape(-1, 3)
    return frames, F, offsets
