"""`make execute` is byte for byte reproducible: executing a chapter twice gives the same file.

Two copies of one chapter are executed with ``tools/execute_notebooks.py``
(in a scratch directory, each on its own fresh kernel: the id seeding, not
luck, must make them equal) and compared byte for byte. The checks on the
result say what the equality rests on: no timestamps, seeded widget ids that
differ between chapters, widget state present and self-consistent.
"""

import importlib.util
import json
import re
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
#: The chapter executed: chapter 1 runs in about 15 s. Any chapter would do.
CHAPTER = NOTEBOOKS / "chapter1.ipynb"


def _tool():
    spec = importlib.util.spec_from_file_location("execute_notebooks", ROOT / "tools" / "execute_notebooks.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _copy(tmp, name):
    """tmp/name/notebooks/<chapter> with tmp/name/data -> the repo's data (as `../data` in notebooks)."""
    base = tmp / name
    (base / "notebooks").mkdir(parents=True)
    (base / "data").symlink_to(ROOT / "data", target_is_directory=True)
    return Path(shutil.copy(CHAPTER, base / "notebooks" / CHAPTER.name))


def test_seeds_differ_between_chapters_and_not_between_copies():
    tool = _tool()
    assert tool.seed_for("notebooks/chapter1.ipynb") == tool.seed_for("/tmp/x/chapter1.ipynb")
    seeds = {tool.seed_for(f"chapter{i}.ipynb") for i in range(10)}
    assert len(seeds) == 10


@pytest.mark.slow
def test_two_executions_give_the_same_bytes(tmp_path):
    if not CHAPTER.exists():
        pytest.skip(f"{CHAPTER} does not exist")
    tool = _tool()
    first, second = _copy(tmp_path, "one"), _copy(tmp_path, "two")
    tool.execute(first)
    tool.execute(second)
    a, b = first.read_bytes(), second.read_bytes()
    if a != b:
        la, lb = a.decode().splitlines(), b.decode().splitlines()
        diff = [(i, x[:120], y[:120]) for i, (x, y) in enumerate(zip(la, lb)) if x != y][:5]
        pytest.fail(f"two executions differ ({len(a)} vs {len(b)} bytes); first lines: {diff}")

    nb = json.loads(a)
    assert not [c for c in nb["cells"] if "execution" in c.get("metadata", {})], "timestamps stored"
    state = nb["metadata"]["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]
    assert state, "no widget state stored: views would not show when reopened without a kernel"
    ids = set(state)
    assert all(re.fullmatch(r"[0-9a-f]{12}4[0-9a-f]{3}[89ab][0-9a-f]{15}", i) for i in ids), \
        "model ids are not version-4 UUID hex"
    # every view in an output and every reference inside the state is a stored model
    refs = set(re.findall(r"IPY_MODEL_([0-9a-f]{32})", json.dumps(state)))
    views = {o["data"]["application/vnd.jupyter.widget-view+json"]["model_id"]
             for c in nb["cells"] for o in c.get("outputs", [])
             if "application/vnd.jupyter.widget-view+json" in o.get("data", {})}
    assert views and refs and (views | refs) <= ids, (views | refs) - ids
    # the committed chapter, if executed by this tool, carries the same ids
    committed = json.loads(CHAPTER.read_text())
    committed_ids = set(committed["metadata"].get("widgets", {})
                        .get("application/vnd.jupyter.widget-state+json", {}).get("state", {}))
    if committed_ids & ids:
        assert committed_ids == ids


def test_closed_widgets_are_not_stored_and_prints_are_one_output(tmp_path):
    """A widget the kernel closed (a view's close(), an object drawn again) is left out of the
    saved state, nbclient would keep it; a cell's prints, however the kernel flushed them, are
    one stream output."""
    import nbformat

    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("import ipywidgets as w\nkept, gone = w.IntSlider(value=1), w.IntSlider(value=2)\n"
                                  "gone_id = gone.model_id\ngone.close()\nkept"),
        nbformat.v4.new_code_cell("import sys, time\nprint('one')\nsys.stdout.flush()\ntime.sleep(0.5)\n"
                                  "print('two')"),
        nbformat.v4.new_code_cell("print(gone_id)"),
    ])
    path = tmp_path / "closed.ipynb"
    nbformat.write(nb, path)
    _tool().execute(path)
    nb = json.loads(path.read_text())
    state = nb["metadata"]["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]
    gone = "".join(nb["cells"][2]["outputs"][0]["text"]).strip()
    kept = nb["cells"][0]["outputs"][0]["data"]["application/vnd.jupyter.widget-view+json"]["model_id"]
    assert kept in state and state[kept]["state"]["value"] == 1
    assert re.fullmatch(r"[0-9a-f]{32}", gone) and gone not in state
    assert [o["output_type"] for o in nb["cells"][1]["outputs"]] == ["stream"]
    assert "".join(nb["cells"][1]["outputs"][0]["text"]) == "one\ntwo\n"
