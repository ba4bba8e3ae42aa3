"""How thin a triangle libigl's cotangent Laplacian survives: the measurement behind MIN_RELATIVE_HEIGHT.

libigl 2.6.3's ``cotmatrix`` takes the cotangents from the edge lengths. This
builds random thin triangles (needles and caps, height ``q`` times the longest
edge, q from 1e-12 to 1e-2) inside a closed, non-planar, randomly rotated fan,
and compares ``igl.cotmatrix`` with cotangents computed from the coordinates
(dot over cross product, accurate for needles). It prints, per decade of q,
how many results had NaN or inf, the largest and median error relative to the
largest entry, and the largest error times q**2 / eps. Not a test.

Run: python bench/needle_cotangents.py [trials]
"""

import sys
import warnings
from pathlib import Path

import igl
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _meshes import exact_cotangent_laplacian  # noqa: E402  (shared with tests/test_properties.py)


def thin_fan(rng, q):
    """Triangle (A, B, P) of relative height q: a cap (P above AB) or a needle (P near an end or beyond)."""
    x = rng.uniform(-0.2, 1.2) if rng.random() < 0.7 else rng.choice([1e-3, 1 - 1e-3, 1e-2])
    h = q * max(1.0, x * x, (1 - x) ** 2)
    z = rng.uniform(-0.3, 0.3)
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, z], [0, 1, -z], [x, h, 0], [0.5, 0.5, -1]], float)
    F = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [1, 0, 5], [2, 1, 5], [3, 2, 5], [0, 3, 5]])
    R = np.linalg.qr(rng.standard_normal((3, 3)))[0]
    return V @ R.T, F


def main(trials=3000):
    warnings.simplefilter("ignore")
    rng = np.random.default_rng(0)
    eps = np.finfo(float).eps
    rows = []
    for _ in range(trials):
        V, F = thin_fan(rng, 10 ** rng.uniform(-12, -2))
        cross = np.linalg.norm(np.cross(V[1] - V[0], V[4] - V[0]))
        longest2 = max(np.sum((V[a] - V[b]) ** 2) for a, b in ((0, 1), (1, 4), (4, 0)))
        L, ref = igl.cotmatrix(V, F).toarray(), exact_cotangent_laplacian(V, F)
        err = np.abs(L - ref).max() / np.abs(ref).max() if np.isfinite(L).all() else np.inf
        rows.append((cross / longest2, err))
    rows = np.array(rows)
    print(f"{'relative height q':>20} {'n':>5} {'NaN/inf':>8} {'max err':>9} {'median':>9} {'max err q^2/eps':>16}")
    for lo in range(-12, -2):
        sel = (rows[:, 0] >= 10.0**lo) & (rows[:, 0] < 10.0 ** (lo + 1))
        q, e = rows[sel, 0], rows[sel, 1]
        ok = np.isfinite(e)
        print(f"{f'[1e{lo}, 1e{lo + 1})':>20} {sel.sum():5d} {np.sum(~ok):8d} {e[ok].max():9.1e} "
              f"{np.median(e):9.1e} {np.max(e[ok] * q[ok] ** 2 / eps):16.2f}")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
