"""Turning a colour argument into what the renderer draws.

A colour argument is resolved once, here, into a :class:`ColorSpec`:

- ``None``: the object's default colour, uniform.
- a colour name, hex string or RGB triple: one uniform colour.
- k scalars: pseudocolour through a matplotlib colormap. Scalars are
  quantised to one byte each (:data:`LEVELS` colormap levels, byte
  :data:`NAN_CODE` for NaN and inf); the byte indexes a 256-entry lookup table
  (:meth:`ColorSpec.lut`), so the browser receives the byte (and a NaN flag
  byte, igltut.viewer.style "Colour codes") per element and looks the colour
  up on the GPU.
- (k, 3) numbers: RGB per element, floats in [0, 1] (clipped) or integers in
  0..255, shipped as bytes.

k is the number of vertices (per-vertex colour, interpolated across faces)
or of faces / segments (per-element colour, flat). When both counts are
equal the caller's ``location`` decides, and ``"auto"`` means per vertex.
"""

import functools
from dataclasses import dataclass, field
from typing import Optional

import matplotlib
import matplotlib.colors as mcolors
import numpy as np

LEVELS = 255     # colormap levels: bytes 0..254
NAN_CODE = 255   # the byte that marks NaN / inf


def rgb(color, name="color"):
    """A matplotlib colour spec (name, hex, RGB triple) as a float (3,) array in [0, 1]."""
    if not isinstance(color, str) and np.iscomplexobj(color):
        raise ValueError(f"{name} is not a colour: {color!r} (an RGB triple holds real numbers in 0..1)")
    try:
        return np.array(mcolors.to_rgb(color), dtype=np.float64)
    except (ValueError, TypeError):
        raise ValueError(f"{name} is not a colour: {color!r} (use a name, '#rrggbb' or an RGB triple)") from None


def hex_color(color):
    """'#rrggbb' for any colour matplotlib understands."""
    return mcolors.to_hex(rgb(color))


# hex -> CSS name; where two names share a colour (gray / grey) the first in sorted order wins
_NAMES: dict = {}
for _k, _v in sorted(mcolors.CSS4_COLORS.items()):
    _NAMES.setdefault(mcolors.to_hex(_v), _k)
_NAMES.update({mcolors.to_hex(mcolors.BASE_COLORS[k]): n for k, n in
               dict(r="red", g="green", b="blue", k="black", w="white").items()})


def color_name(color):
    """The CSS name of a colour when it has one ('red'), else '#rrggbb'."""
    h = hex_color(color)
    return _NAMES.get(h, h)


def colormap(name):
    """The matplotlib colormap called ``name``; ValueError listing close names if unknown."""
    try:
        return matplotlib.colormaps[name]
    except (KeyError, TypeError):
        import difflib
        close = difflib.get_close_matches(str(name), list(matplotlib.colormaps), n=3)
        hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
        raise ValueError(f"unknown colormap {name!r}{hint}") from None


@dataclass
class ColorSpec:
    """A resolved colour.

    kind : "uniform" | "scalar" | "rgb"
    location : None (uniform) | "vertex" | "face" (faces, segments or points)
    color : (3,) float, the uniform colour (kind "uniform")
    values : (k,) float64, the scalars as given, never written (kind "scalar"; may be
             the caller's own float64 array)
    codes : (k,) uint8, quantised scalars, NAN_CODE for non-finite (kind "scalar")
    rgb : (k, 3) uint8 colours (kind "rgb")
    vmin, vmax : the colour range (kind "scalar")
    colormap : colormap name; nan_color : (3,) float
    """

    kind: str
    location: Optional[str] = None
    color: Optional[np.ndarray] = None
    values: Optional[np.ndarray] = None
    codes: Optional[np.ndarray] = None
    rgb: Optional[np.ndarray] = None
    vmin: Optional[float] = None
    vmax: Optional[float] = None
    colormap: str = "viridis"
    nan_color: np.ndarray = field(default_factory=lambda: rgb("#ff00ff"))

    @property
    def count(self):
        """Number of coloured elements (0 for a uniform colour)."""
        for a in (self.codes, self.rgb):
            if a is not None:
                return len(a)
        return 0

    def lut(self):
        """(256, 4) uint8 RGBA lookup table: rows 0..254 the colormap, row 255 the NaN colour."""
        return lut(self.colormap, self.nan_color)

    def ticks(self, n=5):
        """Up to ``n`` round tick values inside [vmin, vmax] for a colorbar."""
        if self.kind != "scalar":
            return []
        if self.vmin == self.vmax:
            return [self.vmin]
        from matplotlib.ticker import MaxNLocator
        t = MaxNLocator(nbins=n - 1).tick_values(self.vmin, self.vmax)
        eps = 1e-9 * (self.vmax - self.vmin)
        return [float(f"{x:.12g}") for x in t if self.vmin - eps <= x <= self.vmax + eps]

    def summary(self, element="vertex"):
        """Short deterministic text, e.g. 'per-vertex scalar -0.191..0.209, viridis'."""
        where = f"per-{self.location}" if self.location else ""
        if self.kind == "uniform":
            return color_name(self.color)
        if self.kind == "rgb":
            return f"{where} rgb"
        nan = int(np.count_nonzero(self.codes == NAN_CODE))
        text = f"{where} scalar {fmt(self.vmin)}..{fmt(self.vmax)}, {self.colormap}"
        return text + (f", {nan} non-finite" if nan else "")


def fmt(x):
    """Three significant digits, stable across machines; '-0' printed as '0'."""
    s = f"{x:.3g}"
    return "0" if s == "-0" else s


def lut(colormap_name, nan_color="#ff00ff"):
    """(256, 4) uint8 RGBA: LEVELS samples of the colormap, then the NaN colour.

    Read-only and cached per (colormap, NaN colour): sampling a matplotlib
    colormap costs about 0.1 ms, and every view needs the table twice (the
    texture and the colorbar).
    """
    return _lut(colormap_name, tuple(float(x) for x in rgb(nan_color, "nan_color")))


@functools.lru_cache(maxsize=64)
def _lut(colormap_name, nan_rgb):
    table = np.empty((256, 4), dtype=np.uint8)
    samples = colormap(colormap_name)(np.linspace(0.0, 1.0, LEVELS))
    table[:LEVELS] = np.round(samples * 255)
    table[NAN_CODE, :3] = np.round(np.asarray(nan_rgb) * 255)
    table[NAN_CODE, 3] = 255
    table.flags.writeable = False
    return table


_QUANT_BLOCK = 1 << 15  # values per block: the block and its float64 temporary stay in cache


def quantize(values, vmin, vmax):
    """Scalars -> uint8 codes: round((x - vmin) / (vmax - vmin) * 254), clipped; NaN/inf -> 255.

    A constant range (vmin == vmax) maps every finite value to the middle level.
    Computed block by block in one float64 buffer (subtract, scale, clip, round,
    cast while the block is in cache); a block's finiteness is checked with one
    sum (NaN and inf propagate; a sum that overflows only takes the exact test).
    """
    values = np.asarray(values, dtype=np.float64)
    flat = values.reshape(-1)
    codes = np.empty(flat.shape, dtype=np.uint8)
    with np.errstate(invalid="ignore", over="ignore"):
        if vmax > vmin:
            scale = (LEVELS - 1) / (vmax - vmin)
            buf = np.empty(min(flat.size, _QUANT_BLOCK))
            for s in range(0, flat.size, _QUANT_BLOCK):
                v = flat[s:s + _QUANT_BLOCK]
                t = buf[:len(v)]
                np.subtract(v, vmin, out=t)
                t *= scale
                np.clip(t, 0, LEVELS - 1, out=t)
                np.rint(t, out=t)
                c = codes[s:s + len(v)]
                np.copyto(c, t, casting="unsafe")  # NaN casts to garbage, replaced below
                if not np.isfinite(np.add.reduce(v)):
                    c[~np.isfinite(v)] = NAN_CODE
        else:
            codes.fill((LEVELS - 1) // 2)
            finite = np.isfinite(flat)
            if not finite.all():
                codes[~finite] = NAN_CODE
    return codes.reshape(values.shape)


def scalar_range(values, normalize=(None, None)):
    """(vmin, vmax): the finite data's min and max, replaced by any end of ``normalize`` given."""
    lo, hi = normalize
    if lo is None or hi is None:
        dmin, dmax = (float(values.min()), float(values.max())) if values.size else (0.0, 0.0)
        if not (np.isfinite(dmin) and np.isfinite(dmax)):  # NaN or inf present: finite ones only
            finite = values[np.isfinite(values)]
            dmin, dmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 0.0)
        lo = dmin if lo is None else lo
        hi = dmax if hi is None else hi
    if lo > hi:  # one end given beyond the data's other end
        lo, hi = (lo, lo) if normalize[0] is not None else (hi, hi)
    return float(lo), float(hi)


def resolve(c, counts, *, default, colormap_name="viridis", normalize=(None, None),
            nan_color="#ff00ff", location="auto", name="c"):
    """Resolve a colour argument into a :class:`ColorSpec`.

    Parameters
    ----------
    c : None, colour spec, (k,) scalars or (k, 3) RGB
    counts : dict mapping location name -> element count, e.g.
        ``{"vertex": n, "face": m}``; the first key is preferred when counts tie.
    default : colour used when ``c`` is None.
    location : "auto" or one key of ``counts``, to force where colours live.
    """
    colormap(colormap_name)  # fail early on an unknown name
    nan_rgb = rgb(nan_color, "nan_color")
    if c is None:
        return ColorSpec("uniform", color=rgb(default), colormap=colormap_name, nan_color=nan_rgb)
    if isinstance(c, str) or (location == "auto" and isinstance(c, (tuple, list)) and len(c) in (3, 4)
                              and all(isinstance(x, (int, float)) for x in c)
                              and _looks_like_one_color(c, counts)):
        return ColorSpec("uniform", color=rgb(c, name), colormap=colormap_name, nan_color=nan_rgb)
    a = np.asarray(c)
    if np.iscomplexobj(a):
        raise ValueError(f"{name} holds complex numbers; colours are real: pass c.real, c.imag or abs(c)")
    if a.dtype == object or not (np.issubdtype(a.dtype, np.number) or a.dtype == np.bool_):
        raise ValueError(f"{name} must be a colour, scalars or RGB rows, got dtype {a.dtype}")
    if a.ndim == 2 and a.shape[1] == 1:
        a = a[:, 0]
    if a.ndim == 1:
        where = _location(len(a), counts, location, name)
        values = np.asarray(a, dtype=np.float64)  # no copy of float64 scalars: nothing writes them
        vmin, vmax = scalar_range(values, normalize)
        return ColorSpec("scalar", where, values=values, codes=quantize(values, vmin, vmax),
                         vmin=vmin, vmax=vmax, colormap=colormap_name, nan_color=nan_rgb)
    if a.ndim == 2 and a.shape[1] == 3:
        where = _location(len(a), counts, location, name)
        return ColorSpec("rgb", where, rgb=_rgb_bytes(a, name), colormap=colormap_name,
                         nan_color=nan_rgb)
    sizes = " or ".join(str(v) for v in counts.values())
    raise ValueError(f"{name} must be one colour, (k,) scalars or (k, 3) RGB with k = {sizes}, "
                     f"got shape {a.shape}")


def _looks_like_one_color(c, counts):
    # A 3-list is an RGB triple unless 3 is also an element count (a 3-vertex mesh).
    return len(c) not in counts.values()


def _location(k, counts, location, name):
    if location != "auto":
        if location not in counts:
            raise ValueError(f"color_location must be one of {['auto', *counts]}, got {location!r}")
        if counts[location] != k:
            plural = "vertices" if location == "vertex" else location + "s"
            raise ValueError(f"{name} has {k} entries but there are {counts[location]} {plural}")
        return location
    for where, count in counts.items():
        if count == k:
            return where
    sizes = " or ".join(f"{v} (one per {loc})" for loc, v in counts.items())
    raise ValueError(f"{name} has {k} entries; expected {sizes}, or a single colour")


def _rgb_bytes(a, name):
    if np.issubdtype(a.dtype, np.integer) and a.size and a.max() > 1:
        if a.min() < 0 or a.max() > 255:
            raise ValueError(f"{name}: integer RGB must lie in 0..255")
        return a.astype(np.uint8)
    f = a.astype(np.float64)
    if not np.isfinite(f).all():
        raise ValueError(f"{name}: RGB colours must be finite (use scalars for NaN colouring)")
    return np.rint(np.clip(f, 0.0, 1.0) * 255).astype(np.uint8)
