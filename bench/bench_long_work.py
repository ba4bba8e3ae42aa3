"""Figures behind issue 19's long-work limits (printed, never asserted).

- the peak memory per output face of upsample and loop (through igltut, the forked level's
  child included), which
  PEAK_BYTES_PER_FACE in igltut/operators/{upsample,loop_subdivision}.py must cover;
- igl.embree.ambient_occlusion's peak memory per sample of one call (BYTES_PER_SAMPLE) and
  its rays per second (RAYS_PER_CHUNK aims at about 0.1 s per call);
- how long after SIGINT a long call stops (the chunking's interrupt delay, a forked call's);
- what forking a call costs (igltut._child), at about the sizes from which the operators fork.

Each figure is measured in a fresh child process (the peak is reset through
/proc/self/clear_refs, Linux only).
"""

import importlib
import os
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.join(HERE, "..", "tests")

PEAK = """
import sys, time
sys.path.insert(0, {tests!r})
import numpy as np, igl, igl.embree, igltut.operators as op
from _meshes import icosphere
def status(key):
    return int(next(l for l in open("/proc/self/status") if l.startswith(key)).split()[1]) * 1024
V, F = icosphere(3)
P = V[:1] * 1.001
N = V[:1] / np.linalg.norm(V[:1])
import resource
open("/proc/self/clear_refs", "w").write("5")
before = status("VmRSS:")
t = time.perf_counter()
{call}
t = time.perf_counter() - t
children = max(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024 - before, 0)
print(status("VmHWM:") - before + children, t)
"""

# one call forked (igltut._child) against the same call in the process: the fork's cost, at about
# the size from which each operator forks
OVERHEAD = """
import sys, time
sys.path.insert(0, {tests!r})
import numpy as np, igltut.operators as op
from igltut import _child
from _meshes import icosphere, disk
OCTAHEDRON = (np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float),
              np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]))
{setup}
def best(mode):
    import os
    os.environ["IGLTUT_CHILD"] = mode
    times = []
    for _ in range(3):
        t = time.perf_counter()
        {call}
        times.append(time.perf_counter() - t)
    return min(times)
print(best("0"), best("always"))
"""
FORKED = {  # label: (setup, call), at about the size from which each forks
    "loop_subdivision, 131k -> 524k faces": ("W, G = op.upsample(*icosphere(4), 3)", "op.loop_subdivision(W, G, 1)"),
    "upsample, 2.1M -> 8.4M faces": ("W, G = op.upsample(*OCTAHEDRON, 9)", "op.upsample(W, G, 1)"),
    "harmonic k=2, 25k vertices": ("W, G = disk(91); b = np.arange(200)", "op.harmonic(W, G, b, np.ones(200), 2)"),
    "harmonic_parametrization, 50k vertices": ("W, G = disk(129)", "op.harmonic_parametrization(W, G)"),
    "eigen_decomposition k=10, 10k vertices": ("W, G = icosphere(5)", "op.eigen_decomposition(W, G, 10)"),
    "principal_curvature, 10k vertices": ("W, G = icosphere(5)", "op.principal_curvature(W, G)"),
    "exact_geodesic, 41k vertices": ("W, G = icosphere(6)", "op.exact_geodesic(W, G, [0])"),
}

INTERRUPT = """
import signal, sys, time
signal.signal(signal.SIGINT, signal.default_int_handler)  # a shell without job control ignores it
sys.path.insert(0, {tests!r})
import igltut.operators as op
from _meshes import icosphere
V, F = icosphere(3)
print("ready", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print(time.monotonic(), flush=True)
"""


def run(code):
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()


def main():
    faces = 1280 * 4**6
    for name in ("upsample", "loop_subdivision"):
        peak, t = run(PEAK.format(tests=TESTS, call=f"op.{name}(V, F, 6)"))
        forked = faces >= importlib.import_module(f"igltut.operators.{name}").IN_CHILD_FROM
        print(f"{name}(icosphere(3), 6): {faces} faces out (last level {'forked' if forked else 'in the process'}), "
              f"peak {int(peak) / faces:.0f} bytes per face (this process's and its children's), {float(t):.2f} s")
    for label, (setup, call) in FORKED.items():
        here, forked = map(float, run(OVERHEAD.format(tests=TESTS, setup=setup, call=call)))
        print(f"{label}: {here:.3f} s in the process, {forked:.3f} s forked ({forked / here:.2f}x)")
    for samples in (1 << 20, 1 << 22):
        peak, t = run(PEAK.format(tests=TESTS, call=f"igl.embree.ambient_occlusion(V, F, P, N, {samples})"))
        print(f"igl.embree.ambient_occlusion, 1 point x {samples} samples: peak {int(peak) / samples:.0f} bytes "
              f"per sample, {samples / float(t):.3g} rays/s")
    for label, call in (("ambient_occlusion(samples=2**20)", "op.ambient_occlusion(V, F, samples=2**20)"),
                        ("ARAP.solve(iterations=10**6)",
                         "W, G = icosphere(5); a = op.ARAP(W, G, [0, 1]); "
                         "a.solve(W[[0, 1]] + [[0, 0, 3], [0, 0, -3]], iterations=10**6)"),
                        ("loop_subdivision, one level of 5.2M faces out (forked)",
                         "op.loop_subdivision(*op.upsample(*icosphere(6), 2), 1)"),
                        ("exact_geodesic on 41k vertices (forked)", "op.exact_geodesic(*icosphere(6), [0])")):
        p = subprocess.Popen([sys.executable, "-c", INTERRUPT.format(tests=TESTS, call=call)],
                             stdout=subprocess.PIPE, text=True, env={**os.environ, "IGLTUT_PROGRESS": "0"})
        p.stdout.readline()
        time.sleep(2)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=60)
        print(f"{label}: stopped {float(out) - sent:.3f} s after SIGINT")


if __name__ == "__main__":
    main()
