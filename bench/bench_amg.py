"""AMG-preconditioned CG against libigl's direct solves, 16k to 1M vertices (not a test).

Run: python bench/bench_amg.py [max_level] [problem ...]

The systems of the solver operators, on the disk ``bump-domain.obj``
subdivided 1 to 4 times (16k, 65k, 261k, 1.04M vertices):

- ``laplace``: harmonic k = 1 with the boundary on the unit circle
  (``harmonic_parametrization``'s system, two columns), ``-L`` on the free vertices;
- ``lscm``: the LSCM energy ``-[L 0; 0 L] - 2 A`` with two boundary pins;
- ``bilaplace``: harmonic k = 2, ``L M^-1 L`` with the boundary and the centre fixed (to x**2).

Each solve runs once in a fresh process, BLAS on one thread: ``direct`` is
libigl's call (``igl.harmonic`` / ``igl.lscm``), ``amg`` builds the same
system and solves it by :mod:`igltut.operators._amg` as the operators do
from ``_amg.FROM`` vertices (smoothed aggregation, one V-cycle per CG
iteration, relative residual 1e-10; for the bi-Laplacian without giving up
early, to count its iterations). ``lscm`` and ``bilaplace`` are the
attempts that did not pay, kept to show why they stay direct. Printed per size:
wall and CPU time (the machine is shared: CPU time scatters less), CG iterations (per column), peak memory above the input arrays
(VmHWM after ``/proc/self/clear_refs``, in units of ``V.nbytes + F.nbytes``),
each method's relative residual, the largest difference between the two
solutions over the range of the direct one, and the log-log slopes.
"""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np

CHILD = r"""
import os, sys, time, json
os.environ["OMP_NUM_THREADS"] = os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["IGLTUT_PROGRESS"] = "0"
import numpy as np, scipy.sparse as sp, igl, igltut
from igltut import operators as op
from igltut.operators import _amg
path, level, problem, method, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
V, F = igltut.read_mesh(path)
V, F = op.upsample(V, F, level)
n = len(V)
b = igl.boundary_loop(F)
centre = int(np.argmin(np.linalg.norm(V - V.mean(0), axis=1)))
if problem == "laplace":
    fixed, values = b, igl.map_vertices_to_circle(V, b)
elif problem == "lscm":
    pins = b[[0, len(b) // 2]]
    fixed, values = np.concatenate([pins, pins + n]), np.array([0.0, 1.0, 0.0, 0.0])[:, None]
else:
    fixed = np.concatenate([b, [centre]])
    values = (V[fixed, 0] ** 2)[:, None]  # not constant (z is 0 on the boundary and at the centre)

def system():
    L = igl.cotmatrix(V, F)
    if problem == "laplace":
        return -L
    if problem == "lscm":
        return -sp.block_diag([L, L], format="csc") - 2 * igl.vector_area_matrix(F)
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
    return (L @ sp.diags(1 / M.diagonal()) @ L).tocsc()

def lscm_amg(pins):
    # the unknowns interleaved (u0, v0, u1, ...) and aggregated per vertex; near null space: the
    # similarities of the best-fit plane (translations, scale, rotation), as the rigid motions in
    # elasticity (Vanek et al. 1996). 57 iterations at 16k and 65k vertices, over 200 at 261k
    order = np.arange(2 * n).reshape(2, n).T.ravel()  # interleaved dof 2i + c = block dof c n + i
    Q = -sp.kron(igl.cotmatrix(V, F), sp.identity(2), format="csr") \
        - 2 * sp.csr_matrix(igl.vector_area_matrix(F))[order][:, order]
    free = np.ones(n, dtype=bool)
    free[pins] = False
    X = V[free] - V[free].mean(0)
    x, y = (X @ np.linalg.svd(X, full_matrices=False)[2][:2].T).T
    B = np.zeros((2 * len(X), 4))
    B[0::2, 0] = B[1::2, 1] = 1.0
    B[0::2, 2], B[1::2, 2], B[0::2, 3], B[1::2, 3] = x, y, -y, x
    Z = _amg.fixed_values(Q, np.column_stack([2 * pins, 2 * pins + 1]).ravel(), np.array([[0.0], [0.0], [1.0], [0.0]]),
                          "lscm", near_null=B, blocksize=2)
    return None if Z is None else Z.reshape(n, 2)

counts = []
cg = _amg._cg
def counted(*args):
    x, iterations = cg(*args)
    counts.append(iterations)
    return x, iterations
_amg._cg = counted
if problem == "bilaplace":  # how many iterations it would take, without giving up early
    _amg.CHECK_AT, _amg.MAX_ITERATIONS = 10**9, 2000

def run():
    if method == "direct":
        if problem == "lscm":
            return igl.lscm(V, F, fixed[:2], np.array([[0.0, 0.0], [1.0, 0.0]]))[0].T.reshape(-1, 1)
        return igl.harmonic(V, F, fixed, values, 1 if problem == "laplace" else 2)
    if problem == "lscm":
        return lscm_amg(fixed[:2]).T.reshape(-1, 1)
    return _amg.fixed_values(system(), fixed, values, problem)  # op.harmonic's and op.harmonic_parametrization's

def status(key):
    return int(next(l for l in open("/proc/self/status") if l.startswith(key)).split()[1]) * 1024
open("/proc/self/clear_refs", "w").write("5")
before = status("VmRSS:")
t, cpu = time.perf_counter(), time.process_time()
X = run()
t, cpu = time.perf_counter() - t, time.process_time() - cpu
peak = (status("VmHWM:") - before) / (V.nbytes + F.nbytes)
X = np.asarray(X).reshape(len(X), -1)
Q = system().tocsr()
free = np.ones(Q.shape[0], bool)
free[fixed] = False
r = Q[free] @ X
residual = float(np.linalg.norm(r) / np.linalg.norm(Q[free][:, fixed] @ X[fixed]))
np.save(out, X)
print(json.dumps({"n": n, "t": t, "cpu": cpu, "peak": peak, "iterations": counts, "residual": residual}))
"""

PROBLEMS = {"laplace": (4, 4), "lscm": (4, 3), "bilaplace": (2, 2)}  # largest level: AMG's, libigl's
# (libigl's lscm at 1M and either bi-Laplacian past 65k take many minutes; AMG's k = 2 does not converge)


def main(max_level=4, problems=tuple(PROBLEMS)):
    import igltut
    path = str(igltut.data_path("bump-domain.obj"))
    print("AMG-CG against libigl's direct solve; one run per size in a fresh process")
    with tempfile.TemporaryDirectory() as tmp:
        for problem in problems:
            rows = {"direct": [], "amg": []}
            top, direct_levels = PROBLEMS[problem]
            for level in range(1, min(top, max_level) + 1):
                line = []
                for method in ("direct", "amg"):
                    if method == "direct" and level > direct_levels:
                        continue
                    out = os.path.join(tmp, f"{problem}{level}{method}.npy")
                    run = subprocess.run([sys.executable, "-c", CHILD, path, str(level), problem, method, out],
                                         capture_output=True, text=True, timeout=3600)
                    if run.returncode:
                        print(f"{problem} level {level} {method}: failed: {run.stderr.strip()[-300:]}")
                        continue
                    r = json.loads(run.stdout.strip().splitlines()[-1])
                    rows[method].append(r)
                    line.append(f"{method} n {r['n']} {r['t']:6.2f} s ({r['cpu']:6.2f} s CPU), peak {r['peak']:5.1f}x, residual {r['residual']:.0e}"
                                + (f", iterations {r['iterations']}" if r["iterations"] else ""))
                if len(line) == 2:
                    d = np.load(os.path.join(tmp, f"{problem}{level}direct.npy"))
                    a = np.load(os.path.join(tmp, f"{problem}{level}amg.npy"))
                    span = (d.max(0) - d.min(0)).max()
                    line.append(f"max |amg - direct| / range {np.abs(a - d).max() / span:.1e}")
                print(f"{problem:10s} level {level}: " + "; ".join(line), flush=True)
            for method, rs in rows.items():
                if len(rs) > 1:
                    n = np.log([r["n"] for r in rs])
                    slopes = [np.polyfit(n, np.log([r[k] for r in rs]), 1)[0] for k in ("cpu", "t")]
                    print(f"{problem:10s} {method:6s} slope {slopes[0]:.2f} of CPU time ({slopes[1]:.2f} of wall time) "
                          f"over {len(rs)} sizes", flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 4, tuple(sys.argv[2:]) or tuple(PROBLEMS))
