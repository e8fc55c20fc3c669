"""The fast solver: the model of ``solver``, discretised for speed (docs/model.md, "The fast solver").

What it computes is the reference's model; how differs in four ways, each measured against
the reference in docs/performance.md:

1. The sea: the tube's steady response to each wave component (``frequency_response``), the
   limit the reference's time-domain pre-run is run to approach, with the same drag
   linearisation; sampled every ``wave_grid_step`` and interpolated by cubic Hermite in time.
2. The tube under the train: the same beam and moorings on a coarser mesh
   (``tunnel_element_length``), marched by Newmark at ``tube_time_step`` under the subgrade
   forces of the track, which by linearity add to the wave response. The force of a tube
   step is extrapolated from the two previous steps' averages (the tube answers the train
   on a time scale of seconds; the lag this hides is below 1e-5 of its displacement).
3. The track: a window that travels with the vehicle (``window``), relative to the tube.
4. The time step: ``time_step`` for the vehicle and the window, chosen by a convergence study.

The step loop runs compiled (numba), one pass over the passage with no Python in between;
contact, Newton iteration and Eq. 20 are those of the reference.
"""

from __future__ import annotations

import hashlib
from collections import namedtuple
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from numba import njit

from ..numerics import banded, beam, newmark
from ..model import contact, irregularity, vehicle
from ..numerics.banded import BandedCholesky
from ..numerics.banded import compiled_substitute_vector as _band_solve
from ..numerics.beam import hermite
from ..model.contact import NOT_CONVERGED, count_lift_off, solve_contacts
from ..model.irregularity import profile_value
from ..numerics.newmark import end_of_step
from .frequency_response import TubeSystem, WaveResponse, tube_system, wave_response
from ..numerics.newmark import Newmark
from ..params import Model
from ..errors import ContactConvergenceError, NumericalError
from ..model.excitation import Excitation
from .records import Passage, Solution, TubeHistory, output_stride
from ..model.window import TrackWindow, bays_needed, track_window

CAR_DOFS, CAR_WHEELS = vehicle.N_DOF, vehicle.WHEELSETS   # compile-time constants of the loops

# kernel status codes
OK, CONTACT_FAILED, NON_FINITE, DIVERGED = 0, 1, 2, 3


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


@njit(cache=True, nogil=True)
def _band_axpy(diagonals, x, out, scale):
    """out += scale * A x, A by diagonals (``_diagonals``)."""
    offsets, values = diagonals
    n = out.size
    for k in range(offsets.size):
        d = offsets[k]
        lo, hi = max(0, -d), min(n, n - d)
        # slices indexed from 0: the index is known non-negative, so no wraparound test per entry
        row, xs, ys = values[k, lo:hi], x[lo + d:hi + d], out[lo:hi]
        for i in range(hi - lo):
            ys[i] += scale * row[i] * xs[i]


@njit(cache=True, nogil=True)
def _tube_weights(x, element_length, n_elements, row, rows, w):
    """Rows and weights of the tube displacement at x; False off the tube."""
    length = element_length * n_elements
    if x < 0.0 or x > length:
        return False
    s = x / element_length
    e = min(int(s), n_elements - 1)
    hermite(s - e, element_length, w)
    for a in range(4):
        r = row[2 * e + a]
        if r < 0:
            rows[a] = 0
            w[a] = 0.0
        else:
            rows[a] = r
    return True


@njit(cache=True, nogil=True)
def _cubic_in_time(theta, step, u0, v0, u1, v1):
    t2 = theta * theta
    t3 = t2 * theta
    return ((2 * t3 - 3 * t2 + 1) * u0 + (t3 - 2 * t2 + theta) * step * v0
            + (3 * t2 - 2 * t3) * u1 + (t3 - t2) * step * v1)


# ---- the state of a passage, grouped (numba named tuples of arrays: nothing at run time) ----

Steps = namedtuple("Steps", "n dt newmark stride speed offsets wave_t0 wave_step substeps tube_newmark")
Window = namedtuple("Window", "factor band reach mass damping rail_rows ballast_rows shift element sleeper margin "
                              "subgrade_k subgrade_c u v a x")
Tube = namedtuple("Tube", "present factor stiffness mass damping element elements row u v a f_static "
                          "wave_u wave_v point_rows point_w wave_pu wave_pv")
Train = namedtuple("Train", "wheel_dofs carbody_dofs bounce_dofs effective_inverse compliance mass damping gravity "
                            "q qd qdd q_start carbody0 limit independent")
Contacts = namedtuple("Contacts", "hertz tolerance max_iterations block pairs profile spacing fade force")
Records = namedtuple("Records", "t zc ac sft zw p max_sft p_max p_min loss_steps loss_events max_zc max_ac summary")


@njit(cache=True, nogil=True, inline="always")
def _inverse(band, reach, i, j):
    """Entry (i, j) of the window's inverse effective matrix, from its band (zero beyond ``reach``)."""
    d = j - i
    if d > reach or d < -reach:
        return 0.0
    return band[i, d + reach]


@njit(cache=True, nogil=True)
def _tube_step(s, tube, step, f_acc, f_prev, f_last, u1, v1, a1, rhs, hm, hc, points):
    """The tube's Newmark step under the window's subgrade forces (every ``substeps`` steps): the
    force extrapolated linearly from the two previous intervals' averages (an explicit coupling);
    the observation points' train part at both ends of the step, for the cubic in time."""
    nt = tube.u.size
    if step > 1:
        for i in range(nt):
            f_prev[i] = f_last[i]
            f_last[i] = f_acc[i] / s.substeps
            f_acc[i] = 0.0
            tube.u[i] = u1[i]
            tube.v[i] = v1[i]
            tube.a[i] = a1[i]
    tn = s.tube_newmark
    for i in range(nt):
        hm[i] = tn[2] * tube.v[i] + tn[3] * tube.a[i]
        hc[i] = tn[4] * tube.v[i] + tn[5] * tube.a[i]
        rhs[i] = f_last[i] + 1.5 * (f_last[i] - f_prev[i])
    _band_axpy(tube.stiffness, tube.u, rhs, -1.0)
    _band_axpy(tube.mass, hm, rhs, 1.0)
    _band_axpy(tube.damping, hc, rhs, 1.0)
    _band_solve(tube.factor, rhs)
    for i in range(nt):   # incremental form: the step's displacement increment from zero
        u1[i] = tube.u[i] + rhs[i]
        v1[i], a1[i] = end_of_step(tn, 0.0, tube.v[i], tube.a[i], rhs[i])
    for k in range(points.shape[0]):
        pu0 = pv0 = pu1 = pv1 = 0.0
        for a in range(4):
            r = tube.point_rows[k, a]
            pu0 += tube.point_w[k, a] * tube.u[r]
            pv0 += tube.point_w[k, a] * tube.v[r]
            pu1 += tube.point_w[k, a] * u1[r]
            pv1 += tube.point_w[k, a] * v1[r]
        points[k, 0] = pu0
        points[k, 1] = pv0
        points[k, 2] = pu1
        points[k, 3] = pv1


@njit(cache=True, nogil=True)
def _wheel_weights(s, win, tube, t1, theta_w, ig, theta_t, u1, v1, rows, wts, base, hw, tr, tw):
    """Each wheel's rail rows and Hermite weights in the window (-1: a held end), and its base: the
    tube's wave response and train part under it (zero off the tube)."""
    rail_nodes = win.rail_rows.shape[0]
    for i in range(s.offsets.size):
        x = s.offsets[i] + s.speed * t1
        sx = (x - win.x[0]) / win.element
        e = min(int(sx), rail_nodes - 2)
        hermite(sx - e, win.element, hw)
        for a in range(4):
            rows[i, a] = win.rail_rows[e + a // 2, a % 2]
            wts[i, a] = hw[a]
        base[i] = 0.0
        if tube.present and _tube_weights(x, tube.element, tube.elements, tube.row, tr, tw):
            for a in range(4):
                r = tr[a]
                wave = _cubic_in_time(theta_w, s.wave_step, tube.wave_u[r, ig], tube.wave_v[r, ig],
                                      tube.wave_u[r, ig + 1], tube.wave_v[r, ig + 1])
                train = _cubic_in_time(theta_t, s.tube_newmark[6], tube.u[r], tube.v[r], u1[r], v1[r])
                base[i] += tw[a] * (wave + train)


@njit(cache=True, nogil=True, inline="always")
def _free_window(s, win, hm, hc, rhs):
    """The window's displacement at the step's end without this step's wheel forces (total form)."""
    nm = s.newmark
    for i in range(win.u.size):
        hm[i] = nm[0] * win.u[i] + nm[2] * win.v[i] + nm[3] * win.a[i]
        hc[i] = nm[1] * win.u[i] + nm[4] * win.v[i] + nm[5] * win.a[i]
        rhs[i] = 0.0
    _band_axpy(win.mass, hm, rhs, 1.0)
    _band_axpy(win.damping, hc, rhs, 1.0)
    _band_solve(win.factor, rhs)


@njit(cache=True, nogil=True, inline="always")
def _free_vehicle(s, train, hmv, hcv, rv, q0):
    """The vehicle's displacements at the step's end without this step's wheel forces. Independent
    cars' matrices are block diagonal: each car's block alone, its size a compile-time constant
    (the loops unrolled, the cost linear in the cars); coupled cars' inverse is dense."""
    nm = s.newmark
    n = train.q.size
    for k in range(n):
        hmv[k] = nm[0] * train.q[k] + nm[2] * train.qd[k] + nm[3] * train.qdd[k]
        hcv[k] = nm[1] * train.q[k] + nm[4] * train.qd[k] + nm[5] * train.qdd[k]
    if train.independent:
        for car in range(n // CAR_DOFS):
            first = car * CAR_DOFS
            for k in range(first, first + CAR_DOFS):
                acc = train.gravity[k] + train.mass[k] * hmv[k]
                for l in range(CAR_DOFS):
                    acc += train.damping[k, first + l] * hcv[first + l]
                rv[k] = acc
            for k in range(first, first + CAR_DOFS):
                acc = 0.0
                for l in range(CAR_DOFS):
                    acc += train.effective_inverse[k, first + l] * rv[first + l]
                q0[k] = acc
        return
    for k in range(n):
        acc = train.gravity[k] + train.mass[k] * hmv[k]
        for l in range(n):
            acc += train.damping[k, l] * hcv[l]
        rv[k] = acc
    for k in range(n):
        acc = 0.0
        for l in range(n):
            acc += train.effective_inverse[k, l] * rv[l]
        q0[k] = acc


@njit(cache=True, nogil=True)
def _contact_problem(s, win, train, contacts, t1, rows, wts, base, rhs, q0, g, comp, gap):
    """The condensed contact problem of the step: the free gap of each wheel and the rail's (``g``,
    wheel pairs within the inverse's reach) plus the vehicle's compliance between the wheels."""
    w_count = s.offsets.size
    for i in range(w_count):
        y = base[i]
        for a in range(4):
            r = rows[i, a]
            if r >= 0:
                y += wts[i, a] * rhs[r]
        gap[i] = y + profile_value(s.offsets[i] + s.speed * t1, contacts.profile, contacts.spacing,
                                   contacts.fade) - q0[train.wheel_dofs[i]]
        for j in range(w_count):
            g[i, j] = 0.0
    for n in range(contacts.pairs.shape[0]):
        i, j = contacts.pairs[n, 0], contacts.pairs[n, 1]
        acc = 0.0
        for a in range(4):
            ra = rows[i, a]
            if ra < 0:
                continue
            for b in range(4):
                rb = rows[j, b]
                if rb >= 0:
                    acc += wts[i, a] * wts[j, b] * _inverse(win.band, win.reach, ra, rb)
        g[i, j] = acc
    for i in range(w_count):
        for j in range(w_count):
            comp[i, j] = g[i, j] + train.compliance[train.wheel_dofs[i], j]


@njit(cache=True, nogil=True)
def _finish_window(s, win, rows, wts, p, rhs):
    """The window's state at the step's end: the free response less the wheel forces' responses
    (each within the inverse's reach of its rail DOF), then the Newmark update."""
    band, reach = win.band, win.reach
    nw = win.u.size
    for i in range(s.offsets.size):
        for a in range(4):
            r = rows[i, a]
            if r < 0:
                continue
            scale = p[i] * wts[i, a]
            lo, hi = max(0, r - reach), min(nw, r + reach + 1)
            seg, column = rhs[lo:hi], band[r, lo - r + reach:hi - r + reach]
            for k in range(hi - lo):    # indices from 0: no wraparound test, the loop vectorises
                seg[k] -= scale * column[k]
    for k in range(nw):
        win.v[k], win.a[k] = end_of_step(s.newmark, win.u[k], win.v[k], win.a[k], rhs[k])
        win.u[k] = rhs[k]


@njit(cache=True, nogil=True, inline="always")
def _finish_vehicle(s, train, q0, p, q1):
    """The vehicle's state at the step's end: the free response plus the wheel forces'; False if a
    displacement left ``limit`` of its static place (diverged, or not finite)."""
    n = train.q.size
    if train.independent:   # a car's DOFs answer its own four wheels only
        for k in range(n):
            first = (k // CAR_DOFS) * CAR_WHEELS
            acc = q0[k]
            for j in range(CAR_WHEELS):
                acc += train.compliance[k, first + j] * p[first + j]
            q1[k] = acc
    else:
        for k in range(n):
            acc = q0[k]
            for j in range(p.size):
                acc += train.compliance[k, j] * p[j]
            q1[k] = acc
    for k in range(n):
        train.qd[k], train.qdd[k] = end_of_step(s.newmark, train.q[k], train.qd[k], train.qdd[k], q1[k])
        train.q[k] = q1[k]
    for k in train.bounce_dofs:      # from their static place; pitch is in radians
        if not abs(train.q[k] - train.q_start[k]) <= train.limit:   # also catches NaN
            return k
    return -1


@njit(cache=True, nogil=True)
def _subgrade_forces(win, tube, sleeper_rows, sleeper_w, sleeper_on, moved, f_acc):
    """The window's subgrade forces on the tube, accumulated over the tube's step."""
    if moved:   # the sleepers' places on the tube change only when the window moves
        for j in range(win.ballast_rows.size):
            sleeper_on[j] = _tube_weights(win.x[0] + j * win.sleeper, tube.element, tube.elements, tube.row,
                                          sleeper_rows[j], sleeper_w[j])
    for j in range(win.ballast_rows.size):
        if sleeper_on[j]:
            r = win.ballast_rows[j]
            f = win.subgrade_k * win.u[r] + win.subgrade_c * win.v[r]
            for a in range(4):
                f_acc[sleeper_rows[j, a]] += sleeper_w[j, a] * f


@njit(cache=True, nogil=True, inline="always")
def _move_window(s, win, t1, swap):
    """Move the window one bay when the last wheel has passed one more sleeper; True if it moved."""
    if s.offsets[-1] + s.speed * t1 - win.margin < win.x[0] + win.sleeper:
        return False
    win.x[0] += win.sleeper
    for arr in (win.u, win.v, win.a):
        for k in range(arr.size):
            src = win.shift[k]
            swap[k] = arr[src] if src >= 0 else 0.0
        for k in range(arr.size):
            arr[k] = swap[k]
    return True


@njit(cache=True, nogil=True, error_model="numpy")
def _kernel(s, win, tube, train, contacts, rec):
    """The passage, step by step: tube sub-step, wheel weights, free window, free vehicle, contact
    Newton (Eqs. 17, 20), the ends of the step, the subgrade forces on the tube, records."""
    nw, nt, n_points = win.u.size, tube.u.size, rec.max_sft.size
    w_count, n_cars = s.offsets.size, train.carbody_dofs.size
    hm, hc, rhs, swap = np.empty(nw), np.empty(nw), np.empty(nw), np.empty(nw)
    t_rhs, hmt, hct = np.empty(nt), np.empty(nt), np.empty(nt)
    u_t1, v_t1, a_t1 = tube.u.copy(), tube.v.copy(), tube.a.copy()
    f_acc = np.zeros(nt)
    f_prev, f_last = tube.f_static.copy(), tube.f_static.copy()
    train_points = np.zeros((n_points, 4))
    n_sleepers = win.ballast_rows.size
    sleeper_rows = np.zeros((n_sleepers, 4), dtype=np.int64)
    sleeper_w = np.zeros((n_sleepers, 4))
    sleeper_on = np.zeros(n_sleepers, dtype=np.bool_)
    rows = np.zeros((w_count, 4), dtype=np.int64)
    wts = np.zeros((w_count, 4))
    base, gap, p = np.zeros(w_count), np.zeros(w_count), np.zeros(w_count)
    g, comp = np.zeros((w_count, w_count)), np.zeros((w_count, w_count))
    jac, res, dp = np.zeros((contacts.block, contacts.block)), np.zeros(w_count), np.zeros(w_count)
    hw, tr, tw = np.zeros(4), np.zeros(4, dtype=np.int64), np.zeros(4)
    in_contact = np.ones(w_count, dtype=np.bool_)
    nv = train.q.size
    hmv, hcv, rv, q0, q1 = np.empty(nv), np.empty(nv), np.empty(nv), np.empty(nv), np.empty(nv)
    moved = True
    worst = 0
    tau = s.tube_newmark[6]   # the tube's step, s
    t_interval0 = 0.0
    for step in range(1, s.n + 1):
        t1 = step * s.dt
        if tube.present and (step - 1) % s.substeps == 0:
            _tube_step(s, tube, step, f_acc, f_prev, f_last, u_t1, v_t1, a_t1, t_rhs, hmt, hct, train_points)
            t_interval0 = (step - 1) * s.dt
        theta_t = (t1 - t_interval0) / tau
        sg = (t1 - s.wave_t0) / s.wave_step
        ig = int(sg)
        theta_w = sg - ig
        _wheel_weights(s, win, tube, t1, theta_w, ig, theta_t, u_t1, v_t1, rows, wts, base, hw, tr, tw)
        _free_window(s, win, hm, hc, rhs)
        _free_vehicle(s, train, hmv, hcv, rv, q0)
        _contact_problem(s, win, train, contacts, t1, rows, wts, base, rhs, q0, g, comp, gap)
        for i in range(w_count):
            p[i] = contacts.force[i]
            if not np.isfinite(gap[i]):
                rec.summary[0] = t1
                return NON_FINITE
        iteration, change = solve_contacts(gap, comp, g, train.compliance, p, contacts.hertz, contacts.tolerance,
                                           contacts.max_iterations, contacts.block, jac, res, dp)
        if iteration == NOT_CONVERGED:
            rec.summary[0] = t1
            rec.summary[1] = change
            return CONTACT_FAILED
        worst = max(worst, iteration)
        _finish_window(s, win, rows, wts, p, rhs)
        diverged = _finish_vehicle(s, train, q0, p, q1)
        for i in range(w_count):
            contacts.force[i] = p[i]
        if diverged >= 0:
            rec.summary[0] = t1
            rec.summary[1] = train.q[diverged] - train.q_start[diverged]
            return DIVERGED
        if tube.present:
            _subgrade_forces(win, tube, sleeper_rows, sleeper_w, sleeper_on, moved, f_acc)
            moved = False
        # maxima at every step, records at the output rate
        record = step % s.stride == 0
        slot = step // s.stride
        for c in range(n_cars):
            zc = train.q[train.carbody_dofs[c]] - train.carbody0[c]
            rec.max_zc[c] = max(rec.max_zc[c], abs(zc))
            rec.max_ac[c] = max(rec.max_ac[c], abs(train.qdd[train.carbody_dofs[c]]))
            if record:
                rec.zc[slot, c] = zc
                rec.ac[slot, c] = train.qdd[train.carbody_dofs[c]]
        for k in range(n_points):
            y = _cubic_in_time(theta_w, s.wave_step, tube.wave_pu[k, ig], tube.wave_pv[k, ig],
                               tube.wave_pu[k, ig + 1], tube.wave_pv[k, ig + 1])
            if tube.present:
                y += _cubic_in_time(theta_t, tau, train_points[k, 0], train_points[k, 1],
                                    train_points[k, 2], train_points[k, 3])
            if abs(y) > rec.max_sft[k]:
                rec.max_sft[k] = abs(y)
            if record:
                rec.sft[slot, k] = y
        count_lift_off(p, rec.p_max, rec.p_min, rec.loss_steps, rec.loss_events, in_contact)
        if record:
            rec.t[slot] = t1
            for i in range(w_count):
                rec.zw[slot, i] = train.q[train.wheel_dofs[i]]
                rec.p[slot, i] = p[i]
        if _move_window(s, win, t1, swap):
            moved = True
        if step % 1024 == 0:
            if not (np.isfinite(train.q[0]) and np.isfinite(win.u[0]) and np.isfinite(p[0])):
                rec.summary[0] = t1
                return NON_FINITE
    rec.summary[2] = worst
    return OK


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


def passage(model: Model, exc: Excitation, log=None) -> FastRun:
    """Pre-run (steady waves) and passage with the fast discretisation; Passage as the reference's."""
    num = model.numerics
    fast = num.fast
    dt = fast.time_step
    speed = model.run.speed
    t = model.tunnel
    vm = vehicle.train_matrices(model.vehicle, model.train, model.sea.gravity)
    g_hertz = model.contact.hertz_constant
    offsets = vm.wheel_offsets - vm.wheel_offsets[0]
    w_count = offsets.size
    span = model.train.span(model.vehicle)
    duration = (t.length + span) / speed
    n_steps = int(np.ceil(duration / dt - 1e-9))
    stride = output_stride(dt, model.output.rate)
    points = np.asarray(model.run.points, dtype=float)

    # the track window under the whole train, relative to its base
    n_bays = bays_needed(span, fast.track_margin, model.track.sleeper_spacing)
    win = track_window(model.track, fast.rail_element_length, n_bays)
    nm = Newmark(dt)
    w_chol = BandedCholesky(nm.effective(win.stiffness, win.damping, win.mass))
    middle = win.rail_rows[win.rail_rows.shape[0] // 2]
    reach = _reach(w_chol, middle[middle >= 0])
    band = _band_of_inverse(w_chol, reach)
    s = model.track.sleeper_spacing
    x_window0 = np.floor((offsets[-1] - fast.track_margin) / s + 1e-9) * s

    # static state at entry: wheel loads on the window, its subgrade forces on the tube
    loads = vm.static_wheel_loads
    unit = np.zeros((win.n, w_count))
    for i in range(w_count):
        dofs, w = win.mesh.rail_interpolation(np.array([offsets[i] - x_window0]))
        r = win.rail_rows.ravel()[dofs[0]]
        keep = r >= 0
        unit[r[keep], i] = w[0][keep]
    u_w = -BandedCholesky(win.stiffness).solve_lapack(unit) @ loads

    has_tube = t.present
    if has_tube:
        system = tube_system(model, fast.tunnel_element_length)
        waves = wave_response(model, system, exc.loads, log=log)
        c_total = system.damping + system.drag_matrix(waves.drag)
        tnm = Newmark(fast.tube_time_step)
        t_chol = BandedCholesky(tnm.effective(system.stiffness, c_total, system.mass))
        sleepers = x_window0 + s * np.arange(win.mesh.n_sleepers)
        on = (sleepers >= 0) & (sleepers <= t.length)
        f_static = np.zeros(system.n)
        if on.any():
            rows_s, w_s = system.interpolation(sleepers[on])
            np.add.at(f_static, rows_s.ravel(), (w_s * (model.track.subgrade_stiffness
                                                        * u_w[win.ballast_rows[on]])[:, None]).ravel())
        u_t = BandedCholesky(system.stiffness).solve_lapack(f_static)
        wave_t0 = -fast.wave_grid_step            # grid times from the vehicle's entry, s
        grid = wave_t0 + fast.wave_grid_step * np.arange(int(np.ceil(duration / fast.wave_grid_step)) + 4)
        wave_u, wave_v = waves.displacement(np.arange(system.n), model.run.pre_run + grid)
        point_rows, point_w = system.interpolation(points)
        wave_pu, wave_pv = waves.displacement(system.operator(points), model.run.pre_run + grid)
        t_parts = (_diagonals(system.stiffness), _diagonals(system.mass), _diagonals(c_total))
        t_row, t_element, t_elements = system.row, system.mesh.element_length, system.mesh.n_elements
        base0 = np.zeros(w_count)
        for i in range(w_count):
            if 0.0 <= offsets[i] <= t.length:
                rows_i, w_i = system.interpolation(offsets[i])
                base0[i] = w_i[0] @ (wave_u[rows_i[0], 1] + u_t[rows_i[0]])
        t_newmark = tnm.coefficients()
        substeps = fast.tube_substeps
    else:
        system, waves = None, None
        f_static = u_t = np.zeros(1)
        t_chol = BandedCholesky(sp.identity(1, format="csr"))
        t_parts = ((np.zeros(1, dtype=np.int64), np.zeros((1, 1))),) * 3
        t_row, t_element, t_elements = -np.ones(2, dtype=np.int64), 1.0, 1
        wave_u = wave_v = np.zeros((1, 2))
        point_rows, point_w = np.zeros((points.size, 4), dtype=np.int64), np.zeros((points.size, 4))
        wave_pu = wave_pv = np.zeros((points.size, int(np.ceil(duration)) + 4))
        wave_t0 = -1.0
        base0 = np.zeros(w_count)
        t_newmark = Newmark(dt).coefficients()
        substeps = 1
    wave_step = fast.wave_grid_step if has_tube else 1.0

    rail0 = unit.T @ u_w + base0                  # rail under each wheel at entry
    q = vehicle.entry_state(vm, rail0, exc.profile(offsets), g_hertz)
    av_inv = np.linalg.inv(nm.effective(vm.stiffness, vm.damping, vm.mass))
    compliance = np.ascontiguousarray(av_inv[:, vm.wheel_dofs])
    force = loads.astype(float).copy()

    n_out = n_steps // stride + 1
    n_cars = vm.cars
    rec = Records(np.zeros(n_out), np.zeros((n_out, n_cars)), np.zeros((n_out, n_cars)), np.zeros((n_out, points.size)),
                  np.zeros((n_out, w_count)), np.zeros((n_out, w_count)), np.zeros(points.size), force.copy(),
                  force.copy(), np.zeros(w_count, dtype=np.int64), np.zeros(w_count, dtype=np.int64),
                  np.zeros(n_cars), np.zeros(n_cars), np.zeros(3))
    rec.zw[0], rec.p[0] = q[vm.wheel_dofs], force
    if has_tube:
        rec.sft[0] = wave_pu[:, 1] + np.einsum("ij,ij->i", point_w, u_t[point_rows])
    rec.max_sft[:] = np.abs(rec.sft[0])
    steps = Steps(n_steps, dt, nm.coefficients(), stride, speed, offsets.astype(float), float(wave_t0),
                  float(wave_step), substeps, t_newmark)
    window = Window(w_chol.unit, band, reach, _diagonals(win.mass), _diagonals(win.damping), win.rail_rows.astype(np.int64),
                    win.ballast_rows.astype(np.int64), win.shift_source.astype(np.int64), float(win.mesh.element_length),
                    float(s), float(fast.track_margin), float(model.track.subgrade_stiffness),
                    float(model.track.subgrade_damping), u_w, np.zeros(win.n), np.zeros(win.n), np.array([x_window0]))
    tube = Tube(has_tube, t_chol.unit, t_parts[0], t_parts[1], t_parts[2], float(t_element), int(t_elements),
                t_row.astype(np.int64), u_t.astype(float), np.zeros_like(u_t), np.zeros_like(u_t),
                f_static.astype(float), np.ascontiguousarray(wave_u), np.ascontiguousarray(wave_v),
                point_rows.astype(np.int64), np.ascontiguousarray(point_w), np.ascontiguousarray(wave_pu),
                np.ascontiguousarray(wave_pv))
    train = Train(vm.wheel_dofs.astype(np.int64), vm.carbody_dofs.astype(np.int64), vm.bounce_dofs.astype(np.int64),
                  av_inv, compliance, np.diag(vm.mass).copy(), np.ascontiguousarray(vm.damping), vm.gravity_load.copy(),
                  q, np.zeros(q.size), np.zeros(q.size), q.copy(), q[vm.carbody_dofs].copy(),
                  float(num.divergence_limit), model.train.coupling == "independent")
    block = contact.newton_block(w_count, n_cars)
    contacts = Contacts(float(g_hertz), float(num.contact_tolerance), int(num.contact_max_iterations), block,
                        _wheel_pairs(offsets, reach, win.bay_dofs, s), exc.profile.values,
                        float(exc.profile.spacing), float(exc.profile.fade_in_length), force)
    status = _kernel(steps, window, tube, train, contacts, rec)
    summary = rec.summary
    if status == CONTACT_FAILED:
        raise ContactConvergenceError(
            f"contact iteration did not reach {num.contact_tolerance:g} m in {num.contact_max_iterations} "
            f"iterations at t = {summary[0]:.5f} s (last change {summary[1]:.3g} m)")
    if status == DIVERGED:
        raise NumericalError(f"the run diverged: a vehicle displacement of {summary[1]:.3g} m (from its static place) "
                             f"at t = {summary[0]:.4f} s exceeds numerics.divergence_limit = {num.divergence_limit:g} m")
    if status == NON_FINITE:
        raise NumericalError(f"response became non-finite by t = {summary[0]:.4f} s")
    res = Passage(
        time=rec.t, carbody_displacement=rec.zc, carbody_acceleration=rec.ac, sft_displacement=rec.sft,
        wheelset_displacement=rec.zw, wheel_rail_force=rec.p, max_carbody_displacement=rec.max_zc,
        max_carbody_acceleration=rec.max_ac, max_sft_displacement=rec.max_sft,
        max_wheel_rail_force=rec.p_max, min_wheel_rail_force=rec.p_min,
        contact_loss_duration=rec.loss_steps * dt, contact_loss_events=rec.loss_events,
        contact_iterations_max=int(summary[2]), static_wheel_load=loads, steps=n_steps,
    )
    return FastRun(res, waves, system, win)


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


# ---- numba's cache and the parts ----------------------------------------------------------
# numba keys a cached function to its own file only: a change to a compiled part it calls from
# another module (contact.py, newmark.py, ...) would leave the old code in this file's cache
# (numba's documentation, "Cache invalidation"), and so would a change to a global the kernel
# froze at compile time (vehicle.N_DOF, vehicle.WHEELSETS). So this module's caches are
# dropped whenever any of these modules' source changes.
PARTS = (banded, beam, contact, irregularity, newmark, vehicle)
_CACHED = (_band_axpy, _tube_weights, _cubic_in_time, _inverse, _tube_step, _wheel_weights, _free_window,
           _free_vehicle, _contact_problem, _finish_window, _finish_vehicle, _subgrade_forces, _move_window, _kernel)
STAMP = "fast-parts.sha256"


def parts_digest() -> str:
    """SHA-256 of the sources of the compiled parts the kernel calls."""
    return hashlib.sha256(b"".join(Path(m.__file__).read_bytes() for m in PARTS)).hexdigest()


def refresh_cache() -> bool:
    """Drop this module's numba caches if the parts changed since they were written; True if so."""
    stamp = Path(_kernel._cache.cache_path) / STAMP
    digest = parts_digest()
    try:
        if stamp.read_text() == digest:
            return False
    except OSError:
        pass
    for function in _CACHED:
        function._cache.flush()
    try:
        stamp.parent.mkdir(parents=True, exist_ok=True)
        temporary = stamp.with_suffix(f".{id(stamp)}.part")
        temporary.write_text(digest)
        temporary.replace(stamp)
    except OSError:  # a read-only cache: numba will not write one either
        pass
    return True


refresh_cache()
