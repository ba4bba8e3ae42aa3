"""meshplot's drawing keys in the live view (JupyterLab): texture_data, bbox, point_shape='circle'.

The saved page draws the same scenes in tests/test_export_browser.py
(test_meshplot_keys_texture_bbox_and_round_points).
"""

import numpy as np
import pytest

import nbcode
from browser_harness import make_notebook

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

CELL = r'''
import numpy as np
from igltut import subplot
quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
img = np.array([[[1, 0, 0], [1, 0, 0]], [[0, 0, 1], [0, 0, 1]]], float)  # top red, bottom blue
g = subplot(quad, np.array([[0, 1, 2], [0, 2, 3]]), uv=(quad[:, :2] + 1) / 2, texture_data=img,
            s=[1, 3, 0], width=200, height=200)
subplot(0.5 * V / np.abs(V).max(), F, s=[1, 3, 1], data=g, bbox=True, wire_color="blue",
        width=200, height=200)
subplot(np.zeros((1, 3)), None, c="blue", s=[1, 3, 2], data=g, point_size=0.8, point_shape="circle",
        width=200, height=200)
for i in range(3):
    g[i].set_camera(position=(0, 0, 5), target=(0, 0, 0), up=(0, 1, 0))
'''


@pytest.fixture(scope="module")
def run(notebook_runner, tmp_path_factory):
    path = make_notebook(tmp_path_factory.mktemp("nb") / "meshplot_keys.ipynb", [nbcode.SETUP, CELL])
    r = notebook_runner.run(path, frontend="lab", label="meshplot-keys-lab")
    yield r
    notebook_runner.close(r)


def _rgb(img):
    return np.asarray(img.convert("RGB")).astype(int)


def test_texture_bbox_and_round_points_live(run):
    run.assert_clean()
    quad, box, dots = run.views_in_cell(1)
    px = _rgb(quad.screenshot("texture"))
    h, w = px.shape[:2]
    top, bottom = px[int(0.3 * h):int(0.47 * h), int(0.3 * w):int(0.7 * w)], \
        px[int(0.53 * h):int(0.7 * h), int(0.3 * w):int(0.7 * w)]
    assert (top[..., 0] > top[..., 2] + 100).mean() > 0.95      # the image's top row is up
    assert (bottom[..., 2] > bottom[..., 0] + 100).mean() > 0.95
    b = _rgb(box.screenshot("bbox"))
    blue = (b[..., 2] > 150) & (b[..., 0] < 100) & (b[..., 1] < 100)
    ys, xs = np.nonzero(blue)
    assert len(xs) > 100 and xs.max() - xs.min() > 0.3 * b.shape[1]   # the box's edges
    d = _rgb(dots.screenshot("circle"))
    mask = (d[..., 2] > 200) & (d[..., 0] < 80)
    ys, xs = np.nonzero(mask)
    assert len(xs) > 30
    fill = mask.sum() / ((xs.max() - xs.min() + 1) * (ys.max() - ys.min() + 1))
    assert fill == pytest.approx(np.pi / 4, abs=0.12)  # a disc (a square fills 1)
