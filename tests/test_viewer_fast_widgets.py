"""igltut/viewer/_fast_widgets.py: the switch back to plain pythreejs classes gives the same widget states."""

import json
import os
import subprocess
import sys

import pytest

# builds one view of every object kind and prints, per widget class, the states of its widgets
# (model ids replaced by the class of the referenced widget, so the two runs compare)
SCRIPT = r'''
import json, re
import numpy as np
import igltut
from igltut.viewer import _fast_widgets, widget
from ipywidgets.widgets.widget import _instances
V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
F = np.array([[0, 1, 2], [0, 2, 3]])
p = igltut.plot(V, F, c=V[:, 0], wireframe=True, opacity=0.5, side="double")
p.add_points(V, c="red")
p.add_lines(V[:2], V[2:])
p.add_text(V[:1], ["a"])
p.widget
def clean(state):
    text = json.dumps(state, sort_keys=True, default=lambda o: bytes(o).hex() if isinstance(o, memoryview) else str(o))
    return re.sub(r"IPY_MODEL_([0-9a-f]+)", lambda m: "IPY_MODEL_" + type(_instances[m.group(1)]).__name__, text)
out = sorted((type(w).__name__, type(w).__module__.split(".")[0], clean(w.get_state()))
             for w in list(_instances.values()))
print(json.dumps({"enabled": _fast_widgets.ENABLED, "fast": widget._3.Mesh is not __import__("pythreejs").Mesh, "states": out}))
'''


def _run(plain):
    env = dict(os.environ)
    env.pop("IGLTUT_PLAIN_WIDGETS", None)
    if plain:
        env["IGLTUT_PLAIN_WIDGETS"] = "1"
    r = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.mark.slow
def test_plain_classes_give_the_same_states():
    fast, plain = _run(False), _run(True)
    assert fast["enabled"] is True and fast["fast"] is True
    assert plain["enabled"] is False and plain["fast"] is False
    strip = lambda states: [(name, state) for name, _module, state in states]  # noqa: E731
    # the same widgets (class names and states); only the defining module differs
    assert strip(fast["states"]) == strip(plain["states"])
    assert {m for _, m, _ in plain["states"]} <= {"pythreejs", "ipywidgets", "igltut"}
    assert len(fast["states"]) > 15
