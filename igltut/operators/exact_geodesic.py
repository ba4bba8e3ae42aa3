import igl
import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from .. import _validate


@_validate.scale_normalized(1, finite=False)  # distances; inf where unreachable
def exact_geodesic(V, F, sources, targets=None):
    """Exact geodesic distances on the surface from a set of source vertices.

    The distance at a target is the length of the shortest path *on the
    surface* to the nearest source, computed exactly for the polyhedral
    surface by the window-propagation algorithm of Mitchell, Mount and
    Papadimitriou (1987), as implemented by Surazhsky et al. (2005) in libigl.

    libigl's signature is ``exact_geodesic(V, F, VS, FS, VT, FT)``: the
    libigl tutorial's positional call ``exact_geodesic(v, f, vs, vt)`` passes
    the targets as *source faces* and silently returns an empty array. This
    function takes vertex sources and targets only and passes them by keyword.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        An edge-manifold mesh (no edge in more than two faces) whose faces all
        have a positive area: libigl 2.6.3 crashes or never returns
        otherwise, so both are checked.
    sources : int or (s,) array_like of int
        Source vertices (at least one; each must belong to a face).
    targets : int or (t,) array_like of int, optional
        Vertices to measure; all ``n`` vertices by default.

    Returns
    -------
    D : (t,) float64
        Distance from each target to its nearest source (``(n,)`` by
        default). Targets that no path reaches (another connected
        component, or a vertex in no face) get ``inf``.
    """
    V, F = _validate.surface(V, F)
    _validate.manifold_edges(F)
    _validate.positive_areas(V, F, "exact_geodesic")  # libigl 2.6.3 can loop forever on a flat face
    n = len(V)
    sources = _validate.vertex_ids(sources, n, "sources")
    targets = np.arange(n) if targets is None else _validate.vertex_ids(targets, n, "targets")
    used = np.bincount(F.ravel(), minlength=n) > 0
    if not used[sources].all():
        bad = int(sources[~used[sources]][0])
        raise ValueError(f"sources has vertex {bad}, which belongs to no face of F")
    component = _vertex_components(F, n)
    reachable = np.isin(component[targets], component[sources]) & used[targets]
    D = np.full(len(targets), np.inf)
    if reachable.any():
        D[reachable] = igl.exact_geodesic(V, F, VS=sources, VT=targets[reachable])
    return D


def _vertex_components(F, n):
    """Connected component label of every vertex (edges of the faces; isolated vertices alone)."""
    i = F.ravel()
    j = np.roll(F, 1, axis=1).ravel()
    A = sp.coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    return connected_components(A, directed=False)[1]
