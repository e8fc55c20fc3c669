"""Benchmark: ``snakemake --cores 2`` from an empty ``results/`` in fresh clones, this commit against
a baseline commit, one after the other in one invocation.

    python benchmarks/workflow.py --baseline 5808970            # the default target (every figure)
    python benchmarks/workflow.py --baseline 5808970 --configfile config/quick.yaml
    python benchmarks/workflow.py --baseline 5808970 --configfile benchmarks/car3d.yaml \
        --target results/aggregate/car3d.nc                     # 3-D runs (the derailment model)
    python benchmarks/workflow.py --baseline 5808970 --baseline-configfile benchmarks/paper-default.yaml \
        --configfile config/seeds-48.yaml --target paper         # 48 seeds against main's 12
    python benchmarks/workflow.py                                # this commit alone

Each clone's own sources are first on the path of Snakemake and of every job it starts
(PYTHONPATH), so each study runs its own sftrail, and compiles its own numba cache as a fresh
installation does (the compilation is part of the time; the installation is not). Reported, for
each commit:

- ``wall_s``: the whole ``snakemake`` call;
- ``cpu_s``: the CPU time of Snakemake and of everything it started, waited for (getrusage of
  the children); ``snakemake_cpu_s``: Snakemake's own process alone (its getrusage at exit);
  ``jobs_cpu_s``: the jobs' own, summed from the study's ``results/benchmarks/``; what is
  neither (``outside_jobs_cpu_s``, its share of ``cpu_s``): Snakemake's process and each job's
  start-up that Snakemake's benchmark does not see;
- ``runs``: the run files, the summed job seconds of the rules that make them, and the summed
  ``wall_time_s`` each run records of itself in its file (its set-up, step loop and indices in
  the process): their ratio and the fixed cost per run, ``(job s - in-process s) / runs``;
  the largest peak memory of those jobs;
- per rule: jobs, median and summed seconds, largest peak memory (MB).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import resource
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


# Snakemake in a process that writes its own CPU time when it exits (after its jobs)
SNAKEMAKE = ("import atexit, json, resource, sys\n"
             "out = sys.argv.pop(1)\n"
             "def own():\n"
             "    u = resource.getrusage(resource.RUSAGE_SELF)\n"
             "    open(out, 'w').write(json.dumps(u.ru_utime + u.ru_stime))\n"
             "atexit.register(own)\n"
             "sys.argv[0] = 'snakemake'\n"
             "from snakemake.cli import main\n"
             "main()\n")

RUN_RULES = ("runs",)   # results/benchmarks/runs/...: the jobs that make the study's run files


def number(text: str) -> float:
    """A field of Snakemake's benchmark record; "NA" (a job done before its first sample) as 0."""
    return 0.0 if text == "NA" else float(text)


def run_files(tree: Path) -> list[Path]:
    return sorted(p for p in (tree / "results" / "runs").rglob("*.nc") if not p.name.startswith("."))


def in_process_seconds(paths) -> float:
    """The runs' own time in their process, as each run file records it (wall_time_s)."""
    import netCDF4

    total = 0.0
    for path in paths:
        with netCDF4.Dataset(path) as ds:
            total += float(ds.getncattr("wall_time_s"))
    return total


def study(tree: Path, cores: int, extra: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    own = tree / "snakemake-cpu.json"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", SNAKEMAKE, str(own), "--cores", str(cores), *extra], cwd=tree,
                          env=env, capture_output=True, text=True)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake failed in {tree}:\n{proc.stderr[-4000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    per_rule = defaultdict(list)
    for tsv in (tree / "results" / "benchmarks").rglob("*.tsv"):
        parts = tsv.relative_to(tree / "results" / "benchmarks").parts
        rule = parts[0].removesuffix(".tsv")
        with tsv.open() as handle:
            for row in csv.DictReader(handle, delimiter="\t"):
                per_rule[rule].append((number(row["s"]), number(row["cpu_time"]), number(row["max_rss"])))
    jobs_cpu = sum(r[1] for rows in per_rule.values() for r in rows)
    runs = run_files(tree)
    run_jobs = [r for rule in RUN_RULES for r in per_rule.get(rule, [])]
    job_s = sum(r[0] for r in run_jobs)
    inside = in_process_seconds(runs)
    snakemake_cpu = float(json.loads(own.read_text()))
    return {"wall_s": round(wall, 1), "cpu_s": round(cpu, 1), "snakemake_cpu_s": round(snakemake_cpu, 1),
            "jobs_cpu_s": round(jobs_cpu, 1), "outside_jobs_cpu_s": round(cpu - jobs_cpu, 1),
            "outside_jobs_share": round((cpu - jobs_cpu) / cpu, 3) if cpu else None,
            "jobs": sum(len(rows) for rows in per_rule.values()),
            "runs": {"files": len(runs), "jobs": len(run_jobs), "job_s": round(job_s, 1),
                     "in_process_s": round(inside, 1), "ratio": round(job_s / inside, 3) if inside else None,
                     "fixed_s_per_run": round((job_s - inside) / len(runs), 3) if runs else None,
                     "max_rss_mb": round(max((r[2] for r in run_jobs), default=0.0), 1)},
            "rules": {rule: {"jobs": len(rows), "median_s": round(statistics.median(r[0] for r in rows), 2),
                             "sum_s": round(sum(r[0] for r in rows), 1),
                             "max_rss_mb": round(max(r[2] for r in rows), 1)}
                      for rule, rows in sorted(per_rule.items())}}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--baseline", help="commit to compare with (run first)")
    p.add_argument("--commit", default="HEAD", help="commit to measure (default HEAD)")
    p.add_argument("--cores", type=int, default=2)
    p.add_argument("--configfile", nargs="*", default=[], help="study configs over the default (e.g. config/quick.yaml)")
    p.add_argument("--baseline-configfile", nargs="*", default=None,
                   help="the baseline's study configs, when they differ (default: --configfile's)")
    p.add_argument("--target", nargs="*", default=[], help="Snakemake targets (default: the default target)")
    p.add_argument("--json", help="write the results here as JSON too")
    a = p.parse_args()
    # config files of this checkout, absolute: the same study in both clones (a baseline may lack them)
    def arguments(files):
        configs = [str(Path(c).resolve()) for c in files]
        return [*a.target, *(["--configfile", *configs] if configs else [])]

    extra = {"this": arguments(a.configfile),
             "baseline": arguments(a.configfile if a.baseline_configfile is None else a.baseline_configfile)}
    base = Path(tempfile.mkdtemp(prefix="sftrail-workflow-"))
    out = {}
    for label, commit in (("baseline", a.baseline), ("this", a.commit)):
        if commit is None:
            continue
        tree = clone(commit, base / label)
        out[label] = {"commit": subprocess.run(["git", "-C", str(tree), "rev-parse", "--short", "HEAD"],
                                               capture_output=True, text=True).stdout.strip(),
                      "configfile": extra[label][len(a.target) + 1:], **study(tree, a.cores, extra[label])}
        print(json.dumps({label: out[label]}), flush=True)
    if "baseline" in out and "this" in out:
        this, baseline = out["this"], out["baseline"]
        print(json.dumps({"ratio_wall": round(this["wall_s"] / baseline["wall_s"], 3),
                          "ratio_cpu": round(this["cpu_s"] / baseline["cpu_s"], 3),
                          "ratio_run_peak_memory": round(this["runs"]["max_rss_mb"] / baseline["runs"]["max_rss_mb"], 3)
                          if baseline["runs"]["max_rss_mb"] else None}))
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
