"""The 10-DOF vertical vehicle: carbody and two bogies in bounce and pitch, four wheelsets
(paper Eq. 14, Fig. 6); and a train of such cars, one behind the other.

The model keeps one rail line, so it carries half the vehicle: half the masses and pitch
inertias of Table 1, one primary spring per wheelset and one secondary spring per bogie (the
per-axle-box and per-bogie-side values of Table 1; with ``suspension_per = 'wheelset'`` Table
1's values are read as per wheelset and per bogie, both sides together, and the half vehicle
gets half of each). Displacements are upward, pitch positive nose-up (front end up). The
vehicle runs towards +x; wheelset 1 leads.

DOF order of a car: [z_c, phi_c, z_b1, phi_b1, z_b2, phi_b2, z_w1, z_w2, z_w3, z_w4]; a train
stacks its cars from the head. Car k's centre is k car spacings behind the first car's; its
carbody mass may differ (``train.carbody_masses``, the pitch inertia scaled with it). Coupled
cars have a vertical spring and damper between the rear end of each carbody and the front end
of the next (half a car spacing from each centre; half the coupler in the half model).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import contact
from ..params import Train, Vehicle

N_DOF = 10                      # per car
WHEELSETS = 4                   # per car
WHEEL_DOFS = np.arange(N_DOF - WHEELSETS, N_DOF)   # of one car
CARBODY_BOUNCE, CARBODY_PITCH = 0, 1
BOUNCE = np.array([0, 2, 4, 6, 7, 8, 9])   # the DOFs of a car that are displacements (m), not rotations
SIDES = 2  # the modelled half carries one of two sides


@dataclass(frozen=True)
class VehicleMatrices:
    """The half vehicle or train: matrices over all its DOFs and where its wheels and bodies are."""

    mass: np.ndarray           # (n, n) kg, kg m^2
    damping: np.ndarray        # (n, n)
    stiffness: np.ndarray      # (n, n)
    gravity_load: np.ndarray   # (n,) N, weight of each body (downward, so negative)
    wheel_offsets: np.ndarray  # (W,) m, wheelset positions ahead of the first carbody's centre
    wheel_dofs: np.ndarray     # (W,) DOF of each wheelset
    carbody_dofs: np.ndarray   # (cars,) bounce DOF of each carbody
    bounce_dofs: np.ndarray    # DOFs that are displacements (m)
    static_wheel_loads: np.ndarray  # (W,) N, load of each wheel in static equilibrium on a level track

    @property
    def cars(self) -> int:
        return self.carbody_dofs.size

    @property
    def static_wheel_load(self) -> float:
        """The first wheel's static load, N (every wheel's, for one car: it is statically determinate)."""
        return float(self.static_wheel_loads[0])


def wheel_offsets(v: Vehicle) -> np.ndarray:
    lc, lb = v.bogie_semi_distance, v.wheelset_semi_distance
    return np.array([lc + lb, lc - lb, -lc + lb, -lc - lb])


def _spring_vectors(v: Vehicle):
    """Elongation vectors of the secondary (2) and primary (4) suspensions."""
    lc, lb = v.bogie_semi_distance, v.wheelset_semi_distance
    secondary = []
    for i, s in enumerate((lc, -lc)):
        a = np.zeros(N_DOF)
        a[CARBODY_BOUNCE], a[CARBODY_PITCH], a[2 + 2 * i] = 1.0, s, -1.0
        secondary.append(a)
    primary = []
    for j in range(4):
        bogie = j // 2
        a = np.zeros(N_DOF)
        a[2 + 2 * bogie], a[3 + 2 * bogie], a[6 + j] = 1.0, (lb if j % 2 == 0 else -lb), -1.0
        primary.append(a)
    return np.array(secondary), np.array(primary)


def _car(v: Vehicle, gravity: float, mass_factor: float):
    """Mass (diagonal), damping, stiffness and gravity load of one half car; the carbody's mass and
    pitch inertia times ``mass_factor``."""
    mass = np.array([v.carbody_mass * mass_factor, v.carbody_pitch_inertia * mass_factor, v.bogie_mass,
                     v.bogie_pitch_inertia, v.bogie_mass, v.bogie_pitch_inertia] + [v.wheelset_mass] * 4) / SIDES
    secondary, primary = _spring_vectors(v)
    share = 1.0 if v.suspension_per == "side" else 1.0 / SIDES   # of Table 1's value, in one side
    k = share * (v.secondary_stiffness * secondary.T @ secondary + v.primary_stiffness * primary.T @ primary)
    c = share * (v.secondary_damping * secondary.T @ secondary + v.primary_damping * primary.T @ primary)
    weight = np.zeros(N_DOF)
    weight[BOUNCE] = -gravity * mass[BOUNCE]
    return mass, c, k, weight


def train_matrices(v: Vehicle, train: Train, gravity: float) -> VehicleMatrices:
    """Mass, damping, stiffness and gravity load of the half train, its wheels' and bodies' places."""
    n_cars = train.cars
    n = N_DOF * n_cars
    mass, c, k, weight = np.zeros(n), np.zeros((n, n)), np.zeros((n, n)), np.zeros(n)
    for car in range(n_cars):
        block = slice(N_DOF * car, N_DOF * (car + 1))
        mass[block], c[block, block], k[block, block], weight[block] = _car(
            v, gravity, train.carbody_masses[car] / v.carbody_mass)
    if train.coupling == "coupled":
        arm = 0.5 * train.car_spacing
        for car in range(n_cars - 1):
            e = np.zeros(n)   # rear end of this carbody less the front end of the next
            e[N_DOF * car + CARBODY_BOUNCE], e[N_DOF * car + CARBODY_PITCH] = 1.0, -arm
            e[N_DOF * (car + 1) + CARBODY_BOUNCE], e[N_DOF * (car + 1) + CARBODY_PITCH] = -1.0, -arm
            k += train.coupler_stiffness / SIDES * np.outer(e, e)
            c += train.coupler_damping / SIDES * np.outer(e, e)
    cars = np.arange(n_cars)
    wheel_dofs = (N_DOF * cars[:, None] + WHEEL_DOFS[None, :]).ravel()
    offsets = (wheel_offsets(v)[None, :] - train.car_spacing * cars[:, None]).ravel()
    vm = VehicleMatrices(np.diag(mass), c, k, weight, offsets, wheel_dofs, N_DOF * cars,
                         (N_DOF * cars[:, None] + BOUNCE[None, :]).ravel(), np.zeros(wheel_dofs.size))
    if train.coupling == "coupled":
        loads = _supported_loads(vm)
    else:   # each car statically determinate: a quarter of its weight on each wheel
        loads = np.repeat([-float(weight[N_DOF * car:N_DOF * (car + 1)].sum()) / WHEELSETS for car in cars],
                          WHEELSETS)
    return replace(vm, static_wheel_loads=loads)


def _supported_loads(vm: VehicleMatrices) -> np.ndarray:
    """Wheel loads (N) of the train standing on level rigid supports: K_ff q_f = g_f with the wheels
    held, and each wheel's support force K_wf q_f - g_w."""
    free = np.setdiff1d(np.arange(vm.gravity_load.size), vm.wheel_dofs)
    q_free = np.linalg.solve(vm.stiffness[np.ix_(free, free)], vm.gravity_load[free])
    return vm.stiffness[np.ix_(vm.wheel_dofs, free)] @ q_free - vm.gravity_load[vm.wheel_dofs]


def vehicle_matrices(v: Vehicle, gravity: float) -> VehicleMatrices:
    """The single half vehicle (a train of one car)."""
    return train_matrices(v, Train(1, 2.0 * v.wheelbase_span, (v.carbody_mass,), "independent", 0.0, 0.0), gravity)


def static_state(vm: VehicleMatrices, wheel_displacement: np.ndarray) -> np.ndarray:
    """Vehicle displacements in static equilibrium over wheelsets held at ``wheel_displacement``."""
    wheels = vm.wheel_dofs
    free = np.setdiff1d(np.arange(vm.gravity_load.size), wheels)
    q = np.zeros(vm.gravity_load.size)
    q[wheels] = wheel_displacement
    rhs = vm.gravity_load[free] - vm.stiffness[np.ix_(free, wheels)] @ wheel_displacement
    q[free] = np.linalg.solve(vm.stiffness[np.ix_(free, free)], rhs)
    return q


def entry_state(vm: VehicleMatrices, rail_under_wheels, irregularity_under_wheels, hertz_constant: float):
    """The vehicle's displacements as it enters: each wheel pressed into the rail by the Hertz
    indentation of its static load, the bodies in equilibrium over the wheelsets."""
    indentation = contact.static_indentation(vm.static_wheel_loads, hertz_constant)
    return static_state(vm, np.asarray(rail_under_wheels) + np.asarray(irregularity_under_wheels) - indentation)
