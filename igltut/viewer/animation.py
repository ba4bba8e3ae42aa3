"""Slider animations that run in the browser: precomputed frames, no round trip to Python.

:func:`frame_player` ships every frame of some pythreejs ``BufferAttribute``
widgets ONCE, as raw bytes (one binary buffer per attribute, the frames
concatenated), to a tiny `anywidget <https://anywidget.dev>`_ model,
:class:`FramePlayer`. An ``ipywidgets.Play`` and an ``ipywidgets.IntSlider``
are ``jslink``-ed to its ``frame`` trait, so everything after the first
display happens in the page:

1. the slider (or the play button, through the slider) sets ``frame`` on the
   player's model, in JavaScript;
2. the player's JavaScript (:data:`ESM`) looks the target pythreejs models up
   with ``model.widget_manager.get_model(id)``, waits for their three.js
   objects (``initPromise``) and copies frame k into each
   ``THREE.BufferAttribute``'s typed array (``array.set``; float32 frames
   travel as uint16 steps of their range and are decoded there), sets
   ``needsUpdate``; after a position change it recomputes the geometry's
   vertex normals and bounding sphere;
3. it triggers ``childchange`` on the attribute models, the event pythreejs
   itself propagates geometry -> mesh -> scene -> renderer, whose view
   re-renders on the next animation frame.

No model state is written back to pythreejs (its ``syncToModel`` would call
``save_changes``), so nothing is sent to the kernel for a frame change, and
the same code runs when the kernel is gone, and when the notebook is
reopened from its saved widget state (all models, the frames' buffers
included, are then restored from the notebook's metadata and have no comm).
The kernel still learns the slider's value while it is alive (``jslink``
saves the linked values), so Python can read ``player.frame``.
"""

import numpy as np
import ipywidgets as widgets
import traitlets

try:  # optional at import time: only frame_player needs it
    import anywidget
    _Base = anywidget.AnyWidget
except ImportError:  # pragma: no cover - exercised only without anywidget
    anywidget = None
    _Base = widgets.DOMWidget

#: numpy dtype name -> JavaScript typed array; little-endian, as WebGL reads them.
TYPED_ARRAYS = {
    "float32": "Float32Array", "float64": "Float64Array",
    "uint8": "Uint8Array", "int8": "Int8Array",
    "uint16": "Uint16Array", "int16": "Int16Array",
    "uint32": "Uint32Array", "int32": "Int32Array",
}

ESM = r"""
const TYPED = {
  float32: Float32Array, float64: Float64Array, uint8: Uint8Array, int8: Int8Array,
  uint16: Uint16Array, int16: Int16Array, uint32: Uint32Array, int32: Int32Array,
};

function modelId(ref) {
  return typeof ref === "string" && ref.startsWith("IPY_MODEL_") ? ref.slice(10) : ref;
}

// The referenced pythreejs model, with its three.js object built. While a
// notebook's saved state is being restored a model may be registered a little
// later than ours, so a missing one is retried for a while.
async function threeModel(manager, ref) {
  const id = modelId(ref);
  let lastError = null;
  for (let attempt = 0; attempt < 200; attempt++) {
    try {
      const m = await manager.get_model(id);
      if (m) {
        if (m.initPromise) await m.initPromise;
        if (m.obj) return m;
      }
    } catch (e) {
      lastError = e;
    }
    await new Promise((r) => setTimeout(r, 50));
  }
  throw new Error(`igltut frame player: model ${id} not found (${lastError})`);
}

// One binary buffer (DataView, ArrayBuffer or typed array) -> frames as typed
// arrays. The bytes are copied once into a fresh, aligned ArrayBuffer: a
// buffer cut from a websocket message may start at any byte offset.
function splitFrames(buf, dtype, count) {
  const Typed = TYPED[dtype];
  if (!Typed) throw new Error(`igltut frame player: unsupported dtype ${dtype}`);
  const src = buf instanceof ArrayBuffer ? new Uint8Array(buf)
    : new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
  const bytes = new Uint8Array(src.byteLength);
  bytes.set(src);
  const per = bytes.byteLength / count;
  if (!Number.isInteger(per) || per % Typed.BYTES_PER_ELEMENT) {
    throw new Error(`igltut frame player: ${bytes.byteLength} bytes do not split into ${count} ${dtype} frames`);
  }
  const frames = [];
  for (let k = 0; k < count; k++) {
    frames.push(new Typed(bytes.buffer, k * per, per / Typed.BYTES_PER_ELEMENT));
  }
  return frames;
}

// Frame f (typed array) into the attribute's array a: as it is, or, for quantised frames
// (q = {offset, scale}, one entry per component), value = offset + scale * step.
function decodeInto(a, f, q) {
  if (!q || !q.offset) {
    a.set(f);
    return;
  }
  const c = q.offset.length;
  for (let j = 0; j < f.length; j++) a[j] = q.offset[j % c] + q.scale[j % c] * f[j];
}

async function setup(model) {
  const manager = model.widget_manager;
  const count = model.get("count");
  const dtypes = model.get("dtypes");
  const data = model.get("data");
  const targets = await Promise.all(model.get("targets").map((r) => threeModel(manager, r)));
  const grefs = [model.get("geometry")].concat(model.get("geometries") || []).filter((r) => r);
  const meshes = await Promise.all(grefs.map((r) => threeModel(manager, r)));
  const others = new Set(await Promise.all((model.get("others") || []).map((r) => threeModel(manager, r))));
  const geometries = meshes.concat(Array.from(others));
  const frames = targets.map((t, i) => splitFrames(data[i], dtypes[i], count));
  // quantised frames (uint16 steps of a float range): value = offset + scale * step, per component
  const decode = model.get("decode") || [];
  // for each target, the geometry whose position attribute it is (normals follow it), or null
  const owners = targets.map((t) => geometries.find((g) =>
    g.obj.attributes && g.obj.attributes.position === t.obj) || null);
  for (let i = 0; i < targets.length; i++) {
    if (targets[i].obj.array.length !== frames[i][0].length) {
      throw new Error(`igltut frame player: attribute ${targets[i].model_id} holds ` +
        `${targets[i].obj.array.length} values, a frame ${frames[i][0].length}`);
    }
  }
  let shown = -1;
  function show() {
    let k = Math.round(Number(model.get("frame")));
    if (!Number.isFinite(k)) return;
    k = Math.min(Math.max(k, 0), count - 1);
    if (k === shown) return;
    const moved = new Set();
    targets.forEach((t, i) => {
      const attr = t.obj;
      if (attr.array.length !== frames[i][k].length) {
        // Python gave the attribute an array of another size since: leave it alone.
        console.warn(`igltut frame player: attribute ${t.model_id} now holds ` +
          `${attr.array.length} values, a frame ${frames[i][k].length}; not switched`);
        return;
      }
      decodeInto(attr.array, frames[i][k], decode[i]);
      attr.needsUpdate = true;
      if (owners[i]) moved.add(owners[i]);
    });
    moved.forEach((geometry) => {
      const g = geometry.obj;
      if (!others.has(geometry)) g.computeVertexNormals();  // meshes; lines and points only get a new bound
      g.computeBoundingSphere();
      g.boundingBox = null;
    });
    shown = k;
    // pythreejs's own change propagation: geometry -> mesh -> scene -> renderer -> re-render.
    targets.forEach((t) => t.trigger("childchange", t));
    geometries.forEach((g) => g.trigger("childchange", g));
    model.set("shown", k);
  }
  return show;
}

// anywidget gives initialize() a fixed time (2 s in 0.11) before it gives the model
// up; building many pythreejs views can take longer. So initialize returns at once
// and the frame switching starts when the pythreejs models are ready.
function initialize({ model }) {
  let show = null;
  model.on("change:frame", () => { if (show) show(); });
  setup(model).then((fn) => { show = fn; show(); })
    .catch((e) => console.error("igltut frame player:", e));
}

// The view shows nothing; it carries the frame on screen as data-shown (for tests).
function render({ model, el }) {
  el.classList.add("igltut-frame-player");
  el.style.display = "none";
  const mark = () => { el.dataset.shown = String(model.get("shown")); };
  model.on("change:shown", mark);
  mark();
}

export default { initialize, render };
"""


class FramePlayer(_Base):
    """The browser-side frame switcher (an anywidget); see the module docstring.

    Traits synced to the browser: ``targets`` (the pythreejs BufferAttributes),
    ``geometry`` (BufferGeometry or None) and ``geometries`` (more of them:
    several animated meshes), ``others`` (geometries of animated lines and
    points: only their bounds are recomputed), ``data`` (one ``bytes`` per target:
    its frames, C order, concatenated), ``dtypes`` (numpy dtype names of
    those bytes), ``decode`` (per target: ``{}``, or ``{"offset": [...],
    "scale": [...]}`` for frames quantised to uint16, see :func:`quantize`),
    ``count`` (number of frames) and ``frame`` (the frame asked for); the
    browser sets ``shown`` to the frame it has drawn (-1 before its first).
    """

    _esm = traitlets.Unicode(ESM).tag(sync=True)
    targets = traitlets.List(traitlets.Instance(widgets.Widget)).tag(
        sync=True, **widgets.widget_serialization)
    geometry = traitlets.Instance(widgets.Widget, allow_none=True, default_value=None).tag(
        sync=True, **widgets.widget_serialization)
    geometries = traitlets.List(traitlets.Instance(widgets.Widget)).tag(
        sync=True, **widgets.widget_serialization)
    others = traitlets.List(traitlets.Instance(widgets.Widget)).tag(
        sync=True, **widgets.widget_serialization)
    data = traitlets.List(traitlets.Bytes()).tag(sync=True)
    dtypes = traitlets.List(traitlets.Unicode()).tag(sync=True)
    decode = traitlets.List(traitlets.Dict()).tag(sync=True)
    count = traitlets.Int(1).tag(sync=True)
    frame = traitlets.Int(0).tag(sync=True)
    shown = traitlets.Int(-1, read_only=True).tag(sync=True)

    @property
    def frame_bytes(self):
        """Bytes of one frame, summed over the animated attributes."""
        return sum(len(b) for b in self.data) // max(self.count, 1)

    @property
    def payload_bytes(self):
        """Bytes of all frames: what is shipped once to the browser (raw, not base64)."""
        return sum(len(b) for b in self.data)

    def frames(self, i):
        """The frames of target ``i`` as the browser shows them: (count, ...) in the target's
        dtype and shape, quantised frames decoded (what :data:`ESM` writes into the attribute)."""
        target = _attribute_array(self.targets[i])
        raw = np.frombuffer(self.data[i], dtype=self.dtypes[i]).reshape((self.count,) + target.shape)
        q = self.decode[i] if i < len(self.decode) else {}
        if not q:
            return raw
        c = len(q["offset"])
        flat = raw.reshape(self.count, -1, c).astype(np.float64)
        return (np.asarray(q["offset"]) + np.asarray(q["scale"]) * flat).astype(target.dtype).reshape(raw.shape)


#: float32 frames travel as uint16 steps of their range (see quantize)
STEPS = 65535


def quantize(frames):
    """float frames -> (uint16 frames, offset, scale), value = offset + scale * step.

    Per component (the last axis of a (n, c) attribute; one component for
    (n,)), over all frames: offset is the smallest value, scale the range
    divided into 65535 steps. Half the bytes of float32 positions; a value
    moves by at most scale / 2, 1 / 131070 of the frames' extent along that
    axis (0.008 px of a 1000 px view). The attribute itself stays float32,
    so bounds, normals and picking in the browser see ordinary positions.
    """
    stack = np.stack(frames).astype(np.float64)
    c = stack.shape[-1] if stack.ndim >= 3 else 1
    flat = stack.reshape(len(frames), -1, c)
    lo, hi = flat.min(axis=(0, 1)), flat.max(axis=(0, 1))
    scale = (hi - lo) / STEPS
    steps = np.rint((flat - lo) / np.where(scale > 0, scale, 1.0)).clip(0, STEPS).astype(np.uint16)
    return list(steps.reshape(stack.shape)), [float(x) for x in lo], [float(x) for x in scale]


class FramePlayerBox(widgets.HBox):
    """``HBox(Play, IntSlider, FramePlayer)``; ``.play``, ``.slider``, ``.player`` name them,
    ``.links`` holds the two browser-side links (play -> slider -> player frame)."""

    links = ()

    @property
    def play(self):
        return self.children[0]

    @property
    def slider(self):
        return self.children[1]

    @property
    def player(self):
        return self.children[2]

    @property
    def frame_bytes(self):
        return self.player.frame_bytes

    def __repr__(self):
        p = self.player
        return (f"<frame player: {p.count} frames of {len(p.targets)} attribute(s), "
                f"{p.frame_bytes} bytes per frame>")


def _attribute_array(attr):
    """The numpy array a pythreejs BufferAttribute holds (an NDArrayWidget is unwrapped)."""
    try:
        from ipydatawidgets import get_union_array
        return np.asarray(get_union_array(attr.array))
    except ImportError:  # pragma: no cover - ipydatawidgets ships with pythreejs
        return np.asarray(attr.array)


def _frames_of(attr, frames, where):
    """Validated frames of one attribute, as C-contiguous arrays of its shape and dtype."""
    target = _attribute_array(attr)
    if target.dtype.name not in TYPED_ARRAYS or target.dtype.byteorder == ">":
        raise ValueError(f"{where}: the attribute's dtype {target.dtype} has no WebGL typed "
                         f"array; supported: {', '.join(TYPED_ARRAYS)}")
    if isinstance(frames, np.ndarray) and frames.ndim == target.ndim + 1:
        frames = list(frames)
    if not isinstance(frames, (list, tuple)) or len(frames) == 0:
        raise ValueError(f"{where} must be a non-empty list of per-frame arrays, "
                         f"got {type(frames).__name__}")
    out = []
    for k, f in enumerate(frames):
        if not isinstance(f, np.ndarray):
            raise ValueError(f"{where}[{k}] must be a numpy array of dtype {target.dtype} "
                             f"and shape {target.shape}, got {type(f).__name__}")
        if f.dtype != target.dtype:
            raise ValueError(f"{where}[{k}] has dtype {f.dtype}; the attribute holds "
                             f"{target.dtype} (convert the frames first)")
        if f.shape != target.shape:
            raise ValueError(f"{where}[{k}] has shape {f.shape}; the attribute's array has "
                             f"shape {target.shape}")
        if f.dtype.kind == "f" and not np.isfinite(f).all():
            raise ValueError(f"{where}[{k}] has non-finite values")
        out.append(np.ascontiguousarray(f))
    return out


def frame_player(frames, *, geometry=None, others=(), fps=5, description="frame", quantized=True):
    """A play button and a slider that switch precomputed frames in the browser.

    Parameters
    ----------
    frames : dict
        Maps a ``pythreejs.BufferAttribute`` widget to its frames: a list of
        numpy arrays (or one stacked array), one per frame, each of the same
        shape and dtype as that attribute's array, e.g. positions (n, 3)
        float32, colour codes (n,) uint8, RGB (n, 3) uint8. Every attribute
        has the same number of frames.
    geometry : pythreejs.BufferGeometry, a list of them, or None
        The geometry (or geometries: several meshes moving together) holding
        the attributes; after a change of a geometry's ``position``
        attribute the browser recomputes its vertex normals and bounding
        sphere. None: nothing is recomputed.
    others : list of pythreejs.BufferGeometry
        Geometries of line sets and point clouds animated as well: after a
        position change only their bounding spheres are recomputed.
    fps : float
        Frames per second of the play button.
    description : str
        The slider's label.
    quantized : bool
        Ship float32 frames (positions) as uint16 steps of their range,
        half the bytes, decoded into the float32 attribute in the browser
        (see :func:`quantize`: an error of at most 1/131070 of the extent).
        False: the float32 bytes as given.

    Returns
    -------
    FramePlayerBox
        ``HBox(Play, IntSlider, FramePlayer)``, to display next to the
        renderer. Frame switching happens in JavaScript only: it works with
        no kernel, and from a notebook's saved widget state. The frames are
        shipped once, as raw bytes: ``box.frame_bytes`` bytes per frame
        (``box.player.frames(i)``: target i's frames as the browser shows them).

    Raises
    ------
    ValueError
        An empty ``frames``, a key that is not a BufferAttribute, frames of
        the wrong shape or dtype, non-finite float frames, lists of different
        lengths, an attribute not in ``geometry``, or ``fps`` not positive.
    ImportError
        anywidget is not installed.
    """
    import pythreejs as three

    if anywidget is None:
        raise ImportError("frame_player needs anywidget: pip install 'anywidget>=0.9,<0.12'")
    if not isinstance(frames, dict) or not frames:
        raise ValueError("frames must be a non-empty dict mapping a pythreejs BufferAttribute "
                         "to its list of frames")
    if isinstance(fps, bool) or not isinstance(fps, (int, float, np.integer, np.floating)) \
            or not np.isfinite(fps) or fps <= 0:
        raise ValueError(f"fps must be a positive number, got {fps!r}")
    geoms = [] if geometry is None else list(geometry) if isinstance(geometry, (list, tuple)) else [geometry]
    for g in geoms:
        if not isinstance(g, three.BufferGeometry):
            raise ValueError(f"geometry must be a pythreejs.BufferGeometry, a list of them, or None, "
                             f"got {type(g).__name__}")
    others = list(others)
    for g in others:
        if not isinstance(g, three.BufferGeometry):
            raise ValueError(f"others must hold pythreejs.BufferGeometry widgets, got {type(g).__name__}")
    held = [a for g in geoms + others for a in list(g.attributes.values()) + ([g.index] if g.index is not None else [])]
    targets, data, dtypes, decode, count = [], [], [], [], None
    for i, (attr, fr) in enumerate(frames.items()):
        where = f"frames[{i}]"
        if not isinstance(attr, three.BufferAttribute):
            raise ValueError(f"the keys of frames must be pythreejs.BufferAttribute widgets, "
                             f"key {i} is a {type(attr).__name__}")
        if held and not any(attr is a for a in held):
            raise ValueError(f"{where}: the attribute is not one of geometry's attributes "
                             f"({', '.join(n for g in geoms + others for n in g.attributes)})")
        checked = _frames_of(attr, fr, where)
        if count is not None and len(checked) != count:
            raise ValueError(f"{where} has {len(checked)} frames but frames[0] has {count}")
        count = len(checked)
        targets.append(attr)
        if quantized and checked[0].dtype == np.float32:
            checked, offset, scale = quantize(checked)
            decode.append({"offset": offset, "scale": scale})
        else:
            decode.append({})
        data.append(b"".join(f.tobytes() for f in checked))
        dtypes.append(checked[0].dtype.name)
    player = FramePlayer(targets=targets, geometry=geoms[0] if geoms else None, geometries=geoms[1:],
                         others=others, data=data, dtypes=dtypes, decode=decode, count=count, frame=0)
    play = widgets.Play(value=0, min=0, max=count - 1, step=1,
                        interval=max(1, int(round(1000 / float(fps)))),
                        description="play", show_repeat=True)
    slider = widgets.IntSlider(value=0, min=0, max=count - 1, step=1,
                               description=str(description), continuous_update=True)
    box = FramePlayerBox([play, slider, player])
    box.links = (widgets.jslink((play, "value"), (slider, "value")),
                 widgets.jslink((slider, "value"), (player, "frame")))
    return box
