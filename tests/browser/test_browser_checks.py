"""The checks can fail: broken views, drawn with pythreejs directly, are caught.

A single flat colour, all-NaN colours and an empty renderer must each fail
``assert_coloured_view``; a 2 x 2 grid must not pass for a 1 x 4 strip. Also:
with more views than pythreejs's pool of 8 WebGL contexts, the frozen views
(pythreejs swaps their canvas for an <img> of the last frame) still show their
picture and come back to life under the mouse.
"""

import pytest

import browser_pixels as px
import nbcode
from browser_harness import drag, make_notebook

BROKEN = [nbcode.SETUP, nbcode.FLAT, nbcode.NAN_COLOURS, nbcode.BLANK, nbcode.GRID]


@pytest.fixture(scope="module")
def broken(notebook_runner, tmp_path_factory):
    path = make_notebook(tmp_path_factory.mktemp("nb") / "broken.ipynb", BROKEN)
    run = notebook_runner.run(path, frontend="lab", label="broken-lab")
    yield run
    notebook_runner.close(run)


def test_broken_notebook_itself_runs_clean(broken):
    broken.assert_clean()
    assert [len(broken.views_in_cell(c)) for c in (1, 2, 3, 4)] == [1, 1, 1, 4]


def test_flat_colour_is_caught(broken):
    (v,) = broken.views_in_cell(1)
    img = v.screenshot("flat")
    px.assert_not_blank(img, min_fraction=0.2)  # it is drawn, and lit ...
    assert px.distinct_colours(img) > 20  # ... with many shades ...
    with pytest.raises(AssertionError, match="not pseudocoloured"):
        px.assert_coloured_view(img)  # ... of one hue
    print(f"flat: {px.pseudocolour_stats(img)}")


def test_nan_colours_are_caught(broken):
    (v,) = broken.views_in_cell(2)
    img = v.screenshot("nan")
    with pytest.raises(AssertionError, match="blank|not pseudocoloured") as e:
        px.assert_coloured_view(img)
    print(f"NaN colours: {e.value}")


def test_empty_renderer_is_caught(broken):
    (v,) = broken.views_in_cell(3)
    img = v.screenshot("blank")
    with pytest.raises(AssertionError, match="blank"):
        px.assert_not_blank(img)


def test_pixels_read_in_the_page_match_the_screenshots(broken):
    """NotebookRun.pixel_stats (one in-page call, used by the newcomer test) gives the same
    figures as a screenshot, for a blank, a one-hue and a pseudocoloured view."""
    stats = broken.pixel_stats()
    for v in broken.views:
        img = v.screenshot(f"stats-{v.index}")
        st = stats[v.index]
        assert st["visible"] and (st["width"], st["height"]) == img.size, (st, img.size)
        assert abs(st["foreground"] - px.foreground_fraction(img)) < 1e-3, (v.index, st)
        assert st["colours"] == px.distinct_colours(img), (v.index, st)
    (blank,) = broken.views_in_cell(3)
    assert stats[blank.index]["foreground"] == 0 and stats[blank.index]["colours"] == 1


def test_grid_shape_is_measured(broken):
    views = broken.views_in_cell(4)
    boxes = broken.boxes(views)
    px.assert_grid(boxes, rows=2, cols=2)
    with pytest.raises(AssertionError, match="expected 1 x 4"):
        px.assert_grid(boxes, rows=1, cols=4)
    for i, v in enumerate(views):
        px.assert_coloured_view(v.screenshot(f"grid{i}"), what=f"grid view {i}")


def test_more_views_than_webgl_contexts(notebook_runner, tmp_path):
    path = make_notebook(tmp_path / "many.ipynb", [nbcode.SETUP, nbcode.MANY])
    run = notebook_runner.run(path, frontend="lab", label="many-lab")
    try:
        run.assert_clean()
        assert len(run.views) == 12
        kinds = [v.kind for v in run.views]
        print(f"12 views: {kinds.count('canvas')} live canvases, {kinds.count('img')} frozen images")
        assert kinds.count("canvas") <= 8
        px.assert_grid(run.boxes(run.views), rows=2, cols=6)
        for v in run.views:
            px.assert_coloured_view(v.screenshot(f"many{v.index}"), what=f"view {v.index} ({v.kind})")
        # A frozen view turns under the mouse (it takes a WebGL context back).
        frozen = next((v for v in run.views if v.kind == "img"), run.views[0])
        before = frozen.screenshot(f"many{frozen.index}-before")
        drag(run.page, frozen.surface, dx=50, dy=0)
        after = frozen.wait_changed(before, min_fraction=0.02, name=f"many{frozen.index}-after")
        px.assert_changed(before, after, min_fraction=0.02, what=f"frozen view {frozen.index}")
    finally:
        notebook_runner.close(run)
