"""Chapters 3 and 7 (deformation and skinning) as a student sees them, in JupyterLab and Notebook 7.

Each notebook runs ONCE per front end (module-scoped fixtures); cells are
found by their source text, never by index. In file order:

* chapter 3 in JupyterLab runs clean; Max is seen from the front (the nose's
  yellow and the chin's blue handle points both show); the polyharmonic
  1 x 4 grid shows four different bumps; the polyharmonic slider over k, the
  ARAP animation slider and the live ARAP ``interact`` slider change the picture;
* chapter 7 in JupyterLab runs clean; the rigid, the LBS and the DDM view each
  change with their slider over the 457 frames (kernel); in the skinning grid ONE
  slider moves all three cells, and the red skeleton stays on the (transparent) mesh;
* the same notebooks in Notebook 7 run clean and their sliders work;
* with every kernel shut down, the kernel-free sliders of both chapters still
  change the pictures (JupyterLab);
* a saved page of the skinning grid (file://, no network, no kernel): its one
  grid slider changes all three canvases.
"""

from __future__ import annotations

import numpy as np
import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views, text_changed

NOTEBOOKS = {"chapter3": REPO_ROOT / "notebooks" / "chapter3.ipynb",
             "chapter7": REPO_ROOT / "notebooks" / "chapter7.ipynb"}
# chapter -> name -> (regular expressions the cell's source must all match, number of views)
CELLS = {
    "chapter3": {
        "max": ((r"p\.set_camera\(\*\*front\)",), 1),
        "poly": ((r"add_animation\(vertices=bumps",), 1),
        "polygrid": ((r"poly_grid = subplot",), 4),
        "knight": ((r"knight_frames", r"add_animation\("), 1),
        "live": ((r"\blive\s*=\s*plot\(",), 1),
        "interact": ((r"@interact\b", r"arap\.solve"), 0),
    },
    "chapter7": {
        "rigid": ((r"rigid_view = plot",), 1),
        "lbs": ((r"lbs_view = plot",), 1),
        "ddm": ((r"ddm_view = plot",), 1),
        "grid": ((r"grid\.add_animation\(",), 3),
    },
}
TIMEOUT, FRAME_TIMEOUT = 400, 90


def _fixture(chapter, frontend):
    return chapter_fixture(NOTEBOOKS[chapter], CELLS[chapter], frontend, f"{chapter}-{frontend}",
                           TIMEOUT, FRAME_TIMEOUT)


ch3_lab = _fixture("chapter3", "lab")
ch7_lab = _fixture("chapter7", "lab")
ch3_nb7 = _fixture("chapter3", "notebook")
ch7_nb7 = _fixture("chapter7", "notebook")
cell = chapter_cell
views = chapter_views


def red_mask(img):
    a = px.to_array(img).astype(int)
    return (a[..., 0] > 150) & (a[..., 0] - a[..., 1] > 70) & (a[..., 0] - a[..., 2] > 70)


def assert_skeleton_on_mesh(img, what):
    """Red skeleton pixels exist and lie inside the box of the mesh's (non-background) pixels."""
    red = red_mask(img)
    assert red.sum() >= 30, f"{what}: {int(red.sum())} red skeleton pixels (need 30)"
    mesh = px.foreground_mask(img) & ~red
    ys, xs = np.nonzero(mesh)
    ry, rx = np.nonzero(red)
    inside = ((rx >= xs.min()) & (rx <= xs.max()) & (ry >= ys.min()) & (ry <= ys.max())).mean()
    assert inside >= 0.95, f"{what}: only {inside:.0%} of the skeleton's pixels are over the mesh"
    return int(red.sum()), float(inside)


def press_slider(run, index, presses, key):
    """Move the first slider of cell ``index`` with the keyboard (JupyterLab), without waiting
    for a kernel: the harness's ``move_slider`` waits for an idle one, and there is none."""
    slider = run.cell(index).locator(".widget-slider").first
    handle = slider.locator(".noUi-handle").first
    handle.scroll_into_view_if_needed()
    if key == "auto":  # towards the far end: a slider at its end would not move
        at = float(handle.get_attribute("aria-valuenow"))
        lo, hi = float(handle.get_attribute("aria-valuemin")), float(handle.get_attribute("aria-valuemax"))
        key = "ArrowLeft" if at - lo > hi - at else "ArrowRight"
    readout = slider.locator(".widget-readout").first
    start = readout.inner_text().strip()
    for attempt in range(2):
        # JupyterLab may raise a dialog about the stopped kernel, which takes the keyboard:
        # dismiss it, then focus the handle again (the presses must reach the slider)
        run.page.keyboard.press("Escape")
        handle.click()
        for _ in range(presses):
            handle.press(key)
        if text_changed(readout, start, timeout=2.0):
            break
    return readout.inner_text().strip()


def slider_changes(run, name, presses, key="ArrowRight", tag="", kernel=True):
    vs = views(run, name if name != "interact" else "live")
    run.hover_live(vs)  # pythreejs hands its pool of WebGL contexts to the views the mouse visits
    before = [v.screenshot(f"{name}{tag}-before-{i}") for i, v in enumerate(vs)]
    if kernel:
        readout = run.move_slider(cell(run, name), presses=presses, key=key)
    else:
        readout = press_slider(run, cell(run, name), presses, key)
    after = [v.wait_changed(b, name=f"{name}{tag}-after-{i}") for i, (v, b) in enumerate(zip(vs, before))]
    for i, (b, a) in enumerate(zip(before, after)):
        px.assert_changed(b, a, min_fraction=0.01, what=f"{name} view {i} after its slider{tag}")
    return readout, after


# ----------------------------------------------------------------------- JupyterLab


def colour_pixels(img, rgb, tol=60):
    a = px.to_array(img).astype(int)[..., :3]
    return int((np.abs(a - np.array(rgb)).max(axis=2) < tol).sum())


def test_lab_chapter3_runs_clean(ch3_lab):
    ch3_lab.assert_clean()
    (face,) = views(ch3_lab, "max")
    img = face.screenshot("ch3-max")
    nose, chin = colour_pixels(img, (242, 178, 26)), colour_pixels(img, (51, 115, 230))
    print(f"[browser] chapter 3 Max: {nose} nose (yellow) and {chin} chin (blue) handle pixels")
    assert nose >= 40 and chin >= 40, "Max is not seen from the front: nose or chin handles hidden"
    cells = views(ch3_lab, "polygrid")
    px.assert_grid(ch3_lab.boxes(cells), rows=1, cols=4, what="polyharmonic grid")
    shots = [v.screenshot(f"ch3-polygrid-{i}") for i, v in enumerate(cells)]
    for i, img in enumerate(shots):
        px.assert_coloured_view(img, min_hues=3, what=f"polyharmonic k = {i + 1}")
    assert px.changed_fraction(shots[0], shots[3]) > 0.02, "k = 1 and k = 4 look the same"
    for name in ("poly", "knight", "live"):
        for v in views(ch3_lab, name):
            px.assert_not_blank(v.screenshot(f"ch3-{name}"), what=f"chapter 3 {name} view")
    px.assert_coloured_view(views(ch3_lab, "poly")[0].screenshot("ch3-poly-colour"), what="polyharmonic view")


@pytest.mark.parametrize("name, presses", [("poly", 3), ("knight", 15), ("interact", 10)])
def test_lab_chapter3_sliders_change_the_picture(ch3_lab, name, presses):
    readout, _ = slider_changes(ch3_lab, name, presses)
    print(f"[browser] chapter 3 {name}: slider readout {readout}")


@pytest.mark.parametrize("name", ["rigid", "lbs", "ddm"])
def test_lab_chapter7_method_sliders_run_over_the_frames(ch7_lab, name):
    ch7_lab.assert_clean()
    out = ch7_lab.cell(cell(ch7_lab, name))
    handle = out.locator(".widget-slider .noUi-handle").first
    assert handle.get_attribute("aria-valuemax") in ("456", "456.0"), "the slider must cover all 457 frames"
    readout, after = slider_changes(ch7_lab, name, 60)
    assert_skeleton_on_mesh(after[0], f"{name} at frame {readout}")
    print(f"[browser] chapter 7 {name}: slider readout {readout}")


def test_lab_chapter7_grid_one_slider_moves_all_cells_with_the_skeleton(ch7_lab):
    ch7_lab.assert_clean()
    vs = views(ch7_lab, "grid")
    px.assert_grid(ch7_lab.boxes(vs), rows=1, cols=3, what="skinning grid")
    out = ch7_lab.cell(cell(ch7_lab, "grid"))
    assert out.locator(".widget-play").count() == 1, "the grid needs exactly one play button"
    assert out.locator(".widget-slider").count() == 1, "the grid needs exactly one slider"
    for i, v in enumerate(vs):
        assert_skeleton_on_mesh(v.screenshot(f"ch7-grid-{i}"), f"cell {i} at frame 0")
    readout, after = slider_changes(ch7_lab, "grid", 8)
    assert readout == "8"
    for i, img in enumerate(after):
        n, inside = assert_skeleton_on_mesh(img, f"cell {i} at frame 8")
        print(f"[browser] skinning cell {i} at frame 8: {n} skeleton pixels, {inside:.0%} over the mesh")


# Before the Notebook 7 pages open: run after them, this test failed in every full run (the
# poly view of the older JupyterLab page stopped changing) and passed alone. Chromium keeps
# at most 16 WebGL contexts, and the four pages together show 22 views: the likely cause.
def test_lab_sliders_work_after_the_kernels_stopped(ch3_lab, ch7_lab, jupyter_server):
    jupyter_server.shutdown_kernels()
    jupyter_server.wait_no_kernels()
    slider_changes(ch3_lab, "knight", 10, key="auto", tag="-nokernel", kernel=False)
    slider_changes(ch3_lab, "poly", 2, key="auto", tag="-nokernel", kernel=False)
    _, after = slider_changes(ch7_lab, "grid", 6, key="auto", tag="-nokernel", kernel=False)
    for i, img in enumerate(after):
        assert_skeleton_on_mesh(img, f"cell {i}, kernel stopped")


# ----------------------------------------------------------------------- Notebook 7


def test_notebook7_chapter3_runs_clean(ch3_nb7):
    ch3_nb7.assert_clean()


# Notebook 7's shortcuts take the arrow keys of a focused slider (ArrowRight: "next heading",
# which scrolls the page), so the harness drags the handle there, as a user with a mouse would.
# The view must redraw, and the frame player must have drawn the frame the slider shows.
def test_notebook7_chapter3_slides(ch3_nb7):
    readout, _ = slider_changes(ch3_nb7, "poly", 3, tag="-nb7")
    player = ch3_nb7.cell(cell(ch3_nb7, "poly")).locator(".igltut-frame-player").first
    assert readout == "3", f"the polyharmonic slider reads {readout} after moving 3 steps"
    assert player.get_attribute("data-shown") == "3", "the frame player did not draw frame 3"


def test_notebook7_chapter7_grid_slider(ch7_nb7):
    ch7_nb7.assert_clean()
    slider_changes(ch7_nb7, "grid", 8, tag="-nb7")


# ------------------------------------------------------------ no kernel, saved page


def test_saved_skinning_grid_page_one_slider_moves_all(browser, tmp_path):
    import igltut
    from igltut import operators as op
    from PIL import Image
    from io import BytesIO

    V, F = igltut.read_mesh(igltut.data_path("elephant.obj"))
    C, BE = igltut.read_tgf(igltut.data_path("elephant.tgf"))
    W = igltut.read_dmat(igltut.data_path("elephant-weights.dmat"))
    A = igltut.read_dmat(igltut.data_path("elephant-anim.dmat"))
    B = len(BE)
    poses = [A[:, k].reshape(3, 4 * B).T.reshape(B, 4, 3).transpose(0, 2, 1) for k in (0, 150, 300)]
    bones = [tuple(np.einsum("bxy,by->bx", T[:, :, :3], C[BE[:, j]]) + T[:, :, 3] for j in (0, 1))
             for T in poses]
    ddm = op.DirectDeltaMush(V, F, W)
    skins = (lambda T: op.rigid_skinning(V, W, T), lambda T: op.linear_blend_skinning(V, W, T), ddm.deform)
    grid, frames = None, {}
    for i, skin in enumerate(skins):
        grid = igltut.subplot(skin(poses[0]), F, s=[1, 3, i], data=grid, link=True,
                              shading={"color": "#c8c8c8", "opacity": 0.45})
        oid = grid[i].add_lines(*bones[0], shading={"line_color": "red", "line_width": 2})
        frames[(i, 0)] = {"vertices": [skin(T) for T in poses]}
        frames[(i, oid)] = {"vertices": bones}
    grid.add_animation(frames)
    path = tmp_path / "skinning.html"
    grid.save(path)

    context = browser.new_context(device_scale_factor=1, viewport={"width": 1200, "height": 700})
    page = context.new_page()
    errors, refused = [], []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    page.route("**/*", lambda r: r.continue_() if r.request.url.startswith(("file:", "data:"))
               else (refused.append(r.request.url), r.abort()))
    page.goto(path.as_uri())
    page.wait_for_function("document.body && document.body.dataset.ready === '1'", timeout=30_000)

    def canvases():
        out = []
        for c in page.locator("canvas.igltut-canvas").all():
            out.append(Image.open(BytesIO(c.screenshot())).convert("RGB"))
        return out

    assert page.locator("input.igltut-slider").count() == 1, "the saved grid needs exactly one slider"
    first = canvases()
    assert len(first) == 3
    page.locator("input.igltut-slider").fill("2")
    assert page.locator(".igltut-frame").text_content() == "3/3"
    last = canvases()
    for i, (a, b) in enumerate(zip(first, last)):
        px.assert_changed(a, b, min_fraction=0.01, what=f"saved page cell {i}")
        assert_skeleton_on_mesh(b, f"saved page cell {i} at frame 2")
    assert errors == [] and refused == [], (errors, refused)
    context.close()
