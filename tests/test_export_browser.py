"""Exported pages opened from file:// in headless Chromium with every network request refused.

They skip (with the reason) only when no Chromium is installed and CI is not
set; under CI=true a missing browser is a failure. One browser per module.
"""

import colorsys
import io
import os

import numpy as np
import pytest

from _meshes import icosphere
from igltut import _browser
from igltut.viewer import html
from igltut.viewer.scene import Camera, Scene

pytestmark = pytest.mark.browser  # headless Chromium: `make test`, not the inner loop `make check`

EVIL = "</script><script>alert(1)</script>"


def _unavailable():
    if _browser.chromium_path() is None:
        return "no Chromium at /usr/bin/chromium (apt-get install chromium, or set IGLTUT_CHROMIUM)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright is not installed (pip install -e '.[test]')"
    return None


_REASON = _unavailable()
if _REASON and not os.environ.get("CI"):
    pytest.skip(f"browser tests skipped: {_REASON}", allow_module_level=True)

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def browser(playwright_instance):
    if _REASON:
        pytest.fail(f"CI is set, so the browser tests must run, but {_REASON}")
    b = _browser.launch(playwright_instance)
    yield b
    b.close()


class Opened:
    """A page loaded from a file:// URL; every request is recorded, all but file:/data: refused."""

    def __init__(self, browser, path, wait=True):
        self.requests, self.refused, self.errors, self.dialogs = [], [], [], []
        self.context = browser.new_context(device_scale_factor=1, viewport={"width": 1400, "height": 1000})
        self.page = page = self.context.new_page()

        def route(r):
            if r.request.url.startswith(("file:", "data:")):
                r.continue_()
            else:
                self.refused.append(r.request.url)
                r.abort()
        page.route("**/*", route)
        page.on("request", lambda r: self.requests.append(r.url))
        page.on("pageerror", lambda e: self.errors.append(str(e)))
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))

        def dialog(d):
            self.dialogs.append(d.message)
            d.dismiss()
        page.on("dialog", dialog)
        page.goto(path.as_uri())
        if wait:
            page.wait_for_function("document.body && (document.body.dataset.ready === '1' || document.body.dataset.error)",
                                   timeout=20_000)
            assert page.evaluate("document.body.dataset.error || null") is None

    def offline_only(self):
        assert self.refused == []
        assert all(u.startswith(("file:", "data:")) for u in self.requests), self.requests
        assert self.errors == [] and self.dialogs == []

    def pixels(self, locator):
        from PIL import Image
        return np.asarray(Image.open(io.BytesIO(locator.screenshot())).convert("RGB")).astype(int)

    def canvas(self, i=0, frame=None):
        root = frame or self.page
        return self.pixels(root.locator("canvas.igltut-canvas").nth(i))

    def close(self):
        self.context.close()


@pytest.fixture
def opener(browser, tmp_path):
    opened = []

    def open_(text, name="view.html", wait=True):
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        o = Opened(browser, path, wait)
        opened.append(o)
        return o
    yield open_
    for o in opened:
        o.close()


def drawn(px, background=(255, 255, 255), tol=12):
    """Mask of pixels that differ from the background."""
    return np.abs(px - np.array(background)).sum(axis=2) > tol


def hue_bins(px, mask):
    """Fractions of saturated drawn pixels whose hue falls in purple, teal and yellow-green bands."""
    sel = px[mask] / 255.0
    hsv = np.array([colorsys.rgb_to_hsv(*p) for p in sel[:: max(1, len(sel) // 4000)]])
    sat = hsv[hsv[:, 1] > 0.3]
    hue = sat[:, 0] * 360
    n = len(hsv)
    return {"purple": np.mean((hue > 250) & (hue < 310)) * len(sat) / n,
            "teal": np.mean((hue > 160) & (hue < 205)) * len(sat) / n,
            "yellowgreen": np.mean((hue > 45) & (hue < 110)) * len(sat) / n}


@pytest.fixture(scope="module")
def sphere():
    return icosphere(3)


def test_view_draws_colormap_colours_offline(opener, sphere):
    V, F = sphere
    s = Scene(width=400, height=400, title=EVIL)
    s.add_mesh(V, F, c=V[:, 1])
    o = opener(html.page([s]))
    o.offline_only()
    px = o.canvas()
    assert px.shape == (400, 400, 3)
    mask = drawn(px)
    assert 0.15 < mask.mean() < 0.9
    bins = hue_bins(px, mask)
    assert all(f > 0.03 for f in bins.values()), bins
    # the title is shown as text, never run
    assert o.page.locator(".igltut-title").text_content() == EVIL
    # the colorbar: gradient from yellow (top) to purple (bottom), range labels
    bar = o.pixels(o.page.locator(".igltut-colorbar-bar"))
    top, bottom = bar[3, bar.shape[1] // 2], bar[-4, bar.shape[1] // 2]
    assert top[0] > 200 and top[1] > 200 and top[2] < 80          # viridis max, yellow
    assert bottom[2] > bottom[1] and bottom[0] > bottom[1]        # viridis min, purple
    ticks = o.page.locator(".igltut-tick").all_text_contents()
    assert ticks[:2] == [f"{V[:, 1].min():.3g}", f"{V[:, 1].max():.3g}"]
    assert "0" in ticks


def test_compressed_page_and_fallback_iframe_draw(opener, sphere):
    V, F = sphere
    s = Scene(width=300, height=300)
    s.add_mesh(V, F, c=V[:, 1])
    o = opener(html.page([s], compress=True))
    o.offline_only()
    assert drawn(o.canvas()).mean() > 0.15
    host = f"<!DOCTYPE html><html><body><p>notebook</p>{html.fallback_html([s])}</body></html>"
    o = opener(host, "host.html", wait=False)
    frame = o.page.frame_locator("iframe")
    frame.locator("body[data-ready='1']").wait_for(timeout=20_000)
    o.offline_only()
    px = o.canvas(frame=frame)
    assert px.shape == (300, 300, 3)
    assert all(f > 0.03 for f in hue_bins(px, drawn(px)).values())
    box = o.page.locator("iframe").bounding_box()
    assert (box["width"], box["height"]) == (300 + 76 + 8, 300 + 8)


def test_grid_keeps_rows_and_columns(opener, sphere):
    V, F = sphere
    scenes = []
    for k in range(5):
        s = Scene(width=200, height=160, title=f"cell {k}")
        s.add_mesh(V, F, c=V[:, k % 3])
        scenes.append(s)
    o = opener(html.page(scenes, grid=(2, 3)))
    o.offline_only()
    boxes = [o.page.locator("canvas.igltut-canvas").nth(i).bounding_box() for i in range(5)]
    assert o.page.locator("canvas.igltut-canvas").count() == 5
    xs = sorted({round(b["x"]) for b in boxes})
    ys = sorted({round(b["y"]) for b in boxes})
    assert len(xs) == 3 and len(ys) == 2
    for i, b in enumerate(boxes):   # row-major, as in the notebook
        assert (round(b["x"]), round(b["y"])) == (xs[i % 3], ys[i // 3])
        assert (b["width"], b["height"]) == (200, 160)
    assert [o.page.locator(".igltut-title").nth(i).text_content() for i in range(5)] == \
        [f"cell {k}" for k in range(5)]
    for i in range(5):
        assert drawn(o.canvas(i)).mean() > 0.1
    # a 1 x 4 strip stays on one row
    strip = opener(html.page(scenes[:4], grid=(1, 4)), "strip.html")
    boxes = [strip.page.locator("canvas.igltut-canvas").nth(i).bounding_box() for i in range(4)]
    assert len({b["y"] for b in boxes}) == 1
    assert [b["x"] for b in boxes] == sorted(b["x"] for b in boxes) and len({b["x"] for b in boxes}) == 4


def test_animation_slider_and_play_change_the_view(opener, sphere):
    V, F = sphere
    s = Scene(width=300, height=300)
    oid = s.add_mesh(V, F, c=V[:, 0], flat=False)
    frames = 6
    s.add_animation(vertices=[V * (1 - 0.12 * k) for k in range(frames)],
                    colors=[V[:, 0] + 0.4 * k for k in range(frames)], oid=oid)
    o = opener(html.page([s]))
    o.offline_only()
    first = o.canvas()
    slider = o.page.locator("input.igltut-slider")
    assert slider.get_attribute("max") == str(frames - 1)
    slider.fill(str(frames - 1))
    assert o.page.locator(".igltut-frame").text_content() == f"{frames}/{frames}"
    last = o.canvas()
    # the last frame is smaller (fewer drawn pixels) and yellower (higher scalars)
    assert drawn(last).mean() < 0.75 * drawn(first).mean()
    assert hue_bins(last, drawn(last))["yellowgreen"] > hue_bins(first, drawn(first))["yellowgreen"] + 0.1
    slider.fill("0")
    assert np.abs(o.canvas() - first).max() <= 2
    o.page.locator("button.igltut-play").click()
    o.page.wait_for_function("document.querySelector('input.igltut-slider').value >= 2", timeout=5000)
    o.page.locator("button.igltut-play").click()
    o.offline_only()


def test_lines_and_points_visible(opener):
    k = 12
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    ring = np.column_stack([np.cos(t), np.sin(t), np.zeros(k)])
    s = Scene(width=300, height=300)
    s.add_lines(ring, np.roll(ring, -1, axis=0), c="red", line_width=1)
    s.add_lines(0.5 * ring, 0.5 * np.roll(ring, -1, axis=0), c=np.arange(k, dtype=float))
    s.camera = Camera(position=(0, 0, 5), target=(0, 0, 0), fov=30, near=0.1, far=100)
    p = Scene(width=300, height=300)
    p.add_points(np.zeros((1, 3)), c="blue", point_size=0.5)
    p.camera = Camera(position=(0, 0, 5), target=(0, 0, 0), fov=30, near=0.1, far=100)
    o = opener(html.page([s, p], grid=(1, 2)))
    o.offline_only()
    px = o.canvas(0)
    red = (px[..., 0] > 200) & (px[..., 1] < 80) & (px[..., 2] < 80)
    assert red.sum() > 200           # the outer ring, uniform red
    inner = drawn(px) & ~red
    assert inner.sum() > 80
    assert len(np.unique(px[inner] // 32, axis=0)) >= 4   # per-segment viridis colours
    # a point of 0.5 scene units, 5 units away with a 30 degree field: 0.5 * 300 / (2 * 5 * tan 15)
    blue = o.canvas(1)
    mask = (blue[..., 2] > 200) & (blue[..., 0] < 80)
    ys, xs = np.nonzero(mask)
    expected = 0.5 * 300 / (2 * 5 * np.tan(np.radians(15)))
    assert xs.max() - xs.min() + 1 == pytest.approx(expected, abs=3)
    assert ys.max() - ys.min() + 1 == pytest.approx(expected, abs=3)


def test_face_colours_rgb_and_wireframe(opener, sphere):
    V, F = sphere
    centers = V[F].mean(axis=1)
    rgb = np.where(centers[:, [0]] > 0, [[1.0, 0, 0]], [[0, 0, 1.0]])
    s = Scene(width=300, height=300)
    s.add_mesh(V, F, c=rgb, shading={"wireframe": True, "wire_color": "#00ff00"})
    o = opener(html.page([s]))
    o.offline_only()
    px = o.canvas()
    h, w, _ = px.shape
    left, right = px[:, : w // 2][drawn(px[:, : w // 2])], px[:, w // 2:][drawn(px[:, w // 2:])]
    assert np.mean(left[:, 2] > left[:, 0] + 40) > 0.4     # x < 0 faces blue
    assert np.mean(right[:, 0] > right[:, 2] + 40) > 0.4   # x > 0 faces red
    green = (px[..., 1] > 150) & (px[..., 0] < 100) & (px[..., 2] < 100)
    assert green.sum() > 300                                # the wireframe's edges


def test_mouse_turns_and_linked_cameras(opener, sphere):
    V, F = sphere
    def scene():
        s = Scene(width=250, height=250)
        s.add_mesh(V, F, c=V[:, 0])
        return s
    for link in (True, False):
        o = opener(html.page([scene(), scene()], grid=(1, 2), link_cameras=link), f"link{link}.html")
        before = [o.canvas(0), o.canvas(1)]
        box = o.page.locator("canvas.igltut-canvas").nth(0).bounding_box()
        cx, cy = box["x"] + 125, box["y"] + 125
        o.page.mouse.move(cx, cy)
        o.page.mouse.down()
        o.page.mouse.move(cx + 60, cy, steps=4)
        o.page.mouse.up()
        after = [o.canvas(0), o.canvas(1)]
        assert np.abs(after[0] - before[0]).max() > 60                 # turned
        moved = np.abs(after[1] - before[1]).max()
        assert (moved > 60) if link else (moved <= 2)
        o.page.mouse.move(cx, cy)
        o.page.mouse.wheel(0, 300)                                     # zoom out
        zoomed = o.canvas(0)
        assert drawn(zoomed).mean() < 0.8 * drawn(after[0]).mean()
        o.offline_only()


def test_screenshot_is_a_png_of_the_coloured_view(tmp_path, browser, sphere):
    from PIL import Image
    V, F = sphere
    s = Scene(width=320, height=240)
    s.add_mesh(V, F, c=V[:, 1])
    out = html.screenshot(tmp_path / "shot.png", [s])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = Image.open(out)
    assert img.format == "PNG" and img.size == (320 + 76 + 8, 240 + 8)
    px = np.asarray(img.convert("RGB")).astype(int)[4:244, 4:324]
    assert all(f > 0.03 for f in hue_bins(px, drawn(px)).values())


def test_cells_of_different_sizes_and_two_views_in_one_document(opener, sphere):
    """All views of a window share one WebGL context: every cell, whatever its size, gets its picture."""
    V, F = sphere
    big, small = Scene(width=420, height=300), Scene(width=160, height=120)
    big.add_mesh(V, F, c=V[:, 1])
    small.add_mesh(V, F, c=V[:, 0])
    doc = ("<!DOCTYPE html><html><head><meta charset='utf-8'><style>" + html.css() + "</style></head><body>"
           + html.snippet([big, small], grid=(1, 2)) + html.snippet([small], compress=True)
           + html.snippet([big]) + "<script>" + html.runtime() + "</script>"
           "<script>igltutView.boot()</script></body></html>")
    o = opener(doc)
    o.offline_only()
    assert o.page.locator("canvas.igltut-canvas").count() == 4
    sizes = [(420, 300), (160, 120), (160, 120), (420, 300)]
    for i, (w, h) in enumerate(sizes):
        px = o.canvas(i)
        assert px.shape[:2] == (h, w)
        mask = drawn(px)
        assert mask.mean() > 0.1, i
        ys, xs = np.nonzero(mask)   # the sphere sits in the middle of its own cell
        assert abs(xs.mean() - w / 2) < 0.1 * w and abs(ys.mean() - h / 2) < 0.1 * h, i


def test_meshplot_keys_texture_bbox_and_round_points(opener):
    """texture_data (image row 0 at the top), bbox (the box's edges) and point_shape='circle'."""
    quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    img = np.array([[[1, 0, 0], [1, 0, 0]], [[0, 0, 1], [0, 0, 1]]], float)  # top red, bottom blue
    cam = Camera(position=(0, 0, 5), target=(0, 0, 0), fov=30, near=0.1, far=100)
    t = Scene(width=200, height=200)
    t.add_mesh(quad, [[0, 1, 2], [0, 2, 3]], uv=(quad[:, :2] + 1) / 2, texture_data=img)
    t.camera = cam
    b = Scene(width=200, height=200)
    sph = icosphere(2)
    b.add_mesh(0.5 * sph[0], sph[1], bbox=True, wire_color="blue")
    b.camera = cam
    p = Scene(width=200, height=200)
    p.add_points(np.zeros((1, 3)), c="blue", point_size=0.8, point_shape="circle")
    p.camera = cam
    o = opener(html.page([t, b, p], grid=(1, 3)))
    o.offline_only()
    px = o.canvas(0)
    top, bottom = px[60:95, 60:140], px[105:140, 60:140]
    assert (top[..., 0] > top[..., 2] + 100).mean() > 0.95      # red above
    assert (bottom[..., 2] > bottom[..., 0] + 100).mean() > 0.95  # blue below
    box = o.canvas(1)
    blue = (box[..., 2] > 150) & (box[..., 0] < 100) & (box[..., 1] < 100)
    ys, xs = np.nonzero(blue)
    # the box's front square spans 0.5 units at distance 4.5: 2 * 0.5 * 200 / (2 * 4.5 * tan 15) px,
    # wider than the sphere (whose silhouette is yellow), so its corners show blue edges alone
    assert xs.max() - xs.min() > 0.9 * 0.5 * 200 / (4.5 * np.tan(np.radians(15)))
    assert blue[ys.min():ys.min() + 3, xs.min():xs.min() + 3].any()
    dots = o.canvas(2)
    mask = (dots[..., 2] > 200) & (dots[..., 0] < 80)
    ys, xs = np.nonzero(mask)
    side = 0.8 * 200 / (2 * 5 * np.tan(np.radians(15)))
    assert xs.max() - xs.min() + 1 == pytest.approx(side, abs=3)
    fill = mask.sum() / ((xs.max() - xs.min() + 1) * (ys.max() - ys.min() + 1))
    assert fill == pytest.approx(np.pi / 4, abs=0.06)  # a disc, not a square (fill 1)
