"""Trustworthy runs (docs/reliability.md): paired samples, reproducibility, numerical health,
safe interruption, physical invariants, provenance."""

import dataclasses
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st

from sftrail import cli, errors
from sftrail.solvers import fast
from sftrail.model.excitation import excitation
from sftrail.numerics.newmark import integrate_linear
from sftrail.errors import NumericalError

from conftest import model, run_cli

SHORT = ["--length", "150", "--pre-run", "200", "-q"]


# ---- common random numbers -------------------------------------------------------------

def test_same_seed_same_sea_and_track_in_every_case():
    cases = [("sea.heading=30", "tunnel.mooring_spacing=25", "run.speed=320"),
             ("sea.heading=90", "tunnel.mooring_spacing=null", "tunnel.depth=40"),
             ("sea.state=rough", "tunnel.mooring_spacing=150", "run.speed=240")]
    samples = [excitation(model("run.seed=3", *case, quick=False)) for case in cases]
    first = samples[0]
    for other in samples[1:]:
        np.testing.assert_array_equal(other.field.phase, first.field.phase)
        np.testing.assert_array_equal(other.profile.values, first.profile.values)
    # the operational sea is the same sea at the entrance whatever the heading (x = 0)
    t = np.linspace(0, 600, 2001)
    np.testing.assert_array_equal(samples[0].field.elevation(t), samples[1].field.elevation(t))
    other_seed = excitation(model("run.seed=4", *cases[0], quick=False))
    assert not np.allclose(other_seed.field.phase, first.field.phase)
    assert np.corrcoef(other_seed.profile.values, first.profile.values)[0, 1] < 0.1


# ---- bit reproducibility ----------------------------------------------------------------

def _data(path):
    with xr.open_dataset(path) as ds:
        return {name: ds[name].values.copy() for name in ds.variables}


def test_same_bits_alone_or_alongside_another_run(tmp_path):
    """One case run alone, then again from another working directory while another case runs on
    the other core: the same bytes in every data variable, and the same configuration hash."""
    a = ["--seed", "5", "--speed", "280", *SHORT]
    b = ["--seed", "6", "--sea", "rough", *SHORT]
    run_cli("simulate", "-o", str(tmp_path / "alone.nc"), *a, check=True)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    procs = [subprocess.Popen([sys.executable, "-m", "sftrail", "simulate", "-o", str(tmp_path / name), *args],
                              cwd=elsewhere)
             for name, args in (("other.nc", b), ("together.nc", a))]
    assert [p.wait() for p in procs] == [0, 0]
    alone, together = _data(tmp_path / "alone.nc"), _data(tmp_path / "together.nc")
    assert alone.keys() == together.keys()
    for name in alone:
        np.testing.assert_array_equal(alone[name], together[name], err_msg=name)
    with xr.open_dataset(tmp_path / "alone.nc") as one, xr.open_dataset(tmp_path / "together.nc") as two:
        assert one.attrs["config_sha256"] == two.attrs["config_sha256"]


# ---- numerical health -------------------------------------------------------------------

def test_diverging_run_stops():
    """Negative suspension damping feeds energy in: the run must stop, not return numbers."""
    m = model("tunnel.mooring_spacing=null", "tunnel.length=60", quick=False)
    bad = dataclasses.replace(m, vehicle=dataclasses.replace(m.vehicle, primary_damping=-5e6))
    with pytest.raises(errors.SimulationError):
        fast.passage(bad, excitation(bad))


@pytest.mark.parametrize("solver_name", ["fast", "reference"])
def test_absurd_irregularity_is_reported_as_divergence(tmp_path, solver_name):
    out = tmp_path / "run.nc"
    proc = run_cli("simulate", "-o", str(out), "--length", "60", "--pre-run", "20", "--mooring-spacing", "none",
                   "-q", "--solver", solver_name, "--set", "irregularity.spectra.german-low.roughness=1e3",
                   "--set", "numerics.reference.time_step=5e-4", "--set", "numerics.reference.rail_element_length=0.6")
    assert proc.returncode == 3, proc.stderr
    assert "diverged" in proc.stderr and "numerics.divergence_limit" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_unfactorisable_matrix_exits_3(tmp_path):
    out = tmp_path / "run.nc"
    proc = run_cli("simulate", "-o", str(out), *SHORT, "--set", "track.pad_stiffness=1e308")
    assert proc.returncode == 3, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "factorised" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_numerical_error_exits_3_and_writes_nothing(tmp_path, monkeypatch):
    def diverge(model, exc, log=None):
        raise NumericalError("response became non-finite by t = 1.0 s")

    monkeypatch.setattr(fast.builders, "passage", diverge)  # the CLI's handling is under test, not the solver
    out = tmp_path / "run.nc"
    assert cli.main(["simulate", "-o", str(out), *SHORT]) == 3
    assert list(tmp_path.iterdir()) == []


def test_contact_failure_exits_4_and_writes_nothing(tmp_path):
    out = tmp_path / "run.nc"
    proc = run_cli("simulate", "-o", str(out), *SHORT, "--set", "numerics.contact_max_iterations=1")
    assert proc.returncode == 4, proc.stderr
    assert "contact iteration did not reach" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_wheel_lift_off_is_recorded_not_an_error(tmp_path):
    out = tmp_path / "lift.nc"
    run_cli("simulate", "-o", str(out), *SHORT, "--speed", "320", "--irregularity", "german-high",
            "--set", "irregularity.spectra.german-high.roughness=3e-4", check=True)
    with xr.open_dataset(out) as ds:
        assert int(ds.contact_loss_events.sum()) > 0
        assert float(ds.contact_loss_duration.max()) > 0
        assert float(ds.min_wheel_rail_force.min()) == 0.0
        # a wheel that left the rail lost its whole load: reduction ratio exactly 1
        lifted = ds.contact_loss_events.values > 0
        assert np.all(ds.wheel_load_reduction.values[lifted] == 1.0)
        assert float(ds.max_wheel_load_reduction) == 1.0


# ---- atomic output ----------------------------------------------------------------------

def test_killed_run_leaves_no_file(tmp_path):
    out = tmp_path / "run.nc"
    proc = subprocess.Popen([sys.executable, "-m", "sftrail", "simulate", "-o", str(out), "-q", "--length", "3000"])
    time.sleep(2.0)
    assert proc.poll() is None, "the run ended before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not out.exists()
    assert not [p for p in tmp_path.iterdir() if not p.name.endswith(".part")]


# ---- physical invariants ----------------------------------------------------------------

def _no_train(*overrides):
    m = model("run.train=false", "run.duration=20", "hydrodynamics.drag_coefficient=0", "tunnel.length=600",
              "tunnel.mooring_spacing=50", "sea.state=regular", "sea.regular.wave_period=6",
              *overrides, quick=False)
    history, _, _ = fast.no_train(m, excitation(m))
    return history, m


@settings(max_examples=8, deadline=None)
@given(st.floats(0.2, 6.0), st.floats(0.2, 6.0))
def test_tunnel_response_is_linear_in_wave_height(h1, h2):
    a, _ = _no_train(f"sea.regular.wave_height={h1}")
    b, _ = _no_train(f"sea.regular.wave_height={h2}")
    # exact up to the round-off of the banded solves (relative to the signal, which crosses zero)
    scale = np.abs(a.sft_displacement).max() * h2
    np.testing.assert_allclose(b.sft_displacement * h1, a.sft_displacement * h2, rtol=0, atol=1e-9 * scale)


@settings(max_examples=6, deadline=None)
@given(st.floats(10.0, 80.0))
def test_mirrored_headings_give_mirrored_responses(heading):
    """theta and 180 - theta: the same waves running the other way along a symmetric tunnel."""
    points = "run.points=[60.0, 150.0, 275.0, 325.0, 450.0, 540.0]"
    a, m = _no_train(f"sea.heading={heading}", points, "run.duration=60")
    b, _ = _no_train(f"sea.heading={180 - heading}", points, "run.duration=60")
    # the same steady oscillation at x and L - x, shifted in time: equal amplitudes
    np.testing.assert_allclose(a.max_sft_displacement, b.max_sft_displacement[::-1], rtol=2e-3)


@settings(max_examples=10, deadline=None)
@given(st.integers(2, 6), st.integers(0, 2**31 - 1))
def test_free_vibration_conserves_energy(n, seed):
    """No damping, no load: the average-acceleration scheme keeps u'Ku + v'Mv constant."""
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n))
    k = a @ a.T + n * np.eye(n)
    mass = np.diag(rng.uniform(0.5, 2.0, n))
    u0, v0 = rng.normal(size=n), rng.normal(size=n)
    us, vs = integrate_linear(mass, np.zeros((n, n)), k, lambda t: np.zeros(n), u0, v0, 0.05, 400)
    energy = np.einsum("ti,ij,tj->t", us, k, us) + np.einsum("ti,ij,tj->t", vs, mass, vs)
    np.testing.assert_allclose(energy, energy[0], rtol=1e-9)


def test_calm_sea_smooth_track_is_the_same_for_every_seed(tmp_path):
    files = []
    for seed in (0, 7):
        files.append(tmp_path / f"s{seed}.nc")
        run_cli("simulate", "-o", str(files[-1]), *SHORT, "--sea", "calm", "--irregularity", "none",
                "--seed", str(seed), check=True)
    a, b = _data(files[0]), _data(files[1])
    for name in ("sft_displacement", "wheel_rail_force", "carbody_displacement", "max_sft_displacement"):
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


# ---- provenance -------------------------------------------------------------------------

def test_run_file_names_version_commit_config_and_solver(tmp_path):
    out = tmp_path / "p.nc"
    run_cli("simulate", "-o", str(out), *SHORT, check=True)
    version = run_cli("--version", check=True).stdout.split()[-1]
    with xr.open_dataset(out) as ds:
        a = ds.attrs
    assert a["sftrail_version"] == version
    assert len(a["config_sha256"]) == 64 and a["git_commit"]
    assert a["solver"] == "fast" and a["param.numerics.solver"] == "fast"
    for key in ("time_step", "tube_time_step", "rail_element_length", "tunnel_element_length", "track_margin"):
        assert f"param.numerics.fast.{key}" in a
    assert a["param.numerics.reference.time_step"] == pytest.approx(1e-4)


# ---- files the right people can read -----------------------------------------------------

def _every_kind_of_file(out):
    """One file of each kind sftrail writes, through the writer that makes it in a study: a run,
    modes, waves, spectral and design files (io.Dataset), an aggregate and a sensitivity file
    (xarray), the compile stamp, the resolved model and a figure."""
    from pathlib import Path

    import matplotlib
    matplotlib.use("Agg")

    from sftrail import io, warmup
    from conftest import ROOT

    sys.path.insert(0, str(ROOT / "workflow" / "scripts" / "figures"))
    import style

    files = {}
    ds = io.Dataset({"v": io.variable(("x",), np.arange(3.0), "m", "v")}, {"x": io.variable(("x",), np.arange(3.0), "m", "x")})
    files["run"] = io.write(ds, out / "run.nc")
    files["aggregate"] = io.write(xr.Dataset({"v": ("x", np.arange(3.0))}), out / "aggregate.nc")
    files["stamp"] = warmup.write_stamp({"seconds": 0}, out / "compiled.json")
    with io.atomic_file(out / "model.yaml") as tmp, open(tmp, "w") as handle:
        handle.write("a: 1\n")
    files["model"] = Path(out / "model.yaml")
    fig, axes = style.figure(1)
    axes[0].plot([0, 1])
    style.save(fig, out / "figure.png")
    files["figure"] = out / "figure.png"
    return files


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o027, 0o640), (0o077, 0o600), (0o000, 0o664)])
def test_every_kind_of_file_gets_the_mode_the_umask_gives_and_is_never_world_writable(tmp_path, umask, mode):
    old = os.umask(umask)
    try:
        files = _every_kind_of_file(tmp_path)
    finally:
        os.umask(old)
    modes = {kind: oct(path.stat().st_mode & 0o777) for kind, path in files.items()}
    assert modes == {kind: oct(mode) for kind in files}
    # and as open() would give it, but for the others' write bit
    probe = tmp_path / "probe"
    os.umask(umask)
    try:
        probe.write_text("")
    finally:
        os.umask(old)
    assert oct(probe.stat().st_mode & 0o777 & ~0o002) == oct(mode)


def test_a_run_file_from_the_command_line_has_the_mode_of_its_umask(tmp_path):
    out = tmp_path / "w.nc"
    proc = subprocess.run(f"umask 027 && {sys.executable} -m sftrail waves -o {out} -q --duration 20",
                          shell=True, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert oct(out.stat().st_mode & 0o777) == oct(0o640)
