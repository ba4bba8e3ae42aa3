"""frame_player in a real JupyterLab / Notebook 7 in headless Chromium.

A notebook builds a pythreejs sphere (about 2000 vertices, per-vertex uint8
colour codes in a normalized ``uv`` attribute sampling a 256 x 1 colormap
DataTexture) and a ``frame_player`` over 10 frames whose vertices and colours
both change. The tests

* run it, shut the kernel down from the front end, then drag the slider with
  the mouse and press play: the canvas must change, the player must report
  the frame drawn, and the page must send nothing to any kernel;
* execute it with nbclient (``store_widget_state=True``), open the saved file
  WITHOUT running it, shut its fresh kernel down, and do the same: the view
  and the slider must work from the notebook's saved widget state alone.

Skips (or fails under CI=true) through ``conftest.require_browser``.
"""

from __future__ import annotations

import time
from io import BytesIO

import numpy as np
import pytest

from browser_harness import BUILD_DIR, open_notebook

FRAMES = 10

CELLS = [
    ("markdown", "# frame_player: frames switched in the browser"),
    '''\
import numpy as np
import pythreejs as three
from IPython.display import display
from igltut.viewer.animation import frame_player

def sphere(rings=41, segments=50):
    """UV sphere: (rings - 1) * segments + 2 vertices."""
    theta = np.linspace(0, np.pi, rings + 1)[1:-1]
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    V = np.column_stack([np.sin(t).ravel() * np.cos(p).ravel(), np.cos(t).ravel(),
                         np.sin(t).ravel() * np.sin(p).ravel()])
    V = np.vstack([[0, 1, 0], V, [0, -1, 0]])
    F = []
    ring = lambda i, j: 1 + i * segments + j % segments
    for j in range(segments):
        F.append([0, ring(0, j + 1), ring(0, j)])
        F.append([len(V) - 1, ring(rings - 2, j), ring(rings - 2, j + 1)])
    for i in range(rings - 2):
        for j in range(segments):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            F += [[a, b, d], [a, d, c]]
    return V.astype(np.float32), np.array(F, dtype=np.uint32)

V, F = sphere()
K = __FRAMES__
verts = [(V * np.array([1 + 0.6 * k / (K - 1), 1 - 0.45 * k / (K - 1), 1], dtype=np.float32))
         .astype(np.float32) for k in range(K)]
codes = [(((V[:, 1] + 1) / 2 * 254 + 127 * k / (K - 1)) % 255).astype(np.uint8) for k in range(K)]
print(len(V), "vertices", len(F), "faces")
'''.replace("__FRAMES__", str(FRAMES)),
    '''\
lut = np.zeros((1, 256, 4), dtype=np.uint8)
ramp = np.linspace(0, 1, 255)
lut[0, :255, 0] = np.round(255 * ramp)
lut[0, :255, 1] = np.round(255 * (1 - np.abs(2 * ramp - 1)))
lut[0, :255, 2] = np.round(255 * (1 - ramp))
lut[0, :, 3] = 255
texture = three.DataTexture(data=lut, format="RGBAFormat", type="UnsignedByteType",
                            magFilter="NearestFilter", minFilter="NearestFilter")
position = three.BufferAttribute(array=verts[0].copy())
uv = three.BufferAttribute(array=codes[0].copy(), normalized=True)
geometry = three.BufferGeometry(attributes={"position": position, "uv": uv},
                                index=three.BufferAttribute(array=F.ravel()))
mesh = three.Mesh(geometry=geometry, frustumCulled=False,
                  material=three.MeshLambertMaterial(color="#ffffff", map=texture))
camera = three.PerspectiveCamera(position=[0, 0, 4.5], fov=40, aspect=1,
                                 children=[three.DirectionalLight(intensity=0.6, position=[1, 2, 3])])
scene = three.Scene(children=[mesh, camera, three.AmbientLight(intensity=0.55)], background="#ffffff")
renderer = three.Renderer(scene=scene, camera=camera, width=360, height=360,
                          controls=[three.OrbitControls(controlling=camera)])
box = frame_player({position: verts, uv: codes}, geometry=geometry, fps=8)
display(renderer, box)
print(box.frame_bytes, "bytes per frame")
''',
]

# Counts every WebSocket.send of the page, per URL, from the moment it is installed.
_JS_COUNT_SENDS = """
() => {
  if (!window.__igltutSends) {
    window.__igltutSends = [];
    const send = WebSocket.prototype.send;
    WebSocket.prototype.send = function (data) {
      window.__igltutSends.push(this.url);
      return send.call(this, data);
    };
  }
  window.__igltutSends.length = 0;
  return true;
}
"""

_JS_SHUTDOWN = """
async (id) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  await w.sessionContext.shutdown();
  return w.sessionContext.session ? w.sessionContext.session.kernel : null;
}
"""


def _image(png_or_img):
    from PIL import Image
    if isinstance(png_or_img, np.ndarray):
        return png_or_img.astype(np.float64)
    img = png_or_img if not isinstance(png_or_img, bytes) else Image.open(BytesIO(png_or_img))
    return np.asarray(img.convert("RGB"), dtype=np.float64)


def _diff(a, b) -> float:
    """Mean absolute difference of two screenshots, in 0..255 per channel."""
    a, b = _image(a), _image(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.abs(a - b).mean())


def _coloured(img) -> int:
    """Number of distinct colours, a crude check that the view shows the pseudocolour."""
    a = _image(img).astype(np.uint8).reshape(-1, 3)
    return len(np.unique(a, axis=0))


def _shown(page) -> str | None:
    return page.locator(".igltut-frame-player").first.get_attribute("data-shown")


def _wait_shown(page, value: int, timeout: float = 15.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if _shown(page) == str(value):
            return
        time.sleep(0.05)
    page.screenshot(path=str(BUILD_DIR / f"animation-failed-wait-{value}.png"))
    slider = page.locator(".widget-slider .widget-readout").first.text_content()
    raise AssertionError(f"the player shows frame {_shown(page)!r}, expected {value} "
                         f"(slider readout {slider!r}; page in build/browser/)")


def _settle(run, view, timeout: float = 10.0):
    """Screenshot once two consecutive ones agree (the re-render is asynchronous)."""
    prev = view.surface.screenshot()
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        run.page.wait_for_timeout(150)
        cur = view.surface.screenshot()
        if cur == prev:
            return _image(cur)
        prev = cur
    return _image(prev)


def _drag_slider(page, value: int) -> None:
    """Drag the slider's handle with the mouse to ``value`` (of 0..FRAMES - 1).

    (Arrow keys on the focused handle work in JupyterLab but not in Notebook 7,
    where the keys do not reach the slider; the mouse works in both.)
    """
    track = page.locator(".widget-slider .noUi-target").first
    handle = page.locator(".widget-slider .noUi-handle").first
    track.scroll_into_view_if_needed()
    t, h = track.bounding_box(), handle.bounding_box()
    x0, y = h["x"] + h["width"] / 2, h["y"] + h["height"] / 2
    x1 = t["x"] + t["width"] * value / (FRAMES - 1)
    page.mouse.move(x0, y)
    page.mouse.down()
    page.mouse.move(x1, y, steps=10)
    page.mouse.up()


def _kill_kernel_in_page(run, jupyter_server) -> None:
    run.page.evaluate(_JS_SHUTDOWN, run.panel_id)
    deadline = time.monotonic() + 30
    while jupyter_server.api("GET", "/api/kernels"):
        assert time.monotonic() < deadline, "the kernel is still running"
        time.sleep(0.2)


def _drive_without_kernel(run, jupyter_server, tag: str, live: bool = False) -> dict:
    """Kernel off, then the mouse on the slider and the play button; returns measurements.

    ``live``: first move the slider while the kernel is still there (its echoes
    of the linked values must not get in the way), and back to frame 0.
    """
    page = run.page
    view = run.views[0]
    _wait_shown(page, 0)
    if live:
        _drag_slider(page, 2)
        _wait_shown(page, 2)
        _drag_slider(page, 0)
        _wait_shown(page, 0)
        run.wait_widgets_synced()  # the kernel answered the drags: its echoes have arrived
        _wait_shown(page, 0)
    before = _settle(run, view)
    run.save_image(_pil(before), f"{tag}-frame0")
    assert _coloured(before) > 20, "the view does not show the pseudocoloured sphere"

    _kill_kernel_in_page(run, jupyter_server)
    page.evaluate(_JS_COUNT_SENDS)
    console_mark = len(run.console)

    _drag_slider(page, 5)
    _wait_shown(page, 5)
    after_keys = _settle(run, view)
    run.save_image(_pil(after_keys), f"{tag}-frame5-drag")

    page.locator(".widget-play button").first.click()   # play: 5 -> 9, then stops
    _wait_shown(page, FRAMES - 1)
    after_play = _settle(run, view)
    run.save_image(_pil(after_play), f"{tag}-frame9-play")

    sends = page.evaluate("() => window.__igltutSends.slice()")
    kernels = jupyter_server.api("GET", "/api/kernels")
    sync_failures = [e for e in run.console[console_mark:] if e["type"] == "error" and
                     e["text"].startswith(SYNC_FAILURE)]
    return dict(before=before, keys=after_keys, play=after_play, sends=sends, kernels=kernels,
                sync_failures=len(sync_failures), console_mark=console_mark,
                d_keys=_diff(before, after_keys), d_play=_diff(after_keys, after_play))


def _pil(a):
    from PIL import Image
    return Image.fromarray(a.astype(np.uint8))


# Logged by ipywidgets for each slider / play / jslink change once the kernel is
# gone: they still try to save their values to it. Expected after the shutdown.
SYNC_FAILURE = "Could not send widget sync message"
# What marks a message as coming from the player: its ESM runs from a blob: URL
# under anywidget, and its own errors say "igltut frame player".
OURS = ("igltut", "anywidget", "blob:", "frame player")


def _our_errors(run) -> list:
    """Console errors and uncaught page errors from the player or anywidget.

    Not counted: the front ends' and pythreejs's own noise (a DirectionalLight
    makes ipywidgets log "Error setting state: t.on is not a function" with no
    player in the page; Notebook 7 logs file-browser and font errors); those
    are printed by the fixtures.
    """
    found = []
    for m in run.console_errors + run.page_errors:
        blob = f"{m.get('text', '')} {m.get('url', '')} {m.get('stack', '')}"
        if m.get("text", "").startswith(SYNC_FAILURE):
            continue
        if run.classify(m) == "anywidget-late":  # see browser_harness.ANYWIDGET_LATE
            continue
        if any(s in blob for s in OURS):
            found.append(m)
    return found


def _check(m: dict, tag: str) -> None:
    print(f"[animation] {tag}: mean |diff| frame 0->5 (slider) {m['d_keys']:.1f}, 5->9 (play) {m['d_play']:.1f}; "
          f"websocket sends after kernel shutdown: {len(m['sends'])}; "
          f"'{SYNC_FAILURE}' logged {m['sync_failures']} times")
    assert m["kernels"] == [], f"a kernel is running: {m['kernels']}"
    kernel_sends = [u for u in m["sends"] if "/api/kernels" in u]
    assert kernel_sends == [], f"the page sent to a kernel: {kernel_sends}"
    assert m["d_keys"] > 3.0, "the slider did not change the view"
    assert m["d_play"] > 3.0, "the play button did not change the view"
    assert _coloured(m["keys"]) > 20 and _coloured(m["play"]) > 20


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
def test_slider_and_play_switch_frames_with_the_kernel_dead(frontend, notebook_file, run_notebook,
                                                           jupyter_server):
    path = notebook_file(CELLS, name=f"animation_{frontend}.ipynb")
    run = run_notebook(path, frontend=frontend)
    assert not run.errors and not run.unexecuted, (run.errors, run.unexecuted)
    assert not run.widget_errors and not run.pending_widgets, (run.widget_errors, run.pending_widgets)
    assert not _our_errors(run), _our_errors(run)
    assert "2002 vertices" in run.outputs_text(1)
    assert f"{2002 * 7} bytes per frame" in run.outputs_text(2)  # uint16-quantised xyz + 1 colour byte
    assert len(run.views) == 1
    m = _drive_without_kernel(run, jupyter_server, f"{frontend}-live", live=True)
    _check(m, f"{frontend}, kernel shut down")
    assert not _our_errors(run), _our_errors(run)


@pytest.mark.parametrize("frontend", ["lab", "notebook"])
def test_reopened_from_saved_widget_state(frontend, tmp_path, browser, jupyter_server, record_timing):
    import nbclient
    import nbformat

    from browser_harness import make_notebook

    src = make_notebook(tmp_path / f"animation_saved_{frontend}.ipynb", CELLS)
    nb = nbformat.read(src, as_version=4)
    t0 = time.monotonic()
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", store_widget_state=True,
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    record_timing("nbclient execute with widget state", time.monotonic() - t0)
    state = nb.metadata["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]
    players = [s for s in state.values() if s["state"].get("_esm", "").find("igltut frame player") >= 0]
    assert len(players) == 1, "the player's model is not in the saved widget state"
    assert {tuple(b["path"]) for b in players[0]["buffers"]} == {("data", 0), ("data", 1)}
    nbformat.write(nb, src)
    size = src.stat().st_size
    print(f"[animation] saved notebook with widget state: {size} bytes")

    rel = jupyter_server.add_notebook(src)
    # nbclient ran this notebook outside any Jupyter server, so nothing signed it; run in
    # JupyterLab, it would have been signed on saving. Sign it as the server would: this
    # test is about the player restored from saved state, not about trust (that is
    # test_browser_newcomer.py's, with the chapters as a clone brings them).
    jupyter_server.sign(jupyter_server.root / rel)
    run = open_notebook(browser, jupyter_server, rel, frontend=frontend, label=f"{frontend}-reopened")
    try:
        deadline = time.monotonic() + 60
        while True:
            run.refresh()
            if run.views and not run.pending_widgets:
                break
            assert time.monotonic() < deadline, (
                f"no view from the saved state: {run.widget_errors} {run.pending_widgets}")
            time.sleep(0.2)
        run.wait_frames(timeout=30)
        assert not run.widget_errors, run.widget_errors
        assert [c["execution_count"] for c in run.cells if c["type"] == "code"] == [1, 2], \
            "the notebook was not opened as saved"
        m = _drive_without_kernel(run, jupyter_server, f"{frontend}-reopened")
        _check(m, f"{frontend}, reopened from saved state, kernel shut down")
        # Restored models have no comm: nothing even tries to reach a kernel.
        assert m["sync_failures"] == 0
        assert not _our_errors(run), _our_errors(run)
    finally:
        run.close()
        jupyter_server.shutdown_kernels()


def test_quantised_frames_decode_in_the_page_as_in_python(browser):
    """The page's own code (ESM: splitFrames, decodeInto) turns the uint16 steps of each frame
    into the float32 values FramePlayer.frames gives, bit for bit, including a constant axis."""
    import base64

    import pythreejs as three

    from igltut.viewer.animation import ESM, frame_player

    rng = np.random.default_rng(3)
    V = (rng.random((500, 3)) * [40.0, 2.0, 1e-3] - [7.0, 1.0, 0.0]).astype(np.float32)
    V[:, 2] = 0.5                                    # one component constant over every frame
    verts = [(V * [1 + 0.1 * k, 1 - 0.05 * k, 1]).astype(np.float32) for k in range(6)]
    attr = three.BufferAttribute(array=verts[0].copy())
    p = frame_player({attr: verts}).player
    assert p.dtypes == ["uint16"]
    page = browser.new_page()
    try:
        page.goto("about:blank")
        got = page.evaluate("""async ([src, data, dtype, count, q, k]) => {
          const url = URL.createObjectURL(new Blob([src + "\\nexport { splitFrames, decodeInto };"],
                                                   {type: "text/javascript"}));
          const m = await import(url);
          const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
          const frames = m.splitFrames(bytes, dtype, count);
          const a = new Float32Array(frames[k].length);
          m.decodeInto(a, frames[k], q);
          return Array.from(a);
        }""", [ESM, base64.b64encode(p.data[0]).decode(), p.dtypes[0], p.count, p.decode[0], 4])
    finally:
        page.close()
    want = p.frames(0)[4]
    np.testing.assert_array_equal(np.asarray(got, np.float32).reshape(want.shape), want)
    assert np.abs(want.astype(np.float64) - verts[4]).max() <= 46.0 / 65535  # half a step of x's range, twice
    assert np.all(want[:, 2] == np.float32(0.5))
