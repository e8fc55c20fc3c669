"""Configuration checks and the study as lists of files. Nothing here computes physics."""

import itertools
import json

from snakemake.utils import min_version, validate

from sftrail.config import ConfigError, load_config
from sftrail.params import Model

min_version("8.0")


report: "../report/workflow.rst"





validate(config, "../schemas/config.schema.yaml")

MODEL = {key: value for key, value in config.items() if key != "study"}
STUDY = config["study"]
FACTORS = ("sea", "heading", "speed", "mooring_spacing", "depth")


def _check_model(model):
    """Every model value through sftrail's own checks, before any job runs."""
    import tempfile
    import yaml

    with tempfile.NamedTemporaryFile("w", suffix=".yaml") as handle:
        yaml.safe_dump(model, handle)
        handle.flush()
        try:
            Model.from_config(load_config(handle.name))
        except ConfigError as exc:
            raise ValueError(f"invalid configuration: {exc}") from None


_check_model(MODEL)
for _name in ("sets", "factorial"):
    for _levels in (STUDY["sets"].values() if _name == "sets" else [STUDY["factorial"]]):
        for _sea in _levels["sea"]:
            if _sea not in list(config["sea"]["states"]) + ["calm", "regular"]:
                raise ValueError(f"invalid configuration: study.{_name}: sea {_sea!r} is not a sea state")


def label(value):
    """Path label of a factor level: 'none' for the land track, numbers without trailing zeros."""
    if value is None or str(value).lower() == "none":
        return "none"
    if isinstance(value, str) and not value.replace(".", "", 1).isdigit():
        return value
    return f"{float(value):g}"


RUN = "results/runs/{sea}/h{heading}_v{speed}_m{mooring_spacing}_d{depth}/seed{seed}"
SEEDS = list(range(STUDY["seeds"]))


def cases(levels, **fixed):
    """Every combination of the factor levels (dicts of path labels), optionally with some fixed."""
    lists = [[label(v) for v in (fixed[f] if f in fixed else levels[f])] for f in FACTORS]
    return [dict(zip(FACTORS, combo)) for combo in itertools.product(*lists)]


def runs(levels, seeds=None, **fixed):
    seeds = SEEDS if seeds is None else seeds
    return [RUN.format(**case, seed=seed) + ".nc" for case in cases(levels, **fixed) for seed in seeds]


def set_runs(name):
    return runs(STUDY["sets"][name])


def listify(value):
    return value if isinstance(value, list) else [value]


wildcard_constraints:
    sea="[A-Za-z][A-Za-z0-9_-]*",
    heading=r"\d+(\.\d+)?",
    speed=r"\d+(\.\d+)?",
    mooring_spacing=r"none|\d+(\.\d+)?",
    depth=r"\d+(\.\d+)?",
    seed=r"\d+",
    state="dry|wet",
    name="[A-Za-z0-9_]+",


FIGURES = list(STUDY["figures"])


def figure_path(name):
    return f"results/figures/{name}.png"


SPECTRAL = "results/spectral/{sea}_h{heading}_m{mooring_spacing}_d{depth}.nc"
DESIGN = "results/design/{sea}_d{depth}.nc"


def spectral_files(spec):
    """Frequency-domain files of the tunnel cases of a figure (its set, with its select)."""
    levels = dict(STUDY["sets"][spec["set"]])
    levels.update({f: listify(v) for f, v in (spec.get("select") or {}).items()})
    levels["mooring_spacing"] = [m for m in levels["mooring_spacing"] if label(m) != "none"]
    return sorted({SPECTRAL.format(**{f: c[f] for f in ("sea", "heading", "mooring_spacing", "depth")})
                   for c in cases(levels)})


def figure_inputs(name):
    """Input files of one figure, from its entry in study.figures."""
    spec = STUDY["figures"][name]
    kind = spec["kind"]
    if kind == "boxplot" and spec["x"] == "x" and "sft_displacement" in str(spec["variable"]):
        return {"data": f"results/aggregate/{spec['set']}.nc", "spectral": spectral_files(spec)}
    if kind in ("boxplot", "dispersion", "convergence", "extremes"):
        return {"data": f"results/aggregate/{spec['set']}.nc"}
    if kind == "design":
        return {"design": [DESIGN.format(sea=spec["sea"], depth=label(d)) for d in listify(spec["depth"])]}
    if kind == "history":
        case = {f: listify(spec["case"][f]) for f in spec["case"]}
        case[spec.get("hue") or spec["panels"]] = spec["levels"]
        seeds = STUDY["history_seeds"][: spec.get("seeds", len(STUDY["history_seeds"]))]
        return {"runs": runs(case, seeds=seeds)}
    if kind == "waves":
        return {"waves": [f"results/waves/{sea}_seed{STUDY['waves']['seed']}.nc" for sea in STUDY["waves"]["sea"]]}
    if kind == "velocity":
        v = STUDY["velocity"]
        return {"velocity": [f"results/waves/velocity_{v['sea']}_h{label(h)}.nc" for h in v["heading"]]}
    if kind == "frequencies":
        return {"modes": [f"results/modes/m{label(m)}_{s}.nc" for m in STUDY["modes"]["mooring_spacing"]
                          for s in ("dry", "wet")]}
    if kind == "shapes":
        return {"modes": f"results/modes/m{label(spec['mooring_spacing'])}_dry.nc"}
    if kind == "schematic":
        return {"model": "results/config/model.yaml"}
    raise ValueError(f"invalid configuration: study.figures.{name}.kind={kind!r} is not known")

