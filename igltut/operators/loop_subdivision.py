import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate
from ._unreferenced import by_levels, subdivide_used

#: peak memory per output face: libigl's, and a forked level's result on its way back (igltut._child;
#: measured, bench/bench_long_work.py)
PEAK_BYTES_PER_FACE = 280
#: output faces from which a level runs in a child process (about half a second here)
IN_CHILD_FROM = 500_000


@_validate.scale_normalized((1, None))  # positions (averages of vertices); faces
def loop_subdivision(V: ArrayLike, F: ArrayLike, levels: int = 1) -> tuple[np.ndarray, np.ndarray]:
    r"""Loop subdivision: split every triangle into four and smooth the vertices.

    The connectivity is that of :func:`upsample`; the positions are local
    averages (Loop 1987, "Smooth subdivision surfaces based on triangles").
    A new vertex on an interior edge ``(a, b)`` with opposite vertices ``c, d``
    is placed at ``3/8 (a + b) + 1/8 (c + d)``; an old vertex of valence
    ``k`` moves to ``(1 - k beta) v + beta sum of its neighbours``, with
    Warren's weights ``beta = 3/16`` for ``k = 3`` and ``3 / (8k)`` otherwise.
    Repeated, the surface converges to a smooth (C2 except at irregular
    vertices) limit surface. libigl's ``loop``.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        An edge-manifold triangle mesh.
    levels : int, >= 0
        At most as many as keep the ``m * 4**levels`` faces within 4 GiB.

    Returns
    -------
    U : (n', 3) float64
        Row ``i < n`` is vertex ``i`` moved; a vertex in no face keeps its
        position. New vertices follow.
    G : (m * 4**levels, 3) int64
    """
    V, F, levels = _validate.subdivision_inputs(V, F, levels)
    if levels == 0:
        return V.copy(), F.copy()
    _validate.allocation(PEAK_BYTES_PER_FACE * len(F) * 4**levels, "levels",
                         f"{len(F)} faces subdivided {levels} times")
    # vertices in no face keep their place and position (libigl's loop reads past them); one
    # level per libigl call, so that the kernel's interrupt is heard between levels
    return subdivide_used(V, F, lambda V, F: by_levels(V, F, levels, igl.loop, "loop_subdivision", IN_CHILD_FROM))
