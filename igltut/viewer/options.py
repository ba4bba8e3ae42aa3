"""The declared set of style options: one entry per option, everything else derived.

Every option is ONE line of the :class:`Options` ``TypedDict`` below::

    wireframe: Annotated[bool, Option("bool", False, MESH, "draw the mesh edges on top")]

The annotation gives the Python type (editors complete ``shading={...}`` and
``**options`` keys through it), and the :class:`Option` gives the kind of
check, the default, the scopes (the objects it applies to) and a one-line
meaning. :data:`OPTIONS` (name -> Option), the checks at call time,
:func:`describe`, the defaults and the saved page's ``style`` dict
(:func:`style_json`) all come from that table.

Adding an option:

1. one line in :class:`Options` (name, type, ``Option(kind, default, scopes, doc, ...)``);
2. the live view draws it from ``obj.style[name]`` (object scopes) or
   ``scene.options[name]`` (``VIEW``) in ``igltut/viewer/widget.py``;
3. the saved page draws it from ``o.style.<name>`` (object scopes; already
   shipped) in ``igltut/viewer/static/igltut-view.js``; a ``VIEW`` option is
   shipped by ``_view`` in ``igltut/viewer/html.py``.

Nothing else: validation, errors, defaults, the keyword types and
``describe_options()`` follow from the line. A test in
``tests/test_viewer_options.py`` checks every entry's default against its own check.

Checks (run when the option is passed, not when the view is drawn; every
error is an :class:`OptionError`, a ``ValueError`` and a ``TypeError``,
naming the option and the bad value):

- ``bool``: ``True`` or ``False`` only (``"no"`` and ``0`` are errors).
- ``pixels``: a whole number of pixels in ``low..high``.
- ``number``: a finite real number in ``low..high``.
- ``size``: a finite real number > 0 (``None`` too where ``none_ok``).
- ``color``: anything matplotlib reads as a colour (name, ``'#rrggbb'``,
  RGB triple), parsed at once.
- ``choice``: one of ``choices``; ``aliases`` maps other spellings (such as
  meshplot's three.js names ``"DoubleSide"``) to them.
- ``colormap``: a matplotlib colormap name. ``text``: a string or ``None``.
  ``range``: ``[vmin, vmax]``, either end ``None``.

An unknown option raises naming the closest known ones (meshplot silently
drops them). An option whose value the browser cannot honour (``drawn_max``:
WebGL draws lines 1 pixel wide on most systems) or that has no effect
(``no_effect``) is accepted with a ``UserWarning`` that says what to use
instead.
"""

import difflib
import warnings
from dataclasses import dataclass, field
from typing import Annotated, Any, Optional, Sequence, Tuple, TypedDict, Union

try:  # keyword types: ``**options: Unpack[Options]`` (Python 3.11; typing_extensions before)
    from typing import Unpack  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover - Python 3.10
    from typing_extensions import Unpack  # noqa: F401

from .. import _validate

VIEW, MESH, LINES, POINTS, TEXT = "view", "mesh", "lines", "points", "text"
ALL = (MESH, LINES, POINTS)

#: a colour: a name ('red'), '#rrggbb', or an RGB triple of floats in 0..1
Color = Union[str, Tuple[float, float, float]]


class OptionError(ValueError, TypeError):
    """A bad option name or value (both a ValueError and a TypeError)."""


@dataclass(frozen=True)
class Option:
    """One option: its kind of check, default, scopes and meaning (see the module docstring)."""

    kind: str
    default: Any
    scopes: Union[str, tuple]
    doc: str
    low: Optional[float] = None
    high: Optional[float] = None
    unit: str = ""
    choices: tuple = ()
    aliases: dict = field(default_factory=dict)
    none_ok: bool = False
    drawn_max: Optional[float] = None   # the largest value browsers draw; above it: a warning
    no_effect: Optional[str] = None     # accepted for meshplot's code, draws nothing: this warning says why

    def __post_init__(self):
        if isinstance(self.scopes, str):
            object.__setattr__(self, "scopes", (self.scopes,))


_THIN = ("WebGL draws lines 1 pixel wide in most browsers (ANGLE on Windows, macOS and "
         "SwiftShader ignore wider ones), so the view shows 1-pixel lines")


class Options(TypedDict, total=False):
    """Every style option, as ``shading={...}`` or keyword arguments (the one table)."""

    # the view (one renderer)
    width: Annotated[int, Option("pixels", 600, VIEW, "canvas width in pixels", 16, 8192, "pixels")]
    height: Annotated[int, Option("pixels", 600, VIEW, "canvas height in pixels", 16, 8192, "pixels")]
    background: Annotated[Color, Option("color", "#ffffff", VIEW, "background colour")]
    colorbar: Annotated[bool, Option("bool", True, VIEW, "show a colorbar beside scalar-coloured views")]
    title: Annotated[Optional[str], Option("text", None, VIEW, "text shown above the view")]
    fov: Annotated[float, Option("number", 30.0, VIEW, "camera's vertical field of view in degrees",
                                 1, 170, "degrees")]
    scale: Annotated[float, Option(
        "size", 1.5, VIEW, "camera distance of the initial framing, in meshplot's unit (1.5 is the "
        "default framing, 3 twice as far)")]
    antialias: Annotated[bool, Option("bool", True, VIEW, "smooth edges (WebGL multisampling)")]
    camera: Annotated[str, Option(
        "choice", "perspective", VIEW, "'perspective' or 'orthographic' (parallel projection: a flat uv "
        "domain seen from +z keeps its proportions and fills the view)",
        choices=("perspective", "orthographic"))]
    # meshes
    color: Annotated[Color, Option("color", "#f2c84b", MESH, "colour of a mesh drawn without c=")]
    flat: Annotated[bool, Option("bool", True, MESH, "flat shading (one normal per face) instead of smooth")]
    wireframe: Annotated[bool, Option("bool", False, MESH, "draw the mesh edges on top")]
    wire_color: Annotated[Color, Option("color", "black", MESH, "colour of the wireframe and of the bbox")]
    wire_width: Annotated[float, Option("size", 1.0, MESH, "wireframe width in pixels (1 on most systems)",
                                        drawn_max=1.0)]
    bbox: Annotated[bool, Option("bool", False, MESH, "draw the mesh's bounding box (in wire_color)")]
    side: Annotated[str, Option(
        "choice", "auto", MESH, "faces drawn: 'front', 'back', 'double', or 'auto': one side "
        "(the one facing out) for an opaque, closed, consistently oriented mesh, else both "
        "(the same picture from outside, half the triangles to draw); decided when the faces "
        "are given, kept by vertex updates",
        choices=("auto", "front", "back", "double"),
        aliases={"FrontSide": "front", "BackSide": "back", "DoubleSide": "double"})]
    roughness: Annotated[float, Option("number", 0.8, MESH,
                                       "material roughness, 0..1 (high: no glare over pseudocolour)", 0, 1)]
    metalness: Annotated[float, Option("number", 0.0, MESH, "material metalness, 0..1", 0, 1)]
    reflectivity: Annotated[float, Option(
        "number", 1.0, MESH, "meshplot's key, no effect (use roughness and metalness)", 0, 1,
        no_effect="three.js's standard material has no reflectivity (meshplot's had no effect either); "
                  "use roughness and metalness")]
    checker_size: Annotated[Optional[float], Option(
        "size", None, MESH, "side of one square of the uv checkerboard (uv=, no c=), in uv units; "
        "None: 1/16 of the uv coordinates' larger extent", none_ok=True)]
    color_location: Annotated[str, Option(
        "choice", "auto", MESH, "'vertex' or 'face' for scalar/RGB colours; 'auto' decides by length, "
        "preferring 'vertex' when #vertices == #faces", choices=("auto", "vertex", "face"))]
    # lines and edges
    line_color: Annotated[Color, Option("color", "red", LINES, "colour of lines without c=")]
    line_width: Annotated[float, Option("size", 1.0, LINES, "line width in pixels (1 on most systems)",
                                        drawn_max=1.0)]
    # points
    point_color: Annotated[Color, Option("color", "red", POINTS, "colour of points without c=")]
    point_size: Annotated[Optional[float], Option(
        "size", None, POINTS, "point size in scene units; None: 1% of the scene's size", none_ok=True)]
    point_shape: Annotated[str, Option("choice", "square", POINTS, "'square' or 'circle'",
                                       choices=("square", "circle"))]
    # text labels (add_text)
    text_color: Annotated[Color, Option("color", "black", TEXT, "colour of text labels")]
    text_size: Annotated[float, Option("number", 14, TEXT, "font size of text labels in CSS pixels",
                                       4, 200, "pixels")]
    # colours, for every kind of object
    colormap: Annotated[str, Option("colormap", "viridis", ALL, "matplotlib colormap name for scalar colours")]
    normalize: Annotated[Optional[Sequence[Optional[float]]], Option(
        "range", (None, None), ALL,
        "[vmin, vmax] of the colour range; None at either end: the data's min or max")]
    nan_color: Annotated[Color, Option("color", "#ff00ff", ALL,
                                       "colour of NaN and inf scalars (left out of the range)")]
    opacity: Annotated[float, Option("number", 1.0, ALL, "opacity, 0 (invisible) .. 1 (opaque)", 0, 1)]


def _table():
    from typing import get_type_hints
    hints = get_type_hints(Options, include_extras=True)
    return {name: next(m for m in hint.__metadata__ if isinstance(m, Option)) for name, hint in hints.items()}


#: name -> Option, in declaration order (derived from :class:`Options`)
OPTIONS = _table()

SIDES = OPTIONS["side"].choices
COLOR_LOCATIONS = OPTIONS["color_location"].choices
CAMERAS = OPTIONS["camera"].choices


# -------------------------------------------------------------------- checks
# Each kind's check is a validator of igltut/_validate.py (colours and colormaps: of
# igltut/viewer/colors.py), called with the option's name; its error becomes an OptionError.
def _check_bool(name, v, o):
    return _validate.boolean(v, name)


def _check_pixels(name, v, o):
    return _validate.whole_number_in(v, name, o.low, o.high, o.unit)


def _check_number(name, v, o):
    return _validate.number_in(v, name, o.low, o.high, o.unit)


def _check_size(name, v, o):
    return _validate.size(v, name, o.none_ok)


def _check_color(name, v, o):
    from . import colors
    colors.rgb(v, name)
    return v


def _check_choice(name, v, o):
    if isinstance(v, str) and v in o.aliases:
        return o.aliases[v]
    if isinstance(v, str) and v in o.choices:
        return v
    also = f" (or {', '.join(map(repr, o.aliases))})" if o.aliases else ""
    raise ValueError(f"{name} must be one of {o.choices}, got {v!r}{also}")


def _check_colormap(name, v, o):
    from . import colors
    try:
        colors.colormap(v)
    except ValueError as e:
        raise ValueError(f"{name}: {e}") from None
    return v


def _check_text(name, v, o):
    return _validate.text(v, name)


def _check_range(name, v, o):
    return _validate.value_range(v, name)


CHECKS = {"bool": _check_bool, "pixels": _check_pixels, "number": _check_number, "size": _check_size,
          "color": _check_color, "choice": _check_choice, "colormap": _check_colormap,
          "text": _check_text, "range": _check_range}


def _fmt(x):
    return f"{x:g}"


def check_value(name, value):
    """The checked (canonical) value of option ``name``; OptionError naming both if bad."""
    o = OPTIONS[name]
    try:
        out = CHECKS[o.kind](f"option {name!r}", value, o)
    except (TypeError, ValueError) as e:
        raise OptionError(str(e)) from None
    if o.drawn_max is not None and out is not None and out > o.drawn_max:
        # one location and one text per value: Python's default filter shows it once
        warnings.warn(f"option {name!r} = {_fmt(out)}: {_THIN}; use a darker or contrasting colour "
                      "to make lines stand out", UserWarning, stacklevel=2)
    if o.no_effect and out != o.default:
        warnings.warn(f"option {name!r} has no effect: {o.no_effect}", UserWarning, stacklevel=2)
    return out


def _unknown(name, known):
    close = difflib.get_close_matches(str(name), known, n=3, cutoff=0.5)
    hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
    return OptionError(f"unknown option {name!r}{hint} Known options: {', '.join(sorted(known))}")


def check_names(options, scopes=None):
    """Raise OptionError for any key of ``options`` not declared (for ``scopes``, if given)."""
    known = [k for k, o in OPTIONS.items() if scopes is None or set(o.scopes) & set(scopes)]
    for name in options:
        if name not in known:
            raise _unknown(name, known)


def check(options, name="shading"):
    """Check a dict of options (names and values, whatever their scope); return the canonical dict.

    ``name`` is the argument the dict came in (named when it is not a dict).
    """
    if options is None:
        return {}
    if not isinstance(options, dict):
        raise OptionError(f"{name} must be a dict of options, got {type(options).__name__}")
    check_names(options)
    return {k: check_value(k, v) for k, v in options.items()}


def resolve(scope, *layers):
    """Defaults of ``scope`` updated by each dict in ``layers`` (later wins); returns a new dict.

    Keys declared for another scope are checked and ignored (a ``shading``
    dict may carry mesh and line options at once, as in meshplot); unknown
    keys and bad values raise :class:`OptionError`.
    """
    out = {k: o.default for k, o in OPTIONS.items() if scope in o.scopes}
    for layer in layers:
        if layer:
            out.update({k: v for k, v in check(layer).items() if k in out})
    return out


def style_json(style):
    """A resolved option dict as JSON for the saved page: colours as '#rrggbb', ranges as lists.

    The page's renderer (static/igltut-view.js) reads every option of an
    object from this one dict (``o.style.<name>``), so a new option reaches it
    without any change to igltut/viewer/html.py.
    """
    from . import colors
    out = {}
    for k, v in style.items():
        kind = OPTIONS[k].kind
        out[k] = colors.hex_color(v) if kind == "color" else list(v) if kind == "range" else v
    return out


def describe():
    """A table of every option: name, default, scopes and meaning (for docs and help())."""
    rows = [f"{name:15} {o.default!r:12} {'/'.join(o.scopes):18} {o.doc}" for name, o in OPTIONS.items()]
    return "\n".join(rows)
