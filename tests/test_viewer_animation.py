"""frame_player's payload and argument checks (no browser: see tests/browser/test_animation_widget.py)."""

import numpy as np
import pytest

three = pytest.importorskip("pythreejs")
pytest.importorskip("anywidget")

import ipywidgets as widgets  # noqa: E402
from ipywidgets.widgets.widget import _remove_buffers  # noqa: E402

from igltut.viewer.animation import ESM, FramePlayer, FramePlayerBox, frame_player  # noqa: E402

N, K = 50, 7


def _mesh():
    rng = np.random.default_rng(0)
    V = rng.random((N, 3)).astype(np.float32)
    codes = rng.integers(0, 255, N).astype(np.uint8)
    position = three.BufferAttribute(array=V)
    uv = three.BufferAttribute(array=codes, normalized=True)
    geometry = three.BufferGeometry(attributes={"position": position, "uv": uv})
    verts = [V * (1 + k) for k in range(K)]
    cols = [(codes + k).astype(np.uint8) for k in range(K)]
    return position, uv, geometry, verts, cols


def test_payload_is_raw_bytes_one_buffer_per_attribute():
    position, uv, geometry, verts, cols = _mesh()
    box = frame_player({position: verts, uv: cols}, geometry=geometry, quantized=False)
    p = box.player
    assert isinstance(box, FramePlayerBox) and isinstance(p, FramePlayer)
    assert p.count == K
    assert p.dtypes == ["float32", "uint8"] and p.decode == [{}, {}]
    # 12 bytes of position + 1 byte of colour code per vertex and frame
    assert p.frame_bytes == 13 * N == box.frame_bytes
    assert p.payload_bytes == 13 * N * K
    assert [len(b) for b in p.data] == [12 * N * K, N * K]
    # frame k of each attribute is bytes [k * per, (k + 1) * per)
    back = np.frombuffer(p.data[0], dtype=np.float32).reshape(K, N, 3)
    np.testing.assert_array_equal(back[3], verts[3])
    np.testing.assert_array_equal(p.frames(0)[3], verts[3])
    np.testing.assert_array_equal(np.frombuffer(p.data[1], np.uint8).reshape(K, N)[6], cols[6])
    # the bytes travel as binary buffers, not inside the JSON state
    state, paths, buffers = _remove_buffers(p.get_state())
    assert paths == [["data", 0], ["data", 1]]
    assert [len(b) for b in buffers] == [12 * N * K, N * K]
    assert state["data"] == [None, None]  # placeholders; the JSON carries no frame data
    assert p.targets == [position, uv] and p.geometry is geometry


def test_float32_frames_travel_as_uint16_steps_of_their_range():
    position, uv, geometry, verts, cols = _mesh()
    p = frame_player({position: verts, uv: cols}, geometry=geometry).player
    assert p.dtypes == ["uint16", "uint8"]
    # 6 bytes of position (half of float32) + 1 byte of colour code per vertex and frame
    assert p.frame_bytes == 7 * N and [len(b) for b in p.data] == [6 * N * K, N * K]
    stack = np.stack(verts).astype(np.float64)
    lo, hi = stack.reshape(-1, 3).min(axis=0), stack.reshape(-1, 3).max(axis=0)
    np.testing.assert_allclose(p.decode[0]["offset"], lo)
    np.testing.assert_allclose(p.decode[0]["scale"], (hi - lo) / 65535)
    assert p.decode[1] == {}                       # colour codes are shipped as they are
    steps = np.frombuffer(p.data[0], np.uint16).reshape(K, N, 3)
    assert steps.min() == 0 and steps.max() == 65535
    # decoded as the browser does it: within half a step of every value, in every frame
    shown = p.frames(0)
    assert shown.dtype == np.float32 and shown.shape == (K, N, 3)
    err = np.abs(shown - stack).max(axis=(0, 1))
    assert np.all(err <= (hi - lo) / 65535 / 2 * 1.001 + 1e-7), err
    np.testing.assert_array_equal(p.frames(1)[6], cols[6])
    # the decoder is in the page's code
    assert "lo[j % c] + step[j % c] * q[j]" in ESM  # tests/browser/test_animation_widget.py runs it


def test_constant_component_decodes_exactly():
    position, uv, geometry, verts, cols = _mesh()
    flat = [np.column_stack([v[:, :2], np.full(N, 0.25, np.float32)]) for v in verts]  # z = 0.25 always
    p = frame_player({position: flat}, geometry=geometry).player
    assert p.decode[0]["scale"][2] == 0.0 and p.decode[0]["offset"][2] == 0.25
    assert np.all(p.frames(0)[:, :, 2] == np.float32(0.25))


def test_widgets_are_linked_in_the_browser():
    position, uv, geometry, verts, cols = _mesh()
    box = frame_player({uv: cols}, fps=4, description="step")
    play, slider, player = box.children
    assert isinstance(play, widgets.Play) and isinstance(slider, widgets.IntSlider)
    assert (play.min, play.max, play.interval) == (0, K - 1, 250)
    assert (slider.min, slider.max, slider.description) == (0, K - 1, "step")
    assert player.geometry is None and player.frame == 0 and player.shown == -1
    assert (box.play, box.slider, box.player) == (play, slider, player)
    pairs = [(l.source, l.target) for l in box.links]
    assert pairs == [((play, "value"), (slider, "value")), ((slider, "value"), (player, "frame"))]
    assert all(type(l).__name__ == "Link" for l in box.links)  # jslink: runs in the browser
    assert "frames" in repr(box) and f"{N} bytes per frame" in repr(box)


def test_stacked_array_and_tuple_frames():
    position, uv, geometry, verts, cols = _mesh()
    box = frame_player({position: np.stack(verts), uv: tuple(cols)}, geometry=geometry)
    assert box.player.count == K


def test_esm_is_self_contained():
    # nothing imported: no CDN, no URL; the pythreejs models come from the widget manager
    assert "import " not in ESM and "http" not in ESM
    assert "widget_manager" in ESM and "get_model" in ESM and "childchange" in ESM
    assert "computeVertexNormals" in ESM and "export default" in ESM


@pytest.mark.parametrize("bad, message", [
    (lambda p, u, v, c: {}, "non-empty dict"),
    (lambda p, u, v, c: [(p, v)], "non-empty dict"),
    (lambda p, u, v, c: {"position": v}, "BufferAttribute"),
    (lambda p, u, v, c: {p: []}, "non-empty list"),
    (lambda p, u, v, c: {p: v[0]}, "non-empty list"),
    (lambda p, u, v, c: {p: [x.tolist() for x in v]}, "numpy array"),
    (lambda p, u, v, c: {p: [x.astype(np.float64) for x in v]}, "dtype float64; the attribute holds float32"),
    (lambda p, u, v, c: {u: [x.astype(np.int32) for x in c]}, "dtype int32; the attribute holds uint8"),
    (lambda p, u, v, c: {p: [x[:-1] for x in v]}, "shape (49, 3); the attribute's array has shape (50, 3)"),
    (lambda p, u, v, c: {u: [x[:, None] for x in c]}, "shape (50, 1)"),
    (lambda p, u, v, c: {p: v, u: c[:-1]}, "has 6 frames but frames[0] has 7"),
    (lambda p, u, v, c: {p: v[:2] + [np.full_like(v[0], np.nan)]}, "non-finite"),
])
def test_bad_frames_raise(bad, message):
    position, uv, geometry, verts, cols = _mesh()
    with pytest.raises(ValueError, match=_re(message)):
        frame_player(bad(position, uv, verts, cols))


def test_bad_options_raise():
    position, uv, geometry, verts, cols = _mesh()
    for fps in (0, -1, float("nan"), "5", True):
        with pytest.raises(ValueError, match="fps must be a positive number"):
            frame_player({uv: cols}, fps=fps)
    with pytest.raises(ValueError, match="geometry must be a pythreejs.BufferGeometry"):
        frame_player({uv: cols}, geometry=position)
    other = three.BufferAttribute(array=np.zeros(N, np.uint8))
    with pytest.raises(ValueError, match=r"not one of geometry's attributes \(position, uv\)"):
        frame_player({other: [np.zeros(N, np.uint8)]}, geometry=geometry)


def test_big_endian_attribute_raises():
    # pythreejs keeps a big-endian array as given; WebGL reads little-endian only
    a = three.BufferAttribute(array=np.zeros((N, 3), dtype=">f4"))
    with pytest.raises(ValueError, match="no WebGL typed array"):
        frame_player({a: [np.zeros((N, 3), dtype=">f4")]})


def test_float64_frames_for_a_float32_attribute_raise():
    # pythreejs casts a float64 array to float32 (with a warning): frames must match that
    with pytest.warns(UserWarning, match="64-bit"):
        a = three.BufferAttribute(array=np.zeros((N, 3)))
    assert a.array.dtype == np.float32
    with pytest.raises(ValueError, match="dtype float64; the attribute holds float32"):
        frame_player({a: [np.zeros((N, 3))]})
    assert frame_player({a: [np.zeros((N, 3), np.float32)]}, quantized=False).player.dtypes == ["float32"]
    assert frame_player({a: [np.zeros((N, 3), np.float32)]}).player.dtypes == ["uint16"]


def _re(text):
    import re
    return re.escape(text)


def test_both_anywidget_modules_keep_hearing_the_kernel_after_a_late_init():
    """Each module is static/igltut-models.js and static/igltut-late-init.js, then the code it
    shares with the saved page, then its own file; each initialize() re-routes the model's kernel messages
    (tests/browser/test_browser_late_init.py shows that they are lost without it)."""
    from igltut.viewer import labels
    from igltut.viewer._esm import STATIC

    shared = "\n".join((STATIC / f).read_text(encoding="utf-8")
                       for f in ("igltut-models.js", "igltut-late-init.js"))
    for esm, page, own in ((ESM, "igltut-steps.js", "igltut-frame-player.js"),
                           (labels.ESM, "igltut-label-place.js", "igltut-labels.js")):
        files = "\n".join([shared] + [(STATIC / f).read_text(encoding="utf-8") for f in (page, own)])
        code = [line for line in files.splitlines() if line.strip() and not line.strip().startswith("//")]
        assert esm == "\n".join(code) + "\n"          # the files' code lines, in order, no comment lines
        assert esm.count("export default { initialize, render };") == 1
        body = esm.split("function initialize({ model }) {", 1)[1]
        assert body.lstrip().startswith("keepHearingKernel(model);")
