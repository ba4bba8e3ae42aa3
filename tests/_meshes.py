"""Small generated meshes for the tests (pure numpy, no libigl).

Every generator returns ``(V, F)``: float64 (n, 3) and int64 (m, 3), with
faces oriented counter-clockwise seen from outside (closed meshes) or from +z
(grids), so that normals point outwards / up.
"""

import numpy as np


def icosahedron(radius=1.0):
    """The regular icosahedron inscribed in a sphere of ``radius``."""
    t = (1.0 + 5.0 ** 0.5) / 2.0
    V = np.array(
        [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0],
         [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
        dtype=float,
    )
    F = np.array(
        [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
         [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
         [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
         [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]],
        dtype=np.int64,
    )
    V *= radius / np.linalg.norm(V[0])
    return V, F


def icosphere(level=3, radius=1.0):
    """An icosahedron subdivided ``level`` times (each triangle into 4), projected to the sphere."""
    V, F = icosahedron()
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    for _ in range(level):
        V, F = _subdivide(V, F)
        V = V / np.linalg.norm(V, axis=1, keepdims=True)
    return V * radius, F


def _subdivide(V, F):
    """Split each triangle into four through its edge midpoints (shared midpoints)."""
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E, inverse = np.unique(E, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    m = len(F)
    mid = len(V) + inverse  # index of the midpoint of each face edge
    a, b, c = mid[:m], mid[m:2 * m], mid[2 * m:]  # midpoints of edges 01, 12, 20
    V = np.vstack([V, 0.5 * (V[E[:, 0]] + V[E[:, 1]])])
    i, j, k = F.T
    F = np.concatenate([
        np.stack([i, a, c], 1), np.stack([a, j, b], 1),
        np.stack([c, b, k], 1), np.stack([a, b, c], 1),
    ])
    return V, F


def grid(nx=10, ny=10, width=1.0, height=1.0):
    """A flat (nx+1) x (ny+1) vertex grid in the z=0 plane, two triangles per cell."""
    x = np.linspace(0.0, width, nx + 1)
    y = np.linspace(0.0, height, ny + 1)
    X, Y = np.meshgrid(x, y, indexing="ij")
    V = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    idx = np.arange((nx + 1) * (ny + 1)).reshape(nx + 1, ny + 1)
    a, b = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel()
    c, d = idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    F = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return V, F.astype(np.int64)


def perturbed_grid(nx=12, ny=9, amplitude=0.3, height=0.2, seed=0):
    """A grid with randomly moved interior vertices and random heights: irregular, with boundary."""
    V, F = grid(nx, ny)
    rng = np.random.default_rng(seed)
    h = 1.0 / max(nx, ny)
    interior = (V[:, 0] > 1e-9) & (V[:, 0] < 1 - 1e-9) & (V[:, 1] > 1e-9) & (V[:, 1] < 1 - 1e-9)
    V[interior, :2] += amplitude * h * rng.uniform(-1, 1, (interior.sum(), 2))
    V[:, 2] = height * rng.uniform(-1, 1, len(V))
    return V, F


def torus(n=40, m=20, R=1.0, r=0.35):
    """A torus of major radius ``R`` and minor radius ``r``, n x m quads split into triangles (genus 1)."""
    u = 2 * np.pi * np.arange(n) / n
    v = 2 * np.pi * np.arange(m) / m
    U, W = np.meshgrid(u, v, indexing="ij")
    V = np.column_stack([
        ((R + r * np.cos(W)) * np.cos(U)).ravel(),
        ((R + r * np.cos(W)) * np.sin(U)).ravel(),
        (r * np.sin(W)).ravel(),
    ])
    idx = np.arange(n * m).reshape(n, m)
    a = idx
    b = np.roll(idx, -1, axis=0)
    c = np.roll(np.roll(idx, -1, axis=0), -1, axis=1)
    d = np.roll(idx, -1, axis=1)
    F = np.concatenate([
        np.stack([a.ravel(), b.ravel(), c.ravel()], 1),
        np.stack([a.ravel(), c.ravel(), d.ravel()], 1),
    ])
    return V, F.astype(np.int64)


def obtuse_fan(n=3, squash=0.15):
    """A closed, flat bipyramid over an n-gon; for n=3 every apex angle is obtuse (about 113 degrees)."""
    t = 2 * np.pi * np.arange(n) / n
    ring = np.column_stack([np.cos(t), np.sin(t), np.zeros(n)])
    V = np.vstack([ring, [[0, 0, squash]], [[0, 0, -squash]]])
    top, bottom = n, n + 1
    i = np.arange(n)
    j = (i + 1) % n
    F = np.concatenate([
        np.stack([i, j, np.full(n, top)], 1),
        np.stack([j, i, np.full(n, bottom)], 1),
    ])
    return V, F.astype(np.int64)


def obtuse_strip(n=8, seed=1):
    """An open strip of thin, very obtuse triangles with a random height field."""
    rng = np.random.default_rng(seed)
    x = np.arange(n + 1, dtype=float)
    top = np.column_stack([x + 0.5, np.full(n + 1, 0.2), 0.1 * rng.standard_normal(n + 1)])
    bot = np.column_stack([x, np.zeros(n + 1), 0.1 * rng.standard_normal(n + 1)])
    V = np.vstack([bot, top])
    k = np.arange(n)
    F = np.concatenate([
        np.stack([k, k + 1, n + 1 + k], 1),
        np.stack([k + 1, n + 2 + k, n + 1 + k], 1),
    ])
    return V, F.astype(np.int64)


ALL = {
    "icosphere": lambda: icosphere(2),
    "torus": lambda: torus(24, 12),
    "perturbed_grid": perturbed_grid,
    "obtuse_fan": obtuse_fan,
    "obtuse_strip": obtuse_strip,
}


def disk(rings=8, radius=1.0):
    """A flat disk in the z=0 plane: a centre and ``rings`` concentric rings of 6 r points, Delaunay triangles."""
    from scipy.spatial import Delaunay

    points = [np.zeros(2)]
    for r in range(1, rings + 1):
        t = 2 * np.pi * np.arange(6 * r) / (6 * r)
        points.append(np.column_stack([np.cos(t), np.sin(t)]) * radius * r / rings)
    P = np.vstack(points)
    F = Delaunay(P).simplices.astype(np.int64)
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    clockwise = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0] < 0
    F[clockwise] = F[clockwise][:, ::-1]
    return np.column_stack([P, np.zeros(len(P))]), F


def annulus(n=24, rings=4, inner=0.5, outer=1.0):
    """A flat ring between two circles (two boundary loops): ``rings`` + 1 circles of ``n`` points."""
    t = 2 * np.pi * np.arange(n) / n
    r = np.linspace(inner, outer, rings + 1)
    V = np.column_stack([(r[:, None] * np.cos(t)).ravel(), (r[:, None] * np.sin(t)).ravel(), np.zeros(n * (rings + 1))])
    idx = np.arange(n * (rings + 1)).reshape(rings + 1, n)
    a, b = idx[:-1], np.roll(idx[:-1], -1, axis=1)
    c, d = np.roll(idx[1:], -1, axis=1), idx[1:]
    F = np.concatenate([np.stack([a.ravel(), b.ravel(), c.ravel()], 1), np.stack([a.ravel(), c.ravel(), d.ravel()], 1)])
    return V, F.astype(np.int64)


def exact_cotangent_laplacian(V, F):
    """Dense (n, n) cotangent Laplacian (1/2 cot per angle, rows summing to zero) with each
    cotangent computed as dot over |cross| of the angle's edge vectors: accurate even for
    needle triangles, where libigl's formula from the edge lengths loses its digits.
    O(n^2) memory: for small meshes only (tests, bench/needle_cotangents.py)."""
    L = np.zeros((len(V), len(V)))
    for f in F:
        for k in range(3):
            o, i, j = f[k], f[(k + 1) % 3], f[(k + 2) % 3]
            a, b = V[i] - V[o], V[j] - V[o]
            c = 0.5 * a @ b / np.linalg.norm(np.cross(a, b))
            L[i, j] += c
            L[j, i] += c
    L[np.diag_indices(len(V))] = -L.sum(axis=1)
    return L
