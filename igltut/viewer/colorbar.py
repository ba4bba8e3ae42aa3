"""The live view's colorbar and hover readout, as HTML; laid out by style.colorbar_layout,
the page's rule too."""

import html as _html

import numpy as np

from . import colors as _colors
from . import style as _style

COLORBAR_WIDTH = _style.COLORBAR_WIDTH

_TICK_CLASS = "igltut-cbt"
BAR_WIDTH = 22  # the gradient column (with a 4 px gap before it); the tick labels take the rest


def _bar_height(height):
    return _style.colorbar_layout(height)[0]


def colorbar_html(spec, height):
    """The static part of the colorbar: a CSS gradient of the LUT, the colormap name, a NaN swatch.

    It changes only with the colormap (or when NaN appears), so a colour
    update ships only :func:`colorbar_ticks_html`. Its ``<style>`` also
    places the tick labels (rules per view height), so they stay short.
    """
    if spec is None:
        return ""
    table = spec.lut()
    stops = ", ".join(
        f"#{r:02x}{g:02x}{b:02x} {100 * i / 16:.4g}%"
        for i, (r, g, b, _a) in enumerate(table[np.linspace(0, _colors.LEVELS - 1, 17).round().astype(int)]))
    bar, pad = _style.colorbar_layout(height)
    nan = ""
    if np.any(spec.codes == _colors.NAN_CODE):
        r, g, b = table[_colors.NAN_CODE, :3]
        nan = (f'<div style="margin-top:6px"><span style="display:inline-block;width:14px;'
               f'height:10px;background:#{r:02x}{g:02x}{b:02x}"></span> NaN</div>')
    return (
        f'<style>.{_TICK_CLASS}{{position:relative;font:11px sans-serif}}'
        f'.{_TICK_CLASS} i{{position:absolute;left:0;transform:translateY(50%);'
        f'white-space:nowrap;font-style:normal}}.{_TICK_CLASS} i:before{{content:"\\2013  "}}'
        f'.{_TICK_CLASS}{height}{{height:{bar}px;margin-top:{pad}px}}</style>'
        f'<div class="igltut-colorbar" style="font:11px sans-serif;padding-top:{pad}px;'
        f'width:{BAR_WIDTH}px;margin-left:4px">'
        f'<div style="width:14px;height:{bar}px;background:linear-gradient(to top, {stops})"></div>'
        f'<div style="margin-top:4px">{_html.escape(spec.colormap)}</div>{nan}</div>')


def colorbar_ticks_html(spec, height):
    """The tick labels beside the bar: what a change of range updates (about 25 bytes a tick)."""
    if spec is None:
        return ""
    ticks = "".join(f'<i style=bottom:{100 * frac:.3g}%>{label}</i>'
                    for frac, label, _end in sorted(_style.colorbar_ticks(spec, _bar_height(height))))
    return (f'<div class="{_TICK_CLASS} {_TICK_CLASS}{height}" '
            f'style=width:{COLORBAR_WIDTH - BAR_WIDTH - 4}px>{ticks}</div>')


def readout_html(pick):
    """The hover readout: the scalar value under the pointer (empty off the mesh or without scalars)."""
    if pick is None or pick.value is None:
        return ""
    return (f'<div class="igltut-readout" style="font:11px sans-serif;margin-top:6px;white-space:nowrap">'
            f'{_colors.fmt(pick.value) if np.isfinite(pick.value) else "NaN"}</div>')


class _Colorbar:
    """The colorbar's two HTML widgets and their shared Layout (``display`` hides both)."""

    def __init__(self, layout, children):
        self.layout, self.children = layout, children
