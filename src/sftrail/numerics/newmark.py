"""Newmark-beta time integration, average-acceleration variant (beta = 1/4, gamma = 1/2).

Unconditionally stable and without numerical damping for linear systems. With effective
stiffness A = K + a0 M + a1 C, a step solves A u1 = F1 + M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a).
The solver marches it in incremental form, A du = F1 - K u + M (a2 v + a3 a) + C (a4 v + a5 a),
u1 = u + du: algebraically the same, but the large a0 M u terms no longer cancel in floating
point, so round-off scales with the step's change rather than with the displacement.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np
from numba import njit

BETA = 0.25
GAMMA = 0.5

# the scheme as the compiled steps see it: the coefficients of A and of the history terms, the
# step dt (s) and gamma
Coefficients = namedtuple("Coefficients", "a0 a1 a2 a3 a4 a5 dt gamma")


@dataclass(frozen=True)
class Newmark:
    dt: float
    beta: float = BETA
    gamma: float = GAMMA

    @property
    def a0(self):
        return 1.0 / (self.beta * self.dt**2)

    @property
    def a1(self):
        return self.gamma / (self.beta * self.dt)

    @property
    def a2(self):
        return 1.0 / (self.beta * self.dt)

    @property
    def a3(self):
        return 1.0 / (2.0 * self.beta) - 1.0

    @property
    def a4(self):
        return self.gamma / self.beta - 1.0

    @property
    def a5(self):
        return self.dt / 2.0 * (self.gamma / self.beta - 2.0)

    def effective(self, k, c, m):
        """Effective stiffness K + a0 M + a1 C."""
        return k + self.a0 * m + self.a1 * c

    def history(self, u, v, a):
        """(mass vector, damping vector): M and C multiply these in the step's right-hand side."""
        return self.a0 * u + self.a2 * v + self.a3 * a, self.a1 * u + self.a4 * v + self.a5 * a

    def increment_history(self, v, a):
        """(mass vector, damping vector) of the incremental form's right-hand side."""
        return self.a2 * v + self.a3 * a, self.a4 * v + self.a5 * a

    def update(self, u, v, a, u1):
        """Velocity and acceleration at the end of a step with new displacement u1."""
        shape = np.broadcast(u, v, a, u1).shape
        u, v, a, u1 = (np.ascontiguousarray(np.broadcast_to(x, shape), dtype=float).reshape(-1) for x in (u, v, a, u1))
        v1, a1 = np.empty_like(u), np.empty_like(u)
        _end_of_step_each(self.coefficients(), u, v, a, u1, v1, a1)
        return v1.reshape(shape), a1.reshape(shape)

    def coefficients(self) -> Coefficients:
        """The compiled steps' view of the scheme (floats)."""
        return Coefficients(a0=float(self.a0), a1=float(self.a1), a2=float(self.a2), a3=float(self.a3),
                            a4=float(self.a4), a5=float(self.a5), dt=float(self.dt), gamma=float(self.gamma))


@njit(cache=True, nogil=True, inline="always")
def end_of_step(coefficients, u, v, a, u1):
    """(velocity, acceleration) at the end of a step from (u, v, a) to the displacement u1: the
    one Newmark update of both solvers (``coefficients`` as ``Newmark.coefficients``)."""
    a0, a2, a3, dt, gamma = coefficients.a0, coefficients.a2, coefficients.a3, coefficients.dt, coefficients.gamma
    acc = a0 * (u1 - u) - a2 * v - a3 * a
    return v + dt * ((1.0 - gamma) * a + gamma * acc), acc


@njit(cache=True, nogil=True)
def _end_of_step_each(coefficients, u, v, a, u1, v1, a1):
    for k in range(u.size):
        v1[k], a1[k] = end_of_step(coefficients, u[k], v[k], a[k], u1[k])


def integrate_linear(m, c, k, force, u0, v0, dt: float, n_steps: int):
    """Displacements and velocities (each (n_steps + 1, n)) of a small dense linear system
    M u'' + C u' + K u = force(t), marched n_steps steps from u0, v0."""
    m, c, k = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (m, c, k))
    nm = Newmark(dt)
    u = np.atleast_1d(np.asarray(u0, dtype=float))
    v = np.atleast_1d(np.asarray(v0, dtype=float))
    a = np.linalg.solve(m, np.atleast_1d(force(0.0)) - c @ v - k @ u)
    inverse = np.linalg.inv(nm.effective(k, c, m))
    us, vs = [u.copy()], [v.copy()]
    for n in range(1, n_steps + 1):
        hm, hc = nm.history(u, v, a)
        u1 = inverse @ (np.atleast_1d(force(n * dt)) + m @ hm + c @ hc)
        v, a = nm.update(u, v, a, u1)
        u = u1
        us.append(u.copy())
        vs.append(v.copy())
    return np.array(us), np.array(vs)
