"""Chapter 8b: decimation, signed distance, marching cubes and booleans, igltut beside libigl (not a test).

Prints, for each of the chapter's expensive steps, igltut's call (with its validation:
manifold and orientation checks, CGAL's self-intersection test for booleans, the rescaling)
beside the direct libigl call on the same input, in seconds (best of ``repeats``), and the
ratio. Run: python bench/bench_chapter8b.py [repeats]
"""

import sys

import igl
import igl.copyleft.cgal
import numpy as np

import igltut
from igltut import operators as op
from _timing import best_of


def rows():
    V, F = igltut.read_mesh(igltut.data_path("fertility.off"))
    Vf, Ff = np.asfortranarray(V), np.asfortranarray(F, dtype=np.int32)
    K, FK = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    A, FA = igltut.read_mesh(igltut.data_path("cheburashka.off"))
    lo, hi = K.min(0), K.max(0)
    n = 40
    axes = [np.linspace(lo[i], hi[i], n) for i in range(3)]
    G = np.stack(np.meshgrid(*axes, indexing="ij"), -1).transpose(2, 1, 0, 3).reshape(-1, 3)
    S = igl.signed_distance(G, K, FK, igl.SIGNED_DISTANCE_TYPE_PSEUDONORMAL)[0]
    yield ("decimate fertility.off to 1000 faces, shortest edge",
           lambda: op.decimate(V, F, 1000), lambda: igl.decimate(Vf, Ff, 1000))
    yield ("decimate fertility.off to 1000 faces, qslim",
           lambda: op.decimate(V, F, 1000, "qslim"), lambda: igl.qslim(Vf, Ff, 1000))
    yield (f"signed_distance of {n}^3 points to the knight, winding",
           lambda: op.signed_distance(G, K, FK),
           lambda: igl.signed_distance(G, K, FK, igl.SIGNED_DISTANCE_TYPE_WINDING_NUMBER))
    yield (f"signed_distance of {n}^3 points to the knight, pseudonormal",
           lambda: op.signed_distance(G, K, FK, "pseudonormal"),
           lambda: igl.signed_distance(G, K, FK, igl.SIGNED_DISTANCE_TYPE_PSEUDONORMAL))
    yield (f"marching_cubes of a {n}^3 grid",
           lambda: op.marching_cubes(S, G, (n, n, n)), lambda: igl.marching_cubes(S, G, n, n, n, 0.0))
    yield ("mesh_boolean cheburashka and knight, union",
           lambda: op.mesh_boolean(A, FA, K, FK, "union"),
           lambda: igl.copyleft.cgal.mesh_boolean(A, FA, K, FK, "union"))


def main(repeats):
    print(f"{'step':62s} {'igltut':>8s} {'libigl':>8s} {'ratio':>6s}")
    for name, ours, theirs in rows():
        a, b = best_of(ours, repeats), best_of(theirs, repeats)
        print(f"{name:62s} {a:8.3f} {b:8.3f} {a / b:6.2f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
