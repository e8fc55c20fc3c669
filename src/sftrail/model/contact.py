"""Nonlinear Hertzian wheel-rail contact (paper Eq. 17) and the contact iteration (Eq. 20).

F = (delta / G)^(3/2) for an indentation delta > 0 (m), else 0: the wheel may lose contact.
The indentation is delta = rail displacement + irregularity - wheel displacement (all upward).
The compiled functions here are the one implementation both solvers use in their steps.
"""

from __future__ import annotations

import numpy as np
from numba import njit

# what solve_contacts returns besides the iteration count when it fails
NOT_CONVERGED = -1


@njit(cache=True, nogil=True, inline="always")
def hertz(delta, hertz_constant):
    """Contact force (N, compression positive) of an indentation delta (m); G in m N^(-2/3)."""
    x = max(delta, 0.0) / hertz_constant
    return x * np.sqrt(x)       # x^(3/2) by one square root: pow costs several times more


@njit(cache=True, nogil=True, inline="always")
def hertz_slope(delta, hertz_constant):
    """dF/d(delta), N/m: 3/2 delta^(1/2) / G^(3/2) = 3/2 (delta / G)^(1/2) / G, zero out of contact."""
    return 1.5 * np.sqrt(max(delta, 0.0) / hertz_constant) / hertz_constant


@njit(cache=True, nogil=True)
def _hertz_each(indentation, hertz_constant, force, slope):
    for k in range(indentation.size):
        force[k] = hertz(indentation[k], hertz_constant)
        slope[k] = hertz_slope(indentation[k], hertz_constant)


def _hertz_arrays(indentation, hertz_constant):
    d = np.asarray(indentation, dtype=float)
    force, slope = np.empty(d.shape), np.empty(d.shape)
    _hertz_each(np.ascontiguousarray(d).reshape(-1), float(hertz_constant), force.reshape(-1), slope.reshape(-1))
    return force, slope


def hertz_force(indentation, hertz_constant: float):
    """Contact force (N) for indentations (m), any shape."""
    return _hertz_arrays(indentation, hertz_constant)[0]


def hertz_stiffness(indentation, hertz_constant: float):
    """dF/d(delta) (N/m) for indentations (m), any shape."""
    return _hertz_arrays(indentation, hertz_constant)[1]


def static_indentation(force, hertz_constant: float):
    """Indentation (m) that carries ``force`` (N, a number or one per wheel): G F^(2/3)."""
    return hertz_constant * np.power(force, 2.0 / 3.0)


@njit(cache=True, nogil=True)
def solve_block(a, b, x, first, n):
    """x = -a^-1 b for a small dense Jacobian a[:n, :n] and the entries first .. first + n - 1 of b
    and x, by Gaussian elimination with partial pivoting (a and b are overwritten). Offsets, not
    slices: a slice is a strided array to numba, and its indexing costs more."""
    for c in range(n):
        pivot = c
        for r in range(c + 1, n):
            if abs(a[r, c]) > abs(a[pivot, c]):
                pivot = r
        if pivot != c:
            for k in range(n):
                a[c, k], a[pivot, k] = a[pivot, k], a[c, k]
            b[first + c], b[first + pivot] = b[first + pivot], b[first + c]
        for r in range(c + 1, n):
            f = a[r, c] / a[c, c]
            for k in range(c, n):
                a[r, k] -= f * a[c, k]
            b[first + r] -= f * b[first + c]
    for c in range(n - 1, -1, -1):
        acc = b[first + c]
        for k in range(c + 1, n):
            acc -= a[c, k] * x[first + k]
        x[first + c] = acc / a[c, c]
    for c in range(n):
        x[first + c] = -x[first + c]


@njit(cache=True, nogil=True, inline="always")
def solve_contacts(gap, compliance, rail_compliance, vehicle_compliance, p, hertz_constant, tolerance,
                   max_iterations, block, jac, res, dp):
    """The Hertz contacts of one step by Newton's method (Eqs. 17, 20), in place on ``p``.

    The contact forces p (W,) satisfy p = F(gap - compliance p) with F the Hertz law, where
    ``compliance`` (W, W) is the rail's plus the vehicle's displacement per unit wheel force.
    Newton iterates from the given p until the largest change of the rail under the wheels
    (``rail_compliance`` dp) and of every vehicle DOF (``vehicle_compliance`` (V, W) dp) is
    below ``tolerance`` (m, Eq. 20); p ends as the Hertz force of the final indentation. The
    Jacobian is solved in diagonal blocks of ``block`` wheels (a car's four; all W for one car,
    exact Newton): the residual always couples every wheel, so the fixed point is the same, and
    with independent cars the blocks are the whole Jacobian. ``jac`` (block, block), ``res``,
    ``dp`` (W,): scratch. Returns (iterations, last change); NOT_CONVERGED iterations when
    ``max_iterations`` did not reach the tolerance.
    """
    n = p.size
    change = 0.0
    for iteration in range(1, max_iterations + 1):
        for first in range(0, n, block):
            last = min(first + block, n)
            for i in range(first, last):
                d = gap[i]
                for j in range(n):
                    d -= compliance[i, j] * p[j]
                res[i] = p[i] - hertz(d, hertz_constant)
                kh = hertz_slope(d, hertz_constant)
                for j in range(first, last):
                    jac[i - first, j - first] = (1.0 if i == j else 0.0) + kh * compliance[i, j]
            solve_block(jac, res, dp, first, last - first)
        for i in range(n):
            p[i] += dp[i]
        change = 0.0
        for i in range(n):
            cg = 0.0
            for j in range(n):
                cg += rail_compliance[i, j] * dp[j]
            change = max(change, abs(cg))
        for k in range(vehicle_compliance.shape[0]):
            cv = 0.0
            for j in range(n):
                cv += vehicle_compliance[k, j] * dp[j]
            change = max(change, abs(cv))
        if change < tolerance:
            for i in range(n):
                d = gap[i]
                for j in range(n):
                    d -= compliance[i, j] * p[j]
                res[i] = hertz(d, hertz_constant)
            for i in range(n):
                p[i] = res[i]
            return iteration, change
    return NOT_CONVERGED, change


def newton_block(wheels: int, cars: int) -> int:
    """Wheels per diagonal block of the contact Jacobian (``solve_contacts``): one car's (for one
    car, exact Newton, as for the paper's vehicle), so that a train's cost is linear in its cars."""
    return wheels // cars


@njit(cache=True, nogil=True, inline="always")
def count_lift_off(p, p_max, p_min, loss_steps, loss_events, in_contact):
    """Extremes of the wheel forces and the lift-offs of one step (a wheel out of contact has
    p <= 0; an event is each loss of contact), in place."""
    for i in range(p.size):
        p_max[i] = max(p_max[i], p[i])
        p_min[i] = min(p_min[i], p[i])
        lost = p[i] <= 0.0
        if lost:
            loss_steps[i] += 1
            if in_contact[i]:
                loss_events[i] += 1
        in_contact[i] = not lost
