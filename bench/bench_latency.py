"""Latency in the browser: igltut against K3D in JupyterLab, headless Chromium.

Run: ``python bench/bench_latency.py [--sizes 14k,220k,890k] [--runs 5] [--drag 3]``
(needs the ``bench`` extra: ``pip install -e .[bench]`` for K3D; prints a table;
never a timed test).

What it does. One JupyterLab server (``tests/browser/browser_harness.py``'s
``JupyterServer``) and one headless Chromium (Debian's, ``igltut._browser``
flags: WebGL through SwiftShader). Each library gets its own notebook in its
own browser context; the kernel builds the bunny at each size by midpoint
subdivision of ``data/bunny_small.off`` (``igltut.operators.upsample``:
3.5k -> 14k -> 56k -> 223k -> 892k vertices). Runs are interleaved: run r,
size s, then each library in turn (the order rotates every run, and each
entry starts once the browser is quiet: 10 animation frames in a row less
than 40 ms apart, ``JS_SETTLE``, so an entry does not pay for the frames the
one before it left queued, such as a drag's at 890k): first frame,
one colour step, one vertex step, a sustained drag. Medians over the runs.

meshplot is not measured: it is not on PyPI, and this machine reaches only
package registries, so it cannot be installed here (the script says so).

How it times (one clock: the page's ``performance.now()``). An init script
wraps, before the page's own code runs,

* ``WebSocket``: a listener added at construction (so before JupyterLab's
  handler) stamps each kernel message larger than the step's payload as it
  reaches the page (before any deserialisation);
* the WebGL(2) ``bufferData`` / ``bufferSubData`` calls (bytes uploaded) and
  ``drawElements`` / ``drawArrays``: a draw of at least the mesh's index count
  is "a mesh draw". After the first mesh draw following the step's upload, a
  microtask (it runs once the renderer's synchronous frame is issued) reads
  one pixel back with ``gl.readPixels``, which returns only when the GPU
  (SwiftShader) has finished the frame: that is "pixels" (a read-back after
  the draw, not a screenshot; a screenshot takes 250-440 ms here);
* a ``requestAnimationFrame`` loop keeps a tiny element changing every frame,
  so Chrome keeps producing frames (nothing is dropped as idle), and counts
  the frames that contained a mesh draw (the drag's frames per second).

A step is sent from the page itself (``kernel.requestExecute`` on the
notebook's own kernel connection, so the clock starts in the page, as a key
press would), for igltut ``p.update_object(colors=...)`` /
``p.update_object(vertices=...)``, for K3D ``mesh.attribute = ...`` /
``mesh.vertices = ...``. Each step is split into

* kernel+transport: request sent -> the payload message reaches the page;
* start of drawing: message -> first mesh draw after the upload (the
  front end's deserialisation, model update, buffer upload, normals);
* render: first mesh draw -> its pixels read back.

First frame: ``notebook:run-cell`` on the display cell -> pixels of the first
mesh draw (kernel+transport ends at the last payload-sized message before
that draw). Drag: the left button held in the middle of the view, the mouse
moved in small steps for ``--drag`` seconds; frames with a mesh draw per second.
Slider (``--slider K``): K vertex steps requested at once, as a slider dragged
faster than its frames are drawn queues them; from the first request to the
pixels of the first mesh draw after the last step's payload (one read-back,
none per step), divided by K: ms per step. ``--igltut-root`` times another
igltut (a ``git archive`` export, see bench_update.py); ``--labextensions``
adds a front-end extension (K3D's, from its wheel unpacked outside the venv)
to the server's data directory.

Variants (``--variants``, ``--k3d-variants``), to see where the render time
goes. igltut's scene is patched in the kernel after the display (igltut's
viewer code is not changed; the variant's first frame is the standard one):
``basic`` (MeshBasicMaterial with the same LUT map: no lighting), ``lambert``
(MeshLambertMaterial: per-vertex lighting), ``offset`` (the surface with
polygon offset, as igltut draws it when something is drawn over it, and
always did before 2026-12-15), ``front`` (back faces culled, as K3D's mesh
default ``side='front'``; igltut's default ``side='auto'`` does this on the
closed bunny since 2026-12-15), ``double`` (both sides, ``side='double'``:
igltut's default before, as meshplot's),
``rgb`` (per-vertex RGB colours through ``colors=`` an (n, 3) array: no LUT
texture lookup; its colour step sends 3 bytes a vertex). K3D: ``double``
(``k3d.mesh(side='double')``: both sides, as igltut). ``--longtasks`` prints,
per step, the animation frames and the main-thread tasks over 50 ms between
the message and the draw. ``bench/bench_render.py`` times one frame's render
by surface variant without JupyterLab.

Findings (2026-12-15; 2-core machine shared with six other jobs and the lead's
browser tests, so single runs scatter by 2x and a median moves by 30 % from
one session to the next; canvases: igltut 600x600, K3D 1016x512 = 1.44x the
pixels). Medians of 5 interleaved runs, ``--sizes 14k,220k,890k --runs 5
--drag 3``, ms as printed (transport / start / render, total; a total's median
is not the sum of the parts' medians), igltut / K3D total ratios.

Before (polygon offset always on), igltut against K3D:

* 14k: first 254/1406/183, 1910 against 564/3554/263, 4683 (0.41); colour
  35/52/149, 234 against 56/10/186, 234 (1.00); vertex 36/54/133, 238 against
  47/257/158, 466 (0.51); drag 6.7 against 5.3 frames/s (0.79).
* 220k: first 423/1662/893, 3166 against 1988/3038/1246, 5501 (0.58); colour
  50/48/706, 835 against 117/29/690, 798 (1.05); vertex 126/91/836, 1386
  against 254/392/722, 1332 (1.04); drag 1.6 against 2.2 (1.36).
* 890k: first 2297/2245/3360, 8958 against 5623/7310/3692, 17393 (0.52);
  colour 74/133/3027, 4110 against 255/21/1770, 1860 (2.21); vertex
  581/316/2668, 3548 against 569/1072/1723, 3362 (1.06); drag 0.8 against 1.0 (1.23).

After (polygon offset only when something is drawn over the surface; the
same run also measured ``--variants front --k3d-variants double``):

* 14k: first 116/3585/200, 5621 against 239/2395/213, 2846 (1.97: igltut's
  first frames were 1.2, 1.5, 5.6, 7.1 and 12.2 s, K3D's 2.1 to 3.9 s; 14k
  comes first in each run, right after the 890k views are closed: not
  investigated, it was 0.41 in the run before);
  colour 39/42/144, 216 against 24/10/94, 135 (1.60); vertex 62/48/147, 318
  against 47/206/148, 362 (0.88); drag 6.1 against 6.1 (1.00).
* 220k: first 314/851/709, 2194 against 820/3418/955, 5283 (0.42); colour
  23/84/773, 873 against 95/15/464, 580 (1.51); vertex 72/35/794, 901 against
  89/332/510, 1004 (0.90); drag 1.9 against 2.3 (1.20).
* 890k: first 1549/2306/2559, 6626 against 3741/5267/3677, 15118 (0.44);
  colour 85/50/2721, 4126 against 110/29/2055, 2191 (1.88); vertex
  620/272/2398, 3416 against 233/655/1746, 2769 (1.23); drag 0.8 against 1.0 (1.19).
* Drawing the same faces: igltut (both sides) / K3D ``double``: 14k colour
  1.19, vertex 0.79, drag 0.77; 220k colour 0.88, vertex 0.59, drag 0.81,
  first 0.41; 890k colour 1.01, vertex 0.75, drag 0.92, first 0.46. igltut
  ``front`` / K3D: 220k colour 1.17, vertex 0.98, drag 0.94; 890k colour 1.39
  (its start-of-drawing median 918 ms: the re-render below), vertex 0.85,
  drag 1.30. K3D ``double`` renders 1.5-2x slower than K3D (220k colour 915
  against 464 ms, 890k 3805 against 2055).

After also the unechoed versions (below), ``--sizes 220k,890k --runs 3
--drag 2 --longtasks`` (3 runs only):

* 220k: first 311/1318/567, 2133 against 961/2187/788, 4231 (0.50); colour
  27/27/567, 629 against 46/11/363, 421 (1.49); vertex 68/58/660, 779 against
  60/250/435, 705 (1.10); drag 2.6 against 3.1 (1.22).
* 890k: first 917/1203/2424, 4895 against 4897/4950/2718, 12645 (0.39);
  colour 81/54/2180, 2313 against 88/18/1368, 1470 (1.57); vertex
  278/172/2190, 2640 against 223/651/1374, 2235 (1.18); drag 1.5 against 1.3
  (0.90). igltut's colour-step start of drawing at 890k was 54, 55 and 53 ms
  (1 animation frame, no wait), against 1.7-2.8 s in 5 of the 12 standard
  runs before it (the two tables above and the ``--longtasks`` runs below).

Where the time goes (``bench_render.py``, one frame, interleaved, ms):

* Render is the gap, and it is the number of faces rasterised, not the
  shading. ``bench_render.py --size 220k --frames 6 --rounds 3``: std 642,
  std+offset 639, std+front 395, basic 583, phong 659 ms (18 frames each);
  at 890k (the same page in a first version of the script, 10 frames each):
  std 2577, std+offset 2712, std+front 1507, basic 2624. The lit
  MeshStandardMaterial and the LUT lookup cost at most 10 % (basic against
  standard); polygon offset nothing measurable (the earlier reading of 707
  against 1298 ms was noise); culling the back faces 1.6-1.7x. Multisampling
  (``antialias``, on in both libraries) multiplies the frame by 2.8 at 220k
  (``--no-antialias``: std 233 ms) and 3.5 at 890k (725 ms), and at 890k the
  cost barely falls with the canvas (64x64: 2008 ms): SwiftShader pays per
  face and sample, so K3D's 1.44x pixels cost it little. So K3D's render
  lead is structural: its mesh culls back faces by default, igltut's default
  shows both sides (an open surface's inside, a view from inside a closed
  one). Culling them automatically would change what a user sees (the
  inside, and 682 outline pixels of the 220k bunny's 109,744:
  ``bench_render.py --pixels``), so it is not done; ``side='front'`` does it
  for a user who wants it.
* Polygon offset off changes 677 of the 220k bunny's 109,744 pixels, all at
  its outline (161 by more than 8/255; the offset's slope term differs from
  face to face; without it the nearest face wins every sample).
* Start of drawing: K3D draws inside the task that receives the message (0
  animation frames between message and draw, ``--longtasks``); pythreejs
  schedules the draw for the next animation frame (1 frame), hence igltut's
  30-85 ms against K3D's 10-30 ms on a colour step.
* The seconds-long waits before igltut's first draw of a step at 890k (1.9 s
  and 2.8 s with ``--longtasks``, no long task and 1 animation frame in
  between): Chrome issues no animation frame while SwiftShader is still busy
  with an earlier frame, and after a display igltut draws the same picture
  twice (mesh draws at 1632 and 1892 ms after run-cell at 56k, the same
  pixels; 2920 and 3783 ms at 220k); at 890k that second frame takes a render
  time (2-3 s), and a step sent meanwhile waits for it. Before the second
  draw the front end mapped every BufferAttribute's and the LUT texture's
  array into three.js a second time (each reported ``version`` 2), uploading
  them all whole again: ipywidgets 8 echoed the front end's first version
  reports back and the front end applied the echoes. Since 2026-12-15 those
  traits are not echoed (igltut/viewer/widget.py ``_unechoed_version``): no
  second mapping or upload (no version 2 report), but still two draws (56k:
  908 and 1161 ms; 220k: 1275 and 1950 ms). Removing the OrbitControls
  re-aim ``SceneView`` sends at build (tried with the echo still on: two
  draws, and the view aimed wrong; not kept) is no cure; whether the second
  draw is the re-aim's was not settled. A step itself maps its one changed
  buffer once and draws once (checked at 56k). K3D also draws several times
  after a display (7 mesh draws at 220k), but it draws a step inside the
  message's task, so the same backlog lands in its "render" figure, not in
  "start".

After ``side='auto'`` and RenderNow (2026-12-15, third session; quiet
machine; the order rotating and each entry starting once the browser is
quiet), ``--sizes 14k,220k,890k --runs 5 --drag 3``, igltut / K3D totals:

* 14k: first 629 against 1241 (0.51); colour 31/17/65, 112 against
  29/11/72, 112 (1.00); vertex 149 against 270 (0.55); drag 11.6 against
  10.3 frames/s (0.89).
* 220k: first 1328 against 2205 (0.60); colour 30/22/378, 422 against
  49/13/372, 444 (0.95); vertex 597 against 757 (0.79); drag 3.7 against 2.9
  (0.78).
* 890k: first 3536 against 5792 (0.61); colour 54/24/1223, 1295 against
  79/20/1273, 1363 (0.95); vertex 193/162/1302, 1654 against 152/384/1276,
  1889 (0.88); drag 1.3 against 1.3 (1.00).
* Two earlier full runs the same day (the same code but for where the
  inside-out check of a vertex update ran) gave 14k colour 0.68 and 0.97,
  220k colour 1.22 and 0.86, 890k drag 0.78 and 0.95: the 14k colour step,
  the 220k colour step and the 890k drag are at parity within run-to-run
  noise; every other figure is clearly below. With the inside-out check
  before the send, the 890k vertex step's transport was 441 ms (1.04); after
  it, 193 ms.
* ``--sizes 14k,220k --runs 5 --drag 2 --variants raf`` (RenderNow's switch
  off in the same runs): colour start of drawing 22 against 54 ms at 14k, 19
  against 41 ms at 220k; colour totals 128 against 182 and 387 against 470.
* ``--variants double`` (both sides, igltut's default before): 220k colour
  583 against 386 ms, 890k vertex 2160 against 1488 ms (render 1866 against
  1170): culling the back faces is the render gap to K3D that the tables
  above closed.

Re-measured 2026-12-22 for issue 23 (machine shared with other jobs, load 5-11 on 2
cores, so absolute times are 2-5x the ones above), ``--sizes 890k --runs 3 --drag 3``:
sustained drag igltut 0.6, 0.9, 0.9 frames/s against K3D 0.3, 0.6, 0.8 in the same runs
(medians 0.9 against 0.6: K3D fps / igltut fps 0.64, igltut's time per drag step about
1.1 s against 1.7 s); vertex step totals 0.70, colour 1.03, first frame 0.60.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from browser_harness import JupyterServer, make_notebook, open_notebook  # noqa: E402

SIZES = {"3.5k": 0, "14k": 1, "56k": 2, "220k": 3, "890k": 4}

MESHPLOT_NOTE = ("meshplot: not measured (not on PyPI; this machine reaches only package "
                 "registries, so it cannot be installed from its repository)")

# -- page instrumentation ----------------------------------------------------------
INIT_JS = r"""
(() => {
  const B = window.__bench = {
    armed: false, t0: 0, minBytes: 1e15, meshCount: 1e15, readback: true,
    msgs: [], uploads: [], upBytes: 0, draws: 0, drawStart: null, done: null,
    pending: false, frameHadMesh: false, meshFrames: 0, longtasks: [], frames: [],
  };
  try {  // main-thread tasks over 50 ms (script, style, layout, garbage collection), for --longtasks
    new PerformanceObserver(list => {
      if (B.armed) for (const e of list.getEntries()) B.longtasks.push([e.startTime, e.duration]);
    }).observe({entryTypes: ['longtask']});
  } catch (e) {}
  const now = () => performance.now();
  const WS = window.WebSocket;
  function BenchWS(...args) {
    const ws = new WS(...args);
    ws.addEventListener('message', ev => {
      if (!B.armed) return;
      const d = ev.data;
      const n = d.byteLength !== undefined ? d.byteLength : (d.size !== undefined ? d.size : d.length);
      if (n >= B.minBytes) B.msgs.push([now(), n]);
    });
    return ws;
  }
  BenchWS.prototype = WS.prototype;
  for (const k of ['CONNECTING', 'OPEN', 'CLOSING', 'CLOSED']) BenchWS[k] = WS[k];
  window.WebSocket = BenchWS;

  function hook(proto) {
    if (!proto) return;
    const bd = proto.bufferData, bsd = proto.bufferSubData;
    proto.bufferData = function (t, d, ...rest) {
      if (B.armed) {
        const n = typeof d === 'number' ? d : (d ? d.byteLength : 0);
        B.upBytes += n;
        if (n >= B.minBytes && B.msgs.length) B.uploads.push([now(), n]);
      }
      return bd.call(this, t, d, ...rest);
    };
    proto.bufferSubData = function (t, o, d, ...rest) {
      if (B.armed) {
        const n = d ? d.byteLength : 0;
        B.upBytes += n;
        if (n >= B.minBytes && B.msgs.length) B.uploads.push([now(), n]);
      }
      return bsd.call(this, t, o, d, ...rest);
    };
    const meshDraw = (gl, count) => {
      B.maxCount = Math.max(B.maxCount || 0, count);
      if (count < B.meshCount) return;
      B.frameHadMesh = true;
      // --slider: the first mesh draw after an upload that followed the last of sustainK payloads
      if (B.armed && B.sustainK && B.sustainDone === null && B.msgs.length >= B.sustainK
          && B.uploads.length && B.uploads[B.uploads.length - 1][0] >= B.msgs[B.sustainK - 1][0]) {
        B.sustainDone = -1;
        Promise.resolve().then(() => {
          const px = new Uint8Array(4);
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
          B.sustainDone = now();
        });
      }
      if (!B.armed || B.done || B.drawStart !== null) return;
      if (!B.uploads.length) return;  // a frame drawn before the new data arrived
      B.drawStart = now();
      B.draws += 1;
      if (!B.readback) return;
      Promise.resolve().then(() => {
        const px = new Uint8Array(4);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        B.done = now();
      });
    };
    const de = proto.drawElements, da = proto.drawArrays;
    proto.drawElements = function (m, c, ...r) { const v = de.call(this, m, c, ...r); meshDraw(this, c); return v; };
    proto.drawArrays = function (m, f, c, ...r) { const v = da.call(this, m, f, c, ...r); meshDraw(this, c); return v; };
  }
  hook(window.WebGLRenderingContext && WebGLRenderingContext.prototype);
  hook(window.WebGL2RenderingContext && WebGL2RenderingContext.prototype);

  const tick = (t) => {
    if (B.armed && B.drawStart === null && B.frames.length < 1000) B.frames.push(t);
    if (B.frameHadMesh) B.meshFrames += 1;
    B.frameHadMesh = false;
    const el = document.getElementById('__bench_tick');
    if (el) el.textContent = String(B.meshFrames % 10);
    requestAnimationFrame(tick);
  };
  const start = () => {
    const el = document.createElement('div');
    el.id = '__bench_tick';
    el.style.cssText = 'position:fixed;right:0;bottom:0;width:8px;height:12px;font:8px monospace;z-index:99999;background:#fff';
    document.body.appendChild(el);
    requestAnimationFrame(tick);
  };
  if (document.body) start(); else document.addEventListener('DOMContentLoaded', start);
})();
"""

JS_ARM = """
([minBytes, meshCount, readback]) => {
  const B = window.__bench;
  Object.assign(B, {armed: true, t0: performance.now(), minBytes, meshCount, readback,
                    msgs: [], uploads: [], upBytes: 0, drawStart: null, done: null, draws: 0,
                    longtasks: [], frames: []});
  return B.t0;
}
"""

JS_EXECUTE = """
([id, code]) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  const k = w.sessionContext.session.kernel;
  window.__bench.t0 = performance.now();
  const f = k.requestExecute({code, silent: false, store_history: false});
  return new Promise(res => { f.done.then(() => res(true), () => res(false)); });
}
"""

JS_SUSTAIN = """
async ([id, code, K, timeoutMs]) => {
  // K steps sent at once, as a slider dragged faster than they are drawn queues them:
  // time from the first request to the pixels drawn after the last step's payload
  const B = window.__bench;
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  const k = w.sessionContext.session.kernel;
  B.sustainK = K; B.sustainDone = null;
  B.t0 = performance.now();
  const fs = [];
  for (let i = 0; i < K; i++) fs.push(k.requestExecute({code, silent: false, store_history: false}).done);
  await Promise.all(fs);
  while ((B.sustainDone === null || B.sustainDone < 0) && performance.now() - B.t0 < timeoutMs)
    await new Promise((r) => setTimeout(r, 5));
  const out = {t0: B.t0, done: B.sustainDone, msgs: B.msgs.length};
  B.sustainK = 0; B.armed = false;
  return out;
}
"""

JS_RUN_CELL = """
([id, index]) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  app.shell.activateById(id);
  w.content.activeCellIndex = index;
  window.__bench.t0 = performance.now();
  app.commands.execute('notebook:run-cell');
  return true;
}
"""

JS_RESULT = """
() => {
  const B = window.__bench;
  B.armed = false;
  return {t0: B.t0, msgs: B.msgs, uploads: B.uploads, upBytes: B.upBytes,
          drawStart: B.drawStart, done: B.done, longtasks: B.longtasks, frames: B.frames};
}
"""

# -- kernel code -----------------------------------------------------------------------
SETUP = r"""
import sys
if {root!r}:
    sys.path.insert(0, {root!r})  # --igltut-root: another igltut (bench_update.export)
import numpy as np, igltut
from igltut.operators import upsample
V0, F0 = igltut.io.read_mesh({data!r})
MESHES = {{0: (V0, F0)}}
for _l in range(1, {max_level} + 1):
    MESHES[_l] = upsample(*MESHES[_l - 1], levels=1)
def fields(level):
    V, F = MESHES[level]
    V = np.ascontiguousarray(V, dtype=np.float64)
    c = [V[:, 1].copy(), V[:, 0].copy()]
    vv = [V.copy(), V + 0.01 * (V.max() - V.min()) * np.sin(7 * V[:, [1, 2, 0]])]
    return V, np.asarray(F), c, vv
CUR = None
"""

LIB_SETUP = {
    "igltut": r"""
def show(level, variant="std"):
    global CUR, P, C, VV, CSTEP, VSTEP
    if CUR is not None:
        CUR.close()
    V, F, C, VV = fields(level)
    CSTEP = VSTEP = 0
    if variant == "rgb":
        import matplotlib
        _cm = matplotlib.colormaps["viridis"]
        C = [(_cm((c - c.min()) / (c.max() - c.min()))[:, :3] * 255).astype(np.uint8) / 255.0 for c in C]
    P = igltut.plot(V, F, c=C[0])
    CUR = P
    return P
def patch(variant):
    import pythreejs as p3
    def meshes(node):
        for ch in node.children:
            if isinstance(ch, p3.Mesh):
                yield ch
            yield from meshes(ch)
    surf = next(meshes(P._built.renderer.scene))
    m = surf.material
    if variant == "basic":
        surf.material = p3.MeshBasicMaterial(map=m.map, color=m.color, side=m.side)
    elif variant == "lambert":
        surf.material = p3.MeshLambertMaterial(map=m.map, color=m.color, side=m.side)
    elif variant == "offset":
        m.polygonOffset = True
    elif variant == "front":
        m.side = "FrontSide"
    elif variant == "double":
        m.side = "DoubleSide"
def colour_step():
    global CSTEP
    CSTEP += 1
    P.update_object(colors=C[CSTEP % 2])
def vertex_step():
    global VSTEP
    VSTEP += 1
    P.update_object(vertices=VV[VSTEP % 2])
""",
    "k3d": r"""
import k3d
def show(level, variant="std"):
    global CUR, MESH, C, VV, CSTEP, VSTEP
    if CUR is not None:
        CUR[1].close(); CUR[0].close()
    V, F, C, VV = fields(level)
    CSTEP = VSTEP = 0
    C = [c.astype(np.float32) for c in C]
    VV = [v.astype(np.float32) for v in VV]
    lo, hi = float(min(c.min() for c in C)), float(max(c.max() for c in C))
    plot = k3d.plot(grid_visible=False, menu_visibility=False, axes_helper=0)
    MESH = k3d.mesh(VV[0], F.astype(np.uint32), attribute=C[0],
                    color_map=k3d.colormaps.matplotlib_color_maps.Viridis, color_range=[lo, hi],
                    side="double" if variant == "double" else "front")
    plot += MESH
    CUR = (plot, MESH)
    plot.display()
def patch(variant):
    pass
def colour_step():
    global CSTEP
    CSTEP += 1
    MESH.attribute = C[CSTEP % 2]
def vertex_step():
    global VSTEP
    VSTEP += 1
    MESH.vertices = VV[VSTEP % 2]
""",
}


class Page:
    """One library's notebook, open in its own browser context."""

    def __init__(self, browser, server, lib, home, max_level, root=""):
        self.lib = lib
        data = str(ROOT / "data" / "bunny_small.off")
        nb = make_notebook(Path(home) / f"latency_{lib}.ipynb", [
            SETUP.format(data=data, max_level=max_level, root=root) + LIB_SETUP[lib],
            "show(LEVEL, VARIANT)" if lib == "k3d" else "show(LEVEL, VARIANT);",
        ])
        rel = server.add_notebook(nb)
        self.run = open_notebook(browser, server, rel, label=f"latency-{lib}", viewport=(1200, 900))
        self.run.context.add_init_script(INIT_JS)  # for safety on reloads
        self.page = self.run.page
        self.page.set_default_timeout(600_000)
        self.panel = self.run.panel_id
        self.page.reload(wait_until="domcontentloaded")
        self._reopen()
        self.run_cell(0)
        self.run.wait_idle(timeout=600)

    def _reopen(self):
        from browser_harness import _JS_FIND_PANEL, _JS_PREPARE
        self.page.wait_for_function("() => window.jupyterapp !== undefined", timeout=120_000)
        self.page.wait_for_function(_JS_FIND_PANEL, arg=self.run.path, timeout=120_000)
        self.panel = self.run.panel_id = self.page.evaluate(_JS_FIND_PANEL, self.run.path)
        if not self.page.evaluate(_JS_PREPARE, [self.panel, 120_000]):
            raise TimeoutError(f"{self.lib}: kernel did not become idle")

    def execute(self, code):
        return self.page.evaluate(JS_EXECUTE, [self.panel, code])

    def run_cell(self, index):
        self.page.evaluate(JS_RUN_CELL, [self.panel, index])

    def wait_done(self, timeout=60.0):
        try:
            self.page.wait_for_function("() => window.__bench.done !== null", timeout=timeout * 1000)
        except Exception:
            state = self.page.evaluate("""() => { const B = window.__bench;
                return {msgs: B.msgs.slice(-5), uploads: B.uploads.slice(-5), upBytes: B.upBytes,
                        drawStart: B.drawStart, t0: B.t0, meshFrames: B.meshFrames,
                        minBytes: B.minBytes, meshCount: B.meshCount, maxCount: B.maxCount, armed: B.armed}; }""")
            raise TimeoutError(f"{self.lib}: no frame after the step; page state {state}")
        return self.page.evaluate(JS_RESULT)

    def canvas_centre(self):
        sel = ".jupyter-threejs canvas" if self.lib == "igltut" else ".k3d-target canvas, canvas"
        box = self.page.evaluate("""(sel) => {
            const cs = Array.from(document.querySelectorAll(sel)).filter(c => c.width > 50);
            const c = cs[cs.length - 1]; c.scrollIntoView({block: 'center'});
            const r = c.getBoundingClientRect();
            return {x: r.x, y: r.y, w: r.width, h: r.height, cw: c.width, ch: c.height};
        }""", sel)
        self.canvas_size = (box["cw"], box["ch"])
        return box["x"] + box["w"] / 2, box["y"] + box["h"] / 2

    def close(self):
        self.run.close()


def split(res, first=False):
    """(kernel+transport, start of drawing, render, total) in ms from a JS_RESULT."""
    t0, draw, done = res["t0"], res["drawStart"], res["done"]
    msgs = [t for t, _ in res["msgs"] if t <= draw]
    t_msg = msgs[-1] if first else msgs[0]
    return t_msg - t0, draw - t_msg, done - draw, done - t0


def gap(res):
    """What the page did between the payload message and the first mesh draw: the
    animation frames that passed and the long (> 50 ms) main-thread tasks, as text."""
    t_msg, draw = res["msgs"][0][0], res["drawStart"]
    frames = [t for t in res["frames"] if t_msg <= t <= draw]
    tasks = [(s, d) for s, d in res["longtasks"] if s + d >= t_msg and s <= draw]
    return (f"{len(frames)} frames, long tasks " +
            (", ".join(f"+{s - t_msg:.0f}:{d:.0f}" for s, d in tasks) or "none"))


JS_SETTLE = r"""
async (timeoutMs) => {
  // until 10 animation frames in a row came less than 40 ms apart: the browser (and the
  // GPU process, shared by every page: SwiftShader) has finished the work of earlier frames
  const t0 = performance.now();
  let last = t0, calm = 0;
  while (performance.now() - t0 < timeoutMs) {
    await new Promise((r) => requestAnimationFrame(r));
    const t = performance.now();
    calm = t - last < 40 ? calm + 1 : 0;
    last = t;
    if (calm >= 10) return t - t0;
  }
  return -1;
}
"""


def settle(page, timeout_s=60):
    """Wait until the browser is quiet (JS_SETTLE); ms waited, -1 on timeout."""
    return page.evaluate(JS_SETTLE, timeout_s * 1000)


def measure(pg, level, n, m, variant, drag_s, slider=0):
    """One run of one library at one size: dict of figure -> ms (fps for the drag)."""
    page = pg.page
    page.bring_to_front()
    settle(page)  # the previous entry's last frames (a drag at 890k) are done
    if pg.lib == "igltut":  # variant 'raf': RenderNow's switch off (pythreejs's own frame wait)
        page.evaluate(f"() => {{ window.igltutRenderNow = {'false' if variant == 'raf' else 'true'}; }}")
    out = {}
    # first frame
    pg.execute(f"LEVEL = {level}; VARIANT = {variant!r}")
    page.evaluate(JS_ARM, [4 * n, 3 * m, True])
    pg.run_cell(1)
    res = pg.wait_done()
    out["first"] = split(res, first=True)
    pg.run.wait_idle(timeout=300)
    page.wait_for_timeout(300)
    x, y = pg.canvas_centre()
    page.mouse.move(x, y)  # pythreejs hands a WebGL context to a hovered view
    page.mouse.move(x + 2, y + 2)
    page.wait_for_timeout(500)
    if variant != "std":
        pg.execute(f"patch({variant!r})")
        page.wait_for_timeout(800)
    steps = [("colour", "colour_step()", (3 * n if variant == "rgb" else n) // 2),
             ("vertex", "vertex_step()", 4 * n)]
    for name, code, min_bytes in steps:
        page.evaluate(JS_ARM, [min_bytes, 3 * m, True])
        pg.execute(code)
        res = pg.wait_done()
        out[name] = split(res)
        out[name + "_upload"] = res["upBytes"]
        out[name + "_gap"] = gap(res)
        page.wait_for_timeout(300)
    if slider:  # sustained vertex steps (no read-back per step: only after the last one)
        page.evaluate(JS_ARM, [4 * n, 3 * m, False])
        res = page.evaluate(JS_SUSTAIN, [pg.panel, "vertex_step()", slider, 300_000])
        if res["done"] is None or res["done"] < 0:
            raise TimeoutError(f"{pg.lib}: no frame after {slider} vertex steps ({res})")
        out["slider"] = (res["done"] - res["t0"]) / slider
        settle(page)
    # sustained drag
    page.mouse.move(x, y)
    page.mouse.down()
    f0 = page.evaluate("() => [window.__bench.meshFrames, performance.now()]")
    t_end = time.monotonic() + drag_s
    k = 0
    while time.monotonic() < t_end:
        k += 1
        page.mouse.move(x + 80 * ((k % 40) / 40 - 0.5), y + 10 * ((k // 40) % 2))
    f1 = page.evaluate("() => [window.__bench.meshFrames, performance.now()]")
    page.mouse.up()
    out["drag_fps"] = (f1[0] - f0[0]) / ((f1[1] - f0[1]) / 1000)
    out["canvas"] = pg.canvas_size
    page.wait_for_timeout(300)
    settle(page)  # the frames the drag queued are drawn before the next entry starts
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="14k,220k", help="comma list of " + ",".join(SIZES))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--drag", type=float, default=3.0, help="seconds of drag per run")
    ap.add_argument("--slider", type=int, default=0,
                    help="also send this many vertex steps at once (a dragged slider) and time "
                         "them to the pixels of the last: ms per step")
    ap.add_argument("--igltut-root", default="",
                    help="a directory holding another igltut package (bench_update.export) to time")
    ap.add_argument("--labextensions", default="",
                    help="a share/jupyter/labextensions directory to add to the server's data dir")
    ap.add_argument("--libs", default="igltut,k3d")
    ap.add_argument("--variants", default="", help="igltut variants: basic,lambert,offset,front,double,rgb,raf")
    ap.add_argument("--k3d-variants", default="", help="K3D variants: double")
    ap.add_argument("--longtasks", action="store_true",
                    help="print, per step, the frames and long tasks between message and draw")
    args = ap.parse_args(argv)
    sizes = [s.strip() for s in args.sizes.split(",") if s.strip()]
    libs = [s.strip() for s in args.libs.split(",") if s.strip()]
    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    k3d_variants = [v.strip() for v in args.k3d_variants.split(",") if v.strip()]
    entries = ([(lib, "std") for lib in libs] + [("igltut", v) for v in variants]
               + [("k3d", v) for v in k3d_variants])
    max_level = max(SIZES[s] for s in sizes)
    print(MESHPLOT_NOTE, flush=True)

    import numpy as np
    from playwright.sync_api import sync_playwright

    from igltut import _browser
    from igltut.io import read_mesh
    from igltut.operators import upsample

    V, F = read_mesh(ROOT / "data" / "bunny_small.off")
    counts = {0: (len(V), len(F))}
    for lvl in range(1, max_level + 1):
        V, F = upsample(V, F, levels=1)
        counts[lvl] = (len(V), len(F))

    results = {}  # (size, entry) -> list of run dicts
    with tempfile.TemporaryDirectory(prefix="igltut-latency-") as home:
        server = JupyterServer(Path(home) / "server")
        if args.labextensions:  # e.g. K3D's, from a wheel unpacked outside the venv
            import shutil
            shutil.copytree(args.labextensions, server.home / "data" / "labextensions", dirs_exist_ok=True)
        server.start()
        pages = {}
        try:
            with sync_playwright() as pw:
                browser = _browser.launch(pw)
                try:
                    for lib in libs:
                        pages[lib] = Page(browser, server, lib, home, max_level, args.igltut_root)
                    for r in range(args.runs):
                        for size in sizes:
                            level = SIZES[size]
                            n, m = counts[level]
                            # each entry takes each place in turn (with three entries,
                            # flipping the order kept K3D always in the middle)
                            k = r % len(entries)
                            order = entries[k:] + entries[:k]
                            for lib, variant in order:
                                out = measure(pages[lib], level, n, m, variant, args.drag, args.slider)
                                results.setdefault((size, lib, variant), []).append(out)
                                print(f"run {r + 1} {size} {lib}:{variant} " + _brief(out), flush=True)
                                if args.longtasks:
                                    print(f"    colour step: {out['colour_gap']}; vertex step: "
                                          f"{out['vertex_gap']} (ms after the message: duration)",
                                          flush=True)
                    # printed before the (slow, at 890k) clean-up
                    report(results, sizes, entries, counts, args.runs)
                finally:
                    for p in pages.values():
                        p.close()
                    browser.close()
        finally:
            server.shutdown_kernels()
            server.stop()


def _brief(out):
    f = lambda t: "/".join(f"{x:.0f}" for x in t)  # noqa: E731
    return (f"first {f(out['first'])}  colour {f(out['colour'])}  vertex {f(out['vertex'])}"
            + (f"  slider {out['slider']:.0f} ms/step" if "slider" in out else "")
            + f"  drag {out['drag_fps']:.1f} fps  canvas {out['canvas'][0]}x{out['canvas'][1]}"
            "  (ms: transport/start/render/total)")


def report(results, sizes, entries, counts, runs):
    med = statistics.median
    print()
    print(f"Medians of {runs} interleaved runs (ms; drag in frames/s). "
          "Split: kernel+transport / start of drawing / render = total.")
    for size in sizes:
        level = SIZES[size]
        n, m = counts[level]
        print(f"\n== bunny {size}: {n} vertices, {m} faces ==")
        print(f"{'':22s}{'transport':>10s}{'start':>8s}{'render':>8s}{'total':>8s}   upload bytes")
        table = {}
        for lib, variant in entries:
            runs_ = results.get((size, lib, variant), [])
            if not runs_:
                continue
            key = lib if variant == "std" else f"{lib}:{variant}"
            row = {}
            for fig in ("first", "colour", "vertex"):
                row[fig] = [med([o[fig][i] for o in runs_]) for i in range(4)]
                row[fig + "_upload"] = med([o.get(fig + "_upload", 0) for o in runs_])
            row["drag_fps"] = med([o["drag_fps"] for o in runs_])
            table[key] = row
        for fig in ("first", "colour", "vertex"):
            for key, row in table.items():
                a = row[fig]
                up = f"   {row[fig + '_upload'] / 1e6:.2f} MB" if fig != "first" else ""
                print(f"{fig:7s}{key:15s}{a[0]:10.0f}{a[1]:8.0f}{a[2]:8.0f}{a[3]:8.0f}{up}")
        for key, row in table.items():
            print(f"{'drag':7s}{key:15s}{row['drag_fps']:10.1f} frames/s")
        for lib, variant in entries:
            runs_ = results.get((size, lib, variant), [])
            if runs_ and "slider" in runs_[0]:
                key = lib if variant == "std" else f"{lib}:{variant}"
                table[key]["slider"] = med([o["slider"] for o in runs_])
                print(f"{'slider':7s}{key:15s}{table[key]['slider']:10.0f} ms a vertex step")
        pairs = [("igltut", "k3d")] + [(g, "k3d") for g in table if g.startswith("igltut:")] + [
            ("igltut", k) for k in table if k.startswith("k3d:")]
        for gk, kk in pairs:
            if gk not in table or kk not in table:
                continue
            g, k = table[gk], table[kk]
            print(f"{gk} / {kk} (lower is better; drag: K3D fps / igltut fps):")
            for fig in ("first", "colour", "vertex"):
                parts = [f"{name} {g[fig][i] / k[fig][i]:.2f}" for i, name in
                         enumerate(("transport", "start", "render", "total")) if k[fig][i] > 0]
                print(f"  {fig:7s} " + "  ".join(parts))
            print(f"  drag    {k['drag_fps'] / g['drag_fps']:.2f}")
            if "slider" in g and "slider" in k:
                print(f"  slider  {g['slider'] / k['slider']:.2f}")
    print("\n" + MESHPLOT_NOTE)


if __name__ == "__main__":
    main()
