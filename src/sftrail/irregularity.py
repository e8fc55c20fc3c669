"""Vertical track irregularity from the German high-speed spectrum (paper Eq. 18).

S(Omega) = A_v Omega_c^2 / ((Omega^2 + Omega_r^2)(Omega^2 + Omega_c^2)), m^2/(rad/m), read as
one-sided in the spatial angular frequency Omega (rad/m): the variance of the profile is the
integral of S over the sampled band 2 pi / wavelength_max <= Omega <= 2 pi / wavelength_min.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .params import Irregularity

POINTS_PER_SHORTEST_WAVELENGTH = 128  # sampling of the profile before linear interpolation


def german_spectrum(omega, roughness: float, cutoff_high: float, cutoff_low: float):
    """German spectrum S(Omega), m^2/(rad/m), Omega in rad/m (Eq. 18)."""
    w2 = np.asarray(omega, dtype=float) ** 2
    return roughness * cutoff_high**2 / ((w2 + cutoff_low**2) * (w2 + cutoff_high**2))


@dataclass(frozen=True)
class Profile:
    """A periodic profile r(x) sampled on a uniform grid from x = 0, with a fade-in at x = 0."""

    spacing: float          # m
    values: np.ndarray      # m, one period
    fade_in_length: float   # m

    @property
    def period(self) -> float:
        return self.spacing * self.values.size

    def raw(self, x):
        """The stationary profile at x (m), linear interpolation, periodic."""
        s = np.mod(np.asarray(x, dtype=float), self.period) / self.spacing
        i = np.floor(s).astype(int)
        f = s - i
        v = self.values
        return (1.0 - f) * v[i % v.size] + f * v[(i + 1) % v.size]

    def fade(self, x):
        """Raised-cosine weight: 0 before the tunnel entrance, 1 after ``fade_in_length``."""
        x = np.asarray(x, dtype=float)
        if self.fade_in_length <= 0:
            return (x >= 0).astype(float)
        s = np.clip(x / self.fade_in_length, 0.0, 1.0)
        return 0.5 * (1.0 - np.cos(np.pi * s))

    def __call__(self, x):
        """Irregularity (m, rail top raised positive) seen by a wheel at x (m)."""
        return self.fade(x) * self.raw(x)


def band(irr: Irregularity):
    """Spatial angular frequencies (rad/m) of the components and their spacing."""
    d_omega = 2.0 * np.pi / irr.repeat_length
    lo = 2.0 * np.pi / irr.wavelength_max
    hi = 2.0 * np.pi / irr.wavelength_min
    k = np.arange(int(np.ceil(lo / d_omega - 1e-9)), int(np.floor(hi / d_omega + 1e-9)) + 1)
    return k, d_omega


def realise(irr: Irregularity, rng: np.random.Generator) -> Profile:
    """One random-phase sample of the spectrum over one repeat length (inverse FFT)."""
    k, d_omega = band(irr)
    phase = rng.uniform(0.0, 2.0 * np.pi, size=k.size)  # drawn even when the spectrum is off
    n = int(2 ** np.ceil(np.log2(irr.repeat_length / irr.wavelength_min * POINTS_PER_SHORTEST_WAVELENGTH)))
    if not irr.present:
        return Profile(irr.repeat_length / n, np.zeros(n), irr.fade_in_length)
    amplitude = np.sqrt(2.0 * german_spectrum(k * d_omega, irr.roughness, irr.cutoff_high, irr.cutoff_low) * d_omega)
    coefficients = np.zeros(n, dtype=complex)
    coefficients[k] = amplitude * np.exp(1j * phase)
    values = n * np.fft.ifft(coefficients).real  # sum_k a_k cos(Omega_k x_n + phi_k)
    return Profile(irr.repeat_length / n, values, irr.fade_in_length)
