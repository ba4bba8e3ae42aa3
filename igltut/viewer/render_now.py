"""Draw a kernel's change at once: one tiny anywidget beside each live view's Renderer.

pythreejs's renderer view draws every change of its scene (a colour step, a
vertex step, a material switched) on the next animation frame. When the view
has been idle, waiting for that frame is pure latency: in headless Chromium
(SwiftShader) 20-40 ms before a 14k-vertex mesh's colour step starts to draw,
where K3D draws inside the task that receives the message
(``bench/bench_latency.py``). :class:`RenderNow`'s JavaScript
(``static/igltut-render-now.js``) patches pythreejs's view so that a change
arriving when nothing was drawn for 50 ms is drawn in a task of its own right
away; while the view is busy (a drag, a playing slider) renders still go one
per animation frame. It holds no state but its Renderer, draws nothing and
takes no room (zero size, in the view's row after the colorbar), and it works
in a notebook reopened without a kernel too.

It also aims the camera of a view reopened from a notebook's saved state: pythreejs's
front end builds the orbit controls aimed at the origin, and the kernel's message that
re-aims them at the target (``SceneView``) is not part of the saved state.

The patch is on pythreejs's renderer-view class, so every pythreejs renderer
of the page made after it (igltut's or not) gets the same treatment; if the
class does not look as expected (another pythreejs version), nothing changes.
"""

import ipywidgets as widgets
import traitlets

from ._esm import module_text
from .animation import _Base


def _module_text():
    """static/igltut-render-now.js after igltut-models.js, without their comment lines: every
    view stores a copy of the module in the notebook's widget state. It gets no message from
    the kernel after its creation, so it does without igltut-late-init.js."""
    text = module_text("igltut-render-now.js", late_init=False)
    return "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("//")) + "\n"


#: the widget's JavaScript (an anywidget ES module), see :func:`_module_text`
ESM = _module_text()


class RenderNow(_Base):
    """Beside a pythreejs ``Renderer`` (``renderer``): its changes are drawn without waiting
    for an animation frame when the view was idle (see the module docstring)."""

    _esm = traitlets.Unicode(ESM).tag(sync=True)
    renderer = traitlets.Instance(widgets.Widget).tag(sync=True, **widgets.widget_serialization)
