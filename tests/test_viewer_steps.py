"""uint16 steps (igltut/viewer/steps.py, static/igltut-steps.js): one encoding, written once."""

import re
from pathlib import Path

import numpy as np
import pytest

from igltut.viewer import animation, html, labels, steps

STATIC = Path(html.STATIC)


def test_encode_known_values():
    a = np.array([[0.0, 2.0, 5.0], [1.0, 2.0, 7.0], [0.5, 2.0, 6.0]])
    q, lo, step = steps.encode(a, 3)
    assert q.dtype == np.uint16 and q.shape == (3, 3)
    assert lo == [0.0, 2.0, 5.0] and step == pytest.approx([1 / 65535, 0.0, 2 / 65535])
    assert q[:, 0].tolist() == [0, 65535, 32768] and q[:, 1].tolist() == [0, 0, 0]
    assert q[:, 2].tolist() == [0, 65535, 32768]
    back = np.asarray(lo) + np.asarray(step) * q
    assert np.abs(back - a).max() <= max(step) / 2 + 1e-15
    empty, lo, step = steps.encode(np.zeros((0, 3)), 3)
    assert empty.shape == (0, 3) and lo == [0.0, 0.0, 0.0] and step == [0.0, 0.0, 0.0]


def test_page_positions_and_frames_use_the_one_encoding():
    rng = np.random.default_rng(1)
    V = rng.random((50, 3)) * [3.0, 1.0, 0.01]
    blob = html._Blob(quantize=True)
    ref = blob.positions(V)
    q, lo, step = steps.encode(V, 3)
    assert ref["quant"] == {"lo": lo, "step": step}
    got = np.frombuffer(blob.bytes(), dtype="<u2", count=ref["length"], offset=ref["offset"]).reshape(V.shape)
    assert np.array_equal(got, q)
    frames = [V.astype(np.float32), (2 * V).astype(np.float32)]
    fq, offset, scale = animation.quantize(frames)
    q2, lo2, step2 = steps.encode(np.stack(frames), 3)
    assert (offset, scale) == (lo2, step2) and all(np.array_equal(a, b) for a, b in zip(fq, q2))


def _code(text):
    return re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)


def test_the_decoder_and_the_label_placement_are_written_once():
    files = {p.name: _code(p.read_text()) for p in STATIC.glob("*.js")}
    assert [n for n, t in files.items() if "function decodeSteps" in t] == ["igltut-steps.js"]
    assert [n for n, t in files.items() if "function placeLabel" in t] == ["igltut-label-place.js"]
    assert [n for n, t in files.items() if ".project(" in t] == ["igltut-label-place.js"]
    assert [n for n, t in files.items() if "% c]" in t] == ["igltut-steps.js"]
    # and both users load them: the page's runtime and the anywidget modules
    page = html.runtime()
    assert page.index("function decodeSteps") < page.index("function placeLabel") < page.index("igltut-view.js: draws")
    assert "function decodeSteps" in animation.ESM and "function placeLabel" in labels.ESM
    py = [p.name for p in STATIC.parent.glob("*.py") if re.search(r"np.rint\(.*astype\(np.uint16\)", p.read_text())]
    assert py == ["steps.py"]
