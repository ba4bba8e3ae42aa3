import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _validate
from ._unreferenced import by_levels, subdivide_used

#: peak memory per output face: libigl's, and a forked level's result on its way back (igltut._child;
#: measured, bench/bench_long_work.py)
PEAK_BYTES_PER_FACE = 150
#: output faces from which a level runs in a child process (about 1.5 s here: the way back of
#: its result costs about as much as the level up to 2 million faces)
IN_CHILD_FROM = 8_000_000


@_validate.scale_normalized((1, None))  # positions (averages of vertices); faces
def upsample(V: ArrayLike, F: ArrayLike, levels: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Midpoint subdivision: split every triangle into four, without moving any vertex.

    Each level adds a vertex at the midpoint of every edge and replaces each
    triangle by four (its three corners' triangles and the middle one), so
    the face count grows by 4 per level and the shape stays exactly the same
    piecewise-flat surface. libigl's ``upsample``.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    levels : int, >= 0
        Number of times to subdivide; at most as many as keep the
        ``m * 4**levels`` faces within 4 GiB.

    Returns
    -------
    U : (n', 3) float64
        The first ``n`` rows are ``V`` unchanged (vertices in no face too).
    G : (m * 4**levels, 3) int64
    """
    V, F, levels = _validate.subdivision_inputs(V, F, levels)
    if levels == 0:
        return V.copy(), F.copy()
    _validate.allocation(PEAK_BYTES_PER_FACE * len(F) * 4**levels, "levels",
                         f"{len(F)} faces subdivided {levels} times")
    # vertices in no face keep their place and position (libigl's upsample reads past them); one
    # level per libigl call, so that the kernel's interrupt is heard between levels
    return subdivide_used(V, F, lambda V, F: by_levels(V, F, levels, igl.upsample, "upsample", IN_CHILD_FROM))
