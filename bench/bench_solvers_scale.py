"""Growth with size of the solver operators of bench_solvers.py: time and peak memory (not a test).

Run: python bench/bench_solvers_scale.py [max_level] [operator ...]   (or bench_solvers.py --scale)

The disk ``bump-domain.obj`` (4172 vertices) is subdivided by
``igltut.operators.upsample`` 1, 2 and 4 times (about 16k, 65k and 1.04M
vertices; 1, 2, 3 where an operator stops at 3 levels (261k)). igltut's and
libigl's calls are run the same way, each size in a fresh subprocess, once,
BLAS on one thread. From ``igltut.operators._amg.FROM`` (100k) vertices
igltut's Laplacian-type solves (``harmonic_parametrization``, ``lscm``,
``min_quad_with_fixed``; harmonic k = 1) are AMG-preconditioned conjugate
gradients, below them and for k = 2 the direct solves (bench/bench_amg.py).
Both ``lscm`` (direct in igltut too: AMG did not pay) stop at 261k, both
bi-Laplacians and ``arap x20`` at 65k: their larger solves take many
minutes and gigabytes. Printed per size:
the wall and the CPU time (the machine is shared: CPU time scatters less),
the peak memory above the resident size before the call (VmHWM after
``/proc/self/clear_refs``, or a forked child's largest resident size if larger;
CPU time includes the child's) and the result's own size, both in units of the
input arrays ``V`` and ``F`` (goal: peak <= 1.5); then the log-log slope of
CPU time against vertex count over the sizes (goal <= 1.1). The first row,
the cotangent Laplacian alone, is the floor of every operator here: each
builds it.
"""

import json
import os
import subprocess
import sys

import numpy as np

OPERATORS = {  # name -> (largest level: igltut's, libigl's; the calls; V, F, b (boundary), h (handles) are defined)
    "cotangent Laplacian (floor)": (4, 4, "op.cotangent_laplacian(V, F)", "igl.cotmatrix(V, F)"),
    "harmonic_parametrization": (4, 4, "op.harmonic_parametrization(V, F)",
                                 "igl.harmonic(V, F, b, igl.map_vertices_to_circle(V, b), 1)"),
    "lscm": (3, 3, "op.lscm(V, F, b[[0, len(b) // 2]], [[0.0, 0.0], [1.0, 0.0]])",
             "igl.lscm(V, F, b[[0, len(b) // 2]], np.array([[0.0, 0.0], [1.0, 0.0]]))"),
    "min_quad_with_fixed": (4, 4, "op.min_quad_with_fixed(-op.cotangent_laplacian(V, F), None, b, V[b, 2])",
                            "igl.min_quad_with_fixed((-igl.cotmatrix(V, F)).tocsc(), np.zeros((len(V), 1)), b, "
                            "V[b, 2:])"),
    "harmonic k=2": (2, 2, "op.harmonic(V, F, h, V[h, 2] + 0.1, 2)", "igl.harmonic(V, F, h, V[h, 2:] + 0.1, 2)"),
    "arap_parametrization x20": (2, 0, "op.arap_parametrization(V, F, uv, 20)", None),
}

CHILD = r"""
import os, sys, time, json, resource
os.environ["OMP_NUM_THREADS"] = os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["IGLTUT_PROGRESS"] = "0"
import numpy as np, igl, igltut
from igltut import operators as op
V, F = igltut.read_mesh(sys.argv[1])
V, F = op.upsample(V, F, int(sys.argv[2]))
b = igl.boundary_loop(F)
h = np.concatenate([b, [int(np.argmin(np.linalg.norm(V - V.mean(0), axis=1)))]])
uv = op.harmonic_parametrization(V, F) if "arap" in sys.argv[3] else None
def status(key):
    return int(next(l for l in open("/proc/self/status") if l.startswith(key)).split()[1]) * 1024
open("/proc/self/clear_refs", "w").write("5")
before = status("VmRSS:")
def cpu_time():  # this process's and its reaped children's (igltut._child forks the long direct solves)
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system
t, cpu = time.perf_counter(), cpu_time()
out = eval(sys.argv[3])
t, cpu = time.perf_counter() - t, cpu_time() - cpu
unit = V.nbytes + F.nbytes
# a forked child's peak: its whole resident size (pages shared with this process included) above `before`
child = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024 - before
held = sum(np.asarray(getattr(out, a)).nbytes for a in ("data", "indices", "indptr")) if hasattr(out, "indptr") \
    else sum(np.asarray(o).nbytes for o in (out if isinstance(out, tuple) else (out,)))
print(json.dumps({"n": len(V), "t": t, "cpu": cpu, "peak": max(status("VmHWM:") - before, child) / unit, "held": held / unit}))
"""


def scale(max_level=4, names=()):
    path = os.path.join("/work/shared/data", "bump-domain.obj")
    if not os.path.exists(path):
        import igltut
        path = str(igltut.data_path("bump-domain.obj"))
    print("\nscale: bump-domain.obj subdivided; one run per size in a fresh process; "
          "peak = extra resident memory / (V.nbytes + F.nbytes)")
    for name, (top, reference_top, call, reference) in OPERATORS.items():
        if names and name not in names:
            continue
        for who, what, last in (("igltut", call, top), ("libigl", reference, reference_top)):
            if what is None:
                continue
            rows = []
            last = min(last, max_level)
            for level in (1, 2, 4) if last == 4 else range(1, last + 1):
                run = subprocess.run([sys.executable, "-c", CHILD, path, str(level), what],
                                     capture_output=True, text=True, timeout=3600)
                if run.returncode:
                    print(f"{name:28s} level {level}: failed: {run.stderr.strip().splitlines()[-1]}")
                    break
                rows.append(json.loads(run.stdout.strip().splitlines()[-1]))
            if not rows:
                continue
            n, t = np.array([r["n"] for r in rows]), np.array([r["cpu"] for r in rows])
            slope = np.polyfit(np.log(n), np.log(t), 1)[0] if len(rows) > 1 else np.nan
            cells = "  ".join(f"{r['n']:>8d}: {r['t']:6.2f} s ({r['cpu']:6.2f} s CPU), peak {r['peak']:4.1f}x "
                              f"(result {r['held']:3.1f}x)" for r in rows)
            print(f"{name + ' (' + who + ')':38s} {cells}   slope {slope:.2f}", flush=True)

if __name__ == "__main__":
    scale(int(sys.argv[1]) if len(sys.argv) > 1 else 4, sys.argv[2:])
