"""A change from the kernel is drawn at once, not on the next animation frame (RenderNow).

pythreejs draws a scene change in an animation frame; igltut's RenderNow
(igltut/viewer/render_now.py) has an idle view draw it in a task of its own
right away. An init script marks the WebGL draws that run inside an
animation-frame callback. Checked in JupyterLab: the RenderNow widget adopted
its renderer view; a colour step sent while the view was idle is drawn outside
any animation frame (without RenderNow it is drawn inside one, as it is with
the page's switch ``window.igltutRenderNow = false``: checked too);
a drag still draws in animation frames while the button is held (the
orbit controls are left on pythreejs's own path); and the step changes the picture.
"""


from browser_harness import make_notebook, wait_js

import igltut.viewer  # noqa: F401  (an import error fails, never skips)

# every WebGL draw call logged as [time, inside an animation-frame callback, count]
MARK_DRAWS = """
(() => {
  window.__draws = [];
  window.__inFrame = false;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((t) => {
    const outer = window.__inFrame;
    window.__inFrame = true;
    try { return cb(t); } finally { window.__inFrame = outer; }
  });
  for (const C of [window.WebGLRenderingContext, window.WebGL2RenderingContext]) {
    if (!C) continue;
    for (const name of ["drawElements", "drawArrays"]) {
      const f = C.prototype[name];
      C.prototype[name] = function (mode, count) {
        window.__draws.push([performance.now(), window.__inFrame, count]);
        return f.apply(this, arguments);
      };
    }
  }
})();
"""

CELLS = [
    ("markdown", "# A kernel's change is drawn without waiting for a frame"),
    '''\
import numpy as np
import igltut
from igltut import plot

V, F = igltut.read_mesh(igltut.data_path("bunny_small.off"))
p = plot(V, F, c=V[:, 0])
''',
]

DRAWS = "() => window.__draws.length"
NEW_DRAWS = "(k) => window.__draws.slice(k)"


def _quiet(run, ms=600, timeout=20_000):
    """Wait until no draw happened for ``ms``; the draw count then."""
    run.page.wait_for_function(
        "(ms) => { const d = window.__draws; return d.length > 0 && "
        "performance.now() - d[d.length - 1][0] > ms; }", arg=ms, timeout=timeout)
    return run.page.evaluate(DRAWS)


def test_a_kernel_change_is_drawn_outside_an_animation_frame(notebook_runner, tmp_path):
    path = make_notebook(tmp_path / "render-now.ipynb", CELLS)
    run = notebook_runner.run(path, frontend="lab", label="render-now", init_script=MARK_DRAWS)
    try:
        run.assert_clean()
        out = run.cell(1)
        run.page.wait_for_function(
            "el => { const n = el.querySelector('.igltut-render-now'); "
            "return n && n.dataset.adopted === '1'; }", arg=out.element_handle(), timeout=20_000)
        (view,) = run.views_in_cell(1)
        before = view.screenshot("render-now-before")

        k = _quiet(run)
        run.kernel_execute("p.update_object(colors=-V[:, 0])")
        run.page.wait_for_function("(k) => window.__draws.length > k", arg=k, timeout=20_000)
        first = run.page.evaluate(NEW_DRAWS, k)[0]
        assert first[1] is False, f"the step was drawn inside an animation frame: {first}"
        _quiet(run)
        after = view.screenshot("render-now-after")
        assert before.tobytes() != after.tobytes()  # the colours are reversed

        # with the page's switch off, the same step waits for an animation frame (pythreejs's own way)
        run.page.evaluate("() => { window.igltutRenderNow = false; }")
        k = _quiet(run)
        run.kernel_execute("p.update_object(colors=V[:, 0])")
        run.page.wait_for_function("(k) => window.__draws.length > k", arg=k, timeout=20_000)
        first = run.page.evaluate(NEW_DRAWS, k)[0]
        assert first[1] is True, f"with window.igltutRenderNow = false the step was drawn outside a frame: {first}"
        run.page.evaluate("() => { window.igltutRenderNow = true; }")

        # a drag stays on pythreejs's own path: its draws come in animation frames
        k = _quiet(run)
        box = view.box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        run.page.mouse.move(x, y)
        run.page.mouse.down()
        for i in range(12):
            run.page.mouse.move(x + 6 * i, y + 2 * (i % 2))
            # a fixed pace on purpose: the moves spread over several animation frames, as a hand's do
            run.page.wait_for_timeout(30)
        wait_js(run.page, "(k) => window.__draws.length > k", k, timeout=20, what="a draw for the drag")
        _quiet(run, ms=150)  # the drag's last frame drawn (the button still held)
        # (on the release, pythreejs pushes the camera to its model: a model change, drawn at once)
        drag = run.page.evaluate(NEW_DRAWS, k)
        run.page.mouse.up()
        outside = [(round(d[0] - drag[0][0]), i) for i, d in enumerate(drag) if not d[1]]
        assert drag and not outside, f"{len(drag)} drag draws, outside animation frames (ms, index): {outside}"
        print(f"[browser] render now: step drawn outside a frame; {len(drag)} drag draws, all in frames")
    finally:
        notebook_runner.close(run)
