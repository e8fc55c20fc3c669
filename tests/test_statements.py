"""The statements engine (sftrail.analysis.statements) against cases whose answer is known: exact
quantities, paired resampling, interval coverage on a known distribution, the verdict rules,
and the paper's own statements file."""

import numpy as np
import pytest
import xarray as xr
import yaml

from conftest import ROOT, model
from sftrail.analysis import statements as S
from sftrail.config import ConfigError

WORDS = {"minimal": [0.8, 1.25], "significant": 1.5}


def aggregate(values, spacings=(25.0, 100.0), speeds=(200.0, 320.0)):
    """An aggregate whose variable ``v`` is values[spacing, speed, seed]."""
    values = np.asarray(values, dtype=float)
    return xr.Dataset({"v": (("mooring_spacing", "speed", "seed"), values)},
                      coords={"mooring_spacing": list(spacings), "speed": list(speeds),
                              "seed": np.arange(values.shape[-1])})


def statement(quantity, claim, **kw):
    return S.Statement(kw.get("id", "s"), "1", "fig00", "words", "paper", "what", quantity, claim)


def evaluate(datasets, quantity, claim, resamples=500):
    ev = S.Evaluator(datasets, lambda: None, WORDS, 0, resamples, 0.95)
    return ev.evaluate(statement(quantity, claim))


def sel(**select):
    return {"set": "a", "variable": "v", "select": select}


def test_a_constant_quantity_is_exact_and_its_interval_a_point():
    data = np.ones((2, 2, 12))
    data[1] *= 3.0                                   # spacing 100 m: three times spacing 25 m
    r = evaluate({"a": aggregate(data)}, {"ratio": [{"median": sel(mooring_spacing=[100])},
                                                    {"median": sel(mooring_spacing=[25])}]}, {"above": 2.0})
    assert (r.value, r.lower, r.upper) == (3.0, 3.0, 3.0)
    assert r.verdict == S.REPRODUCED and r.claim == "above 2"


@pytest.mark.parametrize("claim,verdict", [
    ({"above": 2.0}, S.REPRODUCED), ({"above": 4.0}, S.NOT_REPRODUCED), ({"below": 4.0}, S.REPRODUCED),
    ({"within": [2.5, 3.5]}, S.REPRODUCED), ({"within": [3.5, 5.0]}, S.NOT_REPRODUCED),
    ({"outside": [3.5, 5.0]}, S.REPRODUCED), ({"outside": [2.0, 4.0]}, S.NOT_REPRODUCED),
    ({"contains": 3.0}, S.REPRODUCED), ({"contains": 3.1}, S.NOT_REPRODUCED),
    ({"around": 3.3}, S.REPRODUCED), ({"around": 5.0}, S.NOT_REPRODUCED),
])
def test_claims_of_every_kind_on_an_exact_value(claim, verdict):
    data = np.ones((2, 2, 12))
    data[1] *= 3.0
    q = {"ratio": [{"median": sel(mooring_spacing=[100])}, {"median": sel(mooring_spacing=[25])}]}
    assert evaluate({"a": aggregate(data)}, q, claim).verdict == verdict


def test_an_interval_that_straddles_the_threshold_is_inconclusive():
    rng = np.random.default_rng(3)
    data = rng.normal(1.0, 0.3, size=(2, 2, 12))
    r = evaluate({"a": aggregate(data)}, {"median": sel(mooring_spacing=[25], speed=[200])}, {"above": 1.0})
    assert r.lower < 1.0 < r.upper and r.verdict == S.INCONCLUSIVE


def test_seeds_are_resampled_paired_across_sets():
    """The same runs in two sets: the ratio of their medians is 1 in every resample, because
    every selection draws the same seed indices (common random numbers)."""
    rng = np.random.default_rng(4)
    data = rng.lognormal(size=(2, 2, 12))
    q = {"ratio": [{"median": {"set": "a", "variable": "v", "select": {"speed": [320]}}},
                   {"median": {"set": "b", "variable": "v", "select": {"speed": [320]}}}]}
    r = evaluate({"a": aggregate(data), "b": aggregate(data.copy())}, q, {"within": [0.99, 1.01]})
    assert r.lower == r.upper == r.value == 1.0


def test_the_interval_covers_a_known_ratio_about_as_often_as_it_says():
    """Ratio of medians of two lognormal populations (true ratio e^0.5), 12 seeds, 300 studies:
    the percentile bootstrap's 95 % interval covers it in 85-99 % of them (it is known to be
    somewhat narrow at n = 12)."""
    rng = np.random.default_rng(5)
    true = np.exp(0.5)
    hits = 0
    studies = 300
    for i in range(studies):
        data = np.empty((2, 1, 12))
        data[0] = rng.lognormal(0.0, 0.4, size=12)
        data[1] = rng.lognormal(0.5, 0.4, size=12)
        ds = aggregate(data, speeds=(200.0,))
        ev = S.Evaluator({"a": ds}, lambda: None, WORDS, i, 400, 0.95)
        r = ev.evaluate(statement({"ratio": [{"median": sel(mooring_spacing=[100])},
                                             {"median": sel(mooring_spacing=[25])}]}, {"above": 0.0}))
        hits += r.lower <= true <= r.upper
    assert 0.85 <= hits / studies <= 0.99


def test_the_interval_narrows_with_the_seeds_as_the_mean_s_standard_error():
    """The mean of 48 normal seeds evaluated on its first n: the percentile bootstrap's 95 %
    interval is 2 x 1.96 s_n / sqrt(n) wide (s_n the first n seeds' standard deviation, ddof 0:
    the bootstrap's own population), and the n lowest seeds are the ones used."""
    rng = np.random.default_rng(6)
    data = rng.normal(1.0, 0.2, size=(1, 1, 48))
    ds = aggregate(data, spacings=(100.0,), speeds=(200.0,))
    ds = ds.isel(seed=rng.permutation(48))                   # seed order in the file is not the seeds'
    parsed = S.Statements([statement({"mean": sel()}, {"above": 0.0})], WORDS)
    counted = S.by_seed_count(parsed, {"a": ds}, lambda: None, {"seed": 0, "resamples": 8000, "confidence": 0.95},
                              [6, 12, 24, 48])
    for n, (r,) in counted:
        first = data[0, 0, :n]
        assert r.value == pytest.approx(first.mean(), rel=1e-12)
        assert r.upper - r.lower == pytest.approx(2 * 1.96 * first.std() / np.sqrt(n), rel=0.1 if n > 6 else 0.2)
    with pytest.raises(ValueError, match="49 seeds asked of an aggregate with 48"):
        S.first_seeds({"a": ds}, 49)


def test_seed_counts_are_those_the_study_has_and_its_own():
    assert S.seed_counts([6, 12, 24, 36, 48], 12) == [6, 12]
    assert S.seed_counts([6, 12, 24, 36, 48], 48) == [6, 12, 24, 36, 48]
    assert S.seed_counts([6, 12, 24], 2) == [2]
    assert S.seed_counts([6, 12, 24], 1) == [1]     # a one-seed study: its own table, a point each
    assert S.seed_counts([], 30) == [30]


def test_each_combines_the_levels_and_fractions_count_runs():
    data = np.zeros((2, 2, 10))
    data[:, 0] = 1.0
    data[:, 1] = 2.0
    data[1, 1, :3] = 9.0                             # 3 of 10 runs at (100 m, 320 km/h) above 5
    ds = {"a": aggregate(data)}
    each = {"each": {"max": sel()}, "over": {"speed": [200, 320]}, "combine": "min"}
    assert evaluate(ds, each, {"above": 0.0}).value == 1.0
    frac = {"fraction_above": 5.0, "of": sel(mooring_spacing=[100], speed=[320])}
    assert evaluate(ds, frac, {"below": 1.0}).value == pytest.approx(0.3)
    both = {"max_of": [{"max": sel(speed=[200])}, {"max": sel(speed=[320])}]}
    assert evaluate(ds, both, {"above": 0.0}).value == 9.0


def test_a_selection_that_leaves_points_unreduced_is_named():
    ds = xr.Dataset({"v": (("x", "seed"), np.ones((3, 4)))}, coords={"x": [48.0, 96.0, 144.0], "seed": np.arange(4)})
    with pytest.raises(ValueError, match="statement s: v still has dimension"):
        evaluate({"a": ds}, {"median": {"set": "a", "variable": "v"}}, {"above": 0.0})
    r = evaluate({"a": ds}, {"median": {"set": "a", "variable": "v", "reduce": {"x": "max"}}}, {"above": 0.0})
    assert r.value == 1.0
    r = evaluate({"a": ds}, {"median": {"set": "a", "variable": "v", "select": {"x": ["middle"]}}}, {"above": 0.0})
    assert r.value == 1.0


def test_the_spectrum_peak_is_the_jonswap_peak_frequency():
    """From the model: the DNV JONSWAP peaks at 2 pi / Tp (the grid is 5e-5 Hz fine)."""
    m = model("sea.state=operational")
    assert S.model_quantity(m, "spectrum_peak", {"sea": "operational"}) == pytest.approx(2 * np.pi / 5.0, abs=1e-3)
    assert S.model_quantity(m, "spectrum_peak", {"sea": "rough"}) == pytest.approx(2 * np.pi / 7.0, abs=1e-3)


@pytest.mark.parametrize("change,says", [
    ({"claim": {"above": "huge"}}, "names no reading"),
    ({"quantity": {"median": {"set": "a"}}}, "needs set and variable"),
    ({"quantity": {"mode": {}}}, "a quantity is one of"),
    ({"claim": {"roughly": 1}}, "a claim is one of"),
])
def test_a_bad_statement_is_named(tmp_path, change, says):
    entry = {"id": "bad", "section": "1", "figure": "fig00", "words": "w", "paper": "p", "what": "q",
             "quantity": {"median": {"set": "a", "variable": "v"}}, "claim": {"above": 1}}
    entry.update(change)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({"words": WORDS, "statements": [entry]}))
    with pytest.raises(ConfigError) as err:
        S.load(path)
    assert says in str(err.value) and "bad" in str(err.value)


def test_the_papers_statements_file_loads_and_reads_the_studys_sets():
    parsed = S.load(ROOT / "config/statements.yaml")
    assert len(parsed.statements) >= 50
    assert parsed.sets() == {"headings", "speeds", "rough", "depths"}
    sections = {s.section for s in parsed.statements}
    assert {"3.1", "3.2", "4", "5"} <= sections
