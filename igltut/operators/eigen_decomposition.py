import igl
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike
from scipy.linalg import eigh
from scipy.sparse.linalg import LinearOperator, eigsh, splu

from .. import _child, _validate
from .mass_matrix import vertex_areas


def eigen_decomposition(V: ArrayLike, F: ArrayLike, k: int) -> tuple[np.ndarray, np.ndarray]:
    r"""The ``k`` lowest-frequency eigenpairs of the Laplace-Beltrami operator.

    Solves the generalised eigenproblem

    .. math:: L u = -\lambda M u,

    with ``L`` the cotangent Laplacian (:func:`cotangent_laplacian`, negative
    semi-definite) and ``M`` the Voronoi mass matrix (:func:`mass_matrix`),
    the discrete form of :math:`\Delta u = -\lambda u` (Vallet & Lévy,
    "Spectral geometry processing with manifold harmonics", 2008). The
    eigenvalues are :math:`\ge 0`; on a closed or free-boundary (Neumann)
    surface the first is 0 with a constant eigenvector. On a sphere of
    radius *r* the next three are :math:`2/r^2`.

    libigl 2.6.3's ``igl.spectra.eigs`` gives the same pairs (chapter 2 compares
    them, in descending order); this uses SciPy's
    ``eigsh`` (ARPACK) in shift-invert mode (one sparse LU factorisation) around a small negative shift
    :math:`\sigma` (``-L - \sigma M`` is then positive definite), followed by a
    Rayleigh-Ritz step in the span of the vectors found, which makes them
    M-orthonormal to rounding error.

    Sign rule: an eigenvector is only defined up to sign; each column is
    flipped so that its entry of largest magnitude is positive (the first such
    entry if several are equal), so that the result is the same on every
    machine. For a repeated eigenvalue (the sphere's 2/r², three times) only
    the eigenspace is defined, not the basis within it.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Every vertex must be in a face (an isolated vertex has no area).
    k : int
        Number of eigenpairs, ``1 <= k < n``.

    Returns
    -------
    lam : (k,) float64
        Eigenvalues in ascending order.
    U : (n, k) float64
        Eigenvectors as columns, M-orthonormal: ``U.T @ M @ U = I``.

    Notes
    -----
    Scaling ``V`` by ``s`` divides the eigenvalues by ``s**2`` and, since
    ``M`` grows by ``s**2``, the M-orthonormal eigenvectors by ``s``; the
    computation runs on ``V`` divided by a power of two near its size
    (:func:`igltut._validate.normalize`), so that any size from 1e-150 to
    1e150 gives these scaled answers. An eigenvalue that is zero up to
    rounding may then come back as a subnormal number or 0.
    """
    V, e = _validate.normalize(V)  # eigenvalues in units of 1 / 2**(2e), eigenvectors of 1 / 2**e
    V, F = _validate.surface(V, F)
    _validate.cotangents_defined(V, F, "eigen_decomposition")
    n = len(V)
    k = _validate.integer(k, "k", 1)
    if k >= n:
        raise ValueError(f"k must be smaller than the number of vertices ({n}), got {k}")
    area = vertex_areas(V, F, "voronoi")
    _validate.every_vertex_has_area(area)
    K = (-igl.cotmatrix(V, F)).tocsc()  # stiffness, positive semi-definite
    M = sp.diags(area, format="csc")
    sigma = -1e-8 * K.diagonal().sum() / area.sum()  # small against the first nonzero eigenvalue
    lam, U = _child.call("eigen_decomposition", _shift_invert_eigsh, K, M, sigma, k,
                         long=n >= _child.SOLVE_FROM // 5)  # many solves: seconds at 10k
    lam, R = eigh(U.T @ (K @ U), U.T @ (M @ U))  # Rayleigh-Ritz: ascending, M-orthonormal
    U = U @ R
    biggest = np.argmax(np.abs(U), axis=0)
    U *= np.sign(U[biggest, np.arange(k)])
    _validate.finite_result(lam, "eigen_decomposition")
    _validate.finite_result(U, "eigen_decomposition")
    # the first eigenvalue of a closed or free-boundary mesh is 0 up to rounding: let it underflow
    lam = _validate.rescale(lam, e, -2, "eigen_decomposition's eigenvalues", underflow=True)
    return lam, _validate.rescale(U, e, -1, "eigen_decomposition's eigenvectors")


def _shift_invert_eigsh(K, M, sigma, k):
    """The k eigenpairs of K u = lam M u nearest ``sigma``: ARPACK in shift-invert mode."""
    n = K.shape[0]
    # shift-invert: factor K - sigma M once (a symmetric fill-reducing order; eigsh's own default,
    # COLAMD, makes 1.6 times the fill on beetle.off)
    factor = splu(K - sigma * M, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                  options={"SymmetricMode": True})
    OPinv = LinearOperator((n, n), matvec=factor.solve, dtype=np.float64)
    rng = np.random.default_rng(0)  # a fixed start vector: the same iterations on every run
    return eigsh(K, k=k, M=M, sigma=sigma, which="LM", OPinv=OPinv, v0=rng.standard_normal(n))
