"""Picking in JupyterLab: a double click on a known pixel of a mesh runs the on_click callback in
the kernel (a Label it sets changes on the page, and the kernel holds the pick), and moving the
mouse over a scalar-coloured mesh shows the value under the pointer beside the colorbar.

The mesh is the generated ellipsoid (x in [-1.6, 1.6], y in [-1, 1], z in [-0.8, 0.8]) coloured by
x, seen along -z: the view's centre pixel is on its top, near (0, 0, 0.8), where x is about 0.
"""

import json
import re

import pytest

import nbcode
from browser_harness import make_notebook, wait_js, wait_live

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

SETUP = nbcode.SETUP + r'''
import igltut
V, F, _ = ellipsoid()
VV, FF = V.astype(np.float64), F.astype(np.int64)
'''

CLICK = r'''
picks = []
label = widgets.Label("no pick yet")
view = igltut.plot(VV, FF, VV[:, 0], shading={"wireframe": False})

def picked(vertex, face, point):
    picks.append((vertex, face, [float(x) for x in point]))
    label.value = f"picked vertex {vertex} face {face}"

view.on_click(picked)
display(label)
'''

CELLS = [SETUP, CLICK]
C_CLICK = 1


@pytest.fixture(scope="module")
def run(notebook_runner, tmp_path_factory):
    path = make_notebook(tmp_path_factory.mktemp("nb") / "picking.ipynb", CELLS)
    r = notebook_runner.run(path, frontend="lab", label="picking-lab")
    yield r
    notebook_runner.close(r)


def centre(run):
    (v,) = run.views_in_cell(C_CLICK)
    v.locator.scroll_into_view_if_needed()
    box = v.surface.bounding_box()
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


def test_double_click_runs_the_callback_in_the_kernel(run):
    run.assert_clean()
    label = run.cell(C_CLICK).locator(".widget-label").first
    assert label.inner_text().strip() == "no pick yet"
    x, y = centre(run)
    run.page.mouse.move(x, y)
    wait_live(run.page, run.views_in_cell(C_CLICK)[0].surface)  # the pickers work on the live canvas
    run.page.mouse.dblclick(x, y)
    label.page.wait_for_function(
        "(el) => el.textContent.startsWith('picked')", arg=label.element_handle(), timeout=15000)
    m = re.match(r"picked vertex (\d+) face (\d+)", label.inner_text().strip())
    assert m, label.inner_text()
    out = run.kernel_execute(
        "import json\nvertex, face, point = picks[-1]\n"
        "print(json.dumps({'n': len(picks), 'corner': bool(vertex in FF[face]), 'point': point,"
        " 'gap': float(np.linalg.norm(VV[vertex] - point))}))")
    pick = json.loads(out.strip().splitlines()[-1])
    assert pick["n"] == 1 and pick["corner"] and pick["gap"] < 0.2, pick
    px, py, pz = pick["point"]
    assert abs(px) < 0.1 and abs(py) < 0.1 and abs(pz) == pytest.approx(0.8, abs=0.05), pick  # the top


def test_hover_shows_the_value_under_the_pointer(run):
    x, y = centre(run)
    readout = run.cell(C_CLICK).locator(".igltut-readout")
    box = run.views_in_cell(C_CLICK)[0].surface.bounding_box()
    # right of the centre, x grows: the readout follows the pointer
    run.page.mouse.move(x + 0.25 * box["width"], y)
    wait_live(run.page, run.views_in_cell(C_CLICK)[0].surface)  # the hover picker works on the live canvas
    run.page.mouse.move(x + 0.25 * box["width"] + 2, y)
    readout.first.wait_for(timeout=15000)
    value = float(readout.first.inner_text())
    assert 0.3 < value < 1.6, value
    run.page.mouse.move(x, y)
    # each value is a new element (the HTML widget's content is replaced): look it up each time
    wait_js(run.page, "(cell) => { const r = cell.querySelector('.igltut-readout'); "
            "return r !== null && Math.abs(parseFloat(r.textContent)) < 0.15; }",
            run.cell(C_CLICK).element_handle(), timeout=15,
            what="a readout near 0 at the top of the ellipsoid")
    text = readout.first.inner_text()
    assert abs(float(text)) < 0.15, f"readout at the top of the ellipsoid: {text!r}"
