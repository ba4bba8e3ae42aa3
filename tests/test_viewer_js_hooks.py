"""The JavaScript hooks warn once when they fall back (static/README.md), run in Node.js.

igltut-render-now.js and igltut-late-init.js reach into pythreejs's, ipywidgets'
and anywidget's private front-end names; when those are not there they change
nothing, and say so once in the console. Each module is loaded as igltut ships
it (``render_now.ESM``, ``labels.ESM``) with a widget manager that lacks what the
hook needs, twice: one warning, naming the hook.
"""

import json
import shutil
import subprocess

import pytest

from igltut.viewer import labels, render_now

NODE = shutil.which("node")
pytestmark = pytest.mark.skipif(NODE is None, reason="no Node.js to run the modules in")


def _run(tmp_path, module_text, script):
    (tmp_path / "module.mjs").write_text(module_text, encoding="utf-8")
    (tmp_path / "main.mjs").write_text(
        "globalThis.window = {}; const warnings = [];\n"
        "console.warn = (...a) => warnings.push(a.join(' '));\n"
        "const mod = (await import('./module.mjs')).default;\n" + script +
        "\nawait new Promise((r) => setTimeout(r, 300));\nconsole.log(JSON.stringify(warnings));\n",
        encoding="utf-8")
    out = subprocess.run([NODE, str(tmp_path / "main.mjs")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def _el():
    return "{ classList: { add() {} }, style: {}, dataset: {} }"


def test_render_now_warns_once_when_the_renderer_view_has_no_tick_and_tock(tmp_path):
    # a renderer view whose class defines tick() but no tock(): not pythreejs 2.4's shape
    script = f"""
    class View {{ tick() {{}} }}
    const renderer = {{}};
    const view = new View(); view.model = renderer;
    renderer.views = {{ a: Promise.resolve(view) }};
    const manager = {{ get_model: async () => renderer }};
    const model = {{ widget_manager: manager, get: () => "IPY_MODEL_r" }};
    mod.render({{ model, el: {_el()} }});
    mod.render({{ model, el: {_el()} }});
    """
    warnings = _run(tmp_path, render_now.ESM, script)
    assert len(warnings) == 1 and warnings[0].startswith("igltut render-now:"), warnings
    assert "tick() and tock()" in warnings[0]


def test_late_init_warns_once_when_the_manager_has_no_models(tmp_path):
    script = """
    const model = { widget_manager: {}, get: () => "x", on() {}, off() {} };
    mod.initialize({ model });
    mod.initialize({ model });
    """
    warnings = _run(tmp_path, labels.ESM, script)
    assert len(warnings) == 1 and warnings[0].startswith("igltut late-init:"), warnings
    assert "_models" in warnings[0]


def test_hooks_stay_silent_when_the_shapes_are_there(tmp_path):
    # pythreejs's shape: tick and tock on one prototype; the view is adopted, nothing is said
    script = f"""
    class View {{ tick() {{}} tock() {{}} stopListening() {{}} listenTo() {{}} }}
    const renderer = {{}};
    const view = new View(); view.model = renderer;
    renderer.views = {{ a: Promise.resolve(view) }};
    const manager = {{ get_model: async () => renderer }};
    const el = {_el()};
    mod.render({{ model: {{ widget_manager: manager, get: () => "IPY_MODEL_r" }}, el }});
    await new Promise((r) => setTimeout(r, 200));
    if (el.dataset.adopted !== "1") throw new Error("not adopted: " + el.dataset.adopted);
    """
    assert _run(tmp_path, render_now.ESM, script) == []


def test_render_now_leaves_a_view_not_yet_on_the_page_to_pythreejs_frame(tmp_path):
    # A view reopened from saved state asks for its first draw before its element is on the
    # page. The deferred draw must then fall back to pythreejs's tick (an animation frame),
    # not be dropped (that left chapter1b's views blank); once on the page, it draws at once.
    script = f"""
    const calls = [];
    class View {{ tick() {{ calls.push("frame"); }} tock() {{ calls.push("draw"); }}
                  stopListening() {{}} listenTo() {{}} }}
    const renderer = {{}};
    const view = new View(); view.model = renderer; view.el = {{ isConnected: false }};
    renderer.views = {{ a: Promise.resolve(view) }};
    const manager = {{ get_model: async () => renderer }};
    const el = {_el()};
    mod.render({{ model: {{ widget_manager: manager, get: () => "IPY_MODEL_r" }}, el }});
    await new Promise((r) => setTimeout(r, 100));
    view.tick();
    await new Promise((r) => setTimeout(r, 20));
    if (calls.join() !== "frame") throw new Error("detached view: " + calls.join());
    view.el.isConnected = true;
    await new Promise((r) => setTimeout(r, 80));
    view.tick();
    await new Promise((r) => setTimeout(r, 20));
    if (calls.join() !== "frame,draw") throw new Error("attached view: " + calls.join());
    """
    assert _run(tmp_path, render_now.ESM, script) == []


def _aim_script(body):
    # two renderer views (two cells of a linked grid) sharing one controls model
    return f"""
    const log = [];
    class View {{ tick() {{ log.push("draw " + this.name); }} tock() {{}}
                  stopListening() {{}} listenTo() {{}} }}
    const controls = {{ obj: null }};
    const three = {{ update() {{ log.push("aim"); }} }};
    const renderers = ["a", "b"].map((name) => {{
      const r = {{ get: (k) => (k === "controls" ? [controls] : null) }};
      const v = new View(); v.model = r; v.name = name; r.views = {{ x: Promise.resolve(v) }};
      return r;
    }});
    const manager = {{ get_model: async (ref) => renderers[ref.endsWith("a") ? 0 : 1] }};
    const open = (ref) => mod.render({{ model: {{ widget_manager: manager, get: () => ref }}, el: {_el()} }});
    {body}
    """


def test_render_now_aims_controls_once_their_object_is_there_and_every_cell_draws(tmp_path):
    # the old module skipped controls without a three.js object, and never came back
    script = _aim_script("""
    open("IPY_MODEL_a"); open("IPY_MODEL_b");
    await new Promise((r) => setTimeout(r, 120));
    controls.obj = three; log.length = 0;
    await new Promise((r) => setTimeout(r, 150));
    if (log.filter((e) => e === "aim").length !== 1) throw new Error("aims: " + log);
    const after = log.slice(log.indexOf("aim"));
    if (!after.includes("draw a") || !after.includes("draw b")) throw new Error("draws: " + log);
    """)
    assert _run(tmp_path, render_now.ESM, script) == []


def test_render_now_draws_a_cell_whose_shared_controls_another_cell_aimed(tmp_path):
    # the second cell's render-now finds the controls aimed already: it still draws its view
    # (chapter 6's linked grid kept its second cell's picture from before the aim)
    script = _aim_script("""
    controls.obj = three;
    open("IPY_MODEL_a");
    await new Promise((r) => setTimeout(r, 60));
    log.length = 0;
    open("IPY_MODEL_b");
    await new Promise((r) => setTimeout(r, 60));
    if (log.join() !== "draw b") throw new Error("second cell: " + log);
    """)
    assert _run(tmp_path, render_now.ESM, script) == []
