"""Shortcuts around ipywidgets / traitlets / ipydatawidgets internals that make widget construction cheap.

Everything in igltut that relies on a private name of those libraries is
here, and nothing else is. ``igltut.viewer.widget`` builds its pythreejs and
ipywidgets objects through :func:`_fast` (and :class:`_Namespace`), its
``BufferAttribute`` with :class:`_FastState` and :class:`_ArrayTrait`, and
counts open widgets with :func:`live_widgets`.

The switch: set the environment variable ``IGLTUT_PLAIN_WIDGETS=1`` before
igltut is imported and :data:`ENABLED` is False: :func:`_fast` returns the
pythreejs / ipywidgets class itself, :class:`_FastState` is an empty mixin
and :class:`_ArrayTrait` is pythreejs's own ``WebGLDataUnion``, so the views
are built from plain upstream classes (slower to build, the same state:
tests/test_viewer_fast_widgets.py checks both ways). :func:`live_widgets` reads
the registry either way (it has no public equivalent).

Private names touched, and what for
-----------------------------------
- ``traitlets.HasTraits._trait_values`` (the dict of values an instance has
  set or read): which traits still hold their class default; and, in
  :class:`_ArrayTrait`, the value already stored.
- ``ipywidgets.Widget._trait_to_json``: the default serialiser, for traits
  without a ``to_json`` in their metadata.
- ``ipywidgets.Widget.keys`` default, through traitlets' dynamic-default hook
  named ``_keys_default``: the synced trait names, listed once per class.
- ``ipywidgets.Widget.get_state`` is overridden (a public method; the override
  relies on the two names above and on ``get_state(key, drop_defaults)``'s
  signature).
- ``ipywidgets.widgets.widget_string.HTMLStyle``: not exported at top level.
- ``ipywidgets.widgets.widget._instances`` (ipywidgets 8; ``Widget.widgets``,
  deprecated, before): the registry of open widgets.
- ``pythreejs.traits.WebGLDataUnion`` / ``ipydatawidgets.DataUnion.set``:
  subclassed to skip comparing an array with itself, and comparing every element
  of a new array whose first ones already differ (its ``_validate`` and
  traitlets' ``HasTraits._notify_trait``, as upstream's ``set`` calls them).

Checked against ipywidgets 8.1.9, traitlets 5.16.1, pythreejs 2.4.2 and
ipydatawidgets 4.3.5 (tests/test_viewer_widget.py
``test_widget_states_equal_upstreams_key_for_key`` compares every state
with upstream's ``Widget.get_state``).
"""

import os
import warnings
from typing import TYPE_CHECKING, Any

import ipywidgets as widgets
import numpy as np
import pythreejs as three
from ipywidgets.widgets.widget_string import HTMLStyle as _HTMLStyle  # not exported at top level

#: False when IGLTUT_PLAIN_WIDGETS=1 was set at import: plain upstream classes throughout
ENABLED = os.environ.get("IGLTUT_PLAIN_WIDGETS", "").strip().lower() not in ("1", "true", "yes")

__all__ = ["ENABLED", "_ArrayTrait", "_FastState", "_HTMLStyle", "_Namespace", "_fast", "live_widgets"]


class _FastState:
    """Mixin: a full ``get_state()`` that serialises only the traits this instance holds.

    ``ipywidgets.Widget.open`` (run by every constructor) serialises every synced
    trait; for a pythreejs object most of them (matrix, matrixWorld, scale,
    castShadow, ... 30 to 70 a class) still hold their class default, and
    generating, validating and converting those defaults is most of a widget's
    construction time. A trait that this instance has never set or read is
    still at its default, so its JSON is the same for every instance of the
    class: it is taken from the first instance's state (per class, once). Left
    out of that cache: defaults that are widgets (``IPY_MODEL_`` references:
    a new Layout or WebGLShadowMap per instance) and anything that is not plain
    JSON. The state is the same, key for key, as upstream's
    (tests/test_viewer_widget.py compares them for every widget of a view).
    """

    def _keys_default(self):
        # traitlets' name for the default of ``keys`` (the mixin is no HasTraits, so no @default):
        # ipywidgets lists the synced traits per instance (``traits(sync=True)``); once per class here
        cls = type(self)
        names = cls.__dict__.get("_igltut_keys")
        if names is None:
            names = cls._igltut_keys = tuple(self.traits(sync=True))
        return list(names)

    def get_state(self, key=None, drop_defaults=False):
        cls = type(self)
        plan = cls.__dict__.get("_igltut_plan")
        if key is not None or drop_defaults or plan is None:
            untouched = [k for k in self.keys if k not in self._trait_values]
            state = super().get_state(key, drop_defaults)
            if key is None and not drop_defaults and plan is None:
                cls._igltut_plan = _state_plan(self, state, untouched)
            return state
        to_json_of, defaults = plan
        values = self._trait_values
        state = {}
        for k, to_json in to_json_of:
            if k in values or k not in defaults:
                state[k] = (to_json or self._trait_to_json)(getattr(self, k), self)
            else:
                state[k] = defaults[k]
        return state


def _plain_json(value):
    """True when ``value`` is plain JSON (None, bool, numbers, strings, lists, dicts) without
    widget references."""
    if value is None or isinstance(value, (bool, int, float)):
        return True
    if isinstance(value, str):
        return not value.startswith("IPY_MODEL_")
    if isinstance(value, (list, tuple)):
        return all(_plain_json(v) for v in value)
    if isinstance(value, dict):
        return all(isinstance(k, str) and _plain_json(v) for k, v in value.items())
    return False


def _state_plan(widget, state, untouched):
    """(key, to_json) in ``keys`` order, and the cacheable JSON of the defaults in ``untouched``."""
    cls = type(widget)
    to_json_of = tuple((k, getattr(cls, k).metadata.get("to_json")) for k in widget.keys)
    defaults = {}
    for k in untouched:
        if k in state and _plain_json(state[k]):
            defaults[k] = state[k]  # shared by the class's states: nothing writes into a state
    return to_json_of, defaults


_FAST_CLASSES: dict = {}


def _fast(cls):
    """The subclass of widget class ``cls`` (same model, same name) with :class:`_FastState`."""
    sub = _FAST_CLASSES.get(cls)
    if sub is None:
        sub = _FAST_CLASSES[cls] = type(cls.__name__, (_FastState, cls), {"__module__": __name__})
    return sub


class _Namespace:
    """The widget classes ``names`` of ``module`` (with the serialisation shortcut), as attributes."""

    if TYPE_CHECKING:  # the type checker's view of the attributes __init__ sets
        def __getattr__(self, name: str) -> Any: ...
        def __setattr__(self, name: str, value: Any) -> None: ...

    def __init__(self, module, names):
        for name in names:
            setattr(self, name, _fast(getattr(module, name)))


class _ArrayTrait(three.traits.WebGLDataUnion):
    """pythreejs's array trait, without the element-wise comparison of an array with itself.

    traitlets' ``HasTraits.__init__`` sets every keyword twice (the second time
    after cross-validation, with the value already stored), and ipydatawidgets'
    ``DataUnion.set`` decides whether to notify with ``np.array_equal(old, new)``:
    building a BufferAttribute compared its whole array with itself (2.5 ms for
    an 892k-vertex mesh). Setting the very object that is already stored is a
    no-op here, as it is upstream (equal, so silent). A new array whose shape,
    dtype or first _HEAD elements differ from the stored one notifies at once, as
    upstream would after its full comparison (4 ms of every 892k-vertex update);
    everything else is upstream's.
    """

    def set(self, obj, value):
        old = obj._trait_values.get(self.name, None)
        if old is value and value is not None:
            return
        if isinstance(old, np.ndarray) and isinstance(value, np.ndarray) and old.size > _HEAD:
            new = self._validate(obj, value)
            if _heads_differ(old, new):  # unequal: notify without comparing every element
                obj._trait_values[self.name] = new
                obj._notify_trait(self.name, old, new)
                return
        super().set(obj, value)


#: elements compared first when an array trait gets a new array (_ArrayTrait.set)
_HEAD = 4096


def _heads_differ(a, b):
    """True when arrays ``a`` and ``b`` are certainly unequal: another shape or dtype, or their
    first _HEAD elements differ (a vertex update almost always moves the first vertices)."""
    if not isinstance(b, np.ndarray) or a.shape != b.shape or a.dtype != b.dtype:
        return True
    return not np.array_equal(a.reshape(-1)[:_HEAD], b.reshape(-1)[:_HEAD])


def live_widgets():
    """ipywidgets' registry of open widgets (model id -> widget): ``Widget.widgets``.

    ipywidgets 8 deprecates that name (its warning walks the stack on every
    read) for the module dict ``ipywidgets.widgets.widget._instances``, the same
    object; that is read when present.
    """
    from ipywidgets.widgets import widget as _module
    registry = getattr(_module, "_instances", None)
    if registry is not None:
        return registry
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        return widgets.Widget.widgets


if not ENABLED:  # the switch back to upstream's classes
    class _FastState:  # type: ignore[no-redef]
        """Switched off (IGLTUT_PLAIN_WIDGETS=1): upstream's get_state."""

    _ArrayTrait = three.traits.WebGLDataUnion  # type: ignore[misc]

    def _fast(cls):
        return cls
