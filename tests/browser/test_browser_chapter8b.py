"""Chapter 8b (notebooks/chapter8b.ipynb: decimation, signed distance, marching cubes, booleans)
in JupyterLab and Notebook 7.

The notebook runs ONCE per front end (module-scoped fixtures), from a copy
without stored outputs; cells are found by their source text. Checked on pixels:

* every view is drawn; the signed-distance slice shows both ends of its
  diverging colormap (blue inside, red outside);
* the three kernel-free sliders (decimation levels, slice height, offset)
  change the picture, also after every kernel is shut down (JupyterLab);
* the boolean grid is 2 x 2, its four results look different (the
  intersection is smaller than the union), and dragging one cell turns all four
  (linked cameras).
"""

from __future__ import annotations

import numpy as np

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views, drag
from test_browser_chapter3_7 import press_slider

NOTEBOOK = REPO_ROOT / "notebooks" / "chapter8b.ipynb"
CELLS = {
    "decimation": ((r"as_frames\(levels\)", r"add_animation\("), 1),
    "slice": ((r"add_animation\(vertices=planes",), 1),
    "offsets": ((r"as_frames\(surfaces\)", r"add_animation\("), 1),
    "booleans": ((r"link=True",), 4),
}
SLIDERS = {"decimation": 2, "slice": 4, "offsets": 3}
TIMEOUT, FRAME_TIMEOUT = 400, 90

lab = chapter_fixture(NOTEBOOK, CELLS, "lab", "chapter8b-lab", TIMEOUT, FRAME_TIMEOUT)
nb7 = chapter_fixture(NOTEBOOK, CELLS, "notebook", "chapter8b-notebook", TIMEOUT, FRAME_TIMEOUT)
views = chapter_views


def red_and_blue(img):
    a = px.to_array(img).astype(int)
    red = (a[..., 0] > 150) & (a[..., 0] - a[..., 2] > 60)
    blue = (a[..., 2] > 120) & (a[..., 2] - a[..., 0] > 50)
    return int(red.sum()), int(blue.sum())


def slides(run, name, tag, kernel=True):
    (v,) = views(run, name)
    run.hover_live([v])  # a live canvas, drawn, before the slider moves
    before = v.screenshot(f"{tag}-{name}-before")
    if kernel:
        run.move_slider(chapter_cell(run, name), presses=SLIDERS[name], key="ArrowRight")
    else:
        press_slider(run, chapter_cell(run, name), SLIDERS[name], "auto")
    after = v.wait_changed(before, name=f"{tag}-{name}-after")
    frac = px.assert_changed(before, after, min_fraction=0.01, what=f"{name} after its slider ({tag})")
    px.assert_not_blank(after, what=f"{name} after its slider ({tag})")
    print(f"[browser] {tag} {name}: slider changed {frac:.1%} of the pixels")
    return after


def check_views(run, tag):
    run.assert_clean()
    for name in CELLS:
        for i, v in enumerate(views(run, name)):
            px.assert_not_blank(v.screenshot(f"{tag}-{name}{i}"), what=f"{name} view {i}")
    red, blue = red_and_blue(views(run, "slice")[0].screenshot(f"{tag}-slice-colours"))
    print(f"[browser] {tag} slice: {red} red (outside) and {blue} blue (inside) pixels")
    assert red > 200 and blue > 50, f"the slice should show outside (red) and inside (blue): {red}, {blue}"


def check_booleans(run, tag):
    cells = views(run, "booleans")
    px.assert_grid(run.boxes(cells), rows=2, cols=2, what="boolean grid")
    shots = [v.screenshot(f"{tag}-bool{i}") for i, v in enumerate(cells)]
    area = [int(px.foreground_mask(s).sum()) for s in shots]
    print(f"[browser] {tag} booleans: foreground pixels union, intersection, difference, xor = {area}")
    assert area[1] < 0.8 * area[0], "the intersection should look smaller than the union"
    for i in (1, 2, 3):
        assert px.changed_fraction(shots[0], shots[i]) > 0.01, f"cell {i} looks like the union"
    before = shots
    drag(run.page, cells[1].surface, dx=70, dy=25)
    after = [v.wait_changed(b, name=f"{tag}-bool-turned{i}") for i, (v, b) in enumerate(zip(cells, before))]
    for i in range(4):
        px.assert_changed(before[i], after[i], min_fraction=0.01, what=f"boolean cell {i} after dragging cell 1")


def test_lab_chapter8b_views(lab):
    check_views(lab, "lab")


def test_lab_chapter8b_sliders_change_the_picture(lab):
    for name in SLIDERS:
        slides(lab, name, "lab")


def test_lab_chapter8b_boolean_grid_is_linked(lab):
    check_booleans(lab, "lab")


def test_lab_chapter8b_sliders_work_without_a_kernel(lab, jupyter_server):
    jupyter_server.shutdown_kernels()
    jupyter_server.wait_no_kernels()
    for name in SLIDERS:
        slides(lab, name, "lab-nokernel", kernel=False)


def test_notebook7_chapter8b(nb7):
    check_views(nb7, "nb7")
    for name in SLIDERS:
        slides(nb7, name, "nb7")
    check_booleans(nb7, "nb7")
