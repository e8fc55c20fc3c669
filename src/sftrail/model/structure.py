"""The coupled track-tube structure (paper Eq. 19 without the vehicle) and its linear solver.

Symmetric half model: the vertical problem is symmetric about the tube's vertical mid-plane,
so the model keeps one rail line, half the vehicle and half the tube (half its bending
stiffness, mass, mooring stiffness, added mass, drag and wave load). The tube's displacement
is the same as in the whole system, and all matrices stay symmetric.

The track ballast is tied to the tube by the subgrade springs and dampers, interpolated with
the tube's Hermite shape functions where the meshes differ; off the tube (and for the land
track) it is tied to rigid ground. DOFs are renumbered by reverse Cuthill-McKee so that the
effective stiffness is a narrow band, factorised once per time step size by banded Cholesky.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import reverse_cuthill_mckee

from . import tunnel as tube
from ..numerics.assembly import ground_links, links
from .hydrodynamics import added_mass_per_length
from ..params import Model
from .track import RAIL_LINES, TrackMesh, track_matrices, track_mesh

TUBE_SHARE = 1.0 / RAIL_LINES  # the modelled half carries this share of the tube


@dataclass
class Structure:
    track: TrackMesh
    mesh: tube.TubeMesh | None
    n: int                     # free DOFs
    position: np.ndarray       # global DOF -> solver row (-1 where constrained)
    stiffness: sp.csr_matrix   # solver order
    damping: sp.csr_matrix     # structural damping (track dampers + tube Rayleigh)
    mass: sp.csr_matrix        # dry mass (track + tube)
    added_mass: sp.csr_matrix  # hydrodynamic added mass of the tube share
    rayleigh: tuple[float, float, float]  # alpha (1/s), beta (s), anchor f1 (Hz)

    @property
    def n_track(self) -> int:
        return self.track.n_dofs

    @property
    def tube_mesh(self) -> tube.TubeMesh:
        """The tube's mesh, of a structure with a tube (the land track has none)."""
        if self.mesh is None:
            raise ValueError("the land track has no tube mesh")
        return self.mesh

    def tube_rows(self) -> np.ndarray:
        """Solver rows of the tube-local DOFs (-1 where pinned)."""
        return self.position[self.n_track:self.n_track + self.tube_mesh.n_dofs]

    def embed_tube(self, matrix: sp.spmatrix) -> sp.csr_matrix:
        """A tube-local matrix placed into solver order (pinned DOFs dropped)."""
        return _embed(sp.coo_matrix(matrix), self.tube_rows(), self.n)

    def rail_interpolation(self, x):
        dofs, w = self.track.rail_interpolation(x)
        return self.position[dofs], w

    def tube_operator(self, x) -> sp.csr_matrix:
        """Sparse operator giving the tube displacement (m) at positions x from solver DOFs."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if self.mesh is None:
            return sp.csr_matrix((x.size, self.n))
        dofs, w = self.mesh.interpolation(x)
        rows = self.tube_rows()[dofs]
        keep = rows >= 0
        r = np.repeat(np.arange(x.size)[:, None], 4, axis=1)
        return sp.csr_matrix((w[keep], (r[keep], rows[keep])), shape=(x.size, self.n))

    def drag_matrix(self, drag_per_element) -> sp.csr_matrix:
        """Linearised drag matrix (Eq. 7b) of the tube share, solver order."""
        if self.mesh is None:
            return sp.csr_matrix((self.n, self.n))
        return self.embed_tube(tube.distributed_matrix(TUBE_SHARE * np.asarray(drag_per_element), self.mesh))


def _embed(coo: sp.coo_matrix, rows_map: np.ndarray, n: int) -> sp.csr_matrix:
    r, c = rows_map[coo.row], rows_map[coo.col]
    keep = (r >= 0) & (c >= 0)
    return sp.csr_matrix((coo.data[keep], (r[keep], c[keep])), shape=(n, n))


def track_extent(model: Model) -> tuple[float, float]:
    """Track from the last wheelset at entry to the first at exit, plus the margin, m."""
    span = model.train.span(model.vehicle)
    margin = model.numerics.reference.track_margin
    return -(span + margin), model.tunnel.length + span + margin


def build(model: Model) -> Structure:
    """Assemble the track (on the tube or on rigid ground) and the tube, in solver order."""
    t = model.tunnel
    x_from, x_to = track_extent(model)
    tm = track_mesh(model.track, model.numerics.reference.rail_element_length, x_from, x_to)
    k_tr, c_tr, m_tr = track_matrices(model.track, tm)
    mesh = tube.tube_mesh(t, model.numerics.reference.tunnel_element_length) if t.present else None
    n_tube = mesh.n_dofs if mesh else 0
    size = tm.n_dofs + n_tube

    def grow(m):
        m = sp.coo_matrix(m)
        return sp.csr_matrix((m.data, (m.row, m.col)), shape=(size, size))

    k, c, m = grow(k_tr), grow(c_tr), grow(m_tr)
    added = sp.csr_matrix((size, size))
    rayleigh = (0.0, 0.0, float("nan"))
    xs = tm.sleeper_x
    ballast = tm.ballast_dof(np.arange(tm.n_sleepers))[:, None]
    one = np.ones((tm.n_sleepers, 1))
    on_tube = np.zeros(tm.n_sleepers, dtype=bool)
    if mesh is not None:
        k_t, m_t = tube.tube_matrices(t, mesh)
        c_t, alpha, beta, f1 = tube.tube_damping(t, mesh, k_t, m_t)
        rayleigh = (alpha, beta, f1)
        off = tm.n_dofs
        place = lambda a: _shift(a, off, size)  # noqa: E731
        k = k + TUBE_SHARE * place(k_t)
        m = m + TUBE_SHARE * place(m_t)
        c = c + TUBE_SHARE * place(c_t)
        ma = added_mass_per_length(model.hydro.added_mass_coefficient, model.sea.water_density, t.outer_diameter)
        added = TUBE_SHARE * place(tube.distributed_matrix(np.full(mesh.n_elements, ma), mesh))
        on_tube = (xs >= 0.0) & (xs <= t.length)
        if on_tube.any():
            dofs, w = mesh.interpolation(xs[on_tube])
            for coef, target in ((model.track.subgrade_stiffness, "k"), (model.track.subgrade_damping, "c")):
                part = links(ballast[on_tube], one[on_tube], dofs + off, w, coef, size)
                if target == "k":
                    k = k + part
                else:
                    c = c + part
    ground = ~on_tube
    k = k + ground_links(ballast[ground], one[ground], model.track.subgrade_stiffness, size)
    c = c + ground_links(ballast[ground], one[ground], model.track.subgrade_damping, size)

    constrained = np.zeros(size, dtype=bool)
    if mesh is not None:
        constrained[tm.n_dofs + mesh.pinned_dofs] = True
    free = np.flatnonzero(~constrained)
    pattern = (abs(k) + abs(m) + abs(c) + abs(added))[free][:, free].tocsr()
    order = reverse_cuthill_mckee(pattern, symmetric_mode=True)
    position = -np.ones(size, dtype=int)
    position[free[order]] = np.arange(free.size)

    def solver_order(a):
        return _embed(sp.coo_matrix(a), position, free.size)

    return Structure(track=tm, mesh=mesh, n=free.size, position=position,
                     stiffness=solver_order(k), damping=solver_order(c), mass=solver_order(m),
                     added_mass=solver_order(added), rayleigh=rayleigh)


def _shift(a, offset, size):
    a = sp.coo_matrix(a)
    return sp.csr_matrix((a.data, (a.row + offset, a.col + offset)), shape=(size, size))
