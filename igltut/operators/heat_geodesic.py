import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _validate
from . import _cholmod
from .average_edge_length import average_edge_length


class HeatGeodesic:
    r"""Approximate geodesic distances by the heat method: factor once, then one cheap solve per source set.

    Crane, Weischedel and Wardetzky (2013), "Geodesics in heat": heat that
    flows from the sources for a short time ``t`` spreads along the surface,
    and the *direction* of its gradient points away from the sources almost
    exactly as the gradient of the distance does, even though its size is
    useless. So, in three linear steps,

    1. solve :math:`(M - t L)\,u = \delta_S` (one backward Euler step of the
       heat equation, ``M`` the mass matrix, ``L`` the cotangent Laplacian);
    2. on every face take the unit field :math:`X = -\nabla u / |\nabla u|`;
    3. solve the Poisson equation :math:`L\,\phi = \nabla\cdot X` and shift
       :math:`\phi` so that it is 0 at the sources.

    Both matrices depend only on the mesh and ``t``, so they are factored
    here, once; :meth:`distance` then costs two back-substitutions (three
    on a mesh with boundary) and a gradient, which is what makes a click-to-redraw interactive. As ``t``
    goes to 0 the smooth method becomes exact, but on a mesh a ``t`` well
    below the squared edge length keeps the heat in the first rings of
    triangles and a larger one smooths the distance around corners (the
    tests and ``notebooks/chapter1b.ipynb`` measure both); the paper's
    choice, used when ``t`` is None, is
    :math:`t = h^2` with ``h`` the mean edge length
    (:func:`average_edge_length`). The matrices are libigl's and the steps
    those of its ``heat_geodesics_precompute`` / ``heat_geodesics_solve``
    (the C++ tutorial's section 806; on a mesh with boundary the heat is the
    mean of its Neumann and Dirichlet solutions), the factors CHOLMOD's
    (cholespy): a click on 115k vertices in about 0.7 of libigl's time, the
    same distances to about 1e-13 (``_CholmodHeat``; timings in
    ``bench/bench_heat_geodesic.py``). Without cholespy, or if CHOLMOD
    finds a matrix not positive definite, libigl's own solver runs.
    Traps of libigl 2.6.3 that this class removes: ``heat_geodesics_solve`` crashes on a source
    index out of range, negative or an empty list, and returns finite
    distances on components that no source reaches (here ``inf``); its
    precomputation fails on some meshes with obtuse triangles whose
    matrices are all positive definite (its Cholesky factorization of the
    mean-constrained Poisson system; ``_meshes.perturbed_grid`` in the
    tests is one), which CHOLMOD factors here.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles whose cotangents are defined (no needles, no zero areas).
    t : float > 0, optional
        The heat's time step, in units of length**2 (it scales with ``V``
        squared). Default ``average_edge_length(V, F)**2``.
    intrinsic_delaunay : bool, default False
        False: the cotangent Laplacian of ``F`` itself (as the C++ tutorial
        does). With obtuse triangles its weights can be negative, which
        spoils the maximum principle but not the factorization: the
        Laplacian of linear finite elements stays negative semi-definite.
        Only where libigl's solver runs and fails (above) is a ValueError
        raised, and it suggests True.
        True: ``L`` and ``M`` of the intrinsic Delaunay triangulation of the
        same surface (edges flipped, lengths kept, until every cotangent
        weight is >= 0; Fisher et al. 2007; recommended by Crane, Weischedel
        and Wardetzky 2017, "The heat method for distance computation"),
        which libigl's solver also factors there. Which nearly cocircular edges it flips depends
        on rounding, so a rotated copy of a regular mesh can differ by about
        0.5% (measured on ``bumpy.off``), where False agrees to 1e-11.

    Attributes
    ----------
    t : float
        The time step used, in the units of ``V``.
    intrinsic_delaunay : bool
        Whether the Laplacian is that of the intrinsic Delaunay triangulation.

    Notes
    -----
    Scaling ``V`` by ``s`` (and ``t`` by ``s**2``) scales every distance by
    ``s``; rotations and translations change nothing. The factorization runs
    on ``V`` divided by a power of two near its size.
    """

    def __init__(self, V: ArrayLike, F: ArrayLike, t: float | None = None, intrinsic_delaunay: bool = False) -> None:
        V, e = _validate.normalize(V)
        V, F = _validate.surface(V, F)
        _validate.cotangents_defined(V, F, "HeatGeodesic")
        n = len(V)
        used = np.bincount(F.ravel(), minlength=n) > 0
        self._new = np.full(n, -1, dtype=np.int64)
        self._new[used] = np.arange(int(used.sum()))
        self._used, self._n, self._e = used, n, e
        self._component = _validate.vertex_pieces(F, n)
        pieces = np.unique(self._component[used], return_inverse=True)[1]  # numbered 0.. on U
        self._pieces = int(pieces.max()) + 1
        U, G = V[used], self._new[F]
        if t is None:
            t_unit = float(average_edge_length(U, G) ** 2)
        else:
            t_unit = _validate.rescale(_validate.positive_float(t, "t"), e, -2, "t / size**2")
        self.t = _validate.rescale(t_unit, e, 2, "t")
        self.intrinsic_delaunay = _validate.boolean(intrinsic_delaunay, "intrinsic_delaunay")
        self._solver = None
        if _cholmod.CholeskySolverD is not None:  # CHOLMOD: a click's solves in about 0.7 of libigl's time
            self._solver = _CholmodHeat.build(U, G, t_unit, self.intrinsic_delaunay, pieces)
        if self._solver is None:  # no cholespy, or CHOLMOD found a matrix not positive definite
            self._data = igl.HeatGeodesicsData()
            self._data.use_intrinsic_delaunay = self.intrinsic_delaunay
            try:
                igl.heat_geodesics_precompute(U, G, t_unit, self._data)
            except RuntimeError:  # libigl: "Precomputation failed" (a Cholesky factorization)
                hint = "" if self.intrinsic_delaunay else "; try intrinsic_delaunay=True"
                raise ValueError(f"HeatGeodesic: libigl could not factor the heat or Poisson system of "
                                 f"this mesh{hint}") from None

    def distance(self, sources: ArrayLike) -> np.ndarray:
        """Distance from every vertex to the nearest of ``sources``.

        Parameters
        ----------
        sources : int or (s,) array_like of int
            Source vertices (at least one, each in a face of ``F``).

        Returns
        -------
        D : (n,) float64
            Approximate geodesic distances, 0 at a single source (with
            several in one connected piece, their mean is 0 and each is
            close to 0); ``inf`` at vertices that no source reaches (another
            component, or a vertex in no face).
        """
        sources = np.unique(_validate.vertex_ids(sources, self._n, "sources"))
        if not self._used[sources].all():
            bad = int(sources[~self._used[sources]][0])
            raise ValueError(f"sources has vertex {bad}, which belongs to no face of F")
        S = self._new[sources]
        if self._solver is not None:
            d = self._solver.distance(S)
        else:
            d = igl.heat_geodesics_solve(self._data, S)
        if self._pieces == 1 and len(d) == self._n:  # one piece, every vertex in it: no inf
            D, reached = d, None
        else:
            hit = np.zeros(self._component.max() + 1, dtype=bool)
            hit[self._component[sources]] = True
            reached = hit[self._component] & self._used
            D = np.full(self._n, np.inf)
            D[self._used] = d
            D[~reached] = np.inf
        _validate.finite_result(D, "HeatGeodesic.distance", rows=reached,
                                why="the heat did not reach there (t too small for the mesh?)")
        return _validate.rescale(D, self._e, 1, "HeatGeodesic.distance")


def _pinned(A, rows):
    """``A`` (scipy sparse, square) with the rows and columns ``rows`` replaced by those of the
    identity: solving it with 0 at ``rows`` of the right-hand side solves the system of the other
    unknowns with those fixed at 0, without moving any vector into a smaller numbering."""
    keep = np.ones(A.shape[0])
    keep[rows] = 0.0
    K = sp.diags(keep)
    return (K @ A @ K + sp.diags(1.0 - keep)).tocsc()


def _edge_lengths(V, F):
    """(m, 3) float64: ``l[f, c]`` the length of the edge of face ``f`` opposite its corner ``c``."""
    return np.stack([np.linalg.norm(V[F[:, (c + 2) % 3]] - V[F[:, (c + 1) % 3]], axis=1) for c in range(3)], axis=1)


def _intrinsic_gradient(l, F, dblA, n):
    """(2m, n) sparse gradient on the triangles ``F`` (m, 3) of edge lengths ``l`` (m, 3), ``l[f, c]``
    opposite corner ``c`` (libigl's convention), double areas ``dblA`` (m,), each triangle laid
    out in its own plane.

    Corner 0 at the origin, corner 1 at ``(l2, 0)``, corner 2 at ``(x, dblA / l2)`` with
    ``x = (l1**2 + l2**2 - l0**2) / (2 l2)``; the hat function of corner ``c`` has gradient
    ``rot90(e_c) / dblA`` with ``e_c`` the edge opposite ``c``, counter-clockwise. Rows ``d * m + f``
    hold component ``d`` of face ``f`` (libigl's ``grad_intrinsic`` layout). The frames differ from
    face to face, which the heat method does not see: it only takes lengths and dot products of
    gradients within a face."""
    m = len(F)
    l0, l1, l2 = l[:, 0], l[:, 1], l[:, 2]
    P = np.zeros((m, 3, 2))
    P[:, 1, 0] = l2
    P[:, 2, 0] = (l1 * l1 + l2 * l2 - l0 * l0) / (2 * l2)
    P[:, 2, 1] = dblA / l2
    E = P[:, [2, 0, 1]] - P[:, [1, 2, 0]]  # e_c = p_{c+2} - p_{c+1}
    B = np.stack([-E[..., 1], E[..., 0]], axis=-1) / dblA[:, None, None]  # (m, 3 corners, 2)
    rows = np.arange(m)[:, None] + m * np.arange(2)[None, :]  # (m, 2)
    I = np.broadcast_to(rows[:, None, :], (m, 3, 2))
    J = np.broadcast_to(F[:, :, None], (m, 3, 2))
    return sp.csr_matrix((B.ravel(), (I.ravel(), J.ravel())), shape=(2 * m, n))


class _CholmodHeat:
    r"""libigl 2.6.3's ``heat_geodesics_solve`` with CHOLMOD factors (cholespy), on a mesh whose
    every vertex is in a face.

    Same matrices as libigl's ``heat_geodesics_precompute`` (``cotmatrix`` ``L``, Voronoi
    ``massmatrix`` ``M``, ``grad`` ``G`` (ng * m, n), ``doublearea`` ``a``; or their intrinsic
    Delaunay versions) and the same steps, for sources ``S``:

    1. :math:`(M - tL)\,u_N = \delta_S`; on a mesh with boundary ``b`` also :math:`u_D`, the
       same with :math:`u_D = 0` on ``b``, and :math:`u = (u_N + u_D)/2`;
    2. :math:`X_f = -(Gu)_f / |(Gu)_f|` (0 where :math:`(Gu)_f = 0`; the norm scaled by the
       largest component first where it is small, as libigl does everywhere);
    3. :math:`-L\,\phi = \tfrac12 G^\top \mathrm{diag}(a)\,X - \lambda\,\mathrm{diag}(M)`,
       the least-squares fit :math:`\min \sum_f \tfrac{a_f}{2} |(G\phi)_f - X_f|^2` with
       :math:`\lambda` making the right side sum to 0 on each connected piece (libigl's
       Lagrange multiplier for its constraint :math:`\mathrm{diag}(M)^\top \phi = 0`);
       solved with one vertex per piece fixed at 0;
    4. on each piece, :math:`\phi` minus its mean over the sources there, negated if its mean
       is negative.

    Libigl's factorization of its mean-constrained Poisson system is most of its
    precomputation (and fails on some meshes whose matrices are all positive definite); here
    every factor is a sparse Cholesky factor. The heat far from the sources can be ~1e-300, so
    step 2 scales before squaring where ``|Gu|`` is small. Agreement with libigl: ~1e-13
    relative on the tests' meshes (``tests/test_normals_heat_slim.py``).
    """

    @classmethod
    def build(cls, V, F, t, intrinsic_delaunay, pieces):
        """The factors for ``V`` (n, 3) float64, ``F`` (m, 3) int64 (every vertex in a face),
        ``t`` > 0, and ``pieces`` (n,) int, the connected piece of each vertex; None if CHOLMOD
        finds one of the matrices not positive definite."""
        if intrinsic_delaunay:
            L, l, Fi = igl.intrinsic_delaunay_cotmatrix(V, F)
            M = igl.massmatrix_intrinsic(l, Fi, igl.MASSMATRIX_TYPE_DEFAULT)
            a = igl.doublearea(l, 0.0)
            G = _intrinsic_gradient(l, Fi, a, len(V))
        else:
            L = igl.cotmatrix(V, F)
            M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_DEFAULT)
            a = igl.doublearea(V, F)
            # the gradient from the edge lengths, in each face's plane: what igl.grad gives up to a
            # rotation per face, which the heat method does not see. Not igl.grad itself: copying
            # or converting its matrix, then factoring with cholespy, corrupted the heap (an abort
            # or a segfault within 300 rounds on the octahedron, every time; not found without it)
            G = _intrinsic_gradient(_edge_lengths(V, F), F, a, len(V))
        self = cls()
        n, m = len(V), len(F)
        self.n, self.ng = n, G.shape[0] // m
        Q = (M - t * L).tocsc()
        boundary = np.unique(igl.boundary_facets(F)[0])
        self.boundary = boundary if len(boundary) else None
        self.first = np.unique(pieces, return_index=True)[1]  # one vertex per piece, fixed at 0
        self.neumann = _cholmod.factor_or_none(Q)
        self.dirichlet = _cholmod.factor_or_none(_pinned(Q, boundary)) if len(boundary) else None
        self.poisson = _cholmod.factor_or_none(_pinned(-L, self.first))
        if self.neumann is None or self.poisson is None or (len(boundary) and self.dirichlet is None):
            return None
        self.G = G
        self.div = (0.5 * G.T @ sp.diags(np.tile(a, self.ng))).tocsc()  # CSC: ~2x CSR's product here
        self.mass = M.diagonal()
        self.pieces = pieces if len(self.first) > 1 else None
        if self.pieces is None:
            self.mass_total = self.mass.sum()
        else:
            self.mass_total = np.bincount(pieces, self.mass)
        return self

    def distance(self, S):
        """(n,) float64: the heat method's distance from the vertices ``S`` (s,) int64, distinct."""
        u0 = np.zeros(self.n)
        u0[S] = 1.0
        u = self.neumann.solve(u0)
        if self.boundary is not None:
            u0[self.boundary] = 0.0
            u += self.dirichlet.solve(u0)
            u *= 0.5
        g = (self.G @ u).reshape(self.ng, -1)
        norm = np.sqrt(np.einsum("ij,ij->j", g, g))
        tiny = np.flatnonzero(norm < 1e-140)  # squares near or below 1e-300: scale first
        if len(tiny):
            gt = g[:, tiny]
            big = np.abs(gt).max(axis=0)
            zero = big == 0
            big[zero] = 1.0
            gt = gt / big
            norm[tiny] = np.where(zero, np.inf, big * np.sqrt(np.einsum("ij,ij->j", gt, gt)))
        X = g / -norm  # rows of -grad(u) / |grad(u)|, 0 where grad(u) is 0 (norm inf there)
        r = self.div @ X.ravel()
        if self.pieces is None:
            r -= self.mass * (r.sum() / self.mass_total)
        else:
            r -= self.mass * (np.bincount(self.pieces, r, len(self.first)) / self.mass_total)[self.pieces]
        r[self.first] = 0.0
        D = self.poisson.solve(r)
        if self.pieces is None:
            D -= D[S].mean()
            if D.mean() < 0:
                D = -D
        else:
            k = len(self.first)
            at = self.pieces[S]
            shift = np.bincount(at, D[S], k) / np.maximum(np.bincount(at, minlength=k), 1)
            D -= shift[self.pieces]
            sign = np.where(np.bincount(self.pieces, D, k) < 0, -1.0, 1.0)
            D *= sign[self.pieces]
        return D
