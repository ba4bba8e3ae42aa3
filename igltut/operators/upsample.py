import igl

from .. import _validate


@_validate.scale_normalized((1, None))  # positions (averages of vertices); faces
def upsample(V, F, levels=1):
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
        The first ``n`` rows are ``V`` unchanged.
    G : (m * 4**levels, 3) int64
    """
    V, F, levels = _validate.subdivision_inputs(V, F, levels)
    if levels == 0:
        return V.copy(), F.copy()
    return igl.upsample(V, F, levels)
