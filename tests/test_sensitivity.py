"""Global sensitivity analysis (sensitivity.py) through its sampling -> values -> analysis path,
on test functions whose indices are known in closed form."""

import math

import numpy as np
import pytest
from scipy.stats import norm

from sftrail import sensitivity as sa
from sftrail.config import ConfigError

A, B = 7.0, 0.1   # the Ishigami function's usual constants


def ishigami(x):
    return np.sin(x[:, 0]) + A * np.sin(x[:, 1]) ** 2 + B * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices():
    """First-order and total indices of the Ishigami function, written out (Ishigami & Homma 1990)."""
    pi = math.pi
    v1 = 0.5 * (1 + B * pi**4 / 5) ** 2
    v2 = A**2 / 8
    v13 = B**2 * pi**8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return np.array([v1, v2, 0.0]) / v, np.array([v1 + v13, v2, v13]) / v


def uniform_inputs(n, low=-math.pi, high=math.pi):
    return [sa.Input(f"x{k}", "uniform", low, high) for k in range(n)]


def test_sobol_indices_of_the_ishigami_function():
    inputs = uniform_inputs(3)
    unit = sa.unit_sample(inputs, "sobol", 2048, seed=3)
    assert unit.shape == (2048 * 5, 3)
    r = sa.analyse(inputs, "sobol", unit, ishigami(sa.values(inputs, unit)), seed=3)
    s1, st = ishigami_indices()          # S1 = 0.314, 0.442, 0; ST = 0.558, 0.442, 0.244
    # the estimators' standard error at 2048 base points is ~0.02: 0.05 is 2.5 of them
    np.testing.assert_allclose(r["S1"], s1, atol=0.05)
    np.testing.assert_allclose(r["ST"], st, atol=0.05)
    assert np.all(r["S1_conf"] < 0.1) and np.all(r["ST_conf"] < 0.1)


def test_morris_effects_of_a_linear_function_are_its_slopes():
    """Y = sum c_k x_k: every elementary effect of x_k is c_k (h_k - l_k) per unit of probability,
    so mu* = |c_k| (h_k - l_k), mu = c_k (h_k - l_k) and sigma = 0."""
    c = np.array([3.0, -0.5, 0.0, 12.0])
    inputs = [sa.Input("a", "uniform", 0.0, 2.0), sa.Input("b", "uniform", -1.0, 5.0),
              sa.Input("c", "uniform", 10.0, 11.0), sa.Input("d", "uniform", 0.1, 0.2)]
    unit = sa.unit_sample(inputs, "morris", 10, seed=1)
    assert unit.shape == (10 * 5, 4)
    r = sa.analyse(inputs, "morris", unit, sa.values(inputs, unit) @ c, seed=1)
    width = np.array([i.high - i.low for i in inputs])
    np.testing.assert_allclose(r["mu"], c * width, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(r["mu_star"], np.abs(c) * width, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(r["sigma"], 0.0, atol=1e-9)


def test_morris_ranks_the_g_function_inputs_by_their_known_importance():
    """Sobol's g-function: input k matters less the larger a_k (a_k = 0 most, 99 hardly)."""
    a = np.array([0.0, 1.0, 4.5, 9.0, 99.0])
    inputs = uniform_inputs(5, 0.0, 1.0)
    unit = sa.unit_sample(inputs, "morris", 20, seed=2)
    x = sa.values(inputs, unit)
    y = np.prod((np.abs(4 * x - 2) + a) / (1 + a), axis=1)
    mu_star = sa.analyse(inputs, "morris", unit, y, seed=2)["mu_star"]
    assert list(np.argsort(-mu_star)) == [0, 1, 2, 3, 4]


def test_marginals_are_the_distributions_within_their_bounds():
    u = np.linspace(0.0, 1.0, 1001)
    normal = sa.Input("tunnel.damping_ratio", "normal", 0.01, 0.05, mean=0.02, std=0.01)
    v = normal.values(u)
    assert v.min() == pytest.approx(0.01) and v.max() == pytest.approx(0.05)
    lo, hi = norm.cdf(-1.0), norm.cdf(3.0)   # the truncation in standard units
    np.testing.assert_allclose((norm.cdf((v - 0.02) / 0.01) - lo) / (hi - lo), u, atol=1e-12)
    lognormal = sa.Input("hydrodynamics.drag_coefficient", "lognormal", 0.3, 2.0, mean=math.log(0.7), std=0.4)
    w = lognormal.values(u)
    a, b = (math.log(0.3) - math.log(0.7)) / 0.4, (math.log(2.0) - math.log(0.7)) / 0.4
    np.testing.assert_allclose((norm.cdf((np.log(w) - math.log(0.7)) / 0.4) - norm.cdf(a)) / (norm.cdf(b) - norm.cdf(a)),
                               u, atol=1e-12)
    seeds = sa.Input("run.seed", "integer", 0, 9).values((np.arange(1000) + 0.5) / 1000)
    assert set(seeds) == set(range(10)) and np.all(np.bincount(seeds.astype(int)) == 100)


@pytest.mark.parametrize("method, small, large", [("sobol", 16, 64), ("morris", 10, 20)])
def test_a_larger_sample_keeps_the_points_of_a_smaller_one(method, small, large):
    """Enlarging a study (same seed) adds points after those already run: none is redrawn."""
    inputs = uniform_inputs(4)
    first, more = sa.unit_sample(inputs, method, small, 5), sa.unit_sample(inputs, method, large, 5)
    np.testing.assert_array_equal(more[: first.shape[0]], first)


@pytest.mark.parametrize("make, named", [
    (lambda: sa.Input("tunnel.damping_ratio", "beta", 0.0, 1.0), "distribution"),
    (lambda: sa.Input("tunnel.damping_ratio", "uniform", 0.05, 0.01), "low < high"),
    (lambda: sa.Input("tunnel.damping_ratio", "uniform", 0.0, math.inf), "finite"),
    (lambda: sa.Input("hydrodynamics.drag_coefficient", "lognormal", 0.0, 2.0, mean=0.0, std=0.4), "low > 0"),
    (lambda: sa.Input("hydrodynamics.drag_coefficient", "normal", 0.1, 2.0), "std > 0"),
    (lambda: sa.unit_sample(uniform_inputs(3), "sobol", 100, 0), "power of 2"),
    (lambda: sa.unit_sample(uniform_inputs(3), "fast99", 64, 0), "must be one of"),
    (lambda: sa.unit_sample([sa.Input("x", "uniform", 0, 1)] * 2, "morris", 10, 0), "once"),
])
def test_bad_inputs_are_refused_by_name(make, named):
    with pytest.raises(ConfigError, match=named):
        make()
