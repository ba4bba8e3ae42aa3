// Shared by igltut's anywidget modules (prepended to each by igltut/viewer/_esm.py).
//
// anywidget (0.9 to 0.11) gives a model two seconds, from its creation in the page,
// to load its module and run initialize(). A page busy for longer (a notebook's first
// pythreejs views under a software renderer on a loaded machine) misses the window:
// anywidget logs "[anywidget] Failed to initialize model." and draws the widget anyway
// once the module has loaded, but its handler of kernel messages waits on that failed
// promise for every later message, so the widget would never hear the kernel again
// (a label text changed from Python, a frame set from Python). Once this module runs,
// the wait has no purpose left, so the model's messages are handed straight to the
// ipywidgets handler that anywidget's own wraps. If the page's widget classes do not
// look as expected, nothing is changed, and the page's console says so once. The
// private names touched: static/README.md.

let lateInitWarned = false;
function lateInitWarnOnce(why) {
  if (lateInitWarned) return;
  lateInitWarned = true;
  console.warn(`igltut late-init: ${why}; anywidget's own message handler is kept`);
}

// The model object behind anywidget's proxy: the manager's model whose events reach
// the proxy's listeners.
function realModel(model, timeoutMs = 30000) {
  return new Promise((resolve) => {
    const manager = model.widget_manager;
    if (!manager || !manager._models) {
      lateInitWarnOnce("the widget manager has no _models");
      resolve(null);
      return;
    }
    const id = model.get("_anywidget_id");
    let done = false;
    const finish = (m) => {
      if (done) return;
      done = true;
      model.off("igltut:probe", finish);
      resolve(m);
    };
    model.on("igltut:probe", finish);
    for (const pending of Object.values(manager._models)) {
      Promise.resolve(pending).then((m) => {
        if (!done && m && typeof m.get === "function" && m.get("_anywidget_id") === id) {
          m.trigger("igltut:probe", m);
        }
      }, () => {});
    }
    setTimeout(() => finish(null), timeoutMs);
  });
}

// Route the kernel's messages for ``model`` to the ipywidgets handler directly.
// Resolves to true when the handler was replaced.
function keepHearingKernel(model) {
  return realModel(model).then((m) => {
    if (!m) {
      lateInitWarnOnce("the model behind anywidget's proxy was not found in 30 s");
      return false;
    }
    if (!m.comm || typeof m.comm.on_msg !== "function") {
      lateInitWarnOnce("the model has no comm.on_msg()");
      return false;
    }
    const own = Object.getPrototypeOf(m);        // anywidget's model class
    const base = Object.getPrototypeOf(own);     // the ipywidgets class it extends
    if (!Object.prototype.hasOwnProperty.call(own, "_handle_comm_msg") ||
        typeof base._handle_comm_msg !== "function") {
      lateInitWarnOnce("anywidget's model class does not define _handle_comm_msg over ipywidgets'");
      return false;
    }
    m.comm.on_msg((msg) => base._handle_comm_msg.call(m, msg));
    return true;
  }).catch((e) => {
    lateInitWarnOnce(`the handler could not be replaced (${e})`);
    return false;
  });
}
