"""Benchmark: ``snakemake --cores 2`` from an empty ``results/`` in fresh clones, this commit against
a baseline commit, one after the other in one invocation.

    python benchmarks/workflow.py --baseline f734027            # the default target (every figure)
    python benchmarks/workflow.py --baseline f734027 --configfile config/quick.yaml
    python benchmarks/workflow.py                                # this commit alone

Each clone's own sources are first on the path of Snakemake and of every job it starts
(PYTHONPATH), so each study runs its own sftrail, and compiles its own numba cache as a fresh
installation does (the compilation is part of the time; the installation is not). Reported: the
wall time of the whole ``snakemake`` call, and from the study's own ``results/benchmarks/`` the
jobs per rule with their median and summed seconds, which say where the time went.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def clone(commit: str, where: Path) -> Path:
    subprocess.run(["git", "clone", "-q", str(ROOT), str(where)], check=True)
    subprocess.run(["git", "-C", str(where), "checkout", "-q", commit], check=True)
    return where


def study(tree: Path, cores: int, extra: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    started = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(cores), *extra], cwd=tree, env=env,
                          capture_output=True, text=True)
    wall = time.perf_counter() - started
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake failed in {tree}:\n{proc.stderr[-4000:]}")
    per_rule = defaultdict(list)
    for tsv in (tree / "results" / "benchmarks").rglob("*.tsv"):
        rule = tsv.relative_to(tree / "results" / "benchmarks").parts[0].removesuffix(".tsv")
        with tsv.open() as handle:
            for row in csv.DictReader(handle, delimiter="\t"):
                per_rule[rule].append(float(row["s"]))
    return {"wall_s": round(wall, 1),
            "rules": {rule: {"jobs": len(s), "median_s": round(statistics.median(s), 2), "sum_s": round(sum(s), 1)}
                      for rule, s in sorted(per_rule.items())}}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--baseline", help="commit to compare with (run first)")
    p.add_argument("--commit", default="HEAD", help="commit to measure (default HEAD)")
    p.add_argument("--cores", type=int, default=2)
    p.add_argument("--configfile", help="a study config over the default (e.g. config/quick.yaml)")
    p.add_argument("--target", nargs="*", default=[], help="Snakemake targets (default: the default target)")
    p.add_argument("--json", help="write the results here as JSON too")
    a = p.parse_args()
    extra = [*a.target, *(["--configfile", a.configfile] if a.configfile else [])]
    base = Path(tempfile.mkdtemp(prefix="sftrail-workflow-"))
    out = {}
    for label, commit in (("baseline", a.baseline), ("this", a.commit)):
        if commit is None:
            continue
        tree = clone(commit, base / label)
        out[label] = {"commit": subprocess.run(["git", "-C", str(tree), "rev-parse", "--short", "HEAD"],
                                               capture_output=True, text=True).stdout.strip(),
                      **study(tree, a.cores, extra)}
        print(json.dumps({label: out[label]}), flush=True)
    if "baseline" in out and "this" in out:
        print(json.dumps({"ratio_wall": round(out["this"]["wall_s"] / out["baseline"]["wall_s"], 3)}))
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
