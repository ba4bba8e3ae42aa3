"""Chapters 5 and 6: ambient occlusion, marching tets' scaling, the smoothing solves (not a test).

Prints
- ambient occlusion on fertility.off: seconds per 100 rays per vertex, igltut (Embree, with
  its validation and rescaling) beside libigl's Embree call and libigl's AABB-tree version;
- marching tets on tet_grid(n) of a sphere's distance, for grids up to 1e6 tets, and the slope
  of log(time) against log(tets) (1 = linear);
- the smoothing solves on beetle.off: igltut's smooth_function beside the same system built
  and solved directly with scipy (splu), and beside the energy matrix's construction alone.

Run: python bench/bench_chapter5_6.py [repeats]
"""

import sys

import igl
import igl.embree
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import igltut
from igltut import operators as op
from _timing import best_of



def ambient_occlusion(repeats):
    V, F = igltut.read_mesh(igltut.data_path("fertility.off"))
    N = op.vertex_normals(V, F)
    K = 200
    rows = [
        ("igltut ambient_occlusion (Embree)", lambda: op.ambient_occlusion(V, F, samples=K)),
        ("igl.embree.ambient_occlusion", lambda: igl.embree.ambient_occlusion(V, F, V, N, K)),
        ("igl.ambient_occlusion (AABB tree)", lambda: igl.ambient_occlusion(V, F, V, N, K)),
    ]
    print(f"ambient occlusion, fertility.off ({len(V)} vertices, {len(F)} faces), {K} rays per vertex:")
    for name, fn in rows:
        t = best_of(fn, repeats)
        print(f"  {name:36s} {t:7.3f} s   {t * 100 / K:7.3f} s per 100 samples")


def marching_tets(repeats):
    print("marching tets, sphere |x| = 0.7 on tet_grid(n) of [-1, 1]^3:")
    sizes, times = [], []
    for n in (10, 16, 24, 32, 44, 55):
        TV, TT = op.tet_grid(n)
        S = np.linalg.norm(TV, axis=1) - 0.7
        t = best_of(lambda: op.marching_tets(TV, TT, S, 0.0), repeats)
        V, F = op.marching_tets(TV, TT, S, 0.0)
        sizes.append(len(TT))
        times.append(t)
        print(f"  n = {n:3d}: {len(TT):8d} tets -> {len(F):7d} triangles  {t:7.3f} s  "
              f"({t / len(TT) * 1e6:.2f} us per tet)")
    slope = np.polyfit(np.log(sizes), np.log(times), 1)[0]
    print(f"  slope of log(time) vs log(tets): {slope:.2f}")
    TV, TT = op.tet_grid(55)
    t = best_of(lambda: op.tet_grid(55), repeats)
    print(f"  tet_grid(55) itself ({len(TT)} tets): {t:.3f} s")


def smoothing(repeats):
    V, F = igltut.read_mesh(igltut.data_path("beetle.off"))
    f = np.cos(8 * V[:, 0]) + 2 * V[:, 2] + 0.3 * np.random.default_rng(0).standard_normal(len(V))
    print(f"smoothing, beetle.off ({len(V)} vertices):")

    def direct(alpha, energy):
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_BARYCENTRIC)
        if energy == "laplacian":
            L = igl.cotmatrix(V, F)
            Q = L.T @ sp.diags(1 / M.diagonal()) @ L
        else:
            Q = igl.hessian_energy(V, F)
        return spla.splu((alpha * Q + (1 - alpha) * M).tocsc()).solve((1 - alpha) * (M @ f))

    for energy, alpha in (("laplacian", 1e-4), ("hessian", 1e-6)):
        t_ours = best_of(lambda: op.smooth_function(V, F, f, alpha, energy), repeats)
        t_direct = best_of(lambda: direct(alpha, energy), repeats)
        diff = np.abs(op.smooth_function(V, F, f, alpha, energy) - direct(alpha, energy)).max()
        print(f"  {energy:10s} igltut {t_ours:6.3f} s   direct libigl + scipy splu {t_direct:6.3f} s   "
              f"ratio {t_ours / t_direct:4.2f}   max difference {diff:.1e}")
    t = best_of(lambda: igl.hessian_energy(V, F), repeats)
    print(f"  igl.hessian_energy alone: {t:.3f} s")


def main(repeats=3):
    ambient_occlusion(repeats)
    marching_tets(repeats)
    smoothing(repeats)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
