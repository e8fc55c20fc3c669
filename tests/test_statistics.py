"""Bootstrap intervals and Gumbel return levels against scipy and against known distributions."""

import numpy as np
import pytest
from scipy import stats as sps

from sftrail.analysis import statistics


def test_gumbel_fit_is_scipys_maximum_likelihood():
    rng = np.random.default_rng(11)
    for n in (5, 12, 200):
        x = sps.gumbel_r.rvs(loc=0.02, scale=0.004, size=n, random_state=rng)
        loc, scale = sps.gumbel_r.fit(x)
        fit = statistics.gumbel_fit(x)
        assert float(fit.location) == pytest.approx(loc, rel=1e-6)
        assert float(fit.scale) == pytest.approx(scale, rel=1e-5)


def test_gumbel_fit_is_vectorised_over_cases():
    rng = np.random.default_rng(2)
    x = rng.gumbel(3.0, 0.5, size=(4, 3, 12))
    fit = statistics.gumbel_fit(x)
    one = statistics.gumbel_fit(x[2, 1])
    assert fit.location[2, 1] == pytest.approx(float(one.location), rel=1e-12)
    assert fit.scale[2, 1] == pytest.approx(float(one.scale), rel=1e-12)


def test_return_level_is_exceeded_once_in_n():
    g = statistics.Gumbel(np.array(3.0), np.array(0.5))
    for n in (10, 1000):
        assert sps.gumbel_r.sf(g.return_level(n), loc=3.0, scale=0.5) == pytest.approx(1.0 / n, rel=1e-10)


def test_return_level_interval_covers_the_truth():
    # 1000 studies of 12 seeds from a known Gumbel: the 95 % interval of the 1-in-1000 level
    # must cover the true level in about 95 % of them (binomial sd 0.7 %).
    rng = np.random.default_rng(5)
    truth = statistics.Gumbel(np.array(10.0), np.array(2.0)).return_level(1000)
    x = rng.gumbel(10.0, 2.0, size=(1000, 12))
    level, lower, upper = statistics.return_level_interval(x, 1000, 1000, 0.95, rng)
    coverage = np.mean((lower <= truth) & (truth <= upper))
    assert 0.93 <= coverage <= 0.97
    assert np.median(level) == pytest.approx(truth, rel=0.05)


def test_return_level_needs_three_samples():
    level, lower, upper = statistics.return_level_interval(np.ones((3, 2)), 1000, 10, 0.95,
                                                           np.random.default_rng(0))
    assert np.all(np.isnan(level)) and np.all(np.isnan(lower)) and np.all(np.isnan(upper))


def test_bootstrap_interval_of_the_median_covers_the_truth():
    # 400 samples of 30 from N(0, 1): the percentile bootstrap of the median covers 0 in ~95 %
    rng = np.random.default_rng(8)
    x = rng.normal(size=(400, 30))
    est, lower, upper = statistics.bootstrap_quantiles(x, [0.25, 0.5, 0.75], 2000, 0.95, rng)
    assert est.shape == lower.shape == upper.shape == (400, 3)
    np.testing.assert_allclose(est, np.quantile(x, [0.25, 0.5, 0.75], axis=-1).T)
    coverage = np.mean((lower[:, 1] <= 0.0) & (upper[:, 1] >= 0.0))
    assert 0.90 <= coverage <= 0.99
    assert np.all(lower <= est) and np.all(est <= upper)


def test_bootstrap_is_reproducible_from_the_seed():
    x = np.random.default_rng(1).normal(size=(5, 12))
    a = statistics.bootstrap_quantiles(x, [0.5], 500, 0.95, np.random.default_rng(42))
    b = statistics.bootstrap_quantiles(x, [0.5], 500, 0.95, np.random.default_rng(42))
    for u, v in zip(a, b):
        np.testing.assert_array_equal(u, v)


def test_bootstrap_chunks_do_not_change_the_result():
    x = np.random.default_rng(4).normal(size=(7, 3, 12))
    whole = statistics.bootstrap_quantiles(x, [0.25, 0.5], 300, 0.9, np.random.default_rng(1))
    chunked = statistics.bootstrap_quantiles(x, [0.25, 0.5], 300, 0.9, np.random.default_rng(1), chunk_values=3600)
    for u, v in zip(whole, chunked):
        np.testing.assert_array_equal(u, v)
