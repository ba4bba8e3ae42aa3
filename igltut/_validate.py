"""The one place where igltut checks its inputs before any libigl or viewer call.

libigl's C++ reads out of bounds (and may crash the kernel) on bad indices, so
every public function passes its arguments through these helpers first. Each
helper returns a clean array (quietly converting lists, int32, float32) or
raises a ``ValueError`` / ``TypeError`` whose message names the argument.
"""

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
    if not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
        raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")
    a = np.ascontiguousarray(a, dtype=np.float64)
    if not np.isfinite(a).all():
        bad = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
        raise ValueError(f"{name} has non-finite coordinates (NaN or inf), first at row {bad}")
    return a


def indices(I, n, name, shape_hint=None, allow_empty=False):
    """Check integer indices into ``range(n)``; return int64 C-contiguous (any shape)."""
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
    a = np.ascontiguousarray(a, dtype=np.int64)
    lo, hi = int(a.min()), int(a.max())
    if lo < 0 or hi >= n:
        bad = lo if lo < 0 else hi
        raise ValueError(f"{name} has index {bad} outside 0..{n - 1} (there are {n} vertices)")
    return a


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
