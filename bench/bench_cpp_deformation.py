"""The C++ tutorial's 403, 404, 407 and 409 (chapters 3b and 7b): our calls beside libigl's (printed, not a test).

Run: python bench/bench_cpp_deformation.py [repeats]

- bounded biharmonic weights on hand.mesh (7,234 vertices, 29,998 tets, 20 bones): ours at the
  notebook's tolerance 1e-3 and the default 1e-6, and igl.bbw with the tutorial's 8 iterations;
  the time, and whether the raw weights keep the bounds and sum to one (igl.bbw's are returned
  unnormalised);
- dual-quaternion skinning on arm.obj beside linear blend skinning and igl.lbs_matrix's product
  (libigl 2.6.3 binds no dqs);
- biharmonic coordinates of the refined octopus beside the direct igl.biharmonic_coordinates call;
- a Kelvinlet brush on bumpy.off beside igl.kelvinlets (falloff 2, on ten vertices: it takes about
  half a second per vertex; its default falloff 1 did not return in 100 s on six points).
Times are the best of ``repeats`` runs (CPU time for the long BBW solves, wall time otherwise):
on a shared machine compare the ratios printed on one line.
"""

import sys
import time

import igl
import numpy as np

import igltut
from igltut import operators as op
from igltut import read_tet_mesh
from _timing import best_of


def cpu(fn):
    t = time.process_time()
    out = fn()
    return time.process_time() - t, out


def bbw():
    V, T, _ = read_tet_mesh(igltut.data_path("hand.mesh"))
    C, BE = igltut.read_tgf(igltut.data_path("hand.tgf"))
    b, bc = igl.boundary_conditions(V, T, C, np.zeros(0, np.int64), BE)
    for tol in (1e-3, 1e-6):
        t, W = cpu(lambda: op.bounded_biharmonic_weights(V, T, b, bc, tolerance=tol))
        print(f"BBW hand.mesh ours, tolerance {tol:.0e}: {t:6.1f} s CPU; values {W.min():.3g}..{W.max():.3g}, "
              f"row sums within {np.abs(W.sum(1) - 1).max():.0e} of 1")
    t, W = cpu(lambda: igl.bbw(V, T, b, bc, partition_unity=False, max_iter=8))
    s = W.sum(1)
    print(f"BBW hand.mesh igl.bbw, max_iter 8:     {t:6.1f} s CPU; values {W.min():.3g}..{W.max():.3g}, "
          f"row sums {s.min():.3g}..{s.max():.3g} (unnormalised)")


def dqs(repeats):
    V, F = igltut.read_mesh(igltut.data_path("arm.obj"))
    W = igltut.read_dmat(igltut.data_path("arm-weights.dmat"))
    c, a = np.array([0.6, -0.08, 0.07]), np.radians(150)
    R = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    T = np.tile(np.eye(3, 4), (W.shape[1], 1, 1))
    T[-1] = np.hstack([R, (c - R @ c)[:, None]])
    t_dqs = best_of(lambda: op.dual_quaternion_skinning(V, W, T), repeats)
    t_lbs = best_of(lambda: op.linear_blend_skinning(V, W, T), repeats)
    M = igl.lbs_matrix(V, W)
    stack = T.transpose(0, 2, 1).reshape(-1, 3)
    t_igl = best_of(lambda: M @ stack, repeats)
    print(f"DQS arm.obj {len(V)} vertices: {t_dqs * 1e3:6.2f} ms per pose; LBS {t_lbs * 1e3:6.2f} ms; "
          f"igl.lbs_matrix product {t_igl * 1e3:6.2f} ms (no dqs binding in libigl 2.6.3)")


def coordinates(repeats):
    V, T, _ = read_tet_mesh(igltut.data_path("octopus-low.mesh"))
    controls = np.arange(0, len(V), 3)
    ours = best_of(lambda: op.biharmonic_coordinates(V, T, controls), repeats)
    theirs = best_of(lambda: igl.biharmonic_coordinates(V, T, [[int(i)] for i in controls], 2), repeats)
    print(f"biharmonic coordinates octopus-low.mesh, {len(controls)} controls: ours {ours * 1e3:7.1f} ms, "
          f"igl.biharmonic_coordinates {theirs * 1e3:7.1f} ms (ratio {ours / theirs:4.2f})")


def kelvinlets(repeats):
    V, F = igltut.read_mesh(igltut.data_path("bumpy.off"))
    c, f = V[np.argmax(V[:, 2])], np.array([0.0, 0.0, 30.0])
    ours = best_of(lambda: op.kelvinlet(V, c, f, 2.0), repeats)
    few = V[:10]   # igl.kelvinlets takes seconds per ten points: timed on ten, once
    theirs = best_of(lambda: igl.kelvinlets(few, c, f, np.zeros((3, 3)), 2.0, 2.0, igl.BrushType.GRAB), 1)
    print(f"Kelvinlet grab bumpy.off: ours {ours / len(V) * 1e6:8.3f} us per vertex ({len(V)} vertices), "
          f"igl.kelvinlets (falloff 2) {theirs / len(few) * 1e6:10.0f} us per vertex (10 vertices); "
          f"its default falloff 1 did not return in 100 s on 6 points")


if __name__ == "__main__":
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    dqs(repeats)
    coordinates(repeats)
    kelvinlets(repeats)
    bbw()
