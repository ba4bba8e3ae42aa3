"""Chapters 3b and 7b (the C++ tutorial's 403, 404, 407 and 409) as a student sees them, in
JupyterLab and Notebook 7.

Each notebook runs ONCE per front end (module-scoped fixtures); cells are found by their
source text, never by index:

* chapter 3b runs clean; the cage slider (biharmonic coordinates) moves the octopus, and ONE
  slider below the Kelvinlet grid changes all four brushes' pictures;
* chapter 7b runs clean; the weights view is coloured and its slider over the bones changes the
  colours; the posed hand's slider moves it; ONE slider moves both the LBS and the DQS arm;
* the same notebooks in Notebook 7 run clean and their sliders work.
"""

from __future__ import annotations

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views

NOTEBOOKS = {"chapter3b": REPO_ROOT / "notebooks" / "chapter3b.ipynb",
             "chapter7b": REPO_ROOT / "notebooks" / "chapter7b.ipynb"}
CELLS = {
    "chapter3b": {
        "cage": ((r"add_animation\(frames=", r"surfaces"), 1),
        "brushes": ((r"grid\.add_animation\(", r"brushed"), 4),
    },
    "chapter7b": {
        "weights": ((r"add_animation\(colors=",), 1),
        "posed": ((r"posed\.add_animation\(frames=",), 1),
        "twist": ((r"grid\.add_animation\(", r"dual-quaternion"), 2),
    },
}
TIMEOUT, FRAME_TIMEOUT = 600, 120


def _fixture(chapter, frontend):
    return chapter_fixture(NOTEBOOKS[chapter], CELLS[chapter], frontend, f"{chapter}-{frontend}",
                           TIMEOUT, FRAME_TIMEOUT)


ch3b_lab = _fixture("chapter3b", "lab")
ch7b_lab = _fixture("chapter7b", "lab")
ch3b_nb7 = _fixture("chapter3b", "notebook")
ch7b_nb7 = _fixture("chapter7b", "notebook")


def slider_changes(run, name, presses, tag=""):
    """Move the cell's (one) slider; every view of the cell must change by 1 % of its pixels."""
    vs = chapter_views(run, name)
    run.hover_live(vs)  # pythreejs hands its WebGL contexts to the views the mouse visits
    before = [v.screenshot(f"{name}{tag}-before-{i}") for i, v in enumerate(vs)]
    for i, img in enumerate(before):
        px.assert_not_blank(img, what=f"{name} view {i}{tag}")
    readout = run.move_slider(chapter_cell(run, name), presses=presses)
    after = [v.wait_changed(b, name=f"{name}{tag}-after-{i}") for i, (v, b) in enumerate(zip(vs, before))]
    for i, (b, a) in enumerate(zip(before, after)):
        px.assert_changed(b, a, min_fraction=0.01, what=f"{name} view {i} after its slider{tag}")
    return readout, after


def one_slider(run, name):
    out = run.cell(chapter_cell(run, name))
    assert out.locator(".widget-slider").count() == 1, f"{name}: the grid needs exactly one slider"


# ----------------------------------------------------------------------- JupyterLab


def test_lab_chapter3b_cage_slider_moves_the_octopus(ch3b_lab):
    ch3b_lab.assert_clean()
    one_slider(ch3b_lab, "cage")
    readout, _ = slider_changes(ch3b_lab, "cage", 5)
    print(f"[browser] chapter 3b cage: slider readout {readout}")


def test_lab_chapter3b_one_slider_moves_all_four_brushes(ch3b_lab):
    px.assert_grid(ch3b_lab.boxes(chapter_views(ch3b_lab, "brushes")), rows=2, cols=2, what="Kelvinlet grid")
    one_slider(ch3b_lab, "brushes")
    readout, _ = slider_changes(ch3b_lab, "brushes", 5)
    assert readout == "5"


def test_lab_chapter7b_weights_are_coloured_and_the_slider_goes_over_the_bones(ch7b_lab):
    ch7b_lab.assert_clean()
    # a bone's weight is 0 over most of the hand: its other colours cover less than 1 % each
    stats = px.assert_pseudocolour(chapter_views(ch7b_lab, "weights")[0].screenshot("ch7b-weights-colour"),
                                   min_hues=3, min_share=0.005, what="bounded biharmonic weights")
    print(f"[browser] chapter 7b weights of bone 0: hues {stats['hues_deg']}")
    slider_changes(ch7b_lab, "weights", 6)


def test_lab_chapter7b_posed_hand_moves(ch7b_lab):
    one_slider(ch7b_lab, "posed")
    slider_changes(ch7b_lab, "posed", 5)


def test_lab_chapter7b_one_slider_twists_both_arms(ch7b_lab):
    px.assert_grid(ch7b_lab.boxes(chapter_views(ch7b_lab, "twist")), rows=1, cols=2, what="LBS / DQS grid")
    one_slider(ch7b_lab, "twist")
    slider_changes(ch7b_lab, "twist", 4)


# ----------------------------------------------------------------------- Notebook 7


def test_notebook7_chapter3b_runs_clean_and_slides(ch3b_nb7):
    ch3b_nb7.assert_clean()
    slider_changes(ch3b_nb7, "brushes", 5, tag="-nb7")


def test_notebook7_chapter7b_runs_clean_and_slides(ch7b_nb7):
    ch7b_nb7.assert_clean()
    slider_changes(ch7b_nb7, "weights", 6, tag="-nb7")
    slider_changes(ch7b_nb7, "twist", 4, tag="-nb7")
