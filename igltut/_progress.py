"""Long work that shows how far it is and stops when asked (issue 19).

The operators whose work grows with an argument (iterations, samples) run it
in Python, in chunks of short libigl or numpy calls. Python turns Jupyter's
interrupt (SIGINT) into ``KeyboardInterrupt`` between two chunks, so a long
call stops within one chunk (a fraction of a second) and leaves its inputs
and objects as they were (see each operator). A call still running after
:data:`SHOW_AFTER` seconds shows its progress: a progress bar in Jupyter (an
ipywidgets ``IntProgress``, closed when the call ends), a line of plain text
on stderr elsewhere. Quick calls show nothing, so notebooks' stored outputs
stay the same from run to run; ``IGLTUT_PROGRESS=0`` turns the display off
(the test suite and ``tools/execute_notebooks.py`` set it).
"""

import os
import sys
import time

#: seconds a call runs before its progress is shown
SHOW_AFTER = 1.5
#: seconds of work per chunk that the operators aim for (the interrupt's delay)
CHUNK_SECONDS = 0.2


def _in_jupyter():
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and "IPKernelApp" in getattr(shell, "config", {})


class Progress:
    """Progress of ``total`` steps of ``label``: call :meth:`update` after each chunk, :meth:`close` at the end.

    Use as a context manager: the display (if any) is removed also when the
    call is interrupted or fails.
    """

    def __init__(self, label, total, unit="iterations"):
        # total 0: the number of steps is unknown (one native call, igltut._child); only the
        # elapsed time is shown
        self.label, self.total, self.unit = label, int(total), unit
        self.start = time.monotonic()
        self.done = 0
        self.note = ""
        self._bar = None
        self._text = False
        self.enabled = os.environ.get("IGLTUT_PROGRESS", "1") != "0"

    #: the calls showing progress now, outermost first: an inner one (a forked solve inside
    #: bounded_biharmonic_weights' loop) writes its note into the outer one's display
    _running: list = []

    def __enter__(self):
        Progress._running.append(self)
        return self

    def __exit__(self, *exc):
        Progress._running.remove(self)
        self.close()
        return False

    @property
    def elapsed(self):
        return time.monotonic() - self.start

    def update(self, done, note=""):
        self.done, self.note = int(done), note
        outer = Progress._running[0] if Progress._running else self
        if outer is not self and self in Progress._running:
            outer.update(outer.done, note if self.label == outer.label or not note else f"{self.label}: {note}")
            return
        if not self.enabled or (self._bar is None and not self._text and self.elapsed < SHOW_AFTER):
            return
        count = f"{self.done}/{self.total} {self.unit}, " if self.total else ""  # 0: steps unknown
        line = f"{self.label}: {count}{self.elapsed:.1f} s" + (f", {note}" if note else "")
        if self._bar is None and not self._text:
            self._open()
        if self._bar is not None:
            self._bar.children[0].value = min(self.done, self.total)
            self._bar.children[1].value = line[len(self.label) + 2:]  # the bar's description is the label
        else:
            sys.stderr.write("\r" + line)
            sys.stderr.flush()

    def _open(self):
        if _in_jupyter():
            try:
                import ipywidgets as widgets
                from IPython.display import display
                bar = widgets.IntProgress(min=0, max=max(self.total, 1), description=self.label[:20])
                self._bar = widgets.HBox([bar, widgets.Label()])
                display(self._bar)
                return
            except Exception:
                self._bar = None
        self._text = True

    def close(self):
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        if self._text:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self._text = False


def chunk_size(seconds_per_step, lo=1, hi=1 << 20):
    """How many steps of ``seconds_per_step`` fit in :data:`CHUNK_SECONDS` (within ``lo..hi``)."""
    if seconds_per_step <= 0:
        return hi
    return int(min(hi, max(lo, CHUNK_SECONDS / seconds_per_step)))
