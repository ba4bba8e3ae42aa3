"""The declared option set: defaults, scopes, checks, no leaking between calls."""

import pytest

from igltut.viewer import options as opts


def test_mesh_defaults_are_the_declared_ones():
    o = opts.resolve(opts.MESH)
    assert o["flat"] is True and o["wireframe"] is False
    assert o["wire_color"] == "black" and o["side"] == "double"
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
    ("side", "left", r"option 'side' must be one of \('front', 'back', 'double'\), got 'left'"),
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
