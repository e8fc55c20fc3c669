"""The quick study's simulations, aggregates and a figure of each on a real single-node SLURM
through the workflow's SLURM profile (profiles/slurm) and Snakemake's SLURM executor plugin;
results identical to the local run. (Every figure of the quick study is built locally by
tests/test_workflow.py; the figure jobs on the cluster are these four, grouped as all are.)"""

import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import slurm_cluster
from conftest import QUICK_CORE, copy_workflow, snakemake

pytestmark = [pytest.mark.cluster, pytest.mark.xdist_group("cluster")]   # one SLURM, one worker

# What a cluster without accounting needs (README, "Running on a cluster"), and quick polling:
# on a real cluster the profile's 20 s between status checks spares the scheduler.
SITE = ["--slurm-no-account", "--slurm-status-command", "squeue",
        "--slurm-init-seconds-before-status-checks", "2", "--seconds-between-status-checks", "2"]


@pytest.fixture(scope="module")
def slurm(tmp_path_factory):
    pytest.importorskip("snakemake_executor_plugin_slurm")
    try:
        with slurm_cluster.cluster(tmp_path_factory.mktemp("slurm")) as env:
            yield env
    except slurm_cluster.Unavailable as exc:
        pytest.skip(str(exc))


@pytest.fixture(scope="module")
def cluster_study(slurm, tmp_path_factory):
    work = copy_workflow(tmp_path_factory.mktemp("cluster_study"))
    proc = snakemake(work, "--workflow-profile", "profiles/slurm", *SITE, *QUICK_CORE, env=slurm, check=False)
    assert proc.returncode == 0, f"{proc.stdout[-3000:]}\n{proc.stderr[-6000:]}"
    return work, proc


def test_the_jobs_ran_on_slurm_grouped(cluster_study):
    work, proc = cluster_study
    text = proc.stdout + proc.stderr
    submitted = len(re.findall(r"has been submitted with SLURM jobid \d+", text))
    finished = len(re.findall(r"^Finished jobid: \d+", text, re.M))
    # every job went through sbatch, the simulations in groups: fewer cluster jobs than jobs
    # (78 simulations in 39 batches of a case's 2 seeds, 4 aggregates, 4 figures, the model and
    # the compilation; the batches 4 to a cluster job)
    assert finished >= 49
    assert 5 <= submitted < finished / 2, (submitted, finished)
    # the runs in batches, a case's 2 seeds a job (their manifests and benchmark records), none alone
    records = work / "results/benchmarks/runs"
    assert len(list((work / "results/runs").rglob("seeds0-1.tsv"))) == 39
    assert len(list(records.rglob("seeds0-1.tsv"))) == 39 and not list(records.rglob("seed[0-9]*.tsv"))


def test_the_figures_are_built_on_the_cluster(cluster_study):
    work, _ = cluster_study
    for target in QUICK_CORE:
        path = work / target
        assert path.exists() and path.stat().st_size > 10_000, target


def _same_data(a: Path, b: Path):
    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        assert set(x.variables) == set(y.variables), a.name
        for name in x.variables:
            assert x[name].dtype == y[name].dtype, (a, name)
            np.testing.assert_array_equal(x[name].values, y[name].values, err_msg=f"{a}: {name}")


def test_results_are_identical_to_the_local_run(cluster_study, quick_study):
    work, _ = cluster_study
    built = sorted(p.relative_to(work) for p in (work / "results").rglob("*.nc"))
    assert len([p for p in built if p.parts[1] == "runs"]) == 78
    assert {str(p) for p in built if p.parts[1] == "aggregate"} == {t for t in QUICK_CORE if t.endswith(".nc")}
    for rel in built:
        _same_data(quick_study / rel, work / rel)

