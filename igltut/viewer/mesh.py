"""Mesh algorithms the viewer needs, in plain numpy (the viewer does not import igltut.operators).

- :func:`closed_oriented`, :func:`signed_volume`: which side of a closed mesh is its outside
  (``side='auto'``, igltut.viewer.style.drawn_side).
- :func:`barycentric`: the weights of a picked point in its face (Scene.pick).
- :func:`vertex_normals`: smooth-shading normals, as three.js computes them (style.shading_normals).
"""

import numpy as np

#: a closed mesh whose |signed volume| is at most this times its bounding-box diagonal cubed
#: (a doubly covered flat sheet, say) has no inside: MeshObject.orientation() gives 0
VOLUME_EPS = 1e-9

#: faces handled at a time by :func:`signed_volume` (its temporaries stay a few MB)
BLOCK = 2 ** 18


def closed_oriented(faces, n_vertices):
    """True when the (m, 3) triangles ``faces`` (indices below ``n_vertices``) form closed,
    consistently oriented surfaces: every directed edge (a, b) appears exactly once and its
    twin (b, a) exactly once (so every edge has two faces, which traverse it in opposite
    directions). One sort of 3m int64 keys (about 0.2 s for 1.8M faces).

    Each edge is one key ``(min * n + max) * 2 + (a < b)``: after the sort the keys of a
    closed, oriented mesh come in pairs (same edge, direction bits 0 then 1), and no edge
    has a second pair. The keys are built in place from the faces' own dtype (uint32 in a
    scene): about 1.3 times the bytes of int64 faces at the peak.
    """
    F = np.asarray(faces)
    if F.size == 0:
        return False
    a = F.reshape(-1)
    b = F[:, [1, 2, 0]].reshape(-1)
    up = a < b
    keys = np.minimum(a, b).astype(np.int64)
    np.maximum(a, b, out=b)
    keys *= int(n_vertices)
    keys += b
    del b
    keys <<= 1
    keys += up
    del up
    keys.sort()
    if len(keys) % 2:
        return False
    first, second = keys[0::2], keys[1::2]
    # sorted pairs (2e, 2e + 1): each edge once each way (a repeat breaks the pairing)
    if (first & 1).any() or not np.array_equal(second - first, np.ones(len(first), np.int64)):
        return False
    return bool(np.all(first[1:] > second[:-1]))


def signed_volume(vertices, faces):
    """(volume, bounding-box diagonal) of the (m, 3) triangles ``faces`` over the (n, 3)
    ``vertices``: V = sum over faces of (z0 + z1 + z2) / 3 times the signed area of the face's
    xy projection (divergence theorem, float64, taken about the box centre so that a far
    translation cancels nothing). V > 0 when a closed surface's faces turn counter-clockwise
    seen from outside (outward normals). Summed over BLOCK faces at a time."""
    V = np.asarray(vertices)
    lo, hi = V.min(axis=0).astype(np.float64), V.max(axis=0).astype(np.float64)
    centre = (lo + hi) / 2
    # contiguous float64 columns and intp indices: np.take then gathers ~1.4x faster than P[F[:, 0], 0]
    x, y, z = (V[:, c].astype(np.float64) - centre[c] for c in range(3))
    faces = np.asarray(faces)
    total = 0.0
    for s in range(0, len(faces), BLOCK):
        i, j, k = (np.ascontiguousarray(faces[s:s + BLOCK, c], dtype=np.intp) for c in range(3))
        xi, yi = x.take(i), y.take(i)
        twice_area = (x.take(j) - xi) * (y.take(k) - yi) - (y.take(j) - yi) * (x.take(k) - xi)
        total += float(np.dot(z.take(i) + z.take(j) + z.take(k), twice_area))
    return total / 6, float(np.linalg.norm(hi - lo))


def barycentric(P, x):
    """Weights (3,) of ``x`` in triangle P (3, 3), projected onto its plane and clamped inside."""
    e1, e2, d = P[1] - P[0], P[2] - P[0], x - P[0]
    g = np.array([[e1 @ e1, e1 @ e2], [e1 @ e2, e2 @ e2]])
    try:
        b, c = np.linalg.solve(g, [d @ e1, d @ e2])
    except np.linalg.LinAlgError:  # a degenerate triangle: the nearest corner alone
        w = np.zeros(3)
        w[np.argmin(np.linalg.norm(P - x, axis=1))] = 1.0
        return w
    w = np.clip([1.0 - b - c, b, c], 0.0, None)
    return w / w.sum()


def vertex_normals(V, F):
    """(n, 3) float32 unit normals of an indexed mesh: at each vertex the sum of its faces'
    cross products (area-weighted), what three.js's computeVertexNormals and the page's
    computeNormals compute; an isolated vertex gets (0, 0, 0)."""
    V = np.asarray(V, dtype=np.float64)
    a, b, c = (V[F[:, k]] for k in range(3))
    fn = np.cross(b - a, c - a)
    out = np.zeros_like(V)
    for k in range(3):
        np.add.at(out, F[:, k], fn)
    length = np.linalg.norm(out, axis=1, keepdims=True)
    return (out / np.where(length > 0, length, 1.0)).astype(np.float32)
