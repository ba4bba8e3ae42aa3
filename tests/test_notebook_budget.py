"""The size budget of the chapter notebooks: each at most 3 MB; the Python tutorial's eight
chapters (chapter0-7) together at most 20 MB, and the companion notebooks of the C++
tutorial's sections (chapter1b, 3b, 4b, 7b, 8, 8b, ...) together at most 15 MB.

A notebook stores every view once, as widget state (what JupyterLab and
Notebook 7 draw from when it is reopened without a kernel); no HTML fallback
beside it (see igltut/viewer/config.py for why). This test reads the files
as committed, so a chapter that outgrows the budget fails here, and says
what the bytes are.
"""

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted((ROOT / "notebooks").glob("chapter*.ipynb"))
MB = 1_000_000
PER_CHAPTER, TOTAL, COMPANION_TOTAL = 3 * MB, 20 * MB, 15 * MB
PYTHON_TUTORIAL = [p for p in CHAPTERS if p.stem[len("chapter"):].isdigit() and int(p.stem[7:]) <= 7]
COMPANIONS = [p for p in CHAPTERS if p not in PYTHON_TUTORIAL]
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def breakdown(path):
    """(widget-state bytes, text/html output bytes) of a notebook, as JSON text."""
    nb = json.loads(path.read_text())
    state = len(json.dumps(nb["metadata"].get("widgets", {})))
    html = sum(len(json.dumps(o["data"]["text/html"])) for c in nb["cells"]
               for o in c.get("outputs", []) if "text/html" in o.get("data", {}))
    return state, html


def test_there_are_chapters():
    assert CHAPTERS, "no notebooks/chapter*.ipynb"


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.name for p in CHAPTERS])
def test_each_chapter_within_3_mb(path):
    size = path.stat().st_size
    state, html = breakdown(path)
    assert size <= PER_CHAPTER, (f"{path.name}: {size / MB:.2f} MB > 3 MB "
                                 f"(widget state {state / MB:.2f} MB, text/html {html / MB:.2f} MB)")


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.name for p in CHAPTERS])
def test_views_are_stored_once(path):
    """Widget views carry no igltut HTML fallback: JupyterLab and Notebook 7 never show it."""
    nb = json.loads(path.read_text())
    doubled = [i for i, c in enumerate(nb["cells"]) for o in c.get("outputs", [])
               if "application/vnd.jupyter.widget-view+json" in o.get("data", {})
               and "igltut-fallback" in "".join(o["data"].get("text/html", ""))]
    assert not doubled, f"{path.name}: cells {doubled} store a view twice (widget + HTML fallback)"
    views = [o for c in nb["cells"] for o in c.get("outputs", [])
             if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    if views:
        assert nb["metadata"].get("widgets", {}).get(WIDGET_STATE, {}).get("state"), \
            f"{path.name}: views without saved widget state would not show when reopened"


@pytest.mark.parametrize("group, budget", [(PYTHON_TUTORIAL, TOTAL), (COMPANIONS, COMPANION_TOTAL)],
                         ids=["python-tutorial-20MB", "cpp-companions-15MB"])
def test_all_chapters_within_their_total(group, budget):
    assert len(PYTHON_TUTORIAL) == 8, [p.name for p in PYTHON_TUTORIAL]
    sizes = {p.name: p.stat().st_size for p in group}
    assert sum(sizes.values()) <= budget, (f"chapters total {sum(sizes.values()) / MB:.2f} MB > {budget / MB:.0f} MB: "
                                           + ", ".join(f"{n} {s / MB:.2f}" for n, s in sizes.items()))
