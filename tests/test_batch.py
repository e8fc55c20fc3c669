"""Many runs per process (sftrail.batch): a batch's files are the files each run makes in a
process of its own, bit for bit; a batch keeps what it already made under the same
configuration and runs the rest; a bad run stops it before any work; through the real
Snakemake, a batch killed part-way resumes with only the runs it had not finished, and a new
factor level or seed runs only its own runs."""

import os
import signal
import subprocess
import sys
import time

import netCDF4
import numpy as np
import pytest

from conftest import copy_workflow, planned, quick_args, run_cli, snakemake
from sftrail import batch
from sftrail.study import manifest

# attributes that say when and how long, not what: the only ones two makings of a run may differ in
WHEN = {"created", "wall_time_s"}


def attributes(item, skip=()):
    return {k: repr(np.asarray(item.getncattr(k)).tolist()) for k in item.ncattrs() if k not in skip}  # NaN == NaN


def same_file(a, b):
    """Every variable (values, dtype, attributes) and every global attribute but WHEN equal."""
    with netCDF4.Dataset(a) as x, netCDF4.Dataset(b) as y:
        assert set(x.variables) == set(y.variables), (a, b)
        assert attributes(x, WHEN) == attributes(y, WHEN)
        for name, var in x.variables.items():
            other = y.variables[name]
            assert var.dtype == other.dtype and var.dimensions == other.dimensions, name
            assert attributes(var) == attributes(other), name
            np.testing.assert_array_equal(var[:], other[:], err_msg=name)


# three different runs in one process: a vertical one, a lateral one between, the vertical
# model again with another seed (no state of one run may reach the next)
RUNS = [
    ("a.nc", ["--seed", "1", "--speed", "250"]),
    ("lateral.nc", ["--seed", "2", "--lateral", "--sea", "rough"]),
    ("b.nc", ["--seed", "3", "--heading", "60"]),
]


def batch_of(directory, runs=RUNS, extra=()):
    return [batch.Run(str(directory / name), tuple(quick_args() + list(extra) + options)) for name, options in runs]


def run_in_one_process(runs, manifest_path):
    """The batch in a fresh interpreter, as the workflow's job runs it."""
    spec = [[r.output, *r.options] for r in runs]
    code = ("import sys, json; from sftrail.batch import Run, run_batch; "
            "sys.exit(run_batch([Run(o, tuple(a)) for o, *a in json.loads(sys.argv[1])], sys.argv[2]))")
    import json

    return subprocess.run([sys.executable, "-c", code, json.dumps(spec), str(manifest_path)], capture_output=True,
                          text=True)


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """The batch in one process, and each of its runs by `sftrail simulate` in a process of its own."""
    root = tmp_path_factory.mktemp("batch")
    (root / "batch").mkdir()
    (root / "single").mkdir()
    proc = run_in_one_process(batch_of(root / "batch"), root / "batch" / "manifest.tsv")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for run in batch_of(root / "single"):
        run_cli(*run.argv(), "-q", check=True)
    return root


def test_a_batchs_files_are_those_of_runs_in_their_own_processes(made):
    for name, _ in RUNS:
        same_file(made / "batch" / name, made / "single" / name)


def test_the_manifest_records_each_run_and_what_it_cost(made):
    rows = manifest.read(made / "batch" / "manifest.tsv")
    assert [r["run"] for r in rows] == [str(made / "batch" / name) for name, _ in RUNS]
    assert [r["status"] for r in rows] == [manifest.RAN] * 3
    assert [int(r["seed"]) for r in rows] == [1, 2, 3]
    for row in rows:
        with netCDF4.Dataset(row["run"]) as ds:
            assert ds.getncattr("config_sha256") == row["config_sha256"]
            # the run's own wall time (the file's) within the manifest's, which adds the write
            assert 0 < float(ds.getncattr("wall_time_s")) <= float(row["wall_time_s"])
        assert float(row["cpu_time_s"]) > 0 and float(row["max_rss_mb"]) > 50


def test_a_batch_run_again_keeps_its_runs_and_runs_a_changed_one(made, tmp_path):
    work = tmp_path / "again"
    work.mkdir()
    for name, _ in RUNS:
        (work / name).write_bytes((made / "batch" / name).read_bytes())
    before = {name: (work / name).stat().st_mtime_ns for name, _ in RUNS}
    changed = [RUNS[0], (RUNS[1][0], RUNS[1][1] + ["--set", "tunnel.damping_ratio=0.03"]), RUNS[2]]
    proc = run_in_one_process(batch_of(work, changed), work / "manifest.tsv")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = manifest.read(work / "manifest.tsv")
    assert [r["status"] for r in rows] == [manifest.KEPT, manifest.RAN, manifest.KEPT]
    assert (work / "a.nc").stat().st_mtime_ns == before["a.nc"]
    assert (work / "b.nc").stat().st_mtime_ns == before["b.nc"]
    with netCDF4.Dataset(work / "lateral.nc") as ds:
        assert '"damping_ratio": 0.03' in ds.getncattr("config_json")


def test_a_damaged_file_in_a_batch_is_run_again(made, tmp_path):
    work = tmp_path / "damaged"
    work.mkdir()
    data = (made / "batch" / "a.nc").read_bytes()
    (work / "a.nc").write_bytes(data[: len(data) // 2])
    runs = batch_of(work, RUNS[:1])
    proc = run_in_one_process(runs, work / "manifest.tsv")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert manifest.read(work / "manifest.tsv")[0]["status"] == manifest.RAN
    same_file(work / "a.nc", made / "single" / "a.nc")


def test_a_bad_run_stops_the_batch_before_any_work(tmp_path):
    runs = batch_of(tmp_path, [RUNS[0], ("bad.nc", ["--seed", "4", "--set", "tunnel.damping_ratio=-1"])])
    proc = run_in_one_process(runs, tmp_path / "manifest.tsv")
    assert proc.returncode == 2
    assert "tunnel.damping_ratio" in proc.stdout + proc.stderr and str(tmp_path / "bad.nc") in proc.stdout
    assert list(tmp_path.iterdir()) == []


# ---- through the real Snakemake --------------------------------------------------------------

ONE_CASE = {"sea": ["operational"], "heading": [90], "speed": [200], "mooring_spacing": [50], "depth": [60]}
CASE_DIR = "results/runs/operational/h90_v200_m50_d60"


def study(seeds, per_job, **levels):
    return {"study": {"seeds": seeds, "runs_per_job": per_job, "sets": {"one": {**ONE_CASE, **levels}}}}


def manifests(work):
    return {p.name: manifest.read(p) for p in (work / CASE_DIR).glob("seeds*.tsv")}


def test_a_killed_batch_resumes_with_only_the_runs_it_had_not_finished(tmp_path):
    work = copy_workflow(tmp_path)
    extra = study(6, 6)
    snakemake(work, "results/config/compiled.json", "results/config/model.yaml", extra=extra)
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", "results/aggregate/one.nc",
           "--configfile", "config/quick.yaml", "extra.yaml"]
    proc = subprocess.Popen(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    runs = work / CASE_DIR
    deadline = time.time() + 300
    while time.time() < deadline and len(list(runs.glob("seed*.nc"))) < 2:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)   # Snakemake and the batch it started
    proc.wait()
    finished = {p.name: p.stat().st_mtime_ns for p in runs.glob("seed*.nc")}
    assert 2 <= len(finished) < 6, "the batch was not interrupted part-way"
    assert not manifests(work), "a killed batch has no manifest"
    snakemake(work, "--unlock", extra=extra)
    snakemake(work, "--rerun-incomplete", "results/aggregate/one.nc", extra=extra)
    (rows,) = manifests(work).values()
    kept = {os.path.basename(r["run"]) for r in rows if r["status"] == manifest.KEPT}
    assert kept == set(finished)
    assert len(rows) == 6 and sum(r["status"] == manifest.RAN for r in rows) == 6 - len(finished)
    assert {p.name: p.stat().st_mtime_ns for p in runs.glob("seed*.nc") if p.name in finished} == finished
    assert not list(runs.glob(".*.part"))


def test_a_new_level_or_seed_runs_only_its_own_runs(tmp_path):
    work = copy_workflow(tmp_path)
    snakemake(work, "results/aggregate/one.nc", extra=study(2, 2))
    # a new speed: one batch, of the new case, planned; nothing of the old case
    jobs = planned(snakemake(work, "-n", "results/aggregate/one.nc", extra=study(2, 2, speed=[200, 250])))
    assert jobs == {"simulate_batch": 1, "aggregate": 1}
    # a third seed: the case's batch grows; it runs the new seed and keeps the two it had
    snakemake(work, "results/aggregate/one.nc", extra=study(3, 2))
    rows = manifests(work)["seeds2-2.tsv"]
    assert [(os.path.basename(r["run"]), r["status"]) for r in rows] == [("seed2.nc", manifest.RAN)]
    snakemake(work, "results/aggregate/one.nc", extra=study(3, 3))
    rows = manifests(work)["seeds0-2.tsv"]
    assert [r["status"] for r in rows] == [manifest.KEPT] * 3
    # a model value the runs depend on: every run again, in its batch
    snakemake(work, "results/aggregate/one.nc", extra={**study(3, 3), "tunnel": {"damping_ratio": 0.03}})
    assert [r["status"] for r in manifests(work)["seeds0-2.tsv"]] == [manifest.RAN] * 3
