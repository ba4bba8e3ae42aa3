"""A rows x cols grid of views in one widget, and the meshplot-style functions.

``plot`` draws one view, ``subplot`` fills one cell of a grid (the first call
creates and shows the grid, later calls pass it back as ``data=``), and
``interact`` is ipywidgets' own (what meshplot re-exports). See
:mod:`igltut.viewer.viewer` for the display convention.
"""

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Optional

import ipywidgets as widgets
import numpy as np
from ipywidgets import interact
from numpy.typing import ArrayLike

from .. import _validate
from . import config
from . import options as opts
from .options import Options, Unpack
from .viewer import Viewer, _Displayed, _merge
from .widget import COLORBAR_WIDTH, Owned, SceneView, SharedCamera

#: default cell size of a subplot grid (a 1 x 4 strip fits a notebook's width)
CELL_SIZE = 300
#: the largest grid: rows * cols cells at most (each cell is a WebGL view; browsers keep
#: about 16 WebGL contexts alive, and 64 views of 300 px already make a 2400 px square)
MAX_CELLS = 64


def jupyter() -> None:
    """meshplot's default mode: ``plot()`` and ``subplot()`` show their view in the notebook."""
    config.mode = "jupyter"


def offline() -> None:
    """meshplot's offline mode: nothing is shown; ``plot()`` writes each view to an HTML file."""
    config.mode = "offline"


def website() -> None:
    """meshplot's website mode: nothing is shown; ``plot()`` and ``subplot()`` return the view."""
    config.mode = "website"


def _offline_name():
    k = 1
    while Path(f"igltut-plot-{k}.html").exists():
        k += 1
    return f"igltut-plot-{k}.html"


def plot(v: ArrayLike, f: ArrayLike | None = None, c: Any = None, uv: ArrayLike | None = None,
         n: ArrayLike | None = None, shading: Optional[Options] = None, plot: Viewer | None = None,
         return_plot: bool = True, filename: str = "", texture_data: ArrayLike | None = None,
         **options: Unpack[Options]) -> Viewer | None:
    """Draw a mesh (or points if ``f`` is None, edges if ``f`` has two columns); meshplot's call.

    Parameters
    ----------
    v : (n, 3) float vertices; f : (m, 3) int faces, (k, 2) int edges, (t, 4) int tetrahedra or None
    c : colour argument (see :meth:`Viewer.add_mesh`)
    uv, n : (n, 2) texture coordinates, (n, 3) normals
    shading : dict of options, merged with ``**options`` (view options such
        as ``width`` and object options such as ``wireframe`` together)
    plot : an existing :class:`Viewer` to add to (it is not shown again)
    return_plot : return the Viewer (True, default) or None
    filename : also write the view to this HTML file (``.html`` added when it has no suffix)
    texture_data : an image shown through ``uv`` (see :meth:`Viewer.add_mesh`)

    Returns
    -------
    Viewer or None. A new view is shown when the cell ends (``igltut.jupyter()``
    mode, the default); see :mod:`igltut.viewer.config` for the offline and
    website modes.
    """
    merged = _merge(shading, options)
    if plot is None:
        viewer = Viewer(settings=merged)
        viewer.add_mesh(v, f, c=c, uv=uv, n=n, shading=merged, texture_data=texture_data)
        if config.mode == "jupyter":
            viewer.show()
    else:
        if not isinstance(plot, Viewer):
            raise TypeError(f"plot= must be a Viewer returned by plot(), got {type(plot).__name__}")
        viewer = plot
        viewer.add_mesh(v, f, c=c, uv=uv, n=n, shading=merged, texture_data=texture_data)
    if filename:
        viewer.save(filename)
    elif config.mode == "offline":
        path = viewer.save(_offline_name())
        print(f"igltut: the view is in {path}")
    return viewer if return_plot or config.mode == "website" else None


def _grid_shape(s):
    try:
        rows, cols, index = (int(x) for x in s)
    except (TypeError, ValueError):
        raise ValueError(f"s must be [rows, cols, index], got {s!r}") from None
    _check_grid(rows, cols, f"s = {list(s)!r}")
    return rows, cols, index


def _check_grid(rows, cols, what):
    if rows < 1 or cols < 1:
        raise ValueError(f"{what}: the grid needs at least 1 row and 1 column")
    if rows * cols > MAX_CELLS:
        raise ValueError(f"{what}: a {rows}x{cols} grid has {rows * cols} cells; at most "
                         f"{MAX_CELLS} are allowed (igltut.viewer.subplot.MAX_CELLS): split it "
                         "into several grids")


def subplot(v: ArrayLike, f: ArrayLike | None = None, c: Any = None, uv: ArrayLike | None = None,
            n: ArrayLike | None = None, shading: Optional[Options] = None, s: Sequence[int] = (1, 1, 0),
            data: "Subplot | None" = None, link: bool = False, texture_data: ArrayLike | None = None,
            **options: Unpack[Options]) -> "Subplot":
    """Draw a mesh in cell ``index`` of a ``rows x cols`` grid; meshplot's call.

    ``s = [rows, cols, index]``, index counted row by row from 0. The first
    call (``data=None``) creates the grid, shows it and returns it; later
    calls pass it as ``data=`` to fill more cells. ``link=True`` (first call)
    links the cameras: turning one view turns all. Cells are 300 x 300 unless
    ``width`` / ``height`` say otherwise; a grid has at most :data:`MAX_CELLS`
    cells. Other arguments as :func:`plot`. In the offline and website modes
    (``igltut.offline()``, ``igltut.website()``) the grid is not shown.
    """
    rows, cols, index = _grid_shape(s)
    merged = _merge(shading, options)
    if data is None:
        grid = Subplot(rows, cols, link=link)
    else:
        if not isinstance(data, Subplot):
            raise TypeError(f"data= must be the grid returned by the first subplot() call, "
                            f"got {type(data).__name__}")
        grid = data
        if (rows, cols) != grid.shape:
            raise ValueError(f"s = {list(s)!r} does not match the grid's shape {grid.shape}")
    grid.check_index(index)
    cell = grid.viewer(index, merged)
    cell.add_mesh(v, f, c=c, uv=uv, n=n, shading=merged, texture_data=texture_data)
    grid._place(index)
    if data is None and config.mode == "jupyter":
        grid.show()
    return grid


class Subplot(_Displayed):
    """A rows x cols grid of :class:`Viewer` cells in one ``ipywidgets.GridBox``.

    The grid's column template has fixed widths, so a 1 x 4 strip stays on
    one row (the output scrolls sideways in a narrow notebook instead of
    wrapping). ``grid[i]`` is the Viewer of cell i (None if empty).
    """

    def __init__(self, rows, cols, link=False):
        rows = _validate.integer(rows, "rows", 1, MAX_CELLS)
        cols = _validate.integer(cols, "cols", 1, MAX_CELLS)
        _check_grid(rows, cols, "Subplot(rows, cols)")
        self.shape = (rows, cols)
        self.link = bool(link)
        self.cells = [None] * (self.shape[0] * self.shape[1])
        self._shared = None  # the SharedCamera of a linked grid, made with its first view
        self._grid = None    # the GridBox, built on first use
        self._owned = Owned()
        self._players = []   # frame players of the whole grid, shown below it (add_animation)
        self._box = None

    def _grid_box(self):
        """The ``ipywidgets.GridBox`` of the cells (empty cells hold a placeholder box), built on first use."""
        if self._grid is None:
            with self._owned.collect():
                self._placeholders = [widgets.Box(layout=widgets.Layout(
                    width=f"{CELL_SIZE}px", height=f"{CELL_SIZE}px")) for _ in self.cells]
                self._grid = widgets.GridBox(list(self._placeholders), layout=widgets.Layout(
                    grid_template_columns=f"repeat({self.shape[1]}, max-content)", grid_gap="4px",
                    width="max-content"))
            self._relayout()
        return self._grid

    @property
    def widget(self):
        """The GridBox of the cells, in a VBox with the grid's frame players if any."""
        grid = self._grid_box()
        if not self._players:
            return grid
        if self._box is None or self._box.children[1:] != tuple(self._players):
            with self._owned.collect():
                self._box = widgets.VBox([grid, *self._players])
        return self._box

    def add_animation(self, frames, fps=5):
        """One slider and play button that switch precomputed frames in every cell at once.

        Parameters
        ----------
        frames : dict
            ``{(cell, oid): {"vertices": [...], "colors": [...]}, ...}``: for
            object ``oid`` of cell ``cell`` (row-major index), its frames as
            :meth:`Viewer.add_animation` takes them (either key may be left
            out). Every list has the same number of frames.
        fps : float
            Frames per second of the play button.

        The frames travel to the browser once, as raw bytes; the slider runs
        in the page (no kernel), also in the saved HTML, where the grid gets
        one slider below it. Returns the player widget (``.slider``, ``.play``).
        """
        from .animation import check_fps, frame_player
        from .viewer import _add_animations, _frames_argument, _player_frames

        check_fps(fps)  # before anything changes
        if not isinstance(frames, dict) or not frames:
            raise ValueError('frames must be a non-empty dict {(cell, oid): {"vertices": [...], "colors": [...]}}')
        by_cell = {}
        for key in frames:
            if not (isinstance(key, tuple) and len(key) == 2):
                raise ValueError(f"the keys of frames must be (cell, oid) pairs, got {key!r}")
            self.check_index(key[0])
            if self.cells[key[0]] is None:
                raise ValueError(f"cell {key[0]} of the grid is empty")
            by_cell.setdefault(key[0], {})[key[1]] = frames[key]
        # all or nothing: what every touched object shows and plays now, restored on any failure
        saved = {}
        for index, sub in by_cell.items():
            scene = self.cells[index].scene
            for oid in sub:
                obj = scene.get(oid)
                saved[index, int(oid)] = (obj.vertices, obj.color, scene.animations.get(int(oid)))
        added, targets, meshes, others = [], {}, [], []
        try:
            for index, sub in by_cell.items():
                cell = self.cells[index]
                try:
                    anims = _add_animations(cell.scene, _frames_argument(None, None, None, sub), grid=True)
                except (ValueError, TypeError) as e:  # say which entry of frames
                    raise type(e)(f"frames[({index}, ...)]: {e}") from None
                added.append((cell, anims))
            counts = {a.frames for _, anims in added for _, a in anims}
            if len(counts) != 1:
                raise ValueError(f"every cell's animation needs the same number of frames, got {sorted(counts)}")
            for cell, anims in added:
                t, m, o = _player_frames(cell, anims)
                targets.update(t)
                meshes += m
                others += o
            with self._owned.collect():
                player = frame_player(targets, geometry=meshes, others=others, fps=fps, description="frame")
        except Exception:
            for (index, oid), (V, color, old) in saved.items():
                cell = self.cells[index]
                obj = cell.scene.objects[oid]
                changed = obj.vertices is not V or obj.color is not color
                obj.vertices, obj.color = V, color
                if old is None:
                    cell.scene.animations.pop(oid, None)
                else:
                    cell.scene.animations[oid] = old
                if changed and cell._built is not None and oid in cell._built.drawn:
                    cell._built.update(oid, {"vertices", "colors"})
            raise
        if self._shown_in is not None and not self._fresh():
            from .viewer import _show_widget
            _show_widget(player)
        else:
            self._players.append(player)
        return player

    def close(self):
        """Release every widget of the grid: each cell's (see :meth:`Viewer.close`), the shared
        camera of a linked grid, the frame players, the placeholders and the grid box."""
        from .viewer import _pending
        if self in _pending:
            _pending.remove(self)
        for c in self.cells:
            if c is not None:
                c.close()
        self._shared = None
        self._grid = None
        self._players, self._box = [], None
        self._owned.close()


    def __getitem__(self, index):
        self.check_index(index)
        return self.cells[index]

    def __len__(self):
        return len(self.cells)

    def check_index(self, index):
        rows, cols = self.shape
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)) \
                or not 0 <= index < rows * cols:
            raise ValueError(f"subplot index {index!r} is outside the {rows}x{cols} grid "
                             f"(valid: 0..{rows * cols - 1})")

    def viewer(self, index, options=None):
        """The Viewer of cell ``index``, created (with the view options in ``options``) if empty."""
        self.check_index(index)
        if self.cells[index] is None:
            view = {k: v for k, v in (options or {}).items() if opts.VIEW in opts.OPTIONS[k].scopes}
            view.setdefault("width", CELL_SIZE)
            view.setdefault("height", CELL_SIZE)
            if self.link:
                self._check_aspect(index, view["width"], view["height"])
            cell = Viewer(settings=view)
            cell._on_structure.append(self._cell_changed)
            self.cells[index] = cell
        return self.cells[index]

    def _check_aspect(self, index, width, height):
        """Linked cells share one camera, hence one aspect ratio: a cell of another raises."""
        for i, c in enumerate(self.cells):
            if c is not None and i != index:
                w, h = c.scene.options["width"], c.scene.options["height"]
                if w * height != h * width:
                    raise ValueError(
                        f"linked cameras share one camera, so every cell needs the same width:height "
                        f"ratio: cell {index} would be {width}x{height}, cell {i} is {w}x{h} "
                        "(pass the same width/height, or link=False)")
                return

    def _place(self, index):
        """Put cell ``index``'s widgets in the grid (built now, with the camera framing its objects)."""
        if self.link:
            self._frame_linked()
            self._build_linked()
        self._relayout()

    def _build_linked(self):
        """Build unbuilt cells on the grid's one camera and controls (made from the first cell's)."""
        for c in self.cells:
            if c is not None and c._built is None:
                if self._shared is None:
                    o = c.scene.options
                    with self._owned.collect():
                        self._shared = SharedCamera(c.scene.view_camera(), o["width"], o["height"])
                c._built = SceneView(c.scene, shared=self._shared)

    def _relayout(self):
        if self._grid is None:
            return  # built on first use of .widget
        self._grid.children = [c.widget if c is not None else p
                                for c, p in zip(self.cells, self._placeholders)]

    def _cell_changed(self, cell):
        if self.link and self._fresh():
            self._frame_linked()

    def _frame_linked(self):
        """Linked cameras start from one view framing the union of all cells."""
        full = [c for c in self.cells if c is not None and c.scene.objects]
        if not full:
            return
        lo = np.min([c.scene.bounds()[0] for c in full], axis=0)
        hi = np.max([c.scene.bounds()[1] for c in full], axis=0)
        for c in full:
            if not c._camera_fixed:
                c.scene.camera = c.scene.framing(lo, hi)
                if c._built is not None:
                    c._built.set_camera(c.scene.camera)

    def summary(self):
        """A header line with the grid's shape, then one line per cell."""
        rows, cols = self.shape
        head = f"Subplot {rows}x{cols}" + (" (linked cameras)" if self.link else "")
        shared = {a.frames for c in self.cells if c is not None
                  for a in c.scene.animations.values() if a.grid}
        if shared:
            head += f", one slider over {max(shared)} frames for the whole grid"
        lines = [head + ":"]
        for i, cell in enumerate(self.cells):
            lines.append(f"  [{i}] " + (cell.summary() if cell is not None else "empty"))
        return "\n".join(lines)

    def scenes(self):
        """The cells' scenes in row-major order (None for an empty cell)."""
        return [c.scene if c is not None else None for c in self.cells]

    def _export(self):
        return self.scenes(), self.shape, self.link

    def save(self, filename=""):
        """Write the grid as one self-contained offline HTML file (see igltut.viewer.html); return its path.

        A name without a suffix gets ``.html`` (as meshplot's ``save``).
        """
        from . import html
        from .viewer import _html_path
        return html.save(_html_path(filename), self.scenes(), grid=self.shape, link_cameras=self.link)

    def to_html(self, imports=True, html_frame=True):
        """The grid as HTML text; see :meth:`Viewer.to_html`."""
        from . import html
        return html.fragment(self.scenes(), grid=self.shape, link_cameras=self.link, imports=imports,
                             html_frame=html_frame)

    def screenshot(self, path):
        """Write a PNG of the grid (headless Chromium; see igltut.viewer.html)."""
        from . import html
        return html.screenshot(path, self.scenes(), grid=self.shape, link_cameras=self.link)


# keep COLORBAR_WIDTH importable from here for layout code that sizes cells
__all__ = ["plot", "subplot", "interact", "jupyter", "offline", "website", "Subplot", "CELL_SIZE",
           "COLORBAR_WIDTH", "MAX_CELLS"]
