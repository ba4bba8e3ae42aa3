"""Chapters 5 and 6 (notebooks/chapter5.ipynb, chapter6.ipynb) in JupyterLab and Notebook 7.

Each notebook runs ONCE per front end (module-scoped fixtures), from a copy
without stored outputs, as in test_browser_chapter1.py; cells are found by
their source text. Checked on pixels:

* chapter 5: the ambient-occlusion pair shows the same statue twice, and the
  occluded copy is darker (its mean brightness is lower, and more of its
  pixels are dark) than the base-colour copy; the grey occlusion view is drawn;
* chapter 6: the statistics' histograms are images in the output; the
  subdivision grid is 2 x 3 with the levels drawn differently (more faces,
  more wireframe: level 2 differs from level 0 in both rows); the smoothing
  grid (exact and noisy above; Laplacian, Hessian, curved Hessian below)
  draws black isolines over the pseudocolour in every cell but the noisy one,
  and the car fills its cells; the marching-tets torus is drawn, and the
  family of four levels differs from cell to cell.
"""

from __future__ import annotations

import browser_pixels as px
import numpy as np
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views

NOTEBOOKS = {5: REPO_ROOT / "notebooks" / "chapter5.ipynb", 6: REPO_ROOT / "notebooks" / "chapter6.ipynb"}
CELLS = {
    5: {"occlusion": ((r"ambient_occlusion\(", r"\bsubplot\("), 2),
        "grey": ((r"colormap.*gray",), 1)},
    6: {"histograms": ((r"\.hist\(",), 0),
        "subdivision": ((r"loop_subdivision\(", r"\bsubplot\("), 6),
        "isolines": ((r"\bisolines\(", r"add_edges\("), 5),
        "torus": ((r"marching_tets\(", r"\bplot\("), 1),
        "family": ((r"family = subplot",), 4)},
}
TIMEOUT, FRAME_TIMEOUT = 300, 60


def _fixture(chapter, frontend):
    return chapter_fixture(NOTEBOOKS[chapter], CELLS[chapter], frontend, f"chapter{chapter}-{frontend}",
                           TIMEOUT, FRAME_TIMEOUT)


lab5, lab6 = _fixture(5, "lab"), _fixture(6, "lab")
nb7_5, nb7_6 = _fixture(5, "notebook"), _fixture(6, "notebook")
views = chapter_views


def foreground_brightness(img):
    a = px.to_array(img).astype(float)
    mask = px.foreground_mask(img)
    lum = a[..., :3].mean(axis=2)
    return float(lum[mask].mean()), float((lum[mask] < 80).mean()), int(mask.sum())


def black_line_pixels(img) -> int:
    """Near-black, unsaturated pixels (black lines; shaded viridis stays purple)."""
    a = px.to_array(img).astype(int)
    return int(((a.max(axis=2) < 60) & (a.max(axis=2) - a.min(axis=2) < 25)).sum())


def check_occlusion(run, tag):
    base, dark = views(run, "occlusion")
    b_img, d_img = base.screenshot(f"{tag}-ao-base"), dark.screenshot(f"{tag}-ao-darkened")
    b_lum, b_dark, b_n = foreground_brightness(b_img)
    d_lum, d_dark, d_n = foreground_brightness(d_img)
    print(f"[browser] {tag} occlusion: base mean brightness {b_lum:.1f} ({b_dark:.1%} dark, {b_n} px), "
          f"darkened {d_lum:.1f} ({d_dark:.1%} dark, {d_n} px)")
    assert 0.8 < d_n / b_n < 1.25, "the two views should show the same statue (linked cameras)"
    assert d_lum < 0.9 * b_lum, f"ambient occlusion darkening not visible: {d_lum:.1f} vs {b_lum:.1f}"
    assert d_dark > b_dark + 0.05, f"too few dark pixels in the occluded view: {d_dark:.1%} vs {b_dark:.1%}"
    (grey,) = views(run, "grey")
    px.assert_not_blank(grey.screenshot(f"{tag}-ao-grey"), what="grey occlusion view")


def check_histograms(run, tag):
    out = run.cell(chapter_cell(run, "histograms"))
    imgs = out.locator(".jp-OutputArea img, .jp-RenderedImage img")
    assert imgs.count() >= 1, "the histogram figure is not an image in the output"
    size = imgs.first.evaluate("el => [el.naturalWidth, el.naturalHeight]")
    print(f"[browser] {tag} histogram image {size}")
    assert size[0] > 300 and size[1] > 100, f"histogram image too small: {size}"


def check_subdivision(run, tag):
    cells = views(run, "subdivision")
    px.assert_grid(run.boxes(cells), rows=2, cols=3, what="subdivision grid")
    shots = [v.screenshot(f"{tag}-subdiv{i}") for i, v in enumerate(cells)]
    for i, img in enumerate(shots):
        px.assert_not_blank(img, what=f"subdivision cell {i}")
    for row in (0, 1):
        first, last = shots[3 * row], shots[3 * row + 2]
        frac = px.changed_fraction(first, last)
        print(f"[browser] {tag} subdivision row {row}: level 0 vs 2 differ on {frac:.1%} of pixels")
        assert frac > 0.01, f"subdivision row {row}: levels 0 and 2 look the same"


def check_isolines(run, tag):
    cells = views(run, "isolines")
    assert px.grid_shape(run.boxes(cells)) == [2, 3], "smoothing grid: 2 views above, 3 below"
    names = ("exact", "noisy", "laplacian", "hessian", "curved hessian")
    shots = [v.screenshot(f"{tag}-iso{i}") for i, v in enumerate(cells)]
    counts = [black_line_pixels(img) for img in shots]
    print(f"[browser] {tag} isolines: black pixels {dict(zip(names, counts))}")
    for name, n in zip(names, counts):
        if name != "noisy":
            assert n >= 100 and n > 3 * max(counts[1], 10), f"{name}: isolines not visible ({n} vs {counts[1]})"
    for name, img in zip(names, shots):
        frac = px.foreground_fraction(img)
        ys, xs = np.nonzero(px.foreground_mask(img))
        span = max((xs.max() - xs.min() + 1) / img.width, (ys.max() - ys.min() + 1) / img.height)
        print(f"[browser] {tag} {name}: the car covers {frac:.0%} of its cell and spans {span:.0%} of it")
        # measured 20% and 72%: readable; the grid of 300-px cells this replaced drew it in a fifth
        assert frac > 0.15 and span > 0.6, f"{name}: the car fills {frac:.0%} of its cell, spans {span:.0%}"
    px.assert_coloured_view(shots[2], min_hues=3, what="isolines over pseudocolour")


def check_family(run, tag):
    cells = views(run, "family")
    px.assert_grid(run.boxes(cells), rows=1, cols=4, what="marching-tets family")
    shots = [v.screenshot(f"{tag}-family{i}") for i, v in enumerate(cells)]
    for i, img in enumerate(shots):
        px.assert_not_blank(img, what=f"level {i}")
    for i in range(3):
        assert px.changed_fraction(shots[i], shots[i + 1]) > 0.01, f"levels {i} and {i + 1} look the same"


# --------------------------------------------------------------------------- JupyterLab


def test_lab_chapter5_runs_clean_and_occlusion_darkens(lab5):
    lab5.assert_clean()
    check_occlusion(lab5, "lab")


def test_lab_chapter6_runs_clean(lab6):
    lab6.assert_clean()
    for name in CELLS[6]:
        views(lab6, name)


def test_lab_chapter6_histograms_are_images(lab6):
    check_histograms(lab6, "lab")


def test_lab_chapter6_subdivision_grid_shows_the_levels(lab6):
    check_subdivision(lab6, "lab")


def test_lab_chapter6_isolines_over_the_colours(lab6):
    check_isolines(lab6, "lab")


def test_lab_chapter6_family_of_levels(lab6):
    check_family(lab6, "lab")


def test_lab_chapter6_torus_drawn(lab6):
    (v,) = views(lab6, "torus")
    px.assert_coloured_view(v.screenshot("lab-torus"), min_hues=3, what="marching-tets torus")


# --------------------------------------------------------------------------- Notebook 7


def test_notebook7_chapter5(nb7_5):
    check_occlusion(nb7_5, "nb7")
    nb7_5.assert_clean()


def test_notebook7_chapter6(nb7_6):
    check_histograms(nb7_6, "nb7")
    check_subdivision(nb7_6, "nb7")
    check_isolines(nb7_6, "nb7")
    nb7_6.assert_clean()
