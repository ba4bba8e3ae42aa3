"""The HTML backend: scenes drawn in one self-contained page that needs no kernel and no network.

The page carries everything it needs:

- three.js r97, read at run time from the installed pythreejs wheel
  (``pythreejs/static/three.js``) and loaded into ``IGLTUT_NS.THREE`` (it never
  touches a global ``THREE``, ``define`` or ``module`` of a host page);
- the renderer, ``igltut/viewer/static/igltut-view.js`` (after the code it shares
  with the live view, :data:`SHARED_JS`) and its CSS;
- per view, a JSON description (:func:`payload`) and ONE binary blob, base64
  encoded (optionally deflated first), holding every array as it is shipped
  to the browser: float32 positions, uint32 indices, uint8 colour codes, the
  256 x 4 uint8 colormap tables and their 256 x 2 colour-code textures,
  animation frames.

Pseudocolour works as in the widget: a scalar is one byte (0..254 the
colormap level, 255 NaN), drawn through the colour-code texture of
igltut.viewer.style (row 0 the colormap, row 1 NaN) by the standard lit
material (meshes), or looked up in the 256-entry table in JavaScript (lines,
points). Normals are computed in the browser.

Functions
---------
page(scenes, grid, link_cameras=False, compress=False) -> str
save(path, scenes, grid, link_cameras=False)
screenshot(path, scenes, grid, link_cameras=False)
fallback_html(scenes, grid, link_cameras=False) -> str
mimebundle(scenes, grid, link_cameras=False) -> dict
snippet(scenes, grid, link_cameras=False) -> str, and runtime() -> str (for the site)

``scenes`` is a list of :class:`~igltut.viewer.scene.Scene` in row-major cell
order (``None`` for an empty cell), or one Scene.
"""

import base64
import html as _html
import json
import re
import zlib
from pathlib import Path

import numpy as np

from .. import _validate
from . import colors as _colors
from . import options as opts
from . import steps
from . import style as _style
from .scene import BBOX_EDGES, bbox_corners, disc_texture

FORMAT = "igltut-view 1"
STATIC = Path(__file__).parent / "static"

# Mirrors igltut-view.css: pixel sizes of the parts of a cell.
_LAYOUT = {"title": 22, "colorbar": _style.COLORBAR_WIDTH, "controls": 30, "gap": 8, "pad": 4}


from .._browser import ScreenshotUnavailable, render_in_browser  # noqa: E402,F401  (re-exported)


# ---------------------------------------------------------------------------- payload
class _Blob:
    """Arrays appended to one byte string, each aligned to 4 bytes; refs describe them."""

    def __init__(self, quantize=False):
        self.parts = []
        self.size = 0
        self.quantize = quantize

    def positions(self, a):
        """(..., 3) coordinates: float32, or with ``quantize`` uint16 steps of 1/65535 of the box per axis.

        A quantised ref carries ``quant = {lo: [3], step: [3]}`` (:func:`igltut.viewer.steps.encode`):
        x = lo + q * step, within step / 2 of the value (a 1 m model: 8 micrometres).
        """
        if a is None:
            return None
        if not self.quantize:
            return self.add(a, np.float32)
        q, lo, step = steps.encode(a, 3)
        ref = self.add(q, np.uint16)
        ref["quant"] = {"lo": lo, "step": step}
        return ref

    def add(self, a, dtype):
        if a is None:
            return None
        a = np.ascontiguousarray(a, dtype=dtype)
        pad = (-self.size) % 4
        if pad:
            self.parts.append(b"\0" * pad)
            self.size += pad
        ref = {"offset": self.size, "length": int(a.size), "dtype": np.dtype(dtype).name,
               "shape": [int(s) for s in a.shape]}
        # a little-endian byte view of the array (no copy of the scene's own arrays)
        data = a.astype(a.dtype.newbyteorder("<"), copy=False).reshape(-1).view(np.uint8)
        self.parts.append(data)
        self.size += len(data)
        return ref

    def bytes(self):
        return b"".join(self.parts)

    def chunks(self, size):
        """The blob's bytes in pieces of ``size`` bytes (the last shorter), each a copy of at most
        ``size`` bytes."""
        carry = bytearray()
        for part in self.parts:
            mv = memoryview(part).cast("B")
            i = min(len(mv), size - len(carry)) if carry else 0
            if carry:
                carry += mv[:i]
                if len(carry) < size:
                    continue
                yield bytes(carry)
                carry = bytearray()
            while len(mv) - i >= size:
                yield mv[i:i + size]
                i += size
            carry += mv[i:]
        if carry:
            yield bytes(carry)


def _as_grid(scenes, grid):
    if scenes is None or not isinstance(scenes, (list, tuple)):
        scenes = [scenes]
    scenes = list(scenes)
    if grid is None:
        grid = (1, len(scenes))
    try:
        rows, cols = (int(g) for g in grid)
    except (TypeError, ValueError):
        raise ValueError(f"grid must be (rows, cols), got {grid!r}") from None
    if rows < 1 or cols < 1:
        raise ValueError(f"grid must have at least one row and one column, got {grid!r}")
    if len(scenes) > rows * cols:
        raise ValueError(f"{len(scenes)} scenes do not fit a {rows} x {cols} grid")
    if all(s is None for s in scenes):
        raise ValueError("nothing to draw: every cell of the grid is empty")
    from .scene import Scene
    for i, s in enumerate(scenes):
        if s is not None and not isinstance(s, Scene):
            raise TypeError(f"scenes[{i}] must be a Scene or None, got {type(s).__name__}")
    return scenes + [None] * (rows * cols - len(scenes)), rows, cols


def _hex(rgb):
    return _colors.hex_color(rgb)


class _Luts:
    """Colormap tables shared by every object of a page that uses the same colormap and NaN
    colour: the (256, 4) table (lines, points, colorbar) and its colour-code texture (meshes,
    style.code_texture), at the same index."""

    def __init__(self, blob):
        self.blob, self.keys, self.refs, self.textures = blob, {}, [], []

    def index(self, spec):
        key = (spec.colormap, _hex(spec.nan_color))
        if key not in self.keys:
            self.keys[key] = len(self.refs)
            table = spec.lut()
            self.refs.append(self.blob.add(table, np.uint8))
            self.textures.append(self.blob.add(_style.code_texture(table), np.uint8))
        return self.keys[key]


def _color(spec, blob, luts):
    if spec.kind == "uniform":
        return {"kind": "uniform", "location": None, "rgb": _hex(spec.color)}
    if spec.kind == "scalar":
        return {"kind": "scalar", "location": spec.location, "codes": blob.add(spec.codes, np.uint8),
                "lut": luts.index(spec), "vmin": spec.vmin, "vmax": spec.vmax}
    return {"kind": "rgb", "location": spec.location, "rgb": blob.add(spec.rgb, np.uint8)}


def _colorbar(spec, luts, height):
    if spec is None:
        return None
    bar, pad = _style.colorbar_layout(height)
    return {"lut": luts.index(spec), "vmin": spec.vmin, "vmax": spec.vmax,
            "ticks": _style.colorbar_ticks(spec, bar), "label": spec.colormap,
            "pad": pad, "bar": bar, "width": _style.COLORBAR_WIDTH}


def _object(scene, oid, obj, blob, luts):
    """One object of the page: its arrays (refs into the blob), its colour and ``style``, every
    option of its kind (:func:`igltut.viewer.options.style_json`)."""
    st = obj.style
    o = {"id": int(oid), "kind": obj.kind, "style": opts.style_json(st),
         "draw": _style.object_draw(scene, obj, int(scene.options["height"])),
         "positions": blob.positions(obj.vertices), "color": _color(obj.color, blob, luts)}
    if obj.kind == "mesh":
        o.update(faces=blob.add(obj.faces, np.uint32), normals=blob.add(obj.normals, np.float32),
                 uv=None, texture=None, bbox=None)
        if obj.texture is not None and obj.color.kind == "uniform":
            h, w = obj.texture.shape[:2]
            o.update(uv=blob.add(obj.texture_coordinates(), np.float32),
                     texture={"data": blob.add(obj.texture, np.uint8), "width": int(w), "height": int(h),
                              "smooth": _style.texture_smooth(obj.texture)})
        if st["bbox"]:
            o["bbox"] = {"corners": [float(x) for x in bbox_corners(obj.vertices).reshape(-1)],
                         "edges": [int(i) for i in BBOX_EDGES.reshape(-1)]}
    elif obj.kind == "lines":
        o.update(segments=blob.add(obj.segments, np.uint32))
    elif obj.kind == "text":
        o.update(labels=list(obj.labels), css=obj.css())
    else:
        o.update(sprite=blob.add(disc_texture(), np.uint8) if st["point_shape"] == "circle" else None)
    return o


def _animation(anim, obj, blob, luts):
    a = {"oid": int(anim.oid), "frames": int(anim.frames), "vertices": None, "codes": None,
         "rgb": None, "uniform": None, "color": None, "grid": bool(anim.grid)}
    if anim.vertices is not None:
        a["vertices"] = blob.positions(np.stack(anim.vertices))
    if anim.colors is not None:
        first = anim.colors[0]
        a["color"] = {"kind": first.kind, "location": first.location}
        if first.kind == "scalar":
            a["codes"] = blob.add(np.stack([c.codes for c in anim.colors]), np.uint8)
            a["color"]["lut"] = luts.index(first)
        elif first.kind == "rgb":
            a["rgb"] = blob.add(np.stack([c.rgb for c in anim.colors]), np.uint8)
        else:
            a["uniform"] = [_hex(c.color) for c in anim.colors]
    return a


def _view(scene, blob, luts, any_title):
    opt = scene.options
    cam = scene.view_camera()
    w, h = int(opt["width"]), int(opt["height"])
    cb = _colorbar(scene.colorbar(), luts, h)
    anims = [_animation(a, scene.objects[oid], blob, luts)
             for oid, a in scene.animations.items() if oid in scene.objects]
    title = opt["title"] if opt["title"] is not None else ("" if any_title else None)
    box = [w + (_LAYOUT["colorbar"] if cb else 0),
           h + (_LAYOUT["title"] if title is not None else 0) +
           (_LAYOUT["controls"] if any(not a["grid"] for a in anims) else 0)]
    return {
        "width": w, "height": h, "box": box, "title": title,
        "background": _hex(opt["background"]),
        "camera": {"position": [float(x) for x in cam.position], "target": [float(x) for x in cam.target],
                   "up": [float(x) for x in cam.up], "fov": float(cam.fov), "near": float(cam.near),
                   "projection": cam.projection, "height": float(cam.height),
                   "far": float(cam.far), "min_distance": cam.min_distance, "max_distance": cam.max_distance},
        "colorbar": cb,
        "objects": [_object(scene, oid, obj, blob, luts) for oid, obj in scene.objects.items()],
        "animations": anims, "fps": 10,
        "summary": scene.summary(),
    }


def payload(scenes, grid=None, link_cameras=False, quantize=False):
    """The page's data: ``(meta, blob)``, a JSON-able dict and the bytes its refs point into.

    meta: ``format``, ``grid`` [rows, cols], ``grid_frames`` (frames of the
    one slider below the grid that drives the animations marked ``grid``;
    0: none), ``link_cameras``, ``luts`` (refs of
    (256, 4) uint8 tables), ``code_textures`` (refs of their (2, 256, 4) colour-code
    textures, style.code_texture), ``columns``/``rows`` (pixel sizes of the grid
    tracks), ``size`` [width, height] of the whole view in pixels, and
    ``views``: one entry per cell (None when empty) with ``width``,
    ``height``, ``box``, ``title``, ``background``, ``camera``, ``colorbar``,
    ``objects`` and ``animations``. Every array is a ref ``{offset, length,
    dtype, shape}`` into ``blob`` (little-endian, offsets multiples of 4).
    """
    meta, blob = _payload(scenes, grid, link_cameras, quantize)
    return meta, blob.bytes()


def _payload(scenes, grid, link_cameras, quantize):
    """:func:`payload` with the blob as a :class:`_Blob`: views of the arrays, not yet joined."""
    cells, rows, cols = _as_grid(scenes, grid)
    blob = _Blob(quantize)
    luts = _Luts(blob)
    any_title = any(s is not None and s.options["title"] is not None for s in cells)
    views = [None if s is None else _view(s, blob, luts, any_title) for s in cells]
    col_w = [max([views[r * cols + c]["box"][0] for r in range(rows) if views[r * cols + c]] or [0])
             for c in range(cols)]
    row_h = [max([views[r * cols + c]["box"][1] for c in range(cols) if views[r * cols + c]] or [0])
             for r in range(rows)]
    gap, pad = _LAYOUT["gap"], _LAYOUT["pad"]
    shared = [a["frames"] for v in views if v for a in v["animations"] if a["grid"]]
    size = [sum(col_w) + gap * (cols - 1) + 2 * pad, sum(row_h) + gap * (rows - 1) + 2 * pad +
            (_LAYOUT["controls"] if shared else 0)]
    antialias = any(s is not None and s.options["antialias"] for s in cells)
    meta = {"format": FORMAT, "grid": [rows, cols], "link_cameras": bool(link_cameras), "style": _style.page_contract(),
            "antialias": antialias,
            "luts": luts.refs, "code_textures": luts.textures, "columns": col_w, "rows": row_h, "size": size, "views": views,
            "grid_frames": max(shared) if shared else 0}
    return meta, blob


# ------------------------------------------------------------------------- escaping
_JSON_ESCAPES = {"<": "\\u003c", ">": "\\u003e", "&": "\\u0026", "\u2028": "\\u2028", "\u2029": "\\u2029"}


def script_json(obj):
    """JSON text that is safe inside ``<script>``: no ``<``, ``>``, ``&`` or U+2028/9 appear raw."""
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False, ensure_ascii=True)
    return re.sub("[<>&\u2028\u2029]", lambda m: _JSON_ESCAPES[m.group()], text)


def _script_code(code, name):
    # Inline code must not close its <script> or open an HTML comment there.
    if re.search(r"</script|<!--", code, re.IGNORECASE):
        raise ValueError(f"{name} contains '</script' or '<!--' and cannot be inlined")
    return code


# --------------------------------------------------------------------------- code
def three_js_path():
    """The three.js build shipped in the installed pythreejs wheel."""
    try:
        import pythreejs
    except ImportError as e:  # a dependency of igltut; only a broken install lacks it
        raise ImportError("igltut's HTML export reads three.js from the pythreejs package: "
                          "pip install 'pythreejs>=2.4.2,<2.5'") from e
    path = Path(pythreejs.__file__).parent / "static" / "three.js"
    if not path.exists():
        raise FileNotFoundError(f"three.js is missing from the pythreejs install: {path}")
    return path


_CACHE: dict = {}


def _read(key, loader):
    if key not in _CACHE:
        _CACHE[key] = loader()
    return _CACHE[key]


#: code the page shares with the live view's modules (_esm.module_text), before igltut-view.js
SHARED_JS = ("igltut-steps.js", "igltut-label-place.js")


def runtime():
    """The page's JavaScript: three.js loaded into ``IGLTUT_NS.THREE``, then SHARED_JS and
    igltut-view.js in one function scope (the shared functions stay out of the host page's globals)."""
    def load():
        three = three_js_path().read_text(encoding="utf-8")
        view = "\n".join((STATIC / name).read_text(encoding="utf-8") for name in SHARED_JS + ("igltut-view.js",))
        # `define`, `exports` and `module` shadowed: three.js's UMD header then
        # writes into `this`, the namespace, whatever the host page defines.
        code = ("(function (define, exports, module) {\n" + three +
                "\n}).call(window.IGLTUT_NS = window.IGLTUT_NS || {});\n(function () {\n" + view + "\n}).call(this);\n")
        return _script_code(code, "the page runtime")
    return _read("runtime", load)


def css():
    return _read("css", lambda: (STATIC / "igltut-view.css").read_text(encoding="utf-8"))


def _packed_runtime():
    return _read("packed", lambda: base64.b64encode(zlib.compress(runtime().encode("utf-8"), 9)).decode("ascii"))


def _b64(data, compress):
    if compress:  # level 1: within ~10% of level 9 on mesh data, and 10-50x faster
        data = zlib.compress(data, 1)
    return base64.b64encode(data).decode("ascii")


#: base64 characters per line of a saved page's data
LINE = 100
#: bytes of the blob encoded at a time by :func:`_b64_lines` (whole lines: LINE * 3 / 4 bytes each)
CHUNK = 75 * 2 ** 11


def _b64_lines(blob):
    """The blob's base64 in lines of LINE characters, as UTF-8 bytes pieces: a newline, then
    each line followed by a newline (nothing for an empty blob). The blob is encoded CHUNK
    bytes at a time, so no copy of the whole blob or of its text is ever made."""
    first = True
    for chunk in blob.chunks(CHUNK):
        if first:
            yield b"\n"
            first = False
        text = np.frombuffer(base64.b64encode(chunk), dtype=np.uint8)
        whole = len(text) - len(text) % LINE
        lines = np.empty((whole // LINE, LINE + 1), dtype=np.uint8)
        lines[:, :LINE] = text[:whole].reshape(-1, LINE)
        lines[:, LINE] = ord("\n")
        yield lines.tobytes()
        if whole < len(text):
            yield text[whole:].tobytes() + b"\n"


# --------------------------------------------------------------------------- pages
def snippet(scenes, grid=None, link_cameras=False, compress=False):
    """One view as a ``<div class="igltut-view">`` with its data; the page must load :func:`runtime`."""
    parts = _snippet(*_payload(scenes, grid, link_cameras, quantize=compress), compress)
    return b"".join(parts).decode("utf-8")


def _snippet(meta, blob, compress):
    """The snippet as UTF-8 bytes pieces (saved pages: the data base64 in lines, for editors;
    notebook fallbacks: deflated, one line, since nbformat stores each line of an output as
    its own JSON string)."""
    w, h = meta["size"]
    yield (f'<div class="igltut-view" style="width:{w}px;height:{h}px">'
           f'<script type="application/json" class="igltut-meta">{script_json(meta)}</script>'
           f'<script type="text/plain" class="igltut-data" data-encoding="'
           f'{"deflate-base64" if compress else "base64"}">').encode()
    if compress:
        yield _b64(blob.bytes(), compress).encode("ascii")
    else:
        yield from _b64_lines(blob)
    yield b"</script></div>"


_LOADER = """
(function () {
  function fail(e) {
    document.body.dataset.error = String(e && e.message || e);
    var m = document.createElement("div"); m.className = "igltut-error";
    m.textContent = "igltut view failed: " + document.body.dataset.error; document.body.appendChild(m);
  }
  try {
    var s = atob(document.getElementById("igltut-code").textContent.replace(/\\s+/g, ""));
    var b = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) b[i] = s.charCodeAt(i);
    if (typeof DecompressionStream !== "function") throw new Error("this browser cannot inflate the view (no DecompressionStream)");
    new Response(new Blob([b]).stream().pipeThrough(new DecompressionStream("deflate"))).text()
      .then(function (code) {
        var el = document.createElement("script"); el.textContent = code; document.head.appendChild(el);
        return window.igltutView.boot();
      }).catch(fail);
  } catch (e) { fail(e); }
})();
"""


def page(scenes, grid=None, link_cameras=False, compress=False):
    """The complete HTML page (str) showing ``scenes`` laid out ``grid`` = (rows, cols).

    ``compress=False`` (files from :func:`save`): three.js and the renderer
    inline as plain scripts, the data base64; opens in any WebGL browser.
    ``compress=True`` (notebook fallbacks): positions quantised to 16 bits
    per axis (1/65535 of the box), code and data deflated, then base64, inflated by the browser's DecompressionStream (Chrome 80, Firefox
    113, Safari 16.4); about a third of the size. The output depends only on
    the scenes: no random ids, no dates.
    """
    parts = _page(*_payload(scenes, grid, link_cameras, quantize=compress), compress)
    return b"".join(parts).decode("utf-8")


def _page(meta, blob, compress):
    """The page as UTF-8 bytes pieces (:func:`save` writes them one by one)."""
    titles = [v["title"] for v in meta["views"] if v is not None and v["title"]]
    title = "igltut view" + (": " + "; ".join(titles) if titles else "")
    yield ('<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">\n'
           '<meta name="generator" content="igltut">\n'
           f'<title>{_html.escape(title)}</title>\n<style>\nbody {{ margin: 0; background: #fff; }}\n'
           f'{css()}</style></head>\n<body>\n').encode()
    yield from _snippet(meta, blob, compress)
    if compress:
        code = (f'\n<script type="text/plain" id="igltut-code">{_packed_runtime()}</script>\n'
                f'<script>{_LOADER}</script>\n')
    else:
        code = f'\n<script>\n{runtime()}\n</script>\n<script>window.igltutView.boot();</script>\n'
    yield (code + "</body></html>\n").encode("utf-8")


def fragment(scenes, grid=None, link_cameras=False, imports=True, html_frame=True):
    """HTML text of a view, as meshplot's ``to_html(imports, html_frame)``.

    ``html_frame``: a whole :func:`page`. Otherwise a :func:`snippet` followed
    by a script that mounts it; ``imports`` puts the runtime and the CSS
    before that script (once per page is enough: later fragments of the same
    page may leave it out). Both are switches: True or False, nothing else.
    """
    imports = _validate.boolean(imports, "imports")
    html_frame = _validate.boolean(html_frame, "html_frame")
    if html_frame:
        if not imports:
            raise ValueError("to_html(imports=False) leaves the viewer's code out, which only makes "
                             "sense for a fragment: pass html_frame=False too")
        return page(scenes, grid, link_cameras)
    out = snippet(scenes, grid, link_cameras)
    if imports:
        out += f"\n<style>\n{css()}</style>\n<script>\n{runtime()}\n</script>"
    return out + "\n<script>window.igltutView && window.igltutView.boot();</script>\n"


def save(path, scenes, grid=None, link_cameras=False):
    """Write :func:`page` to ``path`` (UTF-8); return the path. Opens from file:// offline.

    The page is written piece by piece as it is made (:func:`_page`), its data a chunk at a
    time: no copy of the whole page or of its data is held in memory."""
    path = Path(path)
    with open(path, "wb") as out:
        for part in _page(*_payload(scenes, grid, link_cameras, quantize=False), compress=False):
            out.write(part)
    return path


def fallback_html(scenes, grid=None, link_cameras=False, max_bytes=None):
    """A self-contained ``<iframe srcdoc>`` of the compressed page, for ``text/html`` outputs.

    The iframe is sandboxed (scripts only, no same-origin access to the
    notebook) and sized to the view. When the page would exceed ``max_bytes``
    (default ``igltut.viewer.config.fallback_max_bytes``) a short note stands
    in its place. The srcdoc attribute holds only escaped text and no
    double quote, so a test sanitizer can blank it with ``srcdoc="[^"]*"``.
    """
    from . import config
    limit = config.fallback_max_bytes if max_bytes is None else max_bytes
    cells, _, _ = _as_grid(scenes, grid)
    summary = " | ".join(s.summary() for s in cells if s is not None)
    raw = _raw_bytes(cells)
    # deflated mesh data is ~0.45 of raw, base64 4/3 of that: past 2.5 x the limit it cannot fit
    if limit is not None and raw > 2.5 * limit:
        return _omitted(summary, raw, limit, "its data is")
    meta, blob = _payload(cells, grid, link_cameras, quantize=True)
    doc = b"".join(_page(meta, blob, compress=True)).decode("utf-8")
    w, h = meta["size"]
    if limit is not None and len(doc) > limit:
        return _omitted(summary, len(doc), limit, "the page would be")
    return (f'<div class="igltut-fallback"><iframe title="{_html.escape(summary)}" '
            f'width="{w}" height="{h}" style="border:0;display:block" sandbox="allow-scripts" '
            f'srcdoc="{_html.escape(doc, quote=True)}"></iframe></div>')


def _raw_bytes(cells):
    """Bytes of the arrays a page would ship (before compression)."""
    total = 0
    for s in cells:
        if s is None:
            continue
        for obj in s.objects.values():
            for name in ("vertices", "faces", "segments", "normals"):
                a = getattr(obj, name, None)
                total += 0 if a is None else a.nbytes
            total += obj.color.count * (3 if obj.color.kind == "rgb" else 1)
        for a in s.animations.values():
            total += sum(v.nbytes for v in a.vertices or [])
            total += sum(c.count * (3 if c.kind == "rgb" else 1) for c in a.colors or [])
    return total


def _omitted(summary, size, limit, what):
    return (f'<div class="igltut-fallback igltut-fallback-omitted" title="{_html.escape(summary)}">'
            f'<p>[igltut view not embedded: {what} {size / 1e6:.1f} MB, over '
            f'igltut.viewer.config.fallback_max_bytes = {limit}; run the notebook with widgets, '
            f'or use Viewer.save(path)]</p><pre>{_html.escape(summary)}</pre></div>')


def mimebundle(scenes, grid=None, link_cameras=False):
    """The extra representations a viewer output carries, per ``igltut.viewer.config.fallback``.

    ``"auto"`` is resolved by :func:`igltut.viewer.config.effective_fallback`
    (``"none"`` in JupyterLab and Notebook 7, ``"html"`` in VS Code and Colab).
    ``"html"``: ``{"text/html": fallback_html(...)}``; ``"none"``: ``{}``;
    ``"inline"``: ``{"text/html": snippet(...)}`` for pages that load
    :func:`runtime` once (the static site). Merge it into ``_repr_mimebundle_``
    beside the widget view and the text summary.
    """
    from . import config
    if config.fallback not in config.FALLBACKS:
        raise ValueError(f"igltut.viewer.config.fallback must be one of {config.FALLBACKS}, "
                         f"got {config.fallback!r}")
    mode = config.effective_fallback()
    if mode == "none":
        return {}
    if mode == "inline":
        return {"text/html": snippet(scenes, grid, link_cameras, compress=True)}
    return {"text/html": fallback_html(scenes, grid, link_cameras)}


# ------------------------------------------------------------------------ screenshot
def screenshot(path, scenes, grid=None, link_cameras=False, timeout=30.0):
    """Write a PNG of the view to ``path`` by rendering :func:`page` in headless Chromium; return the path.

    Raises :class:`ScreenshotUnavailable` (a RuntimeError) naming what to
    install when playwright or Chromium is missing.
    """
    path = Path(path)
    render_in_browser(page(scenes, grid, link_cameras), out_png=path, timeout=timeout)
    return path
