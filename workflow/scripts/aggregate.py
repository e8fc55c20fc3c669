"""Combine run files into one dataset with the study factors and the seed as dimensions.

Factor values come from each file's own attributes, not from its name; the land track has
mooring_spacing = inf. Only the per-run scalars and the per-point maxima are kept.
"""

import sys
from pathlib import Path

import numpy as np
import xarray as xr

from sftrail import io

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


with logged(snakemake) as log:
    parts, provenance = [], []
    for path in snakemake.input:
        with xr.open_dataset(path) as ds:
            part, attrs = per_run(ds.load())
        parts.append(part)
        provenance.append(attrs)
    combined = xr.combine_by_coords(parts, combine_attrs="drop")
    first = provenance[0]
    combined.attrs = {
        "title": f"sftrail aggregate {snakemake.wildcards.name}",
        "runs": len(parts),
        "sftrail_versions": sorted({a["sftrail_version"] for a in provenance}),
        "config_sha256_of_runs": sorted({a["config_sha256"] for a in provenance}),
        "git_commits_of_runs": sorted({a["git_commit"] for a in provenance}),
        "Conventions": first.get("Conventions", "CF-1.8"),
    }
    print(combined, file=log)
    io.write(combined, snakemake.output[0])
