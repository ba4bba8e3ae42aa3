"""CHOLMOD's sparse Cholesky factorization through cholespy, with its input arrays kept alive.

cholespy's ``CholeskySolverD`` keeps pointers to the index and value arrays it
is built from and reads them again later; built from temporaries (as
``A.indptr.astype(np.int32)``), it reads freed memory. Measured: building
``HeatGeodesic`` 40 times in a row that way corrupted the heap (a segfault, or
glibc's "corrupted double-linked list") in 6 runs of 6, and in none once the
arrays were kept. :class:`Factor` keeps them for as long as the factor lives.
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
        # kept as attributes: the factor reads them for as long as it lives (module docstring)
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
