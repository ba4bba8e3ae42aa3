"""Chapter 4 (notebooks/chapter4.ipynb) as a student sees it, in JupyterLab and Notebook 7.

The notebook runs ONCE per front end (module-scoped fixtures); cells are found
by their source text, never by index. Checked, on pixels:

* the run is clean (no cell error, no console error from igltut);
* each parametrization pair is two views on one row: on the left the surface
  with the uv checkerboard, two alternating greys (light and dark squares both
  cover a good share of the mesh, and a line across the mesh crosses many
  square edges); on the right the uv domain, flat and seen from straight above
  (the harmonic map's disk is drawn as a round disk, not an ellipse) and filling
  its view (its outline spans the canvas up to the orthographic margin), coloured
  by the magma colormap, with its triangles' edges drawn (the wireframe's grey);
* the quad pair shows black quad edges, is seen from above one corner (not from straight
  above, where the roof looks flat) and is linked (dragging one view turns both).

Notebook 7: the notebook runs clean, the checkerboard and the flat disk as above.
"""

from __future__ import annotations

import numpy as np
import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views, drag

CHAPTER4 = REPO_ROOT / "notebooks" / "chapter4.ipynb"

# name -> (regular expressions the cell's source must all match, number of views it shows)
CELLS = {
    "harmonic": ((r"harmonic_parametrization\(", r"show_pair\("), 2),
    "harmonic_fine": ((r"checker_size=0\.0625", r"camera=\"orthographic\""), 2),
    "lscm": ((r"op\.lscm\(", r"show_pair\("), 2),
    "arap": ((r"arap_parametrization\(", r"show_pair\("), 2),
    "quads": ((r"add_edges\(", r"link\s*=\s*True"), 2),
}
PAIRS = ["harmonic", "harmonic_fine", "lscm", "arap"]
TIMEOUT, FRAME_TIMEOUT = 300, 60


lab = chapter_fixture(CHAPTER4, CELLS, "lab", "chapter4-lab", TIMEOUT, FRAME_TIMEOUT)
nb7 = chapter_fixture(CHAPTER4, CELLS, "notebook", "chapter4-notebook", TIMEOUT, FRAME_TIMEOUT)
views = chapter_views


# ------------------------------------------------------------------ pixel measures
def checker_stats(img) -> dict:
    """Grey levels of the mesh: shares of light and dark pixels and square edges crossed.

    The checkerboard's squares are grey 230 and 90 under the head light; the
    foreground is split at luminance 150 / 115 (a band between is ignored).
    Transitions are counted along the rows through the middle half of the mesh.
    """
    a = px.to_array(img).astype(int)
    mask = px.foreground_mask(a)
    fg = a[mask]
    grey = float(((fg.max(axis=1) - fg.min(axis=1)) < 30).mean()) if len(fg) else 0.0
    lum = a.mean(axis=2)
    light, dark = (lum > 150) & mask, (lum < 115) & mask
    ys = np.flatnonzero(mask.any(axis=1))
    crossings = 0
    if len(ys):
        for y in range(ys[0] + len(ys) // 4, ys[0] + 3 * len(ys) // 4, 4):
            state = np.where(light[y], 1, np.where(dark[y], -1, 0))
            state = state[state != 0]
            crossings = max(crossings, int((np.diff(state) != 0).sum()))
    n = max(int(mask.sum()), 1)
    return {"light": light.sum() / n, "dark": dark.sum() / n, "grey": grey, "crossings": crossings,
            "foreground": mask.mean()}


def assert_checkerboard(img, what):
    s = checker_stats(img)
    print(f"[browser] {what}: light {s['light']:.0%}, dark {s['dark']:.0%}, grey {s['grey']:.0%}, "
          f"{s['crossings']} square edges on one row, mesh covers {s['foreground']:.0%}")
    assert s["foreground"] > 0.05, f"{what}: nothing drawn ({s})"
    assert s["grey"] > 0.9, f"{what}: the checkerboard should be grey, {s}"
    assert s["light"] > 0.15 and s["dark"] > 0.15, f"{what}: not two alternating greys, {s}"
    assert s["crossings"] >= 4, f"{what}: too few light/dark alternations along a row, {s}"
    return s


def domain_stats(img) -> dict:
    """The drawn outline's box relative to the canvas, and how much of that box it fills."""
    mask = px.foreground_mask(img)
    ys, xs = np.nonzero(mask)
    h, w = mask.shape
    bw, bh = xs.max() - xs.min() + 1, ys.max() - ys.min() + 1
    return {"span": max(bw / w, bh / h), "aspect": bw / bh, "fill": mask.sum() / (bw * bh)}


def assert_domain_fills(img, what, disk=False):
    s = domain_stats(img)
    print(f"[browser] {what}: spans {s['span']:.0%} of the view, aspect {s['aspect']:.3f}, "
          f"fills {s['fill']:.0%} of its box")
    # the orthographic frame leaves a 4% margin on each side of the larger extent
    assert 0.85 <= s["span"] <= 0.97, f"{what}: the uv domain does not fill its view, {s}"
    if disk:  # a disk seen from straight above, without perspective: round, pi/4 of its box
        assert abs(s["aspect"] - 1) < 0.03, f"{what}: the disk is not round, {s}"
        assert abs(s["fill"] - np.pi / 4) < 0.05, f"{what}: the disk does not fill pi/4 of its box, {s}"
    return s


def wire_fraction(img) -> float:
    """Share of the domain's pixels in the wireframe's mid grey (#606060, unsaturated)."""
    a = px.to_array(img).astype(int)[..., :3]
    mask = px.foreground_mask(a)
    lum, spread = a.mean(axis=2), a.max(axis=2) - a.min(axis=2)
    return float(((spread < 20) & (lum > 70) & (lum < 140) & mask).sum() / max(mask.sum(), 1))


def dark_grey_pixels(img) -> int:
    a = px.to_array(img).astype(int)
    return int(((a.max(axis=2) < 60) & (a.max(axis=2) - a.min(axis=2) < 25)).sum())


# --------------------------------------------------------------------------- JupyterLab
def test_lab_runs_clean(lab):
    print(f"[browser] chapter 4 in JupyterLab: {len(lab.views)} views, open {lab.timings['open']:.1f} s, "
          f"run all -> settled {lab.timings['stable_from_run']:.1f} s")
    lab.assert_clean()
    for name in CELLS:
        views(lab, name)


@pytest.mark.parametrize("name", PAIRS)
def test_lab_checkerboard_beside_flat_domain(lab, name):
    surface, domain = views(lab, name)
    px.assert_grid(lab.boxes([surface, domain]), rows=1, cols=2, what=f"{name} pair")
    assert_checkerboard(surface.screenshot(f"{name}-checker"), f"{name} checkerboard")
    img = domain.screenshot(f"{name}-domain")
    assert_domain_fills(img, f"{name} uv domain", disk=name.startswith("harmonic"))
    cmap = "coolwarm" if name == "harmonic_fine" else "magma"
    frac = px.assert_colormap(img, cmap, min_fraction=0.3, what=f"{name} uv domain")
    wire = wire_fraction(img)
    print(f"[browser] {name} uv domain: {frac:.0%} of pixels on {cmap}, {wire:.0%} wireframe grey")
    assert wire > 0.02, f"{name}: the uv domain's triangle edges are not drawn ({wire:.1%} grey)"
    out = lab.cell(chapter_cell(lab, name))
    assert out.locator(".igltut-colorbar").count() == 1, f"{name}: one colorbar expected (the domain's)"


def test_lab_finer_checker_has_more_squares(lab):
    coarse = checker_stats(views(lab, "harmonic")[0].screenshot("harmonic-coarse"))
    fine = checker_stats(views(lab, "harmonic_fine")[0].screenshot("harmonic-fine"))
    assert fine["crossings"] > coarse["crossings"], \
        f"checker_size=0.0625 should cross more squares than the default: {fine} vs {coarse}"


def test_lab_quads_show_edges_and_are_linked(lab):
    before, after = views(lab, "quads")
    shots = [v.screenshot(f"quads{i}") for i, v in enumerate((before, after))]
    for i, img in enumerate(shots):
        px.assert_coloured_view(img, min_hues=2, what=f"quad view {i}")
        assert dark_grey_pixels(img) >= 200, f"quad view {i}: no black quad edges"
    # the roof (z up) seen from above one corner: from straight above (0 degrees) its waves do not show
    tilt = float(lab.kernel_execute(
        "import numpy as _np\n_p, _t, _u = grid[0].get_camera()\n_d = _np.subtract(_p, _t)\n"
        "print(float(_np.degrees(_np.arccos(_d[2] / _np.linalg.norm(_d)))))"))
    assert 40 <= tilt <= 75, f"the quad roof is seen {tilt:.0f} degrees from straight above (want 40-75)"
    drag(lab.page, before.surface, dx=70, dy=20)
    turned = [v.wait_changed(s, name=f"quads{i}-turned") for i, (v, s) in enumerate(zip((before, after), shots))]
    for i in range(2):
        px.assert_changed(shots[i], turned[i], min_fraction=0.02, what=f"quad view {i} after the drag")


# --------------------------------------------------------------------------- Notebook 7
def test_notebook7_runs_clean_and_draws(nb7):
    surface, domain = views(nb7, "harmonic")
    assert_checkerboard(surface.screenshot("nb7-harmonic-checker"), "Notebook 7 harmonic checkerboard")
    assert_domain_fills(domain.screenshot("nb7-harmonic-domain"), "Notebook 7 harmonic uv domain", disk=True)
    for name in CELLS:
        for i, v in enumerate(views(nb7, name)):
            px.assert_not_blank(v.screenshot(f"nb7-{name}{i}"), what=f"Notebook 7 {name} view {i}")
    nb7.assert_clean()
