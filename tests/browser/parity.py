"""The live/saved parity scenes and their comparison (used by test_style_parity.py and bench/bench_parity.py).

Every scene kind is one notebook cell: it draws the scene live (pythreejs, in
JupyterLab) and saves the same viewer to ``parity_<kind>.html``, which is then
opened from file:// in the same Chromium. The two canvases (the colorbar is
outside them) are compared pixel by pixel: foreground-mask IoU and mean colour
difference over the union of both foregrounds.
"""

from __future__ import annotations

from io import BytesIO

import numpy as np

SIZE = dict(width=300, height=240)

SETUP = r'''
import numpy as np
import igltut
from igltut import plot, subplot
W = dict(width=300, height=240)

def torus(n=36, m=18, R=1.0, r=0.4):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n, endpoint=False),
                       np.linspace(0, 2 * np.pi, m, endpoint=False), indexing="ij")
    V = np.stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1)
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a = i * m + j; b = ((i + 1) % n) * m + j; c = i * m + (j + 1) % m; d = ((i + 1) % n) * m + (j + 1) % m
    F = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)])
    return V.reshape(-1, 3), F

V, F = torus()
EYE = dict(position=(1.0, -3.6, 3.9), target=(0, 0, 0), up=(0, 0, 1))
'''

# kind -> cell source; each ends with the viewer (or grid) in `view`, saved by SAVE below
KINDS = {
    "scalar_vertex": 'view = plot(V, F, c=V[:, 0] + V[:, 2], **W)',
    "scalar_face": 'view = plot(V, F, c=np.sin(3 * V[F].mean(axis=1)[:, 0]), **W)',
    "rgb": 'view = plot(V, F, c=(V - V.min(0)) / np.ptp(V, 0), **W)',
    "wireframe": 'view = plot(V, F, c="#e0a040", wireframe=True, wire_color="black", **W)',
    "transparent": 'view = plot(V, F, c=V[:, 2], opacity=0.5, side="double", **W)',
    "lines": ('E = np.array([[k, (k + 18) % len(V)] for k in range(0, len(V), 3)])\n'
              'view = plot(V, E, c="red", **W)'),
    "points": 'view = plot(V[::2], None, c=V[::2, 2], point_size=0.12, **W)',
    "points_ortho": 'view = plot(V[::2], None, c="blue", point_size=0.12, camera="orthographic", **W)',
    "text": ('view = plot(V, F, c="#9ab", **W)\n'
             'view.add_text(np.array([[1.4, 0, 0], [0, 1.4, 0], [-1.4, 0, 0]]), ["east", "north", "west"])'),
    "grid": ('view = subplot(V, F, c=V[:, 2], s=[2, 2, 0], **W)\n'
             'subplot(V, F, c=np.arange(len(F)) % 7, s=[2, 2, 1], data=view, **W)\n'
             'subplot(V[::3], None, c="green", point_size=0.15, s=[2, 2, 2], data=view, **W)\n'
             'subplot(V, F, c="white", wireframe=True, s=[2, 2, 3], data=view, **W)'),
    # issue 20: per-face colours with flat=False were flat live (normals of the un-indexed copy)
    "smooth_face": 'view = plot(V, F, c=np.sin(3 * V[F].mean(axis=1)[:, 0]), flat=False, **W)',
    # n= with per-face colours was dropped live: normals that point along +z everywhere
    "normals_face": ('NZ = np.tile([0.0, 0.0, 1.0], (len(V), 1))\n'
                     'view = plot(V, F, c=np.arange(len(F)) % 5, n=NZ, flat=False, **W)'),
    "texture": ('UV = np.stack([np.arctan2(V[:, 1], V[:, 0]) / np.pi, V[:, 2]], -1)\n'
                'view = plot(V, F, uv=UV, **W)'),
    "bbox": 'view = plot(V, F, c=V[:, 1], bbox=True, **W)',
    "grid_small": ('view = subplot(V, F, c=V[:, 2], s=[2, 3, 0], width=150, height=120)\n'
                   'for _i in range(1, 6):\n'
                   '    subplot(V, F, c=V[:, _i % 3] * _i, s=[2, 3, _i], data=view, width=150, height=120)'),
}

# kind -> camera of every cell (EYE unless named here)
CAMERAS = {"zoomed": dict(position=(0.3, -1.1, 1.2), target=(0.6, 0, 0), up=(0, 0, 1))}
KINDS["zoomed"] = 'view = plot(V, F, c=V[:, 0] + V[:, 2], **W)'

# issue 20: views the mouse changes, the same gesture in both backends before the screenshots.
# "zoom_wheel" starts four times as far as EYE (the near plane then sat 13.5 units away) and
# zooms in with the wheel: the live view kept that near plane and clipped the whole torus.
CAMERAS["zoom_wheel"] = dict(position=(4.0, -14.4, 15.6), target=(0, 0, 0), up=(0, 0, 1))
KINDS["zoom_wheel"] = 'view = plot(V, F, c=V[:, 0] + V[:, 2], **W)'
KINDS["orbit"] = 'view = plot(V, F, c=V[:, 0] + V[:, 2], wireframe=True, **W)'

#: a wheel step both backends zoom by the same factor: three.js r97's OrbitControls moves the
#: camera 0.95 of its distance closer per wheel event whatever its deltaY, the page exp(0.002 deltaY)
WHEEL_IN = -25.6466
#: kind -> the gesture: ("wheel", events of WHEEL_IN) or ("drag", dx, dy) pixels, left button
GESTURES = {"zoom_wheel": ("wheel", 20), "orbit": ("drag", 60, 25)}


SAVE = r'''
_cells = [view[i] for i in range(view.shape[0] * view.shape[1])] if hasattr(view, "shape") else [view]
for _c in _cells:
    _c.set_camera(**{camera})
view.save({path!r})
'''


def cells(out_dir, kinds=None) -> list[tuple[str, str]]:
    """(kind, source) of every scene cell (or of ``kinds``), saving into ``out_dir``."""
    return [(kind, src + "\n" + SAVE.format(path=str(out_dir / f"parity_{kind}.html"),
                                             camera=repr(CAMERAS.get(kind, "EYE")).strip("'")))
            for kind, src in KINDS.items() if kinds is None or kind in kinds]


def to_rgb(img) -> np.ndarray:
    return np.asarray(img.convert("RGB"), dtype=np.int16)


def compare(live, saved, tol: int = 12) -> tuple[float, float]:
    """(foreground IoU, mean |colour difference| / 255 over the union of the foregrounds) of two views.

    The background is each picture's commonest border colour; a pixel is
    foreground when a channel differs from it by more than ``tol``.
    """
    a, b = to_rgb(live), to_rgb(saved)
    if a.shape != b.shape:
        raise AssertionError(f"the views differ in size: live {a.shape}, saved {b.shape}")

    def mask(x):
        border = np.concatenate([x[0], x[-1], x[:, 0], x[:, -1]]).reshape(-1, 3)
        colours, counts = np.unique(border, axis=0, return_counts=True)
        return np.abs(x - colours[np.argmax(counts)]).max(axis=2) > tol

    ma, mb = mask(a), mask(b)
    union = ma | mb
    iou = float((ma & mb).sum() / max(union.sum(), 1))
    diff = float(np.abs(a - b).mean(axis=2)[union].mean() / 255) if union.any() else 0.0
    return iou, diff


def gesture(page, locator, what) -> None:
    """Do one of GESTURES with the mouse over ``locator`` (a live view or a saved canvas)."""
    from browser_harness import drag, hover

    if what[0] == "wheel":
        hover(page, locator)
        for _ in range(what[1]):
            page.mouse.wheel(0, WHEEL_IN)
            page.wait_for_timeout(20)  # a pace, as a hand's wheel: the steps reach separate frames
    else:
        drag(page, locator, what[1], what[2])
    # the saved page draws a gesture in its next animation frame: wait for two to pass (the live
    # view's caller waits for its picture to change instead)
    page.evaluate("() => new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)))")


def saved_canvases(browser, path, what=None):
    """PIL images of every view canvas of a saved page opened from file:// (labels included),
    after the gesture ``what`` (one of GESTURES) over each when given."""
    from PIL import Image

    context = browser.new_context(device_scale_factor=1, viewport={"width": 1400, "height": 1000})
    try:
        page = context.new_page()
        page.route("**/*", lambda r: r.continue_() if r.request.url.startswith(("file:", "data:"))
                   else r.abort())
        page.goto(path.as_uri())
        page.wait_for_function("document.body && (document.body.dataset.ready === '1' || "
                               "document.body.dataset.error)", timeout=30_000)
        err = page.evaluate("document.body.dataset.error || null")
        if err:
            raise AssertionError(f"the saved page failed: {err}")
        out = []
        for canvas in page.locator("canvas.igltut-canvas").all():
            if what:
                gesture(page, canvas, what)
            box = canvas.bounding_box()
            clip = {k: round(box[k]) for k in ("x", "y", "width", "height")}
            out.append(Image.open(BytesIO(page.screenshot(clip=clip))).convert("RGB"))
        return out
    finally:
        context.close()


def live_view(run, view, what, name):
    """The live view's picture, after the gesture ``what`` (one of GESTURES) when given."""
    if not what:
        return view.screenshot(name)
    before = view.screenshot(name + "-before")
    gesture(run.page, view.surface, what)
    return view.wait_changed(before, name=name)


def run_parity(notebook_runner, browser, tmp_dir, label="style-parity", kinds=None):
    """Run the parity notebook; return {kind: [(iou, diff) per view]} and the NotebookRun (to check and close)."""
    from browser_harness import make_notebook

    scene_cells = cells(tmp_dir, kinds)
    path = make_notebook(tmp_dir / "parity.ipynb", [SETUP] + [src for _, src in scene_cells])
    run = notebook_runner.run(path, frontend="lab", label=label)
    results = {}
    for i, (kind, _) in enumerate(scene_cells, start=1):
        what = GESTURES.get(kind)
        live = [live_view(run, v, what, f"parity-{kind}-live-{k}") for k, v in enumerate(run.views_in_cell(i))]
        saved = saved_canvases(browser, tmp_dir / f"parity_{kind}.html", what)
        for k, img in enumerate(saved):
            run.save_image(img, f"parity-{kind}-saved-{k}")
        if len(live) != len(saved):
            raise AssertionError(f"{kind}: {len(live)} live views, {len(saved)} saved")
        results[kind] = [compare(a, b) for a, b in zip(live, saved)]
    return results, run
