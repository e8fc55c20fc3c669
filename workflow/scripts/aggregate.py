"""Combine run files into one dataset with the study factors and the seed as dimensions.

Factor values come from each file's own attributes, not from its name (sftrail.factors): the
paper's five from their ``factor_*`` attributes (the land track has mooring_spacing = inf), any
other factor of the set from the resolved configuration the file carries. Only the per-run
scalars and the per-point maxima are kept, plus, over the seeds of each case
(study.statistics): quantiles with bootstrap intervals and, for the per-passage maxima, the
Gumbel return level with its interval.
"""

import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from sftrail import factors, io
from sftrail.analysis import statistics
from sftrail.model.randomness import generator

sys.path.insert(0, str(Path(__file__).resolve().parent))
from logs import loaded, logged  # noqa: E402


def per_run(ds, names):
    """One run as a dataset with a length-one dimension per factor (and the seed)."""
    # per-station records (the tethers') stay in the run files: the stations differ with the spacing
    keep = [name for name, var in ds.data_vars.items()
            if not {"time", "element", "lateral_element", "station"} & set(var.dims)]
    out = ds[keep]
    out = out.drop_vars([c for c in out.coords if c not in ("x", "wheelset", "car")])
    out = out.expand_dims({name: [factors.level_value(name, ds.attrs)] for name in names})
    out.attrs = {}
    return out, ds.attrs


def describe_factors(ds, names):
    """Units and long names of the factor coordinates (sftrail.factors); the configuration key of
    the extra ones."""
    for name in names:
        f = factors.factor(name)
        ds[name].attrs.update(units=f.units, long_name=f.long_name)
        if factors.is_extra(name):
            ds[name].attrs["configuration_key"] = f.key


def _with_interval(out, name, triple, dims, coords, attrs, what, level):
    """``name``, ``name_lower`` and ``name_upper`` (estimate and interval) into ``out``."""
    for suffix, values, text in (("", triple[0], what), ("_lower", triple[1], f"lower end of the {level} interval"),
                                 ("_upper", triple[2], f"upper end of the {level} interval")):
        out[name + suffix] = xr.DataArray(values, dims=dims, coords=coords,
                                          attrs=dict(attrs, long_name=f"{attrs['long_name']}: {text}"))


def _rng(spec, *key):
    return generator(spec["seed"], *key)


def seed_statistics(ds, spec):
    """Over the seeds of each case: quantiles, the standard deviation and the median over the first
    n seeds (n = 2, 3, ...), each with its bootstrap interval; Gumbel return levels of the maxima."""
    out = {}
    level = f"{spec['confidence'] * 100:g} %"
    lateral = LATERAL_MARK in ds    # runs of the lateral model: its variables' statistics too
    car = CAR3D_MARK in ds          # and of the 3-D car
    variables = spec["variables"] + (spec.get("lateral_variables", []) if lateral else []) \
        + (spec.get("car3d_variables", []) if car else [])
    extremes = spec["extremes"] + (spec.get("lateral_extremes", []) if lateral else []) \
        + (spec.get("car3d_extremes", []) if car else [])
    spec = dict(spec, variables=variables, extremes=extremes)
    if lateral:   # the 3-D car's after the lateral's: their bootstrap streams stay where they were
        events = spec.get("lateral_events", []) + (spec.get("car3d_events", []) if car else [])
        out.update(event_statistics(ds, spec, events, level))
    for k, name in enumerate(dict.fromkeys(variables + extremes)):
        if name not in ds:
            raise ValueError(f"study.statistics: {name!r} is not a per-run variable of the run files; "
                             f"allowed: {', '.join(sorted(v for v in ds.data_vars if ds[v].dims[-1:] == ('seed',)))}")
        da = ds[name].transpose(..., "seed")
        dims, units = da.dims[:-1], da.attrs.get("units", "1")
        long_name = da.attrs.get("long_name", name)
        coords = {d: ds[d] for d in dims}
        rng = _rng(spec, k)
        boot = {"units": units, "bootstrap_resamples": spec["resamples"]}
        if name in spec["variables"]:
            triple = statistics.bootstrap_quantiles(da.values, spec["quantiles"], spec["resamples"],
                                                    spec["confidence"], rng)
            qc = dict(coords, quantile=("quantile", spec["quantiles"], {"units": "1"}))
            _with_interval(out, f"{name}_quantile", triple, dims + ("quantile",), qc,
                           dict(boot, long_name=f"quantile of {long_name}"), "over seeds", f"{level} bootstrap")
            triple = statistics.bootstrap_statistic(da.values, statistics.seed_std, spec["resamples"],
                                                    spec["confidence"], _rng(spec, k, 1))
            _with_interval(out, f"{name}_std", triple, dims, coords,
                           dict(boot, long_name=f"standard deviation of {long_name}"), "over seeds (ddof 1)",
                           f"{level} bootstrap")
            counts = np.arange(2, da.sizes["seed"] + 1)
            if counts.size:
                conv = _rng(spec, k, 2)
                parts = [statistics.bootstrap_quantiles(da.values[..., :n], [0.5], spec["resamples"],
                                                        spec["confidence"], conv) for n in counts]
                triple = [np.stack([p[j][..., 0] for p in parts], axis=-1) for j in range(3)]
                cc = dict(coords, seeds_used=("seeds_used", counts, {"units": "1", "long_name": "first n seeds"}))
                _with_interval(out, f"{name}_median_first_seeds", triple, dims + ("seeds_used",), cc,
                               dict(boot, long_name=f"median of {long_name}"), "over the first n seeds",
                               f"{level} bootstrap")
        if name in spec["extremes"]:
            passages = spec["passages"]
            triple = statistics.return_level_interval(da.values, passages, spec["resamples"], spec["confidence"], rng)
            _with_interval(out, f"{name}_return_level", triple, dims, coords,
                           {"units": units, "long_name": long_name, "return_passages": passages},
                           f"Gumbel fit, exceeded once in {passages:g} passages", level)
            if car and name in spec.get("car3d_extremes", []):
                # the Gumbel tail is only reported where Anderson-Darling does not reject it
                pvalue = np.apply_along_axis(statistics.gumbel_pvalue, -1, da.values)
                out[f"{name}_gumbel_pvalue"] = xr.DataArray(pvalue, dims=dims, coords=coords, attrs={
                    "units": "1", "long_name": f"Anderson-Darling p-value of a Gumbel fit to {long_name} over seeds"})
                accepted = pvalue >= statistics.GUMBEL_SIGNIFICANCE   # NaN (constant over seeds): no tail
                for suffix in ("", "_lower", "_upper"):
                    out[f"{name}_return_level{suffix}"] = out[f"{name}_return_level{suffix}"].where(accepted)
    return xr.Dataset(out)


LATERAL_MARK = "max_sway"       # a per-run variable only the lateral model's runs carry
CAR3D_MARK = "derailment_quotient_2m"   # and only the 3-D car's
EVENT_STREAM = 1000             # bootstrap spawn keys of the event probabilities: 1000 + k


def event_statistics(ds, spec, names, level):
    """The probability over the seeds of each 0/1 event variable (a slack tether), with its
    bootstrap and exact binomial intervals (statistics.event_probability)."""
    out = {}
    for k, name in enumerate(names):
        if name not in ds:
            raise ValueError(f"study.statistics.lateral_events: {name!r} is not a per-run variable of the run files")
        da = ds[name].transpose(..., "seed")
        dims = da.dims[:-1]
        coords = {d: ds[d] for d in dims}
        est, lower, upper, exact_lower, exact_upper = statistics.event_probability(
            da.values, spec["resamples"], spec["confidence"], _rng(spec, EVENT_STREAM + k))
        attrs = {"units": "1", "long_name": f"probability over seeds of {da.attrs.get('long_name', name)}",
                 "bootstrap_resamples": spec["resamples"]}
        _with_interval(out, f"{name}_probability", (est, lower, upper), dims, coords, attrs, "fraction of seeds",
                       f"{level} bootstrap")
        for suffix, values, text in (("_exact_lower", exact_lower, "lower"), ("_exact_upper", exact_upper, "upper")):
            out[f"{name}_probability{suffix}"] = xr.DataArray(
                values, dims=dims, coords=coords,
                attrs=dict(attrs, long_name=f"{attrs['long_name']}: {text} end of the {level} Clopper-Pearson interval"))
    return out


def _same_cars(parts):
    """Runs of trains of different lengths on one ``car`` axis, the longest train's, NaN beyond a
    shorter train (else combining would take ``car`` for a factor and spread every variable over it)."""
    cars = max((part.sizes.get("car", 0) for part in parts), default=0)
    if cars == 0:
        return parts
    axis = np.arange(1, cars + 1)
    return [part.reindex(car=axis) if "car" in part.dims else part for part in parts]


def combine(datasets, names, statistics_spec, title, extra=(), overrides=None):
    """The runs (open datasets) as one dataset over the factors ``names`` and the seed, with the
    statistics over seeds and the provenance of the inputs."""
    parts, provenance = [], []
    for ds in datasets:
        part, attrs = per_run(ds, names)
        parts.append(part)
        provenance.append(attrs)
    combined = xr.combine_by_coords(_same_cars(parts), combine_attrs="drop")
    describe_factors(combined, names)
    combined = combined.merge(seed_statistics(combined, statistics_spec))
    combined.attrs = {
        "title": title,
        "runs": len(parts),
        "sftrail_versions": sorted({a["sftrail_version"] for a in provenance}),
        "config_sha256_of_runs": sorted({a["config_sha256"] for a in provenance}),
        "git_commits_of_runs": sorted({a["git_commit"] for a in provenance}),
        "Conventions": provenance[0].get("Conventions", "CF-1.8"),
        "statistics_json": json.dumps(statistics_spec, sort_keys=True),
        "extra_factors": json.dumps(list(extra)),
        "overrides_json": json.dumps(dict(overrides or {}), sort_keys=True),
    }
    return combined


if __name__ == "__main__":
    with logged(snakemake) as log:
        extra = list(snakemake.params.factors)
        shas = []   # each run's configuration, in the order of the runs

        def runs():
            for ds in loaded(snakemake.params.runs, log, snakemake.params.model, snakemake.params.allow_foreign):
                shas.append(ds.attrs["config_sha256"])
                yield ds

        combined = combine(runs(), list(factors.PAPER) + extra + ["seed"],
                           snakemake.params.statistics, snakemake.params.title, extra,
                           snakemake.params.overrides)
        if snakemake.params.allow_foreign:  # which run came from which configuration
            combined.attrs["config_sha256_by_run_json"] = json.dumps(
                dict(zip(map(str, snakemake.params.runs), shas)), sort_keys=True)
        print(combined, file=log)
        io.write(combined, snakemake.output[0])
