"""Every figure kind with every factor as x, hue and panels, on a synthetic study whose runs
carry their levels the way real run files do (the aggregate script combines them)."""

import importlib
import itertools
import json
import math
import sys

import numpy as np
import pytest
import xarray as xr

from conftest import ROOT
from sftrail.config import default_config, set_value

sys.path[:0] = [str(ROOT / "workflow/scripts/figures"), str(ROOT / "workflow/scripts")]
aggregate = importlib.import_module("aggregate")
style = importlib.import_module("style")

EXTRA = "hydrodynamics.drag_coefficient"
LEVELS = {"sea": ["operational", "rough"], "heading": [30.0, 90.0], "speed": [200.0, 320.0],
          "mooring_spacing": [math.inf, 100.0], "depth": [50.0, 60.0], EXTRA: [0.55, 1.2]}
ATTRS = {"sea": "factor_sea", "heading": "factor_heading_deg", "speed": "factor_speed_kmh",
         "mooring_spacing": "factor_mooring_spacing_m", "depth": "factor_depth_m"}
SEEDS = 4
STATISTICS = {"seed": 0, "resamples": 200, "confidence": 0.95, "quantiles": [0.25, 0.5, 0.75], "passages": 1000,
              "variables": ["max_carbody_displacement", "max_sft_displacement"],
              "extremes": ["max_carbody_displacement"]}
INDICES = default_config()["indices"]


def run_dataset(case, seed, rng, records=False):
    """A run file's content as the aggregate reads it: per-run maxima and the factor attributes."""
    cfg = default_config()
    set_value(cfg, f"{EXTRA}={case[EXTRA]}")
    scale = 1e-3 * (1 + case["heading"] / 90 + case[EXTRA]) * (1 + 0.1 * seed)
    x = np.array([48.0, 96.0, 144.0])
    data = {"max_carbody_displacement": ((), scale * (1 + 0.2 * rng.random())),
            "max_sft_displacement": (("x",), scale * (1 + rng.random(3))),
            "passage_duration": ((), 20.0)}
    coords = {"x": ("x", x)}
    if records:
        t = np.arange(400) / 200.0
        coords["time"] = ("time", t)
        data["carbody_displacement"] = (("time",), scale * np.sin(2 * np.pi * 0.5 * t + seed))
        data["sft_displacement"] = (("time", "x"), scale * np.outer(np.sin(2 * np.pi * 0.2 * t), [1, 2, 1]))
    attrs = {ATTRS[f]: case[f] for f in ATTRS}
    attrs.update({"seed": seed, "config_json": json.dumps(cfg), "sftrail_version": "test", "config_sha256": "0",
                  "git_commit": "0"})
    return xr.Dataset(data, coords=coords, attrs=attrs)


@pytest.fixture(scope="module")
def study():
    rng = np.random.default_rng(1)
    names = list(LEVELS)
    runs = [run_dataset(dict(zip(names, combo)), seed, rng)
            for combo in itertools.product(*LEVELS.values()) for seed in range(SEEDS)]
    return aggregate.combine(runs, names + ["seed"], STATISTICS, "test", [EXTRA])


@pytest.fixture
def drawn(monkeypatch):
    """The text of every figure the test draws (titles, ticks, legends, labels), captured as
    style.save writes it: what the figure names, not merely that a file appeared."""
    import matplotlib.text

    texts = []
    real = style.save

    def save(fig, path):
        texts.append({t.get_text() for t in fig.findobj(matplotlib.text.Text) if t.get_visible() and t.get_text()})
        real(fig, path)

    monkeypatch.setattr(style, "save", save)
    return texts


def names_every_level(texts, factor):
    """Each level of ``factor`` appears in the figure's text: as an x tick, or in a legend or title."""
    tables = importlib.import_module("tables")
    joined = " | ".join(texts)
    return all(tables.tick(factor, v) in texts or style.level(factor, v) in joined for v in LEVELS[factor])


def spec_for(role, factor, kind="boxplot"):
    """A figure spec with ``factor`` in ``role``, the other roles filled by other factors, every
    remaining factor selected down to one level."""
    others = [f for f in LEVELS if f != factor]
    spec = {"kind": kind, "variable": "max_carbody_displacement"}
    roles = {"x": None, "hue": None, "panels": None}
    roles[role] = factor
    for name in ("x", "panels", "hue"):
        if roles[name] is None:
            roles[name] = others.pop(0)
    spec.update(roles)
    spec["select"] = {f: [_written(f, LEVELS[f][-1])] for f in others}
    return spec


def _written(factor, value):
    """A level as a user writes it in study.figures."""
    return "none" if factor == "mooring_spacing" and math.isinf(value) else value


def test_the_aggregate_carries_every_factor_with_units(study):
    for name in LEVELS:
        assert study.sizes[name] == 2, name
    assert study[EXTRA].attrs["units"] == "1" and study[EXTRA].attrs["configuration_key"] == EXTRA
    assert list(study[EXTRA].values) == [0.55, 1.2]
    assert study["speed"].attrs["units"] == "km h-1"
    assert study.sizes["seed"] == SEEDS
    std = study.max_carbody_displacement.std("seed", ddof=1)
    np.testing.assert_allclose(study.max_carbody_displacement_std, std)
    assert (study.max_carbody_displacement_std_lower <= std).all() and (std <= study.max_carbody_displacement_std_upper).all()
    med = study.max_carbody_displacement_median_first_seeds
    np.testing.assert_allclose(med.sel(seeds_used=SEEDS), study.max_carbody_displacement.median("seed"))
    np.testing.assert_allclose(med.sel(seeds_used=2), study.max_carbody_displacement.isel(seed=[0, 1]).median("seed"))


@pytest.mark.parametrize("factor", list(LEVELS))
@pytest.mark.parametrize("role", ["x", "hue", "panels"])
def test_boxplots_take_any_factor_in_any_role(study, tmp_path, drawn, factor, role):
    boxplot = importlib.import_module("boxplot")
    path = tmp_path / "f.png"
    boxplot.draw(study, spec_for(role, factor), path, INDICES)
    assert path.stat().st_size > 10_000 and len(drawn) == 1
    assert names_every_level(drawn[0], factor), (factor, role, sorted(drawn[0]))


@pytest.mark.parametrize("factor", list(LEVELS))
@pytest.mark.parametrize("role", ["x", "hue"])
def test_dispersion_and_extremes_take_any_factor(study, tmp_path, drawn, factor, role):
    for kind in ("dispersion", "extremes"):
        spec = spec_for(role, factor, kind)
        panels = spec.pop("panels")                    # these kinds have no panels: keep one level
        spec["select"][panels] = [_written(panels, LEVELS[panels][0])]
        path = tmp_path / f"{kind}.png"
        importlib.import_module(kind).draw(study, spec, path, *([INDICES] if kind == "extremes" else []))
        assert path.stat().st_size > 10_000
        assert names_every_level(drawn[-1], factor), (kind, factor, role, sorted(drawn[-1]))


@pytest.mark.parametrize("factor", list(LEVELS))
def test_convergence_takes_any_factor_as_hue(study, tmp_path, drawn, factor):
    spec = spec_for("hue", factor, "convergence")
    panels = spec.pop("panels")
    x = spec.pop("x")
    spec["select"].update({panels: [_written(panels, LEVELS[panels][0])], x: [_written(x, LEVELS[x][0])]})
    spec["variable"] = ["max_carbody_displacement", "max_sft_displacement"]
    path = tmp_path / "c.png"
    importlib.import_module("convergence").draw(study, spec, path, point=96.0)
    assert path.stat().st_size > 10_000
    assert names_every_level(drawn[0], factor), (factor, sorted(drawn[0]))


@pytest.mark.parametrize("factor", list(LEVELS))
@pytest.mark.parametrize("role", ["hue", "panels"])
def test_histories_take_any_factor(tmp_path, drawn, factor, role):
    """Fig. 8-10 style: a line per level (hue) or a panel per level, read from the run attributes."""
    rng = np.random.default_rng(2)
    base = {f: v[0] for f, v in LEVELS.items()}
    runs = [run_dataset(dict(base, **{factor: level}), seed, rng, records=True)
            for level in LEVELS[factor] for seed in range(2)]
    spec = {"kind": "history", "variable": "sft_displacement", role: factor,
            "levels": [_written(factor, v) for v in LEVELS[factor]]}
    path = tmp_path / "h.png"
    importlib.import_module("history").draw(runs, spec, path, point=96.0)
    assert path.stat().st_size > 10_000
    assert names_every_level(drawn[0], factor), (factor, role, sorted(drawn[0]))


def test_labels_of_the_extra_factor_come_from_the_registry():
    assert style.label(EXTRA) == "Drag coefficient"
    assert style.level(EXTRA, 1.2) == "$C_d$ = 1.2"
    assert style.label("max_carbody_displacement") == "Max. carbody displacement (m)"


def test_the_style_is_seaborns_theme_without_importing_seaborn():
    """style.apply sets what seaborn.set_theme(context="paper", style="whitegrid", palette="colorblind")
    sets, colour codes included (less seaborn's own default colour map, which every figure names
    instead), and importing the style module does not import seaborn."""
    import subprocess

    import matplotlib as mpl
    import matplotlib.colors as mcolors
    import seaborn as sns

    def state():
        codes = {c: mcolors.to_rgb(c) for c in "bgrmyck"}
        return {k: v for k, v in mpl.rcParams.items() if k != "image.cmap"}, codes

    def same(a, b):
        return a == b or (isinstance(a, float) and isinstance(b, float) and math.isclose(a, b, rel_tol=1e-12))

    try:
        mpl.rcdefaults()
        sns.set_theme(context="paper", style="whitegrid", palette=style.PALETTE)
        theirs, their_codes = state()
        sns.reset_orig()
        mpl.rcdefaults()
        sns.set_color_codes("reset")
        style.apply()
        ours, our_codes = state()
        overridden = {"figure.dpi", "savefig.dpi", "axes.titlesize", "axes.labelsize", "legend.fontsize",
                      "xtick.labelsize", "ytick.labelsize"}    # the project's own sizes over the theme's
        differ = [k for k in theirs if k not in overridden and not same(str(theirs[k]), str(ours[k]))
                  and not same(theirs[k], ours[k])]
        assert differ == []
        assert all(np.allclose(their_codes[c], our_codes[c], rtol=0, atol=1e-12) for c in their_codes)
        # every key of the theme, those equal to matplotlib's defaults too (a matplotlibrc may change them)
        theme = {**sns.axes_style("whitegrid"), **sns.plotting_context("paper")}
        theme.pop("image.cmap")
        missing = [k for k in theme if not same(theme[k], style.THEME.get(k))
                   and not same(str(theme[k]), str(style.THEME.get(k)))]
        assert missing == []
    finally:
        mpl.rcdefaults()
        sns.set_color_codes("reset")
    code = "import sys, style; assert 'seaborn' not in sys.modules, 'style imports seaborn'"
    subprocess.run([sys.executable, "-c", code], cwd=ROOT / "workflow/scripts/figures", check=True)


def test_the_statements_against_seeds_figure_draws_what_moves(tmp_path, drawn):
    """Three statements on one case of 24 seeds, at 6, 12 and 24 seeds: a mean far above
    its threshold (reproduced at every n), one at it (inconclusive at every n) and one a little
    above it that the seeds decide. Panel (b) shows the last two and not the first; the table
    says so in its verdicts."""
    import pandas as pd

    from sftrail.analysis import statements as S

    block = 0.1 * np.array([-1.5, 1.0, -0.5, 1.5, 0.5, -1.0])   # mean 0: the first 6, 12, 24 seeds alike
    values = 1.0 + np.tile(block, 4)
    ds = xr.Dataset({"v": (("seed",), values)}, coords={"seed": np.arange(24)})
    mean = {"mean": {"set": "a", "variable": "v"}}
    third = 1.0 - 2.5 * block.std() / np.sqrt(24)   # 2.5 standard errors below at 24 seeds, 1.25 at 6
    listed = [S.Statement(i, "1", "fig00", "words", "paper", "what", mean, claim)
              for i, claim in (("far", {"above": 0.5}), ("at", {"above": 1.0}), ("decided", {"above": third}))]
    counted = S.by_seed_count(S.Statements(listed, {}), {"a": ds}, lambda: None,
                              {"seed": 0, "resamples": 2000, "confidence": 0.95}, [6, 12, 24])
    table = pd.DataFrame(S.seed_rows(counted), columns=S.SEED_COLUMNS)
    verdicts = table.pivot(index="id", columns="seeds", values="verdict")
    assert (verdicts.loc["far"] == S.REPRODUCED).all() and (verdicts.loc["at"] == S.INCONCLUSIVE).all()
    assert verdicts.loc["decided", 24] == S.REPRODUCED and S.INCONCLUSIVE in set(verdicts.loc["decided"])
    figure = importlib.import_module("statements_seeds")
    assert figure.unsettled(table) == ["at", "decided"]
    width = figure.relative_width(table)
    assert list(width.columns) == ["at", "decided", "far"] and (np.diff(width.values, axis=0) < 0).all()
    figure.draw(table, tmp_path / "statements_seeds.png")
    texts = drawn[-1]
    assert {"at", "decided", "far", "6: 1/2/0", "12: 1/2/0", "24: 2/1/0"} <= texts
    assert (tmp_path / "statements_seeds.png").stat().st_size > 20_000
