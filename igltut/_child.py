"""One long native call in a child process, so that the kernel's interrupt stops it (issue 19).

libigl, TetGen, Triangle and CGAL hold Python's GIL for the whole of a call:
Jupyter's interrupt (SIGINT) becomes ``KeyboardInterrupt`` only when the call
returns, which for one big factorization or one subdivision level can be
seconds or minutes. Work that grows with a count is chunked instead
(:mod:`igltut._progress`); a single call that may be long runs here:

- :func:`call` forks the process (``os.fork``: the child sees the inputs
  without a copy), runs the call in the child and reads its pickled result
  back from an anonymous file. The kernel's process only waits, so the interrupt
  reaches it at once: it kills the child and raises ``KeyboardInterrupt``
  within a fraction of a second, with nothing of the call left behind.
- The wait shows progress (elapsed seconds) like any long call
  (:class:`igltut._progress.Progress`).
- A crash in the native code (a segfault, an ``abort``) kills only the
  child, and raises ``RuntimeError`` naming the call.
- Exceptions raised in the child are raised again in the kernel, and its
  warnings warned again.

Only calls whose caller expects them to be long (``long=True``, decided from
the input's size against a per-operator threshold measured in
``bench/bench_long_work.py``) are forked: a fork and the result's way back
cost tens of milliseconds. Where ``os.fork`` does not exist (Windows), when
already in a child, or with ``IGLTUT_CHILD=0``, the call runs in the process
as before (:func:`forks`).

Not forked: the one-time factorizations of the classes (``ARAP``,
``HeatGeodesic``), whose CHOLMOD factor must live in the kernel's process to
serve the later solves. Each is one native call that the interrupt cannot
stop; it grows slightly faster than the mesh (seconds at 100k vertices).
"""

import faulthandler
import mmap
import os
import pickle
import select
import signal
import struct
import tempfile
import warnings

from . import _progress

_IN_CHILD = False

#: rows of a sparse factorization of a Laplacian from which it is forked (about half a second of
#: work here, bench/bench_long_work.py); a bi-Laplacian, four times denser, from a quarter of it
SOLVE_FROM = 50_000


def forks(long=True):
    """Whether :func:`call` forks a call that its caller thinks ``long``: ``IGLTUT_CHILD`` is
    ``"1"`` (the default: the long ones), ``"0"`` (none) or ``"always"`` (every call, short
    ones too: the tests use it to compare both ways on small inputs)."""
    mode = os.environ.get("IGLTUT_CHILD", "1")
    return hasattr(os, "fork") and not _IN_CHILD and (mode == "always" or (long and mode != "0"))


def call(label, fn, *args, long=True, **kwargs):
    """``fn(*args, **kwargs)``, in a child process when ``long`` (see the module's docstring).

    ``label`` names the call in progress lines and errors. The result must be
    picklable (arrays, scipy sparse matrices, tuples of them).
    """
    if not forks(long):
        return fn(*args, **kwargs)
    result = _result_file()
    read_end, write_end = os.pipe()  # closed by the child's exit: the kernel waits on it
    with warnings.catch_warnings():
        # Python 3.12+ warns that forking a process with threads (the kernel's) may deadlock
        # the child; the child only computes and writes to its file, and never takes a lock
        # that those threads hold (no printing, no logging: its warnings are sent back)
        warnings.simplefilter("ignore", DeprecationWarning)
        pid = os.fork()
    if pid == 0:  # the child: compute, write, leave without running the parent's exit handlers
        os.close(read_end)
        _run_in_child(result, fn, args, kwargs)
    os.close(write_end)
    status = None
    try:
        _wait(read_end, label)
        _, status = os.waitpid(pid, 0)
        outcome = _read(result)
    except BaseException:  # KeyboardInterrupt above all: stop the child now (unless it has ended)
        if status is None:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
        raise
    finally:
        os.close(read_end)
        result.close()
    if outcome is None and os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGINT:
        raise KeyboardInterrupt  # Jupyter interrupts the kernel's process group: the child first
    if outcome is None:
        how = (f"signal {signal.Signals(os.WTERMSIG(status)).name}" if os.WIFSIGNALED(status)
               else f"exit status {os.WEXITSTATUS(status)}")
        raise RuntimeError(f"{label}: the native call crashed ({how}) in a child process; "
                           "the kernel is unharmed. Please report the input that caused it.")
    kind, value, caught = outcome
    for w in caught:
        warnings.warn_explicit(w[0], w[1], w[2], w[3])
    if kind == "error":
        raise value
    return value


def _result_file():
    """An anonymous file in memory (Linux), else a temporary file: a pipe would pass a
    result of tens of MB in 64 KiB steps."""
    if hasattr(os, "memfd_create"):
        return os.fdopen(os.memfd_create("igltut-child-result"), "w+b")
    return tempfile.TemporaryFile()


def _run_in_child(result, fn, args, kwargs):
    global _IN_CHILD
    _IN_CHILD = True
    code = 0
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)  # the interrupt of a process group ends it
        faulthandler.disable()  # a crash is the kernel's to report (a RuntimeError), not a dump on stderr
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                outcome = ("ok", fn(*args, **kwargs))
            except Exception as e:  # sent back and raised in the kernel
                outcome = ("error", e)
        sent = [(str(w.message), w.category, w.filename, w.lineno) for w in caught]
        try:
            _write(result, outcome + (sent,))
        except Exception as e:  # an exception that does not pickle
            _write(result, ("error", RuntimeError(f"{type(outcome[1]).__name__}: {outcome[1]}"
                                                  if outcome[0] == "error" else str(e)), sent))
    except BaseException:
        code = 1
    finally:
        os._exit(code)


_ALIGN = 64


def _write(result, obj):
    """Pickle ``obj`` into ``result``: a header (the lengths), the pickle, then each array's
    bytes written as they lie in memory (pickle protocol 5's out-of-band buffers), aligned."""
    buffers = []
    head = pickle.dumps(obj, protocol=5, buffer_callback=buffers.append)
    raws = [b.raw() for b in buffers]
    sizes = [len(head)] + [r.nbytes for r in raws]
    result.write(struct.pack(f"<Q{len(sizes)}Q", len(sizes), *sizes))
    for part in [head] + raws:
        result.write(b"\0" * (-result.tell() % _ALIGN))
        result.write(part)
    result.flush()


def _read(result):
    """What :func:`_write` wrote, or None for an empty file (the child died). The arrays are
    views of a private (copy-on-write) map of the file: writable, and not copied again."""
    size = os.fstat(result.fileno()).st_size
    if size == 0:
        return None
    whole = memoryview(mmap.mmap(result.fileno(), size, access=mmap.ACCESS_COPY))
    count, = struct.unpack_from("<Q", whole)
    sizes = struct.unpack_from(f"<{count}Q", whole, 8)
    parts, at = [], 8 * (count + 1)
    for n in sizes:
        at += -at % _ALIGN
        parts.append(whole[at:at + n])
        at += n
    return pickle.loads(parts[0], buffers=parts[1:])


def _wait(fd, label):
    """Wait until the child closes ``fd`` (it ends), showing progress meanwhile."""
    with _progress.Progress(label, 0, "") as bar:
        while not select.select([fd], [], [], 0.1)[0]:
            bar.update(0, "running in a child process")
        os.read(fd, 1)
