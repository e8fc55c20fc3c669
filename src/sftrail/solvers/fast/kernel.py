"""The fast solver's step loop, compiled (numba): one pass over the passage with no Python in
between. Its state arrives as named tuples of arrays built by ``builders`` (by keyword, so two
arrays of one shape cannot trade places), its work arrays in ``Scratch``; the kernel writes the
records and returns a status. Contact, Newton iteration and Eq. 20 are the reference's
(``model.contact``); the Newmark update is ``numerics.newmark``'s.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from ...model import vehicle
from ...model.contact import NOT_CONVERGED, count_lift_off, solve_contacts
from ...model.irregularity import profile_value
from ...numerics.banded import compiled_substitute_vector as _band_solve
from ...numerics.beam import hermite
from ...numerics.newmark import end_of_step

CAR_DOFS, CAR_WHEELS = vehicle.N_DOF, vehicle.WHEELSETS   # compile-time constants of the loops

# kernel status codes
OK, CONTACT_FAILED, NON_FINITE, DIVERGED = 0, 1, 2, 3

# ---- the state of a passage, grouped (numba named tuples of arrays: nothing at run time) ----
# The types live here, beside the functions numba caches for them.

Steps = namedtuple("Steps", "n dt newmark stride speed offsets wave_t0 wave_step substeps tube_newmark")
Window = namedtuple("Window", "factor band reach mass damping rail_rows ballast_rows shift element sleeper margin "
                              "subgrade_k subgrade_c u v a x")
Tube = namedtuple("Tube", "present factor stiffness mass damping element elements row u v a f_static "
                          "wave_u wave_v point_rows point_w wave_pu wave_pv")
Train = namedtuple("Train", "wheel_dofs carbody_dofs bounce_dofs effective_inverse compliance mass damping gravity "
                            "q qd qdd q_start carbody0 limit independent")
Contacts = namedtuple("Contacts", "hertz tolerance max_iterations block pairs profile spacing fade force")
# the step loop's work arrays: the window's (hm hc rhs swap), the tube step's (t_rhs hmt hct, the
# step's end u_t1 v_t1 a_t1, the subgrade force accumulated f_acc and its two last averages
# f_prev f_last, the points' train part train_points), the sleepers' tube weights (sleeper_rows
# sleeper_w sleeper_on), the wheels' (rows wts base gap p g comp, Newton's jac res dp, one
# wheel's Hermite weights hw tr tw, in_contact) and the vehicle's (hmv hcv rv q0 q1)
Scratch = namedtuple("Scratch", "hm hc rhs swap t_rhs hmt hct u_t1 v_t1 a_t1 f_acc f_prev f_last train_points "
                                "sleeper_rows sleeper_w sleeper_on rows wts base gap p g comp jac res dp hw tr tw "
                                "in_contact hmv hcv rv q0 q1")


def scratch(window_dofs: int, tube_dofs: int, vehicle_dofs: int, wheels: int, points: int, sleepers: int,
            block: int) -> Scratch:
    """The kernel's work arrays for a window, tube and vehicle of these sizes (zeros)."""
    nw, nt, nv = window_dofs, tube_dofs, vehicle_dofs
    return Scratch(
        hm=np.zeros(nw), hc=np.zeros(nw), rhs=np.zeros(nw), swap=np.zeros(nw),
        t_rhs=np.zeros(nt), hmt=np.zeros(nt), hct=np.zeros(nt),
        u_t1=np.zeros(nt), v_t1=np.zeros(nt), a_t1=np.zeros(nt),
        f_acc=np.zeros(nt), f_prev=np.zeros(nt), f_last=np.zeros(nt), train_points=np.zeros((points, 4)),
        sleeper_rows=np.zeros((sleepers, 4), dtype=np.int64), sleeper_w=np.zeros((sleepers, 4)),
        sleeper_on=np.zeros(sleepers, dtype=np.bool_),
        rows=np.zeros((wheels, 4), dtype=np.int64), wts=np.zeros((wheels, 4)),
        base=np.zeros(wheels), gap=np.zeros(wheels), p=np.zeros(wheels),
        g=np.zeros((wheels, wheels)), comp=np.zeros((wheels, wheels)),
        jac=np.zeros((block, block)), res=np.zeros(wheels), dp=np.zeros(wheels),
        hw=np.zeros(4), tr=np.zeros(4, dtype=np.int64), tw=np.zeros(4),
        in_contact=np.ones(wheels, dtype=np.bool_),
        hmv=np.zeros(nv), hcv=np.zeros(nv), rv=np.zeros(nv), q0=np.zeros(nv), q1=np.zeros(nv),
    )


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


@njit(cache=True, nogil=True, inline="always")
def _inverse(band, reach, i, j):
    """Entry (i, j) of the window's inverse effective matrix, from its band (zero beyond ``reach``)."""
    d = j - i
    if d > reach or d < -reach:
        return 0.0
    return band[i, d + reach]


@njit(cache=True, nogil=True)
def _tube_step(s, tube, step, work):
    """The tube's Newmark step under the window's subgrade forces (every ``substeps`` steps): the
    force extrapolated linearly from the two previous intervals' averages (an explicit coupling);
    the observation points' train part at both ends of the step, for the cubic in time."""
    f_acc, f_prev, f_last = work.f_acc, work.f_prev, work.f_last
    u1, v1, a1 = work.u_t1, work.v_t1, work.a_t1
    rhs, hm, hc, points = work.t_rhs, work.hmt, work.hct, work.train_points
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
        hm[i] = tn.a2 * tube.v[i] + tn.a3 * tube.a[i]
        hc[i] = tn.a4 * tube.v[i] + tn.a5 * tube.a[i]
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
def _wheel_weights(s, win, tube, t1, theta_w, ig, theta_t, work):
    """Each wheel's rail rows and Hermite weights in the window (-1: a held end), and its base: the
    tube's wave response and train part under it (zero off the tube)."""
    u1, v1, rows, wts, base = work.u_t1, work.v_t1, work.rows, work.wts, work.base
    hw, tr, tw = work.hw, work.tr, work.tw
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
                train = _cubic_in_time(theta_t, s.tube_newmark.dt, tube.u[r], tube.v[r], u1[r], v1[r])
                base[i] += tw[a] * (wave + train)


@njit(cache=True, nogil=True, inline="always")
def _free_window(s, win, work):
    """The window's displacement at the step's end without this step's wheel forces (total form)."""
    hm, hc, rhs = work.hm, work.hc, work.rhs
    nm = s.newmark
    for i in range(win.u.size):
        hm[i] = nm.a0 * win.u[i] + nm.a2 * win.v[i] + nm.a3 * win.a[i]
        hc[i] = nm.a1 * win.u[i] + nm.a4 * win.v[i] + nm.a5 * win.a[i]
        rhs[i] = 0.0
    _band_axpy(win.mass, hm, rhs, 1.0)
    _band_axpy(win.damping, hc, rhs, 1.0)
    _band_solve(win.factor, rhs)


@njit(cache=True, nogil=True, inline="always")
def _free_vehicle(s, train, work):
    """The vehicle's displacements at the step's end without this step's wheel forces. Independent
    cars' matrices are block diagonal: each car's block alone, its size a compile-time constant
    (the loops unrolled, the cost linear in the cars); coupled cars' inverse is dense."""
    hmv, hcv, rv, q0 = work.hmv, work.hcv, work.rv, work.q0
    nm = s.newmark
    n = train.q.size
    for k in range(n):
        hmv[k] = nm.a0 * train.q[k] + nm.a2 * train.qd[k] + nm.a3 * train.qdd[k]
        hcv[k] = nm.a1 * train.q[k] + nm.a4 * train.qd[k] + nm.a5 * train.qdd[k]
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
def _contact_problem(s, win, train, contacts, t1, work):
    """The condensed contact problem of the step: the free gap of each wheel and the rail's (``g``,
    wheel pairs within the inverse's reach) plus the vehicle's compliance between the wheels."""
    rows, wts, base, rhs, q0 = work.rows, work.wts, work.base, work.rhs, work.q0
    g, comp, gap = work.g, work.comp, work.gap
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
def _finish_window(s, win, work):
    """The window's state at the step's end: the free response less the wheel forces' responses
    (each within the inverse's reach of its rail DOF), then the Newmark update."""
    rows, wts, p, rhs = work.rows, work.wts, work.p, work.rhs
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
def _finish_vehicle(s, train, work):
    """The vehicle's state at the step's end: the free response plus the wheel forces'; the DOF
    whose displacement left ``limit`` of its static place (diverged, or not finite), else -1."""
    q0, p, q1 = work.q0, work.p, work.q1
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
def _subgrade_forces(win, tube, work, moved):
    """The window's subgrade forces on the tube, accumulated over the tube's step."""
    sleeper_rows, sleeper_w, sleeper_on, f_acc = work.sleeper_rows, work.sleeper_w, work.sleeper_on, work.f_acc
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
def _move_window(s, win, t1, work):
    """Move the window one bay when the last wheel has passed one more sleeper; True if it moved."""
    swap = work.swap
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
def _kernel(s, win, tube, train, contacts, rec, work):
    """The passage, step by step: tube sub-step, wheel weights, free window, free vehicle, contact
    Newton (Eqs. 17, 20), the ends of the step, the subgrade forces on the tube, records."""
    n_points = rec.max_sft.size
    w_count, n_cars = s.offsets.size, train.carbody_dofs.size
    work.u_t1[:] = tube.u
    work.v_t1[:] = tube.v
    work.a_t1[:] = tube.a
    work.f_acc[:] = 0.0
    work.f_prev[:] = tube.f_static
    work.f_last[:] = tube.f_static
    work.in_contact[:] = True
    p, gap, in_contact = work.p, work.gap, work.in_contact
    train_points = work.train_points
    moved = True
    worst = 0
    tau = s.tube_newmark.dt   # the tube's step, s
    t_interval0 = 0.0
    for step in range(1, s.n + 1):
        t1 = step * s.dt
        if tube.present and (step - 1) % s.substeps == 0:
            _tube_step(s, tube, step, work)
            t_interval0 = (step - 1) * s.dt
        theta_t = (t1 - t_interval0) / tau
        sg = (t1 - s.wave_t0) / s.wave_step
        ig = int(sg)
        theta_w = sg - ig
        _wheel_weights(s, win, tube, t1, theta_w, ig, theta_t, work)
        _free_window(s, win, work)
        _free_vehicle(s, train, work)
        _contact_problem(s, win, train, contacts, t1, work)
        for i in range(w_count):
            p[i] = contacts.force[i]
            if not np.isfinite(gap[i]):
                rec.summary[0] = t1
                return NON_FINITE
        iteration, change = solve_contacts(gap, work.comp, work.g, train.compliance, p, contacts.hertz,
                                           contacts.tolerance, contacts.max_iterations, contacts.block, work.jac,
                                           work.res, work.dp)
        if iteration == NOT_CONVERGED:
            rec.summary[0] = t1
            rec.summary[1] = change
            return CONTACT_FAILED
        worst = max(worst, iteration)
        _finish_window(s, win, work)
        diverged = _finish_vehicle(s, train, work)
        for i in range(w_count):
            contacts.force[i] = p[i]
        if diverged >= 0:
            rec.summary[0] = t1
            rec.summary[1] = train.q[diverged] - train.q_start[diverged]
            return DIVERGED
        if tube.present:
            _subgrade_forces(win, tube, work, moved)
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
        if _move_window(s, win, t1, work):
            moved = True
        if step % 1024 == 0:
            if not (np.isfinite(train.q[0]) and np.isfinite(win.u[0]) and np.isfinite(p[0])):
                rec.summary[0] = t1
                return NON_FINITE
    rec.summary[2] = worst
    return OK


# the compiled functions whose numba caches ``cache.refresh`` drops when a part changes
CACHED = (_band_axpy, _tube_weights, _cubic_in_time, _inverse, _tube_step, _wheel_weights, _free_window,
          _free_vehicle, _contact_problem, _finish_window, _finish_vehicle, _subgrade_forces, _move_window, _kernel)
