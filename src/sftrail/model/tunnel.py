"""The submerged floating tube: beam mesh, moorings, Rayleigh damping (paper Eqs. 1, 2, 6).

The tube is an Euler-Bernoulli beam pinned at both shores, held by one vertical spring of the
tether stiffness every ``mooring_spacing`` (not at the ends). Its damping is Rayleigh,
C = alpha M + beta K on the structural tube matrices, with the damping ratio reached at the
first dry tube frequency f1 and at ``damping_frequency_ratio`` * f1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..numerics import beam
from ..numerics.assembly import ground_links
from ..params import Tunnel


@dataclass(frozen=True)
class TubeMesh:
    length: float
    n_elements: int

    @property
    def element_length(self) -> float:
        return self.length / self.n_elements

    @property
    def n_dofs(self) -> int:
        return 2 * (self.n_elements + 1)

    @property
    def nodes(self) -> np.ndarray:
        return np.linspace(0.0, self.length, self.n_elements + 1)

    @property
    def midpoints(self) -> np.ndarray:
        return (np.arange(self.n_elements) + 0.5) * self.element_length

    @property
    def pinned_dofs(self) -> np.ndarray:
        """Vertical displacement at both shores (rotation free)."""
        return np.array([0, 2 * self.n_elements])

    def interpolation(self, x):
        return beam.interpolation(x, 0.0, self.element_length, self.n_elements)


def tube_mesh(tunnel: Tunnel, element_length: float) -> TubeMesh:
    """Uniform mesh with elements no longer than ``element_length``."""
    return TubeMesh(tunnel.length, max(4, int(np.ceil(tunnel.length / element_length - 1e-9))))


def mooring_positions(tunnel: Tunnel) -> np.ndarray:
    """Mooring stations at multiples of the spacing, strictly inside the tube, m."""
    n = int(np.floor(tunnel.length / tunnel.spacing - 1e-9))
    return tunnel.spacing * np.arange(1, n + 1)


def point_springs(x, stiffness: float, mesh: TubeMesh) -> sp.csr_matrix:
    """Stiffness of vertical springs to ground at positions x, interpolated with N(x)."""
    dofs, w = mesh.interpolation(x)
    return ground_links(dofs, w, stiffness, mesh.n_dofs)


def tube_matrices(tunnel: Tunnel, mesh: TubeMesh):
    """Structural stiffness (bending + moorings) and mass of the whole tube, tube-local DOFs."""
    dofs = beam.element_dofs(mesh.n_elements)
    l = mesh.element_length
    k = beam.assemble(beam.stiffness(tunnel.bending_stiffness, l), 1.0, dofs, mesh.n_dofs)
    k = k + point_springs(mooring_positions(tunnel), tunnel.mooring_stiffness, mesh)
    m = beam.assemble(beam.consistent_mass(tunnel.mass_per_length, l), 1.0, dofs, mesh.n_dofs)
    return k.tocsr(), m.tocsr()


def distributed_matrix(per_length, mesh: TubeMesh) -> sp.csr_matrix:
    """int N^T c N dx for a coefficient per element (added mass Eq. 7a, drag Eq. 7b)."""
    dofs = beam.element_dofs(mesh.n_elements)
    return beam.assemble(beam.consistent_mass(1.0, mesh.element_length), per_length, dofs, mesh.n_dofs)


def free_dofs(mesh: TubeMesh) -> np.ndarray:
    return np.setdiff1d(np.arange(mesh.n_dofs), mesh.pinned_dofs)


def natural_frequencies(k: sp.spmatrix, m: sp.spmatrix, count: int):
    """Lowest ``count`` natural frequencies (Hz) and mode shapes of K x = w^2 M x."""
    count = min(count, k.shape[0] - 2)
    # a fixed start vector: ARPACK's default is random, which would make runs differ in the last bits
    start = np.linspace(1.0, 2.0, k.shape[0])
    vals, vecs = spla.eigsh(k.tocsc(), k=count, M=m.tocsc(), sigma=0.0, which="LM", v0=start)
    order = np.argsort(vals)
    return np.sqrt(np.maximum(vals[order], 0.0)) / (2.0 * np.pi), vecs[:, order]


def normalised_shapes(shapes: np.ndarray) -> np.ndarray:
    """Mode shapes (mode, x) scaled so that each one's largest displacement is +1."""
    scale = shapes[np.arange(shapes.shape[0]), np.argmax(np.abs(shapes), axis=1)]
    return shapes / scale[:, None]


def rayleigh_coefficients(damping_ratio: float, f1: float, f2: float):
    """alpha (1/s) and beta (s) giving ``damping_ratio`` at frequencies f1 and f2 (Hz)."""
    w1, w2 = 2.0 * np.pi * f1, 2.0 * np.pi * f2
    if np.isclose(w1, w2):
        return damping_ratio * w1, damping_ratio / w1
    alpha = 2.0 * damping_ratio * w1 * w2 / (w1 + w2)
    beta = 2.0 * damping_ratio / (w1 + w2)
    return alpha, beta


def tube_damping(tunnel: Tunnel, mesh: TubeMesh, k: sp.spmatrix, m: sp.spmatrix):
    """Rayleigh damping matrix of the tube and its anchors (alpha, beta, f1)."""
    free = free_dofs(mesh)
    f1 = natural_frequencies(k[free][:, free], m[free][:, free], 1)[0][0]
    alpha, beta = rayleigh_coefficients(tunnel.damping_ratio, f1, tunnel.damping_frequency_ratio * f1)
    return (alpha * m + beta * k).tocsr(), alpha, beta, f1
