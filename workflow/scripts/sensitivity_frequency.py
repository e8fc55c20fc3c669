"""The tube's answers (sftrail.analysis.design.tube_answers) at a chunk of a frequency-domain sensitivity
study's sample points, in one sea: the model with the point's inputs set, its sea state's own
peak period, the study's spacing grid and limit."""

import sys
from pathlib import Path

import numpy as np
import xarray as xr

from sftrail import __version__, io
from sftrail.analysis import design, sensitivity
from sftrail.config import config_hash, load_config
from sftrail.params import Model

sys.path.insert(0, str(Path(__file__).resolve().parent))
from logs import logged  # noqa: E402


def answers(model_file, sea, case, points, spacings, limit, log=None):
    """(points, outputs) in the order of sensitivity.FREQUENCY_OUTPUTS, and the config hashes."""
    names = list(sensitivity.FREQUENCY_OUTPUTS)
    out = np.empty((len(points), len(names)))
    hashes = []
    for p, overrides in enumerate(points):
        cfg = load_config(model_file, sensitivity.assignments(sea, case, overrides))
        result = design.tube_answers(Model.from_config(cfg), spacings, limit)
        out[p] = [result[name] for name in names]
        hashes.append(config_hash(cfg))
        if log:
            print(f"point {p}: " + ", ".join(f"{n} = {v:.6g}" for n, v in zip(names, out[p])), file=log, flush=True)
    return out, hashes


if __name__ == "__main__":
    with logged(snakemake) as log:
        w, par = snakemake.wildcards, snakemake.params
        values, hashes = answers(snakemake.input.model, w.sea, list(par.case.items()), par.points,
                                 par.design["spacings"], par.design["limit"], log)
        ds = xr.Dataset(
            {name: (("point",), values[:, k], {"units": "m", "long_name": text})
             for k, (name, text) in enumerate(sensitivity.FREQUENCY_OUTPUTS.items())},
            coords={"point": ("point", par.first + np.arange(len(par.points)), {"long_name": "sample point"})},
        )
        ds["config_sha256"] = (("point",), np.array(hashes, dtype=object), {"long_name": "resolved configuration's hash"})
        ds.attrs.update({"title": f"sftrail sensitivity {w.name}: tube answers, {w.sea} sea",
                         "sftrail_version": __version__, "git_commit": io.git_commit(), "sea": w.sea,
                         "mooring_spacings_m": np.asarray(par.design["spacings"]),
                         "displacement_std_limit_m": par.design["limit"], "Conventions": "CF-1.8"})
        io.write(ds, snakemake.output[0])
