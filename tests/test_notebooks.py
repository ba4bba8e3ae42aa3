"""The chapter notebooks under strict nbval: the stored outputs are checked, so a changed result fails.

`make test` runs nbval on notebooks/*.ipynb directly; this module proves that
the check has teeth: it alters stored values in a copy of chapter 1 and
expects nbval to report exactly those cells, and that the sanitize file
hides nothing meaningful.
"""

import configparser
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHAPTER1 = ROOT / "notebooks" / "chapter1.ipynb"
SANITIZE = ROOT / "notebooks" / "sanitize.cfg"


def _outputs_text(cell):
    for out in cell.get("outputs", []):
        text = out.get("text") or out.get("data", {}).get("text/plain", "")
        yield "".join(text) if isinstance(text, list) else text


def _find_cell(nb, needle):
    for i, cell in enumerate(nb["cells"]):
        if cell["cell_type"] == "code" and any(needle in t for t in _outputs_text(cell)):
            return i
    raise AssertionError(f"no stored output contains {needle!r}")


def _replace_in_outputs(cell, old, new):
    for out in cell["outputs"]:
        for holder, key in ((out, "text"), (out.get("data", {}), "text/plain")):
            if key in holder:
                text = "".join(holder[key]) if isinstance(holder[key], list) else holder[key]
                holder[key] = text.replace(old, new)


def _run_nbval(path):
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "--nbval", "--nbval-current-env",
         "--nbval-sanitize-with", str(SANITIZE), str(path), "-q", "--no-header", "-rf"],
        capture_output=True, text=True, cwd=path.parent, timeout=600)


def test_chapter1_has_stored_outputs_for_every_view():
    nb = json.loads(CHAPTER1.read_text())
    summaries = [t for c in nb["cells"] if c["cell_type"] == "code" for t in _outputs_text(c)
                 if t.startswith(("Viewer ", "Subplot "))]
    assert len(summaries) == 10  # nine figures and the click-to-move-the-source bunny
    assert any("lines 1 (1250 segments, red); lines 2 (1250 segments, green)" in s for s in summaries)
    assert any("animated over 11 frames" in s for s in summaries)


def test_sanitizers_leave_results_alone():
    """No sanitize pattern may match a printed number or a view summary."""
    cfg = configparser.ConfigParser()
    cfg.read(SANITIZE)
    patterns = [re.compile(cfg[s]["regex"]) for s in cfg.sections()]
    nb = json.loads(CHAPTER1.read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] != "code":
            continue
        for text in _outputs_text(cell):
            for p in patterns:
                assert not p.search(text), f"{p.pattern!r} would hide part of {text[:80]!r}"


@pytest.mark.slow
def test_nbval_fails_on_an_altered_value_and_an_altered_view(tmp_path):
    nb = json.loads(CHAPTER1.read_text())
    geodesic = _find_cell(nb, "the farthest vertex is 0.1596 away")
    _replace_in_outputs(nb["cells"][geodesic], "0.1596", "0.1597")
    view = _find_cell(nb, "per-vertex scalar -0.191..0.209, viridis")
    _replace_in_outputs(nb["cells"][view], "-0.191..0.209", "-0.191..0.300")
    copy = tmp_path / "chapter1.ipynb"
    copy.write_text(json.dumps(nb))

    result = _run_nbval(copy)
    assert result.returncode == 1, result.stdout[-2000:]
    failed = re.findall(r"FAILED .*::Cell (\d+)", result.stdout)
    code_cells = [i for i, c in enumerate(nb["cells"]) if c["cell_type"] == "code"]
    assert sorted(int(n) for n in failed) == sorted([code_cells.index(geodesic), code_cells.index(view)])
    assert "0.1597" in result.stdout and "0.1596" in result.stdout


@pytest.mark.parametrize("name, views, needles", [
    ("chapter0.ipynb", 3, ["text 1 (4 labels, black 20px); text 2 (2 labels, blue 18px)"]),
    ("chapter2.ipynb", 5, ["animated over 9 frames", "Subplot 1x3", "per-vertex scalar 0..1, viridis"]),
])
def test_chapters_0_and_2_have_stored_outputs_for_every_view(name, views, needles):
    nb = json.loads((ROOT / "notebooks" / name).read_text())
    summaries = [t for c in nb["cells"] if c["cell_type"] == "code" for t in _outputs_text(c)
                 if t.startswith(("Viewer ", "Subplot "))]
    assert len(summaries) == views
    for needle in needles:
        assert any(needle in s for s in summaries)
