"""igltut's anywidgets keep working when anywidget's initialisation window is missed.

anywidget gives each model two seconds from its creation in the page to load its
module; a busy page misses that now and then (see browser_harness.ANYWIDGET_LATE).
Here every model misses it on purpose: an init script shortens anywidget's
two-second timer to 1 ms. Checked in JupyterLab: anywidget reports the miss
for both igltut widgets (the label overlay and the frame player), the labels
are still drawn and placed, and messages from the kernel still reach both
widgets afterwards (new label texts appear; a frame set from Python is shown).
Without igltut-late-init.js these two kernel messages are lost.
"""


from browser_harness import make_notebook

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

# anywidget creates the timer with AbortSignal.timeout(2000); only that call is shortened.
MISS_THE_WINDOW = """
(() => {
  const timeout = AbortSignal.timeout.bind(AbortSignal);
  AbortSignal.timeout = (ms) => timeout(ms === 2000 ? 1 : ms);
})();
"""

CELLS = [
    ("markdown", "# Every anywidget model misses its initialisation window"),
    '''\
import numpy as np
import ipywidgets
import igltut
from igltut import plot
from igltut.viewer.animation import FramePlayer
from igltut.viewer.labels import LabelOverlay

def the(kind):
    (w,) = [w for w in list(ipywidgets.Widget.widgets.values()) if isinstance(w, kind)]
    return w

V, F = igltut.read_mesh(igltut.data_path("2triangles.off"))
p = plot(V, F, c=np.arange(len(F), dtype=float))
p.add_text(V, [f"a{i}" for i in range(len(V))])
p.add_animation(vertices=[V + [0.0, 0.0, 0.2 * k] for k in range(5)])
''',
]

LABELS = "el => Array.from(el.querySelectorAll('.igltut-label')).map(s => s.textContent).join(' ')"


def test_widgets_hear_the_kernel_after_a_missed_init(notebook_runner, tmp_path):
    path = make_notebook(tmp_path / "late.ipynb", CELLS)
    run = notebook_runner.run(path, frontend="lab", label="late-init", init_script=MISS_THE_WINDOW)
    try:
        late = run._errors_of("anywidget-late")
        assert len(late) >= 2, f"the init script did not make anywidget miss its window: {late}"
        assert not run.errors and not run.other_console_errors, (run.errors, run.other_console_errors)
        out = run.cell(1)
        run.page.wait_for_function(
            "el => el.querySelectorAll('.igltut-label').length === 4 && "
            "el.querySelector('.igltut-labels').dataset.placed === '4'",
            arg=out.element_handle(), timeout=20_000)
        assert out.evaluate(LABELS) == "a0 a1 a2 a3"
        shown = "el => Array.from(el.querySelectorAll('.igltut-frame-player')).map(p => p.dataset.shown)"
        assert set(out.evaluate(shown)) == {"0"}, out.evaluate(shown)

        run.kernel_execute('labels = the(LabelOverlay)\n'
                           'labels.items = [dict(labels.items[0], labels=["b0", "b1", "b2", "b3"])]')
        run.page.wait_for_function(f"el => ({LABELS})(el) === 'b0 b1 b2 b3'",
                                   arg=out.element_handle(), timeout=10_000)
        run.kernel_execute("the(FramePlayer).frame = 3")
        run.page.wait_for_function(f"el => ({shown})(el).every(k => k === '3')",
                                   arg=out.element_handle(), timeout=10_000)
        print(f"[browser] late init: anywidget reported {len(late)} missed windows; "
              "labels and frames still follow the kernel")
    finally:
        notebook_runner.close(run)
