"""Notebook cell sources for the browser tests that use pythreejs directly.

The first cell (SETUP) defines small helpers inside the kernel: ``ellipsoid()``
(a UV ellipsoid, stretched along x so that its silhouette shows how it is
turned), ``viridis(values)``, ``view(...)`` (a Renderer with a lit mesh, optional
line segments and orbit controls) and ``big_grid(n)`` (a deterministic height
field of 2 (n-1)^2 faces).
"""

SETUP = r'''
import numpy as np
import pythreejs as p3
import ipywidgets as widgets
from matplotlib import colormaps

def ellipsoid(n=40, stretch=(1.6, 1.0, 0.8)):
    t, p = np.meshgrid(np.linspace(0, np.pi, n), np.linspace(0, 2 * np.pi, 2 * n), indexing="ij")
    v = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(2 * n - 1), indexing="ij")
    a = (i * 2 * n + j).ravel(); b = a + 1; c = a + 2 * n; d = c + 1
    f = np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)])
    normals = v / np.asarray(stretch)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return (v * np.asarray(stretch)).astype(np.float32), f.astype(np.uint32), normals.astype(np.float32)

def viridis(values, cmap="viridis"):
    values = np.asarray(values, dtype=float)
    lo, hi = np.nanmin(values), np.nanmax(values)
    return colormaps[cmap]((values - lo) / (hi - lo))[:, :3].astype(np.float32)

def geometry(v, f, normals, colors=None):
    attrs = dict(position=p3.BufferAttribute(v, normalized=False),
                 index=p3.BufferAttribute(f.ravel(), normalized=False),
                 normal=p3.BufferAttribute(normals, normalized=False))
    if colors is not None:
        attrs["color"] = p3.BufferAttribute(np.asarray(colors, dtype=np.float32), normalized=False)
    return p3.BufferGeometry(attributes=attrs)

def view(v=None, f=None, normals=None, colors=None, color="#d0d0d0", lines=(), width=280,
         height=240, camera=None, light=True, background="#ffffff", mesh=True):
    children = []
    if mesh:
        geom = geometry(v, f, normals, colors)
        kw = dict(vertexColors="VertexColors") if colors is not None else dict(color=color)
        mat = (p3.MeshLambertMaterial if light else p3.MeshBasicMaterial)(side="DoubleSide", **kw)
        children.append(p3.Mesh(geom, mat))
    for segs, col in lines:
        lg = p3.BufferGeometry(attributes=dict(position=p3.BufferAttribute(np.asarray(segs, np.float32), normalized=False)))
        children.append(p3.LineSegments(lg, p3.LineBasicMaterial(color=col, linewidth=2)))
    if camera is None:
        camera = p3.PerspectiveCamera(position=[0.0, -1.2, 4.2], up=[0, 0, 1], fov=40,
                                      aspect=width / height, quaternion=look_at([0.0, -1.2, 4.2]))
    if light:
        children += [p3.AmbientLight(intensity=0.45),
                     # Explicit target and shadow: pythreejs 2.4.2 under ipywidgets 8 logs
                     # "Error setting state: t.on is not a function" for a DirectionalLight
                     # that lets three.js create them.
                     p3.DirectionalLight(position=[3, -5, 6], intensity=0.6, target=p3.Object3D(),
                                         shadow=p3.DirectionalLightShadow(camera=p3.OrthographicCamera()))]
    scene = p3.Scene(children=children + [camera], background=background)
    controls = p3.OrbitControls(controlling=camera)
    return p3.Renderer(camera=camera, scene=scene, controls=[controls], width=width, height=height)

def look_at(position, target=(0, 0, 0), up=(0, 0, 1)):
    """three.js quaternion (x, y, z, w) of a camera at ``position`` looking at ``target``.
    Given explicitly so that the camera model and the three.js camera agree from the
    start (linked cameras copy the model's quaternion)."""
    z = np.subtract(position, target); z = z / np.linalg.norm(z)
    x = np.cross(up, z); x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.column_stack([x, y, z])
    w = np.sqrt(max(1 + m[0, 0] + m[1, 1] + m[2, 2], 1e-12)) / 2
    return (float((m[2, 1] - m[1, 2]) / (4 * w)), float((m[0, 2] - m[2, 0]) / (4 * w)),
            float((m[1, 0] - m[0, 1]) / (4 * w)), float(w))

def big_grid(n):
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n))
    z = 0.15 * np.sin(6 * x) * np.cos(5 * y)
    v = np.stack([x, y, z], -1).reshape(-1, 3).astype(np.float32)
    gx, gy = np.gradient(z, 2 / (n - 1))
    normals = np.stack([-gy, -gx, np.ones_like(z)], -1).reshape(-1, 3)
    normals = (normals / np.linalg.norm(normals, axis=1, keepdims=True)).astype(np.float32)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (i * n + j).ravel(); b = a + 1; c = a + n; d = c + 1
    f = np.concatenate([np.stack([a, b, c], 1), np.stack([b, d, c], 1)]).astype(np.uint32)
    return v, f, normals, z.ravel()

V, F, N = ellipsoid()
print("setup", V.shape, F.shape)
'''

# A pseudocoloured mesh with red and green line overlays (like principal directions).
PSEUDOCOLOUR = r'''
k = np.arange(0, len(V), 37)
red = np.stack([V[k] * 1.02, V[k] * 1.02 + np.array([0.25, 0, 0], np.float32)], 1).reshape(-1, 3)
green = np.stack([V[k] * 1.02, V[k] * 1.02 + np.array([0, 0, 0.25], np.float32)], 1).reshape(-1, 3)
pseudo = view(V, F, N, colors=viridis(V[:, 2] + 0.3 * V[:, 0]), lines=[(red, "#ff0000"), (green, "#00ff00")])
pseudo
'''

# A 1 x 4 strip of views, each coloured by its own field.
STRIP = r'''
fields = [V[:, 0], V[:, 1], V[:, 2], V[:, 0] * V[:, 1]]
strip = widgets.HBox([view(V, F, N, colors=viridis(c), width=200, height=180) for c in fields])
strip
'''

# A 2 x 2 grid.
GRID = r'''
grid = widgets.VBox([widgets.HBox([view(V, F, N, colors=viridis(V[:, a] + b), width=200, height=180)
                                    for b in (0.0, 1.0)]) for a in (0, 2)])
grid
'''

# A slider that recolours a view through the kernel.
SLIDER = r'''
slider_view = view(V, F, N, colors=viridis(V[:, 0]))
slider_mesh = slider_view.scene.children[0]
slider = widgets.IntSlider(value=0, min=0, max=8, description="step")
def on_step(change):
    phase = change["new"] * 0.8
    slider_mesh.geometry.attributes["color"].array = viridis(np.sin(3 * V[:, 0] + phase) + V[:, 2])
slider.observe(on_step, names="value")
widgets.VBox([slider, slider_view])
'''

# Two views whose cameras are linked in the browser (jslink, no kernel), as
# igltut's linked subplot does. (Sharing one camera object between two
# Renderers does not work in pythreejs 2.4.2: the dragged view does not redraw.)
LINKED = r'''
pair = [view(V, F, N, colors=viridis(V[:, 2]), width=200, height=180),
        view(V, F, N, colors=viridis(V[:, 0]), width=200, height=180)]
links = [widgets.jslink((pair[0].camera, name), (pair[1].camera, name))
         for name in ("position", "quaternion", "up")]
widgets.HBox(pair)
'''

# Broken on purpose: the pixel checks must catch these.
FLAT = r'''
view(V, F, N, color="#3070e0")
'''

NAN_COLOURS = r'''
view(V, F, N, colors=np.full((len(V), 3), np.nan, np.float32))
'''

BLANK = r'''
view(mesh=False, light=False)
'''

UNLIT = r'''
view(V, F, N, colors=viridis(V[:, 2]), light=False)
'''

MANY = r'''
many = widgets.GridBox([view(V, F, N, colors=viridis(V[:, i % 3]), width=150, height=130) for i in range(12)],
                       layout=widgets.Layout(grid_template_columns="repeat(6, 160px)"))
many
'''

LARGE = r'''
import time
n = {n}
t0 = time.perf_counter()
BV, BF, BN, BZ = big_grid(n)
eye = [0.0, -1.9, 1.9]
cam = p3.PerspectiveCamera(position=eye, up=[0, 0, 1], fov=40, aspect=480 / 400, quaternion=look_at(eye))
big = view(BV, BF, BN, colors=viridis(BZ), width=480, height=400, camera=cam)
print(f"{{len(BV)}} vertices, {{len(BF)}} faces")
big
'''
