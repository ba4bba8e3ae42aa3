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
"""

import math
import numbers
import os

import numpy as np


def _as_array(x, name):
    if x is None:
        raise TypeError(f"{name} is required, got None")
    try:
        a = np.asarray(x)
    except (ValueError, TypeError) as e:  # ragged nested lists
        raise ValueError(f"{name} must be a rectangular array: {e}") from None
    if a.dtype == object:
        raise ValueError(f"{name} must be a rectangular numeric array, got ragged or mixed data")
    return a


def vertices(V, name="V", dims=(3,)):
    """Check vertex positions: (n, d) real and finite, d in ``dims``; return float64 C-contiguous."""
    a = _as_array(V, name)
    if a.ndim != 2 or a.shape[1] not in dims:
        want = " or ".join(f"(n, {d})" for d in dims)
        raise ValueError(f"{name} must have shape {want}, got {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"{name} is empty: a mesh needs at least one vertex")
    if a.dtype == np.bool_ or not (
        np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)
    ):
        raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")
    a = np.ascontiguousarray(a, dtype=np.float64)
    if not np.isfinite(a).all():
        bad = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
        raise ValueError(f"{name} has non-finite coordinates (NaN or inf), first at row {bad}")
    return a


def indices(I, n, name, shape_hint=None, allow_empty=False):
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


def faces(F, n_vertices, name="F", columns=3):
    """Check an (m, columns) index array into ``range(n_vertices)``; return int64 C-contiguous."""
    a = _as_array(F, name)
    if a.ndim != 2 or a.shape[1] != columns:
        raise ValueError(f"{name} must have shape (m, {columns}), got {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"{name} is empty: a mesh needs at least one face")
    return indices(a, n_vertices, name)


def mesh(V, F):
    """Check a triangle mesh; return ``(V, F)`` as float64 (n, 3) and int64 (m, 3)."""
    V = vertices(V, "V")
    return V, faces(F, V.shape[0], "F")


def surface(V, F):
    """Check a triangle mesh for the operators: :func:`mesh`, and every face has three distinct corners.

    Rejected: a face that repeats an index, such as ``[4, 4, 7]`` (libigl
    turns it into NaN everywhere and ``exact_geodesic`` crashes on it), and a
    face with two corners at the same position (``principal_curvature`` can
    segfault and ``exact_geodesic`` can hang on such a zero-length edge).
    Faces of zero area with three distinct corners (collinear) are allowed;
    cotangent-based operators give inf or NaN next to them.
    """
    V, F = mesh(V, F)
    repeated = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 2] == F[:, 0])
    if repeated.any():
        i = int(np.flatnonzero(repeated)[0])
        raise ValueError(
            f"F has {int(repeated.sum())} face(s) that repeat a vertex, first F[{i}] = "
            f"{F[i].tolist()}: each triangle needs three different vertices"
        )
    for a, b in ((0, 1), (1, 2), (2, 0)):
        same = (V[F[:, a]] == V[F[:, b]]).all(axis=1)
        if same.any():
            i = int(np.flatnonzero(same)[0])
            j, k = int(F[i, a]), int(F[i, b])
            raise ValueError(
                f"F[{i}] = {F[i].tolist()} has two corners at the same position "
                f"(V[{j}] == V[{k}] == {V[j].tolist()}): merge duplicate vertices or remove the face"
            )
    return V, F


def manifold_edges(F, name="F"):
    """Check that no undirected edge of the (m, 3) int64 faces ``F`` is shared by more than two faces."""
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E, counts = np.unique(E, axis=0, return_counts=True)
    if (counts > 2).any():
        i = int(np.argmax(counts))
        raise ValueError(
            f"{name} is not edge-manifold: edge {E[i].tolist()} is shared by {int(counts[i])} "
            f"faces (at most 2 allowed; duplicated faces cause this too)"
        )


def _face_cross(V, F):
    """(m, 3) cross products (v1 - v0) x (v2 - v0): twice the area times the unit normal."""
    return np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])


def positive_areas(V, F, purpose):
    """Check that no face of a validated mesh has (numerically) zero area; ``purpose`` names the caller.

    A face counts as flat when twice its area is below 1e-12 times its
    longest edge squared (collinear corners, up to rounding).
    """
    twice_area = np.linalg.norm(_face_cross(V, F), axis=1)
    edges = [V[F[:, (k + 1) % 3]] - V[F[:, k]] for k in range(3)]
    longest2 = np.max([np.einsum("ij,ij->i", e, e) for e in edges], axis=0)
    flat = twice_area <= 1e-12 * longest2
    if flat.any():
        i = int(np.flatnonzero(flat)[0])
        raise ValueError(
            f"F has {int(flat.sum())} face(s) of zero area (collinear corners), first F[{i}] = "
            f"{F[i].tolist()}: {purpose} needs every triangle to have a positive area"
        )


def vertex_normals_defined(V, F, purpose):
    """Check that at every vertex used by ``F`` the area-weighted face normals do not cancel out."""
    cross = _face_cross(V, F)
    total = np.zeros_like(V)
    size = np.zeros(len(V))
    for k in range(3):
        np.add.at(total, F[:, k], cross)
        np.add.at(size, F[:, k], np.linalg.norm(cross, axis=1))
    used = size > 0
    cancel = used & (np.linalg.norm(total, axis=1) <= 1e-12 * size)
    if cancel.any():
        i = int(np.flatnonzero(cancel)[0])
        raise ValueError(
            f"the normals of the faces around vertex {i} cancel out (faces oriented inconsistently, "
            f"or the surface folds onto itself there): {purpose} needs a normal at every vertex"
        )


def vertex_ids(I, n, name):
    """Check a non-empty scalar or 1-D list of vertex indices into ``range(n)``; return 1-D int64."""
    a = _as_array(I, name)
    if a.ndim > 1:
        raise ValueError(f"{name} must be a vertex index or a 1-D list of them, got shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"{name} is empty: give at least one vertex index")
    return indices(a.reshape(-1), n, name)


def choice(value, name, allowed):
    """Check that ``value`` is one of the strings ``allowed``; return it."""
    if not isinstance(value, str) or value not in allowed:
        names = ", ".join(repr(a) for a in allowed)
        raise ValueError(f"{name} must be one of {names}, got {value!r}")
    return value


def integer(x, name, minimum):
    """Check a whole number ``>= minimum`` (Python or numpy int, not bool or float); return int."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= {minimum}, got {x!r}")
    if x < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {x}")
    return int(x)


def positive_float(x, name):
    """Check a finite real number ``> 0``; return float."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Real):
        raise TypeError(f"{name} must be a positive number, got {x!r}")
    x = float(x)
    if not math.isfinite(x) or x <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {x}")
    return x


def _is_real(x):
    return isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))


def boolean(x, name):
    """Check ``True`` or ``False`` (numpy's too; not 0, 1 or strings such as "no"); return bool."""
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    raise TypeError(f"{name} must be True or False, got {x!r}")


def number_in(x, name, low, high, unit=""):
    """Check a finite real number in ``low..high`` (``unit`` names what it counts); return float."""
    if not _is_real(x) or not math.isfinite(x) or not low <= x <= high:
        what = f"a number of {unit}" if unit else "a number"
        raise ValueError(f"{name} must be {what} in {low:g}..{high:g}, got {x!r}")
    return float(x)


def whole_number_in(x, name, low, high, unit=""):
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


def text(x, name):
    """Check a string or None; return it."""
    if x is not None and not isinstance(x, str):
        raise TypeError(f"{name} must be a string or None, got {type(x).__name__}")
    return x


def path(p, name="path"):
    """Check a file name (str or os.PathLike); return it as ``str``."""
    if isinstance(p, bytes) or not isinstance(p, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or os.PathLike file name, got {type(p).__name__}")
    p = os.fspath(p)
    if not isinstance(p, str) or p == "":
        raise ValueError(f"{name} must be a non-empty file name, got {p!r}")
    return p


def matrix(A, name):
    """Check a real 1-D or 2-D array (may be empty, may hold NaN); return float64."""
    a = _as_array(A, name)
    if a.ndim not in (1, 2):
        raise ValueError(f"{name} must be 1-D or 2-D, got shape {a.shape}")
    if not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)
            or a.dtype == np.bool_):
        raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")
    return np.asarray(a, dtype=np.float64)


def image(img, name="texture_data", max_side=4096):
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
    if a.dtype == np.bool_ or not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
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


# -- fast variants for the viewer: the same checks and errors, fewer passes over big arrays
_FACE_CHUNK = 1 << 16  # elements per block: the cast and the check of a block share the cache


def vertices_float32(V, name="V", dims=(3,)):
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


def faces_uint32(F, n_vertices, name="F", columns=3):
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
