"""Chapter 1 (notebooks/chapter1.ipynb) as a student sees it, run live in JupyterLab.

The notebook runs ONCE per front end (module-scoped fixtures); the tests share
the run, in file order (the interaction tests come after the ones that only
look). Cells are found by their source text (see ``CELLS``), never by index,
so edits to the prose or new cells do not break the test.

JupyterLab:

* the run is clean: no cell error, no console error from igltut's code
  (pythreejs's and Jupyter's own are listed in the output);
* every scalar view (Gaussian curvature, pointwise, mean curvature, principal
  curvature, gradient field, geodesic stripes) shows viridis pseudocolour and a
  colorbar beside its canvas: the gradient (``.igltut-colorbar``, several
  hues, the colormap's name) and the tick labels (``.igltut-cbt``, numbers);
* the principal-curvature view shows red and green line pixels, the gradient
  view black arrows;
* the mean-curvature-flow subplot is four canvases on one row, each coloured
  (RGB normals), and linked: dragging one cell turns all four, none blank;
* the ``add_animation`` view redraws when its slider moves (in the browser);
* the ``interact`` slider redraws the ``live`` view of the cell above, and a
  camera turned before stays turned.

The chapter gets ONE live browser pass, in JupyterLab. Notebook 7 draws it from
the stored outputs and widget state in test_browser_newcomer.py (every view
shows pixels); Notebook 7 running cells live is covered by
test_browser_notebook7.py and test_animation_widget.py on small notebooks.
"""

from __future__ import annotations

from io import BytesIO

import pytest

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views, double_click, drag, wait_still

CHAPTER1 = REPO_ROOT / "notebooks" / "chapter1.ipynb"

# name -> (regular expressions the cell's source must all match, number of views it shows)
CELLS = {
    "gauss": ((r"gaussian_curvature\(", r"\bplot\("), 1),
    "pointwise": ((r"K_pointwise\s*=", r"\bplot\("), 1),
    "mean": ((r"\bmean_curvature\(", r"\bplot\("), 1),
    "principal": ((r"principal_curvature|curv\.d1", r"add_lines\(", r"curv\.d2"), 1),
    "gradient": ((r"\bgradient\(", r"add_lines\("), 1),
    "flow_grid": ((r"\bsubplot\(", r"link\s*=\s*True"), 4),
    "animation": ((r"add_animation\(",), 1),
    "live": ((r"\blive\s*=\s*plot\(",), 1),
    "interact": ((r"@interact\b", r"live\.update_object\("), 0),
    "stripes": ((r"exact_geodesic\(", r"\bplot\(", r"farthest vertex is"), 1),
    "click": ((r"\.on_click\(", r"update_object\("), 1),
}
SCALAR_VIEWS = ["gauss", "pointwise", "mean", "principal", "gradient", "stripes"]
TIMEOUT, FRAME_TIMEOUT = 300, 60


lab = chapter_fixture(CHAPTER1, CELLS, "lab", "chapter1-lab", TIMEOUT, FRAME_TIMEOUT)
cell = chapter_cell
views = chapter_views


def report_console(run) -> None:
    for kind in ("pythreejs", "jupyter"):
        errs = run._errors_of(kind)
        print(f"[browser] {run.label}: {len(errs)} console errors from {kind}"
              + "".join(f"\n    {e['text'][:300]}" for e in errs))


def element_image(run, locator, name):
    from PIL import Image
    locator.scroll_into_view_if_needed()
    img = Image.open(BytesIO(locator.screenshot())).convert("RGB")
    run.save_image(img, name)
    return img


def union_box(boxes) -> dict:
    x0 = min(b["x"] for b in boxes)
    y0 = min(b["y"] for b in boxes)
    x1 = max(b["x"] + b["width"] for b in boxes)
    y1 = max(b["y"] + b["height"] for b in boxes)
    return {"x": x0, "y": y0, "width": x1 - x0, "height": y1 - y0}


def view_with_colorbar(run, name: str, margin: int = 16):
    """Screenshot of a view's canvas and its colorbar together, cropped to what is
    drawn plus ``margin`` (the picture of chapter 1 in the README)."""
    import numpy as np
    from PIL import Image
    (v,) = views(run, name)
    # centred: at the top edge the notebook's toolbar border overlaps the canvas
    v.locator.evaluate("el => el.scrollIntoView({block: 'center'})")
    wait_still(v.surface)
    out = run.cell(cell(run, name))
    b = union_box([v.surface.bounding_box(), out.locator(".igltut-colorbar").first.bounding_box(),
                   out.locator(".igltut-cbt").first.bounding_box()])
    clip = {"x": b["x"], "y": b["y"], "width": b["width"] + 8, "height": b["height"]}
    img = Image.open(BytesIO(run.page.screenshot(clip=clip))).convert("RGB")
    ys, xs = np.nonzero(px.foreground_mask(img))
    assert len(xs), f"{name}: nothing drawn"
    img = img.crop((max(xs.min() - margin, 0), max(ys.min() - margin, 0),
                    min(xs.max() + margin + 1, img.width), min(ys.max() + margin + 1, img.height)))
    return img, run.save_image(img, f"{name}-with-colorbar")


# --------------------------------------------------------------------------- JupyterLab


def test_lab_runs_clean(lab):
    report_console(lab)
    print(f"[browser] chapter 1 in JupyterLab: {len(lab.views)} views, "
          f"kinds {[v.kind for v in lab.views]}, open {lab.timings['open']:.1f} s, "
          f"run all -> settled {lab.timings['stable_from_run']:.1f} s")
    lab.assert_clean()
    for name in CELLS:
        views(lab, name)  # each cell shows the views it should
    assert cell(lab, "live") < cell(lab, "interact"), "the interact cell must come after the live view"


@pytest.mark.parametrize("name", SCALAR_VIEWS)
def test_lab_scalar_view_pseudocolour_and_colorbar(lab, name):
    (v,) = views(lab, name)
    img = v.screenshot(name)
    stats = px.assert_coloured_view(img, what=f"{name} view")
    # lines (red/green directions, black arrows) are not on the viridis curve
    frac = px.assert_colormap(img, "viridis", min_fraction=0.6, what=f"{name} view")
    print(f"[browser] {name}: {stats['hue_bins']} hue bins, {frac:.0%} of pixels on viridis")

    out = lab.cell(cell(lab, name))
    bar, ticks = out.locator(".igltut-colorbar"), out.locator(".igltut-cbt")
    assert bar.count() == 1, f"{name}: {bar.count()} colorbar gradients (.igltut-colorbar)"
    assert ticks.count() == 1, f"{name}: {ticks.count()} colorbar tick blocks (.igltut-cbt)"
    assert bar.first.is_visible() and ticks.first.is_visible(), f"{name}: colorbar hidden"
    bar_img = element_image(lab, bar.first, f"{name}-colorbar")
    px.assert_pseudocolour(bar_img, min_hues=4, what=f"{name} colorbar")
    assert "viridis" in bar.first.text_content(), f"{name}: colormap name missing from the colorbar"
    labels = [t.strip() for t in ticks.first.locator("i").all_text_contents()]
    numbers = []
    for t in labels:
        try:
            numbers.append(float(t))
        except ValueError:
            pass
    assert len(numbers) >= 3 and len(numbers) == len(labels), f"{name}: tick labels {labels}"
    assert numbers == sorted(numbers) and numbers[0] < numbers[-1], f"{name}: ticks {numbers}"
    # beside the canvas: to its right, gradient then labels, overlapping it vertically
    c, b, t = v.surface.bounding_box(), bar.first.bounding_box(), ticks.first.bounding_box()
    assert c["x"] + c["width"] <= b["x"] + 1 and b["x"] < t["x"], \
        f"{name}: colorbar not right of the canvas (canvas {c}, bar {b}, ticks {t})"
    for what, box in (("gradient", b), ("ticks", t)):
        assert box["y"] < c["y"] + c["height"] and box["y"] + box["height"] > c["y"], \
            f"{name}: colorbar {what} not beside the canvas (canvas {c}, {what} {box})"
    tick_boxes = [i.bounding_box() for i in ticks.first.locator("i").all()]
    assert all(tb and tb["width"] > 0 and c["y"] <= tb["y"] <= c["y"] + c["height"]
               for tb in tick_boxes), f"{name}: tick labels outside the view's height: {tick_boxes}"


def test_lab_principal_curvature_lines(lab):
    (v,) = views(lab, "principal")
    img = v.screenshot("principal-lines")
    red = px.assert_colour_present(img, (255, 0, 0), tol=50, what="principal view (red lines)")
    # "green" is CSS/matplotlib green (0, 128, 0); accept pure green as well
    green = max(px.colour_pixels(img, (0, 128, 0), 40), px.colour_pixels(img, (0, 255, 0), 40))
    assert green >= 30, f"principal view: {green} green line pixels (need 30)"
    print(f"[browser] principal lines: {red} red, {green} green pixels")
    shot, path = view_with_colorbar(lab, "principal")
    print(f"[browser] principal view with colorbar: {path}")


def dark_grey_pixels(img) -> int:
    """Near-black, unsaturated pixels: black lines (shaded viridis stays purple)."""
    a = px.to_array(img).astype(int)
    return int(((a.max(axis=2) < 60) & (a.max(axis=2) - a.min(axis=2) < 25)).sum())


def test_lab_gradient_arrows(lab):
    (v,) = views(lab, "gradient")
    img = v.screenshot("gradient-arrows")
    # compare with another view of the chapter with no black lines drawn
    ref = views(lab, "mean")[0].screenshot("mean-no-arrows")
    n, n_ref = dark_grey_pixels(img), dark_grey_pixels(ref)
    print(f"[browser] gradient arrows: {n} dark pixels (mean-curvature view: {n_ref})")
    assert n >= 200 and n > 5 * max(n_ref, 1), \
        f"gradient view: {n} black arrow pixels (a view without arrows has {n_ref})"


def test_lab_flow_subplot_is_one_row_of_four_coloured(lab):
    cells = views(lab, "flow_grid")
    px.assert_grid(lab.boxes(cells), rows=1, cols=4, what="mean curvature flow subplot")
    for i, v in enumerate(cells):
        s = px.assert_coloured_view(v.screenshot(f"flow{i}"), min_hues=3,
                                    what=f"flow subplot cell {i} ({v.kind})")
        print(f"[browser] flow cell {i}: hues {s['hues_deg']}")


@pytest.mark.parametrize("dragged", [0, 3])
def test_lab_flow_subplot_is_linked(lab, dragged):
    cells = views(lab, "flow_grid")
    before = [v.screenshot(f"flow{i}-before-drag{dragged}") for i, v in enumerate(cells)]
    drag(lab.page, cells[dragged].surface, dx=70 if dragged == 0 else -70, dy=20)
    after = [v.wait_changed(b, name=f"flow{i}-after-drag{dragged}")
             for i, (v, b) in enumerate(zip(cells, before))]
    for i in range(4):
        px.assert_changed(before[i], after[i], min_fraction=0.02,
                          what=f"flow cell {i} after dragging cell {dragged}")
        px.assert_coloured_view(after[i], min_hues=3, what=f"flow cell {i} after dragging")


def test_lab_animation_slider_redraws(lab):
    (v,) = views(lab, "animation")
    c = cell(lab, "animation")
    out = lab.cell(c)
    assert out.locator(".widget-play").count() == 1, "no Play widget under the animation view"
    before = v.screenshot("animation-0")
    px.assert_coloured_view(before, min_hues=3, what="animation view")
    readout = lab.move_slider(c, presses=9)
    assert readout == "9", f"animation slider readout {readout!r} after 9 presses"
    after = v.wait_changed(before, name="animation-9")
    px.assert_changed(before, after, min_fraction=0.02, what="animation view after the slider")
    px.assert_coloured_view(after, min_hues=3, what="animation view at frame 9")


def test_lab_interact_redraws_live_view_and_keeps_camera(lab):
    (v,) = views(lab, "live")
    c = cell(lab, "interact")
    first = v.screenshot("live-0")
    drag(lab.page, v.surface, dx=80, dy=0)
    turned = v.wait_changed(first, name="live-turned")
    turn_iou = px.mask_iou(first, turned)
    assert turn_iou < 0.95, f"the drag did not turn the live view (IoU {turn_iou:.3f})"
    readout = lab.move_slider(c, presses=9)
    assert readout == "9", f"interact slider readout {readout!r}"
    stepped = v.wait_changed(turned, name="live-step9")
    px.assert_changed(turned, stepped, min_fraction=0.02, what="live view after the slider")
    px.assert_coloured_view(stepped, min_hues=3, what="live view at step 9")
    # the flow shrinks the cow to a blob by step 9: compare poses on frame 0 again
    readout = lab.move_slider(c, presses=9, key="ArrowLeft")
    assert readout == "0", f"interact slider readout {readout!r} after going back"
    back = v.wait_changed(stepped, name="live-step0-again")
    px.assert_changed(stepped, back, min_fraction=0.02, what="live view back at step 0")
    kept, reset = px.mask_iou(turned, back), px.mask_iou(first, back)
    print(f"[browser] live view back at step 0: silhouette IoU with the turned view {kept:.3f}, "
          f"with the unturned view {reset:.3f}")
    assert kept > 0.97, (f"update_object moved the camera: silhouette IoU {kept:.3f} with the turned "
                         f"view (with the unturned view: {reset:.3f})")


def test_lab_double_click_moves_the_geodesic_source(lab):
    """A double click on the bunny runs the kernel's callback: new distances, new stripes, same camera."""
    (v,) = views(lab, "click")
    first, moved, (x, y) = double_click(lab.page, v, at=(0.45, 0.55), name="click")  # on the bunny's body
    px.assert_changed(first, moved, min_fraction=0.02, what="stripes after the double click")
    px.assert_coloured_view(moved, min_hues=3, what="stripes after the double click")
    iou = px.mask_iou(first, moved)
    assert iou > 0.97, f"the click moved the camera (silhouette IoU {iou:.3f})"
    readout = lab.cell(cell(lab, "click")).locator(".igltut-readout")
    lab.page.mouse.move(x + 3, y)
    readout.first.wait_for(timeout=15000)
    assert 0 <= float(readout.first.inner_text()) <= 1  # |sin|: the stripes' value under the pointer


def test_lab_no_new_errors_after_interaction(lab):
    lab.refresh()
    assert not lab.errors, f"cell errors after the interactions: {lab.errors}"
    assert not lab.other_console_errors, f"console errors: {lab.other_console_errors}"
    report_console(lab)
