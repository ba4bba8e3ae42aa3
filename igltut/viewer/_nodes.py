"""The widget classes the live view builds, with the serialisation shortcut of _fast_widgets
(unless switched off): ``_3`` (pythreejs) and ``_w`` (ipywidgets)."""

import ipywidgets as widgets
import pythreejs as three

from ._fast_widgets import _fast, _HTMLStyle, _Namespace
from .bufferstore import DataTexture

_3 = _Namespace(three, ("PerspectiveCamera", "OrthographicCamera", "OrbitControls", "HemisphereLight",
                        "Object3D", "Scene", "Renderer", "Mesh", "LineSegments", "Points", "BufferGeometry",
                        "MeshStandardMaterial", "MeshBasicMaterial", "LineBasicMaterial",
                        "PointsMaterial"))
_w = _Namespace(widgets, ("HTML", "HBox", "VBox", "Layout"))
_w.HTMLStyle = _fast(_HTMLStyle)
_3.DataTexture = _fast(DataTexture)


