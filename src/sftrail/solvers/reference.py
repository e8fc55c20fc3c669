"""The reference solver: the paper's discretisation of the train-track-tube system in the time
domain (paper Eqs. 19, 20), the whole track on the finely meshed tube, one time step.

A run has two phases.

1. Pre-run: the tube and track under waves, without the vehicle, for ``run.pre_run`` seconds
   at the pre-run time step (its content is sub-hertz). The linearised drag coefficient b of
   each tube element (Eq. 4) is iterated on this pre-run until it settles: start from the
   particle-velocity standard deviation, rerun with the relative-velocity standard deviation of
   the previous pass (measured over its second half), stop when b changes by less than
   ``hydrodynamics.drag_tolerance``.
2. Passage: the vehicle enters in static equilibrium with its first wheelset at the tunnel
   entrance (x = 0) and runs until its last wheelset leaves (x = L). Each Newmark step solves
   the structure once for everything but the contact forces, reuses the responses to unit
   loads at the rail DOFs under the wheels, then solves the Hertz contact equations of the
   train's wheels (four per car), condensed onto the contact points, by Newton until the displacement change between
   iterations is below the tolerance of Eq. 20.
"""

from __future__ import annotations

import time as clock
from dataclasses import dataclass

import numpy as np

from ..model import contact, hydrodynamics, vehicle, waves
from ..numerics.banded import BandedCholesky, InverseColumns
from ..model.excitation import Excitation
from ..numerics.newmark import Newmark
from ..params import Model
from .records import Passage, Solution, TubeHistory, output_stride
from .setup import contact_failed, diverged, empty_records, non_finite, passage_of, passage_setup
from ..model.structure import TUBE_SHARE, Structure, build

CHUNK = 256  # time steps of wave load evaluated at once


class WaveLoad:
    """Nodal wave excitation (Eq. 7c) of the tube share, F(t) = Re[Q e^{i w t}] ramp(t)."""

    def __init__(self, model: Model, structure: Structure, loads: waves.WaveField, drag: np.ndarray):
        t = model.tunnel
        self.field = loads
        self.n = structure.n
        self.active = structure.mesh is not None and loads.size > 0
        if not self.active:
            return
        ci = hydrodynamics.inertia_force_coefficient(model.hydro.added_mass_coefficient,
                                                      model.sea.water_density, t.outer_diameter)
        mesh = structure.tube_mesh
        q = hydrodynamics.load_amplitudes(loads, 0.0, mesh.element_length, mesh.n_elements, drag, ci,
                                          t.depth, t.water_depth, share=TUBE_SHARE)
        rows = structure.tube_rows()
        keep = rows >= 0
        self.rows = rows[keep]
        self.matrix = np.hstack([q.real[keep], -q.imag[keep]])  # real form [Re Q, -Im Q]

    def at(self, times) -> np.ndarray:
        """Load vectors (n, len(times)), N, at the given times (s from the start of the waves)."""
        times = np.atleast_1d(np.asarray(times, dtype=float))
        out = np.zeros((self.n, times.size))
        if self.active:
            arg = np.outer(self.field.omega, times)
            basis = np.vstack([np.cos(arg), np.sin(arg)]) * self.field.ramp(times)[None, :]
            out[self.rows] = self.matrix @ basis
        return out


@dataclass
class StructureState:
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray

    @classmethod
    def rest(cls, n):
        return cls(np.zeros(n), np.zeros(n), np.zeros(n))


@dataclass
class PreRun:
    state: StructureState
    drag: np.ndarray                 # b per tube element, N s/m^2
    iterations: int
    drag_change: float               # last relative change of b


def _matrices(structure: Structure, drag: np.ndarray | None):
    c = structure.damping
    if drag is not None and structure.mesh is not None:
        c = c + structure.drag_matrix(drag)
    return structure.stiffness, c.tocsr(), (structure.mass + structure.added_mass).tocsr()


def integrate_structure(structure, drag, load: WaveLoad, state: StructureState, t0: float,
                        dt: float, n_steps: int, observe=None, stats=None, stats_from: float = np.inf):
    """March the structure alone (no vehicle) n_steps from time t0 (s since the waves started).

    ``observe(step, state)`` is called after each step; ``stats`` accumulates the relative
    velocity moments per tube element for steps at t >= ``stats_from``.
    """
    k, c, m = _matrices(structure, drag)
    nm = Newmark(dt)
    solver = BandedCholesky(nm.effective(k, c, m))
    u, v, a = state.u.copy(), state.v.copy(), state.a.copy()
    for start in range(0, n_steps, CHUNK):
        steps = np.arange(start + 1, min(start + CHUNK, n_steps) + 1)
        times = t0 + steps * dt
        forces = load.at(times)
        for j, step in enumerate(steps):
            hm, hc = nm.increment_history(v, a)
            u1 = u + solver.solve(forces[:, j] - k @ u + m @ hm + c @ hc)
            v, a = nm.update(u, v, a, u1)
            u = u1
            if stats is not None and times[j] >= stats_from:
                stats.add(times[j], v)
            if observe is not None:
                observe(step, u, v, a)
        if not np.all(np.isfinite(u)):
            raise non_finite(times[-1])
    return StructureState(u, v, a)


class RelativeVelocityStats:
    """Running mean and variance of u - dw/dt at tube element midpoints (for Eq. 4)."""

    def __init__(self, model: Model, structure: Structure, loads: waves.WaveField):
        mesh = structure.tube_mesh
        t = model.tunnel
        self.field = loads
        amp = hydrodynamics.element_velocity_amplitudes(loads, mesh.midpoints, t.depth, t.water_depth)
        self.matrix = np.hstack([amp.real, -amp.imag])
        self.velocity = structure.tube_operator(mesh.midpoints)
        self.count = 0
        self.total = np.zeros(mesh.n_elements)
        self.total_sq = np.zeros(mesh.n_elements)

    def add(self, time, v):
        arg = self.field.omega * time
        basis = np.concatenate([np.cos(arg), np.sin(arg)]) * self.field.ramp(time)
        rel = self.matrix @ basis - self.velocity @ v
        self.count += 1
        self.total += rel
        self.total_sq += rel * rel

    def std(self):
        mean = self.total / self.count
        return np.sqrt(np.maximum(self.total_sq / self.count - mean**2, 0.0))


def pre_run(model: Model, structure: Structure, exc: Excitation, log=None) -> PreRun:
    """Waves on the tube and track alone, with the drag linearisation iterated (Eq. 4): each pass
    a pre-run from rest, b from the relative velocity over its second half."""
    n = structure.n
    n_el = structure.mesh.n_elements if structure.mesh else 0
    dt = model.numerics.reference.pre_run_time_step
    n_steps = int(round(model.run.pre_run / dt))
    if structure.mesh is None or exc.loads.size == 0 or n_steps == 0:
        return PreRun(StructureState.rest(n), np.zeros(n_el), 0, 0.0)
    measure = model.hydro.drag_coefficient > 0

    def respond(drag):
        load = WaveLoad(model, structure, exc.loads, drag)
        stats = RelativeVelocityStats(model, structure, exc.loads) if measure else None
        state = integrate_structure(structure, drag, load, StructureState.rest(n), 0.0, dt, n_steps,
                                    stats=stats, stats_from=0.5 * model.run.pre_run)
        return state, stats

    it = hydrodynamics.iterate_drag(model, exc.loads, n_el, respond, lambda r: r[1].std(), "pre-run drag", log)
    # not converged: the last pre-run, and the updated b for the passage
    return PreRun(it.response[0], it.drag, it.iterations, it.change)


def passage(model: Model, structure: Structure, exc: Excitation, pre: PreRun, log=None) -> Passage:
    """The train's passage from entry to exit with Hertz contact (Eqs. 17, 19, 20)."""
    num = model.numerics
    ref = num.reference
    dt = ref.time_step
    speed = model.run.speed
    setup = passage_setup(model, dt)
    vm, g_hertz, offsets = setup.train, setup.hertz, setup.offsets
    w_count, cars = setup.wheels, vm.carbody_dofs
    duration, n_steps, stride = setup.duration, setup.steps, setup.stride
    t_waves0 = model.run.pre_run

    k, c, m = _matrices(structure, pre.drag)
    nm = Newmark(dt)
    solver = BandedCholesky(nm.effective(k, c, m))
    load = WaveLoad(model, structure, exc.loads, pre.drag)
    tube_op = structure.tube_operator(setup.points)

    # static equilibrium at entry: the wheel loads follow from the train's statics on level supports
    loads = vm.static_wheel_loads
    dofs, w = structure.rail_interpolation(offsets)
    static_solver = BandedCholesky(structure.stiffness)
    unit = np.zeros((structure.n, w_count))
    for i in range(w_count):
        np.add.at(unit[:, i], dofs[i], w[i])
    u = pre.state.u - static_solver.solve(unit) @ loads
    v, a = pre.state.v.copy(), pre.state.a.copy()
    rail0 = np.einsum("ij,ij->i", w, u[dofs])
    q = vehicle.entry_state(vm, rail0, exc.profile(offsets), g_hertz)
    qd, qdd = np.zeros(q.size), np.zeros(q.size)
    carbody0 = q[cars].copy()
    q_start = q.copy()
    av_inv = np.linalg.inv(nm.effective(vm.stiffness, vm.damping, vm.mass))
    hq = np.ascontiguousarray(av_inv[:, vm.wheel_dofs])   # wheel forces -> vehicle displacements
    h = hq[vm.wheel_dofs]                                  # wheel compliance, m/N
    force = loads.copy()

    rec = empty_records(setup, force)

    def record(slot, time):
        rec.t[slot] = time
        rec.zc[slot] = q[cars] - carbody0
        rec.ac[slot] = qdd[cars]
        rec.sft[slot] = tube_op @ u
        rec.zw[slot] = q[vm.wheel_dofs]
        rec.p[slot] = force

    record(0, 0.0)
    rec.max_sft[:] = np.abs(tube_op @ u)
    in_contact = np.ones(w_count, dtype=bool)
    worst_iterations = 0
    tol = num.contact_tolerance
    columns = InverseColumns(solver, structure.n, capacity=max(64, 8 * w_count))
    block = contact.newton_block(w_count, vm.cars)
    jac, res, dp = np.zeros((block, block)), np.zeros(w_count), np.zeros(w_count)
    started = clock.perf_counter()

    wave_step = ref.wave_load_time_step
    for start in range(0, n_steps, CHUNK * 16):
        steps = np.arange(start + 1, min(start + CHUNK * 16, n_steps) + 1)
        times = steps * dt
        # wave loads on their own grid, linear in between
        grid = np.arange(np.floor(times[0] / wave_step) * wave_step, times[-1] + 2 * wave_step, wave_step)
        grid_loads = load.at(t_waves0 + grid)
        for j, step in enumerate(steps):
            t1 = times[j]
            s = (t1 - grid[0]) / wave_step
            i0 = min(int(s), grid.size - 2)
            f = s - i0
            x_w = offsets + speed * t1
            dofs, w = structure.rail_interpolation(x_w)
            hm, hc = nm.increment_history(v, a)
            u0 = u + solver.solve((1.0 - f) * grid_loads[:, i0] + f * grid_loads[:, i0 + 1] - k @ u
                                  + m @ hm + c @ hc)
            slots = columns.rows(dofs)                                   # (wheel, 4)
            y0 = np.einsum("ij,ij->i", w, u0[dofs])
            # rail compliance at the wheels: G[i, j] = sum_ab w[i, a] w[j, b] A^-1[d_ia, d_jb];
            # only the W x 4 x W x 4 entries are gathered, not the whole stored responses
            at_wheels = columns.store[slots[:, :, None, None], dofs[None, None, :, :]]  # (j, b, i, a)
            g_rail = np.einsum("ia,jb,jbia->ij", w, w, at_wheels)
            hmv, hcv = nm.history(q, qd, qdd)
            q0 = av_inv @ (vm.gravity_load + vm.mass @ hmv + vm.damping @ hcv)
            gap = y0 + exc.profile(x_w) - q0[vm.wheel_dofs]
            compliance = g_rail + h
            p = force.copy()
            # Newton on the Hertz contacts, Eq. 20 on the rail under the wheels and the vehicle
            iteration, change = contact.solve_contacts(gap, compliance, g_rail, hq, p, g_hertz, tol,
                                                       num.contact_max_iterations, block, jac, res, dp)
            if iteration == contact.NOT_CONVERGED:
                raise contact_failed(model, t1, change)
            worst_iterations = max(worst_iterations, iteration)
            u1 = u0
            for slot, weight in zip(slots.ravel(), (p[:, None] * w).ravel()):
                u1 -= weight * columns.store[slot]                       # in place, no copy
            q1 = q0 + hq @ p
            v, a = nm.update(u, v, a, u1)
            u = u1
            qd, qdd = nm.update(q, qd, qdd, q1)
            q = q1
            force = p
            np.maximum(rec.max_zc, np.abs(q[cars] - carbody0), out=rec.max_zc)
            np.maximum(rec.max_ac, np.abs(qdd[cars]), out=rec.max_ac)
            np.maximum(rec.max_sft, np.abs(tube_op @ u), out=rec.max_sft)
            contact.count_lift_off(p, rec.p_max, rec.p_min, rec.loss_steps, rec.loss_events, in_contact)
            if step % stride == 0:
                record(step // stride, t1)
        if not (np.all(np.isfinite(u)) and np.all(np.isfinite(q))):
            raise non_finite(times[-1])
        bounce = np.abs((q - q_start)[vm.bounce_dofs])  # from the static place; pitch is in radians
        if bounce.max() > num.divergence_limit:
            raise diverged(model, bounce.max(), times[-1])
        if log:
            elapsed = clock.perf_counter() - started
            log(f"passage t = {times[-1]:.2f} / {duration:.2f} s ({elapsed:.0f} s elapsed)")
    return passage_of(rec, setup, worst_iterations, loads.copy())


def no_train(model: Model, structure: Structure, exc: Excitation, pre: PreRun) -> TubeHistory:
    """Tube and track under waves for ``run.duration`` after the pre-run, no vehicle."""
    dt = model.numerics.reference.no_train_time_step
    n_steps = int(round(model.run.duration / dt))
    stride = output_stride(dt, model.output.rate)
    op = structure.tube_operator(np.asarray(model.run.points))
    load = WaveLoad(model, structure, exc.loads, pre.drag)
    n_rec = n_steps // stride + 1
    rec = np.zeros((n_rec, op.shape[0]))
    rec[0] = op @ pre.state.u
    peak = np.abs(rec[0]).copy()

    def observe(step, u, v, a):
        y = op @ u
        np.maximum(peak, np.abs(y), out=peak)
        if step % stride == 0:
            rec[step // stride] = y

    integrate_structure(structure, pre.drag, load, pre.state, model.run.pre_run, dt, n_steps, observe=observe)
    return TubeHistory(np.arange(n_rec) * stride * dt, rec, peak)


def modes(model: Model, count: int, wet: bool):
    """Natural frequencies (Hz) and tube mode shapes (at the tube nodes) of the track-tube structure."""
    from ..model.tunnel import natural_frequencies, normalised_shapes

    structure = build(model)
    m = structure.mass + (structure.added_mass if wet else 0)
    freqs, vecs = natural_frequencies(structure.stiffness, m, count)
    x = structure.tube_mesh.nodes
    return freqs, x, normalised_shapes((structure.tube_operator(x) @ vecs).T), structure



def run(model: Model, exc: Excitation, log=None) -> Solution:
    """The reference solver's run: the pre-run with the drag iterated, then the passage (or the
    no-train record), on the paper's discretisation."""
    structure = build(model)
    pre = pre_run(model, structure, exc, log=log)
    record = passage(model, structure, exc, pre, log=log) if model.run.train else no_train(model, structure, exc, pre)
    mesh = structure.mesh
    return Solution(record, pre.drag if mesh else None, mesh.midpoints if mesh else None,
                    mesh.element_length if mesh else 0.0, structure.n, structure.rayleigh,
                    pre.iterations, pre.drag_change)
