"""Vertices in no face, carried through the operators that build new meshes.

The policy (issue 19), decided once for every operator and tested by
tests/test_contract.py: a vertex that no face uses is *carried through* where
the result has a natural value for it -- it keeps its position (subdivision,
flows, planarization), gets what its empty neighbourhood gives (0 area,
2 pi angle defect, zero rows of the matrices) or NaN where the quantity needs
a neighbourhood (normals, mean curvature, ambient occlusion) -- and is
*refused* with a ValueError naming ``V`` where the operator solves for every
vertex (eigenvectors, smoothing, harmonic maps, parametrizations, ARAP,
Direct Delta Mush), whose systems it would make singular.
"""

import numpy as np

from .. import _child, _progress, _validate


def subdivide_used(V, F, subdivide):
    """Run ``subdivide(V, F) -> (U, G)`` on the vertices the faces use; carry the others through unchanged.

    ``subdivide`` must return the input's vertices first (libigl's ``upsample``
    and ``loop`` do). The result keeps ``V``'s numbering: row ``i < n`` is
    vertex ``i`` (moved if the faces use it, unchanged if not), the new
    vertices follow.
    """
    loose = _validate.unreferenced(F, len(V))
    if not loose.any():
        return subdivide(V, F)
    used = np.flatnonzero(~loose)
    compact = np.full(len(V), -1, dtype=np.int64)
    compact[used] = np.arange(len(used))
    U, G = subdivide(V[used], compact[F])
    k = len(used)
    out = np.vstack([V, U[k:]])
    out[used] = U[:k]
    back = np.r_[used, len(V) + np.arange(len(U) - k)]
    return out, back[np.asarray(G, dtype=np.int64)]


def by_levels(V, F, levels, one_level, label, in_child_from):
    """``levels`` subdivisions, one libigl call ``one_level(V, F, 1)`` each (the same result as one
    call with ``levels``): the kernel's interrupt is heard between levels, and progress is shown. A
    level of at least ``in_child_from`` output faces runs in a child process (igltut._child), so
    that the interrupt is heard within it too."""
    with _progress.Progress(label, levels, "levels") as bar:
        for k in range(levels):
            V, F = _child.call(label, one_level, V, F, 1, long=4 * len(F) >= in_child_from)
            bar.update(k + 1)
    return V, F
