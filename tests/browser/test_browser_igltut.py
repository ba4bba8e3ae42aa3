"""igltut's own views (plot, add_lines, subplot with linked cameras, interact +
update_object, NaN colours, edges added to a view already shown) in JupyterLab,
checked from the pixels.

The notebook uses the chapter-1 call shapes on a generated ellipsoid (stretched
along x, so its silhouette shows how the camera is turned).
"""

import pytest

import browser_pixels as px
import nbcode
from browser_harness import drag, make_notebook

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

SETUP = nbcode.SETUP + r'''
import igltut
from igltut import plot, subplot, interact
VV, FF = V.astype(np.float64), F.astype(np.int64)
'''

PLOT = r'''
plot(VV, FF, VV[:, 2] + 0.3 * VV[:, 0])
'''

LINES = r'''
p = plot(VV, FF, VV[:, 2], shading={"wireframe": False}, return_plot=True)
k = np.arange(0, len(VV), 37)
p.add_lines(VV[k] * 1.02, VV[k] * 1.02 + [0.25, 0, 0], shading={"line_color": "red"})
p.add_lines(VV[k] * 1.02, VV[k] * 1.02 + [0, 0, 0.25], shading={"line_color": "green"})
p
'''

STRIP = r'''
fields = [VV[:, 0], VV[:, 1], VV[:, 2], VV[:, 0] * VV[:, 1]]
grid = subplot(VV, FF, fields[0], s=[1, 4, 0], link=True)
for i in range(1, 4):
    subplot(VV, FF, fields[i], s=[1, 4, i], data=grid)
'''

SLIDER = r'''
live = plot(VV, FF, VV[:, 0], shading={"wireframe": False})

@interact(step=(0, 8))
def show_step(step=0):
    live.update_object(colors=np.sin(3 * VV[:, 0] + 0.8 * step) + VV[:, 2])
'''

NAN = r'''
plot(VV, FF, np.full(len(VV), np.nan))
'''

CELLS = [SETUP, PLOT, LINES, STRIP, SLIDER, NAN]
C_PLOT, C_LINES, C_STRIP, C_SLIDER, C_NAN = 1, 2, 3, 4, 5


@pytest.fixture(scope="module")
def views(notebook_runner, tmp_path_factory):
    path = make_notebook(tmp_path_factory.mktemp("nb") / "igltut_views.ipynb", CELLS)
    run = notebook_runner.run(path, frontend="lab", label="igltut-lab")
    yield run
    notebook_runner.close(run)


def colorbar(run, cell):
    """The colorbar's gradient (with the colormap name): the first of its two HTML widgets."""
    bars = run.cell(cell).locator(".igltut-colorbar")
    assert bars.count() >= 1, f"no colorbar in cell {cell}"
    return bars.first


def colorbar_ticks(run, cell) -> list:
    """The tick labels of the colorbar of ``cell``: the second HTML widget
    (``.igltut-cbt``, one ``<i>`` per tick), as text."""
    ticks = run.cell(cell).locator(".igltut-cbt")
    assert ticks.count() >= 1, f"no colorbar tick labels (.igltut-cbt) in cell {cell}"
    return [t.strip() for t in ticks.first.locator("i").all_text_contents()]


def test_runs_clean_and_summarises(views):
    views.assert_clean()
    assert views.outputs_text(C_PLOT).startswith("Viewer ")
    assert "Subplot 1x4 (linked cameras)" in views.outputs_text(C_STRIP)
    assert [len(views.views_in_cell(c)) for c in (C_PLOT, C_LINES, C_STRIP, C_SLIDER, C_NAN)] == \
        [1, 1, 4, 1, 1]


def test_no_leaked_renderer_views(views):
    """Every renderer view the page created is one that is shown. Leaked views keep
    WebGL contexts from pythreejs's pool of 8, so shown views get frozen (an <img>
    of their last frame) and a frozen view does not follow a linked camera."""
    kinds = [v.kind for v in views.views]
    created = views.renderer_views_created
    assert created == len(views.views), (
        f"{created} renderer views created for {len(views.views)} shown "
        f"({kinds.count('img')} of them frozen)")


def test_plot_pseudocolour_and_colorbar(views):
    (v,) = views.views_in_cell(C_PLOT)
    img = v.screenshot("plot")
    px.assert_coloured_view(img)
    px.assert_colormap(img, "viridis", min_fraction=0.7)
    bar = colorbar(views, C_PLOT)
    bar.scroll_into_view_if_needed()
    from io import BytesIO
    from PIL import Image
    bar_img = Image.open(BytesIO(bar.screenshot())).convert("RGB")
    views.save_image(bar_img, "plot-colorbar")
    px.assert_pseudocolour(bar_img, min_hues=4, what="colorbar")
    assert "viridis" in bar.text_content()
    labels = colorbar_ticks(views, C_PLOT)
    values = [float(t) for t in labels]  # every label is a number
    assert len(values) >= 3 and values == sorted(values), f"colorbar ticks: {labels}"


def test_lines_red_and_green(views):
    (v,) = views.views_in_cell(C_LINES)
    img = v.screenshot("lines")
    px.assert_coloured_view(img)
    px.assert_colour_present(img, (255, 0, 0), tol=50)
    # "green" is CSS/matplotlib green (0, 128, 0); accept pure green as well.
    greens = max(px.colour_pixels(img, (0, 128, 0), 40), px.colour_pixels(img, (0, 255, 0), 40))
    assert greens >= 30, f"{greens} green pixels"


def test_subplot_is_a_1x4_strip(views):
    cells = views.views_in_cell(C_STRIP)
    px.assert_grid(views.boxes(cells), rows=1, cols=4)
    imgs = [v.screenshot(f"strip{i}") for i, v in enumerate(cells)]
    for i, img in enumerate(imgs):
        px.assert_coloured_view(img, what=f"subplot cell {i} ({cells[i].kind})")
    assert views.cell(C_STRIP).locator(".igltut-colorbar").count() == 4


def test_linked_subplot_turns_together(views):
    cells = views.views_in_cell(C_STRIP)
    before = [v.screenshot(f"strip{i}-before") for i, v in enumerate(cells)]
    drag(views.page, cells[0].surface, dx=60, dy=0)
    after = [v.wait_changed(b, name=f"strip{i}-after") for i, (v, b) in enumerate(zip(cells, before))]
    for i in range(4):
        px.assert_changed(before[i], after[i], min_fraction=0.02, what=f"subplot cell {i}")
    for i in range(1, 4):
        iou = px.mask_iou(after[0], after[i])
        assert iou > 0.95, f"cell {i} is not turned like cell 0 (silhouette IoU {iou:.3f})"
    # and the other way round: dragging the last turns the first
    b0 = after[0]
    drag(views.page, cells[3].surface, dx=-50, dy=0)
    a0 = cells[0].wait_changed(b0, name="strip0-after2")
    px.assert_changed(b0, a0, min_fraction=0.02, what="subplot cell 0 after dragging cell 3")


def test_interact_slider_updates_and_camera_stays(views):
    (v,) = views.views_in_cell(C_SLIDER)
    first = v.screenshot("slider-0")
    drag(views.page, v.surface, dx=60, dy=0)
    turned = v.wait_changed(first)
    assert px.mask_iou(first, turned) < 0.95, "the drag did not turn the view"
    ticks = views.cell(C_SLIDER).locator(".igltut-cbt").first
    ticks_before = ticks.inner_html()  # labels and their positions (the range's nice ticks may stay)
    assert views.move_slider(C_SLIDER, presses=3) == "3"
    stepped = v.wait_changed(turned)
    px.assert_changed(turned, stepped, min_fraction=0.05, what="view after update_object")
    px.assert_coloured_view(stepped)
    iou = px.mask_iou(turned, stepped)
    assert iou > 0.97, f"update_object moved the camera (silhouette IoU {iou:.3f})"
    assert ticks.inner_html() != ticks_before, f"the colorbar's ticks did not follow: {ticks_before}"


def test_all_nan_colours_are_caught(views):
    (v,) = views.views_in_cell(C_NAN)
    img = v.screenshot("nan")
    with pytest.raises(AssertionError, match="blank|not pseudocoloured") as e:
        px.assert_coloured_view(img)
    print(f"all-NaN view: {e.value}")


def _dark_fraction(img):
    """Share of the view's foreground pixels that are near black (edges drawn in black)."""
    a = px.to_array(img).astype(int)
    return float((a.max(axis=2)[px.foreground_mask(img)] < 40).mean())


def test_edges_added_later_switch_the_surface_offset_on(views):
    """Edges added from the kernel to a view already shown (the slider's; no new view: the
    page holds pythreejs's 8 WebGL contexts already) lie exactly on the surface. The
    surface's polygon offset, off while nothing was over it, is switched on, so they win
    the depth test; switching it off again makes the surface hide part of them."""
    (v,) = views.views_in_cell(C_SLIDER)
    before = v.screenshot("edges-before")
    offsets = views.kernel_execute(
        "_E = np.unique(np.sort(np.vstack([FF[:, [0, 1]], FF[:, [1, 2]], FF[:, [2, 0]]]), axis=1), axis=0)\n"
        "print([n.material.polygonOffset for n in live._view.drawn[0].passes], end=' ')\n"
        "live.add_edges(VV, _E, shading={'line_color': 'black'})\n"
        "print([n.material.polygonOffset for n in live._view.drawn[0].passes])")
    assert offsets.strip() == "[False] [True]", offsets
    on = v.wait_changed(before, name="edges-offset-on")
    views.kernel_execute("for _n in live._view.drawn[0].passes: _n.material.polygonOffset = False")
    off = v.wait_changed(on, name="edges-offset-off")
    dark = [_dark_fraction(img) for img in (before, on, off)]
    print("near-black share of the mesh: before the edges {:.1%}, with the offset {:.1%}, "
          "without {:.1%}".format(*dark))
    assert dark[1] > dark[0] + 0.15 and dark[1] > 1.3 * dark[2], dark
