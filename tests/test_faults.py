"""Faults on a real study (issue: results you can trust after a bad day): run files damaged on
disk or made elsewhere, a full disk during a run and during an aggregate. Each is tried on a
tiny study (two runs and their aggregate) and must end in a one-line message naming the file
and the way back, with `sftrail check --fix` and Snakemake rebuilding exactly what was lost."""

import json
import os
import shutil
import subprocess

import netCDF4
import pytest
import xarray as xr

from conftest import copy_workflow, planned, run_cli, snakemake
from sftrail.study import manifest

TINY = {"sea": ["operational"], "heading": [90], "speed": [200], "mooring_spacing": [50], "depth": [60]}
EXTRA = {"study": {"sets": {"tiny": TINY}}}
TARGET = "results/aggregate/tiny.nc"
RUN = "results/runs/operational/h90_v200_m50_d60/seed1.nc"


pytestmark = pytest.mark.xdist_group("faults")   # the tiny study once


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """The tiny study, built once; each test works on a copy of it."""
    work = copy_workflow(tmp_path_factory.mktemp("tiny"))
    snakemake(work, TARGET, extra=EXTRA)
    return work


@pytest.fixture
def study(finished, tmp_path):
    work = tmp_path / "study"
    shutil.copytree(finished, work, symlinks=True)
    return work


def truncate(path, work):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def zero_a_block(path, work):
    size = path.stat().st_size
    with open(path, "r+b") as handle:
        handle.seek(size // 2)
        handle.write(b"\0" * 4096)


def replace_by_another_netcdf(path, work):
    shutil.copy(work / TARGET, path)   # a whole NetCDF file, but an aggregate, not a run


def older_version(path, work):
    with netCDF4.Dataset(path, "a") as ds:
        ds.setncattr("sftrail_version", "0.0.9")


def other_configuration(path, work):
    """The run of the same case and seed made under another drag coefficient (a colleague's)."""
    run_cli("simulate", "-o", str(path), "-q", "--config", str(work / "results/config/model.yaml"),
            "--sea", "operational", "--heading", "90", "--speed", "200", "--mooring-spacing", "50",
            "--depth", "60", "--seed", "1", "--set", "hydrodynamics.drag_coefficient=1.0", check=True)


@pytest.mark.parametrize("fault, kind, what", [
    (truncate, "damaged", "cannot be read"),
    (zero_a_block, "damaged", "cannot be read"),
    (replace_by_another_netcdf, "damaged", "is an aggregate file where a run (simulate) belongs"),
    (older_version, "foreign", "made by sftrail 0.0.9"),
    (other_configuration, "foreign", "hydrodynamics.drag_coefficient = 1.0 (study: 0.55)"),
])
def test_a_bad_run_file_is_named_and_check_fix_rebuilds_exactly_it(study, fault, kind, what):
    run = study / RUN
    fault(run, study)
    proc = snakemake(study, TARGET, check=False, extra=EXTRA)
    assert proc.returncode != 0
    errors = [line for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("sftrail: error:")]
    assert len(errors) == 1, proc.stderr[-3000:]
    assert errors[0].startswith(f"sftrail: error: {RUN}: {kind}: ") and what in errors[0], errors[0]
    assert f"rm '{RUN}' && snakemake --cores 2" in errors[0]
    assert not (study / TARGET).exists()

    found = run_cli("check", str(study / "results"))
    assert found.returncode == 1
    assert f"{run}: {kind}: " in found.stdout and f"1 {kind}" in found.stdout
    fixed = run_cli("check", str(study / "results"), "--fix")
    assert fixed.returncode == 1 and not run.exists()
    # the batch that made it is no longer finished: it runs again, makes that run and keeps the other
    assert planned(snakemake(study, "-n", TARGET, extra=EXTRA)) == {"simulate_batch": 1, "aggregate": 1}
    snakemake(study, TARGET, extra=EXTRA)
    (batch,) = (study / RUN).parent.glob("seeds*.tsv")
    assert {(os.path.basename(r["run"]), r["status"]) for r in manifest.read(batch)} == \
        {("seed0.nc", manifest.KEPT), ("seed1.nc", manifest.RAN)}
    assert run_cli("check", str(study / "results")).returncode == 0


def test_foreign_runs_are_aggregated_when_the_study_allows_it_and_recorded(study):
    other_configuration(study / RUN, study)
    allow = {"study": {**EXTRA["study"], "allow_foreign_runs": True}}
    snakemake(study, TARGET, extra=allow)
    with xr.open_dataset(study / TARGET) as ds:
        by_run = json.loads(ds.attrs["config_sha256_by_run_json"])
        assert len(set(by_run.values())) == 2 and len(ds.attrs["config_sha256_of_runs"]) == 2


def test_check_lists_orphans_from_snakemakes_untracked_files_and_keeps_them(study):
    """A figure no rule of the DAG makes any more: orphaned (from `snakemake --list-untracked`),
    listed, not removed by --fix; the study's own files are not."""
    stray = study / "results/figures/old.png"
    stray.parent.mkdir(parents=True, exist_ok=True)
    stray.write_bytes(b"an old figure")
    listing = snakemake(study, "--list-untracked", TARGET, extra=EXTRA).stdout
    (study / "untracked.txt").write_text(listing)
    found = run_cli("check", str(study / "results"), "--untracked", str(study / "untracked.txt"), "--fix")
    assert found.returncode == 1
    orphans = [line for line in found.stdout.splitlines() if ": orphaned: " in line]
    assert orphans == [f"{stray}: orphaned: no rule of the DAG makes it (snakemake --list-untracked)"], found.stdout
    assert stray.exists() and "1 orphaned" in found.stdout


def test_check_tells_a_clean_tree_from_an_unreadable_one(study, tmp_path):
    clean = run_cli("check", str(study / "results"))
    assert clean.returncode == 0 and "0 damaged, 0 foreign, 0 left over" in clean.stdout
    assert run_cli("check", str(tmp_path / "nowhere")).returncode == 2
    (study / "results/runs/operational/.seed7.nc.abc.part").write_bytes(b"half a file")
    left = run_cli("check", str(study / "results"), "--fix")
    assert left.returncode == 1 and "left over" in left.stdout
    assert not list((study / "results/runs").rglob("*.part"))


# ---- a full disk -----------------------------------------------------------------------------

@pytest.fixture
def small_disk(tmp_path):
    """A 64 kB file system (tmpfs; root only), unmounted afterwards."""
    if os.geteuid() != 0:
        pytest.skip("mounting a small file system needs root")
    mount = tmp_path / "disk"
    mount.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mount)], check=True)
    yield mount
    subprocess.run(["umount", str(mount)], check=True)


def test_a_full_disk_during_a_run_is_one_line_and_leaves_no_file(small_disk):
    out = small_disk / "run.nc"
    proc = run_cli("simulate", "-o", str(out), "-q", "--length", "150", "--pre-run", "60")
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 5 and len(lines) == 1, proc.stderr
    assert "could not be written" in lines[0] and "No space left on device" in lines[0]
    assert list(small_disk.iterdir()) == []


def test_a_full_disk_during_an_aggregate_leaves_no_file_under_its_name(study, small_disk):
    (study / TARGET).unlink()
    shutil.rmtree(study / "results/aggregate")
    os.symlink(small_disk, study / "results/aggregate")
    proc = snakemake(study, TARGET, check=False, extra=EXTRA)
    assert proc.returncode != 0
    assert list(small_disk.iterdir()) == []   # neither the aggregate nor a temporary
    log = (study / "results/logs/aggregate/tiny.log").read_text()
    assert "No space left on device" in log or "NetCDF: HDF error" in log
