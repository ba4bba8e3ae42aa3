import igl
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .. import _progress, _validate
from ._rotations import closest_rotations

#: an iteration that moves no vertex by more than this (in units of the mesh's size) is a fixed point
FIXED_POINT = 1e-13
#: most iterations of one solve (each is one sparse back-substitution and n small SVDs)
MAX_ITERATIONS = 10**6

#: energy name -> how many rotation groups each face-edge term belongs to
ENERGIES = {"spokes_and_rims": 3, "spokes": 2, "elements": 1}


class ARAP:
    r"""As-rigid-as-possible deformation (Sorkine & Alexa 2007): precompute once, solve many times.

    The deformed positions ``U`` minimise

    .. math:: E(U) = \min_{R_1..R_r \in SO(3)} \sum_{r} \sum_{(i, j) \in \mathcal{E}_r}
              c_{ij} \, \lVert (u_i - u_j) - R_r (v_i - v_j) \rVert^2

    with the handle vertices fixed: each group of edges :math:`\mathcal{E}_r`
    should move by one rotation :math:`R_r`. ``c_ij`` is half the cotangent
    of the angle opposite edge *ij* in its face. The groups (``energy``):

    - ``"spokes_and_rims"``: per vertex, every edge of every face around it
      (Chao et al. 2010; libigl's default for surfaces, better behaved);
    - ``"spokes"``: per vertex, the edges to its neighbours (the paper's
      energy; with negative cotangent weights, from obtuse angles, it can
      go below zero and the rest pose need not be its minimum);
    - ``"elements"``: per face, its three edges.

    :meth:`solve` alternates the paper's two steps. *Local*: the best
    rotation of each group for the current ``U``, from the SVD of its 3 x 3
    covariance :math:`S_r = \sum c_{ij} e_{ij} e_{ij}'^T`. *Global*: the
    positions for those rotations, the linear system

    .. math:: -g L\, U = b(R), \qquad b_i = \sum_{\text{terms } (i, j)} c_{ij} \Big(\sum_{r \ni (i, j)} R_r\Big) (v_i - v_j)

    (``L`` the cotangent Laplacian, ``g`` the number of groups holding each
    edge term) restricted to the free vertices, whose matrix is factored
    here, once. Neither step can increase ``E``, so the energy decreases
    monotonically; the rest pose with unmoved handles is a fixed point, and
    a rigid motion of all handles converges to that rigid motion.

    Written in numpy and scipy, in double precision throughout: libigl
    2.6.3's ``arap_solve`` drifts by about 5e-7 of the mesh's size per
    iteration even at the rest pose (its rotation fitting), so it is only a
    cross-check (see the tests and ``bench/bench_deformation.py``).

    Parameters
    ----------
    V : (n, 3) array_like of float
        Rest positions.
    F : (m, 3) array_like of int
    handles : (p,) array_like of int
        Vertices whose positions :meth:`solve` prescribes; each once, at least
        one in every connected piece of the mesh.
    energy : {"spokes_and_rims", "spokes", "elements"}

    Attributes
    ----------
    V, F : the validated rest mesh (float64 (n, 3), int64 (m, 3))
    handles : (p,) int64
    energies : list of float
        After :meth:`solve`: the energy of the starting guess, then after each iteration.
    stopped : str
        After :meth:`solve`: how it stopped ("converged after k iterations: ...",
        "ran all k iterations", or "interrupted").

    Notes
    -----
    A similarity ``x -> s R x + t`` applied to the rest mesh and to the
    handle positions moves the solution by the same similarity (and scales
    the energies by ``s**2``). Internally the solver works on positions
    divided by a power of two near the rest mesh's size
    (:func:`igltut._validate.normalize`), so any size from 1e-150 to 1e150
    works; an energy that is zero up to rounding may come back as a
    subnormal number or 0.
    """

    def __init__(self, V, F, handles, energy="spokes_and_rims"):
        self.V, self.F = _validate.surface(V, F)
        # the solver works in units of 2**e near the mesh's size (squared edge lengths fit float64)
        V, self._exponent = _validate.normalize(self.V)
        self._V = V
        n, m = len(self.V), len(self.F)
        self.handles = _validate.distinct_vertex_ids(handles, n, "handles")
        self.energy_type = _validate.choice(energy, "energy", tuple(ENERGIES))
        _validate.cotangents_defined(V, self.F, "ARAP")  # libigl's cotangent Laplacian
        _validate.anchored_components(self.F, n, self.handles, "ARAP", "handles")
        F = self.F
        # term k of a face: the edge from corner a to corner b, opposite corner k
        self._ends = [((k + 1) % 3, (k + 2) % 3) for k in range(3)]
        cot = np.empty((m, 3))
        for k, (a, b) in enumerate(self._ends):
            x, y = V[F[:, a]] - V[F[:, k]], V[F[:, b]] - V[F[:, k]]
            cot[:, k] = np.einsum("ij,ij->i", x, y) / np.linalg.norm(np.cross(x, y), axis=1)
        self._c = 0.5 * cot
        self._e = self._edges(V)
        start = np.concatenate([F[:, a] for a, _ in self._ends])   # term index k * m + f
        end = np.concatenate([F[:, b] for _, b in self._ends])
        terms = np.arange(3 * m)
        # signed incidence: the global step's right-hand side gathers +w at b and -w at a
        self._signed = sp.csr_matrix((np.r_[np.ones(3 * m), -np.ones(3 * m)],
                                      (np.r_[end, start], np.r_[terms, terms])), shape=(n, 3 * m))
        if energy == "spokes_and_rims":   # group of vertex v: all terms of the faces around v
            faces = np.tile(np.arange(m), 3)
            self._groups = sp.csr_matrix((np.ones(3 * m), (F.T.ravel(), faces)), shape=(n, m)) @ \
                sp.csr_matrix((np.ones(3 * m), (faces, terms)), shape=(m, 3 * m))
        elif energy == "spokes":          # group of vertex v: the terms that end at v
            self._groups = abs(self._signed)
        else:                             # group of face f: its three terms
            self._groups = sp.csr_matrix((np.ones(3 * m), (np.tile(np.arange(m), 3), terms)),
                                         shape=(m, 3 * m))
        self._groups = self._groups.tocsr()
        self._groups_t = self._groups.T.tocsr()
        L = igl.cotmatrix(V, F)
        K = (-ENERGIES[energy] * L).tocsr()
        free = np.setdiff1d(np.arange(n), self.handles)
        self._free = free
        self._K_fb = K[free][:, self.handles]
        self._solve = spla.factorized(K[free][:, free].tocsc()) if len(free) else None
        self.energies = []
        self.stopped = "not solved yet"

    def _edges(self, U):
        """(3m, 3) edge vectors of the terms, term index k * m + f."""
        return np.concatenate([U[self.F[:, b]] - U[self.F[:, a]] for a, b in self._ends])

    def _local(self, U):
        """(size per group, covariance per group, edge vectors) for positions U."""
        e, d = self._e, self._edges(U)
        c = self._c.T.ravel()
        size = c * (np.einsum("tx,tx->t", d, d) + np.einsum("tx,tx->t", e, e))
        cov = (c[:, None, None] * e[:, :, None] * d[:, None, :]).reshape(-1, 9)
        return self._groups @ size, (self._groups @ cov).reshape(-1, 3, 3)

    def energy(self, U):
        """The ARAP energy E(U) of positions ``U`` ((n, 3) float), each group at its best rotation."""
        U = _validate.vertices(U, "U")
        if U.shape != self.V.shape:
            raise ValueError(f"U must have shape {self.V.shape}, got {U.shape}")
        return self._energy_in_units(self._to_units(U, "U"))

    def _to_units(self, X, what):
        return _validate.rescale(X, self._exponent, -1, f"{what} / size")

    def _energy_in_units(self, U):
        A, S = self._local(U)
        R = closest_rotations(S)
        E = float(A.sum() - 2 * np.einsum("rxy,ryx->", R, S))
        # the energy at a minimum is 0 up to rounding, which may underflow at the smallest sizes
        return _validate.rescale(E, self._exponent, 2, "ARAP energy", underflow=True)

    def solve(self, handle_positions, initial=None, iterations=10):
        """Deformed positions for the handles at ``handle_positions``.

        Parameters
        ----------
        handle_positions : (p, 3) array_like of float
            Where the handles go, in the order of ``handles``.
        initial : (n, 3) array_like of float or None
            Starting guess (a previous solution: warm start, as a slider
            does). None: the rest positions. Its handle rows are replaced by
            ``handle_positions``.
        iterations : int, 1 <= iterations <= 10**6
            At most this many local-global iterations; the solve stops early
            at a fixed point (an iteration that moves no vertex by more than
            1e-13 of the mesh's size), and ``self.stopped`` says how it
            stopped. The kernel's interrupt stops it within one iteration and
            leaves the object usable; a solve that runs longer than 1.5 s
            shows its progress.

        Returns
        -------
        U : (n, 3) float64
            The deformed positions; ``U[handles] == handle_positions``.
            ``self.energies`` holds the energy before and after each iteration.
        """
        bc = _validate.finite_matrix(handle_positions, "handle_positions", rows=len(self.handles), cols=3)
        bc = self._to_units(bc, "handle_positions")
        U = self._V.copy() if initial is None else _validate.vertices(initial, "initial")
        if U.shape != self.V.shape:
            raise ValueError(f"initial must have shape {self.V.shape}, got {U.shape}")
        if initial is not None:
            U = self._to_units(U, "initial").copy()
        iterations = _validate.integer(iterations, "iterations", 1, MAX_ITERATIONS)
        U[self.handles] = bc
        fixed = self._K_fb @ bc
        c = self._c.T.ravel()
        energies = []
        self.energies, self.stopped = energies, "interrupted"  # until the loop ends
        # one iteration is a few numpy calls: the kernel's interrupt is heard between them; U is a
        # copy, so an interrupted solve leaves the object as it was (energies: the iterations run)
        with _progress.Progress("ARAP.solve", iterations) as bar:
            for k in range(iterations):
                A, S = self._local(U)
                R = closest_rotations(S)
                E = float(A.sum() - 2 * np.einsum("rxy,ryx->", R, S))
                energies.append(_validate.rescale(E, self._exponent, 2, "ARAP energy", underflow=True))
                if self._solve is None:
                    self.stopped = "every vertex is a handle: nothing to solve"
                    break
                Rsum = (self._groups_t @ R.reshape(-1, 9)).reshape(-1, 3, 3)   # per term: sum of its groups' rotations
                rhs = self._signed @ (c[:, None] * np.einsum("txy,ty->tx", Rsum, self._e))
                new = self._solve(rhs[self._free] - fixed)
                moved = float(np.abs(new - U[self._free]).max())
                U[self._free] = new
                bar.update(k + 1, f"energy {energies[-1]:.6g}")
                if moved <= FIXED_POINT:
                    self.stopped = (f"converged after {k + 1} iterations: no vertex moved by more than "
                                    f"{FIXED_POINT:g} of the mesh's size")
                    break
            else:
                self.stopped = f"ran all {iterations} iterations"
        energies.append(self._energy_in_units(U))
        _validate.finite_result(U, "ARAP.solve")
        return _validate.rescale(U, self._exponent, 1, "ARAP.solve")

    def __repr__(self):
        return (f"ARAP({len(self.V)} vertices, {len(self.F)} faces, {len(self.handles)} handles, "
                f"energy={self.energy_type!r})")
