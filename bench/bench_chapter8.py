"""Chapter 8, part 1: triangulate, tetrahedralize, winding_number, read_tet_mesh (not a test).

Prints each igltut call beside libigl's own call on the same input, so the cost of the checks
(segment crossings, closedness, CGAL's self-intersection test, the MEDIT parser) shows:
- triangulate: the square with a hole refined to max_area 1e-4, min_angle 30;
- tetrahedralize: fertility.off with quality (igltut: validation + TetGen "pYQq1.414");
  the self-intersection test alone;
- winding_number: bunny.mesh's tet barycentres against the bunny, exact and fast;
- read_tet_mesh beside igl.readMESH on bunny.mesh.

Run: python bench/bench_chapter8.py [repeats]
"""

import sys

import igl
import igl.copyleft.cgal
import igl.copyleft.tetgen
import igl.triangle
import numpy as np

import igltut
from igltut import operators as op
from _timing import best_of


def row(name, seconds, reference=None):
    extra = f"   {seconds / reference:5.2f} x libigl" if reference else ""
    print(f"  {name:44s} {seconds:8.4f} s{extra}")


def main(repeats):
    P = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [.3, .3], [.7, .3], [.7, .7], [.3, .7]], float)
    E = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]])
    H = np.array([[0.5, 0.5]])
    n = len(op.triangulate(P, E, H, max_area=1e-4, min_angle=30)[1])
    print(f"triangulate, square with a hole, max_area 1e-4, min_angle 30 ({n} triangles):")
    ref = best_of(lambda: igl.triangle.triangulate(P, E, H, flags="Qq30a0.0001"), repeats)
    row("igl.triangle.triangulate", ref)
    row("igltut triangulate", best_of(lambda: op.triangulate(P, E, H, max_area=1e-4, min_angle=30), repeats), ref)

    V, F = igltut.read_mesh(igltut.data_path("fertility.off"))
    print(f"tetrahedralize, fertility.off ({len(F)} triangles):")
    ref = best_of(lambda: igl.copyleft.tetgen.tetrahedralize(V, F, flags="pYQq1.414"), repeats)
    row("igl.copyleft.tetgen.tetrahedralize", ref)
    row("igltut tetrahedralize", best_of(lambda: op.tetrahedralize(V, F), repeats), ref)
    row("  of which CGAL's self-intersection test",
        best_of(lambda: igl.copyleft.cgal.remesh_self_intersections(V, F, detect_only=True, first_only=True),
                repeats))

    path = str(igltut.data_path("bunny.mesh"))
    BV, BT, BF = igltut.read_tet_mesh(path)
    Q = BV[BT].mean(axis=1)
    print(f"winding numbers, bunny.mesh: {len(Q)} tet barycentres, {len(BF)} triangles:")
    ref = best_of(lambda: igl.winding_number(BV, BF, Q), repeats)
    row("igl.winding_number", ref)
    row("igltut winding_number", best_of(lambda: op.winding_number(BV, BF, Q), repeats), ref)
    ref = best_of(lambda: igl.fast_winding_number(BV, BF, Q), repeats)
    row("igl.fast_winding_number", ref)
    row("igltut winding_number(exact=False)", best_of(lambda: op.winding_number(BV, BF, Q, exact=False), repeats), ref)

    print("read a MEDIT .mesh (bunny.mesh, 1.1 MB):")
    ref = best_of(lambda: igl.readMESH(path), repeats)
    row("igl.readMESH", ref)
    row("igltut read_tet_mesh", best_of(lambda: igltut.read_tet_mesh(path), repeats), ref)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
