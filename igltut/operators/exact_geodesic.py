
import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate

#: vertices reached from which a call is forked (igltut._child): about a second here
IN_CHILD_FROM = 20_000


@_validate.scale_normalized(1, finite=False)  # distances; inf where unreachable
def exact_geodesic(V: ArrayLike, F: ArrayLike, sources: ArrayLike, targets: ArrayLike | None = None) -> np.ndarray:
    """Exact geodesic distances on the surface from a set of source vertices.

    The distance at a target is the length of the shortest path *on the
    surface* to the nearest source, computed exactly for the polyhedral
    surface by the window-propagation algorithm of Mitchell, Mount and
    Papadimitriou (1987): intervals ("windows") of each edge that share one
    unfolded source image are pushed across faces in order of their distance,
    so a target's distance is final once every window still queued is
    farther. The implementation is Kirsanov's (Surazhsky et al. 2005),
    through pygeodesic when it is installed (a dependency of igltut), else
    through libigl, which embeds the same code. libigl 2.6.3 also traces a
    path back from every target and returns that path's length, which
    costs 3 to 7 times the propagation (``bench/bench_geodesic.py``); the
    results agree to 1e-12 on the shipped meshes except ``bumpy.off``, whose
    traced paths come out up to 3.3e-7 longer than the propagated distance
    (which, unlike libigl's, is the same in both directions). Propagation
    stops as soon as every target is final. The checks and pygeodesic's
    mesh structure of the last mesh are kept, so that a second call on the
    same ``V`` and ``F`` (equal contents), such as a click that moves the
    source, skips them.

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
        component, or a vertex in no face) get ``inf``; so do targets beyond
        a vertex where faces meet only at a corner, which the algorithm does
        not cross (pygeodesic; libigl returns 0 there), or it raises
        ``ValueError`` when pygeodesic leaves such a target without a source.
    """
    V, F = _validate.surface(V, F)
    mesh = _checked(V, F)
    n = len(V)
    sources = _validate.vertex_ids(sources, n, "sources")
    targets = np.arange(n) if targets is None else _validate.vertex_ids(targets, n, "targets")
    if not mesh.used[sources].all():
        bad = int(sources[~mesh.used[sources]][0])
        raise ValueError(f"sources has vertex {bad}, which belongs to no face of F")
    reached = np.isin(mesh.component, mesh.component[sources]) & mesh.used
    reachable = reached[targets]
    D = np.full(len(targets), np.inf)
    if reachable.any():
        solver = mesh.solver(reached)
        long = int(reached.sum()) >= IN_CHILD_FROM
        if solver is None:
            D[reachable] = _child.call("exact_geodesic", igl.exact_geodesic, V, F, VS=sources,
                                       VT=targets[reachable], long=long)
        else:
            D[reachable] = _child.call("exact_geodesic", solver, sources, targets[reachable], long=long)
    return D


def _pygeodesic():
    """pygeodesic's ``geodesic`` module, or None when it is not installed (libigl is used then)."""
    try:
        from pygeodesic import geodesic
    except ImportError:
        return None
    return geodesic


class _Mesh:
    """A mesh that passed the geodesic checks: used vertices, components, and its pygeodesic solvers."""

    def __init__(self, V, F):
        _validate.manifold_edges(F)
        _validate.positive_areas(V, F, "exact_geodesic")  # libigl 2.6.3 can loop forever on a flat face
        self.V, self.F = V, F
        self.used = np.bincount(F.ravel(), minlength=len(V)) > 0
        self.component = _validate.vertex_pieces(F, len(V))
        self._solvers = {}  # reached components -> _Kirsanov

    def solver(self, reached):
        """The pygeodesic solver of the part of the mesh in ``reached`` (None without pygeodesic)."""
        pygeodesic = _pygeodesic()
        if pygeodesic is None:
            return None
        key = tuple(np.unique(self.component[reached]))
        if key not in self._solvers:
            self._solvers[key] = _Kirsanov(pygeodesic, self.V, self.F, reached)
        return self._solvers[key]


_last = {}  # content hash of (V, F) -> _Mesh: the last mesh, so that repeated calls skip the set-up


def _checked(V, F):
    """The :class:`_Mesh` of validated ``V``, ``F``; the last one is reused when their bytes are equal.

    A click that moves the source calls this again with the same mesh: its
    checks and pygeodesic's mesh structure (about 3% of a one-source
    propagation) are then not redone.
    """
    key = _validate.content_key(V, F)
    mesh = _last.get(key)
    if mesh is None:
        mesh = _Mesh(V.copy(), F.copy())
        _last.clear()
        _last[key] = mesh
    return mesh


_STALLED = ("exact_geodesic: the front from the sources did not reach every vertex connected to "
            "them; the exact algorithm cannot cross a vertex where faces meet only at a corner "
            "(a non-manifold vertex). libigl returns 0 there instead of a distance.")


class _Kirsanov:
    """pygeodesic's exact solver on the vertices in ``reached`` (a union of components).

    pygeodesic needs float64 positions and int32 faces numbered 0..k-1 without
    gaps (it prints an error and returns None otherwise), so the faces are
    renumbered onto the vertices in ``reached`` when some are left out.
    """

    def __init__(self, pygeodesic, V, F, reached):
        keep = np.flatnonzero(reached)
        self.new = None
        if len(keep) < len(V):
            self.new = np.full(len(V), -1, dtype=np.int64)
            self.new[keep] = np.arange(len(keep))
            V, F = V[keep], self.new[F[reached[F[:, 0]]]]
        self.algorithm = pygeodesic.PyGeodesicAlgorithmExact(
            np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int32))

    def __call__(self, sources, targets):
        if self.new is not None:
            sources, targets = self.new[sources], self.new[targets]
        # the targets are pygeodesic's stop points: the front stops once they are all final
        try:
            D, _ = self.algorithm.geodesicDistances(np.unique(sources).astype(np.int32),
                                                    targets.astype(np.int32))
        except OverflowError:  # a target got no source: pygeodesic's index of it overflows
            raise ValueError(_STALLED) from None
        if D is None:  # pragma: no cover - the checks above rule out what pygeodesic rejects
            raise RuntimeError("pygeodesic rejected the mesh (see the message it printed)")
        if not np.isfinite(D).all():  # the same stall, when the garbage source index fits an int
            raise ValueError(_STALLED)
        return D
