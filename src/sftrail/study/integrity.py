"""Is a result file what it claims to be? Opens, reads and compares result files before use.

A file is **damaged** when it does not open or a variable does not read back (a truncated copy,
a zeroed block, a full disk mid-copy), or when it lacks what its kind always has. A run file is
**foreign** when it was made by another sftrail version or under another model configuration
than the study's: its resolved configuration differs from the study's in a key that is not one
of the run's own factors (the paper's five, the seed, the model keys of its path). The checks
read files with the netCDF4 library alone (no xarray), so a scan of a whole study is quick; a
job that uses a file reads it once through xarray and judges that read the same way (load).
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

from ..version import __version__
from .. import factors as F

# what every file of a kind has (its ``command`` attribute; aggregates and sensitivity files by title)
REQUIRED = {
    "simulate": ("max_sft_displacement",),
    "spectral": ("displacement_std",),
    "maxima": ("max_quantile", "displacement_std"),
    "design": ("displacement_std", "largest_safe_spacing"),
    "modes": (),
    "waves": (),
    "aggregate": (),
    "sensitivity": (),
}
RUN_ATTRIBUTES = ("config_json", "config_sha256", "sftrail_version", "seed")
FACTOR_KEYS = tuple(F.factor(name).key for name in F.PAPER) + (F.SEED.key,)


@dataclass(frozen=True)
class Problem:
    path: Path
    kind: str          # 'damaged' | 'foreign'
    what: str

    def line(self, rebuild: str = "snakemake --cores 2") -> str:
        """One line: the file, what is wrong, the command that rebuilds it."""
        return f"{self.path}: {self.kind}: {self.what}; rebuild it with: rm '{self.path}' && {rebuild}"


def _kind(attrs: dict) -> str:
    if "command" in attrs:
        return str(attrs["command"])
    title = str(attrs.get("title", ""))
    for kind in ("aggregate", "sensitivity"):
        if title.startswith(f"sftrail {kind}"):
            return kind
    return ""


def _whole(attrs: dict, names) -> str:
    """The kind of a file with attributes ``attrs`` and variables ``names``; ValueError when it
    lacks what its kind always has."""
    kind = _kind(attrs)
    missing = [v for v in REQUIRED.get(kind, ()) if v not in names]
    if kind == "simulate":
        missing += [a for a in RUN_ATTRIBUTES if a not in attrs]
    if not kind or missing:
        raise ValueError(f"is not a whole sftrail file ({'no kind' if not kind else kind}; missing: "
                         f"{', '.join(missing) or 'its title and command'})")
    return kind


def read(path) -> tuple[dict, str]:
    """The file's attributes and its kind, after reading every variable back: raises OSError
    (or the HDF5 error netCDF4 raises) for a file that is damaged."""
    import netCDF4

    with netCDF4.Dataset(path) as ds:
        attrs = {name: ds.getncattr(name) for name in ds.ncattrs()}
        for var in ds.variables.values():
            var[...]
        names = set(ds.variables)
    return attrs, _whole(attrs, names)


def flat(cfg: dict, prefix: str = "") -> dict:
    """A nested configuration as {dotted key: value}."""
    out = {}
    for key, value in cfg.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flat(value, name + "."))
        else:
            out[name] = value
    return out


def _differs(a, b) -> bool:
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return not math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=0.0)
    return a != b


def foreign_keys(run_config: dict, study_config: dict, own_keys=()) -> list[str]:
    """Keys whose values differ between a run's resolved configuration and the study's, other than
    the run's own factors (the paper's, the seed, ``own_keys``)."""
    run, study = flat(run_config), flat(study_config)
    skip = set(FACTOR_KEYS) | set(own_keys)
    keys = sorted((set(run) | set(study)) - skip)
    return [k for k in keys if k not in run or k not in study or _differs(run[k], study[k])]


def run_variant_keys(path) -> list[str]:
    """The model keys a run's path sets (its ``key=level`` directories)."""
    return [part.split("=", 1)[0] for part in Path(path).parts if "=" in part]


def expected_kind(path) -> str | None:
    """The kind a file's place in a results tree says it is (runs/ holds runs), or None."""
    parts = Path(path).parts
    return "simulate" if "runs" in parts[:-1] else None


def _seed_of_path(path) -> int | None:
    match = re.fullmatch(r"seed(\d+)\.nc", Path(path).name)
    return int(match.group(1)) if match else None


def check(path, study_config: dict | None = None, version: str = __version__) -> Problem | None:
    """The file's problem, or None. ``study_config``: the study's resolved model configuration, to
    tell a run made under another one (None: do not compare)."""
    return _judge(Path(path), lambda: read(path), study_config, version)


def load(path, study_config: dict | None = None, version: str = __version__):
    """(dataset, problem): the file read once, every variable into memory through xarray, and
    check's verdict on it; the dataset is None when the file is damaged. For a job that uses the
    file: one read instead of check's and then its own."""
    import xarray as xr

    loaded = {}

    def reader():
        with xr.open_dataset(path, engine="netcdf4") as ds:   # not guessed: netCDF4's own errors, as check's
            loaded["ds"] = ds.load()
        return dict(loaded["ds"].attrs), _whole(loaded["ds"].attrs, set(loaded["ds"].variables))

    problem = _judge(Path(path), reader, study_config, version)
    return (None if problem is not None and problem.kind == "damaged" else loaded.get("ds")), problem


def _judge(path: Path, reader, study_config, version) -> Problem | None:
    """check's verdict on the file ``reader`` reads: () -> (attributes, kind), raising when damaged."""
    try:
        attrs, kind = reader()
    except (OSError, RuntimeError, ValueError, KeyError, IndexError) as exc:
        text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        return Problem(path, "damaged", text if text.startswith("is not") else f"cannot be read ({text})")
    wanted = expected_kind(path)
    if wanted and kind != wanted:
        article = "an" if kind[:1] in "aeiou" else "a"
        return Problem(path, "damaged", f"is {article} {kind} file where a run ({wanted}) belongs")
    seed = _seed_of_path(path)
    if kind == "simulate" and seed is not None and int(attrs["seed"]) != seed:
        return Problem(path, "foreign", f"holds the run of seed {int(attrs['seed'])} under the name of seed {seed}")
    made = attrs.get("sftrail_version")
    if made is not None and made != version:
        return Problem(path, "foreign", f"made by sftrail {made}, this is {version}")
    if kind == "simulate" and study_config is not None:
        keys = foreign_keys(json.loads(attrs["config_json"]), study_config, run_variant_keys(path))
        if keys:
            run = flat(json.loads(attrs["config_json"]))
            study = flat(study_config)
            shown = ", ".join(f"{k} = {run.get(k, '(absent)')} (study: {study.get(k, '(absent)')})" for k in keys[:3])
            more = f" and {len(keys) - 3} more" if len(keys) > 3 else ""
            return Problem(path, "foreign", f"made under another model configuration: {shown}{more}")
    return None


# ---- sftrail check -------------------------------------------------------------------------

CLEAN, PROBLEMS, UNREADABLE = 0, 1, 2
TEMPORARY = ".*.part"   # io.atomic_file's temporaries, left by a killed job


def scan(results, study_config: dict | None) -> tuple[list[Path], list[Problem]]:
    """Every NetCDF file under ``results`` and the problems found: damaged and foreign files,
    and the temporaries a killed job left behind (never used by Snakemake: left over)."""
    root = Path(results)
    files = sorted(p for p in root.rglob("*.nc") if not p.name.startswith("."))
    problems = [p for p in (check(f, study_config) for f in files) if p is not None]
    problems += [Problem(p, "left over", "a temporary of a job that did not finish")
                 for p in sorted(root.rglob(TEMPORARY))]
    return files, problems


def orphaned(results, listing) -> list[Path]:
    """Files under ``results`` that Snakemake's --list-untracked names (paths relative to the
    workflow's directory, one a line): made by no rule of that DAG."""
    root = Path(results).resolve()
    out = []
    for line in listing.splitlines():
        path = Path(line.strip())
        if not line.strip() or path.name.startswith("."):
            continue
        full = (root.parent / path).resolve() if not path.is_absolute() else path
        # the rules' own benchmark and log records, which --list-untracked names too
        records = (root / "benchmarks", root / "logs")
        if full.is_file() and root in full.parents and not any(r in full.parents for r in records):
            out.append(full)
    return sorted(out)


def main(results, config_path=None, fix=False, out=None, untracked=None) -> int:
    """`sftrail check`: the problems, one line each, a summary, and with ``fix`` the removal of
    the damaged, foreign and left-over files (orphans, given ``untracked``, are listed and kept)."""
    import sys

    from ..config import ConfigError, load_config

    out = out or sys.stdout
    root = Path(results)
    if not root.is_dir():
        print(f"sftrail: error: {results}: not a directory of results", file=sys.stderr)
        return UNREADABLE
    model = Path(config_path) if config_path else root / "config" / "model.yaml"
    study = None
    if model.exists():
        try:
            study = load_config(model)
        except ConfigError as exc:
            print(f"sftrail: error: {model}: cannot be read as this sftrail's model configuration ({exc}); "
                  f"give the study's with --config", file=sys.stderr)
            return UNREADABLE
    try:
        files, problems = scan(root, study)
    except OSError as exc:
        print(f"sftrail: error: {results}: the tree could not be read ({exc})", file=sys.stderr)
        return UNREADABLE
    if untracked is not None:
        try:
            listing = sys.stdin.read() if untracked == "-" else Path(untracked).read_text()
        except OSError as exc:
            print(f"sftrail: error: --untracked {untracked}: cannot be read ({exc.strerror})", file=sys.stderr)
            return UNREADABLE
        from .manifest import listed_runs

        # a batch's runs are its side products, named in its manifest, not outputs Snakemake tracks
        known = {p.path.resolve() for p in problems} | listed_runs(root)
        orphans = [Problem(p, "orphaned", "no rule of the DAG makes it (snakemake --list-untracked)")
                   for p in orphaned(root, listing) if p not in known]
    else:
        orphans = []
    for problem in problems + orphans:
        print(f"{problem.path}: {problem.kind}: {problem.what}", file=out)
    counts = {kind: sum(p.kind == kind for p in problems) for kind in ("damaged", "foreign", "left over")}
    if untracked is not None:
        counts["orphaned"] = len(orphans)
    compared = "" if study is not None else " (no model configuration found: runs not compared)"
    print(f"sftrail check: {len(files)} files, " + ", ".join(f"{n} {kind}" for kind, n in counts.items())
          + compared, file=out)
    if fix and problems:
        for problem in problems:
            problem.path.unlink(missing_ok=True)
        print(f"sftrail check: removed {len(problems)} files; `snakemake --cores 2` rebuilds them", file=out)
    return PROBLEMS if problems or orphans else CLEAN
