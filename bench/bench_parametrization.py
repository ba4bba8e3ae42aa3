"""Chapter 4's parametrizations and quad planarization on the shipped meshes (not a test).

Each igltut operator is timed beside the direct libigl call it wraps (the ratio
is igltut's validation and conversion overhead) and beside gpytoolbox where it
has an equivalent. gpytoolbox 0.3 has no parametrization function; its
harmonic map is composed here from its ``boundary_loops``,
``cotangent_laplacian`` and ``min_quad_with_fixed``, and it has nothing for
LSCM, ARAP or quad planarity. gpytoolbox is optional (bench only:
``pip install gpytoolbox``).

Run: python bench/bench_parametrization.py [repeats]
"""

import os
import sys

os.environ.setdefault("OMP_NUM_THREADS", "1")  # BLAS on one thread, set before numpy / scipy load it
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import igl  # noqa: E402
import numpy as np

import igltut
from igltut import operators as op
from _timing import best_with_result

try:
    import gpytoolbox
except ImportError:  # optional
    gpytoolbox = None



def igl_harmonic(V, F):
    b = igl.boundary_loop(F)
    circle = igl.map_vertices_to_circle(np.asfortranarray(V), b.astype(np.int32))
    return igl.harmonic(V, F, b, np.ascontiguousarray(circle), 1)


def gpy_harmonic(V, F):
    b = max(gpytoolbox.boundary_loops(F), key=len)
    arc = np.linalg.norm(V[np.roll(b, -1)] - V[b], axis=1)
    t = 2 * np.pi * np.concatenate([[0.0], np.cumsum(arc)[:-1]]) / arc.sum()
    circle = np.column_stack([np.cos(t), np.sin(t)])
    L = gpytoolbox.cotangent_laplacian(V, F)
    return gpytoolbox.min_quad_with_fixed(L, k=b, y=circle)


def igl_arap(V, F, start, iterations):
    data = igl.ARAPData()
    data.with_dynamics = False
    data.max_iter = iterations
    igl.arap_precomputation(V, F, 2, np.zeros(1, dtype=np.int32), data)
    return igl.arap_solve(start[:1], data, start)


def rotation_gap(uv, ref):
    """max |ref - R uv| for the best rotation R of the disk (the loops may start at different vertices)."""
    z, w = uv[:, 0] + 1j * uv[:, 1], ref[:, 0] + 1j * ref[:, 1]
    rot = np.vdot(z, w) / np.vdot(z, z)
    return np.abs(w - rot / abs(rot) * z).max()


def row(name, t_ours, t_igl, t_peer=None, note=""):
    peer = f"{t_peer * 1e3:12.1f} {t_peer / t_ours:8.2f}" if t_peer is not None else f"{'n/a':>12s} {'':8s}"
    print(f"{name:34s} {t_ours * 1e3:10.1f} {t_igl * 1e3:10.1f} {t_ours / t_igl:8.2f} {peer}  {note}")


def main(repeats=3):
    V, F = igltut.read_mesh(igltut.data_path("camelhead.off"))
    print(f"camelhead.off: {len(V)} vertices, {len(F)} faces; best of {repeats}, ms")
    print(f"{'':34s} {'igltut':>10s} {'libigl':>10s} {'ratio':>8s} {'gpytoolbox':>12s} {'gpy/ours':>8s}")

    t_ours, uv_h = best_with_result(lambda: op.harmonic_parametrization(V, F), repeats)
    t_igl, uv_i = best_with_result(lambda: igl_harmonic(V, F), repeats)
    t_gpy = None
    note = f"up to a rotation: |igltut - libigl| = {rotation_gap(uv_h, uv_i):.1e}"
    if gpytoolbox is not None:
        t_gpy, uv_g = best_with_result(lambda: gpy_harmonic(V, F), repeats)
        note += f", |igltut - gpytoolbox| = {rotation_gap(uv_h, uv_g):.1e}"
    row("harmonic_parametrization", t_ours, t_igl, t_gpy, note)

    b = igl.boundary_loop(F)
    pinned = np.array([b[0], b[len(b) // 2]])
    bc = np.array([[0.0, 0.0], [1.0, 0.0]])
    t_ours, uv_l = best_with_result(lambda: op.lscm(V, F, pinned, bc), repeats)
    t_igl, (uv_li, _Q) = best_with_result(lambda: igl.lscm(V, F, pinned, bc), repeats)
    row("lscm", t_ours, t_igl, None, f"|igltut - libigl| = {np.abs(uv_l - uv_li).max():.1e}")

    for it in (1, 20):
        t_ours, uv_a = best_with_result(lambda: op.arap_parametrization(V, F, uv_h, it), repeats)
        t_igl, uv_ai = best_with_result(lambda: igl_arap(V, F, uv_h, it), repeats)
        A = op.face_areas(V, F)
        e = (A * op.uv_distortion(V, F, uv_a, "isometric")).sum() / A.sum()
        row(f"arap_parametrization x{it}", t_ours, t_igl, None,
            f"ARAP energy per area {e:.4f}, |igltut - libigl| = {np.abs(uv_a - uv_ai).max():.1e}")

    t_d, _ = best_with_result(lambda: op.uv_distortion(V, F, uv_h, "angle"), repeats)
    print(f"{'uv_distortion (angle)':34s} {t_d * 1e3:10.1f}   (numpy only)")

    VQ, Q = igltut.read_mesh(igltut.data_path("inspired_mesh_quads_Conjugate.off"), polygons=True)
    print(f"\ninspired_mesh_quads_Conjugate.off: {len(VQ)} vertices, {len(Q)} quads; ms")
    t_ours, p = best_with_result(lambda: op.quad_planarity(VQ, Q), repeats)
    t_igl, _ = best_with_result(lambda: igl.quad_planarity(VQ, Q), repeats)
    row("quad_planarity", t_ours, t_igl, None, f"max {p.max():.5f}")
    for tol in (0.0075, 0.005):  # a looser tolerance, then libigl's default (chapter 4 uses it; igl run once: slow)
        t_ours, W = best_with_result(lambda: op.planarize_quad_mesh(VQ, Q, 100, tol), 1)
        t_igl, _ = best_with_result(lambda: igl.planarize_quad_mesh(VQ, Q, 100, tol), 1)
        after = op.quad_planarity(W, Q).max()
        row(f"planarize_quad_mesh tol={tol}", t_ours, t_igl, None,
            f"max planarity {p.max():.5f} -> {after:.5f} (once)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
