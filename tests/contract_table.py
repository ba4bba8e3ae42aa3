"""The contract table: one entry per exported callable of igltut (see tests/test_contract.py).

How to add an entry for a new operator (one short line in ``TABLE``)::

    "my_operator": E(op.my_operator, lambda m, d: (m.V, m.F, d.count("k", 1, 50, 3)), "(n,)f"),

- the first argument is the callable itself (its parameter names are the
  names an error message may mention);
- the lambda builds its arguments from ``m`` (a :class:`Mesh`: ``m.V``,
  ``m.F``, ``m.n``, ``m.m`` and per-vertex helpers ``m.values``, ``m.uv``,
  ``m.ids``, ``m.W``, ``m.T``) and ``d`` (a :class:`Draw`: ``d.count``,
  ``d.real``, ``d.choice`` give the documented default in plain runs, and in
  the property runs values at and beyond the documented range, of wrong
  types too). Return a tuple of positional arguments, or ``(args, kwargs)``
  via :func:`kw`;
- the third argument is the documented result (see :func:`check_result`):
  ``"(n,)f"`` an (n,) float64 array, ``"(m,3)i"`` int64, ``"(n,)b"`` bool,
  ``"sp(n,n)"`` a sparse float64 matrix, ``"(*,3)f"`` any number of rows,
  ``"[(n,3)f]"`` a list of them, a tuple of specs for a tuple result, and
  ``None`` for no check beyond "finite";
- keywords: ``mesh="disk"`` (a grid disk, not the default closed
  octahedron), ``"quads"`` or ``"tets"``; ``loose=`` what a vertex in no
  face gives (see ``LOOSE`` in tests/test_contract.py: ``"refuse"``, a
  number, ``"nan"``, ``"stays"`` for positions, ``"keep"`` when the other
  rows are unchanged and that row is not checked); ``nonfinite=True`` when
  inf/NaN are documented values (unreachable geodesic targets);
  ``also=(RuntimeError,)`` for documented errors outside the ValueError family.
"""

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

import igltut
import igltut.operators as op
from igltut.viewer import Subplot, Viewer, describe_options, gen_checkers, get_colors
from igltut.viewer.html import ScreenshotUnavailable


# -- the valid base meshes ---------------------------------------------------------------------
def octahedron():
    V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return V, F


def grid_disk(k=3):
    x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
    V = np.c_[x.ravel(), y.ravel(), 0.1 * np.sin(3 * x.ravel() + 2 * y.ravel())]
    F = []
    for i in range(k - 1):
        for j in range(k - 1):
            a, b, c, e = i * k + j, i * k + j + 1, (i + 1) * k + j, (i + 1) * k + j + 1
            F += [[a, b, e], [a, e, c]]
    return V, np.array(F)


def quad_grid():
    V, _ = grid_disk(3)
    Q = np.array([[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]])
    return V + np.array([0, 0, 0.05]) * (np.arange(9) % 2)[:, None], Q


BASES = {"closed": octahedron, "disk": grid_disk, "quads": quad_grid,
         "tets": lambda: op.tet_grid(1)}


@dataclass
class Mesh:
    """What an entry's lambda sees: the mesh as given (maybe hostile) and helpers sized to it."""
    V: object
    F: object
    n: int
    m: int
    extra: dict = field(default_factory=dict)
    base: tuple = None  # the undamaged mesh it came from

    def __post_init__(self):
        if self.base is None:
            self.base = BASES["closed"]()

    @property
    def Vf(self):  # float64 positions for the helpers (V may be a list or int32)
        return np.asarray(self.V, dtype=float).reshape(-1, 3) if np.size(self.V) else np.zeros((0, 3))

    @property
    def values(self):
        """(n,) a smooth function of the position."""
        V = self.Vf
        with np.errstate(invalid="ignore"):
            return np.nan_to_num(np.sin(3 * V[:, 0]))

    @property
    def uv(self):
        V = self.Vf
        return V[:, :2].copy()

    @property
    def ids(self):
        return [0, 1] if self.n > 1 else [0]

    @property
    def W(self):
        """(n, 2) skinning weights summing to one."""
        t = 0.5 + 0.5 * self.values
        return np.c_[t, 1 - t]

    @property
    def T(self):
        """(2, 3, 4) one pose: the identity and a shifted rotation."""
        R = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
        return np.stack([np.c_[np.eye(3), np.zeros(3)], np.c_[R, [0.1, 0, 0]]])


def mesh_of(kind, V=None, F=None):
    base = BASES[kind]()
    if V is None:
        V, F = base
    return Mesh(V, F, int(np.shape(V)[0]) if np.ndim(V) else 0, int(np.shape(F)[0]) if np.ndim(F) else 0,
                base=base if kind in ("closed", "disk") else BASES["closed"]())


class Draw:
    """Numeric arguments: the default (plain runs), or picked by a stream of small integers that
    hypothesis draws in the parent process (0 picks the default, so failures shrink towards it)."""

    def __init__(self, stream=None):
        self.stream = list(stream or [])

    def _pick(self, name, default, edges, junk):
        if not self.stream:
            return default
        i = self.stream.pop(0)
        options = [default, *edges, *junk]
        return default if i % 2 == 0 else options[(i // 2) % len(options)]

    def count(self, name, lo, hi, default, run_hi=None):
        """An integer argument documented in lo..hi; ``run_hi`` caps the valid values tried (run time)."""
        top = hi if run_hi is None else run_hi
        edges = [lo, lo - 1, top] + ([hi + 1] if hi is not None else [2**63])
        return self._pick(name, default, edges, [1.5, True, "3", None, -(2**63), np.int32(lo)])

    def real(self, name, lo, hi, default, open_=False):
        """A real argument documented in lo..hi (open interval with ``open_``); inf for no bound."""
        edges = [x for x in (lo, hi) if math.isfinite(x)] + [np.nextafter(lo, -np.inf) if math.isfinite(lo) else -1e308,
                                                               np.inf, -np.inf, np.nan, 1e-300, 1e300]
        return self._pick(name, default, edges, [True, "1", None, [default], np.float32(default)])

    def choice(self, name, options, default):
        return self._pick(name, default, list(options), ["", None, 1, default.upper() if isinstance(default, str) else 0])


@dataclass
class Entry:
    target: object            # the callable (its parameter names may appear in errors)
    build: object             # (m, d) -> args tuple, or kw(args, kwargs)
    out: object = None        # the documented result, see check_result
    mesh: str = "closed"
    loose: object = "keep"    # what a vertex in no face gives (see tests/test_contract.py)
    nonfinite: bool = False   # inf / NaN are documented values
    also: tuple = ()          # documented errors outside the ValueError family
    slow: bool = False        # calls that take seconds: fewer examples


E = Entry


class kw(tuple):
    """``kw(args, kwargs)``: what an entry's lambda returns to pass keywords."""
    def __new__(cls, args, kwargs):
        return super().__new__(cls, (tuple(args), dict(kwargs)))


def call(entry, m, d):
    built = entry.build(m, d)
    args, kwargs = built if isinstance(built, kw) else (built, {})
    return entry.target(*args, **kwargs)


# The objects whose methods are tried are built from the undamaged mesh (``m.base``): the
# damaged one is for the constructors' own entries; the methods get the damaged arguments.
def _arap(m, d):
    V, F = m.base
    return op.ARAP(V, F, [0, 1])


def _ddm(m, d):
    V, F = m.base
    return op.DirectDeltaMush(V, F, mesh_of("closed", V, F).W, p=5)


def _viewer(m=None):
    v = Viewer()
    if m is not None:
        v.add_mesh(*m.base)
    return v


def _grid(m):
    V, F = m.base
    s = igltut.subplot(V, F, s=[1, 2, 0])
    igltut.subplot(V, F, s=[1, 2, 1], data=s)
    return s


def heat_distance(V, F, intrinsic_delaunay=False):
    """HeatGeodesic's constructor, checked through what it is for: the distance from vertex 0."""
    return op.HeatGeodesic(V, F, intrinsic_delaunay=intrinsic_delaunay).distance([0])


def _heat(m, d):
    V, F = m.base
    return op.HeatGeodesic(V, F)


SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]], float)
SQUARE_SEGMENTS = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]])


def _sphere_grid(k=6):
    """A (k^3,) field of |x| - 0.6 on the lattice of [-1, 1]^3, x fastest (marching_cubes' order)."""
    x = np.linspace(-1, 1, k)
    G = np.stack(np.meshgrid(x, x, x, indexing="ij"), axis=-1).transpose(2, 1, 0, 3).reshape(-1, 3)
    return np.linalg.norm(G, axis=1) - 0.6, G, (k, k, k)


Q5 = (sp.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(5, 5)) + sp.eye(5) * 0.1).tocsc()
ok = "(n,)f"

TABLE = {
    # -- igltut: I/O (files live in the test's tmp folder, see tests/test_contract.py)
    "read_mesh": E(igltut.read_mesh, lambda m, d: (m.extra["off"],), ("(*,3)f", "(*,3)i")),
    "write_mesh": E(igltut.write_mesh, lambda m, d: (m.extra["dir"] / "w.off", m.V, m.F), None),
    "read_dmat": E(igltut.read_dmat, lambda m, d: (m.extra["dmat"],), None),
    "write_dmat": E(igltut.write_dmat, lambda m, d: (m.extra["dir"] / "w.dmat", m.values), None),
    "read_tgf": E(igltut.read_tgf, lambda m, d: (m.extra["tgf"],), None),
    "data_path": E(igltut.data_path, lambda m, d: (d.choice("name", ["bunny_small.off", "x.off"], "bunny_small.off"),), None),
    # -- igltut.operators: per-vertex and per-face quantities
    "gaussian_curvature": E(op.gaussian_curvature, lambda m, d: (m.V, m.F), ok, loose=2 * np.pi),
    "mass_matrix": E(op.mass_matrix, lambda m, d: (m.V, m.F, d.choice("kind", ["voronoi", "barycentric"], "voronoi")), "sp(n,n)", loose=0.0),
    "cotangent_laplacian": E(op.cotangent_laplacian, lambda m, d: (m.V, m.F), "sp(n,n)", loose=0.0),
    "mean_curvature": E(op.mean_curvature, lambda m, d: (m.V, m.F), ok, loose="nan"),
    "mean_curvature_normal": E(op.mean_curvature_normal, lambda m, d: (m.V, m.F), "(n,3)f", loose="nan"),
    "principal_curvature": E(op.principal_curvature, lambda m, d: (m.V, m.F, d.count("radius", 1, 100, 5, run_hi=10)), ("(n,3)f", "(n,3)f", "(n,)f", "(n,)f", "(*,)i"), loose=0.0),
    "gradient": E(op.gradient, lambda m, d: (m.V, m.F), "sp(3*m,n)", loose=0.0),
    "face_vectors": E(op.face_vectors, lambda m, d: (np.arange(3.0 * m.m),), "(m,3)f"),
    "laplacian_from_gradient": E(op.laplacian_from_gradient, lambda m, d: (m.V, m.F), "sp(n,n)", loose=0.0),
    "vertex_normals": E(op.vertex_normals, lambda m, d: (m.V, m.F, d.choice("weighting", ["angle", "area", "uniform"], "angle")), "(n,3)f", loose="nan"),
    "face_normals": E(op.face_normals, lambda m, d: (m.V, m.F), "(m,3)f"),
    "face_areas": E(op.face_areas, lambda m, d: (m.V, m.F), "(m,)f"),
    "face_barycenters": E(op.face_barycenters, lambda m, d: (m.V, m.F), "(m,3)f"),
    "internal_angles": E(op.internal_angles, lambda m, d: (m.V, m.F), "(m,3)f"),
    "average_edge_length": E(op.average_edge_length, lambda m, d: (m.V, m.F), "f"),
    "irregular_vertices": E(op.irregular_vertices, lambda m, d: (m.F,), "(*,)b"),
    "boundary_loop": E(op.boundary_loop, lambda m, d: (m.F,), None, mesh="disk"),
    "boundary_facets": E(op.boundary_facets, lambda m, d: (m.F,), "(*,2)i", mesh="disk"),
    "ambient_occlusion": E(op.ambient_occlusion, lambda m, d: (m.V, m.F, d.count("samples", 1, 2**20, 16, run_hi=64)), ok, loose="nan"),
    "exact_geodesic": E(op.exact_geodesic, lambda m, d: (m.V, m.F, [0]), ok, loose=np.inf, nonfinite=True),
    "eigen_decomposition": E(op.eigen_decomposition, lambda m, d: (m.V, m.F, d.count("k", 1, 10**9, 2, run_hi=4)), ("(*,)f", "(n,*)f"), loose="refuse"),
    "isolines": E(op.isolines, lambda m, d: (m.V, m.F, m.values, [d.real("values", -np.inf, np.inf, 0.1)]), ("(*,3)f", "(*,2)i", "(*,)i")),
    "smooth_function": E(op.smooth_function, lambda m, d: (m.V, m.F, m.values, d.real("alpha", 0, 1, 0.5, open_=True), d.choice("energy", ["laplacian", "hessian", "curved_hessian"], "laplacian")), ok, loose="refuse"),
    # -- subdivision, flows, deformation
    "upsample": E(op.upsample, lambda m, d: (m.V, m.F, d.count("levels", 0, 13, 1, run_hi=2)), ("(*,3)f", "(*,3)i"), loose="stays"),
    "loop_subdivision": E(op.loop_subdivision, lambda m, d: (m.V, m.F, d.count("levels", 0, 13, 1, run_hi=2)), ("(*,3)f", "(*,3)i"), loose="stays"),
    "mean_curvature_flow": E(op.mean_curvature_flow, lambda m, d: kw((m.V, m.F, d.count("steps", 0, 10**6, 2, run_hi=5), d.real("dt", 0, np.inf, 1e-3, open_=True)), {"kind": d.choice("kind", ["barycentric", "voronoi"], "barycentric")}), "[(n,3)f]", loose="stays"),
    "ARAP": E(op.ARAP, lambda m, d: (m.V, m.F, m.ids, d.choice("energy", ["spokes_and_rims", "spokes", "elements"], "spokes_and_rims")), None, loose="refuse"),
    "ARAP.solve": E(op.ARAP.solve, lambda m, d: (_arap(m, d), m.Vf[:2] + 0.1, None, d.count("iterations", 1, 10**6, 5, run_hi=10**6)), "(*,3)f"),
    "ARAP.energy": E(op.ARAP.energy, lambda m, d: (_arap(m, d), m.Vf * 1.1), "f"),
    "DirectDeltaMush": E(op.DirectDeltaMush, lambda m, d: (m.V, m.F, m.W, d.count("p", 1, 10**6, 5, run_hi=50), d.real("lambda_", 0, np.inf, 3.0, open_=True)), None, loose="refuse"),
    "DirectDeltaMush.deform": E(op.DirectDeltaMush.deform, lambda m, d: (_ddm(m, d), m.T), "(*,3)f"),
    "linear_blend_skinning": E(op.linear_blend_skinning, lambda m, d: (m.V, m.W, m.T), "(n,3)f"),
    "rigid_skinning": E(op.rigid_skinning, lambda m, d: (m.V, m.W, m.T), "(n,3)f"),
    "harmonic": E(op.harmonic, lambda m, d: (m.V, m.F, m.ids, [0.0, 1.0][:len(m.ids)], d.count("k", 1, 4, 1)), ok, mesh="disk", loose="refuse"),
    # -- parametrization and quads
    "harmonic_parametrization": E(op.harmonic_parametrization, lambda m, d: (m.V, m.F), "(n,2)f", mesh="disk", loose="refuse"),
    "lscm": E(op.lscm, lambda m, d: (m.V, m.F, [0, 8], [[0, 0], [1, 1]]), "(n,2)f", mesh="disk", loose="refuse"),
    "arap_parametrization": E(op.arap_parametrization, lambda m, d: (m.V, m.F, m.uv, d.count("iterations", 1, 10**9, 5, run_hi=10**9)), "(n,2)f", mesh="disk", loose="refuse"),
    "uv_distortion": E(op.uv_distortion, lambda m, d: (m.V, m.F, m.uv, d.choice("kind", ["angle", "area", "isometric"], "angle")), "(m,)f", mesh="disk", nonfinite=True),
    "planarize_quad_mesh": E(op.planarize_quad_mesh, lambda m, d: (m.V, m.F, d.count("iterations", 1, 10**9, 20, run_hi=10**9), d.real("tolerance", 0, np.inf, 1e-3, open_=True)), "(n,3)f", mesh="quads", loose="stays"),
    "quad_planarity": E(op.quad_planarity, lambda m, d: (m.V, m.F), "(m,)f", mesh="quads"),
    # -- quadratic problems (their own small inputs; the mesh only sets nothing)
    "min_quad_with_fixed": E(op.min_quad_with_fixed, lambda m, d: (Q5, np.ones(5), [0], [d.real("known_values", -np.inf, np.inf, 1.0)]), "(5,)f"),
    "quadratic_program": E(op.quadratic_program, lambda m, d: kw((Q5, -np.ones(5), [], [], d.real("lower", -np.inf, np.inf, 0.0), d.real("upper", -np.inf, np.inf, 1.0)), {"max_iterations": d.count("max_iterations", 1, 100_000, 200)}), "(5,)f", also=(RuntimeError,)),
    # -- volumes
    "tet_grid": E(op.tet_grid, lambda m, d: (d.count("n", 1, 250, 2, run_hi=4), m.Vf.min(axis=0) if m.n else None, m.Vf.max(axis=0) + 1 if m.n else None), ("(*,3)f", "(*,4)i")),
    "marching_tets": E(op.marching_tets, lambda m, d: (m.V, m.F, m.values, d.real("isovalue", -np.inf, np.inf, 0.0)), ("(*,3)f", "(*,3)i"), mesh="tets"),
    # -- the viewer
    "plot": E(igltut.plot, lambda m, d: kw((m.V, m.F), {"c": m.values, "return_plot": True}), None),
    "subplot": E(igltut.subplot, lambda m, d: kw((m.V, m.F), {"c": m.values, "s": [1, 1, 0]}), None),
    # ipywidgets' own interact, re-exported as meshplot does: its keyword defaults are its to check
    "interact": E(igltut.interact, lambda m, d: (lambda x=1: x,), None),
    "jupyter": E(igltut.jupyter, lambda m, d: (), None),
    "offline": E(igltut.offline, lambda m, d: (), None),
    "website": E(igltut.website, lambda m, d: (), None),
    "Viewer": E(Viewer, lambda m, d: (), None),
    "Viewer.add_mesh": E(Viewer.add_mesh, lambda m, d: kw((_viewer(), m.V, m.F), {"c": m.values, "uv": m.uv}), "i"),
    "Viewer.add_lines": E(Viewer.add_lines, lambda m, d: (_viewer(), m.V, m.V[::-1] if isinstance(m.V, np.ndarray) else m.V), "i"),
    "Viewer.add_edges": E(Viewer.add_edges, lambda m, d: (_viewer(), m.V, np.asarray(m.F)[:, :2] if np.ndim(m.F) == 2 else m.F), "i"),
    "Viewer.add_points": E(Viewer.add_points, lambda m, d: kw((_viewer(), m.V), {"c": m.values}), "i"),
    "Viewer.add_text": E(Viewer.add_text, lambda m, d: (_viewer(), m.V, [str(i) for i in range(m.n)]), "i"),
    "Viewer.update_object": E(Viewer.update_object, lambda m, d: kw((_viewer(m),), {"vertices": m.Vf * 2, "colors": m.values}), None),
    "Viewer.remove_object": E(Viewer.remove_object, lambda m, d: (_viewer(m), d.count("oid", 0, 0, 0)), None),
    "Viewer.reset": E(Viewer.reset, lambda m, d: (_viewer(m),), None),
    "Viewer.add_animation": E(Viewer.add_animation, lambda m, d: kw((_viewer(m),), {"vertices": [m.Vf, m.Vf * 2]}), None),
    "Viewer.on_click": E(Viewer.on_click, lambda m, d: (_viewer(m), lambda pick: None), None),
    "Viewer.hover_readout": E(Viewer.hover_readout, lambda m, d: (_viewer(m),), None),
    "Viewer.close": E(Viewer.close, lambda m, d: (_viewer(m),), None),
    "Viewer.set_camera": E(Viewer.set_camera, lambda m, d: (_viewer(m), [d.real("position", -np.inf, np.inf, 3.0), 0, 0]), None),
    "Viewer.frame": E(Viewer.frame, lambda m, d: (_viewer(m),), None),
    "Viewer.get_camera": E(Viewer.get_camera, lambda m, d: (_viewer(m),), None),
    "Viewer.summary": E(Viewer.summary, lambda m, d: (_viewer(m),), None),
    "Viewer.save": E(Viewer.save, lambda m, d: (_viewer(m), m.extra["dir"] / "v.html"), None),
    "Viewer.to_html": E(Viewer.to_html, lambda m, d: (_viewer(m), d.choice("imports", [True, False], True), True), None),
    "Viewer.screenshot": E(Viewer.screenshot, lambda m, d: (_viewer(m), m.extra["dir"] / "v.png"), None, also=(ScreenshotUnavailable,), slow=True),
    "Subplot": E(Subplot, lambda m, d: (d.count("rows", 1, 16, 1), d.count("cols", 1, 16, 2)), None),
    "Subplot.viewer": E(Subplot.viewer, lambda m, d: (_grid(m), d.count("index", 0, 1, 0)), None),
    "Subplot.check_index": E(Subplot.check_index, lambda m, d: (_grid(m), d.count("index", 0, 1, 1)), None),
    "Subplot.close": E(Subplot.close, lambda m, d: (_grid(m),), None),
    "Subplot.summary": E(Subplot.summary, lambda m, d: (_grid(m),), None),
    "Subplot.scenes": E(Subplot.scenes, lambda m, d: (_grid(m),), None),
    "Subplot.save": E(Subplot.save, lambda m, d: (_grid(m), m.extra["dir"] / "s.html"), None),
    "Subplot.screenshot": E(Subplot.screenshot, lambda m, d: (_grid(m), m.extra["dir"] / "s.png"), None, also=(ScreenshotUnavailable,), slow=True),
    "get_colors": E(get_colors, lambda m, d: (m.values, d.choice("colormap", ["viridis", "jet"], "viridis")), "(n,3)f"),
    "gen_checkers": E(gen_checkers, lambda m, d: (d.count("n_checkers_x", 1, 256, 4), d.count("n_checkers_y", 1, 256, 4)), "(256,256,3)f32"),
    "describe_options": E(describe_options, lambda m, d: (), None),
    "Subplot.add_animation": E(Subplot.add_animation, lambda m, d: (_grid(m), {(0, 0): {"vertices": [m.Vf, m.Vf * 2]}}, d.real("fps", 0, np.inf, 5, open_=True)), None),
    "Subplot.to_html": E(Subplot.to_html, lambda m, d: (_grid(m), True, d.choice("html_frame", [True, False], True)), None),
    # -- sections of the C++ tutorial (issues 21 and 22)
    "corner_normals": E(op.corner_normals, lambda m, d: (m.V, m.F, d.real("crease_angle", 0, 180, 20.0)), "(m,3,3)f"),
    "HeatGeodesic": E(heat_distance, lambda m, d: kw((m.V, m.F), {"intrinsic_delaunay": d.choice("intrinsic_delaunay", [False, True], False)}), ok, loose=np.inf, nonfinite=True),
    "HeatGeodesic.distance": E(op.HeatGeodesic.distance, lambda m, d: (_heat(m, d), [d.count("sources", 0, 5, 0)]), "(*,)f"),
    "slim": E(op.slim, lambda m, d: (m.V, m.F, m.uv, d.count("iterations", 1, 2**31 - 1, 2, run_hi=5), d.choice("energy", ["symmetric_dirichlet", "arap", "conformal"], "symmetric_dirichlet")), "(n,2)f", mesh="disk", loose="refuse"),
    "bounded_biharmonic_weights": E(op.bounded_biharmonic_weights, lambda m, d: kw((m.V, m.F, [0, 8], [[1.0, 0.0], [0.0, 1.0]]), {"tolerance": d.real("tolerance", 1e-12, 1e-2, 1e-6)}), "(n,2)f", mesh="disk"),
    "dual_quaternion_skinning": E(op.dual_quaternion_skinning, lambda m, d: (m.V, m.W, m.T), "(n,3)f"),
    "biharmonic_coordinates": E(op.biharmonic_coordinates, lambda m, d: (m.V, m.F, [0, 1, 2, 4]), "(n,4)f", mesh="tets"),
    "kelvinlet": E(op.kelvinlet, lambda m, d: kw((m.V, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], d.real("epsilon", 0, np.inf, 0.5, open_=True)), {"poisson_ratio": d.real("poisson_ratio", 0, 0.5, 0.4)}), "(n,3)f"),
    "triangulate": E(op.triangulate, lambda m, d: kw((SQUARE, SQUARE_SEGMENTS, [[0.5, 0.5]]), {"max_area": d.real("max_area", 0, np.inf, 0.05, open_=True), "min_angle": d.real("min_angle", 0, 33, 20.0, open_=True)}), ("(*,2)f", "(*,3)i")),
    "tetrahedralize": E(op.tetrahedralize, lambda m, d: kw((m.V, m.F), {"max_volume": d.real("max_volume", 0, np.inf, 0.5, open_=True)}), ("(*,3)f", "(*,4)i", "(*,3)i"), loose="refuse"),
    "winding_number": E(op.winding_number, lambda m, d: (m.V, m.F, [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]), "(2,)f"),
    "read_tet_mesh": E(igltut.read_tet_mesh, lambda m, d: (d.choice("path", [str(igltut.data_path("octopus-low.mesh")), m.extra["off"]], str(igltut.data_path("octopus-low.mesh"))),), ("(*,3)f", "(*,4)i", "(*,3)i")),
    "cut_away": E(igltut.cut_away, lambda m, d: (m.V, m.F, [1.0, 0.0, 0.0], d.real("offset", -np.inf, np.inf, 0.5)), None, mesh="tets"),
    "cut_away_frames": E(igltut.cut_away_frames, lambda m, d: kw((m.V, m.F), {"steps": d.count("steps", 2, 64, 4)}), None, mesh="tets"),
    "decimate": E(op.decimate, lambda m, d: (m.V, m.F, d.count("max_faces", 1, 2**31 - 1, 4), d.choice("method", ["shortest_edge", "qslim"], "shortest_edge")), ("(*,3)f", "(*,3)i")),
    "signed_distance": E(op.signed_distance, lambda m, d: ([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]], m.V, m.F, d.choice("sign", ["winding", "pseudonormal"], "winding")), ("(2,)f", "(2,3)f")),
    "marching_cubes": E(op.marching_cubes, lambda m, d: (*_sphere_grid(), d.real("isovalue", -np.inf, np.inf, 0.0)), ("(*,3)f", "(*,3)i")),
    "mesh_boolean": E(op.mesh_boolean, lambda m, d: (m.V, m.F, m.Vf + 0.3, m.F, d.choice("operation", ["union", "intersection", "difference", "xor"], "union")), ("(*,3)f", "(*,3)i"), slow=True),
}


# -- the documented result ---------------------------------------------------------------------
def _dims(spec, m):
    out = []
    for tok in spec.split(","):
        tok = tok.strip()
        if tok == "":
            continue
        out.append(None if tok == "*" else eval(tok, {"n": m.n, "m": m.m}))  # "3m", "n", "5"
    return out


def check_result(spec, result, m, nonfinite=False, loose_rows=None):
    """Assert that ``result`` is as ``spec`` documents; ``loose_rows``: rows allowed to be NaN/inf."""
    import re
    if spec is None:
        return
    if isinstance(spec, tuple):
        assert len(result) == len(spec), f"expected a {len(spec)}-tuple, got {len(result)} items"
        for s, r in zip(spec, result):
            check_result(s, r, m, nonfinite, loose_rows)
        return
    if spec.startswith("["):
        assert isinstance(result, list) and result, f"expected a non-empty list, got {type(result).__name__}"
        for r in result:
            check_result(spec[1:-1], r, m, nonfinite, loose_rows)
        return
    if spec in ("f", "i"):
        want = float if spec == "f" else int
        assert isinstance(result, want) and not isinstance(result, bool), f"expected a {want.__name__}, got {result!r}"
        assert nonfinite or math.isfinite(result), f"non-finite result {result}"
        return
    sparse = spec.startswith("sp")
    shape, kind = re.fullmatch(r"(?:sp)?\((.*)\)(f32|[fib]?)", spec).groups()
    kind = kind or "f"
    dims = _dims(shape, m)
    assert sp.issparse(result) == sparse, f"expected {'a sparse matrix' if sparse else 'an array'}, got {type(result).__name__}"
    if not sparse:
        assert isinstance(result, np.ndarray), f"expected an ndarray, got {type(result).__name__}"
    assert len(result.shape) == len(dims) and all(w is None or w == s for w, s in zip(dims, result.shape)), \
        f"expected shape ({shape}) with n={m.n}, m={m.m}, got {result.shape}"
    want = {"f": np.float64, "f32": np.float32, "i": np.int64, "b": np.bool_}[kind]
    assert result.dtype == want, f"expected dtype {np.dtype(want)}, got {result.dtype}"
    if kind in ("f", "f32") and not nonfinite:
        a = result.toarray() if sparse else result
        bad = ~np.isfinite(a)
        if loose_rows is not None and a.ndim and len(a) == len(loose_rows):
            bad[loose_rows] = False
        assert not bad.any(), f"non-finite values in the result at {np.argwhere(bad)[:3].tolist()}"
