"""The fast solver's passage set up in Python: the travelling track window and its inverse band,
the tube's wave response and Newmark system, the train, the contacts, each packed into the
kernel's named tuples by keyword, one builder each; then the kernel's run and its Passage."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ...model import contact, vehicle
from ...model.excitation import Excitation
from ...model.window import TrackWindow, bays_needed, track_window
from ...numerics.banded import BandedCholesky
from ...numerics.newmark import Newmark
from ...params import Model
from ..frequency_response import TubeSystem, WaveResponse, tube_system, wave_response
from ..records import Passage, Solution, TubeHistory
from ..setup import (PassageSetup, Records, contact_failed, diverged, empty_records, non_finite, passage_of,
                     passage_setup)
from . import kernel
from .kernel import Contacts, Steps, Train, Tube, Window


@dataclass
class FastRun:
    passage: Passage | None
    waves: WaveResponse | None
    system: TubeSystem | None
    window: TrackWindow


def _diagonals(a: sp.spmatrix) -> tuple[np.ndarray, np.ndarray]:
    """A banded matrix by its nonzero diagonals: (offsets d, values (n_d, n)) with values[k, i] =
    A[i, i + d_k] (zero off the matrix). A product by diagonals runs over contiguous rows (it
    vectorises), where compressed rows gather through an index per entry; diagonals that are
    zero throughout (most of the window's damping) cost nothing."""
    coo = sp.coo_matrix(a)
    offsets = np.unique(coo.col - coo.row).astype(np.int64) if coo.nnz else np.zeros(1, dtype=np.int64)
    values = np.zeros((offsets.size, a.shape[0]))
    np.add.at(values, (np.searchsorted(offsets, coo.col - coo.row), coo.row), coo.data)
    return offsets, values


def _reach(factor: BandedCholesky, rows, tolerance: float = 1e-17) -> int:
    """Half-width beyond which the inverse effective matrix's columns at ``rows`` fall below
    ``tolerance`` of their diagonal: the response to a unit wheel load dies out within a few bays
    of the wheel (round-off level), so the inverse is kept as a band."""
    n = factor.factor.shape[1]
    unit = np.zeros((n, len(rows)))
    unit[rows, np.arange(len(rows))] = 1.0
    columns = factor.solve_lapack(unit)
    reach = 0
    for c, r in enumerate(rows):
        big = np.nonzero(np.abs(columns[:, c]) > tolerance * abs(columns[r, c]))[0]
        reach = max(reach, int(np.max(np.abs(big - r))))
    return reach


def _band_of_inverse(factor: BandedCholesky, reach: int, chunk: int = 512) -> np.ndarray:
    """The inverse effective matrix's band, band[i, j - i + reach] = A^-1[i, j], by solves in chunks."""
    n = factor.factor.shape[1]
    band = np.zeros((n, 2 * reach + 1))
    for start in range(0, n, chunk):
        cols = np.arange(start, min(n, start + chunk))
        unit = np.zeros((n, cols.size))
        unit[cols, np.arange(cols.size)] = 1.0
        inverse = factor.solve_lapack(unit)                 # columns j of A^-1 = rows j (symmetric)
        for c, j in enumerate(cols):
            lo, hi = max(0, j - reach), min(n, j + reach + 1)
            band[j, lo - j + reach:hi - j + reach] = inverse[lo:hi, c]
    return band


def _wheel_pairs(offsets, reach: int, bay_dofs: int, sleeper: float) -> np.ndarray:
    """Wheel pairs (i, j) close enough for the rail to couple them within the inverse's reach."""
    distance = (reach / bay_dofs + 2.0) * sleeper
    i, j = np.nonzero(np.abs(offsets[:, None] - offsets[None, :]) <= distance)
    return np.stack([i, j], axis=1).astype(np.int64)


@dataclass
class _WindowPart:
    """The track window at entry: its mesh, state tuple, the unit wheel loads on it and where it starts."""

    mesh: TrackWindow
    state: Window
    newmark: Newmark
    unit: np.ndarray          # (window rows, wheels): each wheel's unit load on the rails
    displacement: np.ndarray  # static displacement under the wheel loads, m
    x0: float                 # m, the window's first sleeper from the tunnel entrance


def _window(model: Model, setup: PassageSetup) -> _WindowPart:
    """The track window under the whole train, relative to its base, in static equilibrium under
    the wheel loads at entry."""
    fast = model.numerics.fast
    s = model.track.sleeper_spacing
    span = model.train.span(model.vehicle)
    win = track_window(model.track, fast.rail_element_length, bays_needed(span, fast.track_margin, s))
    nm = Newmark(setup.dt)
    chol = BandedCholesky(nm.effective(win.stiffness, win.damping, win.mass))
    middle = win.rail_rows[win.rail_rows.shape[0] // 2]
    reach = _reach(chol, middle[middle >= 0])
    x0 = np.floor((setup.offsets[-1] - fast.track_margin) / s + 1e-9) * s
    unit = np.zeros((win.n, setup.wheels))
    for i in range(setup.wheels):
        dofs, w = win.mesh.rail_interpolation(np.array([setup.offsets[i] - x0]))
        r = win.rail_rows.ravel()[dofs[0]]
        keep = r >= 0
        unit[r[keep], i] = w[0][keep]
    u_w = -BandedCholesky(win.stiffness).solve_lapack(unit) @ setup.train.static_wheel_loads
    state = Window(
        factor=chol.unit, band=_band_of_inverse(chol, reach), reach=reach, mass=_diagonals(win.mass),
        damping=_diagonals(win.damping), rail_rows=win.rail_rows.astype(np.int64),
        ballast_rows=win.ballast_rows.astype(np.int64), shift=win.shift_source.astype(np.int64),
        element=float(win.mesh.element_length), sleeper=float(s), margin=float(fast.track_margin),
        subgrade_k=float(model.track.subgrade_stiffness), subgrade_c=float(model.track.subgrade_damping),
        u=u_w, v=np.zeros(win.n), a=np.zeros(win.n), x=np.array([x0]),
    )
    return _WindowPart(win, state, nm, unit, u_w, x0)


@dataclass
class _TubePart:
    """The tube at entry: its state tuple, system and wave response (None on the land track), the
    wave grid's first time and step (s), the tube's substeps and its rail base under each wheel (m)."""

    state: Tube
    system: TubeSystem | None
    waves: WaveResponse | None
    wave_t0: float
    wave_step: float
    substeps: int
    tube_newmark: Newmark
    base: np.ndarray


def _tube(model: Model, exc: Excitation, setup: PassageSetup, window: _WindowPart, log=None) -> _TubePart:
    """The tube's steady wave response on the fast mesh, its Newmark system with the linearised
    drag, and its static deflection under the window's subgrade forces at entry."""
    fast = model.numerics.fast
    t = model.tunnel
    points, offsets = setup.points, setup.offsets
    if not t.present:   # the land track: a stand-in the kernel never steps
        n_points = points.size
        state = Tube(
            present=False, factor=BandedCholesky(sp.identity(1, format="csr")).unit,
            stiffness=(np.zeros(1, dtype=np.int64), np.zeros((1, 1))),
            mass=(np.zeros(1, dtype=np.int64), np.zeros((1, 1))),
            damping=(np.zeros(1, dtype=np.int64), np.zeros((1, 1))),
            element=1.0, elements=1, row=-np.ones(2, dtype=np.int64), u=np.zeros(1), v=np.zeros(1), a=np.zeros(1),
            f_static=np.zeros(1), wave_u=np.zeros((1, 2)), wave_v=np.zeros((1, 2)),
            point_rows=np.zeros((n_points, 4), dtype=np.int64), point_w=np.zeros((n_points, 4)),
            wave_pu=np.zeros((n_points, int(np.ceil(setup.duration)) + 4)),
            wave_pv=np.zeros((n_points, int(np.ceil(setup.duration)) + 4)),
        )
        return _TubePart(state, None, None, -1.0, 1.0, 1, Newmark(setup.dt), np.zeros(setup.wheels))
    system = tube_system(model, fast.tunnel_element_length)
    waves = wave_response(model, system, exc.loads, log=log)
    c_total = system.damping + system.drag_matrix(waves.drag)
    tnm = Newmark(fast.tube_time_step)
    chol = BandedCholesky(tnm.effective(system.stiffness, c_total, system.mass))
    s = model.track.sleeper_spacing
    sleepers = window.x0 + s * np.arange(window.mesh.mesh.n_sleepers)
    on = (sleepers >= 0) & (sleepers <= t.length)
    f_static = np.zeros(system.n)
    if on.any():
        rows_s, w_s = system.interpolation(sleepers[on])
        np.add.at(f_static, rows_s.ravel(), (w_s * (model.track.subgrade_stiffness
                                                    * window.displacement[window.mesh.ballast_rows[on]])[:, None]).ravel())
    u_t = BandedCholesky(system.stiffness).solve_lapack(f_static)
    wave_t0 = -fast.wave_grid_step            # grid times from the vehicle's entry, s
    grid = wave_t0 + fast.wave_grid_step * np.arange(int(np.ceil(setup.duration / fast.wave_grid_step)) + 4)
    wave_u, wave_v = waves.displacement(np.arange(system.n), model.run.pre_run + grid)
    point_rows, point_w = system.interpolation(points)
    wave_pu, wave_pv = waves.displacement(system.operator(points), model.run.pre_run + grid)
    base = np.zeros(setup.wheels)
    for i in range(setup.wheels):
        if 0.0 <= offsets[i] <= t.length:
            rows_i, w_i = system.interpolation(offsets[i])
            base[i] = w_i[0] @ (wave_u[rows_i[0], 1] + u_t[rows_i[0]])
    state = Tube(
        present=True, factor=chol.unit, stiffness=_diagonals(system.stiffness), mass=_diagonals(system.mass),
        damping=_diagonals(c_total), element=float(system.mesh.element_length), elements=int(system.mesh.n_elements),
        row=system.row.astype(np.int64), u=u_t.astype(float), v=np.zeros_like(u_t), a=np.zeros_like(u_t),
        f_static=f_static.astype(float), wave_u=np.ascontiguousarray(wave_u), wave_v=np.ascontiguousarray(wave_v),
        point_rows=point_rows.astype(np.int64), point_w=np.ascontiguousarray(point_w),
        wave_pu=np.ascontiguousarray(wave_pu), wave_pv=np.ascontiguousarray(wave_pv),
    )
    return _TubePart(state, system, waves, float(wave_t0), float(fast.wave_grid_step), fast.tube_substeps, tnm, base)


def _train(model: Model, exc: Excitation, setup: PassageSetup, window: _WindowPart, tube: _TubePart) -> Train:
    """The train at entry, in equilibrium on the rails under it, and its Newmark compliance."""
    vm = setup.train
    rail0 = window.unit.T @ window.displacement + tube.base     # rail under each wheel at entry
    q = vehicle.entry_state(vm, rail0, exc.profile(setup.offsets), setup.hertz)
    inverse = np.linalg.inv(window.newmark.effective(vm.stiffness, vm.damping, vm.mass))
    return Train(
        wheel_dofs=vm.wheel_dofs.astype(np.int64), carbody_dofs=vm.carbody_dofs.astype(np.int64),
        bounce_dofs=vm.bounce_dofs.astype(np.int64), effective_inverse=inverse,
        compliance=np.ascontiguousarray(inverse[:, vm.wheel_dofs]), mass=np.diag(vm.mass).copy(),
        damping=np.ascontiguousarray(vm.damping), gravity=vm.gravity_load.copy(), q=q, qd=np.zeros(q.size),
        qdd=np.zeros(q.size), q_start=q.copy(), carbody0=q[vm.carbody_dofs].copy(),
        limit=float(model.numerics.divergence_limit), independent=model.train.coupling == "independent",
    )


def _steps(model: Model, setup: PassageSetup, window: _WindowPart, tube: _TubePart) -> Steps:
    """The steps of the passage: the vehicle's and window's Newmark, the tube's, the wave grid."""
    return Steps(
        n=setup.steps, dt=setup.dt, newmark=window.newmark.coefficients(), stride=setup.stride,
        speed=model.run.speed, offsets=setup.offsets.astype(float), wave_t0=tube.wave_t0, wave_step=tube.wave_step,
        substeps=tube.substeps, tube_newmark=tube.tube_newmark.coefficients(),
    )


def _contacts(model: Model, exc: Excitation, setup: PassageSetup, window: _WindowPart, force: np.ndarray) -> Contacts:
    """The Hertz contacts (Eq. 17), their Newton iteration's settings and the track's profile."""
    num = model.numerics
    return Contacts(
        hertz=float(setup.hertz), tolerance=float(num.contact_tolerance), max_iterations=int(num.contact_max_iterations),
        block=contact.newton_block(setup.wheels, setup.train.cars),
        pairs=_wheel_pairs(setup.offsets, window.state.reach, window.mesh.bay_dofs, model.track.sleeper_spacing),
        profile=exc.profile.values, spacing=float(exc.profile.spacing), fade=float(exc.profile.fade_in_length),
        force=force,
    )


def _records(setup: PassageSetup, tube: _TubePart, train: Train, force: np.ndarray) -> Records:
    """The records with the entry's values in their first slot."""
    rec = empty_records(setup, force)
    rec.zw[0], rec.p[0] = train.q[train.wheel_dofs], force
    if tube.system is not None:
        state = tube.state
        rec.sft[0] = state.wave_pu[:, 1] + np.einsum("ij,ij->i", state.point_w, state.u[state.point_rows])
    rec.max_sft[:] = np.abs(rec.sft[0])
    return rec


def passage(model: Model, exc: Excitation, log=None) -> FastRun:
    """Pre-run (steady waves) and passage with the fast discretisation; Passage as the reference's."""
    setup = passage_setup(model, model.numerics.fast.time_step)
    window = _window(model, setup)
    tube = _tube(model, exc, setup, window, log=log)
    train = _train(model, exc, setup, window, tube)
    loads = setup.train.static_wheel_loads
    force = loads.astype(float).copy()
    rec = _records(setup, tube, train, force)
    contacts = _contacts(model, exc, setup, window, force)
    work = kernel.scratch(window_dofs=window.mesh.n, tube_dofs=tube.state.u.size, vehicle_dofs=train.q.size,
                          wheels=setup.wheels, points=setup.points.size,
                          sleepers=window.state.ballast_rows.size, block=contacts.block)
    status = kernel._kernel(_steps(model, setup, window, tube), window.state, tube.state, train, contacts, rec, work)
    summary = rec.summary
    if status == kernel.CONTACT_FAILED:
        raise contact_failed(model, summary[0], summary[1])
    if status == kernel.DIVERGED:
        raise diverged(model, summary[1], summary[0])
    if status == kernel.NON_FINITE:
        raise non_finite(summary[0])
    return FastRun(passage_of(rec, setup, int(summary[2]), loads), tube.waves, tube.system, window.mesh)


def no_train(model: Model, exc: Excitation, log=None) -> tuple[TubeHistory, WaveResponse, TubeSystem]:
    """The tube under waves for ``run.duration`` after the pre-run: its steady response, sampled
    at the output rate (exact at every sample; maxima over the samples)."""
    system = tube_system(model, model.numerics.fast.tunnel_element_length)
    waves = wave_response(model, system, exc.loads, log=log)
    rate = model.output.rate
    times = np.arange(int(round(model.run.duration * rate)) + 1) / rate
    op = system.operator(np.asarray(model.run.points, dtype=float))
    rec = np.zeros((times.size, op.shape[0]))
    chunk = 4096
    for start in range(0, times.size, chunk):
        part = times[start:start + chunk]
        rec[start:start + part.size] = waves.displacement(op, model.run.pre_run + part)[0].T
    return TubeHistory(times, rec, np.max(np.abs(rec), axis=0)), waves, system


def run(model: Model, exc: Excitation, log=None) -> Solution:
    """The fast solver's run: the steady wave response with the drag iterated, then the passage
    with the travelling track window (or the no-train record)."""
    if model.run.train:
        fr = passage(model, exc, log=log)
        record, waves, system = fr.passage, fr.waves, fr.system
        dofs = fr.window.n + (system.n if system else 0)
    elif model.tunnel.present:
        record, waves, system = no_train(model, exc, log=log)
        dofs = system.n
    else:
        rate = model.output.rate
        times = np.arange(int(round(model.run.duration * rate)) + 1) / rate
        n_points = len(model.run.points)
        record = TubeHistory(times, np.zeros((times.size, n_points)), np.zeros(n_points))
        waves, system, dofs = None, None, 0
    if system is None:
        return Solution(record, None, None, 0.0, dofs, (0.0, 0.0, float("nan")), 0, 0.0)
    mesh = system.mesh
    return Solution(record, waves.drag, mesh.midpoints, mesh.element_length, dofs, system.rayleigh,
                    waves.iterations, waves.drag_change)
