/* igltut-view.js: draws igltut scenes with three.js r97, without a kernel.
 *
 * The Python side (igltut/viewer/html.py) writes, for each view, an element
 *
 *   div.igltut-view
 *     script.igltut-meta  (type application/json): {...}
 *     script.igltut-data  (type text/plain, data-encoding base64 | deflate-base64): the blob
 *
 * "meta" describes the grid, cameras, objects, colours and animations; every
 * array in it is a reference {offset, length, dtype, shape} into the one binary
 * blob of the "data" element (float32 positions, uint32 indices, uint8 colour
 * codes, 256 x 4 uint8 colormap tables). igltutView.boot() mounts every such
 * element of the document; igltutView.mount(element, meta, bytes) mounts one,
 * so the same code runs in an exported page, in a notebook output and in the
 * static site. All views of a window share ONE WebGL context (browsers keep
 * about 16 alive); each cell owns a 2-D canvas that receives a copy.
 *
 * three.js comes from IGLTUT_NS.THREE (the page loads pythreejs's build into
 * that namespace) or, failing that, the global THREE. decodeSteps
 * (igltut-steps.js) and placeLabel (igltut-label-place.js), shared with the
 * live view's modules, come first in the same function scope (html.runtime).
 */
(function (global) {
  "use strict";

  var NS = global.IGLTUT_NS = global.IGLTUT_NS || {};
  var THREE = null;
  var shared = null; // {renderer, width, height}
  // meta.style of the page being mounted: the style contract (igltut/viewer/style.py page_contract)
  var STYLE = null;

  // ------------------------------------------------------------------ data
  function b64bytes(text) {
    var s = global.atob(text.replace(/\s+/g, ""));
    var out = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out;
  }

  function inflate(bytes) {
    if (typeof global.DecompressionStream !== "function") {
      return Promise.reject(new Error("this browser has no DecompressionStream; open the file saved by Viewer.save() instead"));
    }
    var stream = new global.Blob([bytes]).stream().pipeThrough(new global.DecompressionStream("deflate"));
    return new global.Response(stream).arrayBuffer().then(function (b) { return new Uint8Array(b); });
  }

  /** Decode one view element's data script: a Promise of the blob's bytes. */
  function decode(el) {
    var enc = el.getAttribute("data-encoding") || "base64";
    var bytes = b64bytes(el.textContent);
    if (enc === "deflate-base64") return inflate(bytes);
    return Promise.resolve(bytes);
  }

  var DTYPES = { float32: Float32Array, uint32: Uint32Array, uint16: Uint16Array, uint8: Uint8Array };

  // A typed-array view of one ref; quantised positions (uint16 steps) come back as float32
  // (decodeSteps: igltut-steps.js).
  function arr(blob, ref) {
    if (ref === null || ref === undefined) return null;
    var T = DTYPES[ref.dtype];
    var a = new T(blob.buffer, blob.byteOffset + ref.offset, ref.length);
    if (!ref.quant) return a;
    return decodeSteps(a, ref.quant.lo, ref.quant.step, new Float32Array(a.length));
  }

  function hexColor(s) { return new THREE.Color(s); }

  // --------------------------------------------------------------- helpers
  // style.code_texture: 256 x 2 RGBA, row 0 the colormap, row 1 the NaN colour
  function codeTexture(bytes) {
    var tex = new THREE.DataTexture(new Uint8Array(bytes), 256, 2, THREE.RGBAFormat);
    tex.magFilter = THREE.NearestFilter;
    tex.minFilter = THREE.NearestFilter;
    tex.generateMipmaps = false;
    tex.needsUpdate = true;
    return tex;
  }

  function computeNormals(P, F, out) {
    var n = P.length / 3, N = out || new Float32Array(P.length);
    N.fill(0);
    for (var f = 0; f < F.length; f += 3) {
      var a = 3 * F[f], b = 3 * F[f + 1], c = 3 * F[f + 2];
      var ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      var vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
      var nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      N[a] += nx; N[a + 1] += ny; N[a + 2] += nz;
      N[b] += nx; N[b + 1] += ny; N[b + 2] += nz;
      N[c] += nx; N[c + 1] += ny; N[c + 2] += nz;
    }
    for (var i = 0; i < n; i++) {
      var x = N[3 * i], y = N[3 * i + 1], z = N[3 * i + 2];
      var l = Math.sqrt(x * x + y * y + z * z) || 1;
      N[3 * i] = x / l; N[3 * i + 1] = y / l; N[3 * i + 2] = z / l;
    }
    return N;
  }

  // out[k*w + j] = src[idx[k]*w + j]: expand per-vertex data to the corners of an index list
  function expand(src, idx, w, out) {
    out = out || new src.constructor(idx.length * w);
    for (var k = 0; k < idx.length; k++) {
      var s = idx[k] * w, d = k * w;
      for (var j = 0; j < w; j++) out[d + j] = src[s + j];
    }
    return out;
  }

  // per-element data (one row per face/segment) repeated on each of its `corners` corners
  function repeat(src, w, corners, out) {
    var count = src.length / w;
    out = out || new src.constructor(count * corners * w);
    for (var e = 0; e < count; e++) {
      for (var c = 0; c < corners; c++) {
        var d = (e * corners + c) * w;
        for (var j = 0; j < w; j++) out[d + j] = src[e * w + j];
      }
    }
    return out;
  }

  // style.code_uv: (c, nan_flag if c is the NaN code else 0), a normalized uint8 uv of item size 2
  function codesToUV(codes, out) {
    out = out || new Uint8Array(2 * codes.length);
    var nan = STYLE.nan_code, flag = STYLE.nan_flag;
    for (var i = 0; i < codes.length; i++) {
      out[2 * i] = codes[i]; out[2 * i + 1] = codes[i] === nan ? flag : 0;
    }
    return out;
  }

  function codesToRGB(codes, lut, out) {
    out = out || new Uint8Array(codes.length * 3);
    for (var i = 0; i < codes.length; i++) {
      var c = 4 * codes[i];
      out[3 * i] = lut[c]; out[3 * i + 1] = lut[c + 1]; out[3 * i + 2] = lut[c + 2];
    }
    return out;
  }

  function uniqueEdges(F) {
    var seen = new Set(), out = [];
    for (var f = 0; f < F.length; f += 3) {
      for (var e = 0; e < 3; e++) {
        var a = F[f + e], b = F[f + (e + 1) % 3];
        if (a > b) { var t = a; a = b; b = t; }
        var key = a * 4294967296 + b;
        if (!seen.has(key)) { seen.add(key); out.push(a, b); }
      }
    }
    return new Uint32Array(out);
  }

  // an (h, w, 4) uint8 image with power-of-two sides, repeated (igltut/viewer/widget.py image_texture)
  function imageTexture(bytes, w, h, smooth) {
    var tex = new THREE.DataTexture(new Uint8Array(bytes), w, h, THREE.RGBAFormat);
    tex.magFilter = tex.minFilter = smooth ? THREE.LinearFilter : THREE.NearestFilter;
    tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
    tex.generateMipmaps = false;
    tex.needsUpdate = true;
    return tex;
  }

  function sideOf(s) {
    return s === "front" ? THREE.FrontSide : s === "back" ? THREE.BackSide : THREE.DoubleSide;
  }

  // style.opacity: opacity, transparent, depthWrite
  function setOpacity(mat, o) {
    var d = o.draw.opacity;
    mat.opacity = d.opacity; mat.transparent = d.transparent; mat.depthWrite = d.depthWrite;
  }

  // ---------------------------------------------------------------- objects
  // Each builder returns {object3d, setPositions(P), setColors(frameColor)}.
  // o.style holds every option of the object's kind (igltut/viewer/options.py), by name.

  function buildMesh(o, blob, luts) {
    var P = arr(blob, o.positions), F = arr(blob, o.faces), N0 = arr(blob, o.normals);
    var col = o.color, perFace = o.draw.per_face, corners = STYLE.face_corners;
    var smooth = !o.style.flat;
    var geom = new THREE.BufferGeometry();
    var textured = !!o.texture;
    var mat = new THREE.MeshStandardMaterial({
      color: col.kind === "uniform" && !textured ? hexColor(col.rgb) : 0xffffff,
      roughness: o.style.roughness, metalness: o.style.metalness,
      // style.surface_offset: on only when something is drawn over the surfaces of this view
      flatShading: !smooth, polygonOffset: o.draw.polygon_offset,
      polygonOffsetFactor: STYLE.polygon_offset[0], polygonOffsetUnits: STYLE.polygon_offset[1]
    });
    setOpacity(mat, o);
    var positions, normals = null, normalsGiven = !!N0;

    function setPositions(Pn) {
      P = Pn;
      var Nv = null;
      if (smooth) Nv = normalsGiven ? N0 : computeNormals(P, F, perFace ? null : (normals && normals.array));
      if (perFace) {
        if (!positions) {
          positions = new THREE.BufferAttribute(expand(P, F, 3), 3);
          geom.addAttribute("position", positions);
        } else { expand(P, F, 3, positions.array); positions.needsUpdate = true; }
        if (Nv) {
          if (!normals) { normals = new THREE.BufferAttribute(expand(Nv, F, 3), 3); geom.addAttribute("normal", normals); }
          else { expand(Nv, F, 3, normals.array); normals.needsUpdate = true; }
        }
      } else {
        if (!positions) {
          positions = new THREE.BufferAttribute(new Float32Array(P), 3);
          geom.addAttribute("position", positions);
          geom.setIndex(new THREE.BufferAttribute(F, 1));
        } else { positions.array.set(P); positions.needsUpdate = true; }
        if (Nv) {
          if (!normals) { normals = new THREE.BufferAttribute(new Float32Array(Nv), 3); geom.addAttribute("normal", normals); }
          else { if (normals.array !== Nv) normals.array.set(Nv); normals.needsUpdate = true; }
        }
      }
      if (wire) { wire.pos.array.set(P); wire.pos.needsUpdate = true; }
    }

    var uvAttr = null, colAttr = null;
    var setMaterials = function (f) { f(mat); };
    if (textured) {
      geom.addAttribute("uv", new THREE.BufferAttribute(new Float32Array(arr(blob, o.uv)), 2));
      var t = o.texture;
      mat.map = imageTexture(arr(blob, t.data), t.width, t.height, t.smooth);
    }
    function setColors(c) {
      if (c.kind === "uniform" && textured) return;  // the texture is the colour
      if (c.kind === "uniform") { setMaterials(function (m) { m.color = hexColor(c.rgb); m.needsUpdate = true; }); return; }
      if (c.kind === "scalar") {
        var uv = codesToUV(c.codes);
        if (perFace) uv = repeat(uv, 2, corners);
        if (!uvAttr) { uvAttr = new THREE.BufferAttribute(uv, 2, true); geom.addAttribute("uv", uvAttr); }
        else { uvAttr.array.set(uv); uvAttr.needsUpdate = true; }
        if (!mat.map) { var tex = codeTexture(luts.textures[c.lut]); setMaterials(function (m) { m.map = tex; m.needsUpdate = true; }); }
      } else { // rgb
        var rgb = perFace ? repeat(c.rgb, 3, corners) : new Uint8Array(c.rgb);
        if (!colAttr) {
          colAttr = new THREE.BufferAttribute(rgb, 3, true); geom.addAttribute("color", colAttr);
          setMaterials(function (m) { m.vertexColors = THREE.VertexColors; m.needsUpdate = true; });
        } else { colAttr.array.set(rgb); colAttr.needsUpdate = true; }
      }
    }

    // style.mesh_passes: [side, render order]; the last pass is the main material
    var group = new THREE.Group(), mats = [];
    o.draw.passes.forEach(function (p, i) {
      var m = i === o.draw.passes.length - 1 ? mat : mat.clone();
      m.side = sideOf(p[0]);
      var node = new THREE.Mesh(geom, m);
      node.frustumCulled = false; node.renderOrder = p[1];
      group.add(node);
      mats.push(m);
    });
    setMaterials = function (f) { mats.forEach(f); };
    var wire = null;
    if (o.style.wireframe) {
      var wg = new THREE.BufferGeometry();
      var wpos = new THREE.BufferAttribute(new Float32Array(P), 3);
      wg.addAttribute("position", wpos);
      wg.setIndex(new THREE.BufferAttribute(uniqueEdges(F), 1));
      var wm = new THREE.LineBasicMaterial({ color: hexColor(o.style.wire_color), linewidth: o.style.wire_width });
      setOpacity(wm, o);
      var ws = new THREE.LineSegments(wg, wm);
      ws.frustumCulled = false; ws.renderOrder = STYLE.wire_render_order;
      group.add(ws);
      wire = { pos: wpos };
    }
    if (o.bbox) {
      var bg = new THREE.BufferGeometry();
      bg.addAttribute("position", new THREE.BufferAttribute(new Float32Array(o.bbox.corners), 3));
      bg.setIndex(new THREE.BufferAttribute(new Uint32Array(o.bbox.edges), 1));
      var bm = new THREE.LineBasicMaterial({ color: hexColor(o.style.wire_color), linewidth: o.style.wire_width });
      var bl = new THREE.LineSegments(bg, bm);
      bl.frustumCulled = false;
      group.add(bl);
    }
    setPositions(P);
    setColors(colorFrame(col, blob));
    return { object3d: group, setPositions: setPositions, setColors: setColors };
  }

  // lines (index: (k, 2) segments) and points (index: null)
  function buildPrimitive(o, blob, luts) {
    var P = arr(blob, o.positions), S = o.kind === "lines" ? arr(blob, o.segments) : null;
    var col = o.color;
    var perElement = S && o.draw.per_face, corners = STYLE.segment_corners;
    var geom = new THREE.BufferGeometry(), positions = null, colAttr = null;
    var mat;
    if (o.kind === "lines") {
      mat = new THREE.LineBasicMaterial({ color: 0xffffff, linewidth: o.style.line_width });
    } else {
      // style.point_size_rule: the size (CSS pixels, or per (view height / 2) / depth when
      // attenuated) is the view's; Cell.render rescales an attenuated one to the shared canvas
      mat = new THREE.PointsMaterial({ color: 0xffffff, sizeAttenuation: o.draw.size_attenuation });
      if (o.sprite) { mat.map = imageTexture(arr(blob, o.sprite), o.sprite.shape[1], o.sprite.shape[0], true); mat.alphaTest = 0.5; }
      mat.userData.viewSize = o.draw.point_size;
    }
    setOpacity(mat, o);
    function setPositions(Pn) {
      P = Pn;
      var data = perElement ? expand(P, S, 3) : P;
      if (!positions) {
        positions = new THREE.BufferAttribute(new Float32Array(data), 3);
        geom.addAttribute("position", positions);
        if (S && !perElement) geom.setIndex(new THREE.BufferAttribute(S, 1));
      } else { positions.array.set(data); positions.needsUpdate = true; }
    }
    function setColors(c) {
      if (c.kind === "uniform") {
        mat.color = hexColor(c.rgb);
        if (colAttr) { mat.vertexColors = THREE.NoColors; }
        mat.needsUpdate = true;
        return;
      }
      var rgb = c.kind === "scalar" ? codesToRGB(c.codes, luts[c.lut]) : new Uint8Array(c.rgb);
      if (perElement) rgb = repeat(rgb, 3, corners);
      if (!colAttr) {
        colAttr = new THREE.BufferAttribute(rgb, 3, true); geom.addAttribute("color", colAttr);
      } else { colAttr.array.set(rgb); colAttr.needsUpdate = true; }
      mat.color = new THREE.Color(0xffffff);
      mat.vertexColors = THREE.VertexColors; mat.needsUpdate = true;
    }
    setPositions(P);
    setColors(colorFrame(col, blob));
    var obj = o.kind === "lines" ? new THREE.LineSegments(geom, mat) : new THREE.Points(geom, mat);
    obj.frustumCulled = false;
    return { object3d: obj, setPositions: setPositions, setColors: setColors,
             pointsMaterial: o.kind === "points" ? mat : null };
  }

  // text labels: page text (textContent, never HTML) over the canvas, placed by render()
  function buildLabels(o, blob, layer) {
    var P = arr(blob, o.positions), spans = [];
    o.labels.forEach(function (text) {
      var span = el("span", "igltut-label", layer);
      span.style.cssText = o.css;
      span.textContent = text;
      spans.push(span);
    });
    var v = new THREE.Vector3();
    function place(camera, w, h) {  // placeLabel: igltut-label-place.js
      for (var i = 0; i < spans.length; i++) placeLabel(spans[i], v.set(P[3 * i], P[3 * i + 1], P[3 * i + 2]), camera, w, h);
    }
    return { object3d: null, place: place, setPositions: function (Pn) { P = Pn; }, setColors: function () {} };
  }

  // a colour description with its arrays resolved
  function colorFrame(c, blob) {
    return { kind: c.kind, location: c.location, rgb: c.kind === "rgb" ? arr(blob, c.rgb) : c.rgb,
             codes: arr(blob, c.codes), lut: c.lut };
  }

  // ---------------------------------------------------------------- camera
  function CameraState(c) {
    this.initial = c;
    this.reset();
  }
  CameraState.prototype.reset = function () {
    var c = this.initial;
    this.position = new THREE.Vector3().fromArray(c.position);
    this.target = new THREE.Vector3().fromArray(c.target);
    this.up = new THREE.Vector3().fromArray(c.up).normalize();
    this.fov = c.fov; this.near = c.near; this.far = c.far;
    this.ortho = c.projection === "orthographic"; this.height = c.height;
    this.d0 = this.position.distanceTo(this.target) || 1;
    // style.zoom_range: near and far stay; the zoom keeps the distance within these (null: unbounded)
    this.minDistance = c.min_distance === null ? 0 : c.min_distance;
    this.maxDistance = c.max_distance === null ? Infinity : c.max_distance;
  };
  // the height of the view through the target, in scene units
  CameraState.prototype.viewHeight = function () {
    var d = this.position.distanceTo(this.target);
    return this.ortho ? this.height * d / this.d0 : 2 * d * Math.tan(this.fov * Math.PI / 360);
  };
  CameraState.prototype.apply = function (cam, aspect) {
    if (this.ortho) { // zooming moves the camera: scale the parallel view with its distance
      var hh = this.viewHeight() / 2;
      cam.left = -hh * aspect; cam.right = hh * aspect; cam.top = hh; cam.bottom = -hh;
    } else { cam.fov = this.fov; cam.aspect = aspect; }
    cam.near = this.near; cam.far = this.far;
    cam.position.copy(this.position); cam.up.copy(this.up); cam.lookAt(this.target);
    cam.updateProjectionMatrix(); cam.updateMatrixWorld();
  };
  // turntable: dx turns about the up axis, dy tilts, never over the poles; both turn the
  // way three.js's OrbitControls turn the live view (dragging down lifts the camera)
  CameraState.prototype.rotate = function (dx, dy) {
    var off = this.position.clone().sub(this.target);
    var q = new THREE.Quaternion().setFromAxisAngle(this.up, -dx);
    off.applyQuaternion(q);
    var right = new THREE.Vector3().crossVectors(this.up, off).normalize();
    var angle = off.angleTo(this.up), tilt = dy;
    tilt = Math.max(Math.min(tilt, angle - 0.01), angle - Math.PI + 0.01);
    off.applyQuaternion(new THREE.Quaternion().setFromAxisAngle(right, -tilt));
    this.position.copy(this.target).add(off);
  };
  CameraState.prototype.pan = function (dx, dy, height) {
    var off = this.position.clone().sub(this.target);
    var scale = this.viewHeight() / height;
    var back = off.clone().normalize();
    var right = new THREE.Vector3().crossVectors(this.up, back).normalize();
    var up = new THREE.Vector3().crossVectors(back, right);
    var move = right.multiplyScalar(-dx * scale).add(up.multiplyScalar(dy * scale));
    this.position.add(move); this.target.add(move);
  };
  CameraState.prototype.zoom = function (factor) {
    var off = this.position.clone().sub(this.target), d = off.length() * factor;
    off.setLength(Math.max(this.minDistance, Math.min(this.maxDistance, d)));
    this.position.copy(this.target).add(off);
  };

  // ------------------------------------------------------------- rendering
  // one WebGL context for the window; antialias fixed when it is made (the first page's choice)
  function renderer(w, h, antialias) {
    if (!shared) {
      var canvas = global.document.createElement("canvas");
      var r = new THREE.WebGLRenderer({ canvas: canvas, antialias: antialias !== false, alpha: false, preserveDrawingBuffer: true });
      r.setPixelRatio(global.devicePixelRatio || 1);
      shared = { renderer: r, width: 0, height: 0 };
    }
    if (w > shared.width || h > shared.height) {
      shared.width = Math.max(w, shared.width); shared.height = Math.max(h, shared.height);
      shared.renderer.setSize(shared.width, shared.height, false);
    }
    return shared;
  }

  function el(tag, cls, parent) {
    var e = global.document.createElement(tag);
    if (cls) e.className = cls;
    if (parent) parent.appendChild(e);
    return e;
  }

  function drawColorbar(box, cb, lut, height) {
    var bar = el("canvas", "igltut-colorbar-bar", box);
    var barH = cb.bar;  // style.colorbar_layout, as the live view's
    bar.width = 1; bar.height = 256;
    bar.style.height = barH + "px";
    bar.style.top = cb.pad + "px";
    var ctx = bar.getContext("2d"), img = ctx.createImageData(1, 256);
    for (var i = 0; i < 255; i++) { // row 0 is the top: vmax
      var src = 4 * Math.round((254 - i * 254 / 255)), dst = 4 * i;
      img.data[dst] = lut[src]; img.data[dst + 1] = lut[src + 1]; img.data[dst + 2] = lut[src + 2]; img.data[dst + 3] = 255;
    }
    img.data.copyWithin(4 * 255, 4 * 254, 4 * 255);
    ctx.putImageData(img, 0, 0);
    cb.ticks.forEach(function (t) {
      var y = cb.pad + (1 - t[0]) * barH;
      var tick = el("div", "igltut-tick" + (t[2] ? " igltut-tick-end" : ""), box);
      tick.style.top = y + "px";
      tick.textContent = t[1];
    });
    if (cb.label) box.title = cb.label; // the colormap's name, as a tooltip
  }

  function Cell(view, meta, blob, luts, parentEl, camState, redrawAll) {
    var self = this;
    this.view = view;
    var w = view.width, h = view.height;
    var box = el("div", "igltut-cell", parentEl);
    box.style.width = view.box[0] + "px"; box.style.height = view.box[1] + "px";
    if (view.title !== null) { var t = el("div", "igltut-title", box); t.textContent = view.title; }
    var body = el("div", "igltut-body", box);
    var canvas = el("canvas", "igltut-canvas", body);
    var dpr = global.devicePixelRatio || 1;
    canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
    canvas.style.width = w + "px"; canvas.style.height = h + "px";
    this.canvas = canvas;
    this.ctx2d = canvas.getContext("2d");
    if (view.colorbar) {
      var cbBox = el("div", "igltut-colorbar", body);
      cbBox.style.height = h + "px"; cbBox.style.width = view.colorbar.width + "px";
      drawColorbar(cbBox, view.colorbar, luts[view.colorbar.lut], h);
    }
    this.camState = camState;
    this.antialias = meta.antialias;
    this.scene = new THREE.Scene();
    this.background = hexColor(view.background);
    this.camera = view.camera.projection === "orthographic"
      ? new THREE.OrthographicCamera(-w / h, w / h, 1, -1, view.camera.near, view.camera.far)
      : new THREE.PerspectiveCamera(view.camera.fov, w / h, view.camera.near, view.camera.far);
    this.scene.add(this.camera);
    // style.lights: ambient plus a head light in one HemisphereLight, which takes its
    // direction from its world position: on the camera's axis
    var L = meta.style.lights;
    var head = new THREE.HemisphereLight(hexColor(L.sky), hexColor(L.ground), L.intensity);
    head.position.set(0, 0, L.distance);
    this.camera.add(head);
    this.objects = {};
    this.labels = [];
    var layer = null;
    view.objects.forEach(function (o) {
      if (o.kind === "text") {
        if (!layer) {
          layer = el("div", "igltut-label-layer", body);
          layer.style.width = w + "px"; layer.style.height = h + "px";
        }
        var labels = buildLabels(o, blob, layer);
        self.objects[o.id] = labels;
        self.labels.push(labels);
        return;
      }
      var built = o.kind === "mesh" ? buildMesh(o, blob, luts)
        : buildPrimitive(o, blob, luts);
      self.objects[o.id] = built;
      self.scene.add(built.object3d);
    });
    // animations: one slider for every animated object of the cell; those marked "grid"
    // follow the grid's one slider instead (Subplot.add_animation)
    this.frames = 0; this.frame = 0;
    var all = view.animations.map(function (a) {
      return { target: self.objects[a.oid], frames: a.frames, V: arr(blob, a.vertices), grid: !!a.grid,
               codes: arr(blob, a.codes), rgb: arr(blob, a.rgb), uniform: a.uniform, color: a.color };
    });
    this.anims = all.filter(function (a) { return !a.grid; });
    this.gridAnims = all.filter(function (a) { return a.grid; });
    this.anims.forEach(function (a) { self.frames = Math.max(self.frames, a.frames); });
    if (this.frames > 0) this.buildControls(box);
    this.installControls(canvas, redrawAll);
  }

  /** A play button, a slider over `frames` frames and an "i/n" label in a new bar of class
   * `cls` under `parent`; `show(i)` shows frame i. The bar's set(i) moves the slider and the
   * label and calls show; the button plays at `fps` frames per second. */
  function playerBar(parent, cls, frames, width, fps, show) {
    var bar = el("div", cls, parent), frame = 0, timer = null;
    var play = el("button", "igltut-play", bar);
    play.type = "button"; play.textContent = "\u25B6"; play.title = "play / pause";
    var slider = el("input", "igltut-slider", bar);
    slider.type = "range"; slider.min = "0"; slider.max = String(frames - 1); slider.step = "1"; slider.value = "0";
    slider.style.width = width + "px";
    var label = el("span", "igltut-frame", bar);
    label.textContent = "1/" + frames;
    function set(i) {
      frame = Math.max(0, Math.min(frames - 1, i | 0));
      slider.value = String(frame); label.textContent = (frame + 1) + "/" + frames;
      show(frame);
    }
    slider.addEventListener("input", function () { set(parseInt(slider.value, 10)); });
    play.addEventListener("click", function () {
      if (timer) { global.clearInterval(timer); timer = null; play.textContent = "\u25B6"; return; }
      play.textContent = "\u275A\u275A";
      timer = global.setInterval(function () { set((frame + 1) % frames); }, 1000 / fps);
    });
    return { bar: bar, set: set, slider: slider, frames: frames };
  }

  Cell.prototype.buildControls = function (box) {
    var self = this;
    this.player = playerBar(box, "igltut-controls", this.frames, Math.max(60, this.view.width - 110),
                            this.view.fps || 10, function (i) { self.showFrame(i); });
  };

  Cell.prototype.showFrame = function (i) {
    this.frame = i;
    showFrames(this.anims, i);
    this.render();
  };

  Cell.prototype.setFrame = function (i) {
    if (this.player) this.player.set(i);
    else this.showFrame(Math.max(0, Math.min(this.frames - 1, i | 0)));
  };

  /** Frame i of the animations driven by the grid's slider (clamped to each one's length). */
  Cell.prototype.setGridFrame = function (i) {
    if (!this.gridAnims.length) return;
    showFrames(this.gridAnims, Math.max(0, i | 0));
    this.gridFrame = i;
    this.render();
  };

  function showFrames(anims, i) {
    anims.forEach(function (a) {
      var k = Math.min(i, a.frames - 1);
      if (a.V) { var n = a.V.length / a.frames; a.target.setPositions(a.V.subarray(k * n, (k + 1) * n)); }
      var c = a.color;
      if (a.codes) {
        var m = a.codes.length / a.frames;
        a.target.setColors({ kind: "scalar", location: c.location, codes: a.codes.subarray(k * m, (k + 1) * m), lut: c.lut });
      } else if (a.rgb) {
        var r = a.rgb.length / a.frames;
        a.target.setColors({ kind: "rgb", location: c.location, rgb: a.rgb.subarray(k * r, (k + 1) * r) });
      } else if (a.uniform) {
        a.target.setColors({ kind: "uniform", rgb: a.uniform[k] });
      }
    });
  }

  Cell.prototype.installControls = function (canvas, redrawAll) {
    var self = this, drag = null;
    canvas.addEventListener("contextmenu", function (e) { e.preventDefault(); });
    canvas.addEventListener("pointerdown", function (e) {
      drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.button === 1 || e.shiftKey || e.ctrlKey || e.metaKey };
      if (canvas.setPointerCapture) canvas.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    canvas.addEventListener("pointermove", function (e) {
      if (!drag) return;
      var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag.x = e.clientX; drag.y = e.clientY;
      if (drag.pan) self.camState.pan(dx, dy, self.view.height);
      else self.camState.rotate(2 * Math.PI * dx / self.view.height, 2 * Math.PI * dy / self.view.height);
      redrawAll(self);
    });
    function end() { drag = null; }
    canvas.addEventListener("pointerup", end);
    canvas.addEventListener("pointercancel", end);
    canvas.addEventListener("wheel", function (e) {
      e.preventDefault();
      var d = e.deltaMode === 1 ? e.deltaY * 33 : e.deltaY;
      self.camState.zoom(Math.exp(Math.max(-100, Math.min(100, d)) * 0.002));
      redrawAll(self);
    }, { passive: false });
    canvas.addEventListener("dblclick", function () { self.camState.reset(); redrawAll(self); });
  };

  Cell.prototype.render = function () {
    var w = this.view.width, h = this.view.height;
    var s = renderer(w, h, this.antialias), r = s.renderer;
    this.camState.apply(this.camera, w / h);
    for (var id in this.objects) {
      var pm = this.objects[id].pointsMaterial;
      if (pm) pm.size = pm.sizeAttenuation ? pm.userData.viewSize * h / s.height : pm.userData.viewSize;
    }
    r.setScissorTest(false);
    r.setViewport(0, 0, w, h);
    r.setClearColor(this.background, 1);
    r.clear(true, true, true);
    r.render(this.scene, this.camera);
    // three r97 measures the viewport's y from the top: the cell is the top-left corner
    var cw = this.canvas.width, ch = this.canvas.height;
    this.ctx2d.clearRect(0, 0, cw, ch);
    this.ctx2d.drawImage(r.domElement, 0, 0, cw, ch, 0, 0, cw, ch);
    for (var k = 0; k < this.labels.length; k++) this.labels[k].place(this.camera, w, h);
  };

  // ------------------------------------------------------------------ mount
  function three() {
    var T = NS.THREE || global.THREE;
    if (!T) throw new Error("igltut-view: three.js is not loaded");
    return T;
  }

  /** One slider and play button below the grid, driving every cell's "grid" animations. */
  function buildGridControls(root, meta, cells) {
    var player = playerBar(root, "igltut-controls igltut-grid-controls", meta.grid_frames,
                           Math.max(60, meta.size[0] - 120), 10, function (frame) {
      cells.forEach(function (c) { if (c) c.setGridFrame(frame); });
      root.dataset.gridFrame = String(frame);
    });
    player.bar.style.paddingLeft = "4px";
    player.set(0);
    return player;
  }

  /** Mount one view: `root` is the element to fill, `meta` the parsed JSON, `blob` its bytes. */
  function mount(root, meta, blob) {
    THREE = three();
    STYLE = meta.style;
    // luts[i]: the (256, 4) table; luts.textures[i]: its colour-code texture (style.code_texture)
    var luts = meta.luts.map(function (ref) { return arr(blob, ref); });
    luts.textures = meta.code_textures.map(function (ref) { return arr(blob, ref); });
    var grid = el("div", "igltut-grid", root);
    grid.style.gridTemplateColumns = meta.columns.map(function (c) { return c + "px"; }).join(" ");
    grid.style.gridTemplateRows = meta.rows.map(function (c) { return c + "px"; }).join(" ");
    var linked = null;
    var cells = [];
    function redrawAll(cell) {
      if (meta.link_cameras) cells.forEach(function (c) { if (c) c.render(); });
      else cell.render();
    }
    meta.views.forEach(function (view) {
      if (view === null) { cells.push(null); el("div", "igltut-cell igltut-empty", grid); return; }
      var cam;
      if (meta.link_cameras) { linked = linked || new CameraState(view.camera); cam = linked; }
      else cam = new CameraState(view.camera);
      cells.push(new Cell(view, meta, blob, luts, grid, cam, redrawAll));
    });
    var gridPlayer = meta.grid_frames > 0 ? buildGridControls(root, meta, cells) : null;
    cells.forEach(function (c) { if (c) c.render(); });
    root.dataset.ready = "1";
    var handle = { cells: cells, root: root, gridPlayer: gridPlayer,
      setFrame: function (cell, i) { cells[cell].setFrame(i); },
      setGridFrame: function (i) { if (gridPlayer) gridPlayer.set(i); },
      render: function () { cells.forEach(function (c) { if (c) c.render(); }); } };
    (NS.views = NS.views || []).push(handle);
    return handle;
  }

  /** Mount every unmounted .igltut-view of the document; then mark document.body ready. */
  function boot(doc) {
    doc = doc || global.document;
    var pending = [];
    Array.prototype.forEach.call(doc.querySelectorAll(".igltut-view"), function (root) {
      if (root.dataset.mounted) return;
      root.dataset.mounted = "1";
      var meta = JSON.parse(root.querySelector("script.igltut-meta").textContent);
      var data = root.querySelector("script.igltut-data");
      pending.push(decode(data).then(function (blob) { return mount(root, meta, blob); })
        .catch(function (err) {
          var msg = el("div", "igltut-error", root);
          msg.textContent = "igltut view failed: " + err.message;
          root.dataset.error = err.message;
          if (global.console) global.console.error(err);
          throw err;
        }));
    });
    return Promise.all(pending).then(function (r) {
      if (doc.body) doc.body.dataset.ready = "1";
      return r;
    });
  }

  global.igltutView = { mount: mount, boot: boot, decode: decode, inflate: inflate, b64bytes: b64bytes };
})(typeof window !== "undefined" ? window : this);
