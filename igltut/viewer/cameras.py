"""Cameras of the live view: the head light, the look-at rotation, orthographic frustums, and
the one camera of a linked grid."""

import math

import numpy as np

from . import style as _style
from ._nodes import _3

#: the lights (see igltut.viewer.style: one HemisphereLight is the ambient and the head light)
HEMI_INTENSITY, HEMI_SKY, HEMI_GROUND = _style.HEMI_INTENSITY, _style.HEMI_SKY, _style.HEMI_GROUND
HEAD_DISTANCE = _style.HEAD_DISTANCE


def head_light():
    """The head light: a camera child (or rig child) on the view axis, behind the camera."""
    return _3.HemisphereLight(color=HEMI_SKY, groundColor=HEMI_GROUND,
                                 intensity=HEMI_INTENSITY, position=(0.0, 0.0, HEAD_DISTANCE))


def look_at_quaternion(position, target, up):
    """(x, y, z, w) rotation turning a three.js camera (looking down -z) towards ``target``."""
    p, t, u = (np.asarray(a, float) for a in (position, target, up))
    z = p - t
    z /= np.linalg.norm(z) or 1.0
    x = np.cross(u, z)
    if np.linalg.norm(x) < 1e-12:  # up parallel to the view direction
        x = np.cross([1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.column_stack([x, y, z])
    tr = m.trace()
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4)
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = (s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s)
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = ((m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s)
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = ((m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4, (m[1, 0] - m[0, 1]) / s)
    return tuple(float(c) for c in q)


def ortho_frustum(cam, aspect):
    """(left, right, top, bottom) of an orthographic camera showing ``cam.height`` units high."""
    h = cam.height / 2
    return -h * aspect, h * aspect, h, -h


def zoom_bounds(cam):
    """OrbitControls keys bounding the zoom of a scene Camera (style.zoom_range): a perspective
    camera's distance to its target, an orthographic camera's zoom (start distance / distance)."""
    closest = cam.min_distance or 0.0
    farthest = math.inf if cam.max_distance is None else cam.max_distance
    start = float(np.linalg.norm(np.subtract(cam.position, cam.target)))
    return {"minDistance": closest, "maxDistance": farthest,
            "minZoom": start / farthest, "maxZoom": start / closest if closest else math.inf}


def make_controls(camera, cam):
    """The OrbitControls turning the pythreejs ``camera`` of the scene Camera ``cam``."""
    return _3.OrbitControls(controlling=camera, target=cam.target, **zoom_bounds(cam))


def make_camera(cam, aspect, children=()):
    """The pythreejs camera of a scene Camera: perspective, or orthographic (``cam.projection``)."""
    common = dict(position=cam.position, up=cam.up, near=cam.near, far=cam.far,
                  quaternion=look_at_quaternion(cam.position, cam.target, cam.up), children=children)
    if cam.projection == "orthographic":
        left, right, top, bottom = ortho_frustum(cam, aspect)
        return _3.OrthographicCamera(left=left, right=right, top=top, bottom=bottom, **common)
    return _3.PerspectiveCamera(fov=cam.fov, aspect=aspect, **common)


class SharedCamera:
    """One camera and one set of orbit controls for every cell of a linked grid.

    Every cell's Renderer uses these same two models, so the browser moves one
    three.js camera and every renderer view redraws on the controls' change
    events: turning one cell turns all, while the mouse moves, with no link
    and no kernel. The camera is in no three.js scene (the renderer then
    updates its matrices itself); each cell has its own head light in its
    scene, on a rig placed like the camera by ``jsdlink`` of its position and quaternion.
    One camera has one aspect ratio: linked cells share a width:height ratio
    (:class:`igltut.viewer.subplot.Subplot` checks it).
    """

    def __init__(self, cam, width, height):
        self.size = (int(width), int(height))
        self.camera = make_camera(cam, width / height)
        self.controls = make_controls(self.camera, cam)
        self.lights = []  # the cells' head-light rigs (Object3D following the camera)
        # re-aim once the target has arrived (see SceneView)
        self.controls.exec_three_obj_method("update")

    @property
    def aspect(self):
        return self.size[0] / self.size[1]
