"""The live view's buffers: byte-identical arrays stored once (:class:`BufferStore`), and the
pythreejs buffer and texture classes whose ``version`` the kernel does not echo."""

import hashlib

import numpy as np
import pythreejs as three
from traitlets import CInt

from ._fast_widgets import _ArrayTrait, _FastState


def _unechoed_version(default):
    """pythreejs's ``version`` trait, not echoed back to the front end.

    The front end reports a new ``version`` each time it maps an array into
    three.js (a buffer's, a texture's). ipywidgets 8 echoes every report back,
    and the front end applies the echoes of its first reports after a display:
    pythreejs then maps every array again and uploads every buffer and texture
    of the view whole a second time (33 MB at 890k vertices). Unechoed, each
    is mapped once (bench/bench_latency.py, findings). The kernel still stores
    the version.
    """
    return CInt(default, allow_none=False).tag(sync=True, echo_update=False)


class BufferAttribute(_FastState, three.BufferAttribute):
    """``pythreejs.BufferAttribute`` (same model) with :class:`_ArrayTrait`, :class:`_FastState`
    and an unechoed ``version`` (:func:`_unechoed_version`)."""

    array = _ArrayTrait().tag(sync=True)
    version = _unechoed_version(-1)


class DataTexture(three.DataTexture):
    """``pythreejs.DataTexture`` (same model) with an unechoed ``version`` (:func:`_unechoed_version`)."""

    version = _unechoed_version(0)



def _attr(array, normalized=False):
    return BufferAttribute(array=array, normalized=normalized)


class BufferStore:
    """Byte-identical buffers stored once: one BufferAttribute widget per content, shared.

    Two views (or two objects, or a mesh and its points) of one kernel that
    ship the same array (same dtype, shape, ``normalized`` flag and bytes:
    the same positions, the same faces) get the SAME ``BufferAttribute``
    model; pythreejs geometries may share attribute models, and three.js
    r97 draws one ``THREE.BufferAttribute`` from several geometries (each
    renderer uploads it once). Its bytes then travel, and are saved in a
    notebook's widget state, once. Buffers are grouped by dtype, shape and
    ``normalized``; the bytes are compared by their BLAKE2b digest (16
    bytes), computed only when another buffer of that group exists (about
    5 ms a MB here), so a lone mesh, however big, is never hashed, and
    updates are never hashed.

    Each view holds a reference per use (:meth:`get`), given back by
    :meth:`release` when the object is redrawn or removed; a buffer whose
    content is about to change in place (an update of an unshared buffer,
    a frame player's target) is first taken out of the store (:meth:`detach`),
    so that no later view is handed bytes that are no longer there. A shared
    buffer is never changed in place: the view that updates it draws its
    object again with a buffer of its own (copy on write, ``SceneView.update``).
    """

    def __init__(self):
        self._groups = {}    # (dtype, shape, normalized) -> [entry]: the buffers others may get
        self._uses = {}      # id(attr) -> entry

    class _Entry:
        __slots__ = ("attr", "uses", "group", "digest")

        def __init__(self, attr, group, digest):
            self.attr, self.uses, self.group, self.digest = attr, 0, group, digest

    @staticmethod
    def digest(array):
        return hashlib.blake2b(memoryview(np.ascontiguousarray(array)).cast("B"), digest_size=16).digest()

    def get(self, array, normalized=False):
        """The BufferAttribute holding ``array`` (one use more), made when new."""
        a = np.ascontiguousarray(array)
        group = (a.dtype.str, a.shape, bool(normalized))
        for e in [e for e in self._groups.get(group, ()) if getattr(e.attr, "comm", None) is None]:
            self._forget(e.attr)   # closed by someone else (Widget.close_all, ...)
        entries = self._groups.get(group, [])
        digest = None
        if entries:
            digest = self.digest(a)
            for e in entries:
                if e.digest is None:
                    e.digest = self.digest(e.attr.array)
                if e.digest == digest:
                    e.uses += 1
                    return e.attr
        attr = _attr(a, normalized=normalized)
        entry = self._uses[id(attr)] = self._Entry(attr, group, digest)
        self._groups.setdefault(group, []).append(entry)
        entry.uses = 1
        return attr

    def _entry(self, attr):
        e = self._uses.get(id(attr))
        return e if e is not None and e.attr is attr else None

    def uses(self, attr):
        """How many uses hold ``attr`` (0: not from this store, or given back)."""
        e = self._entry(attr)
        return e.uses if e is not None else 0

    def shared(self, attr):
        return self.uses(attr) > 1

    def detach(self, attr):
        """Take ``attr`` out of the groups others get from (its bytes will change); uses stay counted."""
        e = self._entry(attr)
        if e is not None and e.group is not None:
            self._groups[e.group].remove(e)
            if not self._groups[e.group]:
                del self._groups[e.group]
            e.group = None

    def release(self, attr):
        """Give one use of ``attr`` back; True when that was the last (close it: nothing draws it)."""
        e = self._entry(attr)
        if e is None:
            return False  # not the store's (a buffer of the view's own): its view closes it
        e.uses -= 1
        if e.uses > 0:
            return False
        self._forget(attr)
        return True

    def _forget(self, attr):
        self.detach(attr)
        self._uses.pop(id(attr), None)

    def __len__(self):
        return len(self._uses)


#: the kernel's one store: every view's buffers (see BufferStore)
buffers = BufferStore()
