"""The Viewer: a scene model drawn by the pythreejs backend, with meshplot's methods.

Display convention (notebooks checked by nbval)
-----------------------------------------------
- ``plot(...)`` and the first ``subplot(...)`` display the view at once (as
  meshplot does) and return the Viewer / Subplot. The displayed output holds
  the widget view and a ``text/plain`` summary (``Viewer.summary()``).
- The returned object's own display is a no-op in the cell that already
  showed it, so ``plot(v, f)`` as the last line of a cell shows ONE view and
  ONE summary, exactly like ``p = plot(v, f)``. Shown in a later cell (``p``
  or ``display(p)``) it displays again: another view of the same widgets.
- Structural changes (``add_*``, ``remove_object``, ``reset``, later
  ``subplot(..., data=d)`` calls) refresh that first output in place, so the
  stored ``text/plain`` always lists everything the view shows. Data updates
  (``update_object``, e.g. from an ``interact`` slider) patch the widgets only
  and leave the stored text alone (they change no structure).
- Outside IPython (a plain script, the tests) nothing is displayed; the view
  is built all the same, and ``repr(viewer)`` is the summary.
"""

from . import options as opts
from .scene import Scene
from .widget import SceneView, link_cameras


def _shell():
    """The running IPython shell, or None (plain Python)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython ships with ipywidgets
        return None
    return get_ipython()


def _merge(shading, options):
    if shading is not None and not isinstance(shading, dict):
        raise TypeError(f"shading must be a dict of options, got {type(shading).__name__}")
    merged = dict(shading or {})
    merged.update(options)
    opts.check_names(merged)
    return merged


class _Displayed:
    """Shared display logic (see the module docstring)."""

    _handle = None
    _shown_in = None

    def _bundle(self):
        return {"text/plain": self.summary(),
                "application/vnd.jupyter.widget-view+json": {
                    "version_major": 2, "version_minor": 0, "model_id": self.widget.model_id}}

    def _repr_mimebundle_(self, include=None, exclude=None):
        return self._bundle()

    def __repr__(self):
        return self.summary()

    def _ipython_display_(self):
        ip = _shell()
        if ip is not None and self._handle is not None and self._shown_in == ip.execution_count:
            return  # plot() already showed it in this cell
        from IPython.display import display
        display(self._bundle(), raw=True)

    def show(self):
        """Display the view now (what plot() does); return the display handle, or None outside IPython."""
        ip = _shell()
        if ip is None:
            return None
        from IPython.display import display
        self._handle = display(self._bundle(), raw=True, display_id=True)
        self._shown_in = ip.execution_count
        return self._handle

    def _fresh(self):
        """True until the cell that showed the view has finished (the user cannot have turned it yet)."""
        if self._handle is None:
            return True
        ip = _shell()
        return ip is not None and self._shown_in == ip.execution_count

    def _refresh_display(self):
        if self._handle is not None:
            self._handle.update(self._bundle(), raw=True)


class Viewer(_Displayed):
    """One 3-D view: meshes, lines and points, drawn with pythreejs.

    Parameters
    ----------
    settings : dict, optional
        View options (``width``, ``height``, ``background``, ``colorbar``,
        ``title``, ``fov``); see :func:`igltut.viewer.options.describe`.
    **options
        The same, as keywords.

    The camera frames the objects added until the end of the cell that first
    shows the view, with near and far planes from the scene's size; afterwards
    it stays where the user turned it (updates never move it), unless :meth:`set_camera` or
    :meth:`frame` is called. ``viewer.widget`` is the ipywidgets container
    (renderer plus colorbar), ``viewer.scene`` the scene model.
    """

    def __init__(self, settings=None, **options):
        merged = _merge(settings, options)
        self.scene = Scene(**{k: v for k, v in merged.items() if opts.VIEW in opts.OPTIONS[k].scopes})
        self._built = None          # the SceneView, built on first use of .widget
        self._camera_fixed = False  # set_camera() called: adding objects keeps the camera
        self._on_structure = []     # callbacks after add/remove/reset (the subplot grid listens)

    @property
    def _view(self):
        """The pythreejs widgets, built on first use, so that they start with the final camera."""
        if self._built is None:
            self._built = SceneView(self.scene)
        return self._built

    @property
    def widget(self):
        return self._view.widget

    @property
    def renderer(self):
        return self._view.renderer

    def summary(self):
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
        self._refresh_display()
        for callback in self._on_structure:
            callback(self)

    def add_mesh(self, v, f=None, c=None, uv=None, n=None, shading=None, **options):
        """Add a triangle mesh; return its integer id.

        Parameters
        ----------
        v : (n, 3) float vertex positions ((n, 2) gets z = 0)
        f : (m, 3) int triangles; None draws the vertices as points, (m, 2) as edges
        c : colour: None (option ``color``), one colour (name, '#rrggbb', RGB triple),
            (n,) or (m,) scalars (pseudocolour through ``colormap``, range
            ``normalize``, NaN/inf in ``nan_color``), or (n, 3) / (m, 3) RGB.
            When n == m, ``color_location`` says which ('auto' means per vertex).
        uv : (n, 2) float texture coordinates, drawn with a checkerboard when c is None
        n : (n, 3) float vertex normals (shipped as given; else computed in the browser)
        shading : dict of options (meshplot's name), merged with ``**options``
        """
        if f is None:
            return self.add_points(v, c=c, shading=shading, **options)
        import numpy as np
        if np.ndim(f) == 2 and np.shape(f)[1] == 2:
            return self.add_edges(v, f, c=c, shading=shading, **options)
        return self._added(self.scene.add_mesh(v, f, c=c, uv=uv, n=n, shading=_merge(shading, options)))

    def add_lines(self, beginning, ending, shading=None, c=None, **options):
        """Add segments from ``beginning[i]`` to ``ending[i]`` ((k, 3) each); return the id.

        c : one colour, (k,) scalars or (k, 3) RGB per segment; None: option ``line_color``.
        """
        return self._added(self.scene.add_lines(beginning, ending, c=c, shading=_merge(shading, options)))

    def add_edges(self, vertices, edges, shading=None, c=None, **options):
        """Add edges (k, 2) int between rows of ``vertices`` (n, 3); return the id."""
        return self._added(self.scene.add_edges(vertices, edges, c=c, shading=_merge(shading, options)))

    def add_points(self, points, c=None, shading=None, **options):
        """Add points (k, 3); ``c`` one colour, (k,) scalars or (k, 3) RGB; return the id.

        Size: option ``point_size`` in scene units (None: 1% of the scene's diagonal).
        """
        return self._added(self.scene.add_points(points, c=c, shading=_merge(shading, options)))

    # -- changing ----------------------------------------------------------------
    def update_object(self, oid=0, vertices=None, colors=None, faces=None):
        """Replace an object's vertices, colours and/or faces; the camera stays where it is.

        Only the changed buffers travel to the browser (positions float32,
        scalar colours one byte each); normals are recomputed there, the
        wireframe follows, the colorbar follows a new scalar range. Works for
        meshes, lines (``faces`` = segments) and points alike.
        """
        changed = self.scene.update_object(oid, vertices=vertices, colors=colors, faces=faces)
        if self._built is not None:
            self._built.update(int(oid), changed)
        return None

    def remove_object(self, oid):
        """Remove object ``oid`` (ValueError naming the existing ids if there is none)."""
        self.scene.remove_object(oid)
        if self._built is not None:
            self._built.remove(int(oid))
        self._structure_changed()

    def reset(self):
        """Remove every object; ids start again at 0."""
        self.scene.reset()
        if self._built is not None:
            self._built.clear()
        self._structure_changed()

    def add_animation(self, vertices=None, colors=None, oid=0):
        """Frames for object ``oid``, switched by a slider in the browser (not implemented yet)."""
        raise NotImplementedError(
            "add_animation: the in-browser frame slider is not implemented in the widget yet "
            "(the scene model supports it: viewer.scene.add_animation); use interact with "
            "update_object meanwhile")

    # -- camera --------------------------------------------------------------------
    def set_camera(self, position=None, target=None, up=None):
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

    def frame(self):
        """Move the camera to frame every object again; return the Camera."""
        cam = self.scene.frame_camera()
        if self._built is not None:
            self._built.set_camera(cam)
        return cam

    def get_camera(self):
        """(position, target, up) of the camera as the browser last reported them."""
        return self._view.camera_state()

    # -- output ---------------------------------------------------------------------
    def save(self, path):
        """Write the view as one self-contained offline HTML file (see igltut.viewer.html)."""
        from . import html
        return html.save(path, [self.scene], grid=(1, 1))

    def screenshot(self, path):
        """Write a PNG of the view (headless Chromium; see igltut.viewer.html)."""
        from . import html
        return html.screenshot(path, [self.scene], grid=(1, 1))
