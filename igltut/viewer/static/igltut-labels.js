
// The camera's three.js object (igltut-models.js).
function cameraObject(manager, ref) {
  return waitForModel(manager, ref, (m) => m.obj, "igltut labels");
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
    for (const [span, x, y, z] of spans) placeLabel(span, v.set(x, y, z), camera, w, h);  // igltut-label-place.js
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

// Nothing to set up before the views but the message route (igltut-late-init.js).
function initialize({ model }) {
  keepHearingKernel(model);
}

export default { initialize, render };
