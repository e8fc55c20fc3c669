"""Global sensitivity analysis (sensitivity.py) through its sampling -> values -> analysis path,
on test functions whose indices are known in closed form."""

import math

import numpy as np
import pytest
from scipy.stats import norm

from sftrail.analysis import sensitivity as sa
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


# ---- the workflow's path: a study from its config, points as runs, run files, the analysis ------

def study_spec(inputs, method="sobol", size=1024, outputs=("max_carbody_displacement",), **extra):
    return {"method": method, "size": size, "seed": 3, "sea": ["operational"],
            "case": {"heading": 90, "speed": 200, "mooring_spacing": 100, "depth": 60},
            "outputs": list(outputs), "inputs": inputs, **extra}


def write_stand_in_run(path, point, seed, output):
    """What the analysis reads of a run file (its configuration, its seed, the output), written for
    a stand-in model: the test is about the statistics, not the solver."""
    import json

    import xarray as xr

    from sftrail import io

    cfg = {}
    for key, value in point.items():
        node = cfg
        *parents, last = key.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[last] = value
    ds = xr.Dataset({"max_carbody_displacement": ((), output, {"units": "m"})},
                    attrs={"config_json": json.dumps(cfg), "seed": seed, "sftrail_version": "test",
                           "config_sha256": str(hash(json.dumps(cfg)))})
    io.write(ds, path)


def test_the_study_path_recovers_the_ishigami_indices():
    """Config -> Study -> points as the runs read them (path labels of 12 digits) -> the stand-in
    model -> sensitivity.dataset, the function the workflow's analysis calls."""
    spec = study_spec({f"x.x{k}": {"low": -math.pi, "high": math.pi} for k in range(3)})
    study = sa.Study.from_spec("ishigami", spec)
    from sftrail import factors

    runs = study.runs(0, factors.path_label)
    x = np.array([[overrides[f"x.x{k}"] for k in range(3)] for overrides, _ in runs])
    ds = sa.dataset(study, ishigami(x)[None, :, None], {"max_carbody_displacement": "m"})
    s1, st = ishigami_indices()
    cell = ds.sel(sea="operational", output="max_carbody_displacement")
    # the exact indices within three standard errors (SALib's 95 % half-widths are 1.96 of them)
    for got, conf, exact in ((cell.S1, cell.S1_conf, s1), (cell.ST, cell.ST_conf, st)):
        assert np.all(np.abs(got.values - exact) < 3 * conf.values / 1.96), (got.values, exact, conf.values)
    assert ds.sizes["point"] == 1024 * 5 and int(ds.joint_draw.sum()) == 2048
    # the A and B rows are draws of the inputs: uniform on [-pi, pi], so their median is near 0 of x
    assert np.allclose(np.median(ds.value.values[ds.joint_draw.values == 1], axis=0), 0.0, atol=0.2)


def test_the_study_path_screens_the_g_function_from_run_files(tmp_path):
    """Morris through run files: each point's file written where the workflow puts its run (the
    variant path of its inputs, the point's own seed), read back by sensitivity.read_runs, which
    checks that the file holds its point, and analysed by sensitivity.dataset."""
    from sftrail import factors

    a = np.array([0.0, 1.0, 4.5, 99.0])
    inputs = {f"g.x{k}": {"low": 0.0, "high": 1.0} for k in range(4)}
    inputs["run.seed"] = {"distribution": "integer", "low": 0, "high": 3}
    study = sa.Study.from_spec("g", study_spec(inputs, method="morris", size=20))
    paths = []
    for overrides, seed in study.runs(0, factors.path_label):
        x = np.array([overrides[f"g.x{k}"] for k in range(4)])
        g = float(np.prod((np.abs(4 * x - 2) + a) / (1 + a)))
        path = tmp_path / ("case" + factors.variant(overrides)) / f"seed{seed}.nc"
        paths.append(path)
        if not path.exists():  # a point the sample visits twice is one run
            write_stand_in_run(path, overrides, seed, g)
    seen = {}
    out = sa.read_runs(study, paths, study.points(factors.path_label), seen)
    assert seen["versions"] == {"test"} and seen["units"] == {"max_carbody_displacement": "m"}
    ds = sa.dataset(study, out[None], {"max_carbody_displacement": "m"})
    mu_star = ds.mu_star.sel(sea="operational", output="max_carbody_displacement").values
    assert list(np.argsort(-mu_star[:4])) == [0, 1, 2, 3]
    assert mu_star[4] == 0.0  # the stand-in has no realisation: the seed moves nothing
    assert ds.value.attrs["long_name"].startswith("input value")

    # a run file that is not its point's is an error naming it, not a silent wrong index
    write_stand_in_run(paths[0], {**study.runs(0, factors.path_label)[0][0], "g.x0": 0.123}, 0, 1.0)
    with pytest.raises(ValueError, match="g.x0 = 0.123, but sample point 0"):
        sa.read_runs(study, paths, study.points(factors.path_label))


@pytest.mark.parametrize("change, named", [
    (lambda s: s.update(domain="space"), "domain"),
    (lambda s: s.update(outputs=["tube_displacement_std"]), "outputs"),
    (lambda s: s["inputs"]["x.a"].update(low="many"), "x.a.low"),
    (lambda s: s["inputs"]["x.a"].update(spread=1), "x.a"),
    (lambda s: s.update(domain="frequency", outputs=["tube_displacement_std"],
                        inputs={**s["inputs"], "run.seed": {"distribution": "integer", "low": 0, "high": 9}}), "run.seed"),
    (lambda s: s.update(case={"heading": 90}), "case"),
    (lambda s: s.update(size=6), "size"),
])
def test_a_bad_study_is_refused_by_name(change, named):
    spec = study_spec({"x.a": {"low": 0, "high": 1}, "x.b": {"low": 0, "high": 1}}, size=8)
    change(spec)
    with pytest.raises(ConfigError, match=named.replace(".", r"\.")):
        sa.Study.from_spec("bad", spec)


def test_the_1_in_1000_value_is_the_gumbel_quantile_and_only_where_a_gumbel_tail_fits():
    """A stand-in output that is Gumbel in its inputs' draws gives the exact 1-in-1000 value within
    its interval; a mixture (a resonant and a detuned tunnel) is rejected and gets none."""
    from scipy.stats import gumbel_r

    spec = study_spec({"x.u": {"low": 0.0, "high": 1.0}, "x.v": {"low": 0.0, "high": 1.0}}, size=512,
                      outputs=("max_carbody_acceleration", "max_sft_displacement"))
    study = sa.Study.from_spec("tail", spec)
    x = sa.values(study.inputs, study.unit)
    gumbel = gumbel_r.ppf(np.clip(x[:, 0], 1e-12, 1 - 1e-12), loc=0.2, scale=0.03)   # Gumbel in u
    mixture = np.where(x[:, 1] < 0.8, 0.02, 0.4) + 0.01 * x[:, 0]                    # two tunnels
    ds = sa.dataset(study, np.column_stack([gumbel, mixture])[None], {})
    exact = gumbel_r.ppf(1 - 1 / sa.RETURN_PASSAGES, loc=0.2, scale=0.03)
    cell = ds.sel(sea="operational", output="max_carbody_acceleration")
    assert float(cell.gumbel_pvalue) > sa.GUMBEL_SIGNIFICANCE
    assert float(cell.return_level_lower) < exact < float(cell.return_level_upper)
    other = ds.sel(sea="operational", output="max_sft_displacement")
    assert float(other.gumbel_pvalue) < sa.GUMBEL_SIGNIFICANCE and np.isnan(float(other.return_level))
