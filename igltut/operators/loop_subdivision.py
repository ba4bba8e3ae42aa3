import igl

from .. import _validate


@_validate.scale_normalized((1, None))  # positions (averages of vertices); faces
def loop_subdivision(V, F, levels=1):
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
    G : (m * 4**levels, 3) int64
    """
    V, F, levels = _validate.subdivision_inputs(V, F, levels)
    if levels == 0:
        return V.copy(), F.copy()
    return igl.loop(V, F, levels)
