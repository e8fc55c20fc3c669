"""The wheel-rail force of a harmonic irregularity in the frequency domain: the linearised
"moving irregularity" model of the wheel on the track, independent of the time-domain solvers.

The wheels stand still and the irregularity r_i = a e^{i Omega x_i} passes under them at the
train's speed, w = Omega v. The dynamic contact forces p (compression positive, 4 wheels)
follow from the three receptances at the contact points (Knothe and Grassie 1993; Zhai 2020):

    (A_W(w) + A_C + A_R(w)) p = r

* A_W, the vehicle's: the 10-DOF vehicle's receptance at its wheels, (K - w^2 M + i w C)^-1;
* A_C = I / k_H, the contact's: Hertz (Eq. 17) linearised at the static wheel load,
  k_H = 3/2 P0^(1/3) / G;
* A_R, the track's: the rail an exact Euler-Bernoulli beam between sleepers (its dynamic
  stiffness in closed form, not finite elements), on the frequency-dependent stiffness of each
  support (pad, half sleeper, ballast spring and mass, subgrade to rigid ground), a long track
  solved for unit loads at the wheels. The wheels' places relative to the sleepers change as
  the train runs, so A_R is averaged over one sleeper bay (to first order, the response at the
  excitation frequency of a wheel rolling over discrete supports).
* plus the load's motion: the plain moving-irregularity model treats the wheels as standing
  still; a load moving at v excites the track at the Doppler-shifted w - k v of each rail
  wavenumber k. That correction is taken from the same track with its supports smeared along
  the rail (the beam on a locally reacting foundation of the support's impedance per metre),
  in the moving frame: A(xi) = -1/(2 pi) int e^{i k xi} dk / (EI k^4 - m (w - k v)^2 + K(w - k v)/s),
  added as A_smeared(w, v) - A_smeared(w, 0). At 320 km/h near the P2 resonance it is 8 % of
  the force; without it the model is the classical one, good at low speed.

Signs: displacements upward, a unit load on the rail downward (the rail moves down by A_R p);
the contact force pushes the wheel up (the wheel moves up by A_W p).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from .. import solvers
from ..model import vehicle as vehicle_model
from ..model.excitation import excitation
from ..params import Model, Track

BAYS_BEYOND = 50         # sleeper bays of track beyond the outer wheels (30 m: 30 bays give the same to 1e-12)
BAY_POSITIONS = 6        # wheel positions in a sleeper bay the receptance is averaged over (12: the same to 1e-5)
WAVENUMBER_LIMIT = 150.0   # rad/m, of the moving-load integral (the integrand falls as k^-4 beyond)
WAVENUMBER_POINTS = 100_001   # 3e-3 rad/m apart: the integral to 1e-10 (six times as many agree)


def support_stiffness(track: Track, omega: float | np.ndarray) -> complex | np.ndarray:
    """Dynamic stiffness (N/m) at a rail seat: pad, half sleeper, ballast spring and mass, subgrade
    to rigid ground, in series and with their masses (the track of Eqs. 15-16 at one sleeper)."""
    w = omega
    below_ballast = track.subgrade_stiffness + 1j * w * track.subgrade_damping - w * w * track.ballast_mass
    ballast = track.ballast_stiffness + 1j * w * track.ballast_damping
    below_sleeper = 1.0 / (1.0 / ballast + 1.0 / below_ballast) - w * w * track.sleeper_mass
    pad = track.pad_stiffness + 1j * w * track.pad_damping
    return 1.0 / (1.0 / pad + 1.0 / below_sleeper)


def beam_dynamic_stiffness(bending_stiffness: float, mass_per_length: float, length: float, omega: float):
    """Exact dynamic stiffness (4 x 4) of an Euler-Bernoulli beam segment, DOFs [w1, t1, w2, t2]
    (w upward, t = dw/dx), from the exact solution of EI w'''' = m w^2 w; it tends to the
    cubic element's stiffness (beam.stiffness) as w -> 0."""
    beta = (mass_per_length * omega**2 / bending_stiffness) ** 0.25
    x = np.array([0.0, length])

    def basis(s, derivative):
        b = beta
        c, sn, ch, sh = np.cos(b * s), np.sin(b * s), np.cosh(b * s), np.sinh(b * s)
        table = [np.array([c, sn, ch, sh]), b * np.array([-sn, c, sh, ch]),
                 b**2 * np.array([-c, -sn, ch, sh]), b**3 * np.array([sn, -c, sh, ch])]
        return table[derivative]

    dofs = np.array([basis(x[0], 0), basis(x[0], 1), basis(x[1], 0), basis(x[1], 1)])
    ei = bending_stiffness
    # nodal forces and moments applied to the segment's ends (the finite element's convention)
    forces = np.array([ei * basis(x[0], 3), -ei * basis(x[0], 2), -ei * basis(x[1], 3), ei * basis(x[1], 2)])
    return forces @ np.linalg.inv(dofs)


def track_receptance(track: Track, omega: float, positions) -> np.ndarray:
    """Receptance matrix A[i, j] (m/N): the rail's downward displacement at positions[i] under a
    unit downward load at positions[j] (m, sleepers at multiples of the sleeper spacing), on a
    track reaching BAYS_BEYOND bays beyond the outermost positions."""
    positions = np.asarray(positions, dtype=float)
    s = track.sleeper_spacing
    first = np.floor(positions.min() / s) - BAYS_BEYOND
    last = np.ceil(positions.max() / s) + BAYS_BEYOND
    sleepers = s * np.arange(first, last + 1)
    nodes = np.unique(np.concatenate([sleepers, positions]))
    n = 2 * nodes.size
    half = 3                                            # half bandwidth of a two-DOF-per-node chain
    band = np.zeros((2 * half + 1, n), dtype=complex)   # LAPACK general band storage

    def add(i, j, value):
        band[half + i - j, j] += value

    for e, length in enumerate(np.diff(nodes)):
        k = beam_dynamic_stiffness(track.rail_bending_stiffness, track.rail_mass_per_length, length, omega)
        for a in range(4):
            for b in range(4):
                add(2 * e + a, 2 * e + b, k[a, b])
    support = support_stiffness(track, omega)
    for i in np.searchsorted(nodes, sleepers):
        add(2 * i, 2 * i, support)
    at = 2 * np.searchsorted(nodes, positions)
    loads = np.zeros((n, positions.size), dtype=complex)
    loads[at, np.arange(positions.size)] = -1.0          # downward unit loads
    u = sla.solve_banded((half, half), band, loads)
    return -u[at, :]                                     # downward displacement per unit load


def averaged_track_receptance(track: Track, omega: float, offsets) -> np.ndarray:
    """``track_receptance`` at wheels ``offsets`` (m) averaged over their place in a sleeper bay."""
    s = track.sleeper_spacing
    shifts = s * (np.arange(BAY_POSITIONS) + 0.5) / BAY_POSITIONS
    return np.mean([track_receptance(track, omega, np.asarray(offsets) + d) for d in shifts], axis=0)


def smeared_receptance(track: Track, omega: float, speed: float, separations) -> np.ndarray:
    """Receptance (m/N) of the rail on smeared supports under a unit downward load moving at
    ``speed`` (m/s) and oscillating at ``omega`` (rad/s): the rail's downward displacement at
    ``separations`` (m) ahead of the load, in the load's frame (trapezoidal rule in k)."""
    k = np.linspace(-WAVENUMBER_LIMIT, WAVENUMBER_LIMIT, WAVENUMBER_POINTS)
    seen = omega - k * speed                                  # the frequency the track sees
    stiffness = support_stiffness(track, seen) / track.sleeper_spacing
    inverse = 1.0 / (track.rail_bending_stiffness * k**4 - track.rail_mass_per_length * seen**2 + stiffness)
    dk = k[1] - k[0]
    xi = np.asarray(separations, dtype=float)
    unique, where = np.unique(xi, return_inverse=True)
    values = np.array([np.sum(np.exp(1j * k * d) * inverse) * dk / (2.0 * np.pi) for d in unique])
    return values[where].reshape(xi.shape)


def moving_track_receptance(track: Track, omega: float, speed: float, offsets) -> np.ndarray:
    """The track's receptance at wheels ``offsets`` moving at ``speed``: the discrete track's,
    averaged over a bay, plus the smeared track's change from standing still to moving."""
    x = np.asarray(offsets, dtype=float)
    separations = x[:, None] - x[None, :]                    # response at i, load at j
    moving = smeared_receptance(track, omega, speed, separations) - smeared_receptance(track, omega, 0.0, separations)
    return averaged_track_receptance(track, omega, x) + moving


def vehicle_receptance(model: Model, omega: float) -> np.ndarray:
    """The vehicle's receptance at its four wheels (m/N): wheel displacement per upward wheel force."""
    vm = vehicle_model.vehicle_matrices(model.vehicle, model.sea.gravity)
    dynamic = vm.stiffness - omega**2 * vm.mass + 1j * omega * vm.damping
    return np.linalg.inv(dynamic)[np.ix_(vehicle_model.WHEEL_DOFS, vehicle_model.WHEEL_DOFS)]


def contact_stiffness(model: Model) -> float:
    """Hertz contact linearised at the static wheel load, k_H = dF/d(delta) = 3/2 P0^(1/3) / G (N/m)."""
    vm = vehicle_model.vehicle_matrices(model.vehicle, model.sea.gravity)
    return 1.5 * vm.static_wheel_load ** (1.0 / 3.0) / model.contact.hertz_constant


def wheel_offsets(model: Model) -> np.ndarray:
    """Wheel positions relative to the leading wheel (m), as the solvers place them."""
    offsets = vehicle_model.wheel_offsets(model.vehicle)
    return offsets - offsets[0]


def harmonic_forces(model: Model, wavelength: float, amplitude: float, speed: float, moving: bool = True):
    """Complex amplitudes (N) of the dynamic wheel-rail forces, p_i(t) = Re[p_i e^{i w t}], for the
    irregularity r(x) = amplitude cos(2 pi x / wavelength) met at ``speed`` (m/s) by wheels whose
    positions are x_i + speed t; ``moving=False``: the classical model of wheels standing still."""
    big_omega = 2.0 * np.pi / wavelength
    omega = big_omega * speed
    x = wheel_offsets(model)
    r = amplitude * np.exp(1j * big_omega * x)
    track = (moving_track_receptance(model.track, omega, speed, x) if moving
             else averaged_track_receptance(model.track, omega, x))
    total = vehicle_receptance(model, omega) + np.eye(4) / contact_stiffness(model) + track
    return np.linalg.solve(total, r)


def fit_harmonic(t, y, frequency: float, trend_order: int = 3) -> complex:
    """Complex amplitude c of y(t) ~ Re[c e^{i 2 pi f t}] by least squares, with a polynomial trend of
    ``trend_order`` taken out alongside (the slow transients of the vehicle)."""
    t = np.asarray(t, dtype=float)
    w = 2.0 * np.pi * frequency
    tau = (t - t.mean()) / max(np.ptp(t), 1e-300)
    columns = [np.cos(w * t), -np.sin(w * t)] + [tau**k for k in range(trend_order + 1)]
    coef = np.linalg.lstsq(np.stack(columns, axis=1), np.asarray(y, dtype=float), rcond=None)[0]
    return complex(coef[0], coef[1])


STEADY_FROM = 40.0   # m: the leading wheel past the fade-in and the entry transient


def harmonic_case(model: Model, wavelength: float, amplitude: float) -> Model:
    """The model with the harmonic irregularity of ``wavelength`` (m) and ``amplitude`` (m)."""
    return model.with_settings("irregularity.spectrum=harmonic", f"irregularity.harmonic.wavelength={float(wavelength)!r}",
                               f"irregularity.harmonic.amplitude={float(amplitude)!r}")


def time_domain_forces(model: Model, wavelength: float, amplitude: float) -> np.ndarray:
    """The same complex amplitudes from the model's time-domain solver (``numerics.solver``): the
    wheel forces of a passage over the harmonic minus those of the same passage on a smooth track
    (which leaves the sleepers' own excitation out), fitted at w = 2 pi v / wavelength over the
    steady part of the passage (the leading wheel from STEADY_FROM to the tunnel's end)."""
    forces = []
    for case in (harmonic_case(model, wavelength, amplitude), model.with_settings("irregularity.spectrum=none")):
        record = solvers.run(case, excitation(case)).record
        forces.append(record.wheel_rail_force[:, :vehicle_model.WHEELSETS].astype(float))   # the leading car
        time = record.time
    speed = model.run.speed
    keep = (time * speed >= STEADY_FROM) & (time * speed <= model.tunnel.length)
    dp = forces[0] - forces[1]
    return np.array([fit_harmonic(time[keep], dp[keep, i], speed / wavelength) for i in range(dp.shape[1])])


def random_forces(model: Model, points: int = 150):
    """Standard deviation (N) of the dynamic wheel-rail force of each wheel on the model's random
    irregularity (the spectrum over its band, one-sided in Omega: sigma^2 = int |H|^2 S dOmega),
    and the leading wheel's zero up-crossing rate (Hz); linear, so it holds while no wheel lifts off.
    ``points``: log-spaced spatial frequencies of the integral."""
    from ..model.irregularity import german_spectrum

    irr, v = model.irregularity, model.run.speed
    big_omega = np.geomspace(2.0 * np.pi / irr.wavelength_max, 2.0 * np.pi / irr.wavelength_min, points)
    spectrum = german_spectrum(big_omega, irr.roughness, irr.cutoff_high, irr.cutoff_low)
    gain = np.array([np.abs(harmonic_forces(model, 2.0 * np.pi / o, 1.0, v)) for o in big_omega])  # N per m
    variance = np.trapezoid(gain**2 * spectrum[:, None], big_omega, axis=0)
    second = np.trapezoid(gain[:, 0] ** 2 * spectrum * (big_omega * v) ** 2, big_omega)
    return np.sqrt(variance), float(np.sqrt(second / variance[0]) / (2.0 * np.pi))
