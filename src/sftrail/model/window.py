"""A length of track that travels with the vehicle (the fast solver's track, docs/model.md).

The rail, pads, sleepers, ballast and subgrade springs are those of ``track`` (Eqs. 15, 16),
meshed the same way, but only over the vehicle plus ``track_margin`` at both ends, and
measured from their base (the tube, or the ground): w_rel = w - u_base(x). Beyond the window
the track rides on its base, so both rail ends are held at w_rel = 0. When the vehicle has
moved one sleeper bay, the window moves one bay: the last bay is dropped, a bay at rest
relative to the base is added ahead. The bays are identical, so the window's matrices never
change and are factorised once.

DOFs are ordered bay by bay, [rail nodes of the bay (w, theta), sleeper, ballast], which
keeps the band narrow and makes a move one shift of the state vectors by one bay's DOFs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..numerics.assembly import ground_links
from ..params import Track
from .track import TrackMesh, track_matrices


@dataclass
class TrackWindow:
    mesh: TrackMesh               # the window's own mesh, x measured from its first sleeper
    n: int                        # free DOFs (both end rail nodes held)
    bay_dofs: int                 # DOFs per bay: the shift of one move
    rail_rows: np.ndarray         # (n_nodes, 2) row of (w, theta) of each rail node, -1 if held
    ballast_rows: np.ndarray      # (n_sleepers,) row of each ballast mass
    stiffness: sp.csr_matrix
    damping: sp.csr_matrix
    mass: sp.csr_matrix
    shift_source: np.ndarray      # row after a move <- row before it (-1: new, at rest)


def bays_size(span: float, margin: float, spacing: float) -> float:
    """Bays so that [last wheel - margin, first wheel + margin] always lies inside the window (a
    float: inf where an input is absurd, for the cost to refuse)."""
    return float(np.ceil((span + 2.0 * margin) / spacing - 1e-9)) + 1.0


def bays_needed(span: float, margin: float, spacing: float) -> int:
    """``bays_size`` as the count the window is built with."""
    return int(bays_size(span, margin, spacing))


def track_window(track: Track, element_length: float, n_bays: int) -> TrackWindow:
    """The window's matrices in bay order, the subgrade tied to a fixed base (relative DOFs)."""
    mesh = TrackMesh(x_start=0.0, n_bays=n_bays, sleeper_spacing=track.sleeper_spacing,
                     elements_per_bay=int(round(track.sleeper_spacing / element_length)))
    k, c, m = track_matrices(track, mesh)
    j = np.arange(mesh.n_sleepers)
    ballast = mesh.ballast_dof(j)[:, None]
    one = np.ones((mesh.n_sleepers, 1))
    k = k + ground_links(ballast, one, track.subgrade_stiffness, mesh.n_dofs)
    c = c + ground_links(ballast, one, track.subgrade_damping, mesh.n_dofs)

    e = mesh.elements_per_bay
    n_nodes = mesh.n_rail_elements + 1
    # bay order: for each sleeper j, its rail nodes j*e .. j*e+e-1, then sleeper j, ballast j
    bays: list[int] = []
    for s in range(mesh.n_sleepers):
        nodes = range(s * e, min(s * e + e, n_nodes))
        for node in nodes:
            bays += [2 * node, 2 * node + 1]
        bays += [int(mesh.sleeper_dof(s)), int(mesh.ballast_dof(s))]
    order = np.array(bays)
    held = np.isin(order, [0, 1, 2 * (n_nodes - 1), 2 * (n_nodes - 1) + 1])
    kept = order[~held]
    row_of = -np.ones(mesh.n_dofs, dtype=int)
    row_of[kept] = np.arange(kept.size)

    def reorder(a):
        return sp.csr_matrix(a)[kept][:, kept].tocsr()

    bay = 2 * e + 2
    # a move: the DOF of node i (sleeper s) takes the value of node i + e (sleeper s + 1)
    source = -np.ones(kept.size, dtype=int)
    for dof in kept:
        if dof < mesh.n_rail_dofs:
            old = dof + 2 * e
            old = old if old < mesh.n_rail_dofs else -1
        else:
            s = (dof - mesh.n_rail_dofs) % mesh.n_sleepers
            old = dof + 1 if s + 1 < mesh.n_sleepers else -1
        source[row_of[dof]] = row_of[old] if old >= 0 else -1
    return TrackWindow(mesh=mesh, n=kept.size, bay_dofs=bay,
                       rail_rows=row_of[:mesh.n_rail_dofs].reshape(-1, 2),
                       ballast_rows=row_of[mesh.ballast_dof(j)],
                       stiffness=reorder(k), damping=reorder(c), mass=reorder(m), shift_source=source)
