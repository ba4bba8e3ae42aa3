import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike

from .. import _progress, _validate
from . import _cholmod
from ._rotations import polar_rotations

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
    rotation of each group for the current ``U``, the rotation of the polar
    decomposition of its 3 x 3 covariance :math:`S_r = \sum c_{ij} e_{ij} e_{ij}'^T`. *Global*: the
    positions for those rotations, the linear system

    .. math:: -g L\, U = b(R), \qquad b_i = \sum_{\text{terms } (i, j)} c_{ij} \Big(\sum_{r \ni (i, j)} R_r\Big) (v_i - v_j)

    (``L`` the cotangent Laplacian, ``g`` the number of groups holding each
    edge term) restricted to the free vertices, whose matrix is factored
    here, once (a sparse Cholesky factor, CHOLMOD through cholespy). Neither
    step can increase ``E``, so the energy decreases monotonically; the rest
    pose with unmoved handles is a fixed point, and a rigid motion of all
    handles converges to that rigid motion.

    The covariances are linear in ``U`` and ``b`` is linear in the
    rotations: one sparse matrix ``C``, built here, gives all the
    covariances as ``C @ U``, and its transpose gathers ``b`` from the
    stacked rotations, so an iteration is two sparse products, the
    rotations (scaled Newton iterations for the polar factors, vectorized
    over the groups; the SVD where det S_r <= 0) and a back-substitution.
    Written in numpy, scipy and cholespy, in double precision throughout: libigl
    2.6.3's ``arap_solve`` drifts by about 5e-7 of the mesh's size per
    iteration even at the rest pose (its rotation fitting), so it is only a
    cross-check (see the tests and ``bench/bench_arap.py``).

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
        After :meth:`solve`: the energy of the starting guess, then after each
        iteration (the last one, which costs one more local step, is computed
        when first read).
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
    works; an energy or a coordinate that is zero up to rounding may come
    back as a subnormal number or 0.
    """

    def __init__(self, V: ArrayLike, F: ArrayLike, handles: ArrayLike, energy: str = "spokes_and_rims") -> None:
        self.V = _validate.vertices(V, "V")
        # the solver works in units of 2**e near the mesh's size (squared edge lengths fit float64)
        V, self._exponent = _validate.normalize(self.V)
        # surface and cotangents_defined on the scaled V (exactly V in another unit), once per mesh
        V, self.F = _validate.surface_once(V, F, "ARAP")
        self._V = V
        n, m = len(self.V), len(self.F)
        self.handles = _validate.distinct_vertex_ids(handles, n, "handles")
        self.energy_type = _validate.choice(energy, "energy", tuple(ENERGIES))
        _validate.anchored_components_once(self.F, n, self.handles, "ARAP", "handles")
        F = self.F
        # term t = k * m + f of face f: the edge from corner a to corner b, opposite corner k
        ends = [((k + 1) % 3, (k + 2) % 3) for k in range(3)]
        start = np.concatenate([F[:, a] for a, _ in ends])
        end = np.concatenate([F[:, b] for _, b in ends])
        e = V[end] - V[start]             # rest edge vectors
        # c: half the cotangent of the angle at corner k, between e_(k+2) and -e_(k+1) (|e_0 x e_1|: twice the area)
        E = e.reshape(3, m, 3)
        double_area = np.linalg.norm(np.cross(E[0], E[1]), axis=1)
        c = np.concatenate([-0.5 * np.einsum("ij,ij->i", E[(k + 1) % 3], E[(k + 2) % 3]) / double_area
                            for k in range(3)])
        ce = c[:, None] * e
        # the covariance of group r, S_r = sum c_t e_t d_t^T over its terms (d = U[end] - U[start]), is
        # linear in U: S_r[x, :] is row x * groups + r of C @ U, C = [C_0; C_1; C_2]
        if energy == "spokes":            # group of vertex v: the terms with an end at v
            terms = np.arange(3 * m)
            D = sp.csr_matrix((np.r_[np.ones(3 * m), -np.ones(3 * m)], (np.r_[terms, terms], np.r_[end, start])),
                              shape=(3 * m, n))   # D @ U: the edge vectors
            C = [abs(D).T @ sp.diags(ce[:, x]) @ D for x in range(3)]
        else:
            # face f's covariance is sum_l W[f, l] u_{F[f, l]}^T: corner l ends term (l + 1) % 3 and
            # starts term (l + 2) % 3
            ce = ce.reshape(3, m, 3)
            W = np.stack([ce[(l + 1) % 3] - ce[(l + 2) % 3] for l in range(3)], axis=1)   # (m, 3, 3)
            rows = np.arange(0, 3 * m + 1, 3)
            C = [sp.csr_matrix((W[:, :, x].ravel(), F.ravel(), rows), shape=(m, n)) for x in range(3)]
            if energy == "spokes_and_rims":   # group of vertex v: all terms of the faces around v
                faces_of = sp.csr_matrix((np.ones(3 * m), (F.T.ravel(), np.tile(np.arange(m), 3))), shape=(n, m))
                C = [faces_of @ Cx for Cx in C]
            # "elements": the group of face f is its three terms
        C = self._scatter = sp.vstack(C).tocsr()
        g = ENERGIES[energy]              # the number of groups holding each term
        # g sum_t c_t |u_end - u_start|^2 = tr(U^T K U): K is -g times the cotangent Laplacian
        K = sp.csr_matrix((g * np.r_[c, c, -c, -c], (np.r_[start, end, start, end], np.r_[start, end, end, start])),
                          shape=(n, n))
        free = np.setdiff1d(np.arange(n), self.handles)
        self._free = free
        # the global step's right-hand side, b_i = sum_t c_t (sum of its groups' R) (v_i - v_j), is C^T
        # applied to the stacked rotations: the same matrix gathers what it scattered
        self._gather = C[:, free].T.tocsr()
        self._K = K
        self._K_fb = K[free][:, self.handles]
        self._rest_energy = g * float(np.dot(c, np.einsum("tx,tx->t", e, e)))   # tr(V^T K V)
        self._solve = _factor(K[free][:, free]) if len(free) else None
        self._energies: list[float] = []
        self._pending: np.ndarray | None = None
        self.stopped = "not solved yet"

    @property
    def energies(self) -> list[float]:
        """After :meth:`solve`: the energy of the starting guess, then after each iteration (list of float).

        The energy after the last iteration costs one more local step; it is
        computed when first read.
        """
        if self._pending is not None:
            U, self._pending = self._pending, None
            self._energies.append(self._energy_in_units(U))
        return self._energies

    def _rotations(self, U):
        """(A, R): the transposed covariances A[:, :, r] = S_r^T and the best rotations, both (3, 3, groups)."""
        A = np.ascontiguousarray((self._scatter @ U).T).reshape(3, 3, -1)
        return A, polar_rotations(A)      # R[:, :, r] maximises trace(R S_r)

    def _energy_from(self, U, A, R):
        """E(U) in solver units, from the covariances and rotations of U: sum g c (|d|^2 + |e|^2) - 2 sum tr(R S)."""
        E = float(np.vdot(U, self._K @ U)) + self._rest_energy - 2 * float(np.vdot(R, A))
        # the energy at a minimum is 0 up to rounding, which may underflow at the smallest sizes
        return _validate.rescale(E, self._exponent, 2, "ARAP energy", underflow=True)

    def energy(self, U: ArrayLike) -> float:
        """The ARAP energy E(U) of positions ``U`` ((n, 3) float), each group at its best rotation."""
        U = _validate.vertices(U, "U")
        if U.shape != self.V.shape:
            raise ValueError(f"U must have shape {self.V.shape}, got {U.shape}")
        return self._energy_in_units(self._to_units(U, "U"))

    def _to_units(self, X, what):
        return _validate.rescale(X, self._exponent, -1, f"{what} / size")

    def _energy_in_units(self, U):
        return self._energy_from(U, *self._rotations(U))

    def solve(self, handle_positions: ArrayLike, initial: ArrayLike | None = None, iterations: int = 10) -> np.ndarray:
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
        energies: list[float] = []
        self._energies, self._pending, self.stopped = energies, None, "interrupted"  # until the loop ends
        # one iteration is a few numpy calls: the kernel's interrupt is heard between them; U is a
        # copy, so an interrupted solve leaves the object as it was (energies: the iterations run)
        with _progress.Progress("ARAP.solve", iterations) as bar:
            for k in range(iterations):
                A, R = self._rotations(U)                                   # local step
                energies.append(self._energy_from(U, A, R))
                if self._solve is None:
                    self.stopped = "every vertex is a handle: nothing to solve"
                    break
                new = self._solve(self._gather @ R.reshape(3, -1).T - fixed)   # global step
                moved = float(np.abs(new - U[self._free]).max())
                U[self._free] = new
                bar.update(k + 1, f"energy {energies[-1]:.6g}")
                if moved <= FIXED_POINT:
                    self.stopped = (f"converged after {k + 1} iterations: no vertex moved by more than "
                                    f"{FIXED_POINT:g} of the mesh's size")
                    break
            else:
                self.stopped = f"ran all {iterations} iterations"
        self._pending = U             # the energy after the last iteration: computed when read
        _validate.finite_result(U, "ARAP.solve")
        # a coordinate below 1e-157 of the mesh's size is zero up to rounding: it may underflow
        return _validate.rescale(U, self._exponent, 1, "ARAP.solve", underflow=True)

    def __repr__(self):
        return (f"ARAP({len(self.V)} vertices, {len(self.F)} faces, {len(self.handles)} handles, "
                f"energy={self.energy_type!r})")


def _factor(A):
    """A solver for the symmetric positive definite system A x = b (scipy sparse A, b (k,) or (k, 3)).

    CHOLMOD's Cholesky through cholespy, chosen by measurement
    (``bench/bench_arap.py``): its back-substitution, which every iteration
    runs, is the fastest of those tried (SciPy's SuperLU, libigl's
    min_quad_with_fixed); libigl's factorization, run once, is faster.
    SuperLU if the factorization finds the matrix not positive definite
    (rounding on a nearly singular system).
    """
    cholesky = _cholmod.factor_or_none(A)
    return cholesky.solve if cholesky is not None else spla.splu(sp.csc_matrix(A)).solve
