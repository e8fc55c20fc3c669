"""The Snakemake study end to end: the quick study through the real Snakemake, in a copy of the
workflow in a temporary directory; then reruns, incremental changes and invalid configs."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
import yaml

from conftest import ROOT, copy_workflow, planned, snakemake

pytestmark = pytest.mark.workflow


@pytest.fixture(scope="module")
def study(quick_study):
    return quick_study


def test_every_figure_is_built(study):
    figures = yaml.safe_load((ROOT / "config/config.yaml").read_text())["study"]["figures"]
    for name in figures:
        path = study / "results/figures" / f"{name}.png"
        assert path.exists() and path.stat().st_size > 10_000, name


def test_aggregates_have_the_factors_as_dimensions(study):
    sets = yaml.safe_load((ROOT / "config/config.yaml").read_text())["study"]["sets"]
    for name, levels in sets.items():
        with xr.open_dataset(study / "results/aggregate" / f"{name}.nc") as ds:
            for factor in ("sea", "heading", "speed", "mooring_spacing", "depth"):
                assert ds.sizes[factor] == len(levels[factor]), (name, factor)
            assert ds.sizes["seed"] == 2
            assert ds.max_carbody_displacement.dims == ("sea", "heading", "speed", "mooring_spacing", "depth", "seed")
            assert ds.max_sft_displacement.dims[-1] == "x"
            assert ds.max_carbody_displacement.notnull().all()
            assert ds.attrs["runs"] == ds.max_carbody_displacement.size
            # the provenance of the inputs: one version and one commit; one resolved config per run
            from sftrail import __version__
            assert list(np.atleast_1d(ds.attrs["sftrail_versions"])) == [__version__]
            assert len(np.atleast_1d(ds.attrs["git_commits_of_runs"])) == 1
            assert len(np.atleast_1d(ds.attrs["config_sha256_of_runs"])) == ds.attrs["runs"]


def test_aggregates_carry_statistics_over_seeds(study):
    with xr.open_dataset(study / "results/aggregate/speeds.nc") as ds:
        est = ds.max_carbody_acceleration_quantile
        assert est.dims[-1] == "quantile" and list(ds["quantile"].values) == [0.25, 0.5, 0.75]
        assert (ds.max_carbody_acceleration_quantile_lower <= est).all()
        assert (est <= ds.max_carbody_acceleration_quantile_upper).all()
        np.testing.assert_allclose(est.sel(quantile=0.5), ds.max_carbody_acceleration.median("seed"))
        # two seeds in the quick study: no Gumbel tail from two points
        assert ds.max_carbody_acceleration_return_level.isnull().all()
        assert ds.max_carbody_acceleration_return_level.attrs["return_passages"] == 1000
        assert "statistics_json" in ds.attrs


def test_design_charts_and_spectral_files(study):
    with xr.open_dataset(study / "results/design/rough_d40.nc") as ds:
        assert ds.displacement_std.dims == ("mooring_spacing", "peak_period")
        assert list(ds.mooring_spacing.values) == [25, 50, 75, 100]
        assert ds.attrs["displacement_std_limit_m"] == 0.01 and ds.attrs["factor_sea"] == "rough"
    with xr.open_dataset(study / "results/spectral/operational_h90_m100_d60.nc") as ds:
        assert ds.displacement_std.dims == ("x",) and float(ds.displacement_std.max()) > 0


def test_run_files_carry_their_factors(study):
    path = study / "results/runs/operational/h90_v200_mnone_d60/seed1.nc"
    with xr.open_dataset(path) as ds:
        assert ds.attrs["factor_mooring_spacing_m"] == float("inf")
        assert ds.attrs["seed"] == 1 and ds.attrs["tunnel_present"] == 0


def test_second_run_does_nothing(study):
    assert planned(snakemake(study, "-n")) == {}


def test_report(study):
    out = study / "results/report.html"
    snakemake(study, "--report", str(out))
    text = out.read_text()
    assert "paper Fig. 24" in text and "fig07.png" in text


def test_editing_a_figure_script_reruns_only_that_figure(study):
    script = study / "workflow/scripts/figures/fig12.py"
    script.write_text(script.read_text() + "\n# edited\n")
    assert planned(snakemake(study, "-n")) == {"figure": 1, "all": 1}


def test_adding_a_seed_runs_only_the_new_jobs(study):
    jobs = planned(snakemake(study, "-n", extra={"study": {"seeds": 3}}))
    # one new run per case of the study sets (39 cases), nothing rerun
    assert jobs["simulate"] == 39
    assert "modes" not in jobs and "waves" not in jobs


def test_changing_a_model_parameter_reruns_what_depends_on_it(study):
    jobs = planned(snakemake(study, "-n", extra={"tunnel": {"damping_ratio": 0.03}}))
    assert jobs["model_config"] == 1 and jobs["simulate"] == 78


def test_paper_study_lists_its_runs_and_figures():
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2"], cwd=ROOT,
                          capture_output=True, text=True)
    jobs = planned(proc)
    assert jobs["simulate"] == 468 or "Nothing" in proc.stdout
    assert jobs["figure"] == 28
    assert jobs["design"] == 6 and jobs["spectral"] == 10


def test_factorial_dag_builds(tmp_path):
    """The full factorial's DAG (4,320 runs) builds in a dry run; its time is in docs/performance.md."""
    copy_workflow(tmp_path)
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", "factorial"], cwd=tmp_path,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert planned(proc)["simulate"] == 2 * 3 * 4 * 5 * 3 * 12


def test_killed_study_resumes_and_every_file_is_whole(tmp_path):
    """SIGKILL to Snakemake and its jobs part-way through the quick study; the next run finishes it
    and every NetCDF file it leaves is complete and readable."""
    copy_workflow(tmp_path)
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", "config/quick.yaml"]
    proc = subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    runs = tmp_path / "results" / "runs"
    deadline = time.time() + 600
    while time.time() < deadline and len(list(runs.rglob("*.nc"))) < 20:
        time.sleep(0.5)
    os.killpg(proc.pid, signal.SIGKILL)  # Snakemake and the jobs it started
    proc.wait()
    done_before = len(list(runs.rglob("*.nc")))
    assert 20 <= done_before < 78, "the study was not interrupted part-way"
    snakemake(tmp_path, "--unlock")          # a killed Snakemake leaves its lock behind
    snakemake(tmp_path, "--rerun-incomplete")
    files = list((tmp_path / "results").rglob("*.nc"))
    assert len(list(runs.rglob("*.nc"))) == 78
    for path in files:
        with xr.open_dataset(path) as ds:
            ds.load()
    assert not list((tmp_path / "results").rglob("*.part"))


SPEEDS = {"sea": ["operational"], "heading": [90], "speed": [200], "mooring_spacing": [25], "depth": [60]}


@pytest.mark.parametrize("override,named", [
    ({"study": {"colour": "red"}}, "colour"),
    ({"study": {"seeds": "many"}}, "seeds"),
    ({"study": {"sets": {"speeds": {**SPEEDS, "speed": []}}}}, "speed"),
    ({"study": {"sets": {"speeds": {**SPEEDS, "mooring_spacing": [0]}}}}, "mooring_spacing"),
    ({"tunnel": {"damping_ratio": -1}}, "tunnel.damping_ratio"),
    ({"study": {"design": {"heading": 90, "mooring_spacing": {"start": 10, "stop": 50, "step": 10},
                           "peak_period": {"start": 3, "stop": 9, "step": 1}, "limit": 0}}}, "limit"),
    ({"indices": {"sperling_limits": [3.0, 2.5]}}, "indices.sperling_limits"),
])
def test_invalid_config_is_rejected_before_any_job(tmp_path, override, named):
    copy_workflow(tmp_path)
    proc = snakemake(tmp_path, check=False, extra=override)
    assert proc.returncode != 0
    assert named in proc.stdout + proc.stderr
    assert not (tmp_path / "results").exists()
