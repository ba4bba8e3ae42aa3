"""Text labels over the live pythreejs view: page text placed by the camera, in the browser.

pythreejs draws no text that a page can read, so :class:`LabelOverlay` (an
`anywidget <https://anywidget.dev>`_) puts each label into the page as a DOM
``span`` whose ``textContent`` is the label (markup in a label is shown as
text, never parsed). The overlay sits in the view's row just before the
Renderer, with zero width, and holds a layer of the renderer's size over the
canvas. Its JavaScript (:data:`ESM`) finds the camera's three.js object
through the widget manager and, on every animation frame in which the
camera's matrices changed, projects each anchor point with it
(``Vector3.project``) and moves the labels: they follow the mouse without the
kernel, and in a notebook reopened from its saved widget state. The saved
page (``static/igltut-view.js``) draws the same labels with the same style
(:meth:`igltut.viewer.scene.TextObject.css`).
"""

import traitlets
import ipywidgets as widgets

from .animation import _Base

ESM = r"""
function modelId(ref) {
  return typeof ref === "string" && ref.startsWith("IPY_MODEL_") ? ref.slice(10) : ref;
}

async function cameraObject(manager, ref) {
  for (let attempt = 0; attempt < 200; attempt++) {
    try {
      const m = await manager.get_model(modelId(ref));
      if (m) {
        if (m.initPromise) await m.initPromise;
        if (m.obj) return m.obj;
      }
    } catch (e) { /* not registered yet: a restored notebook registers models one by one */ }
    await new Promise((r) => setTimeout(r, 50));
  }
  throw new Error("igltut labels: camera model not found");
}

function render({ model, el }) {
  el.classList.add("igltut-labels");
  el.style.cssText = "position:relative;width:0;height:0;overflow:visible;flex:none;z-index:2";
  const layer = document.createElement("div");
  layer.className = "igltut-label-layer";
  el.appendChild(layer);
  let spans = [];   // [span, x, y, z]
  let camera = null;
  let key = "";
  function build() {
    const w = model.get("width"), h = model.get("height");
    layer.style.cssText = `position:absolute;left:0;top:0;width:${w}px;height:${h}px;` +
      "overflow:hidden;pointer-events:none";
    layer.replaceChildren();
    spans = [];
    for (const item of model.get("items")) {
      item.labels.forEach((text, i) => {
        const span = document.createElement("span");
        span.className = "igltut-label";
        span.style.cssText = item.css;
        span.textContent = text;
        layer.appendChild(span);
        const p = item.positions[i];
        spans.push([span, p[0], p[1], p[2]]);
      });
    }
    key = "";
  }
  function place() {
    if (!camera) return;
    camera.updateMatrixWorld();
    const now = camera.matrixWorld.elements.join(",") + camera.projectionMatrix.elements.join(",");
    if (now === key) return;
    key = now;
    const w = model.get("width"), h = model.get("height");
    const v = new camera.position.constructor();  // a THREE.Vector3, without the global THREE
    if (camera.matrixWorldInverse.getInverse) camera.matrixWorldInverse.getInverse(camera.matrixWorld);
    else camera.matrixWorldInverse.copy(camera.matrixWorld).invert();
    for (const [span, x, y, z] of spans) {
      v.set(x, y, z).project(camera);
      const visible = v.z > -1 && v.z < 1;
      span.style.display = visible ? "" : "none";
      span.style.transform = `translate(${((v.x + 1) / 2 * w).toFixed(1)}px, ` +
        `${((1 - v.y) / 2 * h).toFixed(1)}px) translate(-50%, -50%)`;
    }
    el.dataset.placed = String(spans.length);
  }
  let frame = 0;
  function tick() { place(); frame = requestAnimationFrame(tick); }
  build();
  model.on("change:items", build);
  model.on("change:width", build);
  model.on("change:height", build);
  cameraObject(model.widget_manager, model.get("camera"))
    .then((c) => { camera = c; tick(); })
    .catch((e) => console.error("igltut labels:", e));
  return () => cancelAnimationFrame(frame);
}

export default { render };
"""


class LabelOverlay(_Base):
    """Labels drawn as page text over a renderer (see the module docstring).

    ``camera``: the pythreejs camera whose view the labels follow; ``width``
    and ``height``: the renderer's size in CSS pixels; ``items``: one dict per
    text object, ``{"positions": [[x, y, z], ...], "labels": [...], "css": str}``.
    """

    _esm = traitlets.Unicode(ESM).tag(sync=True)
    camera = traitlets.Instance(widgets.Widget).tag(sync=True, **widgets.widget_serialization)
    width = traitlets.Int(600).tag(sync=True)
    height = traitlets.Int(600).tag(sync=True)
    items = traitlets.List(traitlets.Dict()).tag(sync=True)


def overlay_items(objects):
    """The ``items`` of a LabelOverlay for the text objects among ``objects`` (id -> object), in id order."""
    return [{"positions": obj.vertices.astype(float).tolist(), "labels": list(obj.labels), "css": obj.css()}
            for _, obj in sorted(objects.items()) if obj.kind == "text"]
