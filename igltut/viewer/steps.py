"""uint16 steps of a float range: how float arrays travel at half the bytes.

The saved page's quantised positions (html.py) and the frame player's frames
(animation.py) use this one encoding; the browser decodes both with
``static/igltut-steps.js``: value = lo + step * q, per component.
"""

import numpy as np

#: the steps of a component's range
STEPS = 65535


def encode(a, components):
    """A float array -> ``(q, lo, step)``: uint16 ``q`` of the same shape, value = lo + step * q.

    The array is read as rows of ``components`` values (its last axis, or one
    component for a flat array); ``lo`` and ``step`` (lists of floats, one per
    component) are each component's smallest value and its range divided into
    STEPS steps. A value moves by at most step / 2, 1/131070 of its component's extent.
    """
    a = np.asarray(a, dtype=np.float64)
    flat = a.reshape(-1, components)
    lo, hi = (flat.min(axis=0), flat.max(axis=0)) if len(flat) else (np.zeros(components), np.zeros(components))
    step = (hi - lo) / STEPS
    q = np.clip(np.rint((flat - lo) / np.where(step > 0, step, 1.0)), 0, STEPS).astype(np.uint16)
    return q.reshape(a.shape), [float(x) for x in lo], [float(x) for x in step]
