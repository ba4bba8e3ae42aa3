"""The declared option set: defaults, scopes, checks, no leaking between calls."""

import pytest

from igltut.viewer import options as opts


def test_mesh_defaults_are_the_declared_ones():
    o = opts.resolve(opts.MESH)
    assert o["flat"] is True and o["wireframe"] is False
    assert o["wire_color"] == "black" and o["side"] == "auto"
    assert o["colormap"] == "viridis" and o["normalize"] == (None, None)
    assert o["opacity"] == 1.0 and o["color_location"] == "auto"
    assert "line_color" not in o and "width" not in o


def test_view_defaults():
    o = opts.resolve(opts.VIEW)
    assert (o["width"], o["height"], o["fov"], o["colorbar"], o["title"]) == (600, 600, 30.0, True, None)


def test_later_layers_win_and_nothing_leaks():
    a = opts.resolve(opts.MESH, {"wireframe": True}, {"wireframe": False, "opacity": 0.5})
    assert a["wireframe"] is False and a["opacity"] == 0.5
    a["flat"] = "mutated"
    b = opts.resolve(opts.MESH)
    assert b["flat"] is True and b["opacity"] == 1.0
    assert opts.OPTIONS["flat"].default is True


def test_other_scopes_keys_are_accepted_and_ignored():
    o = opts.resolve(opts.LINES, {"wireframe": True, "line_color": "blue", "width": 300})
    assert o["line_color"] == "blue"
    assert "wireframe" not in o and "width" not in o


def test_unknown_option_names_the_closest():
    with pytest.raises(ValueError, match=r"unknown option 'wirefrme'; did you mean 'wireframe'"):
        opts.resolve(opts.MESH, {"wirefrme": True})
    with pytest.raises(ValueError, match=r"Known options: .*point_size"):
        opts.check_names({"nothing_like_it": 1})


@pytest.mark.parametrize("key, value, message", [
    ("width", 10, r"option 'width' must be a number of pixels in 16..8192, got 10"),
    ("height", True, r"option 'height' must be a number of pixels"),
    ("opacity", 1.5, r"option 'opacity' must be a number in 0..1, got 1.5"),
    ("side", "left", r"option 'side' must be one of \('auto', 'front', 'back', 'double'\), got 'left'"),
    ("color_location", "edge", r"option 'color_location' must be one of"),
    ("normalize", [2, 1], r"option 'normalize' needs vmin <= vmax, got \[2, 1\]"),
    ("normalize", [0, float("nan")], r"option 'normalize' ends must be finite"),
    ("normalize", 3, r"option 'normalize' must be \[vmin, vmax\], got 3"),
    ("fov", 0, r"option 'fov' must be a number of degrees in 1..170, got 0"),
    ("line_width", -1, r"option 'line_width' must be a positive number, got -1"),
    ("point_size", 0, r"option 'point_size' must be a positive number or None, got 0"),
])
def test_values_are_checked(key, value, message):
    scope = next(s for s in (opts.VIEW, opts.MESH, opts.LINES, opts.POINTS) if s in opts.OPTIONS[key].scopes)
    with pytest.raises(ValueError, match=message):
        opts.resolve(scope, {key: value})


def test_normalize_with_open_ends():
    assert opts.resolve(opts.MESH, {"normalize": [None, 3]})["normalize"] == (None, 3.0)
    assert opts.resolve(opts.MESH, {"normalize": (-1, None)})["normalize"] == (-1.0, None)
    assert opts.resolve(opts.MESH, {"normalize": None})["normalize"] == (None, None)


def test_pixel_sizes_become_ints():
    assert opts.resolve(opts.VIEW, {"width": 300.0})["width"] == 300


def test_describe_lists_every_option():
    text = opts.describe()
    assert len(text.splitlines()) == len(opts.OPTIONS)
    for name in opts.OPTIONS:
        assert name in text


# -- typed values, checked at the call, naming the option and the value -------------------
import math
import warnings

import numpy as np

from _meshes import icosphere
from igltut.viewer import Options, Viewer, plot, subplot

V, F = icosphere(1)


def test_the_typeddict_is_the_table():
    from typing import get_type_hints
    assert set(get_type_hints(Options)) == set(opts.OPTIONS)
    assert list(opts.OPTIONS)[:2] == ["width", "height"]
    for name, o in opts.OPTIONS.items():
        assert o.kind in opts.CHECKS, name
        assert o.scopes and set(o.scopes) <= {opts.VIEW, opts.MESH, opts.LINES, opts.POINTS, opts.TEXT}, name
        assert o.doc, name
        if o.default is not None:  # every default passes its own check
            assert opts.check_value(name, o.default) == (tuple(o.default) if o.kind == "range" else o.default)


@pytest.mark.parametrize("call, message", [
    (lambda: plot(V, F, shading={"wireframe": "no"}), r"option 'wireframe' must be True or False, got 'no'"),
    (lambda: plot(V, F, wireframe=1), r"option 'wireframe' must be True or False, got 1"),
    (lambda: plot(V, F, V[:, 0], colorbar="off"), r"option 'colorbar' must be True or False, got 'off'"),
    (lambda: plot(V, F, point_size=math.inf), r"option 'point_size' must be a positive number or None, "
                                             r"got inf \(sizes must be finite\)"),
    (lambda: plot(V, F, point_size=float("nan")), r"option 'point_size' must be a positive number"),
    (lambda: plot(V, F, background="notacolour"), r"option 'background' is not a colour: 'notacolour'"),
    (lambda: plot(V, F, wire_color="notacolour"), r"option 'wire_color' is not a colour: 'notacolour'"),
    (lambda: plot(V, F, color=(1j, 0, 0)), r"option 'color' is not a colour"),
    (lambda: plot(V, F, colormap="virdis"), r"option 'colormap': unknown colormap 'virdis'; did you mean 'viridis'"),
    (lambda: plot(V, F, width=300.5), r"option 'width' must be a number of pixels in 16..8192, got 300.5"),
    (lambda: plot(V, F, opacity=np.inf), r"option 'opacity' must be a number in 0..1, got inf"),
    (lambda: plot(V, F, side="DoubleSided"), r"option 'side' must be one of .* \(or 'FrontSide', "),
    (lambda: Viewer(settings="x"), r"settings must be a dict of options, got str"),
    (lambda: plot(V, F, shading=["wireframe"]), r"shading must be a dict of options, got list"),
    (lambda: Viewer().add_points(V, point_size=-1), r"option 'point_size' must be a positive number or None, got -1"),
    (lambda: subplot(V, F, s=[1, 2, 0], line_width=0), r"option 'line_width' must be a positive number, got 0"),
])
def test_bad_values_raise_at_the_call(call, message):
    with pytest.raises(opts.OptionError, match=message):
        call()


def test_option_errors_are_value_and_type_errors():
    assert issubclass(opts.OptionError, ValueError) and issubclass(opts.OptionError, TypeError)


def test_options_of_other_scopes_are_checked_too():
    # a mesh ignores point options, but a bad one is still an error (not silently kept)
    with pytest.raises(opts.OptionError, match="point_color"):
        plot(V, F, point_color="nope")


def test_complex_colour_arrays_are_rejected_not_truncated():
    with pytest.raises(ValueError, match="complex"):
        plot(V, F, V[:, 0] + 1j)
    with pytest.raises(ValueError, match="complex"):
        plot(V, F, np.ones((len(V), 3)) * (1 + 0j))


def test_canonical_values():
    assert opts.check({"side": "DoubleSide", "fov": 45, "bbox": np.bool_(True)}) == \
        {"side": "double", "fov": 45.0, "bbox": True}
    assert opts.resolve(opts.MESH, {"side": "FrontSide"})["side"] == "front"
    assert opts.resolve(opts.MESH, {"side": "BackSide"})["side"] == "back"


def test_widths_above_one_pixel_and_no_effect_keys_warn_with_what_to_use():
    with pytest.warns(UserWarning, match=r"'wire_width' = 3: WebGL draws lines 1 pixel wide"):
        opts.check({"wire_width": 3})
    with pytest.warns(UserWarning, match=r"'reflectivity' has no effect: .*use roughness and metalness"):
        opts.check({"reflectivity": 0.5})
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # meshplot's defaults (wire_width 0.03) say nothing
        opts.check({"wire_width": 0.03, "reflectivity": 1.0, "line_width": 1})


def test_the_saved_page_gets_every_option_of_an_object():
    from igltut.viewer import html
    p = Viewer()
    p.add_mesh(V, F, wire_color=(0, 0, 1), normalize=[0, None])
    p.add_lines(V[:3], V[3:6])
    p.add_points(V)
    objs = html.payload([p.scene])[0]["views"][0]["objects"]
    for obj, scope in zip(objs, (opts.MESH, opts.LINES, opts.POINTS)):
        assert set(obj["style"]) == set(opts.resolve(scope))
    assert objs[0]["style"]["wire_color"] == "#0000ff" and objs[0]["style"]["normalize"] == [0.0, None]
    assert objs[1]["style"]["line_color"] == "#ff0000"
