"""Figures behind issue 19's long-work limits (printed, never asserted).

- libigl's peak memory per output face of upsample and loop (through igltut), which
  PEAK_BYTES_PER_FACE in igltut/operators/{upsample,loop_subdivision}.py must cover;
- igl.embree.ambient_occlusion's peak memory per sample of one call (BYTES_PER_SAMPLE) and
  its rays per second (RAYS_PER_CHUNK aims at about 0.1 s per call);
- how long after SIGINT a long call stops (the chunking's interrupt delay).

Each figure is measured in a fresh child process (the peak is reset through
/proc/self/clear_refs, Linux only).
"""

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
open("/proc/self/clear_refs", "w").write("5")
before = status("VmRSS:")
t = time.perf_counter()
{call}
print(status("VmHWM:") - before, time.perf_counter() - t)
"""

INTERRUPT = """
import sys, time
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
    faces = 1280 * 4**5
    for name in ("upsample", "loop_subdivision"):
        peak, t = run(PEAK.format(tests=TESTS, call=f"op.{name}(V, F, 5)"))
        print(f"{name}(icosphere(3), 5): {faces} faces out, peak {int(peak) / faces:.0f} bytes per face, {float(t):.2f} s")
    for samples in (1 << 20, 1 << 22):
        peak, t = run(PEAK.format(tests=TESTS, call=f"igl.embree.ambient_occlusion(V, F, P, N, {samples})"))
        print(f"igl.embree.ambient_occlusion, 1 point x {samples} samples: peak {int(peak) / samples:.0f} bytes "
              f"per sample, {samples / float(t):.3g} rays/s")
    for label, call in (("ambient_occlusion(samples=2**20)", "op.ambient_occlusion(V, F, samples=2**20)"),
                        ("ARAP.solve(iterations=10**6)",
                         "a = op.ARAP(V, F, [0, 1]); a.solve(V[[0, 1]] * 3, iterations=10**6)")):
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
