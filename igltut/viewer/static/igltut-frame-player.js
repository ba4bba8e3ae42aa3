
const TYPED = {
  float32: Float32Array, float64: Float64Array, uint8: Uint8Array, int8: Int8Array,
  uint16: Uint16Array, int16: Int16Array, uint32: Uint32Array, int32: Int32Array,
};

// The referenced pythreejs model, with its three.js object built (igltut-models.js).
function threeModel(manager, ref) {
  return waitForModel(manager, ref, (m) => m.obj && m, "igltut frame player");
}

// One binary buffer (DataView, ArrayBuffer or typed array) -> frames as typed
// arrays. The bytes are copied once into a fresh, aligned ArrayBuffer: a
// buffer cut from a websocket message may start at any byte offset.
function splitFrames(buf, dtype, count) {
  const Typed = TYPED[dtype];
  if (!Typed) throw new Error(`igltut frame player: unsupported dtype ${dtype}`);
  const src = buf instanceof ArrayBuffer ? new Uint8Array(buf)
    : new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
  const bytes = new Uint8Array(src.byteLength);
  bytes.set(src);
  const per = bytes.byteLength / count;
  if (!Number.isInteger(per) || per % Typed.BYTES_PER_ELEMENT) {
    throw new Error(`igltut frame player: ${bytes.byteLength} bytes do not split into ${count} ${dtype} frames`);
  }
  const frames = [];
  for (let k = 0; k < count; k++) {
    frames.push(new Typed(bytes.buffer, k * per, per / Typed.BYTES_PER_ELEMENT));
  }
  return frames;
}

// Frame f (typed array) into the attribute's array a: as it is, or, for quantised frames
// (q = {offset, scale}, one entry per component), value = offset + scale * step (igltut-steps.js).
function decodeInto(a, f, q) {
  if (!q || !q.offset) {
    a.set(f);
    return;
  }
  decodeSteps(f, q.offset, q.scale, a);
}

async function setup(model) {
  const manager = model.widget_manager;
  const count = model.get("count");
  const dtypes = model.get("dtypes");
  const data = model.get("data");
  const targets = await Promise.all(model.get("targets").map((r) => threeModel(manager, r)));
  const grefs = [model.get("geometry")].concat(model.get("geometries") || []).filter((r) => r);
  const meshes = await Promise.all(grefs.map((r) => threeModel(manager, r)));
  const others = new Set(await Promise.all((model.get("others") || []).map((r) => threeModel(manager, r))));
  const geometries = meshes.concat(Array.from(others));
  const frames = targets.map((t, i) => splitFrames(data[i], dtypes[i], count));
  // quantised frames (uint16 steps of a float range): value = offset + scale * step, per component
  const decode = model.get("decode") || [];
  // for each target, the geometry whose position attribute it is (normals follow it), or null
  const owners = targets.map((t) => geometries.find((g) =>
    g.obj.attributes && g.obj.attributes.position === t.obj) || null);
  for (let i = 0; i < targets.length; i++) {
    if (targets[i].obj.array.length !== frames[i][0].length) {
      throw new Error(`igltut frame player: attribute ${targets[i].model_id} holds ` +
        `${targets[i].obj.array.length} values, a frame ${frames[i][0].length}`);
    }
  }
  let shown = -1;
  function show() {
    let k = Math.round(Number(model.get("frame")));
    if (!Number.isFinite(k)) return;
    k = Math.min(Math.max(k, 0), count - 1);
    if (k === shown) return;
    const moved = new Set();
    targets.forEach((t, i) => {
      const attr = t.obj;
      if (attr.array.length !== frames[i][k].length) {
        // Python gave the attribute an array of another size since: leave it alone.
        console.warn(`igltut frame player: attribute ${t.model_id} now holds ` +
          `${attr.array.length} values, a frame ${frames[i][k].length}; not switched`);
        return;
      }
      decodeInto(attr.array, frames[i][k], decode[i]);
      attr.needsUpdate = true;
      if (owners[i]) moved.add(owners[i]);
    });
    moved.forEach((geometry) => {
      const g = geometry.obj;
      if (!others.has(geometry)) g.computeVertexNormals();  // meshes; lines and points only get a new bound
      g.computeBoundingSphere();
      g.boundingBox = null;
    });
    shown = k;
    // pythreejs's own change propagation: geometry -> mesh -> scene -> renderer -> re-render.
    targets.forEach((t) => t.trigger("childchange", t));
    geometries.forEach((g) => g.trigger("childchange", g));
    model.set("shown", k);
  }
  return show;
}

// anywidget gives initialize() a fixed time (2 s in 0.11) before it gives the model
// up; building many pythreejs views can take longer. So initialize returns at once
// and the frame switching starts when the pythreejs models are ready.
function initialize({ model }) {
  keepHearingKernel(model);
  let show = null;
  model.on("change:frame", () => { if (show) show(); });
  setup(model).then((fn) => { show = fn; show(); })
    .catch((e) => console.error("igltut frame player:", e));
}

// The view shows nothing; it carries the frame on screen as data-shown (for tests).
function render({ model, el }) {
  el.classList.add("igltut-frame-player");
  el.style.display = "none";
  const mark = () => { el.dataset.shown = String(model.get("shown")); };
  model.on("change:shown", mark);
  mark();
}

export default { initialize, render };
