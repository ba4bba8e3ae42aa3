import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .. import _progress, _validate
from ._rotations import polar_rotations


class DirectDeltaMush:
    r"""Direct Delta Mush skinning (Le & Lewis 2019, "Direct Delta Mush Skinning and Variants").

    Delta Mush (Mancewicz et al. 2014) smooths a linear-blend-skinned mesh
    and adds back, in a local frame, the details the smoothing removed; this
    fixes LBS's collapsing joints but needs an iterative smoothing every
    frame. Le & Lewis show that the whole pipeline collapses into one
    precomputed 4 x 4 matrix per vertex and bone, after which a pose costs
    about as much as LBS plus one 3 x 3 SVD per vertex. This is their
    variant 1 (rotations and translations smoothed separately), written
    with numpy and scipy (libigl 2.6.3's Python bindings no longer have it).

    **Precomputation** (here). With :math:`\bar u_k = (u_k, 1)` the
    homogeneous rest positions, :math:`\tilde L = D^{-1} L` the cotangent
    Laplacian normalised by its diagonal (rows sum to 0, diagonal 1), and
    the implicit smoothing operators

    .. math:: B = (I + \lambda \tilde L)^{-p}, \qquad C = (I + \kappa \tilde L)^{-p},

    .. math::
        \Psi_{ij} = \sum_k B_{ik} W_{kj} \, \bar u_k \bar u_k^T, \qquad
        p_i = \sum_k B_{ik} u_k, \qquad W'_{ij} = \sum_k C_{ik} W_{kj},

    .. math::
        \Omega_{ij} = (1 - \alpha)\, \Psi_{ij} + \alpha \, W'_{ij}
        \begin{pmatrix} p_i p_i^T & p_i \\ p_i^T & 1 \end{pmatrix}.

    ``B`` and ``C`` are never formed: each is applied as one Chebyshev
    polynomial in :math:`\tilde L` (its eigenvalues are real, in a known
    interval, see ``_smooth``), to the 10 distinct entries of each
    symmetric :math:`\bar u_k \bar u_k^T` times each bone's weights: ``10 B``
    columns at once. That is the cost of the precomputation.

    **Pose** (:meth:`deform`). For bone transforms :math:`M_j` (4 x 4),

    .. math::
        \sum_j M_j \Omega_{ij} = \begin{pmatrix} Q_i & q_i \\ p_i^T & 1 \end{pmatrix},
        \qquad Q_i - q_i p_i^T = U \Sigma V^T, \qquad R_i = U V^T,

    .. math:: t_i = q_i - R_i p_i, \qquad v_i' = R_i u_i + t_i.

    The rotations :math:`R_i` come from a scaled Newton polar iteration,
    vectorised over the vertices, with an SVD only for the few matrices
    where that is unsafe (``_rotations.polar_rotations``).

    A rigid motion of all bones moves every vertex rigidly, and the identity
    pose returns the rest mesh.

    Parameters
    ----------
    V : (n, 3) array_like of float
        Rest positions.
    F : (m, 3) array_like of int
    W : (n, B) array_like of float
        Skinning weights, each row summing to one (checked).
    p : int, >= 1
        Smoothing iterations (the paper's p; more: smoother, wider support).
    lambda_ : float, > 0
        Step of the smoothing of rotations (the paper's lambda).
    kappa : float, > 0
        Step of the smoothing of translations (the paper's kappa, below lambda).
    alpha : float in [0, 1]
        Blend between the two (0: variant 0, rotations and translations smoothed alike).

    Defaults are those of libigl's C++ tutorial example (p 20, lambda 3,
    kappa 1, alpha 0.8).

    A similarity ``S: x -> s R x + t`` applied to the rest mesh, with each
    bone transform conjugated (``S T_j S^-1``), moves the posed mesh by
    ``S``. The precomputation and the pose run on coordinates divided by a
    power of two near the rest mesh's size, so any size from 1e-150 to 1e150
    works.
    """

    def __init__(self, V: ArrayLike, F: ArrayLike, W: ArrayLike, p: int = 20, lambda_: float = 3.0, kappa: float = 1.0,
                 alpha: float = 0.8) -> None:
        self.V, self.F = _validate.surface(V, F)
        # precomputed in units of 2**e near the mesh's size (Psi holds squared coordinates)
        V, self._exponent = _validate.normalize(self.V)
        self.W = _validate.skinning_weights(W, len(self.V))
        self.p = _validate.integer(p, "p", 1)
        self.lambda_ = _validate.positive_float(lambda_, "lambda_")
        self.kappa = _validate.positive_float(kappa, "kappa")
        alpha = _validate.finite_matrix([alpha], "alpha", ndim=(1,))[0]
        if not 0 <= alpha <= 1:
            raise ValueError(f"alpha must be between 0 and 1, got {alpha}")
        self.alpha = float(alpha)
        unused = np.bincount(self.F.ravel(), minlength=len(self.V)) == 0
        if unused.any():
            raise ValueError(f"vertex {int(np.flatnonzero(unused)[0])} is in no face of F: "
                             "Direct Delta Mush smooths over the mesh and needs every vertex in a face")
        n, B = self.W.shape
        _validate.cotangents_defined(V, self.F, "DirectDeltaMush")
        L = igl.cotmatrix(V, self.F)
        D = sp.diags(L.diagonal())
        Ubar = np.hstack([V, np.ones((n, 1))])
        # the 10 distinct entries of each symmetric u u^T, times each bone's weight: (n, B * 10)
        rows, cols = np.triu_indices(4)
        X = (self.W[:, :, None] * (Ubar[:, rows] * Ubar[:, cols])[:, None, :]).reshape(n, -1)
        upper = self._smooth(D, L, self.lambda_, X, "lambda_").reshape(n, B, 10)
        Psi = np.empty((n, B, 4, 4))
        Psi[:, :, rows, cols] = upper
        Psi[:, :, cols, rows] = upper
        Wp = self._smooth(D, L, self.kappa, self.W, "kappa")
        P = Psi[:, :, :3, 3].sum(axis=1)              # p_i, the smoothed rest positions
        Pbar = np.hstack([P, np.ones((n, 1))])
        Omega = (1 - self.alpha) * Psi + self.alpha * Wp[:, :, None, None] * \
            (Pbar[:, :, None] * Pbar[:, None, :])[:, None]
        self._P = P
        self._P_components = np.ascontiguousarray(P.T)      # (3, n): components first, for the pose
        self._V_minus_P = np.ascontiguousarray((V - P).T)  # (3, n)
        _validate.finite_result(Omega.reshape(n, -1), "DirectDeltaMush",
                                why="the smoothing diverged (a zero cotangent diagonal: an isolated or flat vertex?)")
        # rows 4 j + a, columns n c + i: one product with the bones' [M_1 | M_2 | ...] poses all
        # vertices, and gives a (3, 4, n) stack whose (k,) slices the rotations work on
        self._Omega_matrix = np.ascontiguousarray(Omega.transpose(1, 2, 3, 0).reshape(4 * B, 4 * n))

    @property
    def Omega(self) -> np.ndarray:
        """(n, B, 4, 4) float64: the precomputed matrices Omega_ij, in the units of ``V``."""
        n, B = self.W.shape
        Omega = self._Omega_matrix.reshape(B, 4, 4, n).transpose(3, 0, 1, 2).copy()
        e = self._exponent  # rows and columns 0..2 carry a length each, row and column 3 none
        Omega[:, :, :3, :3] = _validate.rescale(Omega[:, :, :3, :3], e, 2, "DirectDeltaMush.Omega")
        Omega[:, :, :3, 3] = _validate.rescale(Omega[:, :, :3, 3], e, 1, "DirectDeltaMush.Omega")
        Omega[:, :, 3, :3] = _validate.rescale(Omega[:, :, 3, :3], e, 1, "DirectDeltaMush.Omega")
        return Omega

    def _smooth(self, D, L, step, X, name):
        """Apply B = (I + step D^-1 L)^-p to the columns of X, as one Chebyshev polynomial in the matrix.

        A = I + step D^-1 L is similar to the symmetric I + step S, S = |D|^-1/2 (-L) |D|^-1/2
        positive semi-definite, so its eigenvalues lie in [1, 1 + step * s] with s the
        Gershgorin bound of S. On that interval x^-p is expanded in Chebyshev polynomials
        until the coefficients fall below 1e-14 (x^-p <= 1 there): a few dozen sparse products
        with X (all its columns at once) instead of p sparse LU solves per column.
        """
        from numpy.polynomial import chebyshev
        d = np.abs(D.diagonal())
        scale = sp.diags(1 / np.sqrt(d))
        bound = float(np.max(abs(scale @ L @ scale).sum(axis=1)))
        lo, hi = 1.0, 1.0 + step * bound
        self._bounds = getattr(self, "_bounds", []) + [bound]
        mid, half = (hi + lo) / 2, (hi - lo) / 2
        degree = 8
        f = lambda t: (mid + half * t) ** -float(self.p)   # noqa: E731
        t = np.linspace(-1, 1, 4097)
        while True:
            c = chebyshev.chebinterpolate(f, degree)
            # x^-p is at most 1 there; rounding ~1e-15 (1e-14 in the coefficients from degree 256 on,
            # 1e-11 in the fit at 1024). Small last coefficients alone are not enough: for a steep
            # x^-p (p = 1000) the few nodes all miss the peak at x = 1, so the fit is checked too
            fits = np.abs(chebyshev.chebval(t, c) - f(t)).max() <= 1e-10
            if fits and (abs(c[-3:]).max() <= 1e-14 or degree >= 1024):
                break
            if degree >= 1024:
                raise ValueError(
                    f"DirectDeltaMush: p = {self.p} with {name} = {step:g} makes the smoothing "
                    f"(I + {name} L)^-p too steep for this mesh (a Chebyshev expansion of more than 1024 "
                    f"terms would be needed); use a smaller p or {name}")
            degree *= 2
        keep = np.flatnonzero(abs(c) > 1e-15)
        c = c[:keep[-1] + 1]
        op = (-L).tocsr().multiply(1 / d[:, None]).tocsr() * step  # step * D^-1 L as a positive operator
        def apply(Y):   # ((I + step D^-1 L) - mid I) / half, applied to Y
            return ((1 - mid) * Y + op @ Y) / half
        T_prev, T = X, apply(X)
        out = c[0] * T_prev + (c[1] * T if len(c) > 1 else 0)
        # one sparse product a term: the kernel's interrupt is heard between two, and a big mesh
        # shows its progress
        with _progress.Progress(f"DirectDeltaMush ({name})", len(c) - 1, "terms") as bar:
            for k in range(2, len(c)):
                T_prev, T = T, 2 * apply(T) - T_prev
                out = out + c[k] * T
                bar.update(k)
        self._degrees = getattr(self, "_degrees", []) + [len(c) - 1]
        return np.ascontiguousarray(out)

    def deform(self, T: ArrayLike) -> np.ndarray:
        """Posed positions for bone transforms ``T`` ((B, 3, 4) float, ``[R | t]`` per bone): (n, 3) float64."""
        B = self.W.shape[1]
        T = np.copy(_validate.bone_transforms(T, B))
        T[:, :, 3] = _validate.rescale(T[:, :, 3], self._exponent, -1, "T's translations / size")
        n = len(self.V)
        blocks = (T.transpose(1, 0, 2).reshape(3, 4 * B) @ self._Omega_matrix).reshape(3, 4, n)
        Q, q = blocks[:, :3], blocks[:, 3]                  # (3, 3, n) and (3, n)
        R = polar_rotations(Q - q[:, None, :] * self._P_components[None])   # R_i = U V^T for Q_i - q_i p_i^T = U Sigma V^T
        # v_i' = R_i u_i + t_i with t_i = q_i - R_i p_i, i.e. R_i (u_i - p_i) + q_i
        U = (np.einsum("xcn,cn->xn", R, self._V_minus_P) + q).T
        _validate.finite_result(U, "DirectDeltaMush.deform", why="the transforms are too large for float64")
        return _validate.rescale(U, self._exponent, 1, "DirectDeltaMush.deform")

    def __repr__(self):
        return (f"DirectDeltaMush({len(self.V)} vertices, {self.W.shape[1]} bones, p={self.p}, "
                f"lambda_={self.lambda_}, kappa={self.kappa}, alpha={self.alpha})")
