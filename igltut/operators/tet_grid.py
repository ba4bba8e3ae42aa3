import itertools

import numpy as np
from numpy.typing import ArrayLike

from .. import _validate


def tet_grid(n: int, lower: ArrayLike = (-1.0, -1.0, -1.0),
             upper: ArrayLike = (1.0, 1.0, 1.0)) -> tuple[np.ndarray, np.ndarray]:
    r"""A tetrahedral mesh of a box: ``n`` cubes per side, each split into six tetrahedra.

    The box ``[lower, upper]`` is divided into ``n^3`` equal cells (boxes) and
    every cell into the six tetrahedra around its main diagonal (Kuhn's, or
    Freudenthal's, triangulation): for each order ``(i, j, k)`` of the three
    axes, the tetrahedron walks from the cell's lowest corner one step along
    axis ``i``, then ``j``, then ``k``, ending at the highest corner. All
    cells are split the same way, so neighbouring cells agree on their
    shared square's diagonal and the mesh is conforming. Every tetrahedron
    is ordered to have positive volume, ``det[v1 - v0, v2 - v0, v3 - v0] > 0``.

    Parameters
    ----------
    n : int, 1 <= n <= 250
        Cells per side (250: 94 million tetrahedra, 3.4 GB with their points).
    lower, upper : (3,) array_like of float
        Opposite corners of the box, ``lower < upper`` on every axis.

    Returns
    -------
    TV : ((n + 1)**3, 3) float64
        Grid points, ``x`` varying fastest.
    TT : (6 n**3, 4) int64
        Tetrahedra, positively oriented.
    """
    n = _validate.integer(n, "n", 1, 250, " (the 6 n**3 tetrahedra would not fit in 4 GiB)")
    lo = _validate.point(lower, "lower")  # checked before any conversion or reshape
    hi = _validate.point(upper, "upper")
    if not (lo < hi).all():
        raise ValueError(f"lower must be below upper on every axis, got lower={lo.tolist()}, upper={hi.tolist()}")
    with np.errstate(over="ignore"):
        _validate.finite_values(hi - lo, "upper - lower")  # beyond 1.8e308 the grid points would be inf
    t = np.linspace(0.0, 1.0, n + 1)
    z, y, x = np.meshgrid(t, t, t, indexing="ij")
    TV = lo + (hi - lo) * np.column_stack([x.ravel(), y.ravel(), z.ravel()])

    stride = np.array([1, n + 1, (n + 1) ** 2])  # index step along x, y, z
    c = np.arange(n)
    cz, cy, cx = np.meshgrid(c, c, c, indexing="ij")
    base = (np.column_stack([cx.ravel(), cy.ravel(), cz.ravel()]) @ stride)  # lowest corner of each cell
    tets = []
    for order in itertools.permutations(range(3)):
        steps = np.cumsum([0] + [stride[a] for a in order])  # offsets of the four corners
        tet = base[:, None] + steps[None, :]
        if np.linalg.det(np.eye(3)[list(order)]) < 0:  # odd permutation: negative volume
            tet = tet[:, [0, 2, 1, 3]]
        tets.append(tet)
    TT = np.stack(tets, axis=1).reshape(-1, 4).astype(np.int64)
    return TV, TT
