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
    elementwise operations on (k,) arrays. Any g > 0 leaves the limit as it
    is: after 3 scaled steps the iteration goes on with g = 1, which is
    cheaper. Matrices with det A <= 0 or nearly singular ones (det A /
    |A|_F^3 <= 1e-12: the polar factor is improper or ill-defined) and any
    not converged after 30 steps get the SVD formula. The matrices go
    through in blocks of 8192, whose scratch rows stay in the processor's
    cache, with every operation in place.
    """
    A = np.asarray(A, dtype=np.float64)
    k = A.shape[2]
    flat = A.reshape(9, k)
    R = np.empty((9, k))
    scratch = _Scratch(min(k, _BLOCK))
    svd = []
    for s in range(0, k, _BLOCK):
        X = R[:, s:s + _BLOCK]            # the block is iterated in place, in R
        w = scratch.view(X.shape[1])
        X[...] = flat[:, s:s + _BLOCK]
        with np.errstate(over="ignore", invalid="ignore"):   # entries beyond 1e102: inf, left to the SVD
            norm = np.sqrt(_dot(X, X, w, 1))
            _cofactors(X, w)
            det = _dot(X[:3], w.cof[:3], w, 2)
            newton = det > _SINGULAR * norm ** 3
        if not newton.all():               # (skipped when all go through Newton: few calls on a small mesh)
            norm[~newton] = 1.0
            X[:, ~newton] = _IDENTITY      # placeholders, for the SVD below
        X /= norm                          # |X|_F = 1: the polar factor is unchanged
        done = _newton(X, w)
        if not (newton.all() and done.all()):
            svd.append(s + np.flatnonzero(~(newton & done)))
    R = R.reshape(3, 3, k)
    rest = np.concatenate(svd) if svd else np.zeros(0, dtype=np.int64)
    if rest.size:
        R[:, :, rest] = _svd_rotations(A[:, :, rest].transpose(2, 0, 1)).transpose(1, 2, 0)
    return R


_BLOCK = 8192
_SCALED = 3          # scaled Newton steps; the unscaled ones after them are cheaper
_CHECK_FROM = 4      # convergence is checked from this step on (ARAP's covariances need 5 or 6)
_IDENTITY = np.eye(3).reshape(9, 1)
# entry 3 i + j of the cofactor matrix: X[i1, j1] X[i2, j2] - X[i1, j2] X[i2, j1]
_PAIRS = [(3 * _NEXT[i] + _NEXT[j], 3 * _AFTER[i] + _AFTER[j], 3 * _NEXT[i] + _AFTER[j], 3 * _AFTER[i] + _NEXT[j])
          for i in range(3) for j in range(3)]
_FACTORS = np.array(_PAIRS).T  # (4, 9): the rows of the four factors of all nine entries, gathered at once


class _Scratch:
    """Scratch arrays for a block of k matrices: ``cof`` (9, k), ``factors`` (4, 9, k), ``rows`` (4, k)."""

    def __init__(self, k):
        self.cof, self.factors, self.rows = np.empty((9, k)), np.empty((4, 9, k)), np.empty((4, k))

    def view(self, k):
        """Arrays for a block of k matrices: these if k is their width, else new ones (the last block)."""
        return self if k == self.cof.shape[1] else _Scratch(k)


def _cofactors(X, w):
    """The cofactor matrices of a (9, k) block, into ``w.cof``: X^-T = cof / det."""
    # four gathers and three operations on (9, k) arrays, not 27 on rows: on the few hundred
    # matrices of a small mesh the calls, not the arithmetic, take the time
    p, q, r, s = np.take(X, _FACTORS, axis=0, out=w.factors, mode="clip")  # "raise" would buffer out
    np.multiply(p, q, out=w.cof)
    w.cof -= np.multiply(r, s, out=p)
    return w.cof


def _dot(X, Y, w, row):
    """sum_i X[i] * Y[i] over the rows of two (j, k) blocks, into ``w.rows[row]`` (row 1, 2 or 3)."""
    return np.einsum("ij,ij->j", X, Y, out=w.rows[row])


def _newton(X, w):
    """Iterate a (9, k) block (|X|_F = 1, det > 0) in place to its polar factors; which converged, (k,) bool."""
    cof = w.cof
    norm2 = np.ones(X.shape[1])                 # |X|_F^2
    done = np.zeros(X.shape[1], dtype=bool)
    for step in range(_ITERATIONS):
        _cofactors(X, w)
        det = _dot(X[:3], cof[:3], w, 1)
        if step < _SCALED:
            c2 = _dot(cof, cof, w, 2)
            g = np.sqrt(np.sqrt(c2 / norm2) / det)
            X *= 0.5 * g
            cof *= 0.5 / (g * det)
            X += cof
            norm2 = np.einsum("ij,ij->j", X, X)
            continue
        cof /= det                               # X^-T
        cof -= X
        cof *= 0.5                               # the step X_next - X = (X^-T - X) / 2
        X += cof
        if step >= _CHECK_FROM:
            if done.all():                       # this was the one more step after the last converged
                break
            np.less_equal(_dot(cof, cof, w, 2), _CONVERGED ** 2, out=done)
    return done


def _svd_rotations(A):
    """R = U diag(1, 1, det(U V^T)) V^T for A = U diag(s) V^T, (k, 3, 3)."""
    U, _, Vt = np.linalg.svd(A)
    d = np.sign(np.linalg.det(np.matmul(U, Vt)))
    d[d == 0] = 1
    U[:, :, 2] *= d[:, None]
    return np.matmul(U, Vt)
