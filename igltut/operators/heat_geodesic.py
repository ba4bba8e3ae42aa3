import igl
import numpy as np

from .. import _validate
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
    here, once; :meth:`distance` then costs two back-substitutions and a
    gradient, which is what makes a click-to-redraw interactive. As ``t``
    goes to 0 the smooth method becomes exact, but on a mesh a ``t`` well
    below the squared edge length keeps the heat in the first rings of
    triangles and a larger one smooths the distance around corners (the
    tests and ``notebooks/chapter1b.ipynb`` measure both); the paper's
    choice, used when ``t`` is None, is
    :math:`t = h^2` with ``h`` the mean edge length
    (:func:`average_edge_length`). This wraps libigl's
    ``heat_geodesics_precompute`` / ``heat_geodesics_solve`` (the C++
    tutorial's section 806; timings in ``bench/bench_heat_geodesic.py``).
    Traps of libigl 2.6.3 that this class removes: ``heat_geodesics_solve`` crashes on a source
    index out of range, negative or an empty list, and returns finite
    distances on components that no source reaches (here ``inf``).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles whose cotangents are defined (no needles, no zero areas).
    t : float > 0, optional
        The heat's time step, in units of length**2 (it scales with ``V``
        squared). Default ``average_edge_length(V, F)**2``.
    intrinsic_delaunay : bool, default False
        False: libigl factors the cotangent Laplacian of ``F`` itself (as
        the C++ tutorial does). On some meshes with obtuse triangles that
        factorization fails ("Precomputation failed" in libigl, a
        ValueError here; ``_meshes.perturbed_grid`` in the tests is one).
        True: ``L`` and ``M`` of the intrinsic Delaunay triangulation of the
        same surface (edges flipped, lengths kept, until every cotangent
        weight is >= 0; Fisher et al. 2007; recommended by Crane, Weischedel
        and Wardetzky 2017, "The heat method for distance computation"),
        which factors there. Which nearly cocircular edges it flips depends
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

    def __init__(self, V, F, t=None, intrinsic_delaunay=False):
        V, e = _validate.normalize(V)
        V, F = _validate.surface(V, F)
        _validate.cotangents_defined(V, F, "HeatGeodesic")
        n = len(V)
        used = np.bincount(F.ravel(), minlength=n) > 0
        self._new = np.full(n, -1, dtype=np.int64)
        self._new[used] = np.arange(int(used.sum()))
        self._used, self._n, self._e = used, n, e
        self._component = _validate.vertex_pieces(F, n)
        U, G = V[used], self._new[F]
        if t is None:
            t_unit = float(average_edge_length(U, G) ** 2)
        else:
            t_unit = _validate.rescale(_validate.positive_float(t, "t"), e, -2, "t / size**2")
        self.t = _validate.rescale(t_unit, e, 2, "t")
        self.intrinsic_delaunay = _validate.boolean(intrinsic_delaunay, "intrinsic_delaunay")
        self._data = igl.HeatGeodesicsData()
        self._data.use_intrinsic_delaunay = self.intrinsic_delaunay
        try:
            igl.heat_geodesics_precompute(U, G, t_unit, self._data)
        except RuntimeError:  # libigl: "Precomputation failed" (a Cholesky factorization)
            hint = "" if self.intrinsic_delaunay else "; try intrinsic_delaunay=True"
            raise ValueError(f"HeatGeodesic: libigl could not factor the heat or Poisson system of "
                             f"this mesh{hint}") from None

    def distance(self, sources):
        """Distance from every vertex to the nearest of ``sources``.

        Parameters
        ----------
        sources : int or (s,) array_like of int
            Source vertices (at least one, each in a face of ``F``).

        Returns
        -------
        D : (n,) float64
            Approximate geodesic distances, 0 at a single source (with
            several, their mean is 0 and each is close to 0); ``inf`` at
            vertices that no source reaches (another component, or a vertex
            in no face).
        """
        sources = np.unique(_validate.vertex_ids(sources, self._n, "sources"))
        if not self._used[sources].all():
            bad = int(sources[~self._used[sources]][0])
            raise ValueError(f"sources has vertex {bad}, which belongs to no face of F")
        D = np.full(self._n, np.inf)
        D[self._used] = igl.heat_geodesics_solve(self._data, self._new[sources])
        reached = np.isin(self._component, self._component[sources]) & self._used
        D[~reached] = np.inf
        _validate.finite_result(D, "HeatGeodesic.distance", rows=reached,
                                why="the heat did not reach there (t too small for the mesh?)")
        return _validate.rescale(D, self._e, 1, "HeatGeodesic.distance")
