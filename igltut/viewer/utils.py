"""meshplot's helper functions (``meshplot.utils``), for code that calls them.

- :func:`get_colors`: RGB colours of scalars through a matplotlib colormap.
- :func:`gen_checkers`: a yellow and black checkerboard image, for ``texture_data=``.
"""

import numpy as np

from .. import _validate
from . import colors as _colors


def get_colors(inp, colormap="viridis", normalize=True, vmin=None, vmax=None):
    """(n, 3) float RGB in [0, 1] of the scalars ``inp`` (n,) through ``colormap``.

    The range is [vmin, vmax]; an end that is None is the data's minimum or
    maximum. ``normalize=False`` ignores vmin and vmax and takes the data's
    range (meshplot's flag). Values outside the range take the end colours;
    NaN takes igltut's NaN colour. This is the colour igltut's viewer draws
    for ``c=inp`` with ``normalize=[vmin, vmax]``, up to its 255 levels.
    """
    values = np.asarray(inp, dtype=np.float64).reshape(-1)
    lo, hi = (None, None) if not normalize else (vmin, vmax)
    lo, hi = _colors.scalar_range(values, (lo, hi))
    cmap = _colors.colormap(colormap)
    t = np.zeros_like(values) + 0.5 if hi == lo else np.clip((values - lo) / (hi - lo), 0.0, 1.0)
    out = cmap(t)[:, :3]
    bad = ~np.isfinite(values)
    if bad.any():
        out[bad] = _colors.rgb("#ff00ff")
    return out


def gen_checkers(n_checkers_x, n_checkers_y, width=256, height=256):
    """A (width, height, 3) float32 image of n_checkers_x by n_checkers_y squares, yellow
    (1, 0.874, 0) and black, the first yellow: meshplot's default texture."""
    width = _validate.integer(width, "width", 1, 4096)
    height = _validate.integer(height, "height", 1, 4096)
    n_checkers_x = _validate.integer(n_checkers_x, "n_checkers_x", 1, width)
    n_checkers_y = _validate.integer(n_checkers_y, "n_checkers_y", 1, height)
    x = (np.arange(width) * n_checkers_x // width)[:, None]
    y = (np.arange(height) * n_checkers_y // height)[None, :]
    yellow = ((x + y) % 2 == 0)[..., None]
    return np.where(yellow, np.float32([1.0, 0.874, 0.0]), np.float32(0.0)).astype(np.float32)
