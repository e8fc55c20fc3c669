"""Largest value of a Gaussian process over a duration: Vanmarcke's law against simulation."""

import numpy as np
import pytest

from sftrail.analysis import peaks
from sftrail.model import waves


def spectrum_components(hs=3.0, tp=5.0, gamma=3.3, df=1 / 4096):
    f = np.arange(1, int(1 / df)) * df
    f = f[(f > 0.05) & (f < 1.0)]
    amplitude = np.sqrt(2 * waves.jonswap(f, hs, tp, gamma) * df)
    return 2 * np.pi * f, amplitude


@pytest.mark.parametrize("gamma", [1.0, 3.3])
@pytest.mark.parametrize("duration", [27.0, 200.0])
def test_quantiles_of_the_maximum_match_simulated_records(gamma, duration):
    # 1000 random-phase records of a JONSWAP (gamma 3.3) or Pierson-Moskowitz (gamma 1) process.
    # Vanmarcke's law is an approximation, a few per cent low at few crossings: against 2000
    # records it is 1-3 % low at the median and 4.5 % at the lower quartile of the broader PM
    # spectrum over 27 s (7 crossings); a quartile of 1000 records has ~0.8 % sampling error.
    w, a = spectrum_components(gamma=gamma)
    m0, m1, m2 = (np.sum(a**2 * w**j) / 2 for j in (0, 1, 2))
    nu0, delta = peaks.crossings_and_bandwidth(m0, m1, m2)
    rng = np.random.default_rng(7)
    t = np.arange(0.0, duration, 0.05)
    cos_wt, sin_wt = np.cos(np.outer(t, w)), np.sin(np.outer(t, w))
    phase = rng.uniform(0, 2 * np.pi, (w.size, 1000))
    u = cos_wt @ (a[:, None] * np.cos(phase)) - sin_wt @ (a[:, None] * np.sin(phase))
    largest = np.abs(u).max(axis=0)
    for p in (0.25, 0.5, 0.75):
        predicted = peaks.maximum_quantile(np.sqrt(m0), nu0 * duration, delta, p)
        assert np.quantile(largest, p) == pytest.approx(float(predicted), rel=0.05)


def test_moments_of_a_single_harmonic():
    # one sinusoid: nu0 = its frequency, no bandwidth
    nu0, delta = peaks.crossings_and_bandwidth(0.5, 0.5 * 2.0, 0.5 * 4.0)
    assert float(nu0) == pytest.approx(2.0 / (2 * np.pi))
    assert float(delta) == pytest.approx(0.0, abs=1e-7)


def test_quantile_inverts_the_distribution():
    r = peaks.maximum_quantile(1.0, [5.0, 50.0], [0.3, 0.6], 0.5)
    np.testing.assert_allclose(peaks.maximum_cdf(r, [5.0, 50.0], [0.3, 0.6]), 0.5, atol=1e-12)
