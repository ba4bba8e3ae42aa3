"""Picking in the live view: a pythreejs Picker that reports every pick."""

import pythreejs as three


class Picker(three.Picker):
    """``pythreejs.Picker`` (same model) that calls ``self.handler(self)`` after every pick.

    The front end sends each pick as one state update (point, faceIndex,
    object, ...). A handler observing a trait would miss a second pick of the
    same spot (no change, no notification), so the hook runs on every update
    that carries a point.
    """

    handler = None

    def set_state(self, sync_data):
        super().set_state(sync_data)
        if self.handler is not None and "point" in sync_data:
            self.handler(self)


def front_end_pick(picker, node, face, point):
    """Deliver to ``picker`` the message the browser sends when ``face`` of ``node`` is hit at
    ``point`` (tests and bench/ use it: the kernel's side of a click, without a browser)."""
    picker.set_state({"point": [float(x) for x in point], "faceIndex": int(face),
                      "object": f"IPY_MODEL_{node.model_id}", "distance": 1.0,
                      "modifiers": [False, False, False, False]})
