"""The style contract: what the live view (widget.py) and the saved page (html.py + igltut-view.js) must agree on.

Widget-free (numpy only). The live backend reads these names directly; the
saved page receives them in its JSON payload (:func:`page_contract`, under
``meta.style``, and per object under ``o.draw``), so igltut-view.js holds no
copy of any constant below.

Lights
    Ambient plus a head light travelling with the camera, irradiance
    AMBIENT + HEADLIGHT * cos(angle between the normal and the view axis),
    drawn by ONE three.js ``HemisphereLight`` on the camera's +z axis:
    I * mix(ground, sky, (1 + cos) / 2) with a white sky is AMBIENT +
    HEADLIGHT * cos for I = AMBIENT + HEADLIGHT and ground =
    (AMBIENT - HEADLIGHT) / I. three.js r97 takes a hemisphere light's
    direction from its world position, hence HEAD_DISTANCE behind the camera.

Point size (:func:`point_size_rule`)
    ``point_size`` is in scene units: a point is as wide as a segment of that
    length through the view's target. three.js r97 draws a point
    ``size * pixel_ratio`` device pixels wide, times ``(H / 2) / depth`` with
    ``sizeAttenuation`` (H: the drawing buffer's height in CSS pixels). A
    perspective camera shows ``2 depth tan(fov / 2)`` units over H pixels, so
    ``size = s / tan(fov / 2)`` with attenuation. r97 ignores attenuation
    under an orthographic camera (its ``isPerspective`` test) and draws
    ``size`` pixels; an orthographic camera shows ``camera.height`` units
    over H pixels, so ``size = s * H / camera.height``, attenuation off (the
    size stays fixed on screen when the view zooms, in both backends).
    The saved page draws every view into one shared canvas; it rescales an
    attenuated size by view height / canvas height (the rule's H is the view's).

Colour codes (:func:`code_uv`, :func:`code_texture`)
    A scalar code c (0..254 the colormap level, 255 NaN) draws through a
    256 x 2 RGBA texture with nearest filtering, read at (u, v) =
    (c / 255, n) with n = 1 for NaN and 0 otherwise: both backends ship the
    pair as a normalized uint8 ``uv`` (item size 2; WebGL divides by 255).
    Row 0 (v < 1/2) holds the colormap only: texel i < 255 is level i (c / 255
    lies in texel c: [c / 256, (c + 1) / 256)), texel 255 repeats level 254,
    so any u, even past 1 (clamped), gives a colormap colour. Row 1 (v >= 1/2)
    is the NaN colour throughout. The NaN colour thus shows exactly where v,
    interpolated across a face, reaches 1/2: nowhere on a face whose corners
    are all finite (v = 0 at all three, so v = 0 at every sample, also at the
    samples an antialiased edge takes outside the triangle), on the quarter
    of a face nearest one NaN corner, on three quarters with two, everywhere
    with three. The former 256 x 1 table put the NaN colour in the texel next
    to level 254, 1/65280 away in u from c = 254: rounding in the rasteriser
    and extrapolation at edges sampled it on finite faces (magenta speckles
    in a noisy field clipped at its top, and along silhouettes).
Per-face layout (:func:`per_face`)
    Per-face colours (scalar or RGB) need the three corners of each face
    apart: the geometry is un-indexed, FACE_CORNERS corners per face, each
    carrying its face's colour. Segments coloured per segment likewise take
    SEGMENT_CORNERS corners each. Normals (:func:`shading_normals`) are
    those of the indexed mesh (``n=``, or for ``flat=False`` the area-weighted
    vertex normals), taken at each corner: the un-indexed copy stays smooth.

Texture filtering (:func:`texture_smooth`)
    An image texture is sampled with linear filtering, except small ones
    (sides <= 16: the 8 x 8 checkerboard), which keep sharp texels.

Sides (:func:`drawn_side`)
    ``side='auto'`` (the default) draws one side of an opaque mesh that is
    closed and consistently oriented (every edge in two faces that traverse
    it in opposite directions): the outer one, found from the sign of the
    enclosed volume. From outside, the faces turned away are always hidden
    behind nearer ones, so the picture is that of 'double' while the
    rasteriser sets up half the triangles (1.6x faster frames on the 220k
    bunny in SwiftShader: bench/bench_render.py). Closedness and the
    volume's sign are decided once per faces array, at the first draw after
    the faces are given (about 0.2 s and 0.13 s for 1.8M faces), and kept
    through vertex-only updates: those are a slider's frames, and the check
    would cost each of them ten times the update itself (bench/bench_update.py).
    New vertices turn a closed mesh inside out only by a jump such as a mirror
    image, or by folding it through itself; its side is then decided again by
    ``update_object(faces=...)`` (the same faces will do). A camera inside
    such a mesh sees nothing of it; ``side='double'`` keeps both sides.

Wireframe, polygon offset, transparency (:func:`mesh_passes`, :func:`opacity`)
    A surface has polygon offset POLYGON_OFFSET (factor, units) when
    something is drawn over it in its view (:func:`surface_offset`: a
    wireframe or bounding box, lines, edges or points), so that those are not
    hidden by depth fighting; with nothing over it the offset is off: the
    depth test keeps the nearest face in every sample (the offset's slope term
    differs from face to face, so with it a few samples at the outline, where
    a grazing face and the one folding behind it meet, went to the farther
    one: 0.6 % of the bunny's pixels changed, all at its outline). The live
    view switches it on for the meshes already shown when an overlay is added
    later (and off when the last one is removed). The
    wireframe is the faces' edges drawn as lines of ``wire_color`` /
    ``wire_width``, after the surface, with the object's opacity. A see-through
    object (opacity < 1) writes no depth; a see-through two-sided surface is
    drawn in two passes, back faces (render order 0) then front faces (1).

Zoom and clipping planes (:func:`zoom_range`)
    One rule for both backends: a camera's near and far planes are set once,
    from the scene's bounding sphere (centre C, radius r), and stay fixed
    while the view turns and zooms; instead the zoom is bounded. With T the
    target, the scene lies within reach = |T - C| + r of T. The camera's
    distance to T stays in [min_distance, max_distance]: min_distance =
    ZOOM_IN_ROOM * reach (or the starting distance when that is closer),
    max_distance = ZOOM_OUT * the starting distance. A scene point at depth z
    then has dist - reach <= z <= dist + reach, so with near = min_distance -
    reach, at least min_distance / NEAR_SHARE, and far = max_distance + reach,
    far never clips, and near clips nothing while the camera is outside the
    scene's reach (dist >= reach + near); zoomed into the scene, only what
    lies within near (a tenth of the closest distance) of the camera is cut,
    the same in both backends (panning moves T and is not covered). The live view gives the bounds to three.js's OrbitControls
    (minDistance / maxDistance; orthographic: minZoom / maxZoom, the same
    bounds as zoom = start / distance), the page's camera clamps its distance
    to them. The page used to rescale near and far with the distance and the
    live view kept them fixed: a view framed from far away and zoomed in
    lost the whole mesh live (the near plane stayed 13.5 units away).

Colorbar (:func:`colorbar_ticks`)
    End labels at vmin and vmax, inner ticks (matplotlib's round values)
    kept clear of them by COLORBAR_TICK_ROOM pixels; a constant field shows
    one label in the middle. Both backends place these labels on the same
    bar (:func:`colorbar_layout`: COLORBAR_WIDTH pixels wide beside the view,
    the bar COLORBAR_SHARE of the view's height, centred), so a small cell
    shows the same ticks live and saved.
"""

import math

import numpy as np

from . import mesh
from .colors import LEVELS, NAN_CODE, fmt

# -- lights
AMBIENT = 0.55
HEADLIGHT = 0.5
HEMI_INTENSITY = AMBIENT + HEADLIGHT
HEMI_SKY = "#ffffff"
HEMI_GROUND = "#{0:02x}{0:02x}{0:02x}".format(round(255 * (AMBIENT - HEADLIGHT) / (AMBIENT + HEADLIGHT)))
HEAD_DISTANCE = 1e12

# -- colour codes and layouts
NAN_FLAG = 255            # v byte of a NaN code (v = 1); 0 for every finite code
FACE_CORNERS = 3
SEGMENT_CORNERS = 2

# -- materials
POLYGON_OFFSET = (1.0, 1.0)  # (factor, units) of the surface

# -- zoom and clipping planes
ZOOM_IN_ROOM = 0.02       # the camera comes as close to its target as this share of the scene's
                          # reach: close enough to look at a few triangles of a big mesh
ZOOM_OUT = 10.0           # and at most this many times its starting distance
NEAR_SHARE = 10.0         # near is at least min_distance / NEAR_SHARE (far / near about 2 * 10**4
                          # at the default framing: the depth buffer's 24 bits keep surfaces apart)

# -- colorbar
COLORBAR_WIDTH = 76       # pixels beside the view: the bar and its tick labels
COLORBAR_MIN_BAR = 40     # pixels: the shortest bar
COLORBAR_SHARE = 0.7      # of the view's height: the bar (the rest: the colormap's name, NaN)
COLORBAR_TICK_ROOM = 14   # pixels an inner tick keeps from an end label


def lights():
    """The head light as plain JSON (the page's ``meta.style.lights``)."""
    return {"sky": HEMI_SKY, "ground": HEMI_GROUND, "intensity": float(HEMI_INTENSITY),
            "distance": float(HEAD_DISTANCE)}


def zoom_range(position, target, center, radius):
    """``(near, far, min_distance, max_distance)`` of a camera at ``position`` looking at
    ``target`` over a scene in the sphere (``center``, ``radius``). See the module docstring."""
    p, t, c = (np.asarray(a, dtype=float) for a in (position, target, center))
    reach = float(np.linalg.norm(t - c)) + float(radius)
    start = float(np.linalg.norm(p - t))
    closest = min(start, ZOOM_IN_ROOM * reach)
    farthest = ZOOM_OUT * start
    near = max(closest - reach, closest / NEAR_SHARE)
    return near, farthest + reach, closest, farthest


def code_uv(codes):
    """(k, 2) uint8 ``uv`` of (k,) uint8 colour codes: (c, NAN_FLAG if c is the NaN code else 0)."""
    codes = np.asarray(codes, dtype=np.uint8).reshape(-1)
    out = np.empty((len(codes), 2), dtype=np.uint8)
    out[:, 0] = codes
    np.multiply(codes == NAN_CODE, NAN_FLAG, out=out[:, 1], casting="unsafe")
    return out


def code_texture(table):
    """(2, 256, 4) uint8 texture of a (256, 4) colour table (``ColorSpec.lut()``): row 0 the
    colormap (levels 0..254, then level 254 again), row 1 the NaN colour (table row 255)."""
    out = np.empty((2, 256, 4), dtype=np.uint8)
    out[0, :LEVELS] = table[:LEVELS]
    out[0, LEVELS:] = table[LEVELS - 1]
    out[1] = table[NAN_CODE]
    return out


def per_face(spec):
    """True when a ColorSpec colours faces (or segments) one by one: the un-indexed layout."""
    return spec.kind != "uniform" and spec.location == "face"


def texture_smooth(img):
    """True when an (h, w, ...) texture image is sampled with linear filtering, False for nearest
    texels: small images (the 8 x 8 checkerboard, sides <= 16) keep their sharp squares."""
    return bool(min(img.shape[:2]) > 16)


def shading_normals(obj):
    """(n, 3) normals a mesh object is shaded with, or None for flat shading without ``n=``:
    the given normals, else, smooth, :func:`igltut.viewer.mesh.vertex_normals` of its indexed faces. A backend
    that draws per-face colours un-indexed takes them at each face's corners, so that
    ``flat=False`` stays smooth there (and ``n=`` is kept)."""
    if obj.normals is not None:
        return obj.normals
    if obj.style["flat"]:
        return None
    return mesh.vertex_normals(obj.vertices, obj.faces)


def point_size_rule(size, camera, view_height):
    """``(size, size_attenuation)`` for a three.js r97 PointsMaterial drawing points ``size`` scene units wide.

    size : float, scene units; camera : scene Camera (``projection``, ``fov``
    in degrees, ``height`` in scene units for orthographic); view_height :
    int, the view's height in CSS pixels. See the module docstring.
    """
    if camera.projection == "orthographic":
        return float(size) * float(view_height) / float(camera.height), False
    return float(size) / math.tan(math.radians(float(camera.fov)) / 2), True


def opacity(style):
    """Material keys of the object's opacity: opacity, transparent, depthWrite."""
    op = float(style["opacity"])
    return {"opacity": op, "transparent": op < 1.0, "depthWrite": op >= 1.0}


def drawn_side(obj):
    """The faces a mesh draws, 'front', 'back' or 'double': its ``side`` option, with 'auto'
    resolved. 'auto' culls the faces that look away from the camera when no one can see
    them: an opaque mesh that is closed and consistently oriented
    (``obj.orientation()`` +1: front faces; -1, oriented inward: back faces, which three.js
    then lights with flipped normals); anything else draws both sides. Seen from outside,
    the picture is the same as 'double' but the rasteriser handles half the triangles."""
    side = obj.style["side"]
    if side != "auto":
        return side
    if float(obj.style["opacity"]) < 1.0:
        return "double"
    return {1: "front", -1: "back", 0: "double"}[obj.orientation()]


def mesh_passes(obj):
    """[(side, render_order)] of a mesh object's surface, its side as :func:`drawn_side` decides:
    one pass, or back then front faces when see-through and two-sided."""
    side = drawn_side(obj)
    if float(obj.style["opacity"]) < 1.0 and side == "double":
        return [("back", 0), ("front", 1)]
    return [(side, 1)]


WIRE_RENDER_ORDER = 2


def surface_offset(objects):
    """True when a view of ``objects`` (the scene's objects, any iterable) draws something over
    its surfaces: a mesh's wireframe or bounding box, lines (edges) or points; text is page
    text over the canvas, not drawn in depth, and does not count."""
    for obj in objects:
        if obj.kind in ("lines", "points"):
            return True
        if obj.kind == "mesh" and (obj.style["wireframe"] or obj.style["bbox"]):
            return True
    return False


def polygon_offset(on):
    """The three.js material keys of a surface's polygon offset (on or off; POLYGON_OFFSET)."""
    factor, units = POLYGON_OFFSET
    return {"polygonOffset": bool(on), "polygonOffsetFactor": factor, "polygonOffsetUnits": units}


def colorbar_layout(height):
    """``(bar_height, pad)`` in pixels of the colorbar beside a view ``height`` pixels high:
    the bar is COLORBAR_SHARE of it (at least COLORBAR_MIN_BAR), ``pad`` above it."""
    bar = max(int(height * COLORBAR_SHARE), COLORBAR_MIN_BAR)
    return bar, (height - bar) // 2


def colorbar_ticks(spec, bar_height):
    """[[fraction of the bar from the bottom, label, is_end]] of a scalar ColorSpec, the two ends first; ``bar_height``: the bar's pixels."""
    lo, hi = spec.vmin, spec.vmax
    if not hi > lo:
        return [[0.5, fmt(lo), True]]
    bar = max(bar_height, 1)
    ticks = [[0.0, fmt(lo), True], [1.0, fmt(hi), True]]
    room = COLORBAR_TICK_ROOM / bar
    for t in spec.ticks():
        frac = (t - lo) / (hi - lo)
        if room < frac < 1 - room:
            ticks.append([frac, fmt(t), False])
    return ticks


def page_contract():
    """The constants the page's JavaScript reads (``meta.style``)."""
    return {"lights": lights(), "nan_code": NAN_CODE, "nan_flag": NAN_FLAG, "face_corners": FACE_CORNERS,
            "segment_corners": SEGMENT_CORNERS, "polygon_offset": list(POLYGON_OFFSET),
            "wire_render_order": WIRE_RENDER_ORDER}


def object_draw(scene, obj, view_height):
    """Per-object decisions the page reads (``o.draw``): layout, passes, polygon offset, opacity, point size."""
    st = obj.style
    if obj.kind == "text":
        return {}
    out = {"per_face": per_face(obj.color), "opacity": opacity(st)}
    if obj.kind == "mesh":
        out["passes"] = [list(p) for p in mesh_passes(obj)]
        out["polygon_offset"] = surface_offset(scene.objects.values())
    elif obj.kind == "points":
        size, att = point_size_rule(scene.point_size(obj), scene.view_camera(), view_height)
        out["point_size"], out["size_attenuation"] = size, att
    return out
