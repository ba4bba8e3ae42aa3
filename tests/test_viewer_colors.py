"""Colour arguments resolved to uniform / scalar codes / RGB bytes, the LUT and the colorbar ticks."""

import matplotlib
import numpy as np
import pytest

from igltut.viewer import colors as C

COUNTS = {"vertex": 4, "face": 6}


def test_quantize_known_values():
    codes = C.quantize([0.0, 0.5, 1.0, 0.25, -3.0, 7.0], 0.0, 1.0)
    assert codes.dtype == np.uint8
    assert codes.tolist() == [0, 127, 254, 64, 0, 254]  # 0.5*254 = 127, 0.25*254 = 63.5 -> 64 (rint)


def test_quantize_nan_and_inf_get_the_nan_code():
    codes = C.quantize([np.nan, np.inf, -np.inf, 2.0], 0.0, 4.0)
    assert codes.tolist() == [255, 255, 255, 127]
    assert C.NAN_CODE == 255 and C.LEVELS == 255


def test_quantize_constant_range_is_the_middle_level():
    assert C.quantize([3.0, 3.0, np.nan], 3.0, 3.0).tolist() == [127, 127, 255]


def test_scalar_range_with_none_ends():
    v = np.array([-2.0, 1.0, np.nan, 5.0, np.inf])
    assert C.scalar_range(v) == (-2.0, 5.0)
    assert C.scalar_range(v, (None, 3.0)) == (-2.0, 3.0)
    assert C.scalar_range(v, (0.0, None)) == (0.0, 5.0)
    assert C.scalar_range(v, (-1.0, 1.0)) == (-1.0, 1.0)
    assert C.scalar_range(v, (10.0, None)) == (10.0, 10.0)   # given end beyond the data
    assert C.scalar_range(np.array([np.nan])) == (0.0, 0.0)


def test_none_is_the_default_colour():
    spec = C.resolve(None, COUNTS, default="#f2c84b")
    assert spec.kind == "uniform" and spec.count == 0
    assert np.allclose(spec.color, [0xf2 / 255, 0xc8 / 255, 0x4b / 255])
    assert spec.summary() == "#f2c84b"


@pytest.mark.parametrize("c, name", [("red", "red"), ((0, 0, 1), "blue"), ("#00ff00", "lime"),
                                     ([0.5, 0.5, 0.5], "gray")])
def test_one_colour(c, name):
    spec = C.resolve(c, COUNTS, default="red")
    assert spec.kind == "uniform" and spec.summary() == name


def test_per_vertex_and_per_face_scalars():
    v = C.resolve([0.0, 1.0, 2.0, 4.0], COUNTS, default="red")
    assert (v.kind, v.location, v.vmin, v.vmax) == ("scalar", "vertex", 0.0, 4.0)
    assert v.codes.tolist() == [0, 64, 127, 254]  # 63.5 -> 64
    f = C.resolve(np.arange(6.0), COUNTS, default="red")
    assert (f.kind, f.location, f.count) == ("scalar", "face", 6)
    assert f.summary() == "per-face scalar 0..5, viridis"


def test_n_equal_m_defaults_to_vertex_and_location_forces_face():
    counts = {"vertex": 3, "face": 3}
    assert C.resolve([1.0, 2.0, 3.0], counts, default="red").location == "vertex"
    assert C.resolve([1.0, 2.0, 3.0], counts, default="red", location="face").location == "face"
    with pytest.raises(ValueError, match="c has 3 entries but there are 4 vertices"):
        C.resolve([1.0, 2.0, 3.0], COUNTS, default="red", location="vertex")


def test_wrong_length_states_the_accepted_sizes():
    with pytest.raises(ValueError, match=r"c has 5 entries; expected 4 \(one per vertex\) or "
                                         r"6 \(one per face\), or a single colour"):
        C.resolve(np.zeros(5), COUNTS, default="red")
    with pytest.raises(ValueError, match=r"\(k, 3\) RGB with k = 4 or 6, got shape \(4, 2\)"):
        C.resolve(np.zeros((4, 2)), COUNTS, default="red")


def test_rgb_floats_and_bytes():
    f = C.resolve([[1, 0, 0], [0, 0.5, 0], [0, 0, 1], [2, -1, 0]], COUNTS, default="red")
    assert f.kind == "rgb" and f.location == "vertex" and f.rgb.dtype == np.uint8
    assert f.rgb.tolist() == [[255, 0, 0], [0, 128, 0], [0, 0, 255], [255, 0, 0]]
    b = C.resolve(np.array([[10, 20, 30]] * 6), COUNTS, default="red")
    assert b.location == "face" and b.rgb[0].tolist() == [10, 20, 30]
    with pytest.raises(ValueError, match="integer RGB must lie in 0..255"):
        C.resolve(np.array([[0, 0, 300]] * 4), COUNTS, default="red")


def test_lut_rows_equal_matplotlibs_colormap():
    table = C.lut("viridis", nan_color="#ff00ff")
    assert table.shape == (256, 4) and table.dtype == np.uint8
    expected = np.round(matplotlib.colormaps["viridis"](np.linspace(0, 1, 255)) * 255).astype(np.uint8)
    assert np.array_equal(table[:255], expected)
    assert table[0, :3].tolist() == [68, 1, 84]       # viridis starts dark purple
    assert table[254, :3].tolist() == [253, 231, 37]  # and ends yellow
    assert table[255].tolist() == [255, 0, 255, 255]  # the NaN colour
    assert np.array_equal(C.lut("coolwarm")[:255],
                          np.round(matplotlib.colormaps["coolwarm"](np.linspace(0, 1, 255)) * 255))


def test_unknown_colormap_suggests_close_names():
    with pytest.raises(ValueError, match=r"unknown colormap 'virdis'; did you mean 'viridis'"):
        C.resolve([1.0, 2.0, 3.0, 4.0], COUNTS, default="red", colormap_name="virdis")


def test_nan_colour_and_summary_count():
    spec = C.resolve([0.0, np.nan, 1.0, np.inf], COUNTS, default="red", nan_color="gray")
    assert spec.codes.tolist() == [0, 255, 254, 255]
    assert spec.lut()[255, :3].tolist() == [128, 128, 128]
    assert spec.summary() == "per-vertex scalar 0..1, viridis, 2 non-finite"


def test_normalize_is_honoured():
    spec = C.resolve([0.0, 1.0, 2.0, 3.0], COUNTS, default="red", normalize=(1.0, 2.0))
    assert (spec.vmin, spec.vmax) == (1.0, 2.0)
    assert spec.codes.tolist() == [0, 0, 254, 254]


def test_ticks_and_fmt():
    spec = C.resolve([-0.191, 0.0, 0.1, 0.209], COUNTS, default="red")
    assert spec.ticks() == [-0.1, 0.0, 0.1, 0.2]
    assert spec.summary() == "per-vertex scalar -0.191..0.209, viridis"
    assert C.fmt(-0.0) == "0" and C.fmt(12345.0) == "1.23e+04"
    const = C.resolve([2.0] * 4, COUNTS, default="red")
    assert const.ticks() == [2.0]


def test_bad_colour_argument():
    with pytest.raises(ValueError, match="c must be a colour, scalars or RGB rows"):
        C.resolve(["a", "b", "c", "d"], COUNTS, default="red")
    with pytest.raises(ValueError, match="is not a colour: 'notacolour'"):
        C.resolve("notacolour", COUNTS, default="red")


def _quantize_reference(values, vmin, vmax):
    """The one-shot formula quantize implements block by block."""
    v = np.asarray(values, dtype=np.float64)
    finite = np.isfinite(v)
    if vmax > vmin:
        with np.errstate(over="ignore"):
            t = np.rint(np.clip((np.where(finite, v, vmin) - vmin) * (C.LEVELS - 1) / (vmax - vmin),
                                0, C.LEVELS - 1)).astype(np.uint8)
    else:
        t = np.full(v.shape, (C.LEVELS - 1) // 2, dtype=np.uint8)
    t[~finite] = C.NAN_CODE
    return t


def test_quantize_blockwise_equals_the_formula_across_block_edges():
    rng = np.random.default_rng(3)
    n = 2 * C._QUANT_BLOCK + 17
    v = rng.normal(size=n) * 3
    v[[0, C._QUANT_BLOCK - 1, C._QUANT_BLOCK, n - 1]] = [np.nan, np.inf, -np.inf, np.nan]
    v[5] = 1e308  # finite, but a block sum overflows: the exact test then runs
    v[6] = 1e308
    for vmin, vmax in ((-2.0, 2.0), (0.0, 0.0), (-1e-3, 1e-3)):
        assert np.array_equal(C.quantize(v, vmin, vmax), _quantize_reference(v, vmin, vmax))
    clean = rng.random(n)
    assert np.array_equal(C.quantize(clean, 0.0, 1.0), _quantize_reference(clean, 0.0, 1.0))
    assert C.quantize(np.zeros((0,)), 0.0, 1.0).shape == (0,)


def test_lut_is_cached_and_read_only():
    a = C.lut("viridis", "#ff00ff")
    assert C.lut("viridis", (1.0, 0.0, 1.0)) is a
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 1
    assert C.lut("viridis", "red")[C.NAN_CODE].tolist() == [255, 0, 0, 255]


def test_scalar_values_are_not_copied_nor_written():
    c = np.linspace(0.0, 1.0, 12)
    before = c.copy()
    spec = C.resolve(c, {"vertex": 12}, default="gold")
    assert np.shares_memory(spec.values, c) and np.array_equal(c, before)
