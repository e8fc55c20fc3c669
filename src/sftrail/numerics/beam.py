"""Euler-Bernoulli beam elements with Hermitian cubic shape functions (paper Eq. 2).

Nodal degrees of freedom are (w, theta): vertical displacement (m, upward) and rotation
(rad, dw/dx). An element of length l has DOFs [w1, theta1, w2, theta2].
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numba import njit


@njit(cache=True, nogil=True, inline="always")
def hermite(xi, length, out):
    """Hermitian cubics N(xi) into ``out`` (4,) at local coordinate xi = s/l in [0, 1] of an
    element of ``length`` (m): the one formula of the shape functions, compiled for both solvers."""
    x2 = xi * xi
    x3 = x2 * xi
    out[0] = 1.0 - 3.0 * x2 + 2.0 * x3
    out[1] = length * (xi - 2.0 * x2 + x3)
    out[2] = 3.0 * x2 - 2.0 * x3
    out[3] = length * (x3 - x2)


@njit(cache=True, nogil=True)
def _hermite_each(xi, length, out):
    for k in range(xi.size):
        hermite(xi[k], length, out[k])


def shape_functions(xi, length: float):
    """Hermitian cubics N(xi) (shape (..., 4)) at local coordinates xi = s/l in [0, 1]."""
    xi = np.asarray(xi, dtype=float)
    out = np.empty(xi.shape + (4,))
    _hermite_each(np.ascontiguousarray(xi).reshape(-1), float(length), out.reshape(-1, 4))
    return out


def stiffness(bending_stiffness: float, length: float) -> np.ndarray:
    """Element stiffness EI * int N''^T N'' dx (paper Eq. 2), N/m units per DOF pair."""
    l = length
    return bending_stiffness / l**3 * np.array([
        [12.0, 6 * l, -12.0, 6 * l],
        [6 * l, 4 * l**2, -6 * l, 2 * l**2],
        [-12.0, -6 * l, 12.0, -6 * l],
        [6 * l, 2 * l**2, -6 * l, 4 * l**2],
    ])


def consistent_mass(mass_per_length: float, length: float) -> np.ndarray:
    """Element matrix m * int N^T N dx: consistent mass (or added mass, or drag, Eq. 7)."""
    l = length
    return mass_per_length * l / 420.0 * np.array([
        [156.0, 22 * l, 54.0, -13 * l],
        [22 * l, 4 * l**2, 13 * l, -3 * l**2],
        [54.0, 13 * l, 156.0, -22 * l],
        [-13 * l, -3 * l**2, -22 * l, 4 * l**2],
    ])


def element_dofs(n_elements: int) -> np.ndarray:
    """Global DOF numbers (n_elements, 4) of a chain of beam elements."""
    first = 2 * np.arange(n_elements)
    return np.stack([first, first + 1, first + 2, first + 3], axis=1)


def assemble(element_matrix: np.ndarray, coefficients, dofs: np.ndarray, size: int) -> sp.csr_matrix:
    """Sum of ``coefficients[e] * element_matrix`` over elements placed at ``dofs[e]``."""
    coefficients = np.broadcast_to(np.asarray(coefficients, dtype=float), (dofs.shape[0],))
    rows = np.repeat(dofs, 4, axis=1).ravel()
    cols = np.tile(dofs, (1, 4)).ravel()
    vals = (coefficients[:, None, None] * element_matrix[None]).ravel()
    return sp.csr_matrix((vals, (rows, cols)), shape=(size, size))


def locate(x, origin: float, element_length: float, n_elements: int):
    """Element index and local coordinate xi of positions x on a uniform mesh from ``origin``."""
    s = (np.asarray(x, dtype=float) - origin) / element_length
    e = np.clip(np.floor(s).astype(int), 0, n_elements - 1)
    return e, s - e


def interpolation(x, origin: float, element_length: float, n_elements: int):
    """DOF numbers (n, 4) and weights (n, 4) giving w(x) = weights . u[dofs]."""
    e, xi = locate(x, origin, element_length, n_elements)
    return element_dofs(n_elements)[e], shape_functions(xi, element_length)


def gauss_points(order: int = 4):
    """Gauss-Legendre points on [0, 1] and weights summing to 1."""
    p, w = np.polynomial.legendre.leggauss(order)
    return 0.5 * (p + 1.0), 0.5 * w
