"""igltut's linear-solver operators beside libigl's own call, per operator, and their growth with size (not a test).

Run: python bench/bench_solvers.py [repeats] [--scale] [--before=DIR]

Each line: igltut's time, libigl's time for the same problem (given arrays
already in the dtypes libigl wants), and their ratio (goal <= 1.0), best of
``repeats`` (default 3), measured in the same run, with BLAS on one thread.
The meshes are ones no test uses: ``arm.obj`` and ``bump-domain.obj`` from
the shipped data, each subdivided once by ``igltut.operators.upsample``
(closed, about 33k vertices; a disk, about 16k). ``--scale`` also times each
operator on a disk subdivided to about 10k, 100k and 1M vertices and prints
the log-log slope of time against vertex count and the peak memory (VmHWM,
reset with /proc/self/clear_refs) relative to the input arrays ``V`` and ``F``.
``--before=DIR`` also times an older igltut (DIR holds its ``igltut`` folder,
e.g. from ``git archive <commit> igltut | tar -x -C DIR``), imported under
another name, in the same interleaved loop.
Also printed: the sparse solvers compared on the systems these operators
solve (libigl's Cholesky, SciPy's SuperLU, cholespy when installed).
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before numpy / scipy / igl are imported
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import sys  # noqa: E402

import igl  # noqa: E402
import numpy as np  # noqa: E402
import scipy.sparse as sp  # noqa: E402
from scipy.sparse.linalg import splu  # noqa: E402

import igltut  # noqa: E402
from igltut import operators as op  # noqa: E402
from _timing import best_with_result  # noqa: E402
# libigl's own calls, on arrays already in libigl's dtypes, and the gap up to a rotation
from bench_parametrization import igl_arap, igl_harmonic, rotation_gap  # noqa: E402

DATA = "/work/shared/data"


def load(name, levels=1):
    path = os.path.join(DATA, name)
    V, F = igltut.read_mesh(path if os.path.exists(path) else igltut.data_path(name))
    return op.upsample(V, F, levels) if levels else (V, F)


def older(folder):
    """The operators of the igltut package in ``folder``/igltut, imported as ``igltut_before``."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("igltut_before", os.path.join(folder, "igltut", "__init__.py"),
                                                  submodule_search_locations=[os.path.join(folder, "igltut")])
    module = importlib.util.module_from_spec(spec)
    sys.modules["igltut_before"] = module
    spec.loader.exec_module(module)
    return importlib.import_module("igltut_before.operators")  # not module.operators: igltut's lazy
    # attributes import "igltut.<name>", which is the current package


def cases(V, F, D, ring, op=op):
    """name -> (igltut call, libigl call) for closed (V, F) and disk D; ``op``: the operators to time."""
    VD, FD = D
    b = igl.boundary_loop(FD)
    pinned = np.array([b[0], b[len(b) // 2]])
    pin_uv = np.array([[0.0, 0.0], [1.0, 0.0]])
    uv0 = igl_harmonic(VD, FD)
    Q = (-igl.cotmatrix(V, F)).tocsc()
    known = np.arange(0, len(V), 50)
    y = V[known, 2].copy()
    hb = ring
    hbc = V[hb] + np.array([0.0, 0.0, 0.1])
    return {
        "harmonic_parametrization": (lambda: op.harmonic_parametrization(VD, FD),
                                     lambda: igl_harmonic(VD, FD)),
        "lscm": (lambda: op.lscm(VD, FD, pinned, pin_uv), lambda: igl.lscm(VD, FD, pinned, pin_uv)[0]),
        "arap_parametrization x20": (lambda: op.arap_parametrization(VD, FD, uv0, 20),
                                     lambda: igl_arap(VD, FD, uv0, 20)),
        "min_quad_with_fixed (Laplace)": (lambda: op.min_quad_with_fixed(Q, None, known, y),
                                          lambda: igl.min_quad_with_fixed(Q, np.zeros((len(V), 1)), known,
                                                                          y[:, None])[:, 0]),
        "harmonic k=2 (biharmonic)": (lambda: op.harmonic(V, F, hb, hbc, 2),
                                      lambda: igl.harmonic(V, F, hb, hbc, 2)),
    }


def gap(a, b):
    """Largest difference relative to the largest value of ``b`` (sparse matrices too)."""
    if sp.issparse(a):
        return abs(a - b).max() / max(abs(b).max(), 1e-300)
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def handles(V, F):
    """Two patches of vertices: around vertex 0 and around the vertex farthest from it."""
    far = int(np.argmax(np.linalg.norm(V - V[0], axis=1)))
    near = lambda i: np.flatnonzero(np.linalg.norm(V - V[i], axis=1) < 0.05 * np.ptp(V, axis=0).max())
    return np.unique(np.concatenate([near(0), near(far)]))


def ratios(repeats, before=None):
    V, F = load("arm.obj")
    D = load("bump-domain.obj")
    print(f"closed mesh: arm.obj upsampled once, {len(V)} vertices; disk: bump-domain.obj upsampled once, "
          f"{len(D[0])} vertices; best of {repeats}, ms, OPENBLAS_NUM_THREADS="
          f"{os.environ.get('OPENBLAS_NUM_THREADS')}")
    ring = handles(V, F)
    old = cases(V, F, D, ring, older(before)) if before else {}
    print(f"{'operator':32s} {'first':>8s} {'igltut':>9s} {'libigl':>9s} {'ratio':>6s}"
          + (f" {'before':>9s} {'ratio':>6s}" if old else "") + "   max relative difference")
    for name, (ours, theirs) in cases(V, F, D, ring).items():
        igltut._validate._CHECKED.clear()
        first = best_with_result(ours, 1)[0]  # the mesh's checks not yet cached
        # interleaved: igltut, libigl, (before,) igltut, ... so that a busy moment hits all
        t_ours, t_igl, t_old = [], [], []
        for _ in range(repeats):
            t, a = best_with_result(ours, 1)
            t_ours.append(t)
            t, b = best_with_result(theirs, 1)
            t_igl.append(t)
            if old:
                t, c = best_with_result(old[name][0], 1)
                t_old.append(t)
        to, ti = min(t_ours), min(t_igl)
        extra = f" {min(t_old) * 1e3:9.1f} {min(t_old) / ti:6.2f}" if old else ""
        # relative, as gap is (the boundary loops start at different vertices)
        same = (rotation_gap(a, b) / np.abs(b).max() if name == "harmonic_parametrization"
                else gap(a, b))
        print(f"{name:32s} {first * 1e3:8.1f} {to * 1e3:9.1f} {ti * 1e3:9.1f} {to / ti:6.2f}{extra}   {same:.1e}"
              + (f" (before: {gap(a, c):.0e})" if old else ""))
    print("first: igltut's first call on the mesh, with its checks not yet cached (ms)")


def iglsolve(A, b):
    k = A.shape[0]
    return igl.min_quad_with_fixed(A, -b, np.zeros(0, dtype=np.int64), np.zeros((0, b.shape[1])),
                                   sp.csc_matrix((0, k)), np.zeros((0, b.shape[1])), True)


def superlu(A, b):
    return splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True}).solve(b)


def solvers(repeats):
    """The factor-and-solve of each operator's system with the three candidate solvers."""
    try:
        from cholespy import CholeskySolverD, MatrixType
    except ImportError:
        CholeskySolverD = None

    def cholespy(A, b):
        C = A.tocoo()
        s = CholeskySolverD(A.shape[0], C.row.astype(np.int32), C.col.astype(np.int32), C.data, MatrixType.COO)
        x = np.zeros_like(b)
        s.solve(np.ascontiguousarray(b), x)
        return x

    print(f"\nsparse solvers, factor + solve of 2 right-hand sides, best of {repeats}, ms")
    print(f"{'system':44s} {'libigl LLT':>10s} {'SuperLU':>9s} {'cholespy':>9s}")
    V, F = load("arm.obj")
    VD, FD = load("bump-domain.obj")
    Lc, Ld = igl.cotmatrix(V, F), igl.cotmatrix(VD, FD)
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
    free_d = np.ones(len(VD), bool)
    free_d[igl.boundary_loop(FD)] = False
    h = handles(V, F)
    free_c = np.ones(len(V), bool)
    free_c[h] = False
    K = (-Lc).tocsc()
    systems = {
        f"disk Laplacian, interior ({free_d.sum()})": (-Ld).tocsc()[free_d][:, free_d],
        f"closed bi-Laplacian, free ({free_c.sum()})": (K @ sp.diags(1 / M) @ K).tocsc()[free_c][:, free_c],
    }
    for name, A in systems.items():
        A = sp.csc_matrix(A)
        b = np.random.default_rng(0).standard_normal((A.shape[0], 2))
        t1, x1 = best_with_result(lambda: iglsolve(A, b), repeats)
        t2, x2 = best_with_result(lambda: superlu(A, b), repeats)
        t3 = best_with_result(lambda: cholespy(A, b), repeats)[0] if CholeskySolverD else np.nan
        print(f"{name:44s} {t1 * 1e3:10.1f} {t2 * 1e3:9.1f} {t3 * 1e3:9.1f}   (SuperLU vs LLT {gap(x2, x1):.0e})")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    repeats = int(args[0]) if args else 3
    before = next((a.split("=", 1)[1] for a in sys.argv if a.startswith("--before=")), None)
    ratios(repeats, before)
    solvers(repeats)
    if "--scale" in sys.argv:
        from bench_solvers_scale import scale
        scale()
