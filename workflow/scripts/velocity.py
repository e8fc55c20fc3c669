"""Vertical particle velocity at the tube axis along the tunnel over time (paper Fig. 5)."""

import sys
from pathlib import Path

import numpy as np

from sftrail import io
from sftrail.model.excitation import excitation
from sftrail.config import load_config
from sftrail.params import Model

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from logs import logged  # noqa: E402

with logged(snakemake) as log:
    w = snakemake.wildcards
    p = snakemake.params
    cfg = load_config(snakemake.input.model, [f"sea.state={w.sea}", f"sea.heading={w.heading}",
                                              f"run.seed={p.seed}"])
    model = Model.from_config(cfg)
    field = excitation(model).field
    t_len = model.tunnel
    x = np.arange(0.0, t_len.length + 1e-9, p.spacing)
    t = np.arange(0.0, p.duration + 1e-9, p.time_step)
    amplitude = field.complex_velocity(t_len.depth, t_len.water_depth)
    phase_x = np.exp(-1j * np.outer(x, field.kappa))                  # (x, k)
    phase_t = np.exp(1j * np.outer(field.omega, t + model.run.pre_run))  # (k, t)
    u = ((phase_x * amplitude) @ phase_t).real.T                      # (t, x)
    ds = io.Dataset(
        {"velocity": io.variable(("time", "x"), u, "m s-1", "vertical particle velocity at the tube axis")},
        coords={"time": io.variable(("time",), t, "s", "time after the pre-run"),
                "x": io.variable(("x",), x, "m", "position along the tunnel")},
    )
    ds.attrs.update(io.provenance(model, "velocity"))
    io.write(ds, snakemake.output[0])
