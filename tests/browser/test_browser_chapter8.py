"""Chapter 8, part 1 (notebooks/chapter8.ipynb) in JupyterLab and Notebook 7.

The notebook runs ONCE per front end (module-scoped fixtures) from a copy without stored
outputs; cells are found by their source text. Checked on pixels:

* the Triangle grid is 1 x 2, both cells in viridis, and the refined cell differs from the
  coarse one (many more triangles, more wireframe);
* the TetGen cut-away: its kernel-free slider (add_animation over cut_away_frames) changes the
  picture, and the last frame (every tet) covers more pixels than the first (half of them);
* the marching-tets cross-section is drawn in pseudocolour;
* the winding-number grid is 1 x 2: the holed bunny (grey) and the cut-away of the tets inside.
"""

from __future__ import annotations

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views

NOTEBOOK = REPO_ROOT / "notebooks" / "chapter8.ipynb"
CELLS = {
    "triangle": ((r"\bsubplot\(", r"angles_deg"), 2),
    "cutaway": ((r"cut_away_frames\(", r"add_animation\("), 1),
    "section": ((r"marching_tets\(", r"\bplot\("), 1),
    "winding": ((r"cut_away\(BV", r"\bsubplot\("), 2),
}
TIMEOUT, FRAME_TIMEOUT = 400, 90

lab = chapter_fixture(NOTEBOOK, CELLS, "lab", "chapter8-lab", TIMEOUT, FRAME_TIMEOUT)
nb7 = chapter_fixture(NOTEBOOK, CELLS, "notebook", "chapter8-notebook", TIMEOUT, FRAME_TIMEOUT)
views = chapter_views


def check_triangle(run, tag):
    cells = views(run, "triangle")
    px.assert_grid(run.boxes(cells), rows=1, cols=2, what="triangle grid")
    coarse, fine = (v.screenshot(f"{tag}-triangle{i}") for i, v in enumerate(cells))
    for img, what in ((coarse, "coarse"), (fine, "refined")):
        px.assert_colormap(img, "viridis", min_fraction=0.3, what=f"{what} triangulation")
    frac = px.changed_fraction(coarse, fine)
    print(f"[browser] {tag} triangle: coarse vs refined differ on {frac:.1%} of pixels")
    assert frac > 0.05, "the two quality settings look the same"


def check_cutaway(run, tag):
    (v,) = views(run, "cutaway")
    run.hover_live([v])  # a live canvas, drawn, before the slider moves
    before = v.screenshot(f"{tag}-cut-before")
    px.assert_not_blank(before, what="cut-away, first frame")
    readout = run.move_slider(chapter_cell(run, "cutaway"), presses=4, key="ArrowRight")
    after = v.wait_changed(before, name=f"{tag}-cut-after")
    px.assert_changed(before, after, min_fraction=0.01, what="cut-away after its slider")
    grow = px.foreground_fraction(after) / px.foreground_fraction(before)
    print(f"[browser] {tag} cut-away: slider readout {readout}, covered pixels x{grow:.2f}")
    assert grow > 1.2, f"the whole statue should cover more pixels than its cut half (x{grow:.2f})"


def check_section_and_winding(run, tag):
    (section,) = views(run, "section")
    px.assert_coloured_view(section.screenshot(f"{tag}-section"), min_hues=3, what="marching-tets section")
    cells = views(run, "winding")
    px.assert_grid(run.boxes(cells), rows=1, cols=2, what="winding-number grid")
    holed, inside = (v.screenshot(f"{tag}-winding{i}") for i, v in enumerate(cells))
    px.assert_not_blank(holed, what="bunny with holes")
    px.assert_coloured_view(inside, min_hues=3, what="tets inside, cut away")


def test_lab_chapter8_runs_clean(lab):
    lab.assert_clean()


def test_lab_chapter8_triangle_grid(lab):
    check_triangle(lab, "lab")


def test_lab_chapter8_cutaway_slider_moves_the_picture(lab):
    check_cutaway(lab, "lab")


def test_lab_chapter8_section_and_winding_views(lab):
    check_section_and_winding(lab, "lab")


def test_notebook7_chapter8(nb7):
    check_triangle(nb7, "nb7")
    check_cutaway(nb7, "nb7")
    check_section_and_winding(nb7, "nb7")
    nb7.assert_clean()
