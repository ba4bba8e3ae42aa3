"""Render cost of one frame of the bunny in headless Chromium (SwiftShader), by surface variant.

Run: ``python bench/bench_render.py [--size 220k] [--variants std,std+offset,std+front]
[--frames 8] [--rounds 3] [--canvas 600x600] [--no-antialias] [--pixels]``
(prints a table; never a timed test).

What it does. No JupyterLab, no kernel: one page with three.js r97 (the build
the live view and the saved page use, ``igltut.viewer.html.three_js_path``)
and one WebGLRenderer (antialias on unless ``--no-antialias``), the bunny at
``--size`` (midpoint subdivision of ``data/bunny_small.off``) coloured by a
scalar through a 256 x 1 LUT texture, as igltut draws it: head light (one
HemisphereLight on the camera, igltut.viewer.style), flat shading, normalized
uint8 codes as ``uv``. Each frame turns the camera a little, renders, and
reads one pixel back (``gl.readPixels`` returns when SwiftShader has finished
the frame); the variants are interleaved (the order flips every round) and the
median of ``frames x rounds`` frames is printed.

Variants: a material, then options joined by ``+``.
``std`` (MeshStandardMaterial, igltut's), ``phong`` (MeshPhongMaterial, no
specular), ``lambert`` (per-vertex lighting), ``basic`` (no lighting);
``+offset`` (polygon offset (1, 1), igltut's surface when something is drawn
over it), ``+front`` (back faces culled: K3D's default ``side='front'``, and
igltut's default ``side='auto'`` on a closed, oriented, opaque mesh such as
this bunny; without it both sides are drawn, igltut's ``side='double'``).

``--pixels``: instead of timing, draw one frame of each variant and count the
pixels that differ from the first variant's (what a variant changes in the picture).
"""

from __future__ import annotations

import argparse
import base64
import statistics
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SIZES = {"3.5k": 0, "14k": 1, "56k": 2, "220k": 3, "890k": 4}

PAGE_JS = r"""
window.setup = (w, h, aa) => {
  const cv = document.createElement('canvas');
  document.body.appendChild(cv);
  window.R = new THREE.WebGLRenderer({canvas: cv, antialias: aa});
  R.setSize(w, h);
  window.gl = R.getContext();
};
window.load = ([p, i, c, l]) => {
  const d = s => Uint8Array.from(atob(s), ch => ch.charCodeAt(0)).buffer;
  window.ARR = [new Float32Array(d(p)), new Uint32Array(d(i)), new Uint8Array(d(c)), new Uint8Array(d(l))];
};
window.build = (variant, style) => {
  const [P, I, C, L] = window.ARR;
  const [kind, ...opts] = variant.split('+');
  const scene = new THREE.Scene(); scene.background = new THREE.Color('#ffffff');
  const g = new THREE.BufferGeometry();
  g.addAttribute('position', new THREE.BufferAttribute(P, 3));
  g.setIndex(new THREE.BufferAttribute(I, 1));
  g.addAttribute('uv', new THREE.BufferAttribute(C, 1, true));
  g.computeBoundingSphere();
  const tex = new THREE.DataTexture(L, 256, 1, THREE.RGBAFormat);
  tex.magFilter = tex.minFilter = THREE.NearestFilter; tex.generateMipmaps = false; tex.needsUpdate = true;
  const common = {color: 0xffffff, map: tex, side: opts.includes('front') ? THREE.FrontSide : THREE.DoubleSide,
                  polygonOffset: opts.includes('offset'),
                  polygonOffsetFactor: style.offset[0], polygonOffsetUnits: style.offset[1]};
  const M = {std: [THREE.MeshStandardMaterial, {roughness: 0.8, metalness: 0, flatShading: true}],
             phong: [THREE.MeshPhongMaterial, {specular: 0x000000, shininess: 0, flatShading: true}],
             lambert: [THREE.MeshLambertMaterial, {}], basic: [THREE.MeshBasicMaterial, {}]}[kind];
  const mesh = new THREE.Mesh(g, new M[0](Object.assign(M[1], common)));
  mesh.frustumCulled = false;
  scene.add(mesh);
  const s = g.boundingSphere;
  const cam = new THREE.PerspectiveCamera(30, R.domElement.width / R.domElement.height, 0.01 * s.radius, 100 * s.radius);
  const light = new THREE.HemisphereLight(style.sky, style.ground, style.intensity);
  light.position.set(0, 0, style.distance);
  cam.add(light); scene.add(cam);
  window.S = {scene, cam, s};
};
window.frame = (k) => {
  const {scene, cam, s} = window.S;
  const a = 0.02 * k, d = 1.1 * s.radius / Math.tan(15 * Math.PI / 180);
  cam.position.set(s.center.x + d * Math.sin(a), s.center.y, s.center.z + d * Math.cos(a));
  cam.lookAt(s.center);
  const t0 = performance.now();
  R.render(scene, cam);
  const px = new Uint8Array(4); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return performance.now() - t0;
};
window.pixels = () => {
  frame(0); frame(7);
  const w = R.domElement.width, h = R.domElement.height, px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return Array.from(px);
};
"""


def bunny(size):
    from igltut.io import read_mesh
    from igltut.operators import upsample
    V, F = read_mesh(ROOT / "data" / "bunny_small.off")
    for _ in range(SIZES[size]):
        V, F = upsample(V, F, levels=1)
    return V.astype(np.float32), F.astype(np.uint32)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="220k", choices=list(SIZES))
    ap.add_argument("--variants", default="std,std+offset,std+front")
    ap.add_argument("--frames", type=int, default=8, help="frames per variant and round")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--canvas", default="600x600")
    ap.add_argument("--no-antialias", action="store_true")
    ap.add_argument("--pixels", action="store_true", help="count differing pixels instead of timing")
    args = ap.parse_args(argv)
    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    w, h = (int(x) for x in args.canvas.split("x"))

    from playwright.sync_api import sync_playwright

    from igltut import _browser
    from igltut.viewer import colors, html, style

    V, F = bunny(args.size)
    c = V[:, 1]
    codes = np.round((c - c.min()) / (c.max() - c.min()) * 254).astype(np.uint8)
    lut = colors.ColorSpec(kind="scalar", location="vertex", vmin=0.0, vmax=1.0, codes=codes).lut()
    contract = dict(style.lights(), offset=list(style.POLYGON_OFFSET))
    print(f"bunny {args.size}: {len(V)} vertices, {len(F)} faces; canvas {w}x{h}, "
          f"antialias {'off' if args.no_antialias else 'on'}", flush=True)

    def b64(a):
        return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode()

    with sync_playwright() as pw:
        browser = _browser.launch(pw)
        try:
            page = browser.new_page()
            page.set_content("<html><body style='margin:0'></body></html>")
            page.add_script_tag(content=html.three_js_path().read_text(encoding="utf-8"))
            page.add_script_tag(content=PAGE_JS)
            page.evaluate(f"setup({w}, {h}, {str(not args.no_antialias).lower()})")
            page.evaluate("(a) => load(a)", [b64(V), b64(F), b64(codes), b64(np.asarray(lut, np.uint8))])
            if args.pixels:
                shots = {}
                for v in variants:
                    page.evaluate("([v, s]) => build(v, s)", [v, contract])
                    shots[v] = np.array(page.evaluate("() => pixels()"), np.int16).reshape(-1, 4)[:, :3]
                ref = shots[variants[0]]
                fg = int((ref != 255).any(axis=1).sum())
                for v in variants[1:]:
                    d = np.abs(shots[v] - ref).max(axis=1)
                    print(f"{v:16s} differs from {variants[0]} in {int((d > 0).sum())} of {fg} foreground "
                          f"pixels ({int((d > 8).sum())} by more than 8/255, at most {int(d.max())}/255)")
                return
            times = {v: [] for v in variants}
            for r in range(args.rounds):
                for v in (variants if r % 2 == 0 else variants[::-1]):
                    page.evaluate("([v, s]) => build(v, s)", [v, contract])
                    page.evaluate("() => { frame(0); frame(1); }")  # compile and upload
                    times[v] += page.evaluate(
                        f"() => {{ const o = []; for (let k = 2; k < {args.frames + 2}; k++) o.push(frame(k)); return o; }}")
            base = statistics.median(times[variants[0]])
            print(f"{'variant':16s}{'median ms':>10s}{'min ms':>9s}{'/ ' + variants[0]:>14s}")
            for v in variants:
                med = statistics.median(times[v])
                print(f"{v:16s}{med:10.0f}{min(times[v]):9.0f}{med / base:14.2f}")
        finally:
            browser.close()


if __name__ == "__main__":
    main()
