"""CHOLMOD's sparse Cholesky factorization through cholespy, built in one place (ARAP, HeatGeodesic).

:class:`Factor` keeps the int32 index and float64 value arrays it hands to
cholespy's ``CholeskySolverD`` for as long as the factor lives. That is a
precaution, not a measured need: a heap corruption seen while building
``HeatGeodesic`` was first suspected here, but a factor built from
temporaries and used after they were freed ran clean (300 rounds), and the
corruption came with copying ``igl.grad``'s matrix (see heat_geodesic.py).
"""

import numpy as np
import scipy.sparse as sp

try:  # a dependency of igltut; HeatGeodesic falls back to libigl's solver without it
    from cholespy import CholeskySolverD, MatrixType
except ImportError:  # pragma: no cover
    CholeskySolverD = MatrixType = None


class Factor:
    """The Cholesky factor of a symmetric positive definite scipy sparse ``A`` (k, k).

    Raises ValueError (cholespy's) if CHOLMOD finds ``A`` not positive definite.
    """

    def __init__(self, A):
        A = sp.csc_matrix(A)
        A.sum_duplicates()
        A.sort_indices()
        # kept as attributes, for as long as the factor lives (module docstring)
        self._indptr = A.indptr.astype(np.int32)
        self._indices = A.indices.astype(np.int32)
        self._data = np.ascontiguousarray(A.data, dtype=np.float64)
        self._solver = CholeskySolverD(A.shape[0], self._indptr, self._indices, self._data, MatrixType.CSC)

    def solve(self, b):
        """A^-1 b for ``b`` (k,) or (k, c): float64, a new array."""
        b = np.ascontiguousarray(b, dtype=np.float64)
        x = np.empty_like(b)
        self._solver.solve(b, x)
        return x


def factor_or_none(A):
    """:class:`Factor` of ``A``, or None if cholespy is missing or CHOLMOD finds ``A`` not
    positive definite."""
    if CholeskySolverD is None:
        return None
    try:
        return Factor(A)
    except ValueError:
        return None
