"""Sparse assembly of springs and dampers that join weighted groups of DOFs.

A link of coefficient c between the displacements a . u[a_dofs] and b . u[b_dofs] adds
c (a - b)(a - b)^T to the matrix: a rail pad between a rail node and a sleeper, a subgrade
spring between a ballast mass and the tube interpolated with its shape functions, a mooring
spring between the tube and the ground (b empty).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def links(a_dofs, a_w, b_dofs, b_w, coefficient, size: int) -> sp.csr_matrix:
    """Sum over links i of c_i (a_i - b_i)(a_i - b_i)^T; dofs and weights are (n_links, p)."""
    a_dofs, a_w = np.atleast_2d(a_dofs), np.atleast_2d(a_w)
    b_dofs = np.asarray(b_dofs, dtype=int).reshape(a_dofs.shape[0], -1)
    b_w = np.asarray(b_w, dtype=float).reshape(a_dofs.shape[0], -1)
    dofs = np.concatenate([a_dofs, b_dofs], axis=1)
    w = np.concatenate([a_w, -b_w], axis=1)
    n = dofs.shape[1]
    rows = np.repeat(dofs, n, axis=1).ravel()
    cols = np.tile(dofs, (1, n)).ravel()
    coefficient = np.broadcast_to(np.asarray(coefficient, dtype=float), (dofs.shape[0],))
    vals = (coefficient[:, None, None] * w[:, :, None] * w[:, None, :]).ravel()
    return sp.csr_matrix((vals, (rows, cols)), shape=(size, size))


def ground_links(dofs, w, coefficient, size: int) -> sp.csr_matrix:
    """Springs or dampers from weighted DOF groups to fixed ground."""
    dofs = np.atleast_2d(dofs)
    empty = np.zeros((dofs.shape[0], 0))
    return links(dofs, w, empty.astype(int), empty, coefficient, size)
