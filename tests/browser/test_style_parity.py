"""The live view (pythreejs in JupyterLab) and the saved page (file://) draw every scene kind alike.

One notebook draws all the scene kinds of tests/browser/parity.py live and
saves each to one page; each view's canvas is compared with the saved page's
(same size, same camera, colorbar outside the canvas): foreground-mask IoU
>= 0.95 and mean colour difference <= 8/255 over the foreground, per view.
Before the style contract (igltut/viewer/style.py) points came out about
3.7 times narrower live than saved (1 / tan(15 degrees)), and this fails.
"zoom_wheel" is zoomed in with the wheel in both: before near and far were one
rule (style.zoom_range) the live view kept its near plane and clipped the whole
torus (IoU 0.0, colour difference 142.8/255). "orbit" is dragged 60 x 25 pixels in
both: the page tilted the other way from OrbitControls (IoU 0.29, 141.1/255).
"""

import pytest

from parity import run_parity

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

MIN_IOU = 0.95
MAX_DIFF = 8 / 255


@pytest.fixture(scope="module")
def parity(notebook_runner, browser, tmp_path_factory):
    results, run = run_parity(notebook_runner, browser, tmp_path_factory.mktemp("parity"))
    yield results, run
    notebook_runner.close(run)


def test_live_and_saved_views_agree(parity):
    parity, run = parity
    lines, bad = [], []
    for kind, views in parity.items():
        for k, (iou, diff) in enumerate(views):
            lines.append(f"{kind}[{k}]: IoU {iou:.4f}, colour difference {255 * diff:.2f}/255")
            if iou < MIN_IOU or diff > MAX_DIFF:
                bad.append(lines[-1])
    print("\n" + "\n".join(lines))
    assert not bad, "live and saved views differ:\n" + "\n".join(bad)


def test_parity_notebook_runs_clean(parity):
    # separate from the pixels, so that a failure here says what it is
    parity[1].assert_clean()
