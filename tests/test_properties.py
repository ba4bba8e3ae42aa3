"""Invariances of every operator under scaling, rotation and translation, and the limits of their input.

Each operator runs on copies ``s * (V R^T + t)`` of small meshes, for s from
1e-150 to 1e150, and its result is compared with the result on ``V``
transformed the way the quantity transforms (Gaussian curvature unchanged,
areas times s**2, curvatures over s, normals rotated, positions moved, ...).
The relative error is ``max |got - expected| / max |expected|``. Operators
without vertex positions have laws of their own: the boundary operators
commute with a renumbering of the vertices, the quadratic solvers' answer
scales with the known values when the energy is rescaled to match, a box's
tetrahedral grid scales with the box, smooth_function's weight alpha follows
s**4 (so it runs at s = 0.1 and 10 only; beyond about 1e+-75 it raises), and
ambient occlusion (random rays) is compared in the mean. Adding an
operator is one entry in OPERATORS. Then: needle triangles and out-of-range
parameters raise a ValueError naming the cause.
"""

import functools
import math
from typing import NamedTuple

import numpy as np
import pytest
import scipy.sparse as sp

import igltut
from igltut import _validate
from igltut import operators as op

import _meshes

SCALES = [1e-150, 1e-80, 1e-3, 1e3, 1e80, 1e150]
NEAR = (0.1, 10.0)  # for the laws whose parameters cannot follow s**4 further (smooth_function's alpha)


def bumpy():
    return igltut.read_mesh(igltut.data_path("bumpy.off"))


MESHES = {"bumpy.off": bumpy, "perturbed_grid": _meshes.perturbed_grid}


def rotation(seed):
    q, r = np.linalg.qr(np.random.default_rng(seed).standard_normal((3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


class Similarity(NamedTuple):
    """The map x -> s (R x + t) applied to a copy (the identity for the references)."""

    s: float
    R: np.ndarray
    t: np.ndarray
    seed: int  # for the relabelling of the combinatorial operators

    def point(self, X):
        return (X @ self.R.T + self.t) * self.s

    def vector(self, X):
        """A displacement (a difference of points): rotated and scaled, not moved."""
        return X @ self.R.T * self.s

    def bones(self, T):
        """Bone transforms [A | b] (x -> A x + b) conjugated by the similarity: S T S^-1."""
        A = self.R @ T[:, :, :3] @ self.R.T
        b = self.s * (T[:, :, 3] @ self.R.T + self.t - A @ self.t)
        return np.concatenate([A, b[:, :, None]], axis=2)


IDENTITY = Similarity(1.0, np.eye(3), np.zeros(3), 0)


# What each operator is checked on: a function f(V, F, g) of a copy V = g(V0) of the mesh (g a
# Similarity) returning arrays, and how its result transforms (the comparisons in COMPARE):
# "same" times s**power, "rotate" (unit vectors, times s**power), "position" (points: g(p)),
# "principal", "gradient", "eigen" (below), "equal" (indices: exactly equal), "mesh" (points moved,
# index arrays exactly equal), "box" (tet_grid), "statistic" (Monte Carlo: compared in the mean). Arguments with a
# unit of length (dt of the flow, handle positions, bone transforms) are transformed with g.
class Law(NamedTuple):
    f: object
    power: object
    kind: str
    meshes: tuple = ()  # the meshes it runs on (default: all of MESHES)
    tolerance: float = 0.0  # 0: the common TOLERANCE
    scales: tuple = ()  # the scales it runs at (default: SCALES)


def _principal(V, F, g):
    pc = op.principal_curvature(V, F)
    return pc.k1, pc.k2, pc.d1, pc.d2, pc.bad


def _flow(V, F, g):
    return op.mean_curvature_flow(V, F, steps=2, dt=1e-3 * g.s**2)[-1]


def _geodesic(V, F, g):
    return op.exact_geodesic(V, F, [0, 7])


def _gradient(V, F, g):
    G = op.gradient(V, F)
    u = np.sin(np.arange(len(V)))  # any fixed function of the vertices
    return G, op.face_vectors(G @ u)


# -- chapters 2, 3 and 7: handles and bones, fixed per vertex index, moved in the reference frame
def _handles(V):
    return np.arange(0, len(V), max(1, len(V) // 12))


def _displacement(b):
    """A fixed displacement of the handles, in the reference frame (a tenth of the mesh's size)."""
    return 0.1 * np.column_stack([np.sin(b), np.cos(1.3 * b), np.sin(0.7 * b + 1)])


def _harmonic_positions(V, F, g):
    b = _handles(V)
    return op.harmonic(V, F, b, V[b] + g.vector(_displacement(b)), k=2)


def _harmonic_values(V, F, g):
    b = _handles(V)
    return op.harmonic(V, F, b, np.cos(b) * g.s)  # values in any unit: u scales with them


def _arap(V, F, g):
    b = _handles(V)
    return op.ARAP(V, F, b).solve(V[b] + g.vector(_displacement(b)), iterations=5)


def _weights(n):
    """Two bones' weights, a fixed smooth-ish function of the vertex index, rows summing to 1."""
    w = 0.5 + 0.5 * np.sin(np.arange(n) * 0.05)
    return np.column_stack([w, 1 - w])


def _pose():
    """Two bone transforms in the reference frame: a rotation about a moved centre, and a shift."""
    c, a = np.array([0.1, -0.2, 0.3]), 0.6
    R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    return np.array([np.hstack([R, (c - R @ c)[:, None]]), np.hstack([np.eye(3), [[0.05], [0.0], [-0.1]]])])


def _skin(method):
    def f(V, F, g):
        W, T = _weights(len(V)), g.bones(_pose())
        if method == "ddm":
            return op.DirectDeltaMush(V, F, W, p=5).deform(T)
        return getattr(op, method)(V, W, T)
    return f


# -- chapter 4: parametrizations of the perturbed grid (a disk) and its quads
def _grid_uv(n, ny=9, nx=12):
    """The perturbed grid's vertices at their grid positions: a fixed uv map (any unit)."""
    i = np.arange(n)
    return np.column_stack([(i // (ny + 1)) / nx, (i % (ny + 1)) / ny])


def _quads(F):
    """The grid's quads: _meshes.grid's triangles [a, b, c] and [a, c, d] joined."""
    h = len(F) // 2
    return np.column_stack([F[:h], F[h:, 2]])


def _lscm(V, F, g):
    corners = [0, len(V) - 1]
    return op.lscm(V, F, corners, np.array([[0.0, 0.0], [1.0, 0.5]]) * g.s)


def _arap_parametrization(V, F, g):
    uv = op.arap_parametrization(V, F, _grid_uv(len(V)), iterations=5)  # the start at a fixed scale
    return uv - uv[0]  # lengths of the surface; vertex 0 stays where the start puts it


def _distortion(kind):
    def f(V, F, g):
        uv = _grid_uv(len(V)) * (g.s if kind == "isometric" else 1e-7)  # isometric: uv in V's units
        return op.uv_distortion(V, F, uv, kind)
    return f


def _slim(V, F, g):
    """SLIM from the grid's own uv positions (flip-free), in V's units: the map scales with V."""
    uv = op.slim(V, F, _grid_uv(len(V)) * g.s, iterations=3)
    return uv - uv[0]


# -- chapters 0 and 2: the combinatorial operators (relabelled vertices) and the solvers (no V)
def _relabel(F, g):
    """F with its vertices renumbered, its faces shuffled and their corners rotated; the new-to-old map."""
    rng = np.random.default_rng(g.seed)
    old = rng.permutation(F.max() + 1)  # new vertex i is old vertex old[i]
    new = np.argsort(old)
    G = new[F][rng.permutation(len(F))]
    return np.array([np.roll(f, k) for f, k in zip(G, rng.integers(0, 3, len(G)))]), old


def _boundary_facets(V, F, g):
    G, old = _relabel(F, g)
    E = old[op.boundary_facets(G)]
    return E[np.lexsort(E.T[::-1])]  # as a set of directed edges


def _boundary_loop(V, F, g):
    G, old = _relabel(F, g)
    loop = op.boundary_loop(G)
    loops = loop if isinstance(loop, list) else [loop] if len(loop) else []  # a closed mesh: none
    back = [np.roll(old[x], -int(np.argmin(old[x]))) for x in loops]  # each from its smallest vertex
    return np.concatenate(sorted(back, key=lambda x: x[0])) if back else np.zeros(0, np.int64)


@functools.lru_cache(maxsize=None)
def _problem():
    """A fixed quadratic problem: the Dirichlet energy of the perturbed grid, boundary fixed, a load."""
    V, F = _meshes.perturbed_grid()
    Q = -op.cotangent_laplacian(V, F)
    mass = op.mass_matrix(V, F).diagonal()
    known = op.boundary_loop(F)
    return Q, -10 * mass, known, V[known, 2], mass[None, :]


def _min_quad_with_fixed(V, F, g):
    """Law: z(s Q, s**2 B, s y, Aeq, s Beq) = s z(Q, B, y, Aeq, Beq) (z in the units of y)."""
    Q, B, known, y, A = _problem()
    s = g.s
    return op.min_quad_with_fixed(Q * s, B * s**2, known, y * s, A, [0.05 * s])


def _quadratic_program(V, F, g):
    """The same law, with the bounds in the units of y."""
    Q, B, known, y, A = _problem()
    s = g.s
    return op.quadratic_program(Q * s, B * s**2, known, np.clip(y, 0, 0.15) * s, 0.0, 0.15 * s)


# -- chapters 5 and 6
AO_SAMPLES = 1000
# ambient_occlusion casts random rays (libigl seeds its own generator), so it is compared in the mean
# over the vertices (see _statistic): on bumpy.off (mean occlusion 0.081) the relative difference of two
# estimates' means has a standard deviation of 0.006 (measured, 8 runs), so the tolerance is 5 of them.
AO_TOLERANCE = 0.03


def _ambient_occlusion(V, F, g):
    return op.ambient_occlusion(V, F, samples=AO_SAMPLES)


def _quadrangulate(F):
    """Each triangle cut into three quads (corner, edge midpoint, centre, edge midpoint): only F is needed.

    The corners keep their valence, the midpoints of interior edges have 4 and the centres 3, so
    the quad mesh has irregular vertices of both kinds (the grid's own quads have none).
    """
    n, m = F.max() + 1, len(F)
    E = np.sort(np.stack([F[:, [1, 2]], F[:, [2, 0]], F[:, [0, 1]]], axis=1), axis=2)  # edge k opposite corner k
    mid = n + np.unique(E.reshape(-1, 2), axis=0, return_inverse=True)[1].reshape(m, 3)
    centre = mid.max() + 1 + np.arange(m)
    return np.concatenate([np.column_stack([F[:, k], mid[:, (k + 2) % 3], centre, mid[:, (k + 1) % 3]])
                           for k in range(3)])


def _irregular_vertices(quads):
    def f(V, F, g):
        G, old = _relabel(_quadrangulate(F) if quads else F, g)
        return op.irregular_vertices(G)[np.argsort(old)]  # back in the old numbering
    return f


def _smooth(energy):
    """Law: u(s V, s f, alpha_s) = s u(V, f, alpha) with alpha_s / (1 - alpha_s) = s**4 alpha / (1 - alpha)."""
    def f(V, F, g):
        values = np.cos(np.arange(len(V)) * 0.37) * g.s  # a rough function of the vertex, in any unit
        ratio = 1e-3 * g.s**4  # the energy's weight at unit size, converted to the copy's size
        return op.smooth_function(V, F, values, ratio / (1 + ratio), energy=energy)
    return f


def _isolines(V, F, g):
    S = np.sin(np.arange(len(V)) * 0.7)  # fixed per vertex: the same crossings on every copy
    return tuple(op.isolines(V, F, S, [-0.5, 0.0, 0.5]))


_BOX = np.array([-1.0, -0.5, 0.0]), np.array([1.0, 2.0, 0.5])


def _tet_grid(V, F, g):
    """Law: the grid of the box moved by t and scaled by s is the grid moved and scaled (no rotation)."""
    lo, hi = _BOX
    return op.tet_grid(3, (lo + g.t) * g.s, (hi + g.t) * g.s)


@functools.lru_cache(maxsize=None)
def _tets():
    TV, TT = op.tet_grid(6)
    return TV, TT, np.einsum("ij,ij->i", TV, TV * [1.0, 1.5, 2.0]) - 0.6  # an ellipsoid's function


def _marching_tets(V, F, g):
    """Law: a similarity of TV moves the surface; S and the isovalue in any unit (times s) change nothing."""
    TV, TT, S = _tets()
    return op.marching_tets(g.point(TV), TT, S * g.s, 0.1 * g.s)


# -- chapter 8: meshes with insides. Triangle and TetGen decide with exact predicates, so on generic
# inputs (no four cocircular / five cospherical points) a similarity changes none of their choices.
def _plane(g):
    """The 2-D similarity x -> s (R2 x + t2) that goes with g: a rotation by an angle from its seed."""
    a = 0.7 * g.seed
    R2 = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return R2, g.t[:2]


@functools.lru_cache(maxsize=None)
def _pslg():
    """A wobbly 12-gon with a triangular hole: generic positions (no ties)."""
    k = np.arange(12)
    r = 1 + 0.1 * np.sin(3.1 * k)
    outer = np.column_stack([r * np.cos(k * np.pi / 6), r * np.sin(k * np.pi / 6)])
    inner = 0.3 * np.array([[1.0, 0.1], [-0.45, 0.83], [-0.52, -0.9]])
    ring = lambda n, o: np.column_stack([o + np.arange(n), o + (np.arange(n) + 1) % n])
    return np.vstack([outer, inner]), np.vstack([ring(12, 0), ring(3, 12)]), np.array([[0.0, 0.0]])


def _canonical(T):
    """Triangles, each rolled to start at its smallest index (orientation kept), rows sorted."""
    T = np.array([np.roll(t, -int(np.argmin(t))) for t in T])
    return T[np.lexsort(T.T[::-1])]


def _triangulate(V, F, g):
    """Law: triangulating the moved graph gives the same triangles (in another order), and its points moved
    back are the reference's. No refinement: where Ruppert's algorithm stops depends on rounding."""
    P, E, H = _pslg()
    R2, t2 = _plane(g)
    move = lambda X: (X @ R2.T + t2) * g.s
    W, T = op.triangulate(move(P), E, move(H))
    return (W / g.s - t2) @ R2, _canonical(T)


@functools.lru_cache(maxsize=None)
def _closed():
    V, F = _meshes.icosphere(1)
    return V * (1 + 0.05 * np.sin(7 * V[:, :1] + 3 * V[:, 1:2])), F  # no five points on a sphere


def _tetrahedralize(V, F, g):
    """Law: the moved surface gives the moved points, the same (outward) boundary and as many tets.
    The tets themselves may differ: TetGen's optimizing flips are not invariant."""
    W, G = _closed()
    TV, TT, TF = op.tetrahedralize(g.point(W), G, quality=False)
    return TV, _canonical(TF), np.array([len(TT)])


def _winding_number(V, F, g):
    """Law: a similarity of the mesh and the query points leaves the winding numbers unchanged."""
    B, c = op.face_barycenters(V, F), V.mean(axis=0)
    out = np.where(np.arange(len(B)) % 2, 0.08, -0.08)[:, None]  # half a bit outwards, half inwards
    Q = B + out * (B - c)  # affine combinations: they move with V
    return op.winding_number(V, F, Q)



# -- chapter 8b: decimation, signed distance, marching cubes, booleans (issue 22)
CLOSED = ("bumpy.off",)  # the operators that need a solid's boundary


def _decimate(method):
    def f(V, F, g):
        return op.decimate(V, F, len(F) // 3, method)
    return f


@functools.lru_cache(maxsize=None)
def _query_points():
    return np.random.default_rng(5).uniform(-1.2, 1.2, (300, 3))


def _signed_distance(sign):
    def f(V, F, g):
        return op.signed_distance(g.point(_query_points()), V, F, sign)
    return f


@functools.lru_cache(maxsize=None)
def _cube_grid():
    x = np.linspace(-1, 1, 11)
    G = np.stack(np.meshgrid(x, x, x, indexing="ij"), -1).transpose(2, 1, 0, 3).reshape(-1, 3)
    return G, np.einsum("ij,ij->i", G, G * [1.0, 1.5, 2.0]) - 0.6  # an ellipsoid's function


def _marching_cubes(V, F, g):
    """Law: the grid moved by t and scaled by s, values and isovalue times s: the surface moves with it."""
    G, S = _cube_grid()
    return op.marching_cubes(S * g.s, (G + g.t) * g.s, (11, 11, 11), 0.1 * g.s)


def _mesh_boolean(V, F, g):
    return op.mesh_boolean(V, F, V + g.vector(np.array([0.3, 0.2, -0.1])), F, "union")


def _surface(got, ref, power, g):
    """(U, G) meshes: as many faces, and the Hausdorff distance to the moved reference, over the size."""
    import igl

    (U, G), (U0, G0) = got, ref
    if len(G) != len(G0):
        return np.inf
    assert np.all(np.isfinite(U))
    return igl.hausdorff(U0 @ g.R.T + g.t, G0, U / g.s, G) / np.abs(U0).max()


def _distance(got, ref, power, g):
    """(distances, closest points): the distances times s, the closest points moved."""
    return max(_same(got[0], ref[0], 1, g), _position(got[1], ref[1], 1, g))

# -- the C++ tutorial's 403, 404, 407 and 409 (issue 21)
def _bbw(V, F, g):
    """Weights have no unit: three one-hot handles (two corners and a middle vertex)."""
    return op.bounded_biharmonic_weights(V, F, [0, len(V) // 2, len(V) - 1], np.eye(3))


def _biharmonic_coordinates(V, F, g):
    """On the tet grid of _tets, moved by g; the box's corners and its centre as controls: no unit."""
    TV, TT, _ = _tets()
    controls = np.flatnonzero((np.abs(TV) == 1).all(axis=1) | (np.abs(TV) < 1e-12).all(axis=1))
    return op.biharmonic_coordinates(g.point(TV), TT, controls)


_BRUSH = {"grab": (np.array([0.3, -0.2, 0.5]), 2), "twist": (np.array([0.1, 0.4, -0.3]), 3),
          "scale": (0.2, 3), "pinch": (np.array([[0.3, 0.1, 0.0], [0.1, -0.2, 0.2], [0.0, 0.2, -0.1]]), 3)}
MID = (1e-80, 1e-3, 1e3, 1e80)  # the matrix brushes' force follows s**3: beyond 1e+-100 it leaves float64


def _kelvinlet(brush):
    """Law: lengths times s, the grab's force times s**2, the matrix brushes' times s**3 (rotated along)."""
    def f(V, F, g):
        force, power = _BRUSH[brush]
        if brush == "pinch":
            force = g.R @ force @ g.R.T
        elif brush != "scale":
            force = force @ g.R.T
        return op.kelvinlet(V, g.point(np.array([0.1, 0.2, -0.1])), force * g.s**power, 0.3 * g.s, brush)
    return f


QUADS = ("perturbed_grid",)
DISK = ("perturbed_grid",)
ONCE = ("perturbed_grid",)  # no mesh: the same problem on every mesh, so run it once

OPERATORS = {
    "gaussian_curvature": Law(lambda V, F, g: op.gaussian_curvature(V, F), 0, "same"),
    "mass_matrix voronoi": Law(lambda V, F, g: op.mass_matrix(V, F), 2, "same"),
    "mass_matrix barycentric": Law(lambda V, F, g: op.mass_matrix(V, F, "barycentric"), 2, "same"),
    "cotangent_laplacian": Law(lambda V, F, g: op.cotangent_laplacian(V, F), 0, "same"),
    "laplacian_from_gradient": Law(lambda V, F, g: op.laplacian_from_gradient(V, F), 0, "same"),
    "mean_curvature": Law(lambda V, F, g: op.mean_curvature(V, F), -1, "same"),
    "mean_curvature_normal": Law(lambda V, F, g: op.mean_curvature_normal(V, F), -1, "rotate"),
    "principal_curvature": Law(_principal, -1, "principal"),
    "gradient": Law(_gradient, -1, "gradient"),
    "mean_curvature_flow": Law(_flow, 1, "position"),
    "exact_geodesic": Law(_geodesic, 1, "same"),
    "face_areas": Law(lambda V, F, g: op.face_areas(V, F), 2, "same"),
    "face_normals": Law(lambda V, F, g: op.face_normals(V, F), 0, "rotate"),
    "face_barycenters": Law(lambda V, F, g: op.face_barycenters(V, F), 1, "position"),
    "vertex_normals": Law(lambda V, F, g: op.vertex_normals(V, F), 0, "rotate"),
    "vertex_normals area": Law(lambda V, F, g: op.vertex_normals(V, F, "area"), 0, "rotate"),
    "average_edge_length": Law(lambda V, F, g: op.average_edge_length(V, F), 1, "same"),
    # chapters 0 and 2
    "boundary_facets": Law(_boundary_facets, None, "equal"),
    "boundary_loop": Law(_boundary_loop, None, "equal"),
    "min_quad_with_fixed": Law(_min_quad_with_fixed, 1, "same", ONCE),
    "quadratic_program": Law(_quadratic_program, 1, "same", ONCE),
    "eigen_decomposition": Law(lambda V, F, g: op.eigen_decomposition(V, F, 4), (-2, -1), "eigen"),
    # chapter 3
    "harmonic positions k=2": Law(_harmonic_positions, 1, "position"),
    "harmonic values": Law(_harmonic_values, 1, "same"),
    "ARAP": Law(_arap, 1, "position"),
    # chapter 4
    "harmonic_parametrization": Law(lambda V, F, g: op.harmonic_parametrization(V, F), 0, "same", DISK),
    "lscm": Law(_lscm, 1, "same", DISK),
    "arap_parametrization": Law(_arap_parametrization, 1, "same", DISK),
    "uv_distortion angle": Law(_distortion("angle"), 0, "same", DISK),
    "uv_distortion area": Law(_distortion("area"), 0, "same", DISK),
    "uv_distortion isometric": Law(_distortion("isometric"), 0, "same", DISK),
    "quad_planarity": Law(lambda V, F, g: op.quad_planarity(V, _quads(F)), 0, "same", QUADS),
    "planarize_quad_mesh": Law(lambda V, F, g: op.planarize_quad_mesh(V, _quads(F), 5, 1e-9), 1, "position", QUADS),
    # chapters 5 and 6
    "ambient_occlusion": Law(_ambient_occlusion, 0, "statistic", ("bumpy.off",), AO_TOLERANCE),
    "irregular_vertices": Law(_irregular_vertices(False), None, "equal"),
    "irregular_vertices quads": Law(_irregular_vertices(True), None, "equal"),
    "internal_angles": Law(lambda V, F, g: op.internal_angles(V, F), 0, "same"),
    "upsample": Law(lambda V, F, g: op.upsample(V, F, 2), 1, "mesh"),
    "loop_subdivision": Law(lambda V, F, g: op.loop_subdivision(V, F, 2), 1, "mesh"),
    "smooth_function laplacian": Law(_smooth("laplacian"), 1, "same", scales=NEAR),
    "smooth_function hessian": Law(_smooth("hessian"), 1, "same", scales=NEAR),
    "smooth_function curved_hessian": Law(_smooth("curved_hessian"), 1, "same", scales=NEAR),
    "isolines": Law(_isolines, 1, "mesh"),
    "tet_grid": Law(_tet_grid, 1, "box", ONCE),
    "marching_tets": Law(_marching_tets, 1, "mesh", ONCE),
    # chapter 8
    "triangulate": Law(_triangulate, 0, "mesh unmoved", ONCE),
    "tetrahedralize": Law(_tetrahedralize, 1, "mesh", ONCE),
    "winding_number": Law(_winding_number, 0, "same"),
    # chapter 7
    "rigid_skinning": Law(_skin("rigid_skinning"), 1, "position"),
    "linear_blend_skinning": Law(_skin("linear_blend_skinning"), 1, "position"),
    "DirectDeltaMush": Law(_skin("ddm"), 1, "position"),
    # chapter 8b. Rotated, a mesh's edge-length and quadric ties break differently, so decimation's
    # collapses may differ (exact under powers of two: tests/test_decimate_distance_booleans.py); its
    # result is compared by Hausdorff distance over the size (a wrong law gives errors of order 1)
    "decimate": Law(_decimate("shortest_edge"), 1, "surface", (), 0.1),
    "decimate qslim": Law(_decimate("qslim"), 1, "surface", (), 0.1),
    "signed_distance": Law(_signed_distance("winding"), 1, "distance"),
    "signed_distance pseudonormal": Law(_signed_distance("pseudonormal"), 1, "distance", CLOSED),
    "marching_cubes": Law(_marching_cubes, 1, "box", ONCE),
    "mesh_boolean": Law(_mesh_boolean, 1, "surface", CLOSED, 1e-9),
    # issue 21: C++ tutorial sections 201, 806 and 709
    "corner_normals": Law(lambda V, F, g: op.corner_normals(V, F), 0, "rotate"),
    "corner_normals 180": Law(lambda V, F, g: op.corner_normals(V, F, 180), 0, "rotate"),
    # libigl cannot factor the perturbed grid's own cotangent Laplacian; its intrinsic Delaunay one
    # flips nearly cocircular edges of bumpy.off differently on rotated copies (0.5%): one mesh each
    "HeatGeodesic": Law(lambda V, F, g: op.HeatGeodesic(V, F).distance([0, 7]), 1, "same", ("bumpy.off",)),
    "HeatGeodesic t": Law(lambda V, F, g: op.HeatGeodesic(V, F, t=0.01 * g.s**2).distance(3), 1, "same",
                          ("bumpy.off",)),
    "HeatGeodesic intrinsic_delaunay": Law(
        lambda V, F, g: op.HeatGeodesic(V, F, intrinsic_delaunay=True).distance([0, 7]), 1, "same", DISK),
    "slim": Law(_slim, 1, "same", DISK),
    # the C++ tutorial's 403, 404, 407, 409 (issue 21); measured worst: 2.2e-13 (biharmonic_coordinates)
    "bounded_biharmonic_weights": Law(_bbw, 0, "same", DISK),
    "dual_quaternion_skinning": Law(_skin("dual_quaternion_skinning"), 1, "position"),
    "biharmonic_coordinates": Law(_biharmonic_coordinates, 0, "same", ONCE),
    "kelvinlet grab": Law(_kelvinlet("grab"), 1, "position"),
    "kelvinlet twist": Law(_kelvinlet("twist"), 1, "position", scales=MID),
    "kelvinlet scale": Law(_kelvinlet("scale"), 1, "position", scales=MID),
    "kelvinlet pinch": Law(_kelvinlet("pinch"), 1, "position", scales=MID),
}

# Largest relative error allowed. Measured worst case over these meshes, scales and operators:
# 1.2e-12 (harmonic, k = 2, on bumpy.off at 1e150; its system squares the Laplacian's condition
# number), then 1.8e-13 (DirectDeltaMush); the chapter-1 operators 8.1e-14 (mean_curvature_normal).
# Before the scaling, results at 1e-80 and 1e80 were NaN, inf or 100 % wrong.
TOLERANCE = 1e-11


def relative_error(got, expected):
    if sp.issparse(expected):
        return abs(sp.csr_matrix(got) - expected).max() / abs(expected).max()
    got, expected = np.asarray(got, float), np.asarray(expected, float)
    assert got.shape == expected.shape
    return np.abs(got - expected).max() / np.abs(expected).max()


def _same(got, ref, power, g):
    assert np.all(np.isfinite(got.data if sp.issparse(got) else got))
    return relative_error(got, ref * g.s ** power)


def _rotate(got, ref, power, g):
    assert np.all(np.isfinite(got))
    return relative_error(got, ref @ g.R.T * g.s ** power)


def _position(got, ref, power, g):
    assert np.all(np.isfinite(got))
    return relative_error(got, g.point(ref))


def _principal_error(got, ref, power, g):
    k1, k2, d1, d2, bad = got
    np.testing.assert_array_equal(bad, ref[4])
    good = np.setdiff1d(np.arange(len(k1)), bad)
    # directions are defined up to sign, and only where the curvatures differ
    distinct = good[np.abs(ref[0] - ref[1])[good] > 1e-3 * np.abs(ref[0]).max()]
    return max(relative_error(k1, ref[0] / g.s), relative_error(k2, ref[1] / g.s),
               np.max(1 - np.abs(np.einsum("ij,ij->i", d1[distinct], ref[2][distinct] @ g.R.T))),
               np.max(1 - np.abs(np.einsum("ij,ij->i", d2[distinct], ref[3][distinct] @ g.R.T))))


def _gradient_error(got, ref, power, g):
    G, grad = got
    assert G.shape == ref[0].shape
    return relative_error(grad, ref[1] @ g.R.T / g.s)  # the gradient of the same u, rotated, over s


def _eigen(got, ref, power, g):
    """Eigenvalues over s**2; M-orthonormal eigenvectors over s (M grows by s**2).

    An eigenvector is defined up to sign, and for a (nearly) repeated eigenvalue only the
    eigenspace is (bumpy.off is close to a sphere: its eigenvalues 2 to 4 agree to 1e-8). So
    for each cluster of eigenvalues (relative gap below 1e-6) the reference vectors, over s,
    are fitted in the span of the copy's: U0 / s = U C. The fit must be exact and C
    orthogonal (both bases M-orthonormal), which a wrong scaling of U would break.
    """
    (lam, U), (lam0, U0) = got, ref
    assert np.isfinite(U).all()
    U0 = U0 / g.s
    cut = np.flatnonzero(np.diff(lam0) > 1e-6 * np.abs(lam0).max()) + 1
    errors = [relative_error(lam, lam0 / g.s**2)]
    for c in np.split(np.arange(len(lam0)), cut):
        C = np.linalg.lstsq(U[:, c], U0[:, c], rcond=None)[0]
        errors.append(np.abs(U[:, c] @ C - U0[:, c]).max() / np.abs(U0[:, c]).max())
        errors.append(np.abs(C.T @ C - np.eye(len(c))).max())
    return max(errors)


def _equal(got, ref, power, g):
    return 0.0 if np.array_equal(got, ref) else np.inf


def _statistic(got, ref, power, g):
    """Monte Carlo estimates: the relative difference of the means; and the per-vertex differences' root mean
    square at most twice that of two independent binomial estimates with AO_SAMPLES rays each (measured: 0.4
    times it; libigl's rays vary less), else the error is the tolerance (fails)."""
    expected = ref * g.s**power
    assert np.all(np.isfinite(got))
    spread = np.sqrt(2 * np.mean(ref * (1 - ref)) / AO_SAMPLES)
    rms = np.sqrt(np.mean((got - expected) ** 2))
    return max(abs(got.mean() - expected.mean()) / abs(expected).mean(), AO_TOLERANCE * (rms > 2 * spread))


def _mesh(got, ref, power, g, move=True):
    """(points, index arrays...): the index arrays exactly equal, the points moved (or only scaled)."""
    if len(got) != len(ref) or not all(np.array_equal(a, b) for a, b in zip(got[1:], ref[1:])):
        return np.inf
    return _position(got[0], ref[0], power, g) if move else _same(got[0], ref[0], power, g)


def _box(got, ref, power, g):
    """tet_grid: the same tetrahedra, the points translated by t and scaled by s (no rotation)."""
    if not np.array_equal(got[1], ref[1]):
        return np.inf
    return relative_error(got[0], (ref[0] + g.t) * g.s)


COMPARE = {"same": _same, "rotate": _rotate, "position": _position, "principal": _principal_error,
           "gradient": _gradient_error, "eigen": _eigen, "equal": _equal, "statistic": _statistic,
           "mesh": _mesh, "mesh unmoved": functools.partial(_mesh, move=False), "box": _box}
COMPARE.update(surface=_surface, distance=_distance)


@functools.lru_cache(maxsize=None)
def _case(mesh):
    """The mesh at unit size, the references (on it, untransformed) and the transformed copies."""
    V, F = MESHES[mesh]()
    V = V / np.abs(V).max()
    reference = {name: law.f(V, F, IDENTITY) for name, law in OPERATORS.items()
                 if mesh in (law.meshes or MESHES)}
    copies = []
    for i, s in enumerate(SCALES + list(NEAR)):
        R = rotation(i)
        t = np.array([0.3, -1.2, 2.0]) * (i + 1) / len(SCALES)  # up to twice the mesh's size
        g = Similarity(s, R, t, i + 1)
        copies.append((g, g.point(V)))
    return V, F, reference, copies


# laws whose every-scale check takes many seconds (CGAL on every copy): make test only
SLOW_LAWS = {"mesh_boolean"}


@pytest.mark.parametrize("mesh, name", [pytest.param(mesh, name, marks=[pytest.mark.slow] if name in SLOW_LAWS else [])
                                        for mesh in sorted(MESHES) for name, law in OPERATORS.items()
                                        if mesh in (law.meshes or MESHES)])
def test_operator_obeys_its_invariance_at_every_scale(mesh, name):
    V, F, reference, copies = _case(mesh)
    law = OPERATORS[name]
    errors = {}
    for g, W in copies:
        if g.s not in (law.scales or SCALES):
            continue
        errors[g.s] = COMPARE[law.kind](law.f(W, F, g), reference[name], law.power, g)
    print(f"{mesh} {name}: " + " ".join(f"{s:.0e}:{e:.1e}" for s, e in errors.items()))
    assert max(errors.values()) < (law.tolerance or TOLERANCE), errors


WRONG = {"same": lambda law: ("same", law.power + 1), "rotate": lambda law: ("same", law.power),
         "position": lambda law: ("same", 1), "eigen": lambda law: ("eigen", (0, 0)),
         "statistic": lambda law: ("statistic", law.power + 1), "mesh": lambda law: ("mesh unmoved", 1),
         "box": lambda law: ("mesh unmoved", 1)}


@pytest.mark.parametrize("mesh, name", [(mesh, name) for mesh, name in
                                        [("perturbed_grid", n) for n in OPERATORS] + [("bumpy.off", "ARAP"), ("bumpy.off", "ambient_occlusion")]
                                        if OPERATORS[name].kind in WRONG and mesh in (OPERATORS[name].meshes or MESHES)])
def test_a_wrong_law_would_fail(mesh, name):
    """The checks are not vacuous: at s = 1e3 the law with the next power of s (or no rotation, or no move) fails."""
    V, F, reference, copies = _case(mesh)
    law = OPERATORS[name]
    g, W = copies[SCALES.index(1e3)]
    kind, power = WRONG[law.kind](law)
    if kind == "eigen":  # eigenvectors not divided by s: the fitted C is then s times orthogonal
        err = _eigen(law.f(W, F, g), (reference[name][0], reference[name][1] * g.s), None, g)
    else:
        err = COMPARE[kind](law.f(W, F, g), reference[name], power, g)
    assert err > 1e-3, err


def test_every_operator_is_in_the_property_table():
    """A new operator must say how it transforms (add it to OPERATORS above)."""
    covered = {name.split()[0] for name in OPERATORS}
    exported = set(op.__all__) - {"PrincipalCurvature", "Isolines", "face_vectors"}
    assert exported - covered == set()


def test_reference_values_are_what_the_operators_give_at_unit_scale():
    """The references are the operators' usual answers, not artefacts of the scaling (a cross-check)."""
    V, F = bumpy()
    assert op.gaussian_curvature(V, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)
    for s in (1e-150, 1e150):
        W = V * s
        assert op.gaussian_curvature(W, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)
        assert op.mass_matrix(W, F).diagonal().sum() == pytest.approx(op.face_areas(V, F).sum() * s**2, rel=1e-12)
        L = op.cotangent_laplacian(W, F)
        assert np.abs(L @ np.ones(len(V))).max() < 1e-12 * abs(L).max()


# --- the scaling mechanism ---------------------------------------------------

def test_normalize_divides_by_a_power_of_two_exactly():
    V, F = bumpy()
    for s in (2.0**-400, 1.0, 3e140):
        U, e = _validate.normalize(V * s)
        assert 0.5 <= np.abs(U).max() < 1
        np.testing.assert_array_equal(np.ldexp(U, e), V * s)  # exact: no digit changed


def test_rescaled_results_equal_the_unit_scale_results_times_a_power_of_two():
    """For s a power of two the scaling is exact, so the results are equal to the last bit."""
    V, F = bumpy()
    s = 2.0**300
    np.testing.assert_array_equal(op.mean_curvature(V * s, F), op.mean_curvature(V, F) / s)
    np.testing.assert_array_equal(op.face_areas(V / s, F), op.face_areas(V, F) / s**2)
    np.testing.assert_array_equal(op.exact_geodesic(V * s, F, 3), op.exact_geodesic(V, F, 3) * s)


def test_a_result_beyond_float64_raises_instead_of_returning_inf():
    V, F = _meshes.icosphere(1)
    with pytest.raises(ValueError, match=r"mass_matrix does not fit in float64.*1e3[01]\d"):
        op.mass_matrix(V * 1e155, F)
    with pytest.raises(ValueError, match=r"face_areas does not fit in float64"):
        op.face_areas(V * 1e-155, F)
    assert op.gaussian_curvature(V * 1e300, F).sum() == pytest.approx(4 * np.pi)  # an angle always fits


def test_the_decorator_keeps_the_signature_and_the_docstring():
    import inspect
    assert list(inspect.signature(op.mean_curvature).parameters) == ["V", "F"]
    assert "Signed mean curvature" in op.mean_curvature.__doc__


# --- needle triangles --------------------------------------------------------

def needle_fan(height, x=0.5):
    """A closed fan around the apex P = (x, height, 0) of the thin triangle (0, 1, P)."""
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, -0.3], [0, 1, -0.3], [x, height, 0], [0.5, 0.5, -1]], float)
    F = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [1, 0, 5], [2, 1, 5], [3, 2, 5], [0, 3, 5]])
    return V, F


def test_libigl_cotangents_break_on_a_needle_1e_9_high():
    """The measurement behind the threshold: NaN at 1e-9, digits lost long before, right at 1e-6."""
    import igl
    V, F = needle_fan(1e-9)
    assert not np.isfinite(igl.cotmatrix(V, F).data).all()  # what libigl gives on its own
    for height, worst in ((1e-6, 1e-4), (1e-7, 1e-2)):
        V, F = needle_fan(height)
        err = relative_error(igl.cotmatrix(V, F).toarray(), _meshes.exact_cotangent_laplacian(V, F))
        assert err < worst
    V, F = needle_fan(1e-7)
    assert relative_error(igl.cotmatrix(V, F).toarray(), _meshes.exact_cotangent_laplacian(V, F)) > 1e-5


@pytest.mark.parametrize("operator", ["cotangent_laplacian", "mean_curvature", "mean_curvature_normal",
                                      "mean_curvature_flow"])
@pytest.mark.parametrize("height", [1e-9, 5e-7])
def test_cotangent_operators_refuse_a_needle(operator, height):
    V, F = needle_fan(height)
    with pytest.raises(ValueError, match=r"F\[0\] = \[0, 1, 4\].*too thin|too thin.*F\[0\]") as e:
        getattr(op, operator)(V, F)
    assert operator in str(e.value) and "1e-06" in str(e.value)


def _needle_disk(height):
    V, F = needle_fan(height)
    return V[:5], F[:4]  # the fan around the apex only: a disk, the needle F[0] = [0, 1, 4] inside it


NEEDLE_OPERATORS = {
    "harmonic": lambda V, F: op.harmonic(V, F, [0, 1, 2, 3], [0.0, 1.0, 0.0, 1.0]),
    "eigen_decomposition": lambda V, F: op.eigen_decomposition(V, F, 2),
    "ARAP": lambda V, F: op.ARAP(V, F, [0, 1, 2]),
    "DirectDeltaMush": lambda V, F: op.DirectDeltaMush(V, F, np.ones((len(V), 1))),
    "harmonic_parametrization": lambda V, F: op.harmonic_parametrization(*_needle_disk(V[4, 1])),
    "lscm": lambda V, F: op.lscm(*_needle_disk(V[4, 1]), [0, 2], [[0.0, 0.0], [1.0, 1.0]]),
    "arap_parametrization": lambda V, F: op.arap_parametrization(*_needle_disk(V[4, 1]), V[:5, :2]),
}


@pytest.mark.parametrize("operator", list(NEEDLE_OPERATORS))
def test_the_other_cotangent_operators_refuse_a_needle_too(operator):
    V, F = needle_fan(5e-7)
    with pytest.raises(ValueError, match=r"too thin.*F\[0\] = \[0, 1, 4\]") as e:
        NEEDLE_OPERATORS[operator](V, F)
    assert operator in str(e.value)
    NEEDLE_OPERATORS[operator](*needle_fan(2e-6))  # just above the threshold: no error


def test_cotangent_operators_accept_a_triangle_just_above_the_threshold():
    V, F = needle_fan(2e-6)  # relative height 2e-6 over the longest edge, 1
    L = op.cotangent_laplacian(V, F).toarray()
    assert relative_error(L, _meshes.exact_cotangent_laplacian(V, F)) < 1e-5
    assert np.isfinite(op.mean_curvature(V, F)).all()


@pytest.mark.parametrize("height", [1e-9, 1e-11])
def test_operators_without_cotangents_stay_finite_on_a_needle(height):
    """Angles, areas, normals, gradients, fitting and geodesics do not need the threshold (measured)."""
    V, F = needle_fan(height)
    assert op.gaussian_curvature(V, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)
    assert np.isfinite(op.mass_matrix(V, F).diagonal()).all()
    assert np.isfinite(op.vertex_normals(V, F)).all()
    assert np.isfinite(op.gradient(V, F).data).all()
    assert np.isfinite(op.principal_curvature(V, F).k1).all()
    assert np.isfinite(op.exact_geodesic(V, F, 0)).all()
    assert op.face_areas(V, F)[0] == pytest.approx(height / 2, rel=1e-6)
    angles = op.internal_angles(V, F)
    np.testing.assert_allclose(angles.sum(axis=1), np.pi, rtol=1e-12)
    assert angles[0, :2] == pytest.approx([2 * height, 2 * height], rel=1e-6)  # apex at x = 0.5: tan = 2 h


def test_zero_area_faces_raise_in_the_gradient_instead_of_giving_nan():
    V, F = _meshes.grid(2, 2)
    V[4] = [0.25, 0, 0]  # on the segment from V[0] to V[3]: the face [0, 3, 4] is flat
    for operator in (op.gradient, op.laplacian_from_gradient):
        with pytest.raises(ValueError, match=r"zero area.*F\[0\] = \[0, 3, 4\]"):
            operator(V, F)


def test_folded_faces_raise_in_vertex_normals_instead_of_giving_nan():
    Q, QF = _meshes.grid(1, 1)
    with pytest.raises(ValueError, match=r"vertex_normals.*row 0.*cancel out"):
        op.vertex_normals(Q, [QF[0], QF[1, ::-1]])


# --- parameter ranges ---------------------------------------------------------

V1, F1 = _meshes.icosphere(1)

RANGES = {
    "radius 2**31 (wraps in C)": (lambda: op.principal_curvature(V1, F1, radius=2**31), "radius", "2147483647"),
    "radius 2**40 (binding error)": (lambda: op.principal_curvature(V1, F1, radius=2**40), "radius", "C int"),
    "radius 1": (lambda: op.principal_curvature(V1, F1, radius=1), "radius", ">= 2"),
    "steps beyond memory": (lambda: op.mean_curvature_flow(V1, F1, steps=10**9), "steps", "4 GiB"),
    "steps negative": (lambda: op.mean_curvature_flow(V1, F1, steps=-1), "steps", ">= 0"),
    "dt underflows at the mesh's scale": (lambda: op.mean_curvature_flow(V1 * 1e150, F1, dt=1e-20), "dt", "float64"),
    "dt overflows at the mesh's scale": (lambda: op.mean_curvature_flow(V1 * 1e-150, F1, dt=1e10), "dt", "float64"),
    "dt zero": (lambda: op.mean_curvature_flow(V1, F1, dt=0.0), "dt", "> 0"),
    "dt NaN": (lambda: op.mean_curvature_flow(V1, F1, dt=math.nan), "dt", "finite"),
    "harmonic k beyond 5 (digits lost)": (lambda: op.harmonic(V1, F1, [0, 5], [0.0, 1.0], k=6), "k", "<= 5"),
    "harmonic k 0": (lambda: op.harmonic(V1, F1, [0, 5], [0.0, 1.0], k=0), "k", ">= 1"),
    "eigen_decomposition k = n": (lambda: op.eigen_decomposition(V1, F1, len(V1)), "k", "smaller than"),
    "DirectDeltaMush p too steep": (lambda: op.DirectDeltaMush(V1, F1, np.ones((len(V1), 1)), p=10**5),
                                    "p = 100000", "too steep"),
    "DirectDeltaMush lambda_ too steep": (lambda: op.DirectDeltaMush(V1, F1, np.ones((len(V1), 1)), lambda_=1e8),
                                          "lambda_", "too steep"),
    "DirectDeltaMush alpha": (lambda: op.DirectDeltaMush(V1, F1, np.ones((len(V1), 1)), alpha=1.5), "alpha", "between"),
    "arap_parametrization iterations 2**31": (
        lambda: op.arap_parametrization(*_meshes.disk(2), _meshes.disk(2)[0][:, :2], iterations=2**31),
        "iterations", "C int"),
    "planarize_quad_mesh iterations 2**31": (
        lambda: op.planarize_quad_mesh(_meshes.grid(2, 2)[0], _quads(_meshes.grid(2, 2)[1]), iterations=2**31),
        "iterations", "C int"),
    "planarize_quad_mesh tolerance 0": (
        lambda: op.planarize_quad_mesh(_meshes.grid(2, 2)[0], _quads(_meshes.grid(2, 2)[1]), tolerance=0.0),
        "tolerance", "> 0"),
    "quadratic_program max_iterations 0": (
        lambda: op.quadratic_program(np.eye(2), None, [], [], 0.0, 1.0, max_iterations=0), "max_iterations", ">= 1"),
    "ARAP handles beyond float64 at the mesh's scale": (
        lambda: op.ARAP(V1 * 1e-200, F1, [0]).solve([[1e200, 0.0, 0.0]]), "handle_positions", "float64"),
    "ambient_occlusion samples 2**31": (lambda: op.ambient_occlusion(V1, F1, samples=2**31), "samples", "<= 1048576"),
    "upsample levels beyond memory": (lambda: op.upsample(V1, F1, levels=12), "levels", "4 GiB"),
    "loop_subdivision levels beyond memory": (lambda: op.loop_subdivision(V1, F1, levels=12), "levels", "4 GiB"),
    "loop_subdivision levels negative": (lambda: op.loop_subdivision(V1, F1, levels=-1), "levels", ">= 0"),
    "smooth_function alpha's weight at 1e150": (lambda: op.smooth_function(V1 * 1e150, F1, V1[:, 0], 0.5),
                                                "alpha", "float64"),
    "smooth_function alpha's weight at 1e-150": (lambda: op.smooth_function(V1 * 1e-150, F1, V1[:, 0], 0.5),
                                                 "alpha", "float64"),
    "tet_grid n beyond memory": (lambda: op.tet_grid(251), "n", "4 GiB"),
    "tet_grid box beyond float64": (lambda: op.tet_grid(2, [-1e308] * 3, [1e308] * 3), "upper - lower", "finite"),
    "skinning beyond float64": (
        lambda: op.linear_blend_skinning(V1 * 1e200, np.ones((len(V1), 1)),
                                         [np.hstack([np.eye(3) * 1e200, np.zeros((3, 1))])]),
        "linear_blend_skinning", "NaN or inf"),
}


@pytest.mark.parametrize("name", list(RANGES))
def test_out_of_range_parameters_raise_naming_the_argument(name):
    call, argument, words = RANGES[name]
    with pytest.raises(ValueError) as e:
        call()
    assert argument in str(e.value) and words in str(e.value), str(e.value)


def test_largest_accepted_radius_and_a_large_dt_work():
    pc = op.principal_curvature(V1, F1, radius=2**31 - 1)  # every vertex's neighbourhood is the whole mesh
    np.testing.assert_array_equal(pc.k1, op.principal_curvature(V1, F1, radius=10).k1)
    frames = op.mean_curvature_flow(V1, F1, steps=1, dt=1e100)  # collapses to a point, finitely
    assert np.isfinite(frames[1]).all() and np.ptp(frames[1], axis=0).max() < 1e-50


def test_a_rest_pose_at_the_smallest_scale_gives_zero_energies_instead_of_raising():
    """Rounding noise of a zero energy (or eigenvalue) underflows below 1e-308 there: allowed, not an error."""
    for s in (1e-150, 1e150):
        V, F = V1 * s, F1
        b = np.arange(0, len(V), 7)
        arap = op.ARAP(V, F, b)
        np.testing.assert_allclose(arap.solve(V[b], iterations=2), V, rtol=0, atol=1e-12 * s)
        assert np.abs(arap.energies).max() <= 1e-12 * s**2
        lam, U = op.eigen_decomposition(V, F, 4)
        assert abs(lam[0]) <= 1e-12 * lam[1] and lam[1] == pytest.approx(2 / s**2, rel=0.02)  # sphere: 2/r^2


def test_direct_delta_mush_keeps_its_results_where_the_old_expansion_converged():
    """The fit check only refuses expansions that miss; p = 100 still works (at degree 1024) and matches LU."""
    V, F = _meshes.icosphere(1)
    W = _weights(len(V))
    ddm = op.DirectDeltaMush(V, F, W, p=100)
    import igl
    L = igl.cotmatrix(V, F)
    A = (sp.identity(len(V)) + 3.0 * sp.diags(1 / L.diagonal()) @ L).tocsc()
    P = V.copy()
    for _ in range(100):
        P = sp.linalg.spsolve(A, P)
    np.testing.assert_allclose(ddm._P, P / 2.0**_validate.exponent(V), atol=1e-9)

