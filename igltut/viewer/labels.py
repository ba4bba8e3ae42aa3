"""Text labels over the live pythreejs view: page text placed by the camera, in the browser.

pythreejs draws no text that a page can read, so :class:`LabelOverlay` (an
`anywidget <https://anywidget.dev>`_) puts each label into the page as a DOM
``span`` whose ``textContent`` is the label (markup in a label is shown as
text, never parsed). The overlay sits in the view's row just before the
Renderer, with zero width, and holds a layer of the renderer's size over the
canvas. Its JavaScript (:data:`ESM`) finds the camera's three.js object
through the widget manager and, on every animation frame in which the
camera's matrices changed, projects each anchor point with it
(``Vector3.project``) and moves the labels: they follow the mouse without the
kernel, and in a notebook reopened from its saved widget state. The saved
page (``static/igltut-view.js``) draws the same labels with the same style
(:meth:`igltut.viewer.scene.TextObject.css`).
"""

import ipywidgets as widgets
import traitlets

from ._esm import module_text
from .animation import _Base

#: the overlay's JavaScript (an anywidget ES module): static/igltut-labels.js
ESM = module_text("igltut-labels.js", shared=("igltut-label-place.js",))


class LabelOverlay(_Base):
    """Labels drawn as page text over a renderer (see the module docstring).

    ``camera``: the pythreejs camera whose view the labels follow; ``width``
    and ``height``: the renderer's size in CSS pixels; ``items``: one dict per
    text object, ``{"positions": [[x, y, z], ...], "labels": [...], "css": str}``.
    """

    _esm = traitlets.Unicode(ESM).tag(sync=True)
    camera = traitlets.Instance(widgets.Widget).tag(sync=True, **widgets.widget_serialization)
    width = traitlets.Int(600).tag(sync=True)
    height = traitlets.Int(600).tag(sync=True)
    items = traitlets.List(traitlets.Dict()).tag(sync=True)


def overlay_items(objects):
    """The ``items`` of a LabelOverlay for the text objects among ``objects`` (id -> object), in id order."""
    return [{"positions": obj.vertices.astype(float).tolist(), "labels": list(obj.labels), "css": obj.css()}
            for _, obj in sorted(objects.items()) if obj.kind == "text"]
