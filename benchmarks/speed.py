"""Benchmark: the fixed and the per-step cost of a run, a design chart, and the reference/fast ratio,
this tree against a baseline tree side by side (issue "the paper's whole study in minutes").

    git worktree add /tmp/baseline <commit>                  # e.g. the previous main
    python benchmarks/speed.py --baseline /tmp/baseline/src  # every target, 10 pairs of default runs
    python benchmarks/speed.py --baseline /tmp/baseline/src --only run --repeat 30
    python benchmarks/speed.py --only short                  # this tree alone

Every figure is a whole process (``python -m sftrail ...``), the two trees' commands alternating
(A B A B ...) so that a drift of the machine's speed moves both; medians and the median of the
pair ratios are reported, with the peak memory of each process (os.wait4). In-process phases
(imports; numba's loading of the cached compiled code, i.e. the time spent in its dispatcher on
first calls; the passage loop) come from ``--phases`` runs of this script in a child process.
The outputs of the two trees are compared variable by variable (largest difference relative to
the variable's largest magnitude): the speed must not come from different results.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import netCDF4
import numpy as np

from _measure import measure

SHORT = ["--length", "300", "--pre-run", "60", "--speed", "250", "--mooring-spacing", "50"]
DESIGN = ["design", "--sea", "operational", "--depth", "50", "--heading", "90", "--spacings", "10:250:10",
          "--periods", "3:14:0.5", "--limit", "0.01"]


def command(tree: str | None, args: list[str], out: Path) -> list[str]:
    """``python -m sftrail ARGS -o OUT -q`` with ``tree`` (a src directory) first on the path."""
    env = ["env", f"PYTHONPATH={tree}"] if tree else []
    return [*env, sys.executable, "-m", "sftrail", *args, "-o", str(out), "-q"]


def side_by_side(label, args, new_out, old_out, baseline, repeat):
    """Alternate this tree's and the baseline's command; medians, pair ratios, peaks."""
    new, old = [], []
    for _ in range(repeat):
        new.append(measure(command(None, args, new_out)))
        if baseline:
            old.append(measure(command(baseline, args, old_out)))
    row = {"target": label, "new_s": statistics.median(w for w, _ in new), "new_peak_mb": max(m for _, m in new),
           "new_spread_s": [round(min(w for w, _ in new), 3), round(max(w for w, _ in new), 3)]}
    if baseline:
        row.update(old_s=statistics.median(w for w, _ in old), old_peak_mb=max(m for _, m in old),
                   ratio=statistics.median(a[0] / b[0] for a, b in zip(new, old)))
    return row


def difference(a: Path, b: Path) -> dict:
    """Largest difference per kind of variable, relative to the variable's largest magnitude."""
    worst = {"records": 0.0, "scalars": 0.0}
    with netCDF4.Dataset(a) as x, netCDF4.Dataset(b) as y:
        for name, var in x.variables.items():
            if name not in y.variables or var.dtype.kind != "f":
                continue
            u, v = np.asarray(var[:], dtype=float), np.asarray(y[name][:], dtype=float)
            if u.shape != v.shape or not u.size:
                continue
            scale = np.nanmax(np.abs(u))
            if scale > 0:
                kind = "records" if "time" in var.dimensions else "scalars"
                worst[kind] = max(worst[kind], float(np.nanmax(np.abs(u - v)) / scale))
    return worst


def phases(args: list[str]) -> None:
    """In this process: imports, numba's first-call dispatch (loading the cache), the run."""
    started = time.perf_counter()
    import netCDF4  # noqa: F401  (the writer's library, imported by the CLI's path too)
    from numba.core import dispatcher

    from sftrail import cli, outputs  # noqa: F401
    imported = time.perf_counter()
    spent = [0.0]
    original = dispatcher.Dispatcher._compile_for_args

    def timed(self, *a, **k):
        t = time.perf_counter()
        try:
            return original(self, *a, **k)
        finally:
            spent[0] += time.perf_counter() - t

    dispatcher.Dispatcher._compile_for_args = timed
    code = cli.main(args)
    done = time.perf_counter()
    print(json.dumps({"imports_s": imported - started, "loading_compiled_s": spent[0],
                      "run_s": done - imported, "exit": code}))


def phase_row(tree, args, out, repeat):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in (tree, str(Path(__file__).parent)) if p))
    rows = []
    for _ in range(repeat):
        proc = subprocess.run([sys.executable, __file__, "--phases", "--", *args, "-o", str(out), "-q"],
                              capture_output=True, text=True, env=env, check=True)
        rows.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    return {k: statistics.median(r[k] for r in rows) for k in ("imports_s", "loading_compiled_s", "run_s")}


def main() -> int:
    if "--phases" in sys.argv:
        phases(sys.argv[sys.argv.index("--") + 1:])
        return 0
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--baseline", help="src directory of the tree to compare with (e.g. a worktree of the old main)")
    p.add_argument("--only", nargs="+", choices=["run", "phases", "short", "design"],
                   default=["run", "phases", "short", "design"])
    p.add_argument("--repeat", type=int, default=10, help="pairs of default runs (default 10)")
    p.add_argument("--json", help="write the rows here as JSON too")
    a = p.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="sftrail-speed-"))
    rows = []
    print(f"# {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}")
    if "run" in a.only:
        row = side_by_side("default run", ["simulate"], tmp / "new.nc", tmp / "old.nc", a.baseline, a.repeat)
        if a.baseline:
            row["difference"] = difference(tmp / "old.nc", tmp / "new.nc")
        rows.append(row)
    if "phases" in a.only:
        for label, tree in (("new", None), ("old", a.baseline)):
            if label == "old" and not tree:
                continue
            rows.append({"target": f"default run, phases ({label})",
                         **phase_row(tree, ["simulate"], tmp / f"phases_{label}.nc", 3)})
    if "short" in a.only:
        for label, tree in (("new", None), ("old", a.baseline)):
            if label == "old" and not tree:
                continue
            fast = statistics.median(measure(command(tree, ["simulate", *SHORT], tmp / f"sf_{label}.nc"))[0]
                                     for _ in range(3))
            ref_wall, ref_peak = measure(command(tree, ["simulate", *SHORT, "--solver", "reference"],
                                                 tmp / f"sr_{label}.nc"))
            inproc = phase_row(tree, ["simulate", *SHORT], tmp / f"sp_{label}.nc", 3)
            passage = inproc["run_s"] - inproc["loading_compiled_s"]
            rows.append({"target": f"short case reference / fast ({label})", "reference_s": ref_wall,
                         "reference_peak_mb": ref_peak, "fast_s": fast, "ratio_whole_process": ref_wall / fast,
                         "fast_run_without_imports_and_loading_s": passage,
                         "ratio_without_fixed_cost": ref_wall / passage})
    if "design" in a.only:
        row = side_by_side("design chart 25 x 24", DESIGN, tmp / "dn.nc", tmp / "do.nc", a.baseline, 1)
        if a.baseline:
            with netCDF4.Dataset(tmp / "do.nc") as x, netCDF4.Dataset(tmp / "dn.nc") as y:
                u, v = x["displacement_std"][:], y["displacement_std"][:]
                row["displacement_std_difference"] = float(np.max(np.abs(u - v) / np.abs(u)))
                row["largest_safe_spacing_equal"] = bool(np.array_equal(x["largest_safe_spacing"][:],
                                                                        y["largest_safe_spacing"][:], equal_nan=True))
        rows.append(row)
    for row in rows:
        print(json.dumps({k: (float(f"{v:.4g}") if isinstance(v, float) else v) for k, v in row.items()}))
    if a.json:
        Path(a.json).write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
