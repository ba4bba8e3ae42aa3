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

import ipywidgets as widgets
import numpy as np
import traitlets

from . import steps
from ._esm import module_text

try:  # optional at import time: only frame_player needs it
    import anywidget
    _Base = anywidget.AnyWidget
except ImportError:  # pragma: no cover - exercised only without anywidget
    anywidget = None  # type: ignore[assignment]
    _Base = widgets.DOMWidget  # type: ignore[misc]

#: numpy dtype name -> JavaScript typed array; little-endian, as WebGL reads them.
TYPED_ARRAYS = {
    "float32": "Float32Array", "float64": "Float64Array",
    "uint8": "Uint8Array", "int8": "Int8Array",
    "uint16": "Uint16Array", "int16": "Int16Array",
    "uint32": "Uint32Array", "int32": "Int32Array",
}

#: the player's JavaScript (an anywidget ES module): static/igltut-frame-player.js
ESM = module_text("igltut-frame-player.js", shared=("igltut-steps.js",))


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
STEPS = steps.STEPS


def quantize(frames):
    """float frames -> (uint16 frames, offset, scale), value = offset + scale * step.

    Per component (the last axis of a (n, c) attribute; one component for
    (n,)), over all frames: :func:`igltut.viewer.steps.encode`. Half the bytes
    of float32 positions; a value moves by at most scale / 2, 1 / 131070 of
    the frames' extent along that axis (0.008 px of a 1000 px view). The
    attribute itself stays float32, so bounds, normals and picking in the
    browser see ordinary positions.
    """
    stack = np.stack(frames)
    q, lo, scale = steps.encode(stack, stack.shape[-1] if stack.ndim >= 3 else 1)
    return list(q), lo, scale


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


def check_fps(fps):
    """Check the play button's frames per second: a finite number > 0 (not a bool); return it."""
    if isinstance(fps, bool) or not isinstance(fps, (int, float, np.integer, np.floating)) \
            or not np.isfinite(fps) or fps <= 0:
        raise ValueError(f"fps must be a positive number, got {fps!r}")
    return fps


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
    check_fps(fps)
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
                        interval=max(1, round(1000 / float(fps))),
                        description="play", show_repeat=True)
    slider = widgets.IntSlider(value=0, min=0, max=count - 1, step=1,
                               description=str(description), continuous_update=True)
    box = FramePlayerBox([play, slider, player])
    box.links = (widgets.jslink((play, "value"), (slider, "value")),
                 widgets.jslink((slider, "value"), (player, "frame")))
    return box
