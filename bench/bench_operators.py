"""Time each operator on the shipped meshes and print a table (not a test).

Run: python bench/bench_operators.py [repeats]
"""

import sys

import numpy as np

import igltut
from igltut import operators as op
from _timing import best_of

CASES = {
    "read_mesh": lambda V, F, path: igltut.read_mesh(path),
    "gaussian_curvature": lambda V, F, path: op.gaussian_curvature(V, F),
    "mass_matrix voronoi": lambda V, F, path: op.mass_matrix(V, F, "voronoi"),
    "cotangent_laplacian": lambda V, F, path: op.cotangent_laplacian(V, F),
    "laplacian_from_gradient": lambda V, F, path: op.laplacian_from_gradient(V, F),
    "gradient": lambda V, F, path: op.gradient(V, F),
    "mean_curvature": lambda V, F, path: op.mean_curvature(V, F),
    "principal_curvature": lambda V, F, path: op.principal_curvature(V, F),
    "mean_curvature_flow x10": lambda V, F, path: op.mean_curvature_flow(V, F, 10, 1e-3),
    "exact_geodesic (all)": lambda V, F, path: op.exact_geodesic(V, F, [0]),
    "average_edge_length": lambda V, F, path: op.average_edge_length(V, F),
}



def main(repeats=3):
    meshes = ["cow.off", "bunny_small.off"]
    loaded = {m: (igltut.data_path(m), *igltut.read_mesh(igltut.data_path(m))) for m in meshes}
    print(f"{'operator':26s}" + "".join(f"{m:>18s}" for m in meshes) + "   (best of %d, ms)" % repeats)
    for name, fn in CASES.items():
        row = [best_of(lambda: fn(V, F, p), repeats) * 1e3 for p, V, F in loaded.values()]
        print(f"{name:26s}" + "".join(f"{t:18.2f}" for t in row))
    _, V, F = loaded["bunny_small.off"]
    print("bunny_small.off: geodesic max from vertex 0 =", repr(float(np.max(op.exact_geodesic(V, F, 0)))))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
