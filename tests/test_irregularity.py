"""German track irregularity: realisation variance against the closed-form band integral."""

import dataclasses

import numpy as np
import pytest

from sftrail.model import irregularity
from sftrail.config import load_config
from sftrail.model.randomness import streams

from conftest import model


def german_band_variance(a, wc, wr, lo, hi):
    """int_lo^hi A wc^2 / ((w^2 + wr^2)(w^2 + wc^2)) dw by partial fractions."""
    prim = lambda w: a * wc**2 / (wc**2 - wr**2) * (np.arctan(w / wr) / wr - np.arctan(w / wc) / wc)  # noqa: E731
    return prim(hi) - prim(lo)


@pytest.mark.parametrize("name", ["german-low", "german-high"])
@pytest.mark.parametrize("band_in, speed", [("space", 200), ("space", 320), ("time", 200), ("time", 320)])
def test_variance_equals_spectrum_integral_over_the_speeds_band(name, band_in, speed):
    irr = model(f"irregularity.spectrum={name}", f"irregularity.band_in={band_in}", f"run.speed={speed}").irregularity
    # the band met at this speed: fixed in space, or v / f_max .. v / f_min with the grid 1 / T in time
    cfg = load_config()["irregularity"]
    v = speed / 3.6
    if band_in == "space":
        band = (cfg["wavelength_min"], cfg["wavelength_max"], cfg["repeat_length"])
    else:
        band = (v / cfg["frequency_max"], v / cfg["frequency_min"], v * cfg["repeat_period"])
    assert (irr.wavelength_min, irr.wavelength_max, irr.repeat_length) == pytest.approx(band, rel=1e-14)
    lo, hi = 2 * np.pi / irr.wavelength_max, 2 * np.pi / irr.wavelength_min
    profile = irregularity.realise(irr, streams(11)["irregularity"])
    k, d_omega = irregularity.band(irr)
    variance = np.mean(profile.values**2)   # no mean component: the profile's variance
    # one grid bin per component (discrete orthogonality), and those bins cover the band
    bins = irregularity.german_spectrum(k * d_omega, irr.roughness, irr.cutoff_high, irr.cutoff_low) * d_omega
    assert variance == pytest.approx(bins.sum(), rel=1e-10)
    assert k[0] - 1 < lo / d_omega <= k[0] and k[-1] <= hi / d_omega < k[-1] + 1
    # the closed-form integral over the speed's band brackets a decreasing spectrum's bin sum ...
    integral = lambda a, b: german_band_variance(irr.roughness, irr.cutoff_high, irr.cutoff_low, a, b)  # noqa: E731
    assert integral(lo + d_omega, hi) <= variance <= integral(lo - d_omega, hi)
    # ... and the bins centred on the components integrate to it closely
    assert variance == pytest.approx(integral((k[0] - 0.5) * d_omega, (k[-1] + 0.5) * d_omega), rel=2e-3)
    # a few millimetres, as measured high-speed track is
    assert 1e-3 < np.sqrt(variance) < 6e-3


def test_a_band_fixed_in_time_meets_longer_wavelengths_at_speed():
    """At 320 km/h the band fixed in time reaches 192 m (and starts at 1.6 m): its closed-form
    variance is about 1.5 times that of the band fixed in space."""
    def variance(band_in):
        irr = model(f"irregularity.band_in={band_in}", "run.speed=320").irregularity
        lo, hi = 2 * np.pi / irr.wavelength_max, 2 * np.pi / irr.wavelength_min
        return german_band_variance(irr.roughness, irr.cutoff_high, irr.cutoff_low, lo, hi)

    space, time = variance("space"), variance("time")
    assert model("irregularity.band_in=time", "run.speed=320").irregularity.wavelength_max == pytest.approx(192.0)
    assert time / space > 1.4


def test_a_band_fixed_in_time_reproduces_todays_profile_at_200_kmh_bit_for_bit():
    space = model("run.speed=200").irregularity
    time = model("run.speed=200", "irregularity.band_in=time").irregularity
    assert dataclasses.replace(time, band_in="space") == space
    a = irregularity.realise(space, streams(5)["irregularity"])
    b = irregularity.realise(time, streams(5)["irregularity"])
    assert a.spacing == b.spacing and np.array_equal(a.values, b.values)
    # the default band, fixed in space, does not depend on the speed
    assert model("run.speed=320").irregularity == space


def test_a_band_fixed_in_time_is_the_time_spectrum_with_each_seeds_phases_at_fixed_frequencies():
    """The profile's Fourier components at 240 and 320 km/h: amplitudes sqrt(2 S_t(f_k) / T) of the
    spectrum converted to time, S_t(f) = S(2 pi f / v) 2 pi / v, at the same time frequencies
    f_k = k / T with the same phases, so one seed is one time history's phases at every speed."""
    cfg = load_config()["irregularity"]
    period = cfg["repeat_period"]
    phases = {}
    for speed in (240, 320):
        irr = model("irregularity.band_in=time", f"run.speed={speed}").irregularity
        profile = irregularity.realise(irr, streams(7)["irregularity"])
        n = profile.values.size
        coefficients = 2.0 * np.fft.rfft(profile.values) / n         # a_k e^{i phi_k}
        k = np.arange(coefficients.size)
        inside = (k / period >= cfg["frequency_min"]) & (k / period <= cfg["frequency_max"])
        s_t = irregularity.time_spectrum(k[inside] / period, speed / 3.6, irr.roughness, irr.cutoff_high,
                                          irr.cutoff_low)
        assert np.abs(coefficients[inside]) == pytest.approx(np.sqrt(2.0 * s_t / period), rel=1e-9)
        assert np.abs(coefficients[~inside]).max() < 1e-12 * np.abs(coefficients[inside]).max()
        phases[speed] = np.angle(coefficients[inside])
    assert np.allclose(np.exp(1j * phases[240]), np.exp(1j * phases[320]), atol=1e-9)


def test_fade_in_and_interpolation():
    irr = model().irregularity
    profile = irregularity.realise(irr, streams(2)["irregularity"])
    assert profile(np.array([-5.0, 0.0]))[0] == 0.0
    # past the fade-in: linear interpolation of the samples (numpy's, independently)
    grid = np.arange(profile.values.size) * profile.spacing
    x = irr.fade_in_length + 3.21
    assert profile(np.array([x]))[0] == pytest.approx(np.interp(x, grid, profile.values), rel=1e-12)
    # inside it: the raised cosine 0.5 (1 - cos(pi x / L)) times the interpolated samples, written out
    for share in (0.25, 0.5, 0.75):
        x = share * irr.fade_in_length
        weight = 0.5 * (1.0 - np.cos(np.pi * share))          # 0.146, 0.5, 0.854
        assert profile(np.array([x]))[0] == pytest.approx(weight * np.interp(x, grid, profile.values), rel=1e-12)
    i = profile.values.size // 2                   # grid points are reproduced exactly
    assert profile(np.array([i * profile.spacing]))[0] == pytest.approx(profile.values[i], rel=1e-12)


def test_none_spectrum_is_flat():
    irr = model("irregularity.spectrum=none").irregularity
    profile = irregularity.realise(irr, streams(0)["irregularity"])
    assert np.all(profile.values == 0)
