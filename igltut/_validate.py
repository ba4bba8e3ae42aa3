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


# -- chapter 4: parametrization and quad meshes
def _boundary_loops(F, n):
    """The boundary loops of an edge-manifold (m, 3) int64 face array into ``range(n)``.

    A boundary edge is a directed edge whose opposite is in no face; following
    them from tail to head walks each loop. Returns a list of lists of vertex
    ids, or ``None`` if some vertex has two outgoing boundary edges (the
    boundary pinches there).
    """
    D = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    keys = D[:, 0] * n + D[:, 1]
    boundary = D[~np.isin(D[:, 1] * n + D[:, 0], keys)]
    if len(np.unique(boundary[:, 0])) != len(boundary):
        return None
    nxt = dict(boundary.tolist())
    loops = []
    while nxt:
        v, loop = next(iter(nxt)), []
        while v in nxt:
            loop.append(v)
            v = nxt.pop(v)
        loops.append(loop)
    return loops


def disk(V, F, purpose):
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
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    keys, counts = np.unique(E[:, 0] * n + E[:, 1], return_counts=True)
    if (counts > 2).any():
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
    loops = _boundary_loops(F, n)
    if loops is None:
        raise ValueError(f"F's boundary touches itself at a vertex: {purpose} needs a disk, "
                         f"whose boundary is one simple loop")
    if len(loops) != 1:
        raise ValueError(f"F has {len(loops)} boundary loops: {purpose} needs a topological disk "
                         f"(exactly one boundary loop; cut a closed mesh open, fill extra holes)")
    chi = n - len(keys) + len(F)
    if chi != 1:
        raise ValueError(f"F has Euler characteristic {chi}, not 1: {purpose} needs a topological "
                         f"disk (one connected piece, genus 0, one boundary loop)")
    return V, F, np.array(loops[0], dtype=np.int64)


def uv_coordinates(UV, n, name="uv"):
    """Check (n, 2) finite uv coordinates, one row per vertex; return float64 C-contiguous."""
    a = vertices(UV, name, dims=(2,))
    if len(a) != n:
        raise ValueError(f"{name} must have one row per vertex ({n}), got {len(a)}")
    return a


def pins(pinned, pinned_uv, n):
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


def quads(V, Q):
    """Check a quad mesh: V (n, 3) finite, Q (m, 4) indices, four distinct corners per quad.

    Returns ``(V, Q)`` as float64 (n, 3) and int64 (m, 4).
    """
    V = vertices(V, "V")
    Q = faces(Q, len(V), "Q", columns=4)
    S = np.sort(Q, axis=1)
    repeated = (S[:, 1:] == S[:, :-1]).any(axis=1)
    if repeated.any():
        i = int(np.flatnonzero(repeated)[0])
        raise ValueError(f"Q has {int(repeated.sum())} quad(s) that repeat a vertex, first "
                         f"Q[{i}] = {Q[i].tolist()}: each quad needs four different vertices")
    d1 = np.linalg.norm(V[Q[:, 2]] - V[Q[:, 0]], axis=1)
    d2 = np.linalg.norm(V[Q[:, 3]] - V[Q[:, 1]], axis=1)
    short = (d1 == 0) | (d2 == 0)
    if short.any():
        i = int(np.flatnonzero(short)[0])
        raise ValueError(f"Q[{i}] = {Q[i].tolist()} has a diagonal of length zero (two opposite "
                         f"corners at the same position): its planarity is undefined")
    return V, Q


# -- chapters 0 and 2: switches, polygon faces (write_mesh), boundaries and quadratic problems

def flag(x, name):
    """Check a switch: ``True`` or ``False`` (Python or numpy bool); return bool."""
    if not isinstance(x, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {x!r}")
    return bool(x)


def polygon_faces(F, n_vertices, name="F"):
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
