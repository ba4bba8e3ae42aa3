"""Peak memory and time of ``Viewer.save()`` against the size of the input arrays (not a test).

Run: ``python bench/bench_save.py [--sizes 223k,892k] [--before REV]``

Each figure comes from a fresh process: the bunny upsampled by midpoint subdivision
(``bench_viewer.ladder``), ``p = igltut.plot(V, F, c)`` with float64 ``V``, int64 ``F``
and a float64 per-vertex scalar ``c`` (as operators return them), then one
``p.save(path)``. Printed per size:

* ``peak``: the resident memory above its size before the call (VmHWM after
  ``/proc/self/clear_refs``), divided by ``V.nbytes + F.nbytes + c.nbytes``
  (issue 23's goal: at most 3, ideally near 1.5);
* ``traced``: tracemalloc's peak during the call (a second process), in the same unit;
* the file size in the same unit and the time of the call.

``--before REV``: the same figures for igltut at git revision REV (exported with
``git archive``, as bench_update.py does), run interleaved with the working tree's.
The children run with ``MALLOC_MMAP_THRESHOLD_=65536``: with glibc's adaptive threshold the
call's blocks could land in heap pages the mesh ladder freed, and VmHWM then under-read the
peak (223k: 0.03 where tracemalloc saw 1.28).

Findings (2026-12-22, ``--sizes 223k,892k --before 8bc9ef0``): before, save() joined every
array's bytes into one blob, base64-encoded it whole, split it into lines and joined them,
built the page as one string and encoded it: peak 2.79 / 2.76 (223k / 892k; 3.15 at 892k
with glibc's adaptive threshold), tracemalloc 2.68. Now the page is written piece by piece,
the blob's base64 a chunk of CHUNK bytes at a time from byte views of the scene's arrays,
and the inside-out check of ``side='auto'`` (run by a save without a display) builds its
edge keys in place and sums the volume in blocks: peak 1.35 / 1.29, tracemalloc 1.28 (the
edge keys: 3 m int64 plus the uint32 halves they are built from), time 0.36 / 1.90 s
against 0.46 / 2.06 s. The file is byte for byte the same (tests/test_html_export.py).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
from bench_update import SIZES, export  # noqa: E402

CHILD = r"""
import gc, json, os, sys, time, tracemalloc
sys.path.insert(0, {bench!r})
if {root!r}:
    sys.path.insert(0, {root!r})
import numpy as np
from bench_viewer import ladder
import igltut
assert igltut.__file__.startswith({root!r} or {here!r}), igltut.__file__
meshes = ladder(1_100_000)
V, F = meshes[len(meshes) - 1 - {rung}]
del meshes
c = V[:, 1] + 0.1 * np.sin(7 * V[:, 0])
p = igltut.plot(V, F, c)
path = os.path.join({tmp!r}, "view.html")
gc.collect()
def status(key):
    return int(next(l for l in open("/proc/self/status") if l.startswith(key)).split()[1]) * 1024
if {traced}:
    tracemalloc.start()
open("/proc/self/clear_refs", "w").write("5")
before = status("VmRSS:")
t = time.perf_counter()
p.save(path)
t = time.perf_counter() - t
peak = status("VmHWM:") - before
traced = tracemalloc.get_traced_memory()[1] if {traced} else 0
size = V.nbytes + F.nbytes + c.nbytes
print("RESULT " + json.dumps({{"n": len(V), "peak": peak / size, "traced": traced / size,
                               "file": os.path.getsize(path) / size, "t": t}}))
"""


def run(rung, root, traced):
    """One save() in a fresh process: dict of n, peak, traced, file (in input sizes), t (s)."""
    with tempfile.TemporaryDirectory() as tmp:
        code = CHILD.format(bench=str(ROOT / "bench"), root=str(root), here=str(ROOT), rung=rung,
                            tmp=tmp, traced=traced)
        # a fixed mmap threshold: big blocks go back to the system when freed, so the
        # call's arrays cannot hide in heap pages the mesh ladder left behind
        env = dict(os.environ, MALLOC_MMAP_THRESHOLD_="65536")
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=1800,
                             env=env)
    for line in out.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[len("RESULT "):])
    raise RuntimeError(f"save() child failed:\n{out.stderr}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="223k,892k", help="comma list of " + ",".join(SIZES))
    ap.add_argument("--before", default="", help="git revision to measure beside the working tree")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        entries = [("igltut", "")]
        if args.before:
            entries.insert(0, (f"igltut {args.before}", str(export(args.before, tmp))))
        print("save() of plot(V, F, c): float64 V, int64 F, float64 c; figures in units of "
              "V.nbytes + F.nbytes + c.nbytes (goal: peak <= 3)")
        print(f"{'':18s}{'size':>6s}{'vertices':>10s}{'peak':>8s}{'traced':>8s}{'file':>7s}{'time s':>8s}")
        for size in args.sizes.split(","):
            for label, root in entries:  # interleaved: each size, every entry in turn
                r = run(SIZES[size], root, traced=False)
                r["traced"] = run(SIZES[size], root, traced=True)["traced"]
                print(f"{label:18s}{size:>6s}{r['n']:10d}{r['peak']:8.2f}{r['traced']:8.2f}"
                      f"{r['file']:7.2f}{r['t']:8.2f}", flush=True)


if __name__ == "__main__":
    main()
