"""Combine run files into one dataset with the study factors and the seed as dimensions.

Factor values come from each file's own attributes, not from its name; the land track has
mooring_spacing = inf. Only the per-run scalars and the per-point maxima are kept, plus,
over the seeds of each case (study.statistics): quantiles with bootstrap intervals and, for
the per-passage maxima, the Gumbel return level with its interval.
"""

import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from sftrail import io, statistics

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from logs import logged  # noqa: E402

FACTOR_ATTRS = {"sea": "factor_sea", "heading": "factor_heading_deg", "speed": "factor_speed_kmh",
                "mooring_spacing": "factor_mooring_spacing_m", "depth": "factor_depth_m", "seed": "seed"}
UNITS = {"heading": ("deg", "wave heading to tunnel axis"), "speed": ("km h-1", "train speed"),
         "mooring_spacing": ("m", "mooring spacing (inf: land track, no tunnel)"),
         "depth": ("m", "tube axis below still water"), "seed": ("1", "random seed"), "sea": ("1", "sea state")}


def per_run(ds):
    keep = [name for name, var in ds.data_vars.items() if "time" not in var.dims and "element" not in var.dims]
    out = ds[keep]
    out = out.drop_vars([c for c in out.coords if c not in ("x", "wheelset")])
    coords = {dim: [ds.attrs[attr]] for dim, attr in FACTOR_ATTRS.items()}
    out = out.expand_dims(coords)
    for dim, (units, long_name) in UNITS.items():
        out[dim].attrs.update(units=units, long_name=long_name)
    out.attrs = {}
    return out, ds.attrs


def seed_statistics(ds, spec):
    """Quantiles over seeds with bootstrap intervals; Gumbel return levels of the maxima."""
    out = {}
    for k, name in enumerate(dict.fromkeys(spec["variables"] + spec["extremes"])):
        if name not in ds:
            raise ValueError(f"study.statistics: {name!r} is not a per-run variable of the run files; "
                             f"allowed: {', '.join(sorted(v for v in ds.data_vars if ds[v].dims[-1:] == ('seed',)))}")
        da = ds[name].transpose(..., "seed")
        dims, units = da.dims[:-1], da.attrs.get("units", "1")
        long_name = da.attrs.get("long_name", name)
        coords = {d: ds[d] for d in dims}
        rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(spec["seed"], spawn_key=(k,))))
        level = f"{spec['confidence'] * 100:g} %"
        if name in spec["variables"]:
            est, lower, upper = statistics.bootstrap_quantiles(da.values, spec["quantiles"], spec["resamples"],
                                                               spec["confidence"], rng)
            qc = dict(coords, quantile=("quantile", spec["quantiles"], {"units": "1"}))
            for suffix, values, what in ((("quantile", est, "over seeds")),
                                         ("quantile_lower", lower, f"lower end of the {level} bootstrap interval"),
                                         ("quantile_upper", upper, f"upper end of the {level} bootstrap interval")):
                out[f"{name}_{suffix}"] = xr.DataArray(
                    values, dims=dims + ("quantile",), coords=qc,
                    attrs={"units": units, "long_name": f"quantile of {long_name}: {what}",
                           "bootstrap_resamples": spec["resamples"]})
        if name in spec["extremes"]:
            passages = spec["passages"]
            est, lower, upper = statistics.return_level_interval(da.values, passages, spec["resamples"],
                                                                 spec["confidence"], rng)
            for suffix, values, what in (("return_level", est, f"Gumbel fit, exceeded once in {passages:g} passages"),
                                         ("return_level_lower", lower, f"lower end of its {level} interval"),
                                         ("return_level_upper", upper, f"upper end of its {level} interval")):
                out[f"{name}_{suffix}"] = xr.DataArray(
                    values, dims=dims, coords=coords,
                    attrs={"units": units, "long_name": f"{long_name}: {what}", "return_passages": passages})
    return xr.Dataset(out)


with logged(snakemake) as log:
    parts, provenance = [], []
    for path in snakemake.input:
        with xr.open_dataset(path) as ds:
            part, attrs = per_run(ds.load())
        parts.append(part)
        provenance.append(attrs)
    combined = xr.combine_by_coords(parts, combine_attrs="drop")
    combined = combined.merge(seed_statistics(combined, snakemake.params.statistics))
    first = provenance[0]
    combined.attrs = {
        "title": f"sftrail aggregate {snakemake.wildcards.name}",
        "runs": len(parts),
        "sftrail_versions": sorted({a["sftrail_version"] for a in provenance}),
        "config_sha256_of_runs": sorted({a["config_sha256"] for a in provenance}),
        "git_commits_of_runs": sorted({a["git_commit"] for a in provenance}),
        "Conventions": first.get("Conventions", "CF-1.8"),
        "statistics_json": json.dumps(snakemake.params.statistics, sort_keys=True),
    }
    print(combined, file=log)
    io.write(combined, snakemake.output[0])
