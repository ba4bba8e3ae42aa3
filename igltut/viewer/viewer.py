"""The Viewer: a scene model drawn by the pythreejs backend, with meshplot's methods.

Display convention (like matplotlib's inline figures)
-----------------------------------------------------
- ``plot(...)`` and the first ``subplot(...)`` of a cell show their view
  when the cell has finished running, with everything added to it by then:
  ``p = plot(v, f); p.add_lines(...)`` shows one view with its lines. A view
  shown explicitly (``p`` as the cell's last line, or ``display(p)``) is
  shown at that point instead, and not a second time at the end of the cell.
- The output carries the widget view, a deterministic ``text/plain``
  summary (:meth:`Viewer.summary`: objects, sizes, colour ranges), which is
  what nbval compares, and, depending on :mod:`igltut.viewer.config`, a
  self-contained ``text/html`` fallback for front ends without the widget
  extension.
- A stored output is never rewritten afterwards: what later cells change
  (``update_object``, ``add_*``) reaches the live widget, not the text of the
  earlier output. (nbval cannot replay display updates, so a summary that
  changed in place could never be checked.) Shown again in a later cell, a
  view displays again: another view of the same widgets.
- Outside IPython (a plain script, the tests) nothing is displayed; the view
  is built all the same, and ``repr(viewer)`` is the summary.
"""

import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Optional

import numpy as np
from numpy.typing import ArrayLike

from . import options as opts
from .options import Options, Unpack
from .scene import Camera, Scene
from .widget import Owned, SceneView

if TYPE_CHECKING:  # for the annotations only: ipywidgets loads on first use
    import ipywidgets


def _shell():
    """The running IPython shell, or None (plain Python)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython ships with ipywidgets
        return None
    return get_ipython()


def _merge(shading, options, name="shading"):
    """``shading`` (the dict argument called ``name``) updated by the keyword ``options``, checked."""
    merged = opts.check(shading, name)
    merged.update(opts.check(options, "options"))
    return merged


def _tet_faces(T):
    """The four triangles of each tetrahedron (m, 4) -> (4m, 3), each seen from outside when
    the tetrahedron is positively oriented."""
    T = np.asarray(T)
    return T[:, [[1, 0, 2], [0, 1, 3], [1, 2, 3], [2, 0, 3]]].reshape(-1, 3)


def _no_parent(obj):
    if obj is not None:
        raise TypeError("obj= (meshplot's parent object, used inside meshplot for bounding boxes) "
                        "is not supported: add the object on its own (it gets its own id), or use "
                        "shading={'bbox': True} for a mesh's bounding box")


def _html_path(filename):
    if not isinstance(filename, (str, Path)) or str(filename) == "":
        raise ValueError(f"save() needs a file name, e.g. save('view.html'); got {filename!r}")
    path = Path(filename)
    return filename if path.suffix else path.with_name(path.name + ".html")


_cell = [0]          # serial number of the cell being run (IPython's pre_execute)
_pending: list = []  # views to show when the current cell ends, in creation order
_hooked: list = []   # the shells whose events call _cell_started / _cell_finished


def _cell_started():
    _cell[0] += 1


def _cell_finished():
    while _pending:
        view = _pending.pop(0)
        if view._shown_in != _cell[0]:
            view._display_now()


def _hook(ip):
    if ip not in _hooked:
        ip.events.register("pre_execute", _cell_started)
        ip.events.register("post_execute", _cell_finished)
        _hooked.append(ip)
        _cell[0] += 1  # the cell running now is a new one


def _show_widget(widget):
    from IPython.display import display
    if _shell() is not None:
        display(widget)


class _Displayed:
    """Shared display logic (see the module docstring)."""

    _shown_in = None     # the cell whose output shows this view, if any

    def _export(self):
        """(scenes, grid, link_cameras) for :mod:`igltut.viewer.html`."""
        raise NotImplementedError

    def _bundle(self):
        from . import html
        bundle = {"text/plain": self.summary(),
                  "application/vnd.jupyter.widget-view+json": {
                      "version_major": 2, "version_minor": 0, "model_id": self.widget.model_id}}
        scenes, grid, link = self._export()
        bundle.update(html.mimebundle(scenes, grid=grid, link_cameras=link))
        return bundle

    def _repr_mimebundle_(self, include=None, exclude=None):
        return self._bundle()

    def __repr__(self):
        return self.summary()

    def _ipython_display_(self):
        ip = _shell()
        if ip is not None:
            _hook(ip)
            if self._shown_in == _cell[0]:
                return  # already shown in this cell
        self._display_now()

    def _display_now(self):
        from IPython.display import display
        display(self._bundle(), raw=True)
        self._shown_in = _cell[0]
        if self in _pending:
            _pending.remove(self)

    def show(self):
        """Show the view in this cell's output once the cell has finished (what plot() does).

        Outside IPython this does nothing.
        """
        ip = _shell()
        if ip is None:
            return
        _hook(ip)
        if self._shown_in != _cell[0] and self not in _pending:
            _pending.append(self)

    def _fresh(self):
        """True until the cell that showed the view has finished (the user cannot have turned it yet)."""
        return self._shown_in is None or self._shown_in == _cell[0]


class Viewer(_Displayed):
    """One 3-D view: meshes, lines and points, drawn with pythreejs.

    Parameters
    ----------
    settings : dict, optional
        View options (``width``, ``height``, ``background``, ``colorbar``,
        ``title``, ``fov``, ``camera``); see :func:`igltut.viewer.options.describe`.
    **options
        The same, as keywords.

    The camera frames the objects added until the end of the cell that first
    shows the view, with near and far planes from the scene's size; afterwards
    it stays where the user turned it (updates never move it), unless :meth:`set_camera` or
    :meth:`frame` is called. ``viewer.widget`` is the ipywidgets container
    (renderer plus colorbar), ``viewer.scene`` the scene model.
    """

    def __init__(self, settings: Optional[Options] = None, **options: Unpack[Options]) -> None:
        merged = _merge(settings, options, "settings")
        self.scene = Scene(**{k: v for k, v in merged.items() if opts.VIEW in opts.OPTIONS[k].scopes})
        self._built = None          # the SceneView, built on first use of .widget
        self._camera_fixed = False  # set_camera() called: adding objects keeps the camera
        self._on_structure: list = []  # callbacks after add/remove/reset (the subplot grid listens)
        self._players: list = []       # frame players shown below the view (add_animation)
        self._box = None
        self._clicks: list = []        # on_click callbacks
        self._click_event: str | None = None    # their DOM event, once set
        self._readout = False       # hover_readout() asked for
        self.last_pick = None       # the scene.Pick of the last click (its .oid says which mesh)
        self._owned = Owned()       # widgets made here (players, the box): closed by close()

    @property
    def _view(self):
        """The pythreejs widgets, built on first use, so that they start with the final camera."""
        if self._built is None:
            self._built = SceneView(self.scene)
            self._connect_picking()
        return self._built

    def _connect_picking(self):
        view = self._built
        if view is None:
            return
        if self._click_event is not None:
            view.enable_picking(self._clicked, event=self._click_event)
        if self._readout:
            view.enable_readout()

    @property
    def widget(self) -> "ipywidgets.Widget":
        """The ipywidgets container: renderer and colorbar, with any frame players below."""
        if not self._players:
            return self._view.widget
        if self._box is None or self._box.children[1:] != tuple(self._players):
            import ipywidgets
            view = self._view.widget
            with self._owned.collect():
                self._box = ipywidgets.VBox([view, *self._players])
        return self._box

    @property
    def renderer(self) -> "ipywidgets.DOMWidget":
        return self._view.renderer

    def summary(self) -> str:
        """Deterministic one-line text of what the view shows (see Scene.summary)."""
        return self.scene.summary()

    # -- adding ----------------------------------------------------------------
    def _added(self, oid):
        if self._built is not None:
            self._built.add(oid)
        self._reframe()
        self._structure_changed()
        return oid

    def _reframe(self):
        if not self._camera_fixed and self._fresh():
            cam = self.scene.frame_camera()
            if self._built is not None:
                self._built.set_camera(cam)

    def _structure_changed(self):
        for callback in self._on_structure:
            callback(self)

    def add_mesh(self, v: ArrayLike, f: ArrayLike | None = None, c: Any = None, uv: ArrayLike | None = None,
                 n: ArrayLike | None = None, shading: Optional[Options] = None, texture_data: ArrayLike | None = None,
                 **options: Unpack[Options]) -> int:
        """Add a triangle mesh; return its integer id.

        Parameters
        ----------
        v : (n, 3) float vertex positions ((n, 2) gets z = 0)
        f : (m, 3) int triangles; None draws the vertices as points, (m, 2) as edges
        c : colour: None (option ``color``), one colour (name, '#rrggbb', RGB triple),
            (n,) or (m,) scalars (pseudocolour through ``colormap``, range
            ``normalize``, NaN/inf in ``nan_color``), or (n, 3) / (m, 3) RGB.
            When n == m, ``color_location`` says which ('auto' means per vertex).
        uv : (n, 2) float texture coordinates: they show ``texture_data``, or a
            checkerboard without it, when c is None
        n : (n, 3) float vertex normals (shipped as given; else computed in the browser),
            or (m, 3, 3) corner normals (the corners are then drawn apart; use ``flat=False``)
        shading : dict of options (meshplot's name), merged with ``**options``
        texture_data : an image for ``uv``: (h, w), (h, w, 3) or (h, w, 4), floats
            in 0..1 or integers in 0..255, row 0 at the top (as ``imread`` gives)

        ``f`` with four columns (tetrahedra) draws the four faces of each.
        """
        if f is None:
            return self.add_points(v, c=c, shading=shading, **options)
        if np.ndim(f) == 2 and np.shape(f)[1] == 2:
            return self.add_edges(v, f, c=c, shading=shading, **options)
        if np.ndim(f) == 2 and np.shape(f)[1] == 4:
            f = _tet_faces(f)
        return self._added(self.scene.add_mesh(v, f, c=c, uv=uv, n=n, shading=_merge(shading, options),
                                               texture_data=texture_data))

    def add_lines(self, beginning: ArrayLike, ending: ArrayLike, shading: Optional[Options] = None, c: Any = None,
                  obj: Any = None, **options: Unpack[Options]) -> int:
        """Add segments from ``beginning[i]`` to ``ending[i]`` ((k, 3) each); return the id.

        c : one colour, (k,) scalars or (k, 3) RGB per segment; None: option ``line_color``.
        """
        _no_parent(obj)
        return self._added(self.scene.add_lines(beginning, ending, c=c, shading=_merge(shading, options)))

    def add_edges(self, vertices: ArrayLike, edges: ArrayLike, shading: Optional[Options] = None, c: Any = None,
                  obj: Any = None, **options: Unpack[Options]) -> int:
        """Add edges (k, 2) int between rows of ``vertices`` (n, 3); return the id."""
        _no_parent(obj)
        return self._added(self.scene.add_edges(vertices, edges, c=c, shading=_merge(shading, options)))

    def add_points(self, points: ArrayLike, c: Any = None, shading: Optional[Options] = None, obj: Any = None,
                   **options: Unpack[Options]) -> int:
        """Add points (k, 3); ``c`` one colour, (k,) scalars or (k, 3) RGB; return the id.

        Size: option ``point_size`` in scene units (None: 1% of the scene's diagonal);
        shape: ``point_shape`` ('square' or 'circle'). One point may be given as (3,) or (2,).
        """
        _no_parent(obj)
        if np.ndim(points) == 1 and np.shape(points)[0] in (2, 3):
            points = np.reshape(points, (1, -1))
        return self._added(self.scene.add_points(points, c=c, shading=_merge(shading, options)))

    def add_text(self, positions: ArrayLike, labels: Sequence[Any], shading: Optional[Options] = None,
                 **options: Unpack[Options]) -> int:
        """Add text labels, ``labels[i]`` at the 3-D point ``positions[i]``; return the id.

        positions : (k, 3) float ((k, 2) gets z = 0)
        labels : k strings (numbers are written with ``str``)
        Options ``text_color`` (a colour) and ``text_size`` (CSS pixels).

        Each label is page text (a DOM element, selectable and readable by a
        screen reader or a test), centred on its point and drawn over the 3-D
        view, so a surface in front does not hide it; it follows the camera in
        the browser, without the kernel, in the live view and in the saved
        page. Labels are shown as text, never as HTML: ``"<b>"`` is shown as
        those three characters. Meant for tens to a few thousand labels.
        ``update_object(oid, vertices=...)`` moves them.
        """
        return self._added(self.scene.add_text(positions, labels, shading=_merge(shading, options)))

    # -- changing ----------------------------------------------------------------
    def update_object(self, oid: int = 0, vertices: ArrayLike | None = None, colors: Any = None,
                      faces: ArrayLike | None = None) -> None:
        """Replace an object's vertices, colours and/or faces; the camera stays where it is.

        Only the changed buffers travel to the browser (positions float32,
        scalar colours one byte each); normals are recomputed there, the
        wireframe follows, the colorbar follows a new scalar range. Works for
        meshes, lines (``faces`` = segments) and points alike. ``side='auto'``
        keeps the side it drew through vertex-only updates (a slider's frames)
        and decides it again when ``faces=`` is given (igltut.viewer.style, "Sides").
        """
        changed = self.scene.update_object(oid, vertices=vertices, colors=colors, faces=faces)
        if self._built is not None:
            self._built.update(int(oid), changed)
        return None

    def remove_object(self, oid: int) -> None:
        """Remove object ``oid`` (ValueError naming the existing ids if there is none)."""
        self.scene.remove_object(oid)
        if self._built is not None:
            self._built.remove(int(oid))
        self._structure_changed()

    def reset(self) -> None:
        """Remove every object; ids start again at 0."""
        self.scene.reset()
        if self._built is not None:
            self._built.clear()
        self._structure_changed()

    def add_animation(self, vertices: Sequence[ArrayLike] | None = None, colors: Sequence[Any] | None = None,
                      oid: int = 0, *, frames: dict[int, dict[str, Sequence[Any]]] | None = None
                      ) -> "ipywidgets.Widget":
        """Precomputed frames, switched in the browser by one slider and a play button.

        Parameters
        ----------
        vertices : list of (n, 3) float arrays, one per frame, or None
        colors : list of colour arguments (as ``c=``), one per frame, or None.
            Scalar frames share one colour range (``normalize``, else the min
            and max over all frames), so the colorbar holds for every frame.
        oid : the object to animate (default 0, the first mesh)
        frames : dict, optional (instead of the three above)
            Several objects moving together under one slider, e.g. a mesh and
            its skeleton: ``{oid: {"vertices": [...], "colors": [...]}, ...}``
            (either key may be left out); every list has the same number of
            frames. Frames of lines made by ``add_lines`` may be ``(beginning,
            ending)`` pairs.

        All frames travel to the browser once, as raw bytes (positions as
        uint16 steps of their range, decoded to float32 there, within
        1/131070 of the extent; two bytes per scalar: its code and NaN flag); moving the slider then needs no
        kernel, so it also works in a notebook reopened later and in the
        exported HTML. The objects show frame 0. Returns the player widget
        (``.slider``, ``.play``); shown below the view, or in the current
        cell's output when the view was shown in an earlier cell.
        """
        from .animation import frame_player

        frames = _frames_argument(vertices, colors, oid, frames)
        anims = _add_animations(self.scene, frames, grid=False)
        targets, meshes, others = _player_frames(self, anims)
        with self._owned.collect():
            player = frame_player(targets, geometry=meshes, others=others, description="frame")
        self._attach_player(player)
        return player

    def _attach_player(self, player):
        if self._shown_in is not None and not self._fresh():
            _show_widget(player)   # the view is in an earlier cell's output
        else:
            self._players.append(player)

    # -- picking ---------------------------------------------------------------------
    def on_click(self, callback: Callable[..., Any], remove: bool = False, event: str = "dblclick",
                 readout: bool = True) -> None:
        """Call ``callback(vertex=, face=, point=)`` when the user clicks a mesh of the view.

        Parameters
        ----------
        callback : callable taking the keywords ``vertex`` (int: the corner of the
            picked face nearest to the point), ``face`` (int: the picked triangle,
            a row of the mesh's faces) and ``point`` ((3,) float: the surface point
            under the mouse, in the mesh's coordinates).
        remove : True removes ``callback`` instead (as ipywidgets' ``Button.on_click``).
        event : "dblclick" (default: a plain click also ends every drag that turns
            the view) or "click".
        readout : also show the scalar value under the pointer next to the
            colorbar (:meth:`hover_readout`).

        The pick is made in the browser by pythreejs' Picker (a ray from the
        camera through the mouse, against the meshes' triangles; lines, points
        and wireframes are not picked) and handled in the kernel, so the
        callback runs while the kernel is idle: a view in a notebook whose
        kernel is gone, or a saved HTML page, does not pick. ``last_pick``
        holds the last pick with the id of the mesh hit (``.oid``). In a
        linked grid, each cell has its own ``on_click``.
        """
        if event not in ("click", "dblclick"):
            raise ValueError(f"event must be 'click' or 'dblclick', got {event!r}")
        if not callable(callback):
            raise TypeError(f"callback must be callable, got {type(callback).__name__}")
        if remove:
            if callback in self._clicks:
                self._clicks.remove(callback)
            return
        self._clicks.append(callback)
        self._click_event = event
        self._readout = self._readout or bool(readout)
        self._connect_picking()

    def hover_readout(self) -> None:
        """Show the scalar value under the mouse pointer beside the colorbar, updated as it moves.

        Per-vertex scalars are interpolated linearly across the face (as the
        colours are); per-face scalars are the face's value. Empty off the
        meshes; hidden with the colorbar. Like picking, it needs the kernel.
        """
        self._readout = True
        self._connect_picking()

    def _clicked(self, oid, face, point):
        pick = self.scene.pick(oid, face, point)
        if pick is None:
            return
        self.last_pick = pick
        for callback in list(self._clicks):
            callback(vertex=pick.vertex, face=pick.face, point=pick.point)

    def close(self) -> None:
        """Release every widget of the view: renderer, buffers, textures, colorbar, frame players.

        Each is closed with ``ipywidgets.Widget.close()`` (its comm closes and
        it leaves ipywidgets' registry), so a loop that plots and closes keeps
        the number of live widgets and the memory flat. The scene stays:
        ``save``, ``to_html`` and ``summary`` still work, and showing the view
        again builds new widgets. Outputs that showed it go blank.
        """
        if self in _pending:
            _pending.remove(self)
        self._owned.close()
        self._players, self._box = [], None
        if self._built is not None:
            self._built.close()
            self._built = None

    # -- camera --------------------------------------------------------------------
    def set_camera(self, position: ArrayLike | None = None, target: ArrayLike | None = None,
                   up: ArrayLike | None = None) -> Camera:
        """Set the view from code: camera ``position``, the ``target`` it looks at and its ``up``.

        Each (3,) float; None keeps the current value. Near and far follow the
        scene's size. Later additions keep this camera. Returns the Camera.
        Note: the orbit axis of the mouse controls is the ``up`` the view was created with.
        """
        cam = self.scene.set_camera(position, target, up)
        if self._built is not None:
            self._built.set_camera(cam)
        self._camera_fixed = True
        return cam

    def frame(self) -> Camera:
        """Move the camera to frame every object again; return the Camera."""
        cam = self.scene.frame_camera()
        if self._built is not None:
            self._built.set_camera(cam)
        return cam

    def get_camera(self) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]:
        """(position, target, up) of the camera as the browser last reported them."""
        return self._view.camera_state()

    # -- output ---------------------------------------------------------------------
    def _export(self):
        return [self.scene], (1, 1), False

    def save(self, filename: str | os.PathLike = "") -> Path:
        """Write the view as one self-contained offline HTML file (see igltut.viewer.html); return its path.

        A name without a suffix gets ``.html`` (as meshplot's ``save``).
        """
        from . import html
        scenes, grid, link = self._export()
        return html.save(_html_path(filename), scenes, grid=grid, link_cameras=link)

    def to_html(self, imports: bool = True, html_frame: bool = True) -> str:
        """The view as HTML text (meshplot's call).

        ``html_frame=True``: a whole page (what :meth:`save` writes).
        ``html_frame=False``: a ``<div>`` to put in a page of your own; with
        ``imports=True`` it carries the viewer's code (three.js and
        igltut-view.js, about 600 kB), with ``imports=False`` it expects an
        earlier fragment of the same page to have carried it (as meshplot).
        """
        from . import html
        scenes, grid, link = self._export()
        return html.fragment(scenes, grid=grid, link_cameras=link, imports=imports, html_frame=html_frame)

    def screenshot(self, path: str | os.PathLike) -> Path:
        """Write a PNG of the view (headless Chromium; see igltut.viewer.html)."""
        from . import html
        scenes, grid, link = self._export()
        return html.screenshot(path, scenes, grid=grid, link_cameras=link)


def _frames_argument(vertices, colors, oid, frames):
    """The {oid: {"vertices": ..., "colors": ...}} form of add_animation's arguments."""
    if frames is None:
        return {oid: {"vertices": vertices, "colors": colors}}
    if vertices is not None or colors is not None:
        raise ValueError("add_animation takes either vertices=/colors=/oid= or frames=, not both")
    if not isinstance(frames, dict) or not frames:
        raise ValueError('frames must be a non-empty dict {oid: {"vertices": [...], "colors": [...]}}')
    out = {}
    for key, spec in frames.items():
        if not isinstance(spec, dict) or not set(spec) <= {"vertices", "colors"} or not spec:
            raise ValueError(f'frames[{key!r}] must be a dict with "vertices" and/or "colors", got {spec!r}'
                             if not isinstance(spec, dict) else
                             f'frames[{key!r}] may only have the keys "vertices" and "colors", got {sorted(spec)}')
        out[key] = {"vertices": spec.get("vertices"), "colors": spec.get("colors")}
    return out


def _add_animations(scene, frames, grid):
    """Attach every object's frames to ``scene`` (checked first: all or nothing); return [(oid, Animation)]."""
    for oid in frames:
        scene.get(oid)   # every id exists before anything changes
    anims = []
    saved = {int(oid): (scene.objects[int(oid)].vertices, scene.objects[int(oid)].color,
                        scene.animations.get(int(oid))) for oid in frames}
    try:
        for oid, spec in frames.items():
            anims.append((int(oid), scene.add_animation(vertices=spec["vertices"], colors=spec["colors"],
                                                        oid=oid, grid=grid)))
        counts = {a.frames for _, a in anims}
        if len(counts) != 1:
            raise ValueError(f"every animated object needs the same number of frames, got "
                             f"{ {oid: a.frames for oid, a in anims} }")
    except Exception:
        for oid, (V, color, old) in saved.items():   # leave the scene as it was
            scene.objects[oid].vertices, scene.objects[oid].color = V, color
            if old is None:
                scene.animations.pop(oid, None)
            else:
                scene.animations[oid] = old
        raise
    return anims


def _player_frames(viewer, anims):
    """(attribute -> frames, mesh geometries, other geometries) of a Viewer's drawn objects."""
    from dataclasses import replace

    from .widget import object_arrays

    view = viewer._view
    targets, meshes, others = {}, [], []
    for oid, anim in anims:
        obj = viewer.scene.objects[oid]
        view.update(oid, {"vertices", "colors"})     # the object now shows frame 0
        drawn = view.drawn[oid]
        names = (["position"] if anim.vertices is not None else []) + \
            ([n for n in ("uv", "color") if n in drawn.attrs] if anim.colors is not None else [])
        drawn = view.own(oid, names)   # the player rewrites them: buffers no other view shares
        for n in names:
            targets[drawn.attrs[n]] = []
        for k in range(anim.frames):
            frame_obj = replace(obj, **({"vertices": anim.vertices[k]} if anim.vertices else {}),
                                **({"color": anim.colors[k]} if anim.colors else {}))
            arrays = object_arrays(frame_obj)
            for n in names:
                targets[drawn.attrs[n]].append(arrays[n])
        (meshes if obj.kind == "mesh" else others).append(drawn.geometry)
    return targets, meshes, others
