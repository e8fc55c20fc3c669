"""Many runs in one process: a study's batch of ``sftrail simulate`` commands, each run exactly as
the command runs alone, each file written as the command writes it, one after another, so a
study pays the interpreter, the imports and the compiled code's loading once per batch instead
of once per run.

A batch is incremental by run: a run whose file is already there, whole, made by this sftrail
under the same resolved configuration (its ``config_sha256``) is kept, not run again. An
interrupted batch (a killed job, a node lost) therefore keeps every run it finished, each file
written atomically; run again, it runs only the others. What the batch did with each run, and
what each run cost, is its manifest: one line per run, written when every run is done.
"""

from __future__ import annotations

import csv
import resource
import shlex
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

from . import cli, io
from .config import ConfigError, config_hash
from .study import integrity, manifest as manifests
from .study.manifest import KEPT, RAN


@dataclass(frozen=True)
class Run:
    """One run of a batch: its file and the ``sftrail simulate`` options that make it (without ``-o``)."""
    output: str
    options: tuple[str, ...]

    def argv(self) -> list[str]:
        return ["simulate", "-o", self.output, *self.options]

    def command(self) -> str:
        return shlex.join(["sftrail", *self.argv()])


def resolve(run: Run):
    """The run's model, as ``sftrail simulate`` resolves and checks it before any work (ConfigError
    for a value, an output path or a cost it refuses). The record-rate note is left to the run
    itself, so the batch's log has it once."""
    args = cli.parser().parse_args(run.argv())
    model = cli.resolve(args)
    cli.check_simulate(args, model, note=False)
    return model


def is_current(path: str | Path, model) -> bool:
    """True when ``path`` is a whole run file of this sftrail version, of the model's seed, made
    under ``model``'s resolved configuration: the file the run would write, up to its creation
    time and the commit it was made at (as a study has always kept a run until its model changed)."""
    import netCDF4

    if not Path(path).is_file() or integrity.check(path) is not None:   # whole, a run, this version
        return False
    with netCDF4.Dataset(path) as ds:
        attrs = {name: ds.getncattr(name) for name in ("config_sha256", "seed")}
    return attrs["config_sha256"] == config_hash(model.config) and int(attrs["seed"]) == model.run.seed


def remove_temporaries(path: str | Path, before: float) -> None:
    """The temporaries of ``path`` a killed earlier attempt left beside it (io.atomic_file's
    ``.<name>.*.part``, last written before ``before``, a time.time()): not one another
    process is writing now."""
    path = Path(path)
    for tmp in path.parent.glob(f".{path.name}.*.part"):
        try:
            if tmp.stat().st_mtime < before:
                tmp.unlink()
        except FileNotFoundError:
            pass


def release_memory() -> None:
    """Hand what the last run freed back to the system before the next one (a cyclic
    collection, then glibc's malloc_trim where there is one): a batch's peak stays one run's."""
    import ctypes
    import gc

    gc.collect()
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass


def max_rss_mb() -> float:
    """The process's peak resident memory so far, MB (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def run_batch(runs: Sequence[Run], manifest: str | Path, log: Callable[[str], None] = print) -> int:
    """Run ``runs`` one after another in this process and write ``manifest`` (TSV, one line per
    run: kept or ran, wall and CPU seconds, the process's peak memory after it, MB). Every run's
    configuration is resolved and checked first (sftrail.cli.check_simulate): a value, path or
    cost a run refuses stops the batch before any work. The exit code of the first run that
    fails is returned, the runs before it kept, the later ones not tried, and the manifest not
    written (so the workflow runs the batch again, and it runs only what is missing)."""
    models = []
    for run in runs:
        try:
            models.append(resolve(run))
        except ConfigError as exc:
            log(f"sftrail: error: {run.output}: {exc}")
            return cli.EXIT_USAGE
    rows: list[dict] = []
    began = time.time()
    for k, (run, model) in enumerate(zip(runs, models), start=1):
        started, cpu = time.perf_counter(), time.process_time()
        if is_current(run.output, model):
            status = KEPT
            log(f"[{k}/{len(runs)}] {run.output}: kept (whole, same configuration)")
        else:
            status = RAN
            remove_temporaries(run.output, began)
            log(f"[{k}/{len(runs)}] {run.command()}")
            code = cli.main(run.argv())
            release_memory()
            if code != 0:
                log(f"sftrail: error: {run.output}: the run failed (exit code {code}); the batch's "
                    f"{len(rows)} runs before it are kept")
                return code
        rows.append({"run": run.output, "seed": model.run.seed, "status": status,
                     "wall_time_s": f"{time.perf_counter() - started:.3f}",
                     "cpu_time_s": f"{time.process_time() - cpu:.3f}", "max_rss_mb": f"{max_rss_mb():.1f}",
                     "config_sha256": config_hash(model.config), **manifests.file_stamp(run.output)})
    write_manifest(rows, manifest)
    ran = sum(row["status"] == RAN for row in rows)
    log(f"batch: {ran} runs ran, {len(rows) - ran} kept; manifest {manifest}")
    return 0


def write_manifest(rows: Sequence[dict], path: str | Path) -> None:
    """The manifest (sftrail.study.manifest), written atomically: there only when the batch is done."""
    with io.atomic_file(path) as tmp, open(tmp, "w", newline="") as handle:
        writer = csv.DictWriter(handle, manifests.COLUMNS, delimiter=manifests.DELIMITER, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
