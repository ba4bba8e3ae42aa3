"""The pythreejs backend: draws a :class:`~igltut.viewer.scene.Scene` and patches its buffers.

What goes over the wire (JSON state plus binary buffers) is kept to what
the scene already decided, in the smallest form WebGL reads directly:

- positions: float32 (k, 3); triangle and segment indices flat, uint16 when
  every index fits (at most 65536 vertices: half the bytes, in the kernel's
  messages and in the widget state a notebook stores), else uint32.
- normals: none. Flat shading (the default) takes face normals from screen
  space derivatives in the shader; smooth shading asks three.js to run
  ``BufferGeometry.computeVertexNormals`` in the browser (normals the caller
  passes with ``n=`` are shipped as given).
- a per-vertex or per-face scalar: the colour code of
  :mod:`igltut.viewer.colors` and its NaN flag, two bytes per element,
  shipped as a normalized uint8 ``uv`` attribute which samples a 256 x 2
  RGBA ``DataTexture`` (nearest filtering) used as the ``map`` of the lit
  ``MeshStandardMaterial``: row 0 the colormap, row 1 the NaN colour
  (igltut.viewer.style, "Colour codes").
- RGB colours: uint8 (k, 3), normalized.
- per-face colours need the corners of each face apart: the geometry is
  then un-indexed (3 corners per face).
- the wireframe is a second mesh sharing the same geometry: no bytes.

Byte-identical buffers of different views and objects are ONE
``BufferAttribute`` model (:class:`BufferStore`), so they travel, and are
saved in a notebook, once.

Updates assign a new array to the existing ``BufferAttribute`` (only that
buffer travels) and never touch the camera or its controls; a buffer that
another view shares is not changed: the updated object is drawn again with
a buffer of its own (copy on write).
"""

import html as _html

import ipywidgets as widgets
import numpy as np
import pythreejs as three

from . import colors as _colors
from . import style as _style
from ._fast_widgets import live_widgets
from ._nodes import _3, _w
from .bufferstore import BufferAttribute, BufferStore, DataTexture, _attr, buffers
from .cameras import (
    SharedCamera,
    head_light,
    look_at_quaternion,
    make_camera,
    make_controls,
    ortho_frustum,
    zoom_bounds,
)
from .colorbar import COLORBAR_WIDTH, _Colorbar, colorbar_html, colorbar_ticks_html, readout_html
from .owned import Owned
from .picker import Picker, front_end_pick
from .render_now import RenderNow
from .scene import BBOX_EDGES, bbox_corners, disc_texture

#: re-exported: the names tests, bench/ and the other viewer modules take from here
__all__ = ["HEAD_DISTANCE", "COLORBAR_WIDTH", "BufferAttribute", "BufferStore", "DataTexture", "Owned",
           "Picker", "SceneView", "SharedCamera", "buffers", "colorbar_html", "colorbar_ticks_html",
           "front_end_pick", "head_light", "live_widgets", "look_at_quaternion", "make_camera",
           "object_arrays", "ortho_frustum", "readout_html"]

#: the lights (see igltut.viewer.style: one HemisphereLight is the ambient and the head light)
AMBIENT, HEADLIGHT = _style.AMBIENT, _style.HEADLIGHT
HEMI_INTENSITY, HEMI_SKY, HEMI_GROUND = _style.HEMI_INTENSITY, _style.HEMI_SKY, _style.HEMI_GROUND
HEAD_DISTANCE = _style.HEAD_DISTANCE


def _index(flat, n_vertices):
    """A flat index buffer: uint16 when ``n_vertices`` <= 65536, else uint32 (WebGL reads both)."""
    return flat.astype(np.uint16) if n_vertices <= 65536 else flat


def lut_texture(spec):
    """The 256 x 2 RGBA colour-code texture of a scalar ColorSpec (style.code_texture, 2 KiB)."""
    return _3.DataTexture(
        data=_style.code_texture(spec.lut()), format="RGBAFormat", type="UnsignedByteType",
        magFilter="NearestFilter", minFilter="NearestFilter",
        wrapS="ClampToEdgeWrapping", wrapT="ClampToEdgeWrapping")


def image_texture(img):
    """A DataTexture of an (h, w, 4) uint8 image with power-of-two sides (see scene.texture_image),
    repeated; filtered as style.texture_smooth decides."""
    filt = "LinearFilter" if _style.texture_smooth(img) else "NearestFilter"
    return _3.DataTexture(data=img, format="RGBAFormat", type="UnsignedByteType", magFilter=filt,
                          minFilter=filt, wrapS="RepeatWrapping", wrapT="RepeatWrapping")


def _side(side):
    return {"front": "FrontSide", "back": "BackSide", "double": "DoubleSide"}[side]


def _opacity(style):
    return _style.opacity(style)


def element_rgb(spec):
    """(k, 3) uint8 colours of a scalar or RGB ColorSpec (scalars looked up in the LUT)."""
    if spec.kind == "rgb":
        return spec.rgb
    return spec.lut()[spec.codes, :3]


class _Drawn:
    """The pythreejs nodes of one scene object and the buffers that updates patch."""

    def __init__(self, nodes, geometry, layout, attrs):
        self.nodes = nodes          # Object3D children added to the three.js scene
        self.geometry = geometry
        self.layout = layout        # what decides the buffers' shapes (see _layout)
        self.attrs = attrs          # name -> BufferAttribute
        self.owned = Owned()        # every widget made for it (closed when it is removed)
        self.surface = nodes[0] if nodes else None  # what a pick hits (meshes)
        self.passes = []            # a mesh's surface nodes (style.mesh_passes), with polygon offset


def _layout(obj):
    """The buffer layout of an object: an update that keeps it only patches arrays."""
    if obj.kind == "text":
        return ("text",)
    c = obj.color
    return (obj.kind, c.kind, c.location, c.colormap if c.kind == "scalar" else None,
            obj.texture is not None if obj.kind == "mesh" else None,
            obj.normals is not None if obj.kind == "mesh" else None)


# -- meshes --------------------------------------------------------------------
def _mesh_arrays(obj):
    """name -> array of the mesh's buffers (index under 'index')."""
    spec = obj.color
    out = {}
    if _style.per_face(spec):  # FACE_CORNERS corners per face, un-indexed
        corners = obj.faces.reshape(-1)
        out["position"] = obj.vertices[corners]
        if spec.kind == "scalar":
            out["uv"] = np.repeat(_style.code_uv(spec.codes), _style.FACE_CORNERS, axis=0)
        else:
            out["color"] = np.repeat(spec.rgb, _style.FACE_CORNERS, axis=0)
        normals = _style.shading_normals(obj)
        if normals is not None:  # n=, or smooth shading: the indexed mesh's normals at each corner
            out["normal"] = normals[corners]
    else:
        out["position"] = obj.vertices
        out["index"] = _index(obj.faces.reshape(-1), len(obj.vertices))
        if spec.kind == "scalar":
            out["uv"] = _style.code_uv(spec.codes)
        elif spec.kind == "rgb":
            out["color"] = spec.rgb
        elif obj.texture is not None:
            out["uv"] = obj.texture_coordinates()
        if obj.normals is not None:
            out["normal"] = obj.normals
    return out


def _geometry(arrays, private=()):
    """A BufferGeometry of ``arrays`` (name -> array; 'index' is the index buffer, if any).

    Returns the geometry and name -> BufferAttribute (the index under 'index'),
    the buffers that updates patch. uint8 arrays (colour codes, RGB) are normalized.
    Each buffer comes from the :data:`buffers` store (shared with any other
    view showing the same bytes), except those named in ``private``: a buffer
    of their own, out of the store (a frame player rewrites them in the browser).
    """
    attrs = {}
    for name, a in arrays.items():
        normalized = a.dtype == np.uint8
        attrs[name] = (_attr(a, normalized=normalized) if name in private
                       else buffers.get(a, normalized))
    index = attrs.pop("index", None)
    if index is None:
        return _3.BufferGeometry(attributes=attrs), attrs
    geometry = _3.BufferGeometry(attributes=attrs, index=index)
    return geometry, {**attrs, "index": index}


def _mesh(obj, private=(), offset=True):
    """``offset``: the surface's polygon offset (style.surface_offset of the view's objects)."""
    spec, style = obj.color, obj.style
    geometry, attrs = _geometry(_mesh_arrays(obj), private)
    material = dict(flatShading=bool(style["flat"]),
                    roughness=float(style["roughness"]), metalness=float(style["metalness"]),
                    **_style.polygon_offset(offset), **_opacity(style))
    if spec.kind == "scalar":
        material.update(color="#ffffff", map=lut_texture(spec))
    elif spec.kind == "rgb":
        material.update(color="#ffffff", vertexColors="VertexColors")
    elif obj.texture is not None:
        material.update(color="#ffffff", map=image_texture(obj.texture))
    else:
        material.update(color=_colors.hex_color(spec.color))
    # one node per pass (style.mesh_passes), in drawing order; the last is the surface a pick hits.
    # The live front end draws same-depth transparent nodes in the order their three.js objects
    # were made (the renderOrder it is sent does not reorder them: tests/browser/test_style_parity.py)
    nodes = [_3.Mesh(geometry=geometry, material=_3.MeshStandardMaterial(side=_side(side), **material),
                     frustumCulled=False, renderOrder=order)
             for side, order in _style.mesh_passes(obj)]
    surface, passes = nodes[-1], list(nodes)
    if style["wireframe"]:
        wire = _3.MeshBasicMaterial(color=_colors.hex_color(style["wire_color"]), wireframe=True,
                                    wireframeLinewidth=float(style["wire_width"]), **_opacity(style))
        nodes.append(_3.Mesh(geometry=geometry, material=wire, frustumCulled=False,
                             renderOrder=_style.WIRE_RENDER_ORDER))
    if style["bbox"]:
        corners = _attr(bbox_corners(obj.vertices))
        box_geometry = _3.BufferGeometry(attributes={"position": corners},
                                         index=_attr(BBOX_EDGES.reshape(-1)))
        box_material = _3.LineBasicMaterial(color=_colors.hex_color(style["wire_color"]),
                                            linewidth=float(style["wire_width"]))
        nodes.append(_3.LineSegments(geometry=box_geometry, material=box_material, frustumCulled=False))
        attrs = {**attrs, "bbox": corners}
    drawn = _Drawn(nodes, geometry, _layout(obj), attrs)
    drawn.surface, drawn.passes = surface, passes
    _compute_normals(drawn, obj)
    return drawn


def _compute_normals(drawn, obj):
    """Smooth shading without given normals, indexed: have three.js compute them in the browser
    (un-indexed, per-face colours, the normals are shipped: style.shading_normals)."""
    if (obj.kind == "mesh" and not obj.style["flat"] and obj.normals is None
            and "normal" not in drawn.attrs):
        drawn.geometry.exec_three_obj_method("computeVertexNormals")


# -- lines and points ------------------------------------------------------------
def _line_arrays(obj):
    spec = obj.color
    if spec.kind == "uniform":
        return {"position": obj.vertices, "index": _index(obj.segments.reshape(-1), len(obj.vertices))}
    return {"position": obj.vertices[obj.segments.reshape(-1)],
            "color": np.repeat(element_rgb(spec), _style.SEGMENT_CORNERS, axis=0)}


def _point_arrays(obj):
    out = {"position": obj.vertices}
    if obj.color.kind != "uniform":
        out["color"] = element_rgb(obj.color)
    return out


def _patched_arrays(obj, names):
    """name -> array of the buffers ``names`` an update patches: the positions alone are the
    vertex array itself wherever the buffer is indexed (no other buffer is rebuilt for them)."""
    if list(names) == ["position"] and (
            obj.kind == "points" or (obj.kind == "lines" and obj.color.kind == "uniform")
            or (obj.kind == "mesh" and not _style.per_face(obj.color))):
        return {"position": obj.vertices}
    return object_arrays(obj)


def object_arrays(obj):
    """name -> array of the buffers an object of any kind ships (index under 'index')."""
    return {"mesh": _mesh_arrays, "lines": _line_arrays, "points": _point_arrays}[obj.kind](obj)


def _lines(obj, private=()):
    spec, style = obj.color, obj.style
    geometry, attrs = _geometry(_line_arrays(obj), private)
    mat = dict(linewidth=float(style["line_width"]), **_opacity(style))
    if spec.kind == "uniform":
        mat["color"] = _colors.hex_color(spec.color)
    else:
        mat.update(color="#ffffff", vertexColors="VertexColors")
    node = _3.LineSegments(geometry=geometry, material=_3.LineBasicMaterial(**mat),
                              frustumCulled=False)
    return _Drawn([node], geometry, _layout(obj), attrs)


def _points(obj, size, camera, view_height, private=()):
    """``size``: scene units, drawn by the rule of igltut.viewer.style.point_size_rule."""
    spec, style = obj.color, obj.style
    geometry, attrs = _geometry(_point_arrays(obj), private)
    pixels, attenuation = _style.point_size_rule(size, camera, view_height)
    mat = dict(size=pixels, sizeAttenuation=attenuation, **_opacity(style))
    if style["point_shape"] == "circle":  # a disc sprite; the corners are discarded
        mat.update(map=image_texture(disc_texture()), alphaTest=0.5)
    if spec.kind == "uniform":
        mat["color"] = _colors.hex_color(spec.color)
    else:
        mat.update(color="#ffffff", vertexColors="VertexColors")
    node = _3.Points(geometry=geometry, material=_3.PointsMaterial(**mat), frustumCulled=False)
    return _Drawn([node], geometry, _layout(obj), attrs)


# -- one view -----------------------------------------------------------------------
class SceneView:
    """The widgets drawing one Scene: a Renderer (with camera, head light and orbit
    controls) and a colorbar (the static gradient and the tick labels, two HTML
    widgets sharing one Layout, ``.colorbar.layout``, and one style), in one HBox
    (``.widget``), in a VBox under a title when the scene has one.

    ``shared``: a :class:`SharedCamera` of a linked grid; the view then uses
    its camera and controls, and has its own head light in its scene.

    Widgets are few (a first display of a scalar-coloured mesh builds 20, its
    RenderNow included, see render_now.py): the
    Renderer and the HBox share one (empty) Layout, the colorbar has no box of
    its own, and one HemisphereLight is both the ambient and the head light.
    In a linked grid the head light rides on an Object3D "rig" whose position
    and quaternion follow the shared camera (``jsdlink``).
    """

    def __init__(self, scene, shared=None):
        self.scene = scene
        self.shared = shared
        o = scene.options
        cam = scene.view_camera()
        self.links = []
        self.drawn = {}
        self.private = {}      # oid -> buffer names of its own (frame player targets), see own()
        self.pickable = None   # the Object3D holding the mesh surfaces once picking is on
        self.pickers = {}      # DOM event -> Picker
        self.readout = None    # the HTML widget of the value under the pointer
        self._pending_close = []    # _Drawn replaced or removed, closed once out of the scene
        for oid in scene.objects:
            self._draw(oid)
        # every widget gets its final state in its constructor: a trait set afterwards
        # is one more state serialisation and message
        self.owned = Owned()
        with self.owned.collect():
            self._build_view(scene, shared, o, cam)

    def _build_view(self, scene, shared, o, cam):
        self.light = head_light()
        if shared is None:
            self.camera = make_camera(cam, o["width"] / o["height"], children=(self.light,))
            self.controls = make_controls(self.camera, cam)
            self._fixed = (self.camera,)
        else:
            # the shared camera is in no scene: the head light rides on a rig that follows it
            self.camera, self.controls = shared.camera, shared.controls
            self.rig = _3.Object3D(position=tuple(self.camera.position),
                                      quaternion=tuple(self.camera.quaternion),
                                      children=(self.light,))
            for name in ("position", "quaternion"):
                self.links.append(widgets.jsdlink((self.camera, name), (self.rig, name)))
            shared.lights.append(self.rig)
            self._fixed = (self.rig,)
        self.three_scene = _3.Scene(children=self._fixed + self._nodes(),
                                       background=_colors.hex_color(o["background"]))
        box_layout = _w.Layout()
        self.renderer = _3.Renderer(
            camera=self.camera, scene=self.three_scene, controls=[self.controls],
            width=o["width"], height=o["height"], antialias=o["antialias"], layout=box_layout)
        spec = scene.colorbar()
        height = o["height"]
        bar_layout = _w.Layout(margin="0", width="max-content",
                                    display=None if spec is not None else "none")
        style = _w.HTMLStyle()
        self.colorbar_bar = _w.HTML(colorbar_html(spec, height), layout=bar_layout, style=style)
        self.colorbar_ticks = _w.HTML(colorbar_ticks_html(spec, height), layout=bar_layout,
                                           style=style)
        self.colorbar = _Colorbar(bar_layout, (self.colorbar_bar, self.colorbar_ticks))
        # draws the kernel's changes without waiting for an animation frame (render_now.py)
        self.render_now = RenderNow(renderer=self.renderer, layout=box_layout)
        self.body = _w.HBox([self.renderer, self.colorbar_bar, self.colorbar_ticks, self.render_now],
                                 layout=box_layout)
        self.labels = None  # the LabelOverlay, made when the scene has text (igltut.viewer.labels)
        self._sync_labels()
        if o["title"]:
            title = _w.HTML(f"<b>{_html.escape(o['title'])}</b>", style=style)
            self.widget = _w.VBox([title, self.body])
        else:
            self.widget = self.body
        if shared is None:
            # pythreejs's front end builds OrbitControls with target (0, 0, 0) and aims the
            # camera there before the model's target arrives: re-aim once it has.
            self.controls.exec_three_obj_method("update")

    # -- objects
    def _draw(self, oid):
        obj = self.scene.objects[oid]
        private = self.private.get(oid, ())
        old = self.drawn.get(oid)
        owned = Owned()
        with owned.collect():
            if obj.kind == "text":  # page text in the label overlay, no three.js node
                drawn = _Drawn([], None, _layout(obj), {})
            elif obj.kind == "mesh":
                drawn = _mesh(obj, private, _style.surface_offset(self.scene.objects.values()))
            elif obj.kind == "lines":
                drawn = _lines(obj, private)
            else:
                drawn = _points(obj, self.scene.point_size(obj), self.scene.view_camera(),
                                self.scene.options["height"], private)
        # the store's buffers are closed by their last use (_close_dropped), not with this object
        owned.widgets = [w for w in owned.widgets if not buffers.uses(w)]
        drawn.owned = owned
        self.drawn[oid] = drawn
        if old is not None:  # closed after the new buffers were taken: unchanged ones stay
            self._pending_close.append(old)

    def _close_dropped(self):
        """Close the widgets of objects no longer drawn (after the scene stopped showing them);
        their buffers from the store are given back, and closed when no view uses them any more."""
        while self._pending_close:
            drawn = self._pending_close.pop()
            for attr in drawn.attrs.values():
                if buffers.release(attr):
                    attr.close()
            drawn.owned.close()

    def own(self, oid, names):
        """Make the buffers ``names`` of object ``oid`` its own: out of the store, in no other
        view (a frame player rewrites them in the browser). A shared one is drawn again."""
        d = self.drawn[oid]
        self.private[oid] = set(self.private.get(oid, ())) | set(names)
        if any(buffers.shared(d.attrs[n]) for n in names if n in d.attrs):
            self._draw(oid)
            self._sync_children()
        else:
            for n in names:
                if n in d.attrs:
                    buffers.detach(d.attrs[n])
        return self.drawn[oid]

    def close(self):
        """Close every widget this view made (its objects', its renderer's, its colorbar's);
        a buffer it shares with another view stays open for that view (BufferStore)."""
        self._pending_close.extend(self.drawn.values())
        self.drawn.clear()
        self.private.clear()
        self._close_dropped()
        if self.shared is not None and getattr(self, "rig", None) in self.shared.lights:
            self.shared.lights.remove(self.rig)
        self.owned.close()

    def _surfaces(self):
        """oid -> the surface node of each mesh (what a pick can hit)."""
        return {oid: d.surface for oid, d in self.drawn.items() if self.scene.objects[oid].kind == "mesh"}

    def _nodes(self):
        if self.pickable is None:
            return tuple(n for d in self.drawn.values() for n in d.nodes)
        surfaces = set(self._surfaces().values())
        rest = tuple(n for d in self.drawn.values() for n in d.nodes if n not in surfaces)
        return (self.pickable,) + rest

    def _sync_children(self):
        if self.pickable is not None:
            self.pickable.children = tuple(self._surfaces().values())
        self.three_scene.children = self._fixed + self._nodes()
        self._close_dropped()
        self._sync_labels()
        self._sync_offsets()

    def _sync_offsets(self):
        """Polygon offset on the surfaces exactly when something is drawn over them (an
        overlay added or removed after they were drawn switches it: one trait a material)."""
        on = _style.surface_offset(self.scene.objects.values())
        for d in self.drawn.values():
            for node in d.passes:
                if node.material.polygonOffset != on:
                    node.material.polygonOffset = on

    def _sync_labels(self):
        """Create, update or empty the label overlay to match the scene's text objects."""
        from .labels import LabelOverlay, overlay_items

        items = overlay_items(self.scene.objects)
        if self.labels is None:
            if not items:
                return
            o = self.scene.options
            with self.owned.collect():
                self.labels = LabelOverlay(camera=self.camera, width=o["width"], height=o["height"],
                                           items=items)
            self.body.children = (self.labels,) + tuple(self.body.children)
        elif self.labels.items != items:
            self.labels.items = items

    # -- picking
    def enable_picking(self, on_pick, event="dblclick"):
        """Call ``on_pick(oid, face, point)`` when the user ``event``s (a DOM mouse event) a mesh.

        The meshes' surfaces move into one Object3D that pythreejs' Picker
        casts its ray into, so that lines and points (which three.js r97 hits
        from a whole scene unit away) and wireframes never catch the click.
        Returns the Picker (one per event; calling again replaces the handler).
        """
        if self.pickable is None:
            with self.owned.collect():
                self.pickable = _3.Object3D()
            self._sync_children()
        picker = self.pickers.get(event)
        if picker is None:
            with self.owned.collect():
                picker = self.pickers[event] = Picker(controlling=self.pickable, event=event)
            self.renderer.controls = tuple(self.renderer.controls) + (picker,)

        def handle(p):
            oid = self._oid_of(p.object)
            if oid is not None and p.faceIndex is not None:
                on_pick(oid, int(p.faceIndex), np.asarray(p.point, dtype=float))
            elif event == "mousemove":
                on_pick(None, None, None)

        picker.handler = handle
        return picker

    def _oid_of(self, node):
        for oid, surface in self._surfaces().items():
            if surface is node:
                return oid
        return None

    def enable_readout(self):
        """Show the scalar value under the pointer next to the colorbar (updated on mousemove)."""
        if self.readout is not None:
            return self.readout
        with self.owned.collect():
            self.readout = _w.HTML("", layout=self.colorbar.layout, style=self.colorbar_bar.style)
        self.body.children = tuple(self.body.children) + (self.readout,)

        def show(oid, face, point):
            pick = self.scene.pick(oid, face, point) if oid is not None else None
            text = readout_html(pick)
            if self.readout.value != text:
                self.readout.value = text

        self.enable_picking(show, event="mousemove")
        return self.readout

    def add(self, oid):
        self._draw(oid)
        self._sync_children()
        self.refresh_colorbar()

    def remove(self, oid):
        if oid in self.drawn:
            self._pending_close.append(self.drawn.pop(oid))
        self.private.pop(oid, None)
        self._sync_children()
        self.refresh_colorbar()

    def clear(self):
        self._pending_close.extend(self.drawn.values())
        self.drawn.clear()
        self.private.clear()
        self._sync_children()
        self.refresh_colorbar()

    def update(self, oid, changed):
        """Patch the buffers of object ``oid`` after Scene.update_object changed ``changed``."""
        obj = self.scene.objects[oid]
        d = self.drawn[oid]
        if obj.kind == "text":
            self._sync_labels()
            return
        parts = {"vertices": ("position", "normal"), "colors": ("uv", "color")}
        names = [n for part in sorted(changed) for n in parts.get(part, ()) if n in d.attrs]
        if ("faces" in changed or _layout(obj) != d.layout
                or any(buffers.shared(d.attrs[n]) for n in names)):
            # a new buffer layout (or a new index, whose wireframe three.js caches), or a
            # buffer another view shows too (copy on write: that view keeps it): redraw
            self._draw(oid)
            self._sync_children()
        else:
            arrays = _patched_arrays(obj, names)
            for name in names:
                buffers.detach(d.attrs[name])  # its content changes: no longer what the store knew
                d.attrs[name].array = arrays[name]
            if "vertices" in changed:
                # the drawn side stays: side='auto' is decided per faces (MeshObject.orientation)
                _compute_normals(d, obj)
                if "bbox" in d.attrs:
                    d.attrs["bbox"].array = bbox_corners(obj.vertices)
        if "colors" in changed:
            self.refresh_colorbar()

    # -- view
    def refresh_colorbar(self):
        spec = self.scene.colorbar()
        height = self.scene.options["height"]
        for widget, text in ((self.colorbar_bar, colorbar_html(spec, height)),
                             (self.colorbar_ticks, colorbar_ticks_html(spec, height))):
            if widget.value != text:  # unchanged text sends nothing
                widget.value = text
        display = None if spec is not None else "none"
        if self.colorbar.layout.display != display:
            self.colorbar.layout.display = display

    def set_camera(self, cam):
        """Move the camera (position, target, up, near, far, the zoom's bounds) from code."""
        with self.camera.hold_sync():
            self.camera.position = cam.position
            self.camera.up = cam.up
            self.camera.near, self.camera.far = cam.near, cam.far
            if isinstance(self.camera, three.OrthographicCamera):
                o = self.scene.options
                (self.camera.left, self.camera.right, self.camera.top,
                 self.camera.bottom) = ortho_frustum(cam, o["width"] / o["height"])
            else:
                self.camera.fov = cam.fov
            self.camera.quaternion = look_at_quaternion(cam.position, cam.target, cam.up)
        with self.controls.hold_sync():
            self.controls.target = cam.target
            for name, value in zoom_bounds(cam).items():
                setattr(self.controls, name, value)
        self._resize_points()
        if self.shared is not None:  # the front end's links do it too; keep the kernel's copy equal
            for rig in self.shared.lights:
                with rig.hold_sync():
                    rig.position = tuple(self.camera.position)
                    rig.quaternion = tuple(self.camera.quaternion)

    def _resize_points(self):
        """Points keep their scene size when the camera's fov or orthographic height changes."""
        o = self.scene.options
        for oid, d in self.drawn.items():
            obj = self.scene.objects[oid]
            if obj.kind == "points":
                size, _ = _style.point_size_rule(self.scene.point_size(obj), self.scene.view_camera(),
                                                 o["height"])
                material = d.nodes[0].material
                if material.size != size:
                    material.size = size

    def camera_state(self):
        """(position, target, up) as the front end last reported them."""
        return (tuple(self.camera.position), tuple(self.controls.target), tuple(self.camera.up))
