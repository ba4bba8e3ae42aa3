"""Chapters 0 and 2 (notebooks/chapter0.ipynb, chapter2.ipynb) in JupyterLab and Notebook 7.

Each notebook runs ONCE per front end (module-scoped fixtures, a copy without
stored outputs, as in test_browser_chapter1.py); cells are found by their
source text. Checked:

* every run is clean: no cell error, no console error from igltut;
* chapter 0: the two-triangle view's vertex and face labels are page text
  (``.igltut-label`` spans reading v0..v3, f0, f1), inside the canvas, and they
  follow the camera when the view is dragged; the view and its colorbar
  (with numeric ticks) are drawn;
* chapter 2: every scalar view is pseudocoloured with a colorbar and numeric
  ticks; the biharmonic views' colour range holds the data's (about -1.6 .. 1.6,
  not the fixed values' -1 .. 1); the equality grid is 1 x 3 (fixed values,
  z_c = z_d, equal integrals); the eigenmode slider changes the picture;
* the saved page (``Viewer.save``) shows the same labels as text, escaped (a
  ``<script>`` label is shown, not run), following its own mouse controls.
"""

from __future__ import annotations

import time

import numpy as np

import browser_pixels as px
from browser_harness import REPO_ROOT, chapter_cell, chapter_fixture, chapter_views, drag

NOTEBOOKS = REPO_ROOT / "notebooks"
TIMEOUT, FRAME_TIMEOUT = 300, 60

# name -> (regular expressions the cell's source must all match, number of views)
CELLS = {
    "chapter0": {
        "labels": ((r"add_text\(", r"2triangles|\bp\b"), 1),
        "bunny": ((r"bunny_small",), 1),
        "quads": ((r"polygons=True",), 1),
    },
    "chapter2": {
        "laplace": ((r"camelhead",), 1),
        "biharmonic": ((r"z_free = op\.min_quad_with_fixed",), 1),
        "equality": ((r"\bsubplot\(", r"Aeq_pair"), 3),
        "qp": ((r"plot\(V, F, z_qp",), 1),
        "eigen": ((r"add_animation\(",), 1),
    },
}
LABELS = ["v0", "v1", "v2", "v3", "f0", "f1"]


def _fixture(chapter, frontend):
    return chapter_fixture(NOTEBOOKS / f"{chapter}.ipynb", CELLS[chapter], frontend, f"{chapter}-{frontend}",
                           TIMEOUT, FRAME_TIMEOUT)


lab0 = _fixture("chapter0", "lab")
lab2 = _fixture("chapter2", "lab")
nb7_0 = _fixture("chapter0", "notebook")
nb7_2 = _fixture("chapter2", "notebook")
views = chapter_views


def colorbar_ticks(run, name) -> list:
    """The numbers of the colorbar's tick labels in the cell of ``name`` (first view)."""
    out = run.cell(chapter_cell(run, name))
    bar, ticks = out.locator(".igltut-colorbar"), out.locator(".igltut-cbt")
    assert bar.count() >= 1 and ticks.count() >= 1, f"{name}: no colorbar"
    assert bar.first.is_visible() and ticks.first.is_visible(), f"{name}: colorbar hidden"
    labels = [t.strip() for t in ticks.first.locator("i").all_text_contents()]
    numbers = [float(t) for t in labels]
    assert len(numbers) >= 2 and numbers == sorted(numbers) and numbers[0] < numbers[-1], \
        f"{name}: tick labels {labels}"
    return numbers


def label_boxes(scope) -> dict:
    """{text: centre (x, y)} of every visible .igltut-label under ``scope``."""
    out = {}
    for span in scope.locator(".igltut-label").all():
        box = span.bounding_box()
        if box and span.is_visible():
            out[span.text_content()] = (box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    return out


def labels_after_drag(scope, before: dict, timeout: float = 10.0) -> tuple:
    """Poll the labels' centres (they follow the camera in the frames after a drag) until
    at least 4 of them moved more than 3 px from ``before``, or ``timeout`` seconds passed;
    (centres now, names of the moved labels)."""
    deadline = time.monotonic() + timeout
    while True:
        after = label_boxes(scope)
        moved = [k for k in before if k in after and
                 np.hypot(after[k][0] - before[k][0], after[k][1] - before[k][1]) > 3]
        if len(moved) >= 4 or time.monotonic() > deadline:
            return after, moved
        time.sleep(0.1)


def check_labels(run):
    """The chapter-0 labels: readable page text, inside the canvas, following a drag."""
    (v,) = views(run, "labels")
    out = run.cell(chapter_cell(run, "labels"))
    v.locator.evaluate("el => el.scrollIntoView({block: 'center'})")
    run.page.wait_for_function(
        "el => el.querySelectorAll('.igltut-label').length === 6 && "
        "el.querySelector('.igltut-labels') && el.querySelector('.igltut-labels').dataset.placed",
        arg=out.element_handle(), timeout=20_000)
    texts = [t.strip() for t in out.locator(".igltut-label").all_text_contents()]
    assert texts == LABELS, f"labels in the page: {texts}"
    canvas = v.surface.bounding_box()
    before = label_boxes(out)
    assert sorted(before) == sorted(LABELS), f"visible labels: {sorted(before)}"
    for text, (x, y) in before.items():
        assert canvas["x"] <= x <= canvas["x"] + canvas["width"] and \
            canvas["y"] <= y <= canvas["y"] + canvas["height"], f"label {text} at {(x, y)} outside {canvas}"
    # a face label lies between its triangle's vertex labels (f0: v0 v1 v2)
    xs = [before[k][0] for k in ("v0", "v1", "v2")]
    assert min(xs) < before["f0"][0] < max(xs)
    img = v.screenshot("chapter0-labels")
    px.assert_coloured_view(img, min_hues=2, what="two triangles")
    colorbar_ticks(run, "labels")
    drag(run.page, v.surface, dx=90, dy=30)
    after, moved = labels_after_drag(out, before)
    assert len(moved) >= 4, f"labels did not follow the camera: before {before}, after {after}"
    return texts


def check_scalar_views(run, names):
    for name in names:
        for i, v in enumerate(views(run, name)):
            px.assert_coloured_view(v.screenshot(f"{run.label}-{name}{i}"), min_hues=3, what=f"{name} view {i}")
        colorbar_ticks(run, name)


def check_eigen_slider(run):
    (v,) = views(run, "eigen")
    c = chapter_cell(run, "eigen")
    out = run.cell(c)
    assert out.locator(".widget-play").count() == 1, "no Play widget under the eigenmode view"
    before = v.screenshot(f"{run.label}-eigen-mode1")
    px.assert_coloured_view(before, min_hues=3, what="eigenmode view")
    readout = run.move_slider(c, presses=3)
    assert readout == "3", f"eigenmode slider readout {readout!r} after 3 presses"
    after = v.wait_changed(before, name=f"{run.label}-eigen-mode4")
    px.assert_changed(before, after, min_fraction=0.02, what="eigenmode view after the slider")
    assert colorbar_ticks(run, "eigen") == sorted(colorbar_ticks(run, "eigen"))


# ------------------------------------------------------------------------- JupyterLab

def test_lab_chapter0_runs_clean_with_readable_labels(lab0):
    lab0.assert_clean()
    print(f"[browser] chapter 0 in JupyterLab: labels {check_labels(lab0)}")
    check_scalar_views(lab0, ["bunny", "quads"])


def test_lab_chapter2_runs_clean_and_draws(lab2):
    lab2.assert_clean()
    check_scalar_views(lab2, ["laplace", "biharmonic", "equality", "qp", "eigen"])
    px.assert_grid(lab2.boxes(views(lab2, "equality")), rows=1, cols=3, what="equality constraints")
    for name in ("biharmonic", "equality"):
        ticks = colorbar_ticks(lab2, name)
        print(f"[browser] chapter 2 {name} colorbar ticks {ticks}")
        assert ticks[0] <= -1.5 and ticks[-1] >= 1.5, f"{name}: the colour range {ticks} hides the overshoot"


def test_lab_chapter2_eigenmode_slider_changes_the_picture(lab2):
    check_eigen_slider(lab2)
    lab2.refresh()
    assert not lab2.errors and not lab2.other_console_errors, (lab2.errors, lab2.other_console_errors)


# ------------------------------------------------------------------------- Notebook 7

def test_notebook7_chapter0_labels(nb7_0):
    nb7_0.assert_clean()
    check_labels(nb7_0)


def test_notebook7_chapter2_draws_and_slides(nb7_2):
    nb7_2.assert_clean()
    check_scalar_views(nb7_2, ["laplace", "qp", "eigen"])
    check_eigen_slider(nb7_2)


# ------------------------------------------------------------------------- saved page

def test_saved_page_labels_are_escaped_text(browser, tmp_path):
    import igltut
    V, F = igltut.read_mesh(igltut.data_path("2triangles.off"))
    p = igltut.plot(V, F, c=np.arange(2.0))
    p.add_text(V, ["v0", "v1", "v2", "<script>window.PWNED = 1</script>"])
    p.add_text(V[F].mean(axis=1), ["<img src=x onerror='window.PWNED=2'>", "f1"], text_color="blue")
    path = p.save(tmp_path / "labels.html")
    context = browser.new_context(device_scale_factor=1, viewport={"width": 1000, "height": 800})
    try:
        page = context.new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("console", lambda m: m.type == "error" and errors.append(m.text))
        page.goto(path.as_uri())
        page.wait_for_function("document.body && document.body.dataset.ready === '1'", timeout=20_000)
        texts = page.locator(".igltut-label").all_text_contents()
        assert texts == ["v0", "v1", "v2", "<script>window.PWNED = 1</script>",
                         "<img src=x onerror='window.PWNED=2'>", "f1"]
        assert page.evaluate("window.PWNED === undefined") and page.locator("img").count() == 0
        canvas = page.locator("canvas.igltut-canvas").first
        box = canvas.bounding_box()
        before = label_boxes(page)
        assert len(before) == 6
        for x, y in before.values():
            assert box["x"] <= x <= box["x"] + box["width"] and box["y"] <= y <= box["y"] + box["height"]
        drag(page, canvas, dx=80, dy=20)
        after, moved = labels_after_drag(page, before)
        assert len(moved) >= 4, f"labels did not follow the camera: before {before}, after {after}"
        assert errors == []
    finally:
        context.close()
