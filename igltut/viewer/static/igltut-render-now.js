// igltut's RenderNow widget (igltut/viewer/render_now.py): draw a change from the kernel
// in the task that brings it, not one animation frame later; and aim the camera of a view
// reopened from saved state at its target (aimCameras).
//
// pythreejs's renderer view answers every change of its scene ("rerender": a buffer, a
// material, the camera) with tick(), which asks for an animation frame and renders in
// it (tock). When nothing has been drawn for IDLE_MS, that frame is pure waiting: 20-40
// ms in headless Chromium before a small mesh's colour step starts to draw. While the
// view is busy (a drag, a playing slider, a burst of changes after a display), the
// original tick is kept, so renders still coalesce to one per frame.
//
// The patch goes on the prototype that defines tick (pythreejs's RenderableView, shared
// by every renderer view of the page), once; the renderer view of this widget's
// Renderer is re-subscribed, because pythreejs bound the original tick to "rerender"
// when it set the view up. If the classes do not look as expected, nothing is changed,
// and the page's console says so once. The private names touched: static/README.md.

const IDLE_MS = 50;

let warned = false;
function warnOnce(why) {
  if (warned) return;
  warned = true;
  console.warn(`igltut render-now: ${why}; changes are drawn on the next animation frame, as pythreejs does`);
}

function owner(obj, name) {
  for (let p = Object.getPrototypeOf(obj); p; p = Object.getPrototypeOf(p)) {
    if (Object.prototype.hasOwnProperty.call(p, name)) return p;
  }
  return null;
}

// Patch the prototype that defines tick and tock; true when it is (now or already) patched.
function patchPrototype(view) {
  const proto = owner(view, "tick");
  if (!proto || owner(view, "tock") !== proto) return false;
  if (proto.__igltutRenderNow) return true;
  const tick = proto.tick, tock = proto.tock;
  if (typeof tick !== "function" || typeof tock !== "function") return false;
  proto.tock = function () {
    const out = tock.apply(this, arguments);
    this.__igltutLastDraw = performance.now();
    return out;
  };
  proto.tick = function () {
    if (this._ticking || this.__igltutSoon) return undefined;  // a draw is already coming
    if (window.igltutRenderNow === false ||  // the switch (window.igltutRenderNow = false): off
        performance.now() - (this.__igltutLastDraw || 0) < IDLE_MS) return tick.call(this);
    this.__igltutSoon = true;
    setTimeout(() => {
      this.__igltutSoon = false;
      if (this._ticking) return;  // a frame was asked for meanwhile
      // Not on the page (yet): a view reopened from a notebook's saved state asks for its
      // first draw before the front end attaches its output. pythreejs's animation frame
      // draws it; dropping the draw here left such views blank until the mouse moved them.
      if (!this.el || !this.el.isConnected) return tick.call(this);
      this.tock();
      return undefined;
    }, 0);
    return undefined;
  };
  proto.__igltutRenderNow = true;
  return true;
}

function adopt(view) {
  if (view.__igltutAdopted || !patchPrototype(view)) return false;
  if (typeof view.stopListening === "function" && typeof view.listenTo === "function") {
    view.stopListening(view.model, "rerender");
    view.listenTo(view.model, "rerender", () => view.tick());
  }
  view.__igltutAdopted = true;
  return true;
}

// pythreejs builds its OrbitControls with target (0, 0, 0), and three.js aims the camera
// there at once; the model's target is applied afterwards, without re-aiming. A live view
// is re-aimed by a message from the kernel (SceneView), which a notebook's saved state does
// not keep: reopened, every view looked at the origin, off centre or (chapter1b's fandisk,
// 45 degrees away) blank. Re-aim each controls once, and draw.
// A linked grid's cells share one controls: the first cell's render-now aims it, and every
// cell still draws once here. (Drawing only the cell that aimed left chapter 6's second
// cell with its picture from before the aim, 0.38 of the view off centre.) Controls whose
// three.js object is not there yet are tried again every AIM_RETRY_MS, AIM_TRIES times.
const AIM_RETRY_MS = 50;
const AIM_TRIES = 100;

function aimCameras(view, tries = 0) {
  const controls = typeof view.model.get === "function" ? view.model.get("controls") : null;
  if (!Array.isArray(controls)) return;
  let waiting = false;
  for (const c of controls) {
    if (!c || c.__igltutAimed) continue;
    if (!c.obj || typeof c.obj.update !== "function") {
      waiting = true;
      continue;
    }
    c.__igltutAimed = true;
    c.obj.update();
  }
  view.tick();
  if (waiting && tries + 1 < AIM_TRIES) setTimeout(() => aimCameras(view, tries + 1), AIM_RETRY_MS);
}

// The renderer's views once it has one (igltut-models.js); [] after the wait.
function rendererViews(manager, ref) {
  return waitForModel(manager, ref, async (m) => {
    const views = m.views ? await Promise.all(Object.values(m.views)) : [];
    const ready = views.filter((v) => v && v.model === m && typeof v.tick === "function");
    return ready.length ? ready : null;
  }, "igltut render-now").catch(() => []);
}

function render({ model, el }) {
  el.classList.add("igltut-render-now");
  el.style.cssText = "width:0;height:0;flex:none;overflow:hidden";
  const manager = model.widget_manager;
  if (!manager || typeof manager.get_model !== "function") {
    warnOnce("the widget manager has no get_model()");
    return undefined;
  }
  rendererViews(manager, model.get("renderer")).then((views) => {
    let adopted = 0;
    for (const v of views) {
      if (adopt(v) || v.__igltutAdopted) adopted += 1;
      aimCameras(v);
    }
    el.dataset.adopted = String(adopted);
    if (!views.length) warnOnce("the renderer has no view after the wait");
    else if (!adopted) warnOnce("pythreejs's renderer view has no tick() and tock() on one prototype");
  });
  return undefined;
}

export default { render };
