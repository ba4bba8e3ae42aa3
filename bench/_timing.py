"""Timing shared by the bench scripts (run as ``python bench/<script>.py``: this folder is on sys.path)."""

import time


def best_with_result(fn, repeats):
    """(the fastest of ``repeats`` calls of ``fn()`` in seconds, the last call's result)."""
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def best_of(fn, repeats):
    """The fastest of ``repeats`` calls of ``fn()``, in seconds."""
    return best_with_result(fn, repeats)[0]
