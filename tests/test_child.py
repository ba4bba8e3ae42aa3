"""igltut._child: a long native call in a child process (issue 19, class 2): the same result, its
errors and warnings, a crash kept out of the kernel, and the interrupt heard at once."""

import os
import signal
import subprocess
import sys
import textwrap
import time
import warnings

import igl
import numpy as np
import pytest
import scipy.sparse as sp

import igltut.operators as op
from igltut import _child

from _meshes import icosphere

HERE = os.path.dirname(__file__)

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="no os.fork here: calls run in the process")


def test_a_forked_call_returns_what_the_call_returns():
    V, F = icosphere(3)
    U, G = _child.call("loop", igl.loop, V, F, 1)
    U0, G0 = igl.loop(V, F, 1)
    assert np.array_equal(U, U0) and np.array_equal(G, G0) and G.dtype == G0.dtype
    L = _child.call("cotmatrix", igl.cotmatrix, V, F)
    assert sp.issparse(L) and abs(L - igl.cotmatrix(V, F)).max() == 0
    # the arrays are the caller's own: writable, and unchanged by a second call
    U[0] = 7.0
    again, _ = _child.call("loop", igl.loop, V, F, 1)
    assert np.array_equal(again, U0) and (U[0] == 7.0).all()
    assert _child.call("nothing", lambda: None) is None
    assert _child.call("keywords", dict, a=1, b=np.arange(3))["b"].tolist() == [0, 1, 2]


def test_an_error_in_the_child_is_raised_again_with_its_type_and_message():
    def bad():
        raise ValueError("V: not a mesh")
    with pytest.raises(ValueError, match="V: not a mesh"):
        _child.call("bad", bad)

    class Unpicklable(Exception):
        def __reduce__(self):
            raise TypeError("no")
    def worse():
        raise Unpicklable("deep")
    with pytest.raises(RuntimeError, match="Unpicklable: deep"):
        _child.call("worse", worse)


def test_warnings_in_the_child_are_warned_again():
    def warns():
        warnings.warn("careful", RuntimeWarning)
        return 3
    with pytest.warns(RuntimeWarning, match="careful"):
        assert _child.call("warns", warns) == 3


@pytest.mark.parametrize("how", ["abort", "segfault"])
def test_a_crash_in_the_native_call_is_an_error_of_the_call_not_of_the_kernel(how):
    crash = os.abort if how == "abort" else (lambda: os.kill(os.getpid(), signal.SIGSEGV))
    name = "SIGABRT" if how == "abort" else "SIGSEGV"
    with pytest.raises(RuntimeError, match=f"crasher: the native call crashed \\(signal {name}\\)"):
        _child.call("crasher", crash)
    assert _child.call("after", sum, [1, 2]) == 3   # this process goes on


def test_short_calls_stay_in_the_process_unless_asked(monkeypatch):
    pid = _child.call("pid", os.getpid, long=False)
    assert pid == os.getpid()
    assert _child.call("pid", os.getpid) != os.getpid()
    monkeypatch.setenv("IGLTUT_CHILD", "0")
    assert _child.call("pid", os.getpid) == os.getpid()
    monkeypatch.setenv("IGLTUT_CHILD", "always")
    assert _child.call("pid", os.getpid, long=False) != os.getpid()


def test_no_child_is_left_behind():
    before = _children()
    for _ in range(3):
        _child.call("loop", igl.loop, *icosphere(2), 1)
    with pytest.raises(RuntimeError):
        _child.call("crasher", os.abort)
    assert _children() == before


def _children():
    """The pids of this process's children, zombies included (Linux)."""
    path = f"/proc/{os.getpid()}/task/{os.getpid()}/children"
    if not os.path.exists(path):
        pytest.skip("no /proc children list here")
    return open(path).read().split()


def test_forked_operators_give_the_in_process_results(monkeypatch):
    """The operators that fork their long calls, on small inputs forced through the child."""
    V, F = icosphere(2)
    cap = F[V[F].mean(axis=1)[:, 2] < 0.5]
    used = np.unique(cap)
    back = np.full(len(V), -1)
    back[used] = np.arange(len(used))
    W, G = V[used], back[cap]
    ring = op.boundary_loop(G)
    results = {}
    for mode in ("0", "always"):
        monkeypatch.setenv("IGLTUT_CHILD", mode)
        results[mode] = [
            op.loop_subdivision(V, F, 2)[0], op.upsample(V, F, 1)[0],
            op.harmonic(W, G, ring, W[ring, 0], 2), op.harmonic_parametrization(W, G),
            op.lscm(W, G, ring[[0, len(ring) // 2]], [[0, 0], [1, 0]]),
            op.eigen_decomposition(V, F, 4)[0], op.principal_curvature(V, F).k1,
            op.exact_geodesic(V, F, [0]), op.signed_distance(V * 1.1, V, F)[0],
            op.winding_number(V, F, V * 0.5), op.smooth_function(V, F, V[:, 0], 0.5),
            op.mean_curvature_flow(V, F, 2, 1e-3)[-1]]
    for i, (a, b) in enumerate(zip(results["0"], results["always"])):
        if i == 9:  # libigl's fast winding number sums on threads, in no fixed order
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)
        else:
            assert np.array_equal(a, b), (i, np.abs(a - b).max(), a.shape)


# -- the interrupt: a real long native call, SIGINT after 2 s -----------------------------------
LONG = """
import signal, sys, time
signal.signal(signal.SIGINT, signal.default_int_handler)
sys.path.insert(0, {here!r})
import igl
from igltut import _child
from _meshes import icosphere
V, F = icosphere(5)   # 20480 faces: 4 levels of loop subdivision in one call, about 10 s
print("ready", flush=True)
try:
    _child.call("loop", igl.loop, V, F, 4)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", time.monotonic(), flush=True)
import os
print("children", open(f"/proc/{{os.getpid()}}/task/{{os.getpid()}}/children").read().split(), flush=True)
"""


@pytest.mark.slow
def test_sigint_stops_a_forked_native_call_within_a_second_and_leaves_no_child():
    p = subprocess.Popen([sys.executable, "-c", LONG.format(here=HERE)], stdout=subprocess.PIPE, text=True,
                         env={**os.environ, "IGLTUT_PROGRESS": "0"})
    assert p.stdout.readline().strip() == "ready"
    time.sleep(1.0)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    lines = out.splitlines()
    word, at = lines[0].split()
    assert word == "interrupted", out
    assert float(at) - sent < 1.0, out
    assert lines[1] == "children []", out
