"""The declared set of style options, their defaults and their checks.

Every option the viewer understands is listed here once, with its default,
the objects it applies to and a one-line meaning. An unknown option raises a
``ValueError`` naming the closest known ones (meshplot silently drops them),
and defaults are copied per call, so nothing leaks from one call to the next.
"""

import difflib
from dataclasses import dataclass
from typing import Any

VIEW, MESH, LINES, POINTS, TEXT = "view", "mesh", "lines", "points", "text"


@dataclass(frozen=True)
class Option:
    default: Any
    scopes: tuple
    doc: str


OPTIONS = {
    # the view (one renderer)
    "width": Option(600, (VIEW,), "canvas width in pixels"),
    "height": Option(600, (VIEW,), "canvas height in pixels"),
    "background": Option("#ffffff", (VIEW,), "background colour"),
    "colorbar": Option(True, (VIEW,), "show a colorbar beside scalar-coloured views"),
    "title": Option(None, (VIEW,), "text shown above the view"),
    "fov": Option(30.0, (VIEW,), "camera's vertical field of view in degrees"),
    "camera": Option("perspective", (VIEW,),
                     "'perspective' or 'orthographic' (parallel projection: a flat uv domain "
                     "seen from +z keeps its proportions and fills the view)"),
    # meshes
    "color": Option("#f2c84b", (MESH,), "colour of a mesh drawn without c="),
    "flat": Option(True, (MESH,), "flat shading (one normal per face) instead of smooth"),
    "wireframe": Option(False, (MESH,), "draw the mesh edges on top"),
    "wire_color": Option("black", (MESH,), "colour of the wireframe"),
    "side": Option("double", (MESH,), "faces drawn: 'front', 'back' or 'double'"),
    "roughness": Option(0.8, (MESH,), "material roughness, 0..1 (high: no glare over pseudocolour)"),
    "metalness": Option(0.0, (MESH,), "material metalness, 0..1"),
    "checker_size": Option(
        None, (MESH,),
        "side of one square of the uv checkerboard (uv=, no c=), in uv units; "
        "None: 1/16 of the uv coordinates' larger extent"),
    "color_location": Option(
        "auto", (MESH,),
        "'vertex' or 'face' for scalar/RGB colours; 'auto' decides by length, "
        "preferring 'vertex' when #vertices == #faces"),
    # lines and edges
    "line_color": Option("red", (LINES,), "colour of lines without c="),
    "line_width": Option(1.0, (LINES,), "line width in pixels (WebGL draws 1 on most systems)"),
    # points
    "point_color": Option("red", (POINTS,), "colour of points without c="),
    "point_size": Option(None, (POINTS,), "point size in scene units; None: 1% of the scene's size"),
    # text labels (add_text)
    "text_color": Option("black", (TEXT,), "colour of text labels"),
    "text_size": Option(14, (TEXT,), "font size of text labels in CSS pixels, 4..200"),
    # colours, for every kind of object
    "colormap": Option("viridis", (MESH, LINES, POINTS), "matplotlib colormap name for scalar colours"),
    "normalize": Option((None, None), (MESH, LINES, POINTS),
                        "[vmin, vmax] of the colour range; None at either end: the data's min or max"),
    "nan_color": Option("#ff00ff", (MESH, LINES, POINTS),
                        "colour of NaN and inf scalars (left out of the range)"),
    "opacity": Option(1.0, (MESH, LINES, POINTS), "opacity, 0 (invisible) .. 1 (opaque)"),
}

SIDES = ("front", "back", "double")
CAMERAS = ("perspective", "orthographic")
COLOR_LOCATIONS = ("auto", "vertex", "face")


def _unknown(name, known):
    close = difflib.get_close_matches(name, known, n=3, cutoff=0.5)
    hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
    return ValueError(f"unknown option {name!r}{hint} Known options: {', '.join(sorted(known))}")


def check_names(options, scopes=None):
    """Raise ValueError for any key of ``options`` not declared (for ``scopes``, if given)."""
    known = [k for k, o in OPTIONS.items() if scopes is None or set(o.scopes) & set(scopes)]
    for name in options:
        if name not in known:
            raise _unknown(name, known)


def resolve(scope, *layers):
    """Defaults of ``scope`` updated by each dict in ``layers`` (later wins); returns a new dict.

    Keys declared for another scope are accepted and ignored (a ``shading``
    dict may carry mesh and line options at once, as in meshplot), unknown
    keys raise ``ValueError``; values are checked.
    """
    out = {k: o.default for k, o in OPTIONS.items() if scope in o.scopes}
    for layer in layers:
        if not layer:
            continue
        check_names(layer)
        out.update({k: v for k, v in layer.items() if k in out})
    _check_values(out)
    return out


def _check_values(o):
    for key in ("width", "height"):
        if key in o:
            v = o[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 16 <= v <= 8192:
                raise ValueError(f"option {key!r} must be a number of pixels in 16..8192, got {v!r}")
            o[key] = int(v)
    for key in ("opacity", "roughness", "metalness"):
        if key in o:
            v = o[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v <= 1:
                raise ValueError(f"option {key!r} must be a number in 0..1, got {v!r}")
    if "fov" in o:
        v = o["fov"]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 1 <= v <= 170:
            raise ValueError(f"option 'fov' must be a number of degrees in 1..170, got {v!r}")
        o["fov"] = float(v)
    for key in ("line_width",):
        if key in o and not (isinstance(o[key], (int, float)) and o[key] > 0):
            raise ValueError(f"option {key!r} must be a positive number, got {o[key]!r}")
    if "point_size" in o and o["point_size"] is not None:
        v = o["point_size"]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
            raise ValueError(f"option 'point_size' must be a positive number or None, got {v!r}")
    if "checker_size" in o and o["checker_size"] is not None:
        v = o["checker_size"]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (v > 0 and v < float("inf")):
            raise ValueError(f"option 'checker_size' must be a positive number or None, got {v!r}")
        o["checker_size"] = float(v)
    if "camera" in o and o["camera"] not in CAMERAS:
        raise ValueError(f"option 'camera' must be one of {CAMERAS}, got {o['camera']!r}")
    if "text_size" in o:
        v = o["text_size"]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 4 <= v <= 200:
            raise ValueError(f"option 'text_size' must be a number of pixels in 4..200, got {v!r}")
        o["text_size"] = float(v)
    if "text_color" in o:
        from .colors import hex_color
        try:
            hex_color(o["text_color"])
        except ValueError:
            raise ValueError(f"option 'text_color' must be a colour, got {o['text_color']!r}") from None
    if "side" in o and o["side"] not in SIDES:
        raise ValueError(f"option 'side' must be one of {SIDES}, got {o['side']!r}")
    if "color_location" in o and o["color_location"] not in COLOR_LOCATIONS:
        raise ValueError(
            f"option 'color_location' must be one of {COLOR_LOCATIONS}, got {o['color_location']!r}")
    if "normalize" in o:
        o["normalize"] = _check_normalize(o["normalize"])
    if "title" in o and o["title"] is not None and not isinstance(o["title"], str):
        raise TypeError(f"option 'title' must be a string or None, got {type(o['title']).__name__}")


def _check_normalize(value):
    if value is None:
        return (None, None)
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise ValueError(f"option 'normalize' must be [vmin, vmax], got {value!r}") from None
    ends = []
    for end in (lo, hi):
        if end is None:
            ends.append(None)
            continue
        try:
            f = float(end)
        except (TypeError, ValueError):
            raise ValueError(f"option 'normalize' ends must be numbers or None, got {end!r}") from None
        if f != f or f in (float("inf"), float("-inf")):
            raise ValueError(f"option 'normalize' ends must be finite, got {end!r}")
        ends.append(f)
    if ends[0] is not None and ends[1] is not None and ends[0] > ends[1]:
        raise ValueError(f"option 'normalize' needs vmin <= vmax, got {value!r}")
    return tuple(ends)


def describe():
    """A table of every option: name, default, scopes and meaning (for docs and help())."""
    rows = [f"{name:15} {o.default!r:12} {'/'.join(o.scopes):18} {o.doc}" for name, o in OPTIONS.items()]
    return "\n".join(rows)
