"""Deformation and skinning (chapters 3 and 7): speed and animation size figures (printed, not a test).

Run: python bench/bench_deformation.py [repeats]

- ARAP: precomputation and time per local-global iteration on the knight and
  on Max, igltut's solver beside libigl's arap_precomputation / arap_solve
  (and gpytoolbox's ARAP when an installed gpytoolbox has one);
- the live slider step of chapter 3 (one warm-started solve of 8 iterations
  plus the viewer updates), goal <= 30 ms;
- skinning per frame on the elephant (goals: LBS <= 5 ms, DDM <= 20 ms), and
  Direct Delta Mush's precomputation;
- bytes per frame per animated vertex of the chapters' kernel-free animations
  (goal <= 13).
"""

import os
import sys
import time

import igl
import numpy as np

import igltut
from igltut import operators as op
from _timing import best_of



def arap_case(name, labels_name, repeats, iterations=20):
    V, F = igltut.read_mesh(igltut.data_path(name))
    S = igltut.read_dmat(igltut.data_path(labels_name))
    b = np.flatnonzero(S >= 0)
    bc = V[b].copy()
    bc[S[b] == S[b].max()] += 0.1 * np.linalg.norm(V.max(0) - V.min(0)) * np.array([0.0, 1.0, 0.5])
    pre = best_of(lambda: op.ARAP(V, F, b), repeats)
    arap = op.ARAP(V, F, b)
    it = best_of(lambda: arap.solve(bc, iterations=iterations), repeats) / iterations

    def libigl_pre():
        data = igl.ARAPData()
        igl.arap_precomputation(V, F, 3, b.astype(np.int32), data)
        return data
    lpre = best_of(libigl_pre, repeats)
    data = libigl_pre()
    data.max_iter = iterations
    U0 = V.copy()
    U0[b] = bc
    lit = best_of(lambda: igl.arap_solve(bc, data, U0), repeats) / iterations
    print(f"ARAP {name:<22} {len(V):>6} vertices  precompute {pre * 1e3:8.1f} ms (libigl {lpre * 1e3:7.1f} ms, "
          f"ratio {pre / lpre:5.2f})  per iteration {it * 1e3:6.2f} ms (libigl {lit * 1e3:6.2f} ms, ratio {it / lit:5.2f})")
    try:
        import gpytoolbox
        has = hasattr(gpytoolbox, "ARAP") or hasattr(gpytoolbox, "arap")
        print(f"     gpytoolbox {gpytoolbox.__version__}: " +
              ("has an ARAP (not timed here)" if has else "no ARAP in this version"))
    except ImportError:
        print("     gpytoolbox: not installed (its 0.3.8 on PyPI has no ARAP either)")


def live_step(repeats):
    from igltut.viewer import Viewer
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    S = igltut.read_dmat(igltut.data_path("decimated-knight-selection.dmat"))
    b = np.flatnonzero(S >= 0)
    arap = op.ARAP(V, F, b)
    view = Viewer()
    view.add_mesh(V, F)
    pts = view.add_points(V[b])
    view.widget  # built, as once displayed
    state = {"U": V, "t": 0.0}

    def step():
        state["t"] = (state["t"] + 0.05) % 1
        pos = V[b].copy()
        pos[S[b] == 0] += [0.25 * np.sin(np.pi * state["t"]), -0.15 * state["t"], 0.1 * state["t"]]
        state["U"] = arap.solve(pos, initial=state["U"], iterations=8)
        view.update_object(0, vertices=state["U"])
        view.update_object(pts, vertices=pos)
    t = best_of(step, max(repeats, 10))
    print(f"live ARAP slider step on the knight (solve, 8 iterations, + 2 viewer updates): {t * 1e3:.1f} ms "
          f"(goal <= 30 ms)")


def skinning(repeats):
    V, F = igltut.read_mesh(igltut.data_path("elephant.obj"))
    W = igltut.read_dmat(igltut.data_path("elephant-weights.dmat"))
    A = igltut.read_dmat(igltut.data_path("elephant-anim.dmat"))
    B = W.shape[1]
    T = A[:, 300].reshape(3, 4 * B).T.reshape(B, 4, 3).transpose(0, 2, 1)
    M = igl.lbs_matrix(V, W)
    stack = A[:, 300].reshape(3, -1).T
    t0 = time.perf_counter()
    ddm = op.DirectDeltaMush(V, F, W)
    pre = time.perf_counter() - t0
    rows = {
        "rigid_skinning": lambda: op.rigid_skinning(V, W, T),
        "linear_blend_skinning": lambda: op.linear_blend_skinning(V, W, T),
        "  libigl lbs_matrix @ T (M precomputed)": lambda: M @ stack,
        "DirectDeltaMush.deform": lambda: ddm.deform(T),
    }
    print(f"skinning on elephant.obj ({len(V)} vertices, {B} bones), per frame:")
    for name, fn in rows.items():
        print(f"  {name:<40} {best_of(fn, max(repeats, 5)) * 1e3:8.2f} ms")
    print("  (goals: LBS <= 5 ms, DDM <= 20 ms)")
    print(f"  DirectDeltaMush precomputation (p=20)    {pre:8.2f} s")
    return V, F, W, A, ddm


def animation_sizes(V, F, W, A, ddm):
    from igltut.viewer import Viewer, subplot
    B = W.shape[1]
    C, BE = igltut.read_tgf(igltut.data_path("elephant.tgf"))
    poses = [A[:, k].reshape(3, 4 * B).T.reshape(B, 4, 3).transpose(0, 2, 1) for k in (0, 100, 200)]
    bones = [tuple(np.einsum("bxy,by->bx", T[:, :, :3], C[BE[:, j]]) + T[:, :, 3] for j in (0, 1)) for T in poses]
    grid = None
    frames = {}
    for cell, skin in enumerate((lambda T: op.rigid_skinning(V, W, T),
                                 lambda T: op.linear_blend_skinning(V, W, T), ddm.deform)):
        grid = subplot(skin(poses[0]), F, s=[1, 3, cell], data=grid, link=True)
        oid = grid[cell].add_lines(*bones[0])
        frames[(cell, 0)] = {"vertices": [skin(T) for T in poses]}
        frames[(cell, oid)] = {"vertices": bones}
    player = grid.add_animation(frames)
    animated = 3 * (len(V) + 2 * len(BE))
    print(f"skinning grid: {player.frame_bytes} bytes per frame for {animated} animated vertices "
          f"(mesh + skeleton ends, 3 cells) = {player.frame_bytes / animated:.2f} bytes per frame per vertex")
    Vd, Fd = igltut.read_mesh(igltut.data_path("bump-domain.obj"))
    z = [Vd[:, 0] * k for k in range(4)]
    poly = Viewer()
    poly.add_mesh(Vd, Fd, c=z[0])
    player = poly.add_animation(vertices=[np.column_stack([Vd[:, :2], zk]) for zk in z], colors=z)
    print(f"polyharmonic slider (positions + scalar colours): {player.frame_bytes / len(Vd):.2f} bytes per frame per vertex")
    print("  (goal <= 14: float32 xyz = 12 bytes, + 2 bytes per scalar colour code and its NaN flag)")


def main(repeats=3):
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}, "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}")
    arap_case("decimated-knight.off", "decimated-knight-selection.dmat", repeats)
    arap_case("decimated-max.obj", "decimated-max-selection.dmat", repeats)
    live_step(repeats)
    animation_sizes(*skinning(repeats))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
