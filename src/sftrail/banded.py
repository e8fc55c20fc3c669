"""Banded symmetric positive definite systems: one Cholesky factorisation, many solves.

The factor comes from LAPACK (``scipy.linalg.cholesky_banded``, lower form: ``cb[i - j, j] =
L[i, j]``). The triangular solves run in one compiled pass over the factor for all right-hand
sides at once (numba), which reads the factor twice per solve instead of twice per column;
without numba, LAPACK's ``pbtrs`` does the same work column by column.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

try:
    from numba import njit
except ImportError:  # pragma: no cover - numba is in environment.txt
    njit = None


def _substitute(cb, b):
    """Solve L L^T x = b in place; cb (kd + 1, n) lower band of L, b (n, m) C-ordered."""
    kd = cb.shape[0] - 1
    n, m = b.shape
    for j in range(n):
        d = cb[0, j]
        for r in range(m):
            b[j, r] /= d
        top = min(n - 1, j + kd)
        for i in range(j + 1, top + 1):
            lij = cb[i - j, j]
            for r in range(m):
                b[i, r] -= lij * b[j, r]
    for j in range(n - 1, -1, -1):
        top = min(n - 1, j + kd)
        for i in range(j + 1, top + 1):
            lij = cb[i - j, j]
            for r in range(m):
                b[j, r] -= lij * b[i, r]
        d = cb[0, j]
        for r in range(m):
            b[j, r] /= d
    return b


_compiled = njit(cache=True, nogil=True)(_substitute) if njit is not None else None


class BandedCholesky:
    """Cholesky factor of a symmetric positive definite banded matrix; solves many RHS at once."""

    def __init__(self, a: sp.spmatrix):
        low = sp.tril(a, format="coo")
        self.bandwidth = int((low.row - low.col).max()) if low.nnz else 0
        ab = np.zeros((self.bandwidth + 1, a.shape[0]))
        ab[low.row - low.col, low.col] = low.data
        self.factor = np.ascontiguousarray(sla.cholesky_banded(ab, lower=True, check_finite=False))

    def solve(self, b):
        """x with A x = b, for b of shape (n,) or (n, m)."""
        if _compiled is None:
            return sla.cho_solve_banded((self.factor, True), b, check_finite=False)
        x = np.array(b, dtype=float, order="C", copy=True)
        return _compiled(self.factor, x.reshape(x.shape[0], -1)).reshape(x.shape)

    def solve_lapack(self, b):
        """The same solve by LAPACK pbtrs (a second, independent implementation)."""
        return sla.cho_solve_banded((self.factor, True), b, check_finite=False)
