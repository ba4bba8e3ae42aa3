"""The one place where igltut checks its inputs before any libigl or viewer call.

libigl's C++ reads out of bounds (and may crash the kernel) on bad indices, so
every public function passes its arguments through these helpers first. Each
helper returns a clean value (quietly converting lists, int32, float32) or
raises an exception whose message names the argument and what was expected:

- ``TypeError``: the wrong kind of thing (strings for numbers, 1.5 as an index,
  a float where an integer count is needed, None).
- ``ValueError``: the right kind but a bad value (shape, range, NaN, empty).

The helpers are plain functions; callers pass the argument's name so that the
message says which argument was wrong.

The operators also run libigl at a safe size: :func:`scale_normalized` (below,
with :func:`normalize` and :func:`rescale`) divides the coordinates by a power
of two before libigl sees them and multiplies the result back, so that
coordinates from 1e-150 to 1e150 give the same (scaled) answers. Results that
libigl can still spoil (needle triangles, folded faces) are checked for NaN
and inf by :func:`finite_result` instead of being returned silently.

The helpers are grouped by topic, each group under a ``# --`` comment line:

1. arrays and dtypes (:func:`vertices`, :func:`matrix`, :func:`finite_matrix`, ...);
2. indices and faces (:func:`indices`, :func:`faces`, :func:`triangles`, ...);
3. triangle shapes (:func:`surface`, :func:`positive_areas`, :func:`cotangents_defined`, ...);
4. mesh structure: manifold, orientation, boundary, disks, closed surfaces, tets
   (:func:`manifold_edges`, :func:`disk`, :func:`closed_surface`, :func:`tet_mesh`, ...);
5. numbers and choices (:func:`boolean`, :func:`integer`, :func:`choice`, ...);
6. operator arguments: pins, skinning, handles, brushes, grids (:func:`pins`, ...);
7. scaling (:func:`normalize`, :func:`rescale`, :func:`scale_normalized`);
8. solvers and results (:func:`finite_result`, :func:`quadratic_problem`, :func:`allocation`);
9. caches (:func:`checked_once` and the ``*_once`` checks built on it).
"""

import collections
import functools
import inspect
import math
import numbers
import os

import numpy as np
import scipy.sparse as sp
import xxhash

# -- arrays and dtypes: the conversion every check starts from, real numbers, vertex positions

def _as_array(x, name) -> np.ndarray:
    if x is None:
        raise TypeError(f"{name} is required, got None")
    try:
        a = np.asarray(x)
    except (ValueError, TypeError) as e:  # ragged nested lists
        raise ValueError(f"{name} must be a rectangular array: {e}") from None
    if a.dtype == object:
        raise ValueError(f"{name} must be a rectangular numeric array, got ragged or mixed data")
    return a


def _real_dtype(dtype) -> bool:
    """True for integer and floating dtypes: not bool, complex, strings or objects."""
    return dtype != np.bool_ and (np.issubdtype(dtype, np.floating) or np.issubdtype(dtype, np.integer))


def _real_numbers(a, name) -> None:
    """Raise TypeError unless the array (or sparse matrix) ``a`` holds real numbers (:func:`_real_dtype`)."""
    if not _real_dtype(a.dtype):
        raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")


def vertices(V, name="V", dims=(3,)) -> np.ndarray:
    """Check vertex positions: (n, d) real and finite, d in ``dims``; return float64 C-contiguous."""
    a = _as_array(V, name)
    if a.ndim != 2 or a.shape[1] not in dims:
        want = " or ".join(f"(n, {d})" for d in dims)
        raise ValueError(f"{name} must have shape {want}, got {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"{name} is empty: a mesh needs at least one vertex")
    _real_numbers(a, name)
    a = np.ascontiguousarray(a, dtype=np.float64)
    if not _all_finite(a):
        bad = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
        raise ValueError(f"{name} has non-finite coordinates (NaN or inf), first at row {bad}")
    return a


def vertices_float32(V, name="V", dims=(3,)) -> np.ndarray:
    """:func:`vertices`, returning float32 (n, d) C-contiguous for the viewer, in fewer passes.

    A float32 or float64 array is cast once; its finiteness is checked with one
    sum over the float32 copy (NaN and inf propagate; only a sum that overflows
    from huge finite values needs the element-wise test). Values beyond
    float32's range (|x| > 3.4e38) are rejected. Anything else, and every
    error, goes through :func:`vertices` for its precise message.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        if isinstance(V, np.ndarray) and V.ndim == 2 and V.shape[1] in dims and V.shape[0] \
                and V.dtype in (np.float64, np.float32):
            out = V.astype(np.float32)
            # the cast keeps NaN and inf and turns too large finite values into inf
            if np.isfinite(np.add.reduce(out.reshape(-1))) or np.isfinite(out).all():
                return out
        a = vertices(V, name, dims)
        out = a.astype(np.float32)
    if not np.isfinite(out).all():
        raise ValueError(f"{name} has coordinates too large for float32 (|x| > 3.4e38)")
    return out


def matrix(A, name) -> np.ndarray:
    """Check a real 1-D or 2-D array (may be empty, may hold NaN); return float64."""
    a = _as_array(A, name)
    if a.ndim not in (1, 2):
        raise ValueError(f"{name} must be 1-D or 2-D, got shape {a.shape}")
    if not (_real_dtype(a.dtype) or a.dtype == np.bool_):
        raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")
    return np.asarray(a, dtype=np.float64)


def finite_matrix(A, name, rows=None, cols=None, ndim=(2,)) -> np.ndarray:
    """Check a finite real array with ``ndim`` dimensions, ``rows`` rows and ``cols`` columns (None: any).

    Return float64 C-contiguous.
    """
    a = _as_array(A, name)
    _real_numbers(a, name)
    want = " or ".join(["(k,)" if d == 1 else f"(k, {cols if cols is not None else 'd'})" for d in ndim])
    if a.ndim not in ndim:
        raise ValueError(f"{name} must have shape {want}, got {a.shape}")
    if rows is not None and a.shape[0] != rows:
        raise ValueError(f"{name} must have {rows} rows, got shape {a.shape}")
    if cols is not None and a.ndim == 2 and a.shape[1] != cols:
        raise ValueError(f"{name} must have {cols} columns, got shape {a.shape}")
    a = np.ascontiguousarray(a, dtype=np.float64)
    if not np.isfinite(a).all():
        raise ValueError(f"{name} has non-finite values (NaN or inf)")
    return a


def finite_values(x, name) -> np.ndarray:
    """Check a non-empty scalar or 1-D list of finite real numbers; return 1-D float64."""
    a = _as_array(x, name)
    if a.ndim > 1:
        raise ValueError(f"{name} must be a number or a 1-D list of numbers, got shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"{name} is empty: give at least one value")
    _real_numbers(a, name)
    a = np.asarray(a, dtype=np.float64).reshape(-1)
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite numbers, got {a.tolist()}")
    return a


def vertex_field(S, n, name) -> np.ndarray:
    """Check one finite real value per vertex: (n,) (or (n, 1)); return 1-D float64."""
    a = _as_array(S, name)
    if a.ndim == 2 and a.shape[1] == 1:
        a = a[:, 0]
    if a.ndim != 1 or a.shape[0] != n:
        raise ValueError(f"{name} must hold one value per vertex, shape ({n},), got {a.shape}")
    _real_numbers(a, name)
    a = np.ascontiguousarray(a, dtype=np.float64)
    if not np.isfinite(a).all():
        raise ValueError(f"{name} has non-finite values (NaN or inf), first at index "
                         f"{int(np.flatnonzero(~np.isfinite(a))[0])}")
    return a


def point(x, name, dim=3) -> np.ndarray:
    """Check one finite point: ``dim`` real numbers (a list, a (dim,) or (1, dim) array); return (dim,) float64."""
    a = _as_array(x, name)
    if a.size != dim or a.ndim > 2 or (a.ndim == 2 and a.shape[0] != 1):
        raise ValueError(f"{name} must be {dim} numbers (shape ({dim},)), got shape {a.shape}")
    return vertices(a.reshape(1, dim), name, dims=(dim,))[0]


def query_points(P, name="points") -> np.ndarray:
    """Check query points: (k, 3) real and finite, k >= 1; return float64 C-contiguous."""
    return vertices(P, name)


def uv_coordinates(UV, n, name="uv") -> np.ndarray:
    """Check (n, 2) finite uv coordinates, one row per vertex; return float64 C-contiguous."""
    a = vertices(UV, name, dims=(2,))
    if len(a) != n:
        raise ValueError(f"{name} must have one row per vertex ({n}), got {len(a)}")
    return a


def image(img, name="texture_data", max_side=4096) -> np.ndarray:
    """Check an image: (h, w), (h, w, 3) or (h, w, 4), floats in [0, 1] or integers in 0..255.

    Returns (h, w, 4) uint8 RGBA (grey images repeated, alpha 255 when absent),
    row 0 first as given. Floats are clipped to [0, 1]; NaN, inf, complex
    numbers and sides beyond ``max_side`` pixels are errors.
    """
    a = _as_array(img, name)
    if np.iscomplexobj(a):
        raise TypeError(f"{name} holds complex numbers; an image is real")
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or a.shape[2] not in (1, 3, 4):
        raise ValueError(f"{name} must have shape (h, w), (h, w, 3) or (h, w, 4), got {np.shape(img)}")
    h, w = a.shape[:2]
    if h == 0 or w == 0 or h > max_side or w > max_side:
        raise ValueError(f"{name} must be 1..{max_side} pixels on each side, got {h} x {w}")
    if not _real_dtype(a.dtype):
        raise TypeError(f"{name} must hold numbers, got dtype {a.dtype}")
    if np.issubdtype(a.dtype, np.floating):
        if not np.isfinite(a).all():
            raise ValueError(f"{name} has non-finite values (NaN or inf)")
        a = np.rint(np.clip(a, 0.0, 1.0) * 255).astype(np.uint8)
    else:
        if a.min() < 0 or a.max() > 255:
            raise ValueError(f"{name}: integer images must lie in 0..255")
        a = a.astype(np.uint8)
    if a.shape[2] == 1:
        a = np.repeat(a, 3, axis=2)
    if a.shape[2] == 3:
        a = np.concatenate([a, np.full((h, w, 1), 255, np.uint8)], axis=2)
    return np.ascontiguousarray(a)


# -- indices and faces: indices into range(n), faces of a given width, faces given without vertices

def indices(I, n, name, shape_hint=None, allow_empty=False) -> np.ndarray:
    """Check integer indices into ``range(n)``; return int64 C-contiguous (any shape).

    The range is checked on the original values, before the conversion to
    int64, so that huge unsigned or float values cannot wrap around.
    """
    a = _as_array(I, name)
    if a.size == 0:
        if not allow_empty:
            raise ValueError(f"{name} is empty")
        return np.zeros(a.shape, dtype=np.int64)
    if np.issubdtype(a.dtype, np.floating):
        if not np.isfinite(a).all() or not np.all(a == np.round(a)):
            raise TypeError(f"{name} must hold integer indices, got non-integer values")
    elif not np.issubdtype(a.dtype, np.integer) or a.dtype == np.bool_:
        raise TypeError(f"{name} must hold integer indices, got dtype {a.dtype}")
    lo, hi = a.min(), a.max()
    if lo < 0 or hi >= n:
        bad = int(lo) if lo < 0 else int(hi)
        raise ValueError(f"{name} has index {bad} outside 0..{n - 1} (there are {n} vertices)")
    return np.ascontiguousarray(a, dtype=np.int64)


def vertex_ids(I, n, name) -> np.ndarray:
    """Check a non-empty scalar or 1-D list of vertex indices into ``range(n)``; return 1-D int64."""
    a = _as_array(I, name)
    if a.ndim > 1:
        raise ValueError(f"{name} must be a vertex index or a 1-D list of them, got shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"{name} is empty: give at least one vertex index")
    return indices(a.reshape(-1), n, name)


def distinct_vertex_ids(I, n, name) -> np.ndarray:
    """:func:`vertex_ids`, and no index twice (a fixed vertex gets one value); return 1-D int64."""
    a = vertex_ids(I, n, name)
    values, counts = np.unique(a, return_counts=True)
    if (counts > 1).any():
        raise ValueError(f"{name} lists vertex {int(values[np.argmax(counts)])} more than once")
    return a


def faces(F, n_vertices, name="F", columns=3) -> np.ndarray:
    """Check an (m, columns) index array into ``range(n_vertices)``; return int64 C-contiguous."""
    a = _as_array(F, name)
    if a.ndim != 2 or a.shape[1] != columns:
        raise ValueError(f"{name} must have shape (m, {columns}), got {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"{name} is empty: a mesh needs at least one face")
    return indices(a, n_vertices, name)


_FACE_CHUNK = 1 << 16  # elements per block: the cast and the check of a block share the cache


def faces_uint32(F, n_vertices, name="F", columns=3) -> np.ndarray:
    """:func:`faces`, returning uint32 (m, columns) C-contiguous for the viewer, in one pass.

    For an integer array, viewing it as unsigned makes every negative index
    huge, so one maximum checks both ends of the range; it is taken block by
    block together with the cast, while the block is in cache. Anything else,
    and every error, goes through :func:`faces` for its precise message.
    """
    if isinstance(F, np.ndarray) and F.ndim == 2 and F.shape[1] == columns and F.shape[0] \
            and F.dtype.kind in "iu" and 0 < n_vertices <= 2 ** 32:
        a = np.ascontiguousarray(F).reshape(-1)
        u = a.view(np.dtype(f"u{a.dtype.itemsize}"))
        out = np.empty(a.shape, dtype=np.uint32)
        top = 0
        for s in range(0, a.size, _FACE_CHUNK):  # cast a block, then its maximum while it is in cache
            out[s:s + _FACE_CHUNK] = a[s:s + _FACE_CHUNK]  # (unsafe cast: wrapped values are caught below)
            top = max(top, int(u[s:s + _FACE_CHUNK].max()))
        if top < n_vertices:
            return out.reshape(F.shape)
    return faces(F, n_vertices, name, columns).astype(np.uint32)


def mesh(V, F) -> tuple[np.ndarray, np.ndarray]:
    """Check a triangle mesh; return ``(V, F)`` as float64 (n, 3) and int64 (m, 3)."""
    V = vertices(V, "V")
    return V, faces(F, V.shape[0], "F")


_CORNER_WORDS = {3: "three", 4: "four"}


def distinct_corners(cells, name, counted, each) -> None:
    """Check that every row of the (m, k) int64 index array ``cells`` (triangles, quads,
    tetrahedra) names k different vertices; the message counts ``counted`` ("face(s)") and
    says what ``each`` one ("triangle") needs."""
    k = cells.shape[1]
    repeated = np.zeros(len(cells), dtype=bool)
    for a in range(k):  # column pairs: cheaper than a row sort on the hot path of every surface
        for b in range(a + 1, k):
            repeated |= cells[:, a] == cells[:, b]
    if repeated.any():
        i = int(np.flatnonzero(repeated)[0])
        raise ValueError(f"{name} has {int(repeated.sum())} {counted} that repeat a vertex, first "
                         f"{name}[{i}] = {cells[i].tolist()}: each {each} needs "
                         f"{_CORNER_WORDS.get(k, k)} different vertices")


def polygon_faces(F, n_vertices, name="F") -> np.ndarray | list[np.ndarray]:
    """Check polygon faces into ``range(n_vertices)``, as :func:`igltut.read_mesh` returns them.

    ``F`` is an (m, k) integer array with k >= 3 (triangles, quads, ...) or a
    non-empty list of 1-D index sequences of length >= 3 (mixed polygons).
    Returns an (m, k) int64 array or a list of 1-D int64 arrays.
    """
    if isinstance(F, (list, tuple)) and F and any(np.ndim(f) != 1 or len(f) != len(F[0]) for f in F):
        out = []
        for i, f in enumerate(F):
            a = _as_array(f, f"{name}[{i}]")
            if a.ndim != 1 or a.size < 3:
                raise ValueError(f"{name}[{i}] must be a 1-D list of at least 3 vertex indices, got shape {a.shape}")
            out.append(indices(a, n_vertices, f"{name}[{i}]"))
        return out
    a = _as_array(F, name)
    if a.ndim != 2 or a.shape[1] < 3:
        raise ValueError(f"{name} must have shape (m, k) with k >= 3 corners per face, got {a.shape}")
    return faces(a, n_vertices, name, columns=a.shape[1])


def triangles(F, name="F") -> tuple[np.ndarray, int]:
    """Check triangles given without vertices: (m, 3) integer indices >= 0, three distinct per face.

    Returns ``(F, n)``: int64 (m, 3) C-contiguous and the vertex count implied
    by the largest index. (The boundary operators need only ``F``.)
    """
    a = _as_array(F, name)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name} must have shape (m, 3), got {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"{name} is empty: a mesh needs at least one face")
    numeric = a.dtype.kind in "iuf" and bool(np.isfinite(a).all())
    if numeric and a.min() < 0:
        raise ValueError(f"{name} has index {a.min():g}: vertex indices start at 0")
    n = int(a.max()) + 1 if numeric else 1  # non-numbers fail in indices() with its message
    a = indices(a, n, name)
    repeated = (a[:, 0] == a[:, 1]) | (a[:, 1] == a[:, 2]) | (a[:, 2] == a[:, 0])
    if repeated.any():
        i = int(np.flatnonzero(repeated)[0])
        raise ValueError(f"{name}[{i}] = {a[i].tolist()} repeats a vertex: each triangle needs three different vertices")
    return a, n


def triangles_or_quads(F, name="F") -> np.ndarray:
    """Check faces alone (no vertices given): (m, 3) triangles or (m, 4) quads, indices >= 0.

    Returns int64 C-contiguous; the number of vertices is taken as ``F.max() + 1``.
    """
    a = _as_array(F, name)
    if a.ndim != 2 or a.shape[1] not in (3, 4):
        raise ValueError(f"{name} must have shape (m, 3) or (m, 4), got {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"{name} is empty: a mesh needs at least one face")
    return indices(a, np.iinfo(np.int64).max, name)


def compact_faces(F) -> tuple[np.ndarray, np.ndarray]:
    """Renumber the vertices of validated faces ``F`` 0..k-1 in increasing order of their index.

    Returns ``(G, used)``: ``G`` the faces with new indices (same shape) and
    ``used`` (k,) int64 the original index of each new one (``used[G] == F``).
    Lets operators that take only faces work in memory proportional to the
    faces, whatever their largest index (2**40 asks for nothing).
    """
    used, inverse = np.unique(F, return_inverse=True)
    return inverse.reshape(F.shape).astype(np.int64), used.astype(np.int64)


def unreferenced(F, n) -> np.ndarray:
    """(n,) bool: the vertices of ``range(n)`` that no face of validated ``F`` uses."""
    return np.bincount(F.reshape(-1), minlength=n) == 0


def every_vertex_in_a_face(F, n, purpose) -> None:
    """Refuse a vertex in no face, for operators that need every vertex in one (see ``UNREFERENCED``)."""
    loose = unreferenced(F, n)
    if loose.any():
        i = int(np.flatnonzero(loose)[0])
        raise ValueError(f"V has {int(loose.sum())} vertex(es) in no face of F, first vertex {i}: "
                         f"{purpose} needs every vertex in a face (remove unreferenced vertices)")


# -- triangle shapes: distinct corners, areas, needles, normals

_SCREEN = (0.3183098861837907, 0.2718281828459045, 0.1414213562373095)  # weights of surface()'s screen


def surface(V, F) -> tuple[np.ndarray, np.ndarray]:
    """Check a triangle mesh for the operators: :func:`mesh`, and every face has three distinct corners.

    Rejected: a face that repeats an index, such as ``[4, 4, 7]`` (libigl
    turns it into NaN everywhere and ``exact_geodesic`` crashes on it), and a
    face with two corners at the same position (``principal_curvature`` can
    segfault and ``exact_geodesic`` can hang on such a zero-length edge).
    Faces of zero area with three distinct corners (collinear) are allowed
    here; the operators that cannot handle them (cotangents, curvature
    fitting, geodesics) reject them with :func:`positive_areas` or
    :func:`cotangents_defined`.
    """
    V, F = mesh(V, F)
    # Screen first: one number per vertex, equal for equal positions (elementwise products and sums
    # are exact functions of the coordinates; the weights add up to less than 1, so no overflow),
    # gathered per corner; only faces with two equal numbers (which include every face that repeats
    # an index) get the exact tests, in the order and with the messages of checking every face.
    h = V[:, 0] * _SCREEN[0] + V[:, 1] * _SCREEN[1] + V[:, 2] * _SCREEN[2]
    H = np.take(h, F)
    maybe = np.flatnonzero((H[:, 0] == H[:, 1]) | (H[:, 1] == H[:, 2]) | (H[:, 2] == H[:, 0]))
    if len(maybe):
        distinct_corners(F, "F", "face(s)", "triangle")
    for a, b in ((0, 1), (1, 2), (2, 0)):
        same = (V[F[maybe, a]] == V[F[maybe, b]]).all(axis=1)
        if same.any():
            i = int(maybe[np.flatnonzero(same)[0]])
            j, k = int(F[i, a]), int(F[i, b])
            raise ValueError(
                f"F[{i}] = {F[i].tolist()} has two corners at the same position "
                f"(V[{j}] == V[{k}]): merge duplicate vertices or remove the face"
            )
    return V, F


def _face_cross(V, F) -> np.ndarray:
    """(m, 3) cross products (v1 - v0) x (v2 - v0): twice the area times the unit normal."""
    return np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])


def relative_heights(V, F) -> np.ndarray:
    """(m,) twice each face's area over its longest edge squared: its height over that edge, per unit of it.

    0 for collinear corners, ``sqrt(3) / 2`` for an equilateral triangle; a
    needle or a cap (one angle near 180 degrees) has a tiny value. It does not
    change when the mesh is scaled, so it measures shape, not size.
    """
    X = np.ascontiguousarray(V.T)  # coordinate rows: np.take on them is ~8x faster than V[F]
    return np.concatenate([_relative_heights(X, F[s:s + _HEIGHT_BLOCK]) for s in range(0, len(F), _HEIGHT_BLOCK)])


_HEIGHT_BLOCK = 1 << 14  # faces per block of relative_heights: its temporaries stay in the cache


def _relative_heights(X, F) -> np.ndarray:
    """:func:`relative_heights` of the faces ``F`` of the (3, n) coordinate rows ``X``."""
    A, B, C = (np.take(X, np.ascontiguousarray(F[:, k]), axis=1) for k in range(3))  # (3, m) each
    edges = [B - A, C - B, A - C]
    e, u = edges[0], C - A
    cross = (e[1] * u[2] - e[2] * u[1], e[2] * u[0] - e[0] * u[2], e[0] * u[1] - e[1] * u[0])
    twice_area = np.sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2])
    squared = [d[0] * d[0] + d[1] * d[1] + d[2] * d[2] for d in edges]
    return twice_area / np.maximum(np.maximum(squared[0], squared[1]), squared[2])


def positive_areas(V, F, purpose, q=None) -> None:
    """Check that no face of a validated mesh has (numerically) zero area; ``purpose`` names the caller.

    A face counts as flat when its :func:`relative_heights` (``q``, computed
    if not given) is at most 1e-12 (collinear corners, up to rounding).
    """
    q = relative_heights(V, F) if q is None else q
    flat = q <= 1e-12
    if flat.any():
        i = int(np.flatnonzero(flat)[0])
        raise ValueError(
            f"F has {int(flat.sum())} face(s) of zero area (collinear corners), first F[{i}] = "
            f"{F[i].tolist()}: {purpose} needs every triangle to have a positive area"
        )


# Thinnest triangle (relative height, see relative_heights) whose cotangents libigl still gets right.
MIN_RELATIVE_HEIGHT = 1e-6


def cotangents_defined(V, F, purpose) -> None:
    """Check that no face is too thin for libigl's cotangent weights (``cotmatrix``).

    libigl 2.6.3 computes the cotangents from the edge lengths (Heron's
    formula for the area), not from the coordinates. For a needle or a cap
    whose height is ``q`` times its longest edge (:func:`relative_heights`)
    that loses accuracy like ``eps / q**2`` (eps = 2.2e-16). Measured by
    ``bench/needle_cotangents.py`` on 3000 random needles and caps in
    rotated, non-planar fans: the largest error of ``cotmatrix``, relative
    to its largest entry, is about ``0.2 eps / q**2`` -- 2.4e-5 for q in
    [1e-6, 1e-5), 2.6e-3 in [1e-7, 1e-6), 19 % in [1e-8, 1e-7) -- and below
    ``q = 1e-8`` the entries are NaN or inf in 17 to 50 % of the cases and
    wrong by about 100 % in the others (a 1 x 1e-9 cap gives NaN). Faces
    with ``q < 1e-6`` (:data:`MIN_RELATIVE_HEIGHT`) are therefore refused:
    from there up the cotangents keep at least 4 correct digits (5 from
    1e-5). The mean curvature normal ``-M^-1 L V`` loses about as much. No
    shipped mesh comes near: their thinnest face has q = 0.011
    (cheburashka.off). Operators that do not use libigl's cotangents (angle
    defect, areas, normals, gradient, curvature fitting, geodesics) stay
    finite on such needles and do not need this check.
    """
    q = relative_heights(V, F)
    positive_areas(V, F, purpose, q)
    thin = q < MIN_RELATIVE_HEIGHT
    if thin.any():
        i = int(np.flatnonzero(thin)[0])
        raise ValueError(
            f"F has {int(thin.sum())} triangle(s) too thin for cotangent weights, first F[{i}] = "
            f"{F[i].tolist()}, whose height is {q[i]:.2g} times its longest edge: {purpose} needs at "
            f"least {MIN_RELATIVE_HEIGHT:g} (libigl's cotangents lose about 1e-16 / height**2 of accuracy "
            f"and turn NaN below 1e-8); remove the needle, e.g. by collapsing its short edge or "
            f"flipping its long one"
        )


def vertex_normals_defined(V, F, purpose) -> None:
    """Check that at every vertex used by ``F`` the area-weighted face normals do not cancel out."""
    cross = _face_cross(V, F)
    corner = F.reshape(-1)  # corner 3 f + k of face f; each face's vectors repeated at its three corners
    total = np.stack([np.bincount(corner, np.repeat(cross[:, d], 3), minlength=len(V)) for d in range(3)], axis=1)
    size = np.bincount(corner, np.repeat(np.linalg.norm(cross, axis=1), 3), minlength=len(V))
    used = size > 0
    cancel = used & (np.linalg.norm(total, axis=1) <= 1e-12 * size)
    if cancel.any():
        i = int(np.flatnonzero(cancel)[0])
        raise ValueError(
            f"the normals of the faces around vertex {i} cancel out (faces oriented inconsistently, "
            f"or the surface folds onto itself there): {purpose} needs a normal at every vertex"
        )


def every_vertex_has_area(area, name="V") -> None:
    """Check that every vertex of a validated mesh has a positive (mass-matrix) area."""
    empty = area <= 0
    if empty.any():
        i = int(np.flatnonzero(empty)[0])
        raise ValueError(
            f"{name} has {int(empty.sum())} vertex(es) in no face (or only in faces of zero area), "
            f"first vertex {i}: remove unreferenced vertices first"
        )


def quads(V, Q) -> tuple[np.ndarray, np.ndarray]:
    """Check a quad mesh: V (n, 3) finite, Q (m, 4) indices, four distinct corners per quad.

    Returns ``(V, Q)`` as float64 (n, 3) and int64 (m, 4).
    """
    V = vertices(V, "V")
    Q = faces(Q, len(V), "Q", columns=4)
    distinct_corners(Q, "Q", "quad(s)", "quad")
    d1 = np.linalg.norm(V[Q[:, 2]] - V[Q[:, 0]], axis=1)
    d2 = np.linalg.norm(V[Q[:, 3]] - V[Q[:, 1]], axis=1)
    short = (d1 == 0) | (d2 == 0)
    if short.any():
        i = int(np.flatnonzero(short)[0])
        raise ValueError(f"Q[{i}] = {Q[i].tolist()} has a diagonal of length zero (two opposite "
                         f"corners at the same position): its planarity is undefined")
    return V, Q


# -- mesh structure: manifold, orientation, boundary, disks, pieces, closed surfaces, planar graphs, tets
# Triangle and TetGen hang, abort or return garbage on inputs that these checks reject
# (NaN coordinates hang both; crossing segments give Triangle a wrong triangulation; open,
# non-manifold or self-intersecting surfaces and duplicated faces make TetGen fail).

def manifold_edges(F, name="F") -> None:
    """Check that no undirected edge of the (m, 3) int64 faces ``F`` is shared by more than two faces."""
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    size = int(E.max()) + 1 if E.size else 1
    # one int64 key per edge: np.unique of a 1-D array is ~10x faster than with axis=0
    keys, counts = np.unique(E[:, 0] * size + E[:, 1], return_counts=True)
    if (counts > 2).any():
        i = int(np.argmax(counts))
        edge = [int(keys[i] // size), int(keys[i] % size)]
        raise ValueError(
            f"{name} is not edge-manifold: edge {edge} is shared by {int(counts[i])} "
            f"faces (at most 2 allowed; duplicated faces cause this too)"
        )


def _directed_edges(F) -> np.ndarray:
    return np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])


def oriented_manifold(F, name="F", closed=False) -> None:
    """Check that the (m, 3) int64 faces ``F`` are edge-manifold and consistently oriented:
    no directed edge appears twice (an edge shared by two faces is walked once each way).
    ``closed=True``: also every edge is shared by exactly two faces (no boundary)."""
    E = _directed_edges(F)
    size = int(F.max()) + 1
    keys, counts = np.unique(E[:, 0] * size + E[:, 1], return_counts=True)
    if (counts > 1).any():
        manifold_edges(F, name)  # an edge of three or more faces: say so first
        k = int(keys[np.argmax(counts)])
        raise ValueError(f"{name} is not consistently oriented: edge {[k // size, k % size]} is walked in "
                         f"the same direction by two faces (flip the faces of one side so that "
                         f"neighbours walk their shared edge in opposite directions)")
    if closed:
        reverse = E[:, 1] * size + E[:, 0]
        open_ = ~np.isin(reverse, keys)
        if open_.any():
            i = int(np.flatnonzero(open_)[0])
            raise ValueError(f"{name} is not closed: {int(open_.sum())} edge(s) belong to one face only, "
                             f"first {E[i].tolist()} (fill the holes first)")


def vertex_manifold(F, name="F") -> None:
    """Check that the faces around each vertex of the (m, 3) int64 faces ``F`` form one fan
    (libigl's ``is_vertex_manifold``; unreferenced vertices are ignored)."""
    import igl

    good = igl.is_vertex_manifold(F)
    used = np.unique(F)
    bad = used[~good[used]]
    if len(bad):
        raise ValueError(f"{name} is not vertex-manifold: the faces around vertex {int(bad[0])} "
                         f"({len(bad)} such vertices) form more than one fan (two sheets touch there)")


def _edge_tails_heads(F) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_directed_edges` as two (3m,) int64 arrays, tails and heads, without its fancy indexing."""
    return F.T.reshape(-1), np.roll(F, -1, axis=1).T.reshape(-1)


def _edge_counts(F, n) -> sp.csr_matrix:
    """(n, n) int64 CSR: ``a 2**32 + b`` at ``(i, j)``, where ``a`` and ``b`` count the faces of ``F``
    with the directed edge ``i -> j`` and ``j -> i``; stored exactly where ``a + b > 0``.

    One sparse sum (linear in the faces) answers the edge questions of :func:`disk`:
    ``a + b`` is the number of faces at the edge, and ``b == 0 < a`` marks a boundary edge.
    """
    tail, head = _edge_tails_heads(F)
    A = sp.csr_matrix((np.ones(len(tail), dtype=np.int64), (tail, head)), shape=(n, n))
    W = (A * (1 << 32) + A.T).tocsr()
    W.sum_duplicates()
    return W


def _boundary_loops(F, n, W=None) -> list[list[int]] | None:
    """The boundary loops of an edge-manifold (m, 3) int64 face array into ``range(n)``.

    A boundary edge is a directed edge whose opposite is in no face; following
    them from tail to head walks each loop, each loop starting at the first
    boundary edge (in the order face edges 01, then 12, then 20) not yet walked.
    Returns a list of lists of vertex ids, or ``None`` if some vertex has two
    outgoing boundary edges (the boundary pinches there). ``W``: :func:`_edge_counts`.
    """
    W = _edge_counts(F, n) if W is None else W
    rows = np.repeat(np.arange(n), np.diff(W.indptr))
    a, b = W.data >> 32, W.data & 0xFFFFFFFF
    tail, head, times = rows[b == 0], W.indices[b == 0], a[b == 0]
    if (np.bincount(tail, weights=times, minlength=n) > 1).any():
        return None
    after = np.full(n, -1, dtype=np.int64)
    after[tail] = head
    start, end = _edge_tails_heads(F)
    on = np.take(after, start) == end
    boundary = np.stack([start[on], end[on]], axis=1)  # in the order of the face edges
    nxt = dict(boundary.tolist())
    loops = []
    while nxt:
        v, loop = next(iter(nxt)), []
        while v in nxt:
            loop.append(v)
            v = nxt.pop(v)
        loops.append(loop)
    return loops


def boundary_edges(F, name="F", simple_loops=False, ids=None) -> np.ndarray:
    """Check edge-manifoldness of the (m, 3) int64 faces ``F``; return its boundary edges.

    Every edge may be in at most two faces (a non-manifold edge, or a
    duplicated face, is a ValueError). The boundary edges are those in exactly
    one face, returned as a (k, 2) int64 array oriented as in their face, in
    face order. With ``simple_loops`` every boundary vertex must also have
    exactly two boundary edges (two loops touching at a vertex, a "bowtie",
    make the loops ambiguous). Edges are compared as one int64 key each (a
    1-D sort, about 100 times faster than ``np.unique(..., axis=0)``).
    ``ids`` (optional, from :func:`compact_faces`): the original index of
    each vertex of ``F``, used in the messages.
    """
    ids = np.arange(int(F.max()) + 1) if ids is None else ids
    n = int(F.max()) + 1
    D = np.stack([F, np.roll(F, -1, axis=1)], axis=2).reshape(-1, 2)  # directed edges, face by face
    keys = np.minimum(D[:, 0], D[:, 1]) * n + np.maximum(D[:, 0], D[:, 1])
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    starts = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    counts = np.diff(np.r_[starts, len(keys)])
    if (counts > 2).any():
        i = int(np.argmax(counts))
        k = int(sorted_keys[starts[i]])
        raise ValueError(
            f"{name} is not edge-manifold: edge {[int(ids[k // n]), int(ids[k % n])]} is shared by {int(counts[i])} "
            f"faces (at most 2 allowed; duplicated faces cause this too)"
        )
    once = np.sort(order[starts[counts == 1]])  # rows of D, back in face order
    E = D[once]
    if simple_loops and len(E):
        degree = np.bincount(E.reshape(-1), minlength=n)
        bad = np.flatnonzero((degree != 0) & (degree != 2))
        if len(bad):
            v = int(bad[0])
            raise ValueError(
                f"{name} is not manifold at vertex {int(ids[v])}: it has {int(degree[v])} boundary edges "
                f"(a vertex on a boundary loop has 2; several loops or fans meet there)"
            )
    return E


def disk(V, F, purpose) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Check a mesh for a parametrization: :func:`surface`, and a topological disk.

    A disk here is edge-manifold, uses every vertex, is connected, has exactly
    one boundary loop without pinches, and Euler characteristic V - E + F = 1.
    ``purpose`` names the caller in the messages. Returns ``(V, F, boundary)``,
    the boundary as a 1-D int64 array of vertex ids in order (the mesh's
    faces are on its left, counter-clockwise seen from the side the faces
    point to).
    """
    V, F = surface(V, F)
    n = len(V)
    W = _edge_counts(F, n)
    if ((W.data >> 32) + (W.data & 0xFFFFFFFF) > 2).any():  # the faces at an edge; find the first such edge
        E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
        keys, counts = np.unique(E[:, 0] * n + E[:, 1], return_counts=True)
        i = int(np.argmax(counts))
        raise ValueError(
            f"F is not edge-manifold: edge {[int(keys[i] // n), int(keys[i] % n)]} is shared by "
            f"{int(counts[i])} faces (at most 2 allowed; duplicated faces cause this too)")
    used = np.bincount(F.ravel(), minlength=n) > 0
    if not used.all():
        i = int(np.flatnonzero(~used)[0])
        raise ValueError(f"V has {int((~used).sum())} vertex(es) in no face, first {i}: {purpose} "
                         f"gives every vertex a uv position, so each must be in a face "
                         f"(remove unreferenced vertices)")
    loops = _boundary_loops(F, n, W)
    if loops is None:
        raise ValueError(f"F's boundary touches itself at a vertex: {purpose} needs a disk, "
                         f"whose boundary is one simple loop")
    if len(loops) != 1:
        raise ValueError(f"F has {len(loops)} boundary loops: {purpose} needs a topological disk "
                         f"(exactly one boundary loop; cut a closed mesh open, fill extra holes)")
    chi = n - W.nnz // 2 + len(F)  # W stores each edge twice, once per direction
    if chi != 1:
        raise ValueError(f"F has Euler characteristic {chi}, not 1: {purpose} needs a topological "
                         f"disk (one connected piece, genus 0, one boundary loop)")
    return V, F, np.array(loops[0], dtype=np.int64)


def vertex_pieces(F, n_vertices) -> np.ndarray:
    """(n_vertices,) int: the connected piece of every vertex, joined by the edges of the faces
    ``F`` (a vertex in no face is a piece of its own), numbered from 0."""
    from scipy.sparse.csgraph import connected_components
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    A = sp.coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(n_vertices, n_vertices))
    return connected_components(A, directed=False)[1]


def anchored_components(F, n_vertices, fixed, purpose, name="the fixed vertices", pieces=None) -> None:
    """Check that every connected piece of the mesh (and every vertex in no face) has a vertex in ``fixed``.

    Without one, the linear systems of harmonic interpolation and ARAP are
    singular on that piece: its values (or its position) are not determined.
    ``pieces`` is :func:`vertex_pieces` of ``F`` when the caller has it.
    """
    label = vertex_pieces(F, n_vertices) if pieces is None else pieces
    anchored = np.zeros(int(label.max(initial=-1)) + 1, dtype=bool)
    anchored[label[fixed]] = True
    if not anchored.all():
        loose = np.flatnonzero(~anchored[label])
        raise ValueError(
            f"{purpose}: vertex {int(loose[0])} is in a piece of the mesh with no fixed vertex "
            f"({len(loose)} such vertices; a vertex in no face counts as its own piece): "
            f"give every connected piece at least one vertex in {name}")


def orientation_kept(uv, F, name) -> None:
    """Check that every triangle of validated ``F`` has a positive signed area in the (n, 2) map ``uv``.

    A flipped (negative) or degenerate (zero) triangle makes an injectivity
    barrier such as SLIM's energy infinite. A map with every triangle
    negative is mirrored: the message says so.
    """
    a, b = uv[F[:, 1]] - uv[F[:, 0]], uv[F[:, 2]] - uv[F[:, 0]]
    signed = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    bad = signed <= 0
    if bad.all():
        raise ValueError(f"{name} is mirrored: every triangle has a negative signed area; "
                         f"flip one axis first ({name}[:, 1] *= -1)")
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{name} turns {int(bad.sum())} of {len(F)} triangle(s) over or flat "
                         f"(signed area <= 0), first F[{i}] = {F[i].tolist()}: start from a map "
                         f"without flips, e.g. harmonic_parametrization")


def duplicate_points(P, name) -> None:
    """Check that no two rows of the (n, d) float array ``P`` are equal (the same position)."""
    order = np.lexsort(P.T[::-1])
    same = (np.diff(P[order], axis=0) == 0).all(axis=1)
    if same.any():
        k = int(np.flatnonzero(same)[0])
        i, j = sorted((int(order[k]), int(order[k + 1])))
        raise ValueError(f"{name}[{i}] and {name}[{j}] are the same point {P[i].tolist()}: "
                         f"merge duplicate points first")


def _orient2d(a, b, c) -> np.ndarray:
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])


def crossing_segments(P, E, name="segments"):
    """Check that segments ``E`` ((s, 2) int64 into the (n, 2) points ``P``) meet only at shared
    endpoints, and that no point lies inside a segment. O(s * (s + n)) in blocks."""
    a, b = P[E[:, 0]], P[E[:, 1]]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    scale = float(np.abs(P).max()) or 1.0
    tol = 1e-14 * scale * scale
    block = max(1, 2_000_000 // max(len(E), 1))
    for start in range(0, len(E), block):
        i = np.arange(start, min(start + block, len(E)))[:, None]
        j = np.arange(len(E))[None, :]
        boxes = (lo[i, 0] <= hi[j, 0]) & (lo[j, 0] <= hi[i, 0]) & (lo[i, 1] <= hi[j, 1]) & (lo[j, 1] <= hi[i, 1])
        boxes &= j > i
        ii, jj = np.nonzero(boxes)
        ii = ii + start
        shared = (E[ii][:, :, None] == E[jj][:, None, :]).any(axis=(1, 2))
        ii, jj = ii[~shared], jj[~shared]
        d1 = _orient2d(a[ii], b[ii], a[jj])
        d2 = _orient2d(a[ii], b[ii], b[jj])
        d3 = _orient2d(a[jj], b[jj], a[ii])
        d4 = _orient2d(a[jj], b[jj], b[ii])
        proper = (d1 * d2 < 0) & (d3 * d4 < 0)

        def within(p, s):  # p (rows) inside the box of segment rows s
            return ((lo[s] <= p) & (p <= hi[s])).all(axis=1)

        # an end on (or within rounding of) the other segment: a T-junction or an overlap
        touching = ((np.abs(d1) <= tol) & within(a[jj], ii)) | ((np.abs(d2) <= tol) & within(b[jj], ii)) \
            | ((np.abs(d3) <= tol) & within(a[ii], jj)) | ((np.abs(d4) <= tol) & within(b[ii], jj))
        bad = proper | touching
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            s, t = int(ii[k]), int(jj[k])
            raise ValueError(
                f"{name}[{s}] = {E[s].tolist()} and {name}[{t}] = {E[t].tolist()} cross or touch away from "
                f"a shared endpoint: Triangle needs segments that meet only at their endpoints "
                f"(split them at the crossing point first)")
    # a point that lies inside a segment without being one of its ends
    for start in range(0, len(E), block):
        s = np.arange(start, min(start + block, len(E)))
        q = np.arange(len(P))
        inside_box = ((lo[s, None, 0] <= P[None, :, 0]) & (P[None, :, 0] <= hi[s, None, 0])
                      & (lo[s, None, 1] <= P[None, :, 1]) & (P[None, :, 1] <= hi[s, None, 1]))
        ss, qq = np.nonzero(inside_box)
        ss = ss + start
        ends = (E[ss, 0] == q[qq]) | (E[ss, 1] == q[qq])
        ss, qq = ss[~ends], qq[~ends]
        on = np.abs(_orient2d(a[ss], b[ss], P[qq])) <= tol
        if on.any():
            k = int(np.flatnonzero(on)[0])
            raise ValueError(f"points[{int(qq[k])}] = {P[qq[k]].tolist()} lies on {name}[{int(ss[k])}] = "
                             f"{E[ss[k]].tolist()}: split the segment there first")


def planar_graph(points, segments, holes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Check a planar straight-line graph for :func:`~igltut.operators.triangulate`.

    Returns float64 (n, 2) points, int64 (s, 2) segments and float64 (h, 2) holes.
    """
    P = vertices(points, "points", dims=(2,))
    if len(P) < 3:
        raise ValueError(f"points must hold at least 3 points, got {len(P)}")
    duplicate_points(P, "points")
    E = faces(segments, len(P), "segments", columns=2)
    zero = E[:, 0] == E[:, 1]
    if zero.any():
        i = int(np.flatnonzero(zero)[0])
        raise ValueError(f"segments[{i}] = {E[i].tolist()} has zero length (both ends are one point)")
    key = np.sort(E, axis=1)
    if len(np.unique(key, axis=0)) < len(E):
        raise ValueError("segments lists the same segment twice")
    if np.linalg.matrix_rank(P - P.mean(axis=0)) < 2:
        raise ValueError("points are all on one line: there is nothing to triangulate")
    crossing_segments(P, E)
    H = np.zeros((0, 2)) if holes is None else vertices(holes, "holes", dims=(2,))
    return P, E, H


def self_intersections(V, F):
    """Pairs of faces of the float64 (n, 3) ``V``, int64 (m, 3) ``F`` that intersect (CGAL's exact
    test, detection only): ``(count, (i, j))``, the smallest pair, or ``(0, None)``. CGAL finds the
    pairs in parallel, so the first one found varies between runs: the smallest one does not."""
    import igl.copyleft.cgal

    pairs = igl.copyleft.cgal.remesh_self_intersections(V, F, detect_only=True)[2]
    if not len(pairs):
        return 0, None
    pairs = np.sort(pairs, axis=1)
    i, j = (int(x) for x in pairs[np.lexsort(pairs.T[::-1])[0]])
    return len(pairs), (i, j)


def closed_surface(V, F, purpose="tetrahedralize") -> tuple[np.ndarray, np.ndarray]:
    """Check a surface that TetGen can fill: a :func:`surface` whose faces have positive area, with
    no duplicate or unused vertices, every edge in exactly two faces (closed, edge-manifold, no
    duplicated faces) and no two faces intersecting (CGAL's exact test). Returns ``(V, F)``."""
    V, F = surface(V, F)
    positive_areas(V, F, purpose)
    used = np.zeros(len(V), bool)
    used[F.ravel()] = True
    if not used.all():
        i = int(np.flatnonzero(~used)[0])
        raise ValueError(f"V[{i}] is in no face ({int((~used).sum())} such vertices): {purpose} would "
                         f"put them in the volume; remove unreferenced vertices first")
    duplicate_points(V, "V")
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    keys, counts = np.unique(E[:, 0] * len(V) + E[:, 1], return_counts=True)
    if (counts != 2).any():
        k = int(np.flatnonzero(counts != 2)[0])
        edge = [int(keys[k] // len(V)), int(keys[k] % len(V))]
        what = "open: it has a boundary" if counts[k] == 1 else "not edge-manifold (or has a duplicated face)"
        raise ValueError(f"the surface (V, F) is {what}: edge {edge} is in {int(counts[k])} face(s), "
                         f"and {purpose} needs every edge in exactly two faces")
    count, pair = self_intersections(V, F)
    if count:
        i, j = pair
        raise ValueError(f"the surface (V, F) intersects itself ({count} pairs of faces, first "
                         f"F[{i}] and F[{j}]): {purpose} needs a surface without self-intersections")
    return V, F


def signed_volume(V, F) -> float:
    """The volume enclosed by a closed, oriented surface: sum of det[a, b, c] / 6 over faces (float)."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def solid(V, F, name="A") -> tuple[np.ndarray, np.ndarray]:
    """Check a solid's boundary for CGAL's booleans: a :func:`surface` that is closed,
    :func:`oriented_manifold`, outward (positive enclosed volume) and free of
    self-intersections (:func:`self_intersections`). Returns ``(V, F)`` float64 / int64."""
    V = vertices(V, f"V{name}")
    F = faces(F, len(V), f"F{name}")
    distinct_corners(F, f"F{name}", "face(s)", "triangle")
    oriented_manifold(F, f"F{name}", closed=True)
    for a, b in ((0, 1), (1, 2), (2, 0)):
        same = (V[F[:, a]] == V[F[:, b]]).all(axis=1)
        if same.any():
            i = int(np.flatnonzero(same)[0])
            raise ValueError(f"F{name}[{i}] = {F[i].tolist()} has two corners at the same position")
    if signed_volume(np.ldexp(V, -exponent(V)), F) <= 0:  # at size about 1: no underflow
        raise ValueError(f"mesh {name} is inside out (its enclosed volume is negative or zero): "
                         f"reverse its faces, F{name}[:, ::-1]")
    count, pair = self_intersections(V, F)
    if count:
        raise ValueError(f"mesh {name} intersects itself (faces {list(pair)} cross): "
                         f"a boolean needs the boundary of a solid")
    return V, F


def decimation_inputs(V, F, max_faces) -> tuple[np.ndarray, np.ndarray, int]:
    """Check decimate's inputs: a :func:`surface` that is :func:`oriented_manifold` and
    :func:`vertex_manifold` (libigl returns nothing for non-manifold input and never
    returns for inconsistently oriented input), and ``max_faces`` an int >= 1."""
    V, F = surface(V, F)

    def check():
        oriented_manifold(F)
        vertex_manifold(F)
    checked_once("oriented, vertex-manifold", (F,), check)  # sorts of the edges: once per F
    return V, F, integer(max_faces, "max_faces", 1)


def subdivision_inputs(V, F, levels) -> tuple[np.ndarray, np.ndarray, int]:
    """Check a subdivision's inputs: an edge-manifold :func:`surface` and a number of
    :func:`subdivision_levels`; return ``(V, F, levels)``."""
    V, F = surface(V, F)
    checked_once("edge-manifold", (F,), lambda: manifold_edges(F))  # a sort of the edges: once per F
    return V, F, subdivision_levels(levels, len(F))


def tet_mesh(TV, TT, names=("TV", "TT")) -> tuple[np.ndarray, np.ndarray]:
    """Check a tetrahedral mesh: (n, 3) vertices and (m, 4) int indices with four distinct corners.

    Returns ``(TV, TT)`` as float64 (n, 3) and int64 (m, 4); ``names``: the arguments' names.
    """
    TV = vertices(TV, names[0])
    TT = faces(TT, TV.shape[0], names[1], columns=4)
    distinct_corners(TT, names[1], "tetrahedra", "tetrahedron")
    return TV, TT


def simplices(V, elements, name="elements") -> tuple[np.ndarray, np.ndarray]:
    """Check a triangle mesh (m, 3) or a tetrahedral mesh (m, 4) over ``V`` for the Laplacian solvers.

    Every element has distinct corners and a size (area or volume) above
    1e-12 times the cube (square) of the longest edge: libigl's cotangent
    weights turn a flat element into NaN or inf. Every vertex is in some
    element (else its row of the Laplacian is zero and the solve singular).
    Returns ``(V, elements)`` as float64 (n, 3) and int64 (m, 3 or 4).
    """
    V = vertices(V, "V")
    E = _as_array(elements, name)
    if E.ndim != 2 or E.shape[1] not in (3, 4):
        raise ValueError(f"{name} must have shape (m, 3) (triangles) or (m, 4) (tetrahedra), got {E.shape}")
    E = faces(E, len(V), name, columns=E.shape[1])
    kind = "triangle" if E.shape[1] == 3 else "tetrahedron"
    distinct_corners(E, name, "element(s)", kind)
    P = V[E]
    edges = P[:, 1:] - P[:, :1]
    longest = np.max([np.linalg.norm(P[:, i] - P[:, j], axis=1)
                      for i in range(E.shape[1]) for j in range(i)], axis=0)
    if E.shape[1] == 3:
        size, power = np.linalg.norm(np.cross(edges[:, 0], edges[:, 1]), axis=1), 2
    else:
        size, power = np.abs(np.einsum("ij,ij->i", edges[:, 0], np.cross(edges[:, 1], edges[:, 2]))), 3
    flat = size <= 1e-12 * longest ** power
    if flat.any():
        i = int(np.flatnonzero(flat)[0])
        raise ValueError(f"{name}[{i}] = {E[i].tolist()} is flat (zero {'area' if power == 2 else 'volume'}): "
                         f"{int(flat.sum())} such element(s); remove them or fix their vertices")
    used = np.zeros(len(V), dtype=bool)
    used[E.reshape(-1)] = True
    if not used.all():
        raise ValueError(f"V has {int((~used).sum())} vertex(es) in no element of {name}, first "
                         f"{int(np.flatnonzero(~used)[0])}: remove unreferenced vertices first")
    return V, E


def positively_oriented(V, T) -> np.ndarray:
    """Tetrahedra (m, 4) with two corners swapped where their signed volume is negative; return int64."""
    e = V[T[:, 1:]] - V[T[:, :1]]
    inverted = np.einsum("ij,ij->i", e[:, 0], np.cross(e[:, 1], e[:, 2])) < 0
    if inverted.any():
        T = T.copy()
        T[inverted] = T[inverted][:, [0, 2, 1, 3]]
    return T


# -- numbers and choices: switches, counts, numbers in a range, strings, file names

def choice(value, name, allowed) -> str:
    """Check that ``value`` is one of the strings ``allowed``; return it."""
    if not isinstance(value, str) or value not in allowed:
        names = ", ".join(repr(a) for a in allowed)
        raise ValueError(f"{name} must be one of {names}, got {value!r}")
    return value


def _is_real(x) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))


def boolean(x, name) -> bool:
    """Check ``True`` or ``False`` (numpy's too; not 0, 1 or strings such as "no"); return bool."""
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    raise TypeError(f"{name} must be True or False, got {x!r}")




def integer(x, name, minimum, maximum=None, why="") -> int:
    """Check a whole number in ``minimum..maximum`` (Python or numpy int, not bool or float); return int.

    ``why`` (optional) is appended to the message when ``x > maximum``.
    """
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= {minimum}, got {x!r}")
    if x < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {x}")
    if maximum is not None and x > maximum:
        raise ValueError(f"{name} must be an integer <= {maximum}, got {x}{why}")
    return int(x)


def positive_float(x, name) -> float:
    """Check a finite real number ``> 0``; return float."""
    if not _is_real(x):
        raise TypeError(f"{name} must be a positive number, got {x!r}")
    x = float(x)
    if not math.isfinite(x) or x <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {x}")
    return x


def open_unit_interval(x, name) -> float:
    """Check a real number strictly between 0 and 1; return float."""
    if not _is_real(x):
        raise TypeError(f"{name} must be a number between 0 and 1, got {x!r}")
    x = float(x)
    if not (0.0 < x < 1.0):
        raise ValueError(f"{name} must be strictly between 0 and 1, got {x}")
    return x


def number_in(x, name, low, high, unit="") -> float:
    """Check a finite real number in ``low..high`` (``unit`` names what it counts); return float."""
    if not _is_real(x) or not math.isfinite(x) or not low <= x <= high:
        what = f"a number of {unit}" if unit else "a number"
        raise ValueError(f"{name} must be {what} in {low:g}..{high:g}, got {x!r}")
    return float(x)


def whole_number_in(x, name, low, high, unit="") -> int:
    """:func:`number_in` for a whole number (300.0 is fine, 300.5 is not); return int."""
    if not _is_real(x) or not math.isfinite(x) or not low <= x <= high or x != int(x):
        what = f"a number of {unit}" if unit else "a whole number"
        raise ValueError(f"{name} must be {what} in {low:g}..{high:g}, got {x!r}")
    return int(x)


def size(x, name, none_ok=False):
    """Check a finite real number > 0 (or None when ``none_ok``); return float or None."""
    if x is None and none_ok:
        return None
    if not _is_real(x) or not x > 0 or not math.isfinite(x):
        what = "a positive number or None" if none_ok else "a positive number"
        why = " (sizes must be finite)" if _is_real(x) and x > 0 else ""
        raise ValueError(f"{name} must be {what}, got {x!r}{why}")
    return float(x)


def value_range(value, name):
    """Check ``[vmin, vmax]`` (either end None, ends finite, vmin <= vmax); return a tuple."""
    if value is None:
        return (None, None)
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be [vmin, vmax], got {value!r}") from None
    ends = []
    for end in (lo, hi):
        if end is None:
            ends.append(None)
            continue
        if not _is_real(end):
            raise ValueError(f"{name} ends must be numbers or None, got {end!r}")
        if not math.isfinite(end):
            raise ValueError(f"{name} ends must be finite, got {end!r}")
        ends.append(float(end))
    if ends[0] is not None and ends[1] is not None and ends[0] > ends[1]:
        raise ValueError(f"{name} needs vmin <= vmax, got {value!r}")
    return tuple(ends)


def text(x, name) -> str | None:
    """Check a string or None; return it."""
    if x is not None and not isinstance(x, str):
        raise TypeError(f"{name} must be a string or None, got {type(x).__name__}")
    return x


def path(p, name="path") -> str:
    """Check a file name (str or os.PathLike); return it as ``str``."""
    if isinstance(p, bytes) or not isinstance(p, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or os.PathLike file name, got {type(p).__name__}")
    p = os.fspath(p)
    if not isinstance(p, str) or p == "":
        raise ValueError(f"{name} must be a non-empty file name, got {p!r}")
    return p


def subdivision_levels(levels, faces, name="levels") -> int:
    """Check a number of subdivision levels (int >= 0) whose ``faces * 4**levels`` triangles fit in 4 GiB.

    Each level splits every triangle into four; the result (int64 faces and
    about half as many float64 vertices, 36 bytes per face) must fit in
    4 GiB. Returns int.
    """
    most = 0
    while faces * 4 ** (most + 1) * 36 <= 2**32:
        most += 1
    return integer(levels, name, 0, most, f" (the {faces} faces times 4**{name} would not fit in 4 GiB)")


#: Triangle's quality refinement is proven to end for angle bounds up to about 20.7 degrees
#: and in practice ends up to about 33.8 (Shewchuk 1996); larger bounds can run forever.
MAX_MIN_ANGLE = 33.0


#: the most elements that max_area / max_volume may ask for (about 1 GB of output)
MAX_ELEMENTS = 10_000_000


def element_bound(x, name, extent, e, dim, unit):
    """Check ``max_area`` (``dim`` 2) / ``max_volume`` (3): None or a positive number asking for at most
    :data:`MAX_ELEMENTS` elements in the bounding box, whose sides divided by ``2**e`` are ``extent``.

    Returns the bound in those units (``x / 2**(dim e)``), or None."""
    x = size(x, name, none_ok=True)
    if x is None:
        return None
    with np.errstate(over="ignore", under="ignore"):
        scaled = float(np.ldexp(x, -dim * e))
    total = float(np.prod(extent))
    if scaled == 0 or total / scaled > MAX_ELEMENTS:
        raise ValueError(f"{name}={x:g} asks for about {total / scaled if scaled else math.inf:.2g} elements "
                         f"in the bounding box; at most {MAX_ELEMENTS:.0e} are allowed: choose a larger {name} "
                         f"(in {unit})")
    return min(scaled, 2.0 * total)


# -- operator arguments: pins, skinning weights and poses, handles, brushes, point samples, grids

def pins(pinned, pinned_uv, n) -> tuple[np.ndarray, np.ndarray]:
    """Check LSCM's pins: >= 2 distinct vertex ids and (k, 2) finite targets, not all at one point.

    Returns ``(pinned, pinned_uv)`` as 1-D int64 and (k, 2) float64.
    """
    b = vertex_ids(pinned, n, "pinned")
    if len(np.unique(b)) != len(b):
        raise ValueError(f"pinned repeats a vertex: {b.tolist()}")
    if len(b) < 2:
        raise ValueError(f"pinned must hold at least 2 vertices (one fixes only a translation; "
                         f"LSCM then collapses to a point), got {len(b)}")
    bc = vertices(pinned_uv, "pinned_uv", dims=(2,))
    if len(bc) != len(b):
        raise ValueError(f"pinned_uv must have one row per pinned vertex ({len(b)}), got {len(bc)}")
    if np.ptp(bc, axis=0).max() == 0:
        raise ValueError("pinned_uv puts every pinned vertex at the same point: the map would "
                         "collapse; give two different positions")
    return b, bc


def skinning_weights(W, n_vertices, n_bones=None, name="W", tolerance=1e-6) -> np.ndarray:
    """Check skinning weights: (n_vertices, n_bones) finite, every row summing to one.

    Weights that do not sum to one make even the identity pose move the mesh
    (LBS scales each vertex by its weight sum), so they are an error here.
    Return float64 C-contiguous.
    """
    W = finite_matrix(W, name, rows=n_vertices, cols=n_bones)
    if W.shape[1] == 0:
        raise ValueError(f"{name} has no columns: give one weight per vertex and bone")
    error = np.abs(W.sum(axis=1) - 1)
    if (error > tolerance).any():
        i = int(np.argmax(error))
        raise ValueError(
            f"{name}: the weights of each vertex must sum to 1 (within {tolerance}); row {i} sums to "
            f"{W[i].sum():.6g} ({int((error > tolerance).sum())} rows are off). Normalise them: "
            f"{name} / {name}.sum(axis=1, keepdims=True)")
    return W


def bone_transforms(T, n_bones, name="T") -> np.ndarray:
    """Check one pose: (n_bones, 3, 4) affine matrices [R | t] (x -> R x + t), finite; return float64."""
    a = _as_array(T, name)
    if a.ndim != 3 or a.shape[1:] != (3, 4):
        raise ValueError(f"{name} must have shape (#bones, 3, 4): one affine [R | t] per bone, got {a.shape}")
    if a.shape[0] != n_bones:
        raise ValueError(f"{name} has {a.shape[0]} transforms but there are {n_bones} bones")
    return finite_matrix(a, name, ndim=(3,))


def skinning_inputs(V, W, T) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Check the three inputs of a skinning: rest positions V (n, 3), weights W (n, B)
    and one pose T (B, 3, 4); return them as float64 arrays."""
    V = vertices(V, "V")
    W = skinning_weights(W, len(V))
    return V, W, bone_transforms(T, W.shape[1])


def handle_weights(values, n_handles, name="handle_values") -> np.ndarray:
    """Check the prescribed weights of the handle vertices: (p, k), values in [0, 1], rows summing to 1.

    Every column must be 1 at some handle vertex. Returns float64 C-contiguous.
    """
    W = finite_matrix(values, name, rows=n_handles)
    if W.shape[1] == 0:
        raise ValueError(f"{name} has no columns: give one column per weight function")
    if (W < 0).any() or (W > 1).any():
        raise ValueError(f"{name} must lie in [0, 1] (bounded weights), got values in {W.min():g}..{W.max():g}")
    error = np.abs(W.sum(axis=1) - 1)
    if (error > 1e-9).any():
        raise ValueError(f"{name}: each handle vertex's weights must sum to 1 (partition of unity); "
                         f"row {int(np.argmax(error))} sums to {W[int(np.argmax(error))].sum():.6g}")
    for j in range(W.shape[1]):
        if not (W[:, j] == 1).any():
            raise ValueError(f"{name}: column {j} is 1 at no handle vertex: every weight needs a handle of its own")
    return W


def rotations(R, name="T", tolerance=1e-6) -> None:
    """Check that every (3, 3) block of ``R`` (k, 3, 3) is a rotation: R^T R = I within ``tolerance``, det > 0."""
    error = np.abs(np.einsum("kji,kjl->kil", R, R) - np.eye(3)).max(axis=(1, 2))
    det = np.linalg.det(R)
    bad = (error > tolerance) | (det <= 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{name}[{i}] is not a rigid transform: its 3 x 3 part must be a rotation (orthonormal "
                         f"within {tolerance:g}, determinant +1), got |R^T R - I| = {error[i]:.2g}, det = {det[i]:.4g}")


def kelvinlet_force(force, brush) -> np.ndarray:
    """Check a Kelvinlet brush's load: (3,) for grab and twist, a number for scale, symmetric (3, 3) for pinch.

    Returns the force vector (grab) or the force matrix ``F`` of the brush (twist: the cross-product
    matrix of the axis; scale: ``s I``), float64.
    """
    if brush in ("grab", "twist"):
        f = finite_matrix(force, "force", rows=3, ndim=(1,))
        if brush == "grab":
            return f
        return np.array([[0.0, -f[2], f[1]], [f[2], 0.0, -f[0]], [-f[1], f[0], 0.0]])
    if brush == "scale":
        a = _as_array(force, "force")
        if a.ndim != 0 or not _is_real(a.item()) or not math.isfinite(a.item()):
            raise ValueError(f"force must be a finite number for the scale brush, got {force!r}")
        return float(a) * np.eye(3)
    F = finite_matrix(force, "force", rows=3, cols=3)
    if np.abs(F - F.T).max() > 1e-12 * np.abs(F).max():
        raise ValueError("force must be a symmetric (3, 3) matrix for the pinch brush (its skew part is a twist)")
    return 0.5 * (F + F.T)


def point_normals(P, N, name_points="points", name_normals="normals") -> tuple[np.ndarray, np.ndarray]:
    """Check sample points (k, 3) and their normals (k, 3), each normal of non-zero length.

    Returns ``(P, N)`` as float64 with ``N`` normalised to unit length.
    """
    P = vertices(P, name_points)
    N = vertices(N, name_normals)
    if N.shape != P.shape:
        raise ValueError(f"{name_normals} must have the shape of {name_points}, {P.shape}, got {N.shape}")
    length = np.linalg.norm(N, axis=1)
    if (length <= 1e-300).any():
        i = int(np.flatnonzero(length <= 1e-300)[0])
        raise ValueError(f"{name_normals}[{i}] is zero: every sample needs a direction")
    return P, N / length[:, None]


def grid_inputs(values, grid_points, shape) -> tuple[np.ndarray, np.ndarray, tuple[int, int, int]]:
    """Check a regular grid for marching cubes.

    ``shape`` = (nx, ny, nz), each an int >= 2; ``values`` (nx*ny*nz,) finite;
    ``grid_points`` (nx*ny*nz, 3) finite, in libigl's order: point
    ``x + nx*y + nx*ny*z`` is corner (x, y, z), so x varies fastest, and the
    x coordinate depends on x only (strictly increasing), likewise y and z.
    Returns ``(values, grid_points, (nx, ny, nz))``.
    """
    if isinstance(shape, (str, bytes)) or np.ndim(shape) != 1 or len(shape) != 3:
        raise ValueError(f"shape must be three grid sizes (nx, ny, nz), got {shape!r}")
    nx, ny, nz = (integer(s, f"shape[{i}]", 2, 2**20) for i, s in enumerate(shape))
    n = nx * ny * nz
    values = vertex_field(values, n, "values")
    G = vertices(grid_points, "grid_points")
    if len(G) != n:
        raise ValueError(f"grid_points must have nx*ny*nz = {n} rows, got {len(G)}")
    lattice = G.reshape(nz, ny, nx, 3)
    for axis, (label, size_) in enumerate((("x", nx), ("y", ny), ("z", nz))):
        along = 2 - axis  # x varies along the last array axis (fastest), z along the first
        c = lattice[..., axis]
        first = np.moveaxis(c, along, -1).reshape(-1, size_)
        if not (first == first[:1]).all():
            raise ValueError(f"grid_points are not in libigl's order: the {label} coordinate must depend on "
                             f"the {label} index only, with point x + nx*y + nx*ny*z at corner (x, y, z) "
                             f"(x fastest: np.meshgrid(x, y, z, indexing='ij') stacked and transposed to (z, y, x))")
        if not (np.diff(first[0]) > 0).all():
            raise ValueError(f"grid_points' {label} coordinates must increase strictly with the {label} index")
    return values, G, (nx, ny, nz)


# -- scaling: run libigl on coordinates of size about 1 (normalize, rescale, scale_normalized)
# libigl squares and multiplies lengths (areas from edge lengths take their fourth power),
# so coordinates beyond about 1e+-77 overflow to inf or underflow to 0, and some of its
# algorithms (exact geodesics below 1e-40) stop returning. The operators therefore compute
# on V / 2**e with max|V / 2**e| in [0.5, 1) and scale the result back.

def exponent(a) -> int:
    """The power of two near the size of an array: ``e`` with ``0.5 <= max |a| / 2**e < 1`` (0 if ``a`` is all 0 or empty)."""
    top = max(float(np.max(a)), -float(np.min(a))) if np.size(a) else 0.0  # max |a|, without |a|'s copy
    return math.frexp(top)[1] if top > 0 else 0


def normalize(V, name="V", dims=(3,)) -> tuple[np.ndarray, int]:
    """Check vertex positions with :func:`vertices` and divide them by a power of two near their size.

    Returns ``(U, e)``, ``U = V / 2**e`` (float64 (n, 3)) with
    ``0.5 <= max |U| < 1`` (``e = 0`` if every coordinate is 0). Dividing by a
    power of two only changes the exponents, never the digits, so ``U`` is
    exactly ``V`` in another unit of length (unless a coordinate is below
    1e-308 times the largest one, which then becomes 0). There is no
    translation: it would round every coordinate, and it is not needed,
    since after the scaling every coordinate and every difference of
    coordinates is at most 2.
    """
    V = vertices(V, name, dims)
    e = exponent(V)
    return (np.ldexp(V, -e) if e else V), e


def normalize_values(a, name) -> tuple[np.ndarray, int]:
    """:func:`finite_matrix`-checked values (any shape) divided by a power of two near their size: ``(a / 2**e, e)``.

    For an argument whose result is linear in it (the boundary values of
    :func:`~igltut.operators.harmonic`, the pins of
    :func:`~igltut.operators.lscm`): the operator runs on ``a / 2**e`` and
    multiplies its result by ``2**e``, exactly, whatever the values' unit.
    ``a`` must already be a float64 array (validated by the caller).
    """
    e = exponent(a)
    return (np.ldexp(a, -e) if e else a), e


def rescale(x, e, power, what, underflow=False, coordinates="V"):
    """Convert a result computed on ``V / 2**e`` back to the units of ``V``: multiply by ``2**(e * power)``.

    ``power`` is the result's dimension in units of length: 0 for angles,
    curvature integrals, unit vectors and the 3-D cotangent Laplacian (then
    ``x`` is returned unchanged), 1 for positions and distances, 2 for areas
    and time steps of a curvature flow, -1 for curvatures and gradients.
    ``x``: ndarray, scipy sparse matrix (its stored entries are scaled), a
    Python or numpy float, or a list of those. The multiplication is exact;
    NaN and inf stay as they are. A finite, nonzero value that the scaling
    would take beyond float64's range (above 1.8e308, or below 2.2e-308
    where digits are lost) raises a ValueError that names ``what``.
    ``underflow=True`` lets values fall below 2.2e-308 (to subnormals or 0)
    instead: for values that are zero up to rounding, such as the energy of
    a rest pose or the eigenvalue of a constant eigenvector, whose rounding
    noise would otherwise raise at the smallest or largest sizes.
    """
    k = e * power
    if k == 0:
        return x
    if isinstance(x, list):
        return [rescale(a, e, power, what, underflow, coordinates) for a in x]
    if sp.issparse(x):
        y = x.copy()
        y.data = _ldexp(y.data, k, what, e, underflow, coordinates)
        return y
    if isinstance(x, np.ndarray):
        return _ldexp(x, k, what, e, underflow, coordinates)
    return float(_ldexp(np.float64(x), k, what, e, underflow, coordinates))


def _ldexp(a, k, what, e, underflow=False, coordinates="V") -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    with np.errstate(over="ignore", under="ignore"):
        out = np.ldexp(a, k)
    finite = np.isfinite(a) & (a != 0)
    lost = finite & (np.abs(out) == np.inf)
    if not underflow:
        lost |= finite & (np.abs(out) < np.finfo(np.float64).tiny)
    if np.any(lost):
        worst = np.abs(a[lost]).max() if k > 0 else np.abs(a[lost]).min()
        reach = math.log10(worst) + k * math.log10(2)
        raise ValueError(
            f"{what} does not fit in float64 at this scale: {coordinates}'s coordinates reach about "
            f"1e{e * math.log10(2):.0f}, where {what} would reach 1e{reach:.0f}, outside 2.2e-308..1.8e308; "
            f"scale {coordinates} to a size nearer 1"
        )
    return out


def scale_normalized(power, *, finite=True):
    """Decorator: run an operator ``f(V, ...)`` on ``V / 2**e`` (:func:`normalize`) and rescale its result.

    The one mechanism by which every operator gives scale-correct values for
    coordinates from 1e-150 to 1e150. Adopt it with one line::

        @_validate.scale_normalized(-1)      # the result is a curvature: 1 / length
        def my_curvature(V, F, ...):
            V, F = _validate.surface(V, F)   # as before; V arrives already scaled
            ...

    ``power``: the result's dimension in units of length (see
    :func:`rescale`: 0 invariant, 1 lengths and positions, 2 areas, -1
    curvatures and gradients), or, for a tuple result (including a
    NamedTuple), a tuple of one power per element, ``None`` for elements that
    are not measured in length (indices, flags). The operator's first
    argument must be ``V``; its other arguments are passed on unchanged, so
    an argument that has a unit of length (a radius in space, a time step)
    must be converted inside the operator; such operators use
    :func:`normalize` and :func:`rescale` directly instead of the decorator
    (see ``mean_curvature_flow``). The validation inside the operator runs on
    the scaled ``V``, which is what makes its area and angle tests
    independent of the size.

    ``finite=True`` (default): the result must not hold NaN or inf, and a
    ValueError says so if it does (no silent NaN). Operators whose result has
    NaN or inf by design somewhere (vertices in no face, unreachable targets)
    pass ``finite=False`` and check the rest themselves with
    :func:`finite_result`.
    """
    def decorate(operator):
        name = operator.__name__
        # the arguments an error names: the positions (the first parameter) and the elements
        arguments = list(inspect.signature(operator).parameters)[:2]
        first, purpose = arguments[0], f"{name} (of {', '.join(arguments)})"

        @functools.wraps(operator)
        def scaled(V, *args, **kwargs):
            U, e = normalize(V)
            out = operator(U, *args, **kwargs)
            if isinstance(power, tuple):
                parts = [part if p is None else rescale(part, e, p, f"{name}(...)[{i}]", coordinates=first)
                         for i, (part, p) in enumerate(zip(out, power))]
                if finite:
                    for part, p in zip(parts, power):
                        if p is not None:
                            finite_result(part, purpose)
                return type(out)(*parts) if hasattr(out, "_fields") else tuple(parts)
            if finite:
                finite_result(out, purpose)
            return rescale(out, e, power, name, coordinates=first)
        return scaled
    return decorate


# -- solvers and results: finite results, quadratic problems, memory refused before it is asked for

def _all_finite(x) -> bool:
    """Whether every entry of ``x`` is finite: one sum (NaN and inf propagate), the element-wise test
    only when the sum is not finite (NaN, inf, or an overflow of huge finite values)."""
    a = np.asarray(x, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        return bool(np.isfinite(np.add.reduce(a.reshape(-1)))) or bool(np.isfinite(a).all())


def finite_result(x, purpose, rows=None, why="the mesh is degenerate there"):
    """Raise ValueError if a result holds NaN or inf (in the given ``rows`` only, if any).

    ``x``: ndarray, scipy sparse matrix or float. ``rows``: optional (n,)
    bool mask of the rows that must be finite, for results whose other rows
    are NaN or inf by design (vertices in no face). The message names
    ``purpose`` (the operator), the first bad row and ``why``.
    """
    if _all_finite(x.data if sp.issparse(x) else x):
        return
    a = x.tocoo() if sp.issparse(x) else np.asarray(x, dtype=np.float64)
    if sp.issparse(x):
        bad_rows = a.row[~np.isfinite(a.data)]
    else:
        bad = ~np.isfinite(a)
        bad_rows = np.flatnonzero(bad.any(axis=tuple(range(1, a.ndim)))) if a.ndim else np.flatnonzero(bad.reshape(1))
    if rows is not None:
        bad_rows = bad_rows[rows[bad_rows]]
    if len(bad_rows):
        raise ValueError(
            f"{purpose} produced NaN or inf in {len(np.unique(bad_rows))} row(s), first row "
            f"{int(bad_rows.min())}: {why}"
        )


def quadratic_matrix(Q, name="Q") -> sp.csc_matrix:
    """Check a square, symmetric, finite matrix (scipy.sparse or dense); return (n, n) float64 CSC."""
    import scipy.sparse as sp

    if Q is None:
        raise TypeError(f"{name} is required, got None")
    if sp.issparse(Q):
        _real_numbers(Q, name)
        A = sp.csc_matrix(Q, dtype=np.float64)
    else:
        A = sp.csc_matrix(matrix(Q, name))
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
        raise ValueError(f"{name} must be a non-empty square (n, n) matrix, got shape {A.shape}")
    if not np.isfinite(A.data).all():
        raise ValueError(f"{name} has non-finite entries (NaN or inf)")
    symmetric_once(A, name)
    A.sum_duplicates()
    return A


def _real_finite(x, name) -> np.ndarray:
    a = matrix(x, name)
    if not np.isfinite(a).all():
        raise ValueError(f"{name} has non-finite values (NaN or inf)")
    return np.ascontiguousarray(a)


def quadratic_problem(Q, B, known, known_values, Aeq, Beq) -> tuple[
        sp.csc_matrix, np.ndarray, np.ndarray, np.ndarray, sp.csc_matrix, np.ndarray, int | None]:
    """Check the arguments of ``min_quad_with_fixed`` and ``quadratic_program``.

    Returns ``(Q, B, known, Y, Aeq, Beq, columns)``: Q (n, n) CSC, B (n, d),
    known (k,) int64 unique, Y (k, d), Aeq (m, n) CSC, Beq (m, d) (m may be
    0), and ``columns`` = d when the answer is 2-D, None when it is 1-D. The
    answer is 2-D when ``known_values``, ``B`` or ``Beq`` is 2-D; then every
    2-D one has the same number of columns (1-D ones are one column, allowed
    only when d == 1). ``B=None`` is zero.
    """
    import scipy.sparse as sp

    Q = quadratic_matrix(Q, "Q")
    n = Q.shape[0]
    arrays = {}
    if B is not None:
        arrays["B"] = _real_finite(B, "B")
    known = _as_array(known, "known")
    if known.ndim > 1:
        raise ValueError(f"known must be a 1-D list of indices, got shape {known.shape}")
    known = indices(known.reshape(-1), n, "known", allow_empty=True)
    if len(np.unique(known)) != len(known):
        raise ValueError("known lists an index more than once")
    arrays["known_values"] = _real_finite(known_values, "known_values")
    if (Aeq is None) != (Beq is None):
        raise ValueError("Aeq and Beq go together: give both or neither")
    if Beq is not None:
        arrays["Beq"] = _real_finite(Beq, "Beq")
    two_d = {k: a.shape[1] for k, a in arrays.items() if a.ndim == 2}
    if len(set(two_d.values())) > 1:
        raise ValueError(f"the 2-D arguments have different numbers of columns: {two_d}")
    columns = next(iter(two_d.values()), None)
    d = columns or 1
    for k, a in arrays.items():
        if a.ndim == 1 and d != 1:
            raise ValueError(f"{k} is 1-D but the other arguments have {d} columns; give it shape (., {d})")
        arrays[k] = a.reshape(len(a), d)
    Y = arrays["known_values"]
    if len(Y) != len(known):
        raise ValueError(f"known_values must have one row per known index ({len(known)}), got {len(Y)}")
    Bm = arrays.get("B", np.zeros((n, d)))
    if len(Bm) != n:
        raise ValueError(f"B must have one row per variable ({n}, the size of Q), got {len(Bm)}")
    if Aeq is None:
        A, Bq = sp.csc_matrix((0, n)), np.zeros((0, d))
    else:
        A = sp.csc_matrix(Aeq if sp.issparse(Aeq) else matrix(Aeq, "Aeq"), dtype=np.float64)
        if A.ndim != 2 or A.shape[1] != n:
            raise ValueError(f"Aeq must have shape (m, {n}) (one column per variable), got {A.shape}")
        if not np.isfinite(A.data).all():
            raise ValueError("Aeq has non-finite entries (NaN or inf)")
        Bq = arrays["Beq"]
        if len(Bq) != A.shape[0]:
            raise ValueError(f"Beq must have one row per row of Aeq ({A.shape[0]}), got {len(Bq)}")
    return Q, Bm, known, Y, A, Bq, columns


def bounds(lower, upper, n) -> tuple[np.ndarray, np.ndarray]:
    """Check bounds for ``n`` variables: scalars or (n,) arrays, no NaN, ``lower <= upper``; -inf/inf allowed.

    Returns two (n,) float64 arrays.
    """
    out = []
    for x, name in ((lower, "lower"), (upper, "upper")):
        a = matrix(np.broadcast_to(_as_array(x, name), (n,)) if np.ndim(x) == 0 else x, name)
        if a.shape != (n,):
            raise ValueError(f"{name} must be a number or have shape ({n},), got {a.shape}")
        if np.isnan(a).any():
            raise ValueError(f"{name} has NaN values")
        out.append(np.array(a, dtype=np.float64))
    bad = out[0] > out[1]
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"lower > upper at index {i}: {out[0][i]} > {out[1][i]}")
    return out[0], out[1]


def memory_budget() -> int:
    """Bytes a single call may allocate: 80 % of the memory the system reports as available.

    Read from ``/proc/meminfo`` (``MemAvailable``); where that is missing,
    ``os.sysconf`` (available pages); 8 GiB when neither is known.
    """
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(0.8 * int(line.split()[1]) * 1024)
    except OSError:
        pass
    try:
        return int(0.8 * os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):
        return 8 << 30


def _bytes(n) -> str:
    for unit in ("B", "kB", "MB", "GB", "TB", "PB"):
        if n < 1000 or unit == "PB":
            return f"{n:.3g} {unit}"
        n /= 1000
    return f"{n:.3g} PB"


def allocation(nbytes, name, what) -> None:
    """Refuse, before it is attempted, a call whose peak memory ``nbytes`` exceeds :func:`memory_budget`.

    ``nbytes`` is the caller's estimate of its real peak (measured, see
    ``bench/bench_memory.py``); ``name`` is the argument that sets the size
    and ``what`` says how. Raises ValueError (never a bare MemoryError).
    """
    budget = memory_budget()
    if nbytes > budget:
        raise ValueError(f"{name}: {what} would need about {_bytes(nbytes)} of memory at its peak, "
                         f"more than the {_bytes(budget)} available; make it smaller")


# -- caches: the mesh checks that cost about as much as a solve, done once per mesh
# A student re-runs a parametrization or a deformation on the same mesh many times (a slider, a new
# handle); the topology and triangle-shape checks only see V and F, so their verdict is kept under a
# content hash of the arrays (as exact_geodesic does) and redone only when a byte of V or F changes.
# Only passes are kept: a failing check raises every time. The cheap checks (shapes, dtypes,
# finiteness, index range) still run on every call, before the hash.
_CHECKED: collections.OrderedDict = collections.OrderedDict()  # (check name, content key) -> check() result
CHECKED_MESHES = 16  # verdicts kept (least recently used dropped first)


def content_key(*arrays):
    """A digest of the shapes, dtypes and bytes of ``arrays`` (equal exactly when they are).

    XXH3-128 (Collet, xxHash): a non-cryptographic hash, fast enough that keying
    a cache costs little beside one pass over the arrays; 128 bits make an
    accidental collision between two meshes of one session negligible.
    """
    h = xxhash.xxh3_128()
    for a in arrays:
        h.update(str((a.shape, a.dtype.str)).encode())
        h.update(np.ascontiguousarray(a).reshape(-1).view(np.uint8))
    return h.digest()


def checked_once(name, arrays, check):
    """``check()``'s result, computed once per content of ``arrays`` (validated numpy arrays).

    ``check`` raises on bad input (nothing is kept then) or returns what the
    caller needs (kept read-only, so that no caller can change it for the next).
    """
    key = (name, content_key(*arrays))
    if key in _CHECKED:
        _CHECKED.move_to_end(key)
        return _CHECKED[key]
    out = check()
    if isinstance(out, np.ndarray):
        out.setflags(write=False)
    _CHECKED[key] = out
    while len(_CHECKED) > CHECKED_MESHES:
        _CHECKED.popitem(last=False)
    return out


def disk_once(V, F, purpose) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`disk` and :func:`cotangents_defined`, the topology and shape part once per mesh.

    Returns ``(V, F, boundary)`` as :func:`disk` does (``boundary`` read-only).
    """
    V, F = mesh(V, F)

    def check():
        boundary = disk(V, F, purpose)[2]
        cotangents_defined(V, F, purpose)
        return boundary
    return V, F, checked_once("disk, cotangents", (V, F), check)


def surface_cached(V, F) -> tuple[np.ndarray, np.ndarray]:
    """:func:`surface`, its distinct-corner screen once per mesh (the index and finiteness checks every call).

    The screen gathers a number per corner: about as long as a per-face libigl
    call, ten times the content key (``bench/bench_vs_libigl.py``).
    """
    V, F = mesh(V, F)

    def check():
        surface(V, F)
    checked_once("surface", (V, F), check)
    return V, F


def surface_once(V, F, purpose) -> tuple[np.ndarray, np.ndarray]:
    """:func:`surface` and :func:`cotangents_defined`, the per-face part once per mesh; returns ``(V, F)``."""
    V, F = mesh(V, F)

    def check():
        surface(V, F)
        cotangents_defined(V, F, purpose)
    checked_once("surface, cotangents", (V, F), check)
    return V, F


def positive_areas_once(V, F, purpose, normals=False) -> None:
    """:func:`positive_areas` (and :func:`vertex_normals_defined` if ``normals``) on validated ``V, F``, once per mesh."""
    def check():
        positive_areas(V, F, purpose)
        if normals:
            vertex_normals_defined(V, F, purpose)
    checked_once("positive areas, normals" if normals else "positive areas", (V, F), check)


def anchored_components_once(F, n_vertices, fixed, purpose, name="the fixed vertices") -> None:
    """:func:`anchored_components`, with the connected pieces of ``F`` found once per ``F``."""
    pieces = checked_once(f"pieces of {n_vertices}", (F,), lambda: vertex_pieces(F, n_vertices))
    anchored_components(F, n_vertices, fixed, purpose, name, pieces=pieces)


def symmetric_once(A, name="Q") -> None:
    """Check that a finite CSC matrix is symmetric (to 1e-12 of its largest entry), once per content.

    ``A - A.T`` converts the transpose to CSC: about a tenth of a Laplacian
    solve, so the verdict is kept like the mesh checks above.
    """
    def check():
        asym = abs(A - A.T)
        scale = abs(A).max()
        if asym.nnz and asym.max() > 1e-12 * scale:
            raise ValueError(
                f"{name} must be symmetric (the energy 1/2 z'Qz only sees (Q + Q')/2); "
                f"max |{name} - {name}'| = {asym.max():.3g}, max |{name}| = {scale:.3g}"
            )
    checked_once(f"symmetric {A.shape}", (A.indptr, A.indices, A.data), check)
