// Shared by igltut's anywidget modules (prepended to each by igltut/viewer/_esm.py):
// finding another widget's model in the page's widget manager.

function modelId(ref) {
  return typeof ref === "string" && ref.startsWith("IPY_MODEL_") ? ref.slice(10) : ref;
}

// What ``ready(model)`` gives for the manager's model ``ref`` (after its initPromise, for
// pythreejs models) once that is truthy. While a notebook's saved state is being restored a
// model may be registered a little later than the one asking, so the look-up is retried
// every 50 ms, ``tries`` times; then the Promise rejects, naming ``what`` and the model.
async function waitForModel(manager, ref, ready, what, tries = 200) {
  const id = modelId(ref);
  let lastError = null;
  for (let attempt = 0; attempt < tries; attempt++) {
    try {
      const m = await manager.get_model(id);
      if (m) {
        if (m.initPromise) await m.initPromise;
        const value = await ready(m);
        if (value) return value;
      }
    } catch (e) {
      lastError = e;   // not registered yet
    }
    await new Promise((r) => setTimeout(r, 50));
  }
  throw new Error(`${what}: model ${id} not found (${lastError})`);
}
