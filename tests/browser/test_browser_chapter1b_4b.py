"""Chapters 1b and 4b (the C++ tutorial's sections 201, 806 and 709) run live, in JupyterLab and Notebook 7.

Each notebook runs ONCE per front end (module-scoped fixtures); cells are found
by their source text. Checked, on pixels:

* the runs are clean (no cell error, no console error from igltut);
* 201: the normals subplot is three views on one row, all drawn; the smooth
  vertex normals light fandisk's creases differently from the flat face normals,
  and the per-corner normals (an (m, 3, 3) ``n=``) keep the creases as the flat
  view has them (nearly the same pixels);
* 806: the heat and exact geodesic views are two coloured views (the
  periodic twilight bands, several hues) and nearly the same picture; a double
  click on the live view moves the heat source (JupyterLab): new bands, same camera;
* 709: the ARAP and SLIM uv domains are coloured (magma), the ARAP one has cyan
  dots on its flipped triangles and the SLIM one none.
"""

from __future__ import annotations

import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_fixture, chapter_views, double_click

CHAPTER1B = REPO_ROOT / "notebooks" / "chapter1b.ipynb"
CHAPTER4B = REPO_ROOT / "notebooks" / "chapter4b.ipynb"
CELLS1B = {
    "normals": ((r"n=CN", r"n=VN\[\"angle\"\]", r"\bsubplot\("), 3),
    "geodesics": ((r"heat method, t = h", r"exact geodesic"), 2),
    "click": ((r"live\.on_click\(move_source\)",), 1),
}
CELLS4B = {"slim": ((r"grid = show\(uv_arap", r"show\(uv_slim"), 2)}
TIMEOUT, FRAME_TIMEOUT = 300, 60
CYAN = (0, 255, 255)

lab1b = chapter_fixture(CHAPTER1B, CELLS1B, "lab", "chapter1b-lab", TIMEOUT, FRAME_TIMEOUT)
nb1b = chapter_fixture(CHAPTER1B, CELLS1B, "notebook", "chapter1b-notebook", TIMEOUT, FRAME_TIMEOUT)
lab4b = chapter_fixture(CHAPTER4B, CELLS4B, "lab", "chapter4b-lab", TIMEOUT, FRAME_TIMEOUT)
nb4b = chapter_fixture(CHAPTER4B, CELLS4B, "notebook", "chapter4b-notebook", TIMEOUT, FRAME_TIMEOUT)
views = chapter_views


@pytest.fixture(params=["lab", "notebook"])
def run1b(request):
    return request.getfixturevalue("lab1b" if request.param == "lab" else "nb1b")


@pytest.fixture(params=["lab", "notebook"])
def run4b(request):
    return request.getfixturevalue("lab4b" if request.param == "lab" else "nb4b")


def test_chapter1b_runs_clean(run1b):
    run1b.assert_clean()


def test_normals_face_vertex_corner_differ(run1b):
    cells = views(run1b, "normals")
    px.assert_grid(run1b.boxes(cells), rows=1, cols=3, what="normals subplot")
    imgs = [v.screenshot(f"normals{i}-{run1b.label}") for i, v in enumerate(cells)]
    for i, img in enumerate(imgs):
        px.assert_not_blank(img, min_fraction=0.05, what=f"normals view {i}")
    frac = {(a, b): px.changed_fraction(imgs[a], imgs[b]) for a, b in ((0, 1), (1, 2), (0, 2))}
    print(f"[browser] normals views: share of pixels that differ {frac}")
    # measured 5.4%, 5.3% and 0.05%: vertex normals smear the creases into bright bands, corner
    # normals keep them as sharp as the flat shading (the curved sheet differs only faintly)
    assert frac[0, 1] > 0.02 and frac[1, 2] > 0.02, frac
    assert frac[0, 2] < 0.01, frac


def test_heat_and_exact_geodesic_bands(run1b):
    heat, exact = views(run1b, "geodesics")
    a, b = heat.screenshot(f"heat-{run1b.label}"), exact.screenshot(f"exact-{run1b.label}")
    for img, what in ((a, "heat"), (b, "exact")):
        px.assert_pseudocolour(img, min_hues=3, what=f"{what} geodesic bands")
    assert px.changed_fraction(a, b, tol=40) < 0.25  # the same bands, up to the approximation


def test_lab_double_click_moves_the_heat_source(lab1b):
    """A double click on the part runs the kernel's handler: heat distances from the clicked vertex,
    new bands, same camera."""
    (v,) = views(lab1b, "click")
    first, moved, _ = double_click(lab1b.page, v, name="heat-click")
    px.assert_changed(first, moved, min_fraction=0.02, what="bands after the double click")
    px.assert_pseudocolour(moved, min_hues=3, what="bands after the double click")
    iou = px.mask_iou(first, moved)
    assert iou > 0.97, f"the click moved the camera (silhouette IoU {iou:.3f})"
    lab1b.refresh()
    assert not lab1b.errors, f"cell errors after the click: {lab1b.errors}"


def test_chapter4b_runs_clean(run4b):
    run4b.assert_clean()


def test_slim_beside_arap_flips_shown_only_for_arap(run4b):
    arap, slim = views(run4b, "slim")
    a, s = arap.screenshot(f"arap-{run4b.label}"), slim.screenshot(f"slim-{run4b.label}")
    for img, what in ((a, "ARAP"), (s, "SLIM")):
        px.assert_not_blank(img, min_fraction=0.05, what=f"{what} uv domain")
        px.assert_colormap(img, "magma", min_fraction=0.3, what=f"{what} uv domain")
    cyan_arap, cyan_slim = px.colour_pixels(a, CYAN, 60), px.colour_pixels(s, CYAN, 60)
    print(f"[browser] cyan flip dots: ARAP {cyan_arap} pixels, SLIM {cyan_slim}")
    assert cyan_arap >= 30 and cyan_slim == 0
