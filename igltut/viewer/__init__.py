"""igltut's mesh viewer: meshplot's API on pythreejs, with a scene model both backends draw.

- :func:`plot`, :func:`subplot`, :func:`interact`, :class:`Viewer`: the
  meshplot-compatible calls (tutorial code ports by changing its import).
- :mod:`.scene`, :mod:`.colors`, :mod:`.options`: the scene model (plain
  numpy, no widgets): objects, resolved colours, options, camera, summary.
- :func:`cut_away`, :func:`cut_away_frames` (:mod:`.tets`): a tet mesh opened at a plane.
- :mod:`.widget`: the pythreejs backend; :mod:`.html`: the offline HTML export.

Display convention: see :mod:`igltut.viewer.viewer`. In short, ``plot()``
shows the view once (widget plus a deterministic text summary) and returns
the Viewer; the Viewer shown again in the same cell shows nothing more.
"""

from .options import Options
from .options import describe as describe_options
from .subplot import Subplot, interact, jupyter, offline, plot, subplot, website
from .tets import cut_away, cut_away_frames
from .utils import gen_checkers, get_colors
from .viewer import Viewer

__all__ = ["Viewer", "Subplot", "plot", "subplot", "interact", "jupyter", "offline", "website",
           "Options", "describe_options", "gen_checkers", "get_colors", "cut_away", "cut_away_frames"]
