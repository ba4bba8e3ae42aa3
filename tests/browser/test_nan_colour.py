"""The NaN colour shows exactly where a value is NaN: live (pythreejs) and saved (the page).

Fields that use every colour code (0..254, the lowest and highest many times:
noise clipped at both ends of ``normalize``) are drawn on camelhead at several
view sizes, per vertex and per face, and in a 2 x 3 grid of small cells; no
pixel of any view may show the NaN colour (magenta, scaled by the lighting).
Before the colour-code texture had its NaN row (igltut/viewer/style.py,
"Colour codes"), multisampling sampled the varying u at pixel centres outside
a face's corners, past the last colormap texel, into the NaN texel next to it:
10 to 20 magenta pixels a view.

Where some values are NaN (a flat grid seen head-on, so that areas on screen
are proportional to areas on the mesh), the NaN-coloured pixels number what
the contract says: per face, the NaN faces' share of the mesh; per vertex, a
quarter of each face with one NaN corner, three quarters with two, all of a
face with three.
"""

import numpy as np
import pytest

import browser_pixels as px
from browser_harness import make_notebook
from parity import saved_canvases

SETUP = r'''
import numpy as np
import igltut
from igltut import plot, subplot
from igltut.viewer import colors

V, F = igltut.read_mesh(igltut.data_path("camelhead.off"))
rng = np.random.default_rng(20)
t = (V[:, 1] - V[:, 1].min()) / np.ptp(V[:, 1])
cv = t + 0.45 * rng.standard_normal(len(V))      # per vertex, normalized to [0, 1] below
cf = cv[F].mean(axis=1) + 0.3 * rng.standard_normal(len(F))   # per face
N = dict(normalize=[0.0, 1.0])
for c in (cv, cf):
    codes = colors.quantize(c, 0.0, 1.0)
    print(len(np.unique(codes)), np.count_nonzero(codes == 0) > 50, np.count_nonzero(codes == 254) > 50)

# a flat 12 x 12 grid of squares in the xy-plane, seen head-on
n = 12
x, y = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1), indexing="ij")
GV = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], -1)
a = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
GF = np.concatenate([np.stack([a, a + n + 1, a + n + 2], -1), np.stack([a, a + n + 2, a + 1], -1)])
HEAD_ON = dict(position=(0.5, 0.5, 3.0), target=(0.5, 0.5, 0.0), up=(0, 1, 0))
gc = rng.uniform(-0.2, 1.2, len(GV))             # finite values using every level (clipped at both ends)
'''

CELLS = {
    "vertex_600": 'view = plot(V, F, cv, **N, width=600, height=600)',
    "vertex_240": 'view = plot(V, F, cv, **N, width=240, height=200)',
    "face_320": 'view = plot(V, F, cf, **N, width=320, height=320)',
    "grid": ('view = subplot(V, F, cv, **N, s=[2, 3, 0], width=150, height=120)\n'
             'for i in range(1, 6):\n'
             '    subplot(V, F, cf if i % 2 else cv, **N, s=[2, 3, i], data=view, width=150, height=120)'),
    # NaN faces: a 4 x 4 block of squares (32 of 288 faces), every other face finite
    "nan_face": ('gfc = gc[GF].mean(axis=1)\n'
                 'block = np.isin(np.arange(len(GF)) % (n * n), [i * n + j for i in range(3, 7) for j in range(2, 6)])\n'
                 'gfc[block] = np.nan\n'
                 'view = plot(GV, GF, gfc, **N, width=300, height=300)\n'
                 'view.set_camera(**HEAD_ON)\n'
                 'print("expected share", round(block.mean(), 6))'),
    # NaN vertices: a 4 x 3 block of vertices; the share of the area the contract paints NaN
    "nan_vertex": ('gvc = gc.copy()\n'
                   'ii, jj = np.divmod(np.arange(len(GV)), n + 1)\n'
                   'gvc[(ii >= 4) & (ii < 8) & (jj >= 5) & (jj < 8)] = np.inf\n'
                   'nan_corners = (~np.isfinite(gvc[GF])).sum(axis=1)\n'
                   'share = np.array([0, 0.25, 0.75, 1.0])[nan_corners].mean()\n'
                   'view = plot(GV, GF, gvc, **N, width=300, height=300)\n'
                   'view.set_camera(**HEAD_ON)\n'
                   'print("expected share", round(share, 6))'),
}

SAVE = "view.save({path!r})"


def nan_mask(img, nan=(255, 0, 255)):
    """Pixels of the NaN colour under the lighting: k * nan for some k (a lit colour keeps its
    direction in RGB), to within rounding; dark pixels (< 30) excepted."""
    a = px.to_array(img).astype(float)
    n = np.asarray(nan, float)
    k = a @ n / (n @ n)
    residual = np.abs(a - k[..., None] * n).max(axis=2)
    return (a.max(axis=2) >= 30) & (residual <= 0.03 * a.max(axis=2) + 1.5)


@pytest.fixture(scope="module")
def views(notebook_runner, browser, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("nan")
    sources = [SETUP] + [src + "\n" + SAVE.format(path=str(tmp / f"nan_{kind}.html")) for kind, src in CELLS.items()]
    run = notebook_runner.run(make_notebook(tmp / "nan_colour.ipynb", sources), frontend="lab",
                              label="nan-colour")
    out = {}
    for i, kind in enumerate(CELLS, start=1):
        live = [v.screenshot(f"nan-{kind}-live-{k}") for k, v in enumerate(run.views_in_cell(i))]
        saved = saved_canvases(browser, tmp / f"nan_{kind}.html")
        for k, img in enumerate(saved):
            run.save_image(img, f"nan-{kind}-saved-{k}")
        out[kind] = (live, saved, run.outputs_text(i))
    yield run, out
    notebook_runner.close(run)


def test_notebook_runs_clean_and_uses_every_code(views):
    run, _ = views
    run.assert_clean()
    # every level 0..254, the two ends more than 50 times each, per vertex and per face
    assert run.outputs_text(0).split() == ["255", "True", "True"] * 2


@pytest.mark.parametrize("kind", ["vertex_600", "vertex_240", "face_320", "grid"])
def test_no_nan_colour_without_nan(views, kind):
    _, out = views
    live, saved, _ = out[kind]
    assert len(live) == len(saved) == (6 if kind == "grid" else 1)
    counts = {f"{where}[{k}]": int(nan_mask(img).sum())
              for where, imgs in (("live", live), ("saved", saved)) for k, img in enumerate(imgs)}
    print(kind, counts)
    assert not any(counts.values()), f"NaN-coloured pixels where no value is NaN: {counts}"
    for where, imgs in (("live", live), ("saved", saved)):
        for img in imgs:
            # the views show the colormap (a noisy per-face field in a small cell has many
            # pixels at edges, blends of two levels that lie off the colormap's curve)
            px.assert_colormap(img, min_fraction=0.5, what=f"{kind} {where}")


@pytest.mark.parametrize("kind", ["nan_face", "nan_vertex"])
def test_nan_colour_where_nan(views, kind):
    _, out = views
    live, saved, text = out[kind]
    share = float(text.split("expected share")[1].split()[0])
    for where, (img,) in (("live", live), ("saved", saved)):
        mesh = px.foreground_mask(img)
        nan = nan_mask(img)
        expected = share * mesh.sum()
        print(f"{kind} {where}: {int(nan.sum())} NaN pixels, expected {expected:.0f} of {int(mesh.sum())}")
        # antialiased edges blend the NaN colour with its neighbours: a 1-pixel rim of the NaN region
        assert abs(nan.sum() - expected) <= 0.06 * expected, (where, int(nan.sum()), expected)
