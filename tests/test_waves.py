"""Sea states against closed forms: spectral moments, Pierson-Moskowitz, dispersion, Airy decay."""

import numpy as np
import pytest
from scipy import integrate

from sftrail.model import waves
from sftrail.model.randomness import streams

from conftest import model


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0])
@pytest.mark.parametrize("hs,tp", [(3.0, 5.0), (9.0, 7.0)])
def test_jonswap_significant_height(hs, tp, gamma):
    m0 = integrate.quad(lambda f: waves.jonswap(f, hs, tp, gamma), 0, np.inf, limit=400, epsrel=1e-10)[0]
    assert 4 * np.sqrt(m0) == pytest.approx(hs, rel=1e-6)


def test_jonswap_with_gamma_one_is_pierson_moskowitz():
    f = np.linspace(0.05, 1.0, 200)
    # PM closed form (5/16) Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4), which integrates to Hs^2/16 exactly
    fp, hs = 1 / 5.0, 3.0
    pm = 5 / 16 * hs**2 * fp**4 * f**-5 * np.exp(-1.25 * (fp / f) ** 4)
    np.testing.assert_allclose(waves.jonswap(f, hs, 5.0, gamma=1.0), pm, rtol=1e-6)


def test_jonswap_peaks_at_peak_frequency():
    f = np.linspace(0.1, 0.4, 30001)
    s = waves.jonswap(f, 3.0, 5.0, 3.3)
    assert f[np.argmax(s)] == pytest.approx(0.2, abs=1e-4)


def test_dispersion_relation_finite_and_deep_water():
    omega = np.array([0.3, 0.9, 1.3, 3.0])
    h = 100.0
    k = waves.wavenumber(omega, h)
    np.testing.assert_allclose(omega**2, 9.81 * k * np.tanh(k * h), rtol=1e-12)
    deep = waves.wavenumber(np.array([3.0]), 5000.0)
    assert deep[0] == pytest.approx(9.0 / 9.81, rel=1e-12)


def test_vertical_transfer_is_airy_ratio():
    k = np.array([0.01, 0.05, 0.2])
    d, h = 60.0, 100.0
    expected = np.sinh(k * (h - d)) / np.sinh(k * h)
    np.testing.assert_allclose(waves.vertical_transfer(k, d, h), expected, rtol=1e-12)
    # deep-water limit, paper Eq. 13
    assert waves.vertical_transfer(np.array([1.0]), 60.0, 1e4)[0] == pytest.approx(np.exp(-60.0), rel=1e-9)


def test_realisation_recovers_the_target_spectrum():
    m = model("sea.state=operational")
    field = waves.realise(m.sea, streams(7)["waves"], m.tunnel.water_depth)
    rate = 8.0
    t = np.arange(int(m.sea.repeat_period * rate)) / rate      # exactly one repeat period
    eta = field.elevation(t)
    band = integrate.quad(lambda f: waves.jonswap(f, 3.0, 5.0), m.sea.frequency_min, m.sea.frequency_max,
                          limit=400)[0]
    # over one period the sample variance is sum a^2/2 = sum S df, the Riemann sum of the band integral
    assert np.var(eta) == pytest.approx(band, rel=1e-3)
    f, psd = waves.welch_psd(eta, rate, 64.0)
    for lo, hi in [(0.15, 0.25), (0.25, 0.4)]:
        sel = (f >= lo) & (f < hi)
        target = integrate.quad(lambda x: waves.jonswap(x, 3.0, 5.0), lo, hi)[0] / (hi - lo)
        assert psd[sel].mean() == pytest.approx(target, rel=0.15)


