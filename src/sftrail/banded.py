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


def _substitute_vector(cb, b):
    """As ``_substitute`` for one right-hand side b (n,): the hot path of a time step."""
    kd = cb.shape[0] - 1
    n = b.shape[0]
    for j in range(n):
        b[j] /= cb[0, j]
        bj = b[j]
        for i in range(j + 1, min(n - 1, j + kd) + 1):
            b[i] -= cb[i - j, j] * bj
    for j in range(n - 1, -1, -1):
        acc = b[j]
        for i in range(j + 1, min(n - 1, j + kd) + 1):
            acc -= cb[i - j, j] * b[i]
        b[j] = acc / cb[0, j]
    return b


if njit is not None:
    _compiled = njit(cache=True, nogil=True)(_substitute)
    _compiled_vector = njit(cache=True, nogil=True)(_substitute_vector)
else:  # pragma: no cover
    _compiled = _compiled_vector = None
compiled_substitute_vector = _compiled_vector  # callable from other compiled code (fast solver)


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
            return self.solve_lapack(b)
        x = np.array(b, dtype=float, order="C", copy=True)
        if x.ndim == 1:
            return _compiled_vector(self.factor, x)
        return _compiled(self.factor, x.reshape(x.shape[0], -1)).reshape(x.shape)

    def solve_lapack(self, b):
        """The same solve by LAPACK pbtrs (a second, independent implementation)."""
        return sla.cho_solve_banded((self.factor, True), b, check_finite=False)


class InverseColumns:
    """Columns of A^-1 (responses to a unit load at one DOF), solved once and reused.

    The wheels stay on the same rail element for many time steps, so the responses to unit
    loads at that element's DOFs are computed when a wheel enters it and kept while in use:
    the same numbers as solving for the wheel loads at every step, for a fraction of the cost.
    """

    def __init__(self, solver: BandedCholesky, n: int, capacity: int = 64):
        self.solver = solver
        self.store = np.zeros((capacity, n))
        self.slot_of: dict[int, int] = {}
        self.dof_in = -np.ones(capacity, dtype=int)
        self.last_used = -np.ones(capacity, dtype=np.int64)
        self.clock = 0

    def rows(self, dofs) -> np.ndarray:
        """Slots (same shape as ``dofs``) of the columns for the given DOFs."""
        self.clock += 1
        flat = np.asarray(dofs).ravel()
        slots = np.empty(flat.size, dtype=int)
        for k, d in enumerate(flat.tolist()):
            s = self.slot_of.get(d)
            if s is None:
                s = int(np.argmin(self.last_used))
                if self.last_used[s] == self.clock:
                    raise RuntimeError("column cache too small for the DOFs of one step")
                if self.dof_in[s] >= 0:
                    del self.slot_of[int(self.dof_in[s])]
                unit = np.zeros(self.store.shape[1])
                unit[d] = 1.0
                self.store[s] = self.solver.solve(unit)
                self.slot_of[d] = s
                self.dof_in[s] = d
            self.last_used[s] = self.clock
            slots[k] = s
        return slots.reshape(np.shape(dofs))
