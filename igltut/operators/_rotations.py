import numpy as np

_ITERATIONS = 30     # scaled Newton reaches float64 accuracy in well under 10 steps for any sane condition
_CONVERGED = 1e-8    # a step below this (relative, Frobenius): one last step, quadratic, reaches ~1e-16
_SINGULAR = 1e-12    # det(A) / |A|_F^3 at or below this: left to the SVD
_NEXT, _AFTER = [1, 2, 0], [2, 0, 1]


def closest_rotations(S):
    """Rotations R maximising trace(R S) for a stack of 3 x 3 matrices S: (k, 3, 3) -> (k, 3, 3).

    With S = U diag(s) V^T, R = V diag(1, 1, det(V U^T)) U^T (the polar
    rotation; the sign flip keeps det R = +1, Kabsch 1976). See
    :func:`polar_rotations` for how it is computed.
    """
    S = np.asarray(S, dtype=np.float64)
    return polar_rotations(S.transpose(2, 1, 0)).transpose(2, 0, 1)


def polar_rotations(A):
    """The rotation of each polar decomposition, in "components first" layout: A (3, 3, k) -> R (3, 3, k).

    ``R[:, :, i]`` is the rotation closest to ``A[:, :, i]`` in the Frobenius
    norm (it maximises trace(R^T A)): with A = U diag(s) V^T,
    R = U diag(1, 1, det(U V^T)) V^T.

    Computed without an SVD where that is safe: when det A > 0 it is the
    orthogonal polar factor of A, the limit of the scaled Newton iteration
    X <- (g X + X^-T / g) / 2 from X = A, with g = sqrt(|X^-T|_F / |X|_F)
    (Higham, "Computing the polar decomposition with applications", SIAM J.
    Sci. Stat. Comput. 7(4), 1986); it converges quadratically, and X^-T is
    the cofactor matrix over the determinant, so each step is a few
    elementwise operations on (k,) arrays. Matrices with det A <= 0 or
    nearly singular ones (det A / |A|_F^3 <= 1e-12: the polar factor is
    improper or ill-defined) and any not converged after 30 steps get the
    SVD formula.
    """
    A = np.asarray(A, dtype=np.float64)
    k = A.shape[2]
    norm = np.sqrt(np.einsum("ijk,ijk->k", A, A))
    det = np.einsum("jk,jk->k", A[0], _cofactors(A)[0])
    newton = np.flatnonzero(det > _SINGULAR * norm ** 3)
    R = np.empty((3, 3, k))
    if newton.size:
        X = A[:, :, newton] / norm[newton]   # |X|_F = 1: the polar factor is unchanged
        done = np.zeros(newton.size, dtype=bool)
        for _ in range(_ITERATIONS):
            cof = _cofactors(X)
            inverse_t = cof / np.einsum("jk,jk->k", X[0], cof[0])
            g = np.sqrt(np.sqrt(np.einsum("ijk,ijk->k", inverse_t, inverse_t) / np.einsum("ijk,ijk->k", X, X)))
            X_next = 0.5 * (g * X + inverse_t / g)
            difference = X_next - X
            X = X_next
            if done.all():
                break
            done = np.einsum("ijk,ijk->k", difference, difference) <= _CONVERGED ** 2  # one more step, then stop
        R[:, :, newton] = X
        failed = np.ones(k, dtype=bool)
        failed[newton[done]] = False
        rest = np.flatnonzero(failed)
    else:
        rest = np.arange(k)
    if rest.size:
        R[:, :, rest] = _svd_rotations(A[:, :, rest].transpose(2, 0, 1)).transpose(1, 2, 0)
    return R


def _cofactors(X):
    """Cofactor matrices of a (3, 3, k) stack: X^-T = cof / det (entry by entry, each a (k,) array)."""
    cof = np.empty_like(X)
    for i in range(3):
        i1, i2 = _NEXT[i], _AFTER[i]
        for j in range(3):
            j1, j2 = _NEXT[j], _AFTER[j]
            np.subtract(X[i1, j1] * X[i2, j2], X[i1, j2] * X[i2, j1], out=cof[i, j])
    return cof


def _svd_rotations(A):
    """R = U diag(1, 1, det(U V^T)) V^T for A = U diag(s) V^T, (k, 3, 3)."""
    U, _, Vt = np.linalg.svd(A)
    d = np.sign(np.linalg.det(np.matmul(U, Vt)))
    d[d == 0] = 1
    U[:, :, 2] *= d[:, None]
    return np.matmul(U, Vt)
