"""A batch's manifest (sftrail.batch): one line per run of the batch, what it did with the run
(kept or ran), what the run cost, and the size and modification time its file had when the batch
ended; read back here, by the workflow (which runs changed or went since) and by the checks of a
results tree."""

from __future__ import annotations

import csv
import os
from pathlib import Path

COLUMNS = ("run", "seed", "status", "wall_time_s", "cpu_time_s", "max_rss_mb", "config_sha256", "size_bytes",
           "mtime_ns")
KEPT, RAN = "kept", "ran"
DELIMITER = "\t"


def read(path: str | Path) -> list[dict]:
    """The rows of a batch's manifest (strings, as written)."""
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle, delimiter=DELIMITER))


def file_stamp(path: str | Path) -> dict:
    """The size and modification time of a run file, as a manifest records them."""
    stat = os.stat(path)
    return {"size_bytes": str(stat.st_size), "mtime_ns": str(stat.st_mtime_ns)}


def changed_runs(path: str | Path) -> tuple[list[str], list[str]]:
    """The runs of the manifest ``path`` whose file has gone, and those whose file is not the one
    the batch left (another size or modification time: replaced, damaged, made again by hand);
    ([], []) when the manifest cannot be read (the batch reruns anyway when it is not whole)."""
    try:
        rows = read(path)
    except (OSError, csv.Error, UnicodeDecodeError):
        return [], []
    gone, changed = [], []
    for row in rows:
        try:
            stamp = file_stamp(row["run"])
        except FileNotFoundError:
            gone.append(row["run"])
            continue
        if stamp != {k: row.get(k) for k in ("size_bytes", "mtime_ns")}:
            changed.append(row["run"])
    return gone, changed


def listed_runs(root: str | Path) -> set[Path]:
    """Every run file the batch manifests under ``root`` name (resolved paths; a manifest's paths
    are relative to the workflow directory, ``root``'s parent): files a rule of the workflow made."""
    root = Path(root).resolve()
    out = set()
    for path in root.rglob("*.tsv"):
        if root / "benchmarks" in path.parents:
            continue
        try:
            rows = read(path)
        except (OSError, csv.Error, UnicodeDecodeError):
            continue
        for row in rows:
            run = row.get("run")
            if run:
                out.add(Path(run) if os.path.isabs(run) else (root.parent / run).resolve())
    return out
