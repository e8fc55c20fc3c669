"""A sensitivity study's indices: the outputs of its sample points (time domain: the run files,
each checked to hold its point; frequency domain: the chunks of tube answers), analysed per sea
and output by sftrail.analysis.sensitivity (SALib), with the sample and the outputs' distribution."""

import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from sftrail import __version__, factors, io
from sftrail.analysis import sensitivity

sys.path.insert(0, str(Path(__file__).resolve().parent))
from logs import checked, logged  # noqa: E402


def time_outputs(study, paths):
    """(seas, points, outputs) from the run files (in the rule's order: sea by sea, point by point)
    and the outputs' units and the runs' provenance."""
    points = study.points(factors.path_label)
    n = len(points)
    seen = {}  # units, versions and hashes, gathered as the runs are read
    out = np.stack([sensitivity.read_runs(study, paths[s * n:(s + 1) * n], points, seen)
                    for s in range(len(study.seas))])
    return out, seen["units"], seen["versions"], seen["hashes"]


def _load(path):
    with xr.open_dataset(path) as ds:
        return ds.load()


def frequency_outputs(study, paths):
    """(seas, points, outputs) from the chunks of tube answers, and their units and provenance."""
    per_sea = len(paths) // len(study.seas)
    seas = []
    versions, hashes = set(), set()
    for s in range(len(study.seas)):
        ds = xr.concat([_load(path) for path in paths[s * per_sea:(s + 1) * per_sea]], dim="point")
        if not np.array_equal(ds.point.values, np.arange(study.unit.shape[0])):
            raise ValueError(f"the chunks of {study.seas[s]} do not hold the sample's points 0..{study.unit.shape[0] - 1}")
        seas.append(np.column_stack([ds[name].values for name in study.outputs]))
        versions.add(ds.attrs["sftrail_version"])
        hashes.update(str(h) for h in ds.config_sha256.values)
    return np.stack(seas), {name: str(ds[name].attrs["units"]) for name in study.outputs}, versions, hashes


if __name__ == "__main__":
    with logged(snakemake) as log:
        study = sensitivity.Study.from_spec(snakemake.wildcards.name, snakemake.params.spec)
        read = time_outputs if study.domain == "time" else frequency_outputs
        points = checked(snakemake.params.points, log, snakemake.params.model if study.domain == "time" else None)
        outputs, units, versions, hashes = read(study, list(points))
        stats = snakemake.params.statistics
        ds = sensitivity.dataset(study, outputs, units, confidence=stats["confidence"], resamples=stats["resamples"])
        ds.attrs.update({
            "title": f"sftrail sensitivity {study.name}",
            "sftrail_version": __version__, "git_commit": io.git_commit(),
            "sftrail_versions_of_points": sorted(versions),
            "distinct_configs_of_points": len(hashes),
            "study_json": json.dumps(snakemake.params.spec, sort_keys=True),
            "Conventions": "CF-1.8",
            "references": "Herman & Usher (2017) SALib, doi:10.21105/joss.00097; Saltelli et al. (2010), "
                          "doi:10.1016/j.cpc.2009.09.018; Campolongo, Cariboni, Saltelli (2007), "
                          "doi:10.1016/j.envsoft.2006.10.004",
        })
        print(ds, file=log)
        io.write(ds, snakemake.output[0])
