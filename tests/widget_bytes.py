"""Bytes a widget ships to the browser, measured as a front end receives them.

Used by the viewer tests (tests/test_viewer_widget.py) and by bench/bench_viewer.py:
every widget state reachable from a displayed widget, serialised by ipywidgets itself
(``get_state()`` then ``_remove_buffers``: compact JSON plus the binary buffers), and
every message widgets send (``Widget._send``: JSON plus buffers).
"""

import contextlib
import json


def _refs(value, out):
    if isinstance(value, str):
        if value.startswith("IPY_MODEL_"):
            out.append(value[len("IPY_MODEL_"):])
    elif isinstance(value, dict):
        for v in value.values():
            _refs(v, out)
    elif isinstance(value, (list, tuple)):
        for v in value:
            _refs(v, out)


def reachable_states(widget):
    """model_id -> get_state() of every widget reachable from ``widget`` through IPY_MODEL_ refs."""
    from ipywidgets.widgets.widget import _instances
    states, stack = {}, [widget.model_id]
    while stack:
        mid = stack.pop()
        if mid in states:
            continue
        state = _instances[mid].get_state()
        states[mid] = state
        refs = []
        _refs(state, refs)
        stack.extend(refs)
    return states


def _message_bytes(obj, buffers):
    return len(json.dumps(obj, separators=(",", ":"), default=str)) + sum(
        memoryview(b).nbytes for b in buffers)


def shipped_bytes(widget):
    """(total bytes, JSON bytes, buffer bytes, number of widgets) of a first display of ``widget``."""
    from ipywidgets.widgets.widget import _remove_buffers
    total = js = buf = 0
    states = reachable_states(widget)
    for state in states.values():
        s, paths, buffers = _remove_buffers(state)
        j = len(json.dumps({"state": s, "buffer_paths": paths}, separators=(",", ":"), default=str))
        b = sum(memoryview(x).nbytes for x in buffers)
        js, buf, total = js + j, buf + b, total + j + b
    return total, js, buf, len(states)


@contextlib.contextmanager
def recorded_messages():
    """Record (total bytes, msg, buffer bytes) of every message any widget sends inside the block."""
    from ipywidgets import Widget
    log = []
    original = Widget._send

    def _send(self, msg, buffers=None):
        log.append((_message_bytes(msg, buffers or []), msg,
                    sum(memoryview(b).nbytes for b in buffers or [])))
        return original(self, msg, buffers)

    Widget._send = _send
    try:
        yield log
    finally:
        Widget._send = original


def sent_bytes(fn):
    """Bytes of every widget message sent while calling ``fn()``."""
    with recorded_messages() as log:
        fn()
    return sum(entry[0] for entry in log)
