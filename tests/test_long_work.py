"""Class 2 of issue 19: counts bounded above, long work interruptible and visible, early stops,
allocations refused before they are attempted (igltut/_progress.py and the operators using it)."""

import os
import re
import resource
import signal
import subprocess
import sys
import textwrap
import time

import igl
import igl.embree
import numpy as np
import pytest

import igltut.operators as op
from igltut import _progress, _validate

from _meshes import disk, icosphere

HERE = os.path.dirname(__file__)


def quad_grid(k=12, bump=0.3, seed=0):
    """A k x k grid of non-planar quads."""
    x, y = np.meshgrid(np.linspace(0, 1, k + 1), np.linspace(0, 1, k + 1))
    z = bump * np.random.default_rng(seed).random(x.shape)
    V = np.c_[x.ravel(), y.ravel(), z.ravel()]
    i, j = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    a = (i * (k + 1) + j).ravel()
    return V, np.c_[a, a + 1, a + k + 2, a + k + 1]


# -- counts bounded above; allocations refused from the measured peak -------------------------
def test_counts_beyond_their_bound_are_refused_with_the_argument_named():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="samples must be an integer <= 1048576"):
        op.ambient_occlusion(V, F, samples=2**31 - 1)          # was a bare MemoryError
    arap = op.ARAP(V, F, [0])
    with pytest.raises(ValueError, match="iterations must be an integer <= 1000000"):
        arap.solve(V[[0]], iterations=10**9)
    assert arap.stopped == "not solved yet"                     # the object is untouched


def test_subdivision_refuses_what_would_not_fit_in_memory(monkeypatch):
    V, F = icosphere(1)                                          # 80 faces
    monkeypatch.setattr(_validate, "memory_budget", lambda: 10**6)
    for f in (op.upsample, op.loop_subdivision):
        with pytest.raises(ValueError, match="levels: 80 faces subdivided 4 times would need about"):
            f(V, F, 4)
        assert len(f(V, F, 1)[1]) == 320                        # small enough: done


PEAK = """
import sys
sys.path.insert(0, {here!r})
import numpy as np, igltut.operators as op
from _meshes import icosphere
def status(key):
    return int(next(l for l in open("/proc/self/status") if l.startswith(key)).split()[1]) * 1024
V, F = icosphere(3)
import resource
open("/proc/self/clear_refs", "w").write("5")  # the peak (VmHWM) starts again from now
before = status("VmRSS:")
U, G = op.{name}(V, F, 6)   # 5.2 million faces out: the last level forked
# the kernel's own peak, plus what the children (igltut._child's forks, which start with this
# process's pages) added to theirs: an upper bound of the two at once
mine = status("VmHWM:") - before
children = max(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024 - before, 0)
print(mine + children, len(F) * 4**6, mine, children)
"""


@pytest.mark.slow
@pytest.mark.parametrize("name", ["upsample", "loop_subdivision"])
def test_subdivision_memory_estimate_covers_the_real_peak(name):
    out = subprocess.run([sys.executable, "-c", PEAK.format(here=HERE, name=name)], capture_output=True,
                         text=True, timeout=300, check=True).stdout.split()
    peak, faces = int(out[0]), int(out[1])
    estimate = getattr(sys.modules[f"igltut.operators.{name}"], "PEAK_BYTES_PER_FACE") * faces
    assert 0.4 * estimate <= peak <= estimate, (peak, estimate)


# -- iterative methods stop once converged, and say how ---------------------------------------
def test_arap_stops_at_a_fixed_point_and_says_so():
    V, F = icosphere(2)
    arap = op.ARAP(V, F, [0, 5, 17])
    t = time.monotonic()
    U = arap.solve(V[[0, 5, 17]], iterations=10**6)              # the rest pose: a fixed point
    assert time.monotonic() - t < 5
    assert np.abs(U - V).max() < 1e-12
    assert arap.stopped.startswith("converged after 1 iterations")
    arap.solve(V[[0, 5, 17]] + [0, 0, 0.2], iterations=3)
    assert arap.stopped == "ran all 3 iterations" and len(arap.energies) == 4


def test_planarize_with_an_unreachable_tolerance_stops_at_its_fixed_point():
    V, Q = quad_grid(6)
    t = time.monotonic()
    P = op.planarize_quad_mesh(V, Q, iterations=2**31 - 1, tolerance=1e-300)
    assert time.monotonic() - t < 60
    assert op.quad_planarity(P, Q).max() < 1e-6 < op.quad_planarity(V, Q).max()


def test_chunked_libigl_rounds_give_libigls_result():
    # planarize: chunks of rounds, the same positions as one libigl call
    V, Q = quad_grid(6)
    direct = igl.planarize_quad_mesh(V, Q, 40, 1e-300)
    assert np.abs(op.planarize_quad_mesh(V, Q, 40, 1e-300) - direct).max() < 1e-12
    # arap_parametrization: chunks of rounds, the same map as one libigl call
    V, F = disk(6)
    uv0 = op.harmonic_parametrization(V, F)
    data = igl.ARAPData()
    data.with_dynamics = False
    data.max_iter = 30
    igl.arap_precomputation(V, F, 2, np.zeros(1, dtype=np.int32), data)
    direct = igl.arap_solve(uv0[:1], data, uv0)
    assert np.abs(op.arap_parametrization(V, F, uv0, iterations=30) - direct).max() < 1e-12
    # ... and 2**31 - 1 rounds end at the fixed point instead of running for hours
    t = time.monotonic()
    far = op.arap_parametrization(V, F, uv0, iterations=2**31 - 1)
    assert time.monotonic() - t < 60 and np.isfinite(far).all()


def test_chunked_ambient_occlusion_counts_every_ray(monkeypatch):
    ao = sys.modules["igltut.operators.ambient_occlusion"]  # the module (its name is the function's)
    monkeypatch.setattr(ao, "RAYS_PER_CHUNK", 64)               # 200 samples: parts of 64
    V, F = icosphere(2)
    A = op.ambient_occlusion(V, F, samples=200)
    assert np.allclose(A * 200, np.round(A * 200)) and A.max() == 0.0  # a convex surface: open
    inside = op.ambient_occlusion(V, F, samples=200, points=0.1 * V, normals=V)
    assert inside.min() == 1.0                                   # from inside every ray hits


def _threads_and_sigint_blocked():
    """{thread id: whether SIGINT is blocked in it}, read from /proc."""
    out = {}
    for tid in os.listdir("/proc/self/task"):
        status = open(f"/proc/self/task/{tid}/status").read()
        blocked = next(line.split()[1] for line in status.splitlines() if line.startswith("SigBlk"))
        out[tid] = bool(int(blocked, 16) >> (signal.SIGINT - 1) & 1)
    return out


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="reads threads from /proc")
def test_ambient_occlusion_keeps_one_embree_device_whose_workers_never_take_sigint(monkeypatch):
    # libigl released its Embree device after every chunk, so each chunk started and joined
    # a worker per core, and SIGINT could land in one of them (a CI run never saw it arrive)
    ao = sys.modules["igltut.operators.ambient_occlusion"]
    monkeypatch.setattr(ao, "RAYS_PER_CHUNK", 64)
    before = _threads_and_sigint_blocked()
    seen, cast = [], igl.embree.ambient_occlusion

    def counting(*args):
        A = cast(*args)
        seen.append({t: b for t, b in _threads_and_sigint_blocked().items() if t not in before})
        return A
    monkeypatch.setattr(igl.embree, "ambient_occlusion", counting)
    V, F = icosphere(2)
    A = op.ambient_occlusion(V, F, samples=200)
    assert len(seen) > 100 and A.max() == 0.0
    assert all(s == seen[0] for s in seen)                 # the same workers through every chunk
    assert len(seen[0]) >= 1 or os.cpu_count() == 1        # Embree starts a worker per extra core
    assert all(seen[0].values())                           # and none of them takes SIGINT


# -- progress: shown after SHOW_AFTER seconds, plain text outside Jupyter ------------------------
def test_progress_is_plain_text_outside_jupyter(monkeypatch, capsys):
    monkeypatch.setenv("IGLTUT_PROGRESS", "1")
    monkeypatch.setattr(_progress, "SHOW_AFTER", 0.0)
    V, F = icosphere(2)
    arap = op.ARAP(V, F, [0])
    arap.solve(V[[0]] + 0.1, iterations=3)
    err = capsys.readouterr().err
    assert "ARAP.solve: 3/3 iterations" in err and err.endswith("\n")


@pytest.mark.skipif(not hasattr(os, "fork"), reason="no os.fork: nothing is forked")
def test_a_forked_call_shows_its_time_and_inside_a_loop_writes_into_the_loops_line(monkeypatch, capsys):
    monkeypatch.setenv("IGLTUT_PROGRESS", "1")
    monkeypatch.setattr(_progress, "SHOW_AFTER", 0.0)
    from igltut import _child
    _child.call("alone", time.sleep, 0.3)
    alone = capsys.readouterr().err
    assert re.search(r"alone: \d+\.\d s, running in a child process", alone) and "/" not in alone
    with _progress.Progress("outer", 2, "steps") as bar:
        _child.call("inner", time.sleep, 0.3)
        bar.update(1)
    lines = capsys.readouterr().err.strip("\n").split("\r")[1:]
    assert lines[0].startswith("outer: 0/2 steps,") and lines[0].endswith("inner: running in a child process")
    assert lines[-1].startswith("outer: 1/2 steps,")
    assert all(line.startswith("outer:") for line in lines)   # one display: the outer call's


def test_quick_calls_show_nothing(monkeypatch, capsys):
    monkeypatch.setenv("IGLTUT_PROGRESS", "1")
    V, F = icosphere(1)
    op.ARAP(V, F, [0]).solve(V[[0]] + 0.1, iterations=3)
    op.ambient_occlusion(V, F, samples=16)
    assert capsys.readouterr().err == ""


# -- interrupts: a long call stops within a second and leaves nothing broken ------------------------
# The child turns SIGINT into KeyboardInterrupt whatever it inherited: a shell without job
# control starts background jobs with SIGINT ignored, and Python keeps an ignored SIGINT.
SETUP = """
import faulthandler, signal, sys, time
signal.signal(signal.SIGINT, signal.default_int_handler)
faulthandler.register(signal.SIGUSR1)          # a hung call's stacks, when the test asks
sys.path.insert(0, {here!r})
import numpy as np, igltut.operators as op
from _meshes import icosphere, disk
V, F = icosphere(3)
"""
LONG_CALLS = {  # name: (set-up, before the clock starts; the long call)
    "ambient_occlusion": ("", "op.ambient_occlusion(V, F, samples=2**20)"),
    # 10242 vertices: tens of ms an iteration, far from its fixed point after 2 s on any machine
    # (on 642 vertices a fast machine reached the fixed point before the interrupt was sent)
    "ARAP.solve": ("W, G = icosphere(5); arap = op.ARAP(W, G, [0, 1])",
                   "arap.solve(W[[0, 1]] + [[0, 0, 3], [0, 0, -3]], iterations=10**6)"),
    # one libigl call each, seconds long: forked (igltut._child)
    "loop_subdivision": ("W, G = op.upsample(*icosphere(6), 2)", "op.loop_subdivision(W, G, 1)"),
    "harmonic": ("W, G = disk(150)", "op.harmonic(W, G, np.arange(300), np.ones(300), 3)"),
    "exact_geodesic": ("W, G = icosphere(6)", "op.exact_geodesic(W, G, [0])"),
    # 120601 vertices: AMG-preconditioned CG in Python (igltut.operators._amg), not forked
    "harmonic k=1": ("W, G = disk(200)", "op.harmonic(W, G, np.arange(1000), np.random.rand(1000, 40))"),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(LONG_CALLS))
def test_sigint_stops_a_long_call_within_a_second(name):
    setup, call = LONG_CALLS[name]
    code = SETUP.format(here=HERE) + setup + textwrap.dedent(f"""
        print("ready", flush=True)
        try:
            {call}
            print("finished")
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
    """)
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env={**os.environ, "IGLTUT_PROGRESS": "0"})
    assert p.stdout.readline().strip() == "ready"
    time.sleep(2.0)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        out, _ = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGUSR1)                # every thread's Python stack, then stop it
        time.sleep(1.0)
        p.kill()
        out, err = p.communicate()
        pytest.fail(f"no answer 60 s after SIGINT; stdout {out!r}; the stacks:\n{err}")
    assert out.split()[:1] == ["interrupted"], f"the call ended before the interrupt: {out!r}"
    word, at = out.split()
    assert word == "interrupted" and float(at) - sent < 1.0, out


KERNEL_CALLS = {  # name: (set-up, run before; the long call, interrupted)
    "chunked": ("", "A = op.ambient_occlusion(V, F, samples=2**20)"),   # about 10 minutes of rays
    # one libigl call, about 7 s; its input is built first (an upsample is one native call
    # too, not forked: an interrupt during it waits for its end, which a loaded machine can
    # push past the 3 s sleep)
    "forked": ("W, G = op.upsample(*icosphere(6), 2)", "A = op.loop_subdivision(W, G, 1)"),
}


@pytest.mark.parametrize("how", sorted(KERNEL_CALLS))
def test_kernel_interrupt_stops_a_long_call_and_the_kernel_answers(how):
    jupyter_client = pytest.importorskip("jupyter_client")
    km, kc = jupyter_client.manager.start_new_kernel(kernel_name="python3",
                                                     env={**os.environ, "IGLTUT_PROGRESS": "0"})
    try:
        setup, call = KERNEL_CALLS[how]
        kc.execute_interactive(SETUP.format(here=HERE) + setup, timeout=120)
        msg_id = kc.execute(call)
        time.sleep(3.0)
        sent = time.monotonic()
        km.interrupt_kernel()
        reply = kc.get_shell_msg(timeout=30)
        while reply["parent_header"].get("msg_id") != msg_id:
            reply = kc.get_shell_msg(timeout=30)
        took = time.monotonic() - sent
        assert reply["content"]["status"] == "error" and reply["content"]["ename"] == "KeyboardInterrupt"
        # within a second on an idle core (a chunk of rays is about 0.1 s; a forked call is
        # killed at once); the margin is for a loaded test machine and the kernel's messages
        assert took < 3.0, f"the interrupt took {took:.2f} s"
        # the kernel answers, and the operator still works
        # (read from the reply's user expression: a stream message may reach the client after
        # the kernel's idle status, and execute_interactive stops at that status)
        seen = []
        reply = kc.execute_interactive("R = (float(op.ambient_occlusion(V, F, samples=8).max()), 'A' in dir())",
                                       user_expressions={"R": "R"}, timeout=60,
                                       output_hook=lambda m: seen.append((m["msg_type"], m["content"])))
        assert reply["content"]["status"] == "ok", (reply["content"], seen)
        assert reply["content"]["user_expressions"]["R"]["data"]["text/plain"] == "(0.0, False)", seen
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
