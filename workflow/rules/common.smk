"""Configuration checks and the study as lists of files. Nothing here computes physics."""

import copy
import itertools
import json
import sys
from functools import lru_cache
from pathlib import Path

from snakemake.utils import min_version, validate

from sftrail import factors as F
from sftrail.analysis import sensitivity
from sftrail.config import ConfigError, load_config, set_value
from sftrail.params import Model

min_version("8.0")

SFTRAIL_ENV = "../envs/sftrail.yaml"  # every rule's software environment, relative to the rule files

FIGURE_SCRIPTS = Path(workflow.basedir) / "workflow" / "scripts"
sys.path.insert(0, str(FIGURE_SCRIPTS))
from dependencies import code_files  # noqa: E402  (workflow/scripts: the code a figure runs)


report: "../report/workflow.rst"


validate(config, "../schemas/config.schema.yaml")

MODEL = {key: value for key, value in config.items() if key != "study"}
STUDY = config["study"]
STUDY.setdefault("allow_foreign_runs", False)
FACTORS = F.PAPER


def _check_model(model):
    """Every model value through sftrail's own checks, before any job runs."""
    import tempfile
    import yaml

    with tempfile.NamedTemporaryFile("w", suffix=".yaml") as handle:
        yaml.safe_dump(model, handle)
        handle.flush()
        try:
            cfg = load_config(handle.name)
            Model.from_config(cfg)
        except ConfigError as exc:
            raise ValueError(f"invalid configuration: {exc}") from None
    return cfg


def extra_factors(levels):
    """The model keys a study set varies besides the paper's five factors (dotted names)."""
    return [name for name in levels if F.is_extra(name)]


def _check_extra_levels(cfg, where, extra):
    """Every combination of a set's extra factor levels is a valid model: one line naming the key."""
    for name, values in extra.items():
        for value in values:
            try:
                F.check_level(cfg, name, value, where)
            except ConfigError as exc:
                raise ValueError(f"invalid configuration: {exc}") from None
    for combo in itertools.product(*extra.values()):
        trial = copy.deepcopy(cfg)
        try:
            for name, value in zip(extra, combo):
                set_value(trial, f"{name}={F.path_label(name, value)}")
            Model.from_config(trial)
        except ConfigError as exc:
            levels = ", ".join(f"{n}={F.path_label(n, v)}" for n, v in zip(extra, combo))
            raise ValueError(f"invalid configuration: {where} ({levels}): {exc}") from None


RESOLVED = _check_model(MODEL)
for _name, _levels in [(f"study.sets.{n}", l) for n, l in STUDY["sets"].items()] + [
    ("study.factorial", STUDY["factorial"])
]:
    for _sea in _levels["sea"]:
        if _sea not in list(config["sea"]["states"]) + ["calm", "regular"]:
            raise ValueError(f"invalid configuration: {_name}: sea {_sea!r} is not a sea state")
    _check_extra_levels(RESOLVED, _name, {k: _levels[k] for k in extra_factors(_levels)})


def _check_sensitivity(name, spec):
    """A sensitivity study as sftrail reads it (sftrail.analysis.sensitivity.Study), every input a model
    key of a number kind with its units, and every sample point a valid model in every sea: one
    line naming the key, before any job."""
    where = f"study.sensitivity.{name}"
    try:
        study = sensitivity.Study.from_spec(name, spec)
    except ConfigError as exc:
        raise ValueError(f"invalid configuration: {exc}") from None
    for sea in study.seas:
        if sea not in config["sea"]["states"]:
            raise ValueError(f"invalid configuration: {where}.sea: {sea!r} is not a JONSWAP sea state of sea.states")
    if study.domain == "frequency" and label(dict(study.case)["mooring_spacing"]) == "none":
        raise ValueError(f"invalid configuration: {where}.case.mooring_spacing: the tube's answers need a tunnel")
    for inp in study.inputs:
        key = f"{where}.inputs.{inp.key}"
        try:
            if inp.key != sensitivity.SEED_KEY:
                for bound in (inp.low, inp.high):
                    F.check_level(RESOLVED, inp.key, bound, f"{where}.inputs")
                if inp.units and inp.units != F.factor(inp.key).units:
                    raise ConfigError(
                        f"{key}.units",
                        inp.units,
                        f"the key is in {F.factor(inp.key).units!r} (the configuration's units)",
                    )
            elif inp.distribution != "integer" or inp.low < 0:
                raise ConfigError(key, inp.distribution, "the seed is an integer input with low >= 0")
        except ConfigError as exc:
            raise ValueError(f"invalid configuration: {exc}") from None
    for key, value in study.fixed:
        try:
            F.check_level(RESOLVED, key, value, f"{where}.set")
        except ConfigError as exc:
            raise ValueError(f"invalid configuration: {exc}") from None
    for sea in study.seas:
        for p, (overrides, seed) in enumerate(study.runs(RESOLVED["run"]["seed"], F.path_label)):
            trial = copy.deepcopy(RESOLVED)
            try:
                for assignment in sensitivity.assignments(sea, study.case, overrides):
                    set_value(trial, assignment)
                Model.from_config(trial)
            except ConfigError as exc:
                raise ValueError(
                    f"invalid configuration: {where}: sample point {p} ({sea}, "
                    + ", ".join(f"{k}={F.path_label(k, v)}" for k, v in overrides.items())
                    + f"): {exc}"
                ) from None
    return study


def label(value, name="mooring_spacing"):
    """Path label of a factor level (sftrail.factors.path_label): 'none' for the land track."""
    return F.path_label(name, value)


RUN = "results/runs/{sea}/h{heading}_v{speed}_m{mooring_spacing}_d{depth}{variant}/seed{seed}.nc"
RUN_LOG = "results/logs/runs/{sea}/h{heading}_v{speed}_m{mooring_spacing}_d{depth}{variant}/seed{seed}.log"
RUN_BENCHMARK = "results/benchmarks/runs/{sea}/h{heading}_v{speed}_m{mooring_spacing}_d{depth}{variant}/seed{seed}.tsv"
SEEDS = list(range(STUDY["seeds"]))


def cases(levels, overrides=None):
    """Every combination of a set's levels, as path labels: the paper's five factors and the
    variant (sftrail.factors.variant) of its extra factors, plus fixed ``overrides``."""
    names = list(FACTORS) + extra_factors(levels)
    out = []
    for combo in itertools.product(*(listify(levels[f]) for f in names)):
        case = dict(zip(names, combo))
        extra = {name: case[name] for name in names[len(FACTORS) :]}
        extra.update(overrides or {})
        labels = {f: F.path_label(f, case[f]) for f in FACTORS}
        labels["variant"] = F.variant(extra)
        out.append(labels)
    return out


def runs(levels, seeds=None, overrides=None):
    seeds = SEEDS if seeds is None else seeds
    return [RUN.format(**case, seed=seed) for case in cases(levels, overrides) for seed in seeds]


def set_runs(name):
    return runs(STUDY["sets"][name])


def listify(value):
    return value if isinstance(value, list) else [value]


wildcard_constraints:
    sea="[A-Za-z][A-Za-z0-9_-]*",
    heading=r"\d+(\.\d+)?",
    speed=r"\d+(\.\d+)?",
    mooring_spacing=r"none|\d+(\.\d+)?",
    variant=F.VARIANT_PATTERN,
    depth=r"\d+(\.\d+)?",
    seed=r"\d+",
    state="dry|wet",
    name="[A-Za-z0-9_]+",


FIGURES = list(STUDY["figures"])


def figure_path(name):
    return f"results/figures/{name}.png"


SPECTRAL = "results/spectral/{sea}_h{heading}_m{mooring_spacing}_d{depth}.nc"
DESIGN = "results/design/{sea}_d{depth}.nc"
COMPILED = "results/config/compiled.json"  # sftrail compile: the solvers compiled once, first
MAXIMA = "results/maxima/{sea}/h{heading}_v{speed}_m{mooring_spacing}_d{depth}{variant}.nc"


def figure_levels(spec):
    """The levels of a figure's set with its ``select`` applied."""
    levels = dict(STUDY["sets"][spec["set"]])
    levels.update({f: listify(v) for f, v in (spec.get("select") or {}).items()})
    return levels


def maxima_files(spec):
    """Frequency-domain passage maxima of the tunnel cases of a figure (its set, with its select)."""
    levels = figure_levels(spec)
    levels["mooring_spacing"] = [m for m in levels["mooring_spacing"] if label(m) != "none"]
    return sorted({MAXIMA.format(**c) for c in cases(levels)})


def spectral_files(spec):
    """Frequency-domain files (sftrail spectral) of the tunnel cases of a figure."""
    levels = figure_levels(spec)
    levels["mooring_spacing"] = [m for m in levels["mooring_spacing"] if label(m) != "none"]
    return sorted(
        {SPECTRAL.format(**{f: c[f] for f in ("sea", "heading", "mooring_spacing", "depth")}) for c in cases(levels)}
    )


def figure_inputs(name):
    """Input files of one figure, from its entry in study.figures."""
    try:
        return figure_inputs_of(STUDY["figures"][name])
    except ValueError as exc:
        raise ValueError(f"invalid configuration: study.figures.{name}: {exc}") from None


def figure_inputs_of(spec):
    kind = spec["kind"]
    if kind == "boxplot" and spec["x"] == "x" and "sft_displacement" in str(spec["variable"]):
        return {"data": f"results/aggregate/{spec['set']}.nc", "overlay": maxima_files(spec)}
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
        return {
            "modes": [
                f"results/modes/m{label(m)}_{s}.nc" for m in STUDY["modes"]["mooring_spacing"] for s in ("dry", "wet")
            ]
        }
    if kind == "shapes":
        return {"modes": f"results/modes/m{label(spec['mooring_spacing'])}_dry.nc"}
    if kind == "schematic":
        return {"model": "results/config/model.yaml"}
    raise ValueError(f"kind={kind!r} is not known")


SENSITIVITY_NAMES = list(STUDY.get("sensitivity", {}))


@lru_cache(maxsize=None)
def sensitivity_study(name):
    """A sensitivity study, sampled and checked point by point (about a second for thousands of
    points) when a target needs it, before any of its jobs: not on every parse of the workflow,
    which each cluster job repeats."""
    return _check_sensitivity(name, STUDY["sensitivity"][name])


def sensitivity_design(name):
    """The spacing grid and limit of a frequency-domain study's safe spacing (or study.design's)."""
    from sftrail.analysis.design import grid as design_grid  # the tube's solvers: imported only when needed

    spec = STUDY["sensitivity"][name]
    return {
        "spacings": list(design_grid(**spec.get("mooring_spacing", STUDY["design"]["mooring_spacing"]))),
        "limit": float(spec.get("limit", STUDY["design"]["limit"])),
    }


# ---- for the rules of simulate.smk --------------------------------------------


def overrides(wildcards):
    """--set options of the run's extra factors, from its path (sftrail.factors.variant)."""
    return " ".join(f"--set {key}={level}" for key, level in F.parse_variant(wildcards.variant))


def _range(spec):
    return f"{spec['start']:g}:{spec['stop']:g}:{spec['step']:g}"


# ---- for the rules of aggregate.smk -------------------------------------------


def set_levels(name):
    return STUDY["factorial"] if name == "factorial" else STUDY["sets"][name]


# ---- for the rules of figures.smk ---------------------------------------------


def figure_kind(name):
    return STUDY["figures"][name]["kind"]


@lru_cache(maxsize=None)
def kind_code(kind):
    """The code files a figure kind runs (workflow/scripts/dependencies.py)."""
    return code_files(FIGURE_SCRIPTS / "figures" / f"{kind}.py", [FIGURE_SCRIPTS / "figures", FIGURE_SCRIPTS])


def figure_code(name):
    return kind_code(figure_kind(name))


# ---- for the rules of paper.smk -----------------------------------------------


def _check_readings():
    try:
        parsed = paper_statements.load(STATEMENTS_FILE)
    except (OSError, ConfigError) as exc:
        raise ValueError(f"invalid configuration: study.paper.statements: {exc}") from None
    missing = sorted(parsed.sets() - set(STUDY["sets"]))
    if missing:
        raise ValueError(
            f"invalid configuration: {PAPER['statements']} reads the sets {missing}, "
            f"which study.sets does not define"
        )
    if READINGS.get("default") != {}:
        raise ValueError("invalid configuration: study.readings.default must be {} (the model as configured)")
    unknown = [r for r in EVALUATED if r not in READINGS]
    if unknown:
        raise ValueError(
            f"invalid configuration: study.paper.readings: {unknown} are not readings of study.readings; "
            f"defined: {', '.join(READINGS)}"
        )
    for name, overrides in READINGS.items():
        _check_extra_levels(RESOLVED, f"study.readings.{name}", {k: [v] for k, v in overrides.items()})
    return sorted(parsed.sets())


def reading_aggregate(reading, name):
    if reading == "default":
        return f"results/aggregate/{name}.nc"
    return f"results/paper/readings/{reading}/aggregate/{name}.nc"


# ---- for the rules of sensitivity.smk -----------------------------------------


def sensitivity_case(study):
    return {f: label(v, f) for f, v in study.case}


def sensitivity_runs(name, sea):
    """The run files of a time-domain study's points in one sea, in point order."""
    study = sensitivity_study(name)
    case = sensitivity_case(study)
    return [
        RUN.format(sea=sea, **case, variant=F.variant(overrides), seed=seed)
        for overrides, seed in study.runs(RESOLVED["run"]["seed"], F.path_label)
    ]


def sensitivity_chunks(name, sea):
    """The chunk files of a frequency-domain study in one sea. A chunk's points are a parameter of
    its job: enlarging the sample reruns only the last chunk (if partial) and adds the new ones;
    changing an input's range reruns them all (Snakemake's params rerun trigger)."""
    chunks = -(-sensitivity_study(name).unit.shape[0] // FREQUENCY_CHUNK)
    return [f"results/sensitivity/{name}/frequency/{sea}/chunk{chunk}.nc" for chunk in range(chunks)]


def sensitivity_inputs(name):
    study = sensitivity_study(name)
    files = sensitivity_runs if study.domain == "time" else sensitivity_chunks
    return [path for sea in study.seas for path in files(name, sea)]


def chunk_points(wildcards):
    first = int(wildcards.chunk) * FREQUENCY_CHUNK
    return [overrides for overrides, _ in sensitivity_study(wildcards.name).runs(0, F.path_label)][
        first : first + FREQUENCY_CHUNK
    ]
