"""The scene model: what a view shows, in plain numpy, knowing nothing of widgets.

A :class:`Scene` holds numbered objects (meshes, line sets, point sets, text labels), the
view's options and its camera. Every argument is validated and every colour
resolved here (see :mod:`igltut.viewer.colors`), so the two backends (the
pythreejs widget and the self-contained HTML page) only draw what the scene
already decided, and they cannot disagree.

Arrays are stored as they are shipped to the browser: positions float32
(k, 3), triangle and segment indices uint32.
"""

import weakref
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from .. import _validate
from . import colors
from . import options as opts
from . import style as _style
from .mesh import VOLUME_EPS, barycentric, closed_oriented, signed_volume

#: squares along each side of the checkerboard texture (one repeat of it), and the grey
#: levels (0..255) of its light and dark squares: both backends draw this texture
CHECKER_SQUARES = 8
CHECKER_LIGHT, CHECKER_DARK = 230, 90


@dataclass
class MeshObject:
    """A triangle mesh. vertices (n, 3) float32; faces (m, 3) uint32; normals (n, 3) float32 or None."""

    vertices: np.ndarray
    faces: np.ndarray
    color: colors.ColorSpec
    style: dict
    normals: Optional[np.ndarray] = None
    uv: Optional[np.ndarray] = None
    texture: Optional[np.ndarray] = None   # (h, w, 4) uint8, power-of-two sides, row 0 at v = 0 (with uv)
    checker: bool = False        # the texture is the uv checkerboard (uv=, no c=, no texture_data=)
    _sign: Optional[tuple] = field(default=None, init=False, repr=False, compare=False)  # (faces, sign)
    kind = "mesh"

    def orientation(self):
        """+1 when the mesh is closed and its faces are oriented outward, -1 when closed and
        oriented inward, 0 otherwise (open, inconsistently oriented, non-manifold, or of
        no volume). See :func:`~igltut.viewer.mesh.closed_oriented`, :func:`~igltut.viewer.mesh.signed_volume`.

        Decided once per faces array, from the vertices it is first asked with (the first
        draw after ``add_mesh`` or ``update_object(faces=...)``), and kept through
        vertex-only updates: those are the frames of a slider, and the check (about 0.1 s
        and 0.2 s at 892k vertices) would otherwise cost every frame more than sending it.
        New vertices alone turn a closed mesh inside out only by a jump such as a mirror
        image, or by folding it through itself; ``update_object(faces=...)`` (even with the
        same faces) decides again (igltut.viewer.style "Sides")."""
        if self._sign is None or self._sign[0] is not self.faces:
            sign = 0
            if closed_oriented(self.faces, len(self.vertices)):
                volume, diagonal = signed_volume(self.vertices, self.faces)
                sign = 0 if abs(volume) <= VOLUME_EPS * diagonal ** 3 else (1 if volume > 0 else -1)
            self._sign = (self.faces, sign)
        return self._sign[1]

    def counts(self):
        return {"vertex": len(self.vertices), "face": len(self.faces)}

    def summary(self):
        text = f"{len(self.vertices)} vertices, {len(self.faces)} faces; "
        if self.shows_checker():
            return text + f"uv checkerboard, squares of {self.checker_size():.4g}"
        return text + self.color.summary()

    def shows_checker(self):
        """True when the mesh is drawn with the uv checkerboard (uv given, no colours, no texture_data)."""
        return self.checker and self.uv is not None and self.color.kind == "uniform"

    def checker_size(self):
        """Side of one checkerboard square in uv units (the option, or 1/16 of the uv extent)."""
        if self.style["checker_size"] is not None:
            return float(self.style["checker_size"])
        extent = float(np.ptp(self.uv, axis=0).max()) if len(self.uv) else 0.0
        return extent / 16 if extent > 0 else 1.0

    def texture_coordinates(self):
        """(n, 2) float32 texture coordinates as both backends ship them: ``uv`` for an image
        (``texture_data``), and for the checkerboard ``uv`` scaled so that its texture
        (CHECKER_SQUARES x CHECKER_SQUARES squares) repeats every ``CHECKER_SQUARES * checker_size()``
        uv units."""
        if not self.checker:
            return self.uv
        return (self.uv / np.float32(CHECKER_SQUARES * self.checker_size())).astype(np.float32)


@dataclass
class LinesObject:
    """Segments: vertices (p, 3) float32, segments (k, 2) uint32 pairs of vertex rows."""

    vertices: np.ndarray
    segments: np.ndarray
    color: colors.ColorSpec
    style: dict
    kind = "lines"

    def counts(self):
        return {"segment": len(self.segments)}

    def summary(self):
        return f"{len(self.segments)} segments, {self.color.summary()}"


@dataclass
class PointsObject:
    """Points: vertices (k, 3) float32, drawn as squares of ``style['point_size']`` scene units."""

    vertices: np.ndarray
    color: colors.ColorSpec
    style: dict
    kind = "points"

    def counts(self):
        return {"point": len(self.vertices)}

    def summary(self):
        return f"{len(self.vertices)} points, {self.color.summary()}"


@dataclass
class TextObject:
    """Text labels: vertices (k, 3) float32 anchor points, labels k strings, drawn as page text.

    Both backends draw each label as a DOM element holding the string as text
    (never as HTML, so markup in a label is shown, not run), centred on the
    projection of its point, on top of the 3-D view (labels are not hidden by
    surfaces in front of them), with :meth:`css` as its style.
    """

    vertices: np.ndarray
    labels: list
    color: colors.ColorSpec
    style: dict
    kind = "text"

    def counts(self):
        return {"label": len(self.labels)}

    def summary(self):
        return f"{len(self.labels)} labels, {self.color.summary()} {self.style['text_size']:g}px"

    def css(self):
        """The inline CSS of every label of this object, the same in the widget and the saved page."""
        return text_css(colors.hex_color(self.color.color), self.style["text_size"])


def text_css(color, size):
    """A label's inline style: colour, size, a white halo that keeps it legible on any surface."""
    return (f"position:absolute;left:0;top:0;color:{color};font:{size:g}px/1 sans-serif;"
            "white-space:pre;pointer-events:none;"
            "text-shadow:0 0 2px #fff,0 0 2px #fff,0 0 3px #fff")


@dataclass
class Animation:
    """Precomputed frames for one object; the browser switches them without the kernel.

    vertices : list of (n, 3) float32, or None (positions stay)
    colors : list of ColorSpec sharing one range and location, or None
    grid : True when one slider drives this and the animations of the other cells of a grid
    """

    oid: int
    vertices: Optional[list] = None
    colors: Optional[list] = None
    grid: bool = False   # driven by the slider of the whole grid (Subplot.add_animation), not the view's

    @property
    def frames(self):
        return len(self.vertices if self.vertices is not None else self.colors)


@dataclass
class Pick:
    """A picked surface point: mesh ``oid``, its ``face`` and nearest ``vertex``, the ``point``
    (3,) float, and the scalar colour ``value`` there (None unless scalar-coloured)."""

    oid: int
    vertex: int
    face: int
    point: np.ndarray
    value: Optional[float] = None


@dataclass
class Camera:
    """A camera: position, target and up (3,) float; fov in degrees; near, far.

    ``min_distance`` and ``max_distance`` bound the zoom (the camera's distance
    to its target; None: no bound), see :func:`igltut.viewer.style.zoom_range`.

    ``projection`` is ``"perspective"`` or ``"orthographic"``; an orthographic
    camera shows ``height`` scene units from bottom to top at zoom 1 (its
    width follows from the view's aspect ratio), whatever its distance.
    """

    position: tuple
    target: tuple
    up: tuple = (0.0, 1.0, 0.0)
    fov: float = 30.0
    near: float = 0.01
    far: float = 100.0
    projection: str = "perspective"
    height: float = 1.0
    min_distance: Optional[float] = None
    max_distance: Optional[float] = None


#: an orthographic view leaves this fraction of its size free around the framed box
ORTHO_MARGIN = 0.04

#: meshplot's ``scale`` (camera distance / diagonal) of its default view; igltut's default
#: framing (the box's sphere fits the field of view) stands for this value
DEFAULT_SCALE = 1.5


def frame(lo, hi, fov=30.0, direction=(0.0, 0.0, 1.0), up=(0.0, 1.0, 0.0),
          projection="perspective", aspect=1.0, scale=DEFAULT_SCALE):
    """A camera that frames the box [lo, hi] from ``direction``, near/far set from its size.

    A perspective camera fits the box's bounding sphere; an orthographic one
    fits the box's outline seen along ``direction`` (a flat box seen from
    its normal fills the view, up to :data:`ORTHO_MARGIN`), with ``aspect``
    the view's width over its height. ``scale`` (the view option, meshplot's)
    multiplies the distance (orthographic: the height shown) by ``scale / DEFAULT_SCALE``.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    center = (lo + hi) / 2
    radius = max(float(np.linalg.norm(hi - lo)) / 2, 1e-12)
    distance = radius / np.sin(np.radians(fov) / 2) * 1.05 * (scale / DEFAULT_SCALE)
    d = np.asarray(direction, float)
    d = d / np.linalg.norm(d)
    height = 2 * distance * np.tan(np.radians(fov) / 2)
    if projection == "orthographic":
        right = np.cross(np.asarray(up, float), d)
        right /= np.linalg.norm(right)
        true_up = np.cross(d, right)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])]) - center
        half_w = np.abs(corners @ right).max()
        half_h = np.abs(corners @ true_up).max()
        height = max(2 * max(half_h, half_w / aspect), 1e-12) * (1 + 2 * ORTHO_MARGIN) * (scale / DEFAULT_SCALE)
    position = center + distance * d
    return _zoomed(Camera(position=tuple(map(float, position)), target=tuple(map(float, center)),
                          up=tuple(map(float, up)), fov=float(fov), projection=projection,
                          height=float(height)), center, radius)


def _zoomed(cam, center, radius):
    """``cam`` with near, far and its zoom bounds from the scene's sphere (style.zoom_range)."""
    near, far, closest, farthest = _style.zoom_range(cam.position, cam.target, center, radius)
    cam.near, cam.far, cam.min_distance, cam.max_distance = near, far, closest, farthest
    return cam


def _positions(V, name, framed=True):
    """Validated (k, 2|3) points as float32 (k, 3); 2-D input gets z = 0.

    A float (k, 3) array is cast once and its bounding box (needed anyway to
    frame the camera, and cached) checks finiteness: NaN and inf propagate into
    the box, and the cast turns values too large for float32 into inf. Anything
    else, and every error, goes through :func:`igltut._validate.vertices_float32`;
    so does an update's array (``framed=False``: the camera stays, and one sum
    checks finiteness in half the time of the box, about 2 ms at 892k vertices).
    """
    if framed and isinstance(V, np.ndarray) and V.ndim == 2 and V.shape[1] == 3 and V.shape[0] \
            and V.dtype in (np.float64, np.float32):
        with np.errstate(over="ignore", invalid="ignore"):
            out = V.astype(np.float32)
            lo, hi = _box(out)
        if np.isfinite(lo).all() and np.isfinite(hi).all():
            _remember_box(out, lo, hi)
            return out
    out = _validate.vertices_float32(V, name, dims=(2, 3))
    if out.shape[1] == 2:
        out = np.column_stack([out, np.zeros(len(out), dtype=np.float32)])
    return out


_BOX_CACHE: dict = {}  # id(array) -> (weak reference to the array, lo, hi)


def _remember_box(V, lo, hi):
    for key in [k for k, h in _BOX_CACHE.items() if h[0]() is None]:
        del _BOX_CACHE[key]
    _BOX_CACHE[id(V)] = (weakref.ref(V), lo, hi)


def box(V):
    """(lo, hi) float64 (3,) of the points V (k, 3), column by column (fast), cached per array.

    ``V.min(axis=0)`` on a C-ordered (k, 3) array is ~10x slower than three
    strided column reductions. The cache holds a weak reference, so it keeps
    no array alive and a new array at a recycled address is never confused
    with an old one.
    """
    hit = _BOX_CACHE.get(id(V))
    if hit is not None and hit[0]() is V:
        return hit[1], hit[2]
    lo, hi = _box(V)
    _remember_box(V, lo, hi)
    return lo, hi


def _box(V, rows=1024):
    """Column minima and maxima of (k, d) V: the bulk as (k / rows, rows * d) blocks
    reduced along axis 0 (contiguous, vectorised), then the rows and the rest."""
    d = V.shape[1]
    bulk = len(V) // rows * rows
    parts_lo, parts_hi = [], []
    if bulk:
        a = np.ascontiguousarray(V[:bulk]).reshape(-1, rows * d)
        parts_lo.append(np.minimum.reduce(a, axis=0).reshape(rows, d).min(axis=0))
        parts_hi.append(np.maximum.reduce(a, axis=0).reshape(rows, d).max(axis=0))
    if bulk < len(V):
        parts_lo.append(V[bulk:].min(axis=0))
        parts_hi.append(V[bulk:].max(axis=0))
    return (np.min(parts_lo, axis=0).astype(float), np.max(parts_hi, axis=0).astype(float))


def _interleave(beginning, ending):
    """(2k, 3) float32 rows b0, e0, b1, e1, ... of segment ends (k, 3) each."""
    B, E = _positions(beginning, "beginning"), _positions(ending, "ending")
    if B.shape != E.shape:
        raise ValueError(f"beginning and ending must have the same shape, got {B.shape} and {E.shape}")
    V = np.empty((2 * len(B), 3), dtype=np.float32)
    V[0::2], V[1::2] = B, E
    return V


def _split_corners(V, F, c, uv, n):
    """A mesh with per-corner normals ``n`` (m, 3, 3) as 3 m separate corners: (V, F, c, uv, n) again."""
    N = _validate.finite_matrix(n, "n", ndim=(3,))
    if N.shape != (len(F), 3, 3):
        raise ValueError(f"n with one normal per corner must have shape (m, 3, 3) = ({len(F)}, 3, 3), "
                         f"got {N.shape}")
    corners = F.reshape(-1).astype(np.int64)
    if c is not None and not isinstance(c, str) and np.ndim(c) >= 1 and len(c) == len(V) > 4:
        c = np.asarray(c)[corners]  # per-vertex colours follow the corners
    if uv is not None:
        uv = _validate.vertices(uv, "uv", dims=(2,))
        _check_same_count(uv, V, "uv")
        uv = uv[corners]
    faces = np.arange(len(corners), dtype=np.uint32).reshape(-1, 3)
    return V[corners], faces, c, uv, N.reshape(-1, 3)


def _check_same_count(new, old, name):
    if len(new) != len(old):
        raise ValueError(f"{name} has {len(new)} rows but the object has {len(old)}; "
                         "pass faces= too to change the vertex count")


#: the 12 edges of a box as pairs of rows of :func:`bbox_corners`
BBOX_EDGES = np.array([[0, 1], [1, 3], [3, 2], [2, 0], [4, 5], [5, 7], [7, 6], [6, 4],
                       [0, 4], [1, 5], [2, 6], [3, 7]], dtype=np.uint32)


def bbox_corners(V):
    """(8, 3) float32 corners of the box around V (k, 3); corner i takes hi on axis a when bit a of i is set."""
    lo, hi = box(V)
    bits = (np.arange(8)[:, None] >> np.arange(3)) & 1
    return np.where(bits, hi, lo).astype(np.float32)


def checker_texture(n=CHECKER_SQUARES):
    """(n, n, 4) uint8 grey checkerboard: what a mesh with uv= and no texture_data shows."""
    c = (np.indices((n, n)).sum(axis=0) % 2).astype(bool)
    data = np.where(c[..., None], np.uint8(CHECKER_LIGHT), np.uint8(CHECKER_DARK)).repeat(4, axis=2)
    data[..., 3] = 255
    return np.ascontiguousarray(data)


def disc_texture(n=32):
    """(n, n, 4) uint8 white disc on transparent: the sprite of ``point_shape='circle'``."""
    r = (np.arange(n) + 0.5) / n * 2 - 1
    inside = (r[:, None] ** 2 + r[None, :] ** 2) <= 1.0
    out = np.full((n, n, 4), 255, np.uint8)
    out[..., 3] = np.where(inside, 255, 0)
    return out


def texture_image(texture_data):
    """A texture as both backends draw it: (H, W, 4) uint8 with power-of-two sides, row 0 at v = 0.

    ``texture_data`` is an image as matplotlib's ``imread`` returns it, row 0
    at the top (v = 1); it is flipped, and resampled (nearest pixel) to
    power-of-two sides so that WebGL 1 can repeat it.
    """
    img = _validate.image(texture_data, "texture_data")[::-1]
    h, w = img.shape[:2]
    H, W = (1 << max(0, int(np.ceil(np.log2(x)))) for x in (h, w))
    rows = (np.arange(H) + 0.5) * h // H
    cols = (np.arange(W) + 0.5) * w // W
    return np.ascontiguousarray(img[rows.astype(int)][:, cols.astype(int)])


#: the option holding each kind of object's colour when no ``c=`` is given
DEFAULT_COLOR_OPTION = {"mesh": "color", "lines": "line_color", "points": "point_color", "text": "text_color"}


def _labels(labels, count):
    """``count`` label strings: str kept, numbers (int, float, numpy) written with str(); a list or 1-D array."""
    if isinstance(labels, str) or not hasattr(labels, "__len__"):
        raise TypeError(f"labels must be a list of strings (one per position), got {type(labels).__name__}")
    out = []
    for i, t in enumerate(labels):
        if isinstance(t, (str, np.str_)):
            out.append(str(t))
        elif isinstance(t, (int, float, np.integer, np.floating)) and not isinstance(t, (bool, np.bool_)):
            out.append(str(t.item() if isinstance(t, np.generic) else t))
        else:
            raise TypeError(f"labels[{i}] must be a string or a number, got {type(t).__name__}")
    if len(out) != count:
        raise ValueError(f"labels has {len(out)} entries but positions has {count} rows")
    return out


class Scene:
    """Objects of one view, with ids in insertion order, the view's options and camera."""

    def __init__(self, **view_options):
        self.options = opts.resolve(opts.VIEW, view_options)
        self.objects = {}
        self.animations = {}
        self.camera = None          # set by the caller; None: frame() on first use
        self._next_id = 0

    # -- adding ---------------------------------------------------------------
    def _add(self, obj):
        oid = self._next_id
        self.objects[oid] = obj
        self._next_id += 1
        return oid

    def add_mesh(self, v, f, c=None, uv=None, n=None, shading=None, texture_data=None, **options):
        """Add a triangle mesh; return its integer id. See :func:`colors.resolve` for ``c``.

        ``n``: (n, 3) vertex normals, or (m, 3, 3) corner normals (``n[f, j]`` at
        corner j of face f, e.g. ``corner_normals``): the mesh is then stored with
        its 3 m corners as vertices (per-vertex ``c`` and ``uv`` follow them), so
        a crease keeps two normals. Normals show with ``flat=False``.

        ``uv`` (n, 2) texture coordinates show ``texture_data`` (an image, see
        :func:`texture_image`), or a checkerboard without it, when ``c`` is None.
        """
        style = opts.resolve(opts.MESH, shading, options)
        V = _positions(v, "v")
        F = _validate.faces_uint32(f, len(V), "f")
        if n is not None and np.ndim(n) == 3:  # per-corner normals: draw each face's corners apart
            V, F, c, uv, n = _split_corners(V, F, c, uv, n)
        normals = None if n is None else _validate.vertices_float32(n, "n")
        if normals is not None:
            _check_same_count(normals, V, "n")
        if uv is not None:
            uv = _validate.vertices_float32(uv, "uv", dims=(2,))
            _check_same_count(uv, V, "uv")
        texture, checker = None, False
        if texture_data is not None:
            if uv is None:
                raise ValueError("texture_data needs uv=: the (n, 2) texture coordinates of the vertices")
            if c is not None:
                raise ValueError("give either c= or texture_data=, not both (the texture is the colour)")
            texture = texture_image(texture_data)
        elif uv is not None and c is None:
            texture, checker = checker_texture(), True
        color = self._color(c, {"vertex": len(V), "face": len(F)}, style, style["color"])
        return self._add(MeshObject(V, F, color, style, normals, uv, texture, checker))

    def add_lines(self, beginning, ending, c=None, shading=None, **options):
        """Add segments from ``beginning[i]`` to ``ending[i]``, both (k, 3); return the id."""
        V = _interleave(beginning, ending)
        S = np.arange(len(V), dtype=np.uint32).reshape(-1, 2)
        return self._add_lines(V, S, c, shading, options)

    def add_edges(self, vertices, edges, c=None, shading=None, **options):
        """Add the edges ``edges`` (k, 2) between rows of ``vertices`` (n, 3); return the id."""
        V = _positions(vertices, "vertices")
        S = _validate.faces_uint32(edges, len(V), "edges", columns=2)
        return self._add_lines(V, S, c, shading, options)

    def _add_lines(self, V, S, c, shading, options):
        style = opts.resolve(opts.LINES, shading, options)
        color = self._color(c, {"segment": len(S)}, style, style["line_color"])
        return self._add(LinesObject(V, S, color, style))

    def add_points(self, points, c=None, shading=None, **options):
        """Add points (k, 3); return the id. ``point_size`` None: 1% of the scene's size."""
        style = opts.resolve(opts.POINTS, shading, options)
        V = _positions(points, "points")
        color = self._color(c, {"point": len(V)}, style, style["point_color"])
        return self._add(PointsObject(V, color, style))

    def add_text(self, positions, labels, shading=None, **options):
        """Add text labels: ``labels[i]`` at ``positions[i]`` ((k, 3) or (k, 2)); return the id."""
        style = opts.resolve(opts.TEXT, shading, options)
        V = _positions(positions, "positions")
        texts = _labels(labels, len(V))
        color = self._color(None, {"label": len(V)}, {"colormap": "viridis", "normalize": (None, None),
                                                        "nan_color": "#ff00ff"}, style["text_color"])
        return self._add(TextObject(V, texts, color, style))

    def _color(self, c, counts, style, default):
        return colors.resolve(c, counts, default=default, colormap_name=style["colormap"],
                              normalize=style["normalize"], nan_color=style["nan_color"],
                              location=style.get("color_location", "auto"))

    def _recolor(self, obj, c, counts):
        """Resolve a new colour argument for an existing object, with its style and default colour."""
        default = obj.style[DEFAULT_COLOR_OPTION[obj.kind]]
        return self._color(c, counts, obj.style, default)

    # -- changing -------------------------------------------------------------
    def get(self, oid):
        """The object with id ``oid``; KeyError-free: a ValueError naming the ids that exist."""
        if isinstance(oid, bool) or not isinstance(oid, (int, np.integer)) or int(oid) not in self.objects:
            raise ValueError(f"oid: no object with id {oid!r}; ids in this view: {sorted(self.objects)}")
        return self.objects[int(oid)]

    def update_object(self, oid=0, vertices=None, colors=None, faces=None):
        """Replace an object's vertices, colours and/or faces; return the set of changed parts.

        For lines made by :meth:`add_lines`, ``vertices`` may be the pair
        ``(beginning, ending)`` or the (2k, 3) rows b0, e0, b1, e1, ...;
        ``faces`` are the segments (k, 2) of a line set.

        The colour keeps its kind: a new scalar array gets a new range (unless
        ``normalize`` fixes it). Changing the vertex count needs ``faces=``
        (meshes) and, when colours were per vertex, ``colors=``.
        """
        obj = self.get(oid)
        if obj.kind == "text" and (colors is not None or faces is not None):
            raise ValueError("text labels take only vertices= (new positions); "
                             "their colour is the option text_color")
        changed = set()
        V = obj.vertices
        if vertices is not None:
            if obj.kind == "lines" and isinstance(vertices, tuple) and len(vertices) == 2:
                V = _interleave(vertices[0], vertices[1])  # (beginning, ending) as add_lines takes
            else:
                V = _positions(vertices, "vertices", framed=False)
            if faces is None:
                _check_same_count(V, obj.vertices, "vertices")
        if faces is not None:
            if obj.kind == "points":
                raise ValueError("faces= does not apply to points")
            cols = 3 if obj.kind == "mesh" else 2
            F = _validate.faces_uint32(faces, len(V), "faces", columns=cols)
        else:
            F = obj.faces if obj.kind == "mesh" else getattr(obj, "segments", None)
        counts = self._counts(obj.kind, V, F)
        if colors is not None:
            new_color = self._recolor(obj, colors, counts)
            changed.add("colors")
        else:
            new_color = obj.color
            if new_color.kind != "uniform" and counts.get(new_color.location) != new_color.count:
                raise ValueError(f"the object's colours are per {new_color.location} and no longer "
                                 "fit; pass colors= with the new vertices/faces")
        if vertices is not None:
            obj.vertices = V
            changed.add("vertices")
        if faces is not None:
            if obj.kind == "mesh":
                obj.faces = F
                obj._sign = None   # side='auto' decides again (MeshObject.orientation)
            else:
                obj.segments = F
            changed.add("faces")
        obj.color = new_color
        if obj.kind == "mesh" and "vertices" in changed and obj.normals is not None:
            obj.normals = None  # given normals no longer match; the renderer recomputes them
        return changed

    @staticmethod
    def _counts(kind, V, F):
        if kind == "mesh":
            return {"vertex": len(V), "face": len(F)}
        if kind == "lines":
            return {"segment": len(F)}
        if kind == "text":
            return {"label": len(V)}
        return {"point": len(V)}

    def remove_object(self, oid):
        """Remove an object (and its animation)."""
        self.get(oid)
        del self.objects[int(oid)]
        self.animations.pop(int(oid), None)

    def reset(self):
        """Remove every object; ids start again at 0."""
        self.objects.clear()
        self.animations.clear()
        self._next_id = 0

    def add_animation(self, vertices=None, colors=None, oid=0, grid=False):
        """Attach frames to object ``oid``: a list of vertex arrays and/or a list of colour arrays.

        Scalar colour frames share one range (the ``normalize`` option or the
        min and max over all frames) so that a colour means the same value in
        every frame. Frame 0 is shown first; the object itself is set to it.
        Frames of lines made by :meth:`add_lines` may be ``(beginning,
        ending)`` pairs, as :meth:`update_object` takes. ``grid``: the frames
        follow the slider of the whole grid (see ``Subplot.add_animation``).
        """
        obj = self.get(oid)
        if obj.kind == "text":
            raise ValueError(f"object {oid} is text: only meshes, lines and points can be animated")
        if vertices is None and colors is None:
            raise ValueError("add_animation needs vertices=[...] and/or colors=[...]")
        frames_v = frames_c = None
        if vertices is not None:
            frames_v = [_interleave(*v) if obj.kind == "lines" and isinstance(v, tuple) and len(v) == 2
                        else _positions(v, f"vertices[{i}]")
                        for i, v in enumerate(_frame_list(vertices, "vertices"))]
            for i, v in enumerate(frames_v):
                _check_same_count(v, obj.vertices, f"vertices[{i}]")
        if colors is not None:
            frames_c = self._color_frames(obj, _frame_list(colors, "colors"))
        if frames_v is not None and frames_c is not None and len(frames_v) != len(frames_c):
            raise ValueError(f"vertices has {len(frames_v)} frames but colors has {len(frames_c)}")
        if frames_v is not None:
            obj.vertices = frames_v[0]
        if frames_c is not None:
            obj.color = frames_c[0]
        self.animations[int(oid)] = Animation(int(oid), frames_v, frames_c, bool(grid))
        return self.animations[int(oid)]

    def _color_frames(self, obj, frames):
        counts = obj.counts()
        specs = [self._recolor(obj, c, counts) for c in frames]
        kinds = {(s.kind, s.location) for s in specs}
        if len(kinds) != 1:
            raise ValueError("every colour frame must be of one kind (all scalars, all RGB, ...)")
        if specs[0].kind == "scalar":
            lo, hi = obj.style["normalize"]
            allv = np.concatenate([s.values for s in specs])
            vmin, vmax = colors.scalar_range(allv, (lo, hi))
            for s in specs:
                s.vmin, s.vmax = vmin, vmax
                s.codes = colors.quantize(s.values, vmin, vmax)
        return specs

    # -- reading --------------------------------------------------------------
    def bounds(self):
        """(lo, hi) corners of the box around every object; a unit box when empty."""
        if not self.objects:
            return np.zeros(3), np.ones(3)
        boxes = [box(o.vertices) for o in self.objects.values()]
        return (np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0))

    def view_camera(self):
        """The camera to use: the one set from code, else one framing the objects."""
        if self.camera is None:
            self.frame_camera()
        return self.camera

    def frame_camera(self):
        """Set (and return) the camera that frames every object, near/far from the scene's size."""
        self.camera = self.framing(*self.bounds())
        return self.camera

    def framing(self, lo, hi):
        """The camera of this view's options (fov, projection, aspect) framing the box [lo, hi]."""
        o = self.options
        return frame(lo, hi, fov=o["fov"], projection=o["camera"], aspect=o["width"] / o["height"],
                     scale=o["scale"])

    def set_camera(self, position=None, target=None, up=None):
        """Set the view from code; return the Camera.

        position, target, up : (3,) float or None (None keeps the current
        value). near, far and the zoom's bounds are set from the scene's box
        (:func:`igltut.viewer.style.zoom_range`) so that no zoom clips it.
        """
        cur = self.view_camera()
        pos = np.asarray(cur.position if position is None else position, dtype=float)
        tgt = np.asarray(cur.target if target is None else target, dtype=float)
        upv = np.asarray(cur.up if up is None else up, dtype=float)
        for name, a in (("position", pos), ("target", tgt), ("up", upv)):
            if a.shape != (3,) or not np.isfinite(a).all():
                raise ValueError(f"{name} must be 3 finite numbers, got {a.tolist()!r}")
        if np.linalg.norm(pos - tgt) == 0:
            raise ValueError("position and target must differ")
        if np.linalg.norm(upv) == 0 or np.linalg.norm(np.cross(upv, pos - tgt)) < 1e-12 * np.linalg.norm(upv) * np.linalg.norm(pos - tgt):
            raise ValueError("up must be non-zero and not parallel to the view direction")
        lo, hi = self.bounds()
        center = (lo + hi) / 2
        radius = max(float(np.linalg.norm(hi - lo)) / 2, 1e-12)
        self.camera = _zoomed(Camera(position=tuple(map(float, pos)), target=tuple(map(float, tgt)),
                                     up=tuple(map(float, upv / np.linalg.norm(upv))), fov=cur.fov,
                                     projection=cur.projection, height=cur.height), center, radius)
        return self.camera

    def point_size(self, obj):
        """Point size in scene units: the option, or 1% of the scene's diagonal."""
        if obj.style["point_size"] is not None:
            return float(obj.style["point_size"])
        lo, hi = self.bounds()
        return max(float(np.linalg.norm(hi - lo)) / 100, 1e-6)

    def colorbar(self):
        """The ColorSpec the colorbar shows (the last scalar-coloured object), or None."""
        if not self.options["colorbar"]:
            return None
        scalar = [o.color for o in self.objects.values() if o.color.kind == "scalar"]
        return scalar[-1] if scalar else None

    def pick(self, oid, face, point):
        """What lies under a picked surface point of mesh ``oid``: a :class:`Pick`, or None.

        ``face`` is the index of the picked triangle, ``point`` (3,) the surface
        point (the front end's ray hit). The vertex is the face's corner nearest
        to the point; the value is the scalar colour there (per-vertex values
        interpolated linearly across the face, as the shading does; a per-face
        value as it is), None for RGB or single-colour meshes.
        """
        obj = self.objects.get(oid)
        if obj is None or obj.kind != "mesh" or face is None or not 0 <= int(face) < len(obj.faces):
            return None
        face = int(face)
        point = np.asarray(point, dtype=float).reshape(3)
        corners = obj.faces[face].astype(np.int64)
        P = obj.vertices[corners].astype(float)
        w = barycentric(P, point)
        vertex = int(corners[np.argmin(np.linalg.norm(P - point, axis=1))])
        value = None
        spec = obj.color
        if spec.kind == "scalar":
            values = np.asarray(spec.values, dtype=float)
            value = float(values[face]) if spec.location == "face" else float(w @ values[corners])
        return Pick(oid=int(oid), vertex=vertex, face=face, point=point, value=value)

    def summary(self):
        """One deterministic line per view, e.g.
        'Viewer 600x600: mesh 0 (1250 vertices, 2496 faces; per-vertex scalar -0.191..0.209, viridis)'."""
        head = f"Viewer {self.options['width']}x{self.options['height']}"
        if self.options["camera"] != "perspective":
            head += f" {self.options['camera']}"
        if self.options["title"]:
            head += f" {self.options['title']!r}"
        parts = []
        for oid, obj in self.objects.items():
            text = f"{obj.kind} {oid} ({obj.summary()})"
            if oid in self.animations:
                text += f" animated over {self.animations[oid].frames} frames"
            parts.append(text)
        return head + ": " + ("; ".join(parts) if parts else "empty")


def _frame_list(frames, name):
    if isinstance(frames, np.ndarray) and frames.ndim >= 2:
        frames = list(frames)
    if not isinstance(frames, (list, tuple)) or len(frames) == 0:
        raise ValueError(f"{name} must be a non-empty list of per-frame arrays")
    return frames
