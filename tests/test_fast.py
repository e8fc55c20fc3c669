"""The fast solver's parts against independent computations (docs/model.md, "The fast solver")."""

import numpy as np
import pytest
import xarray as xr

from sftrail.solvers import frequency_response as fr
from sftrail.model import window
from sftrail.numerics.banded import BandedCholesky
from sftrail.model.structure import build

from conftest import model, one_period_reference_record, run_cli


def test_window_average_of_a_random_sum_matches_dense_sampling():
    rng = np.random.default_rng(3)
    omega = 2 * np.pi * np.arange(20, 300) / 1024.0
    amp = rng.normal(size=(3, omega.size)) + 1j * rng.normal(size=(3, omega.size))
    t = np.linspace(300.0, 600.0, 300_001)
    x = (amp @ np.exp(1j * np.outer(omega, t))).real
    direct = np.sqrt(np.trapezoid((x - np.trapezoid(x, t, axis=1)[:, None] / 300.0) ** 2, t, axis=1) / 300.0)
    np.testing.assert_allclose(fr.windowed_std(amp, omega, 300.0, 600.0), direct, rtol=1e-6)
    # a window of whole periods of every component gives the stationary value sum |R|^2 / 2
    stationary = np.sqrt(0.5 * np.sum(np.abs(amp) ** 2, axis=1))
    np.testing.assert_allclose(fr.windowed_std(amp, omega, 0.0, 1024.0), stationary, rtol=1e-12)


def test_steady_response_is_the_time_domain_limit():
    """One component on the tube: the banded frequency-domain solve against Newmark run to steady state."""
    m = model("tunnel.length=300", "tunnel.mooring_spacing=50", quick=False)
    system = fr.tube_system(m, 10.0)
    omega = np.array([2 * np.pi / 6.0])
    load = np.zeros((system.n, 1), dtype=complex)
    rows, w = system.interpolation(np.array([120.0]))
    load[rows[0], 0] = 1e5 * w[0] * np.exp(0.4j)
    c = system.damping
    amp = fr.steady_response(system, c, load, omega)[:, 0]
    from sftrail.numerics.newmark import integrate_linear
    k, mm = system.stiffness.toarray(), system.mass.toarray()
    dt, n = 0.01, 60_000
    us, _ = integrate_linear(mm, c.toarray(), k, lambda t: (load[:, 0] * np.exp(1j * omega[0] * t)).real,
                             np.zeros(system.n), np.zeros(system.n), dt, n)
    t = np.arange(n + 1) * dt
    last = t > t[-1] - 12.0
    expected = (np.outer(np.exp(1j * omega[0] * t[last]), amp)).real
    assert np.max(np.abs(us[last] - expected)) < 2e-3 * np.max(np.abs(expected))


def test_window_move_carries_the_state_one_bay_back():
    m = model(quick=False)
    win = window.track_window(m.track, 0.2, 12)
    x_node = np.arange(win.rail_rows.shape[0]) * win.mesh.element_length
    state = np.zeros(win.n)
    profile = lambda x: np.sin(0.7 * x) + 0.1 * x  # noqa: E731
    held = win.rail_rows[:, 0] < 0
    state[win.rail_rows[~held, 0]] = profile(x_node[~held])
    state[win.ballast_rows] = profile(np.arange(win.ballast_rows.size) * 0.6) * 2
    moved = np.where(win.shift_source >= 0, state[np.maximum(win.shift_source, 0)], 0.0)
    s = m.track.sleeper_spacing
    inside = ~held & (x_node + s < x_node[-1] - 1e-9)
    np.testing.assert_allclose(moved[win.rail_rows[inside, 0]], profile(x_node[inside] + s))
    np.testing.assert_allclose(moved[win.ballast_rows[:-1]], profile((np.arange(win.ballast_rows.size - 1) + 1) * s) * 2)
    assert moved[win.ballast_rows[-1]] == 0.0


def test_window_static_deflection_is_the_whole_track_s():
    """A wheel load on the window, and on the reference's whole land track: the same rail deflection."""
    m = model("tunnel.mooring_spacing=null", "tunnel.length=60", quick=False)
    win = window.track_window(m.track, 0.2, window.bays_needed(0.0, 6.0, 0.6))
    x = 0.6 * (win.mesh.n_bays // 2) + 0.1
    dofs, w = win.mesh.rail_interpolation(np.array([x]))
    rows = win.rail_rows.ravel()[dofs[0]]
    f = np.zeros(win.n)
    f[rows] = -1e5 * w[0]
    u = BandedCholesky(win.stiffness).solve(f)
    structure = build(m)
    x_global = 30.0 + 0.1
    dg, wg = structure.rail_interpolation(np.array([x_global]))
    fg = np.zeros(structure.n)
    np.add.at(fg, dg[0], -1e5 * wg[0])
    ug = BandedCholesky(structure.stiffness).solve(fg)
    assert w[0] @ u[rows] == pytest.approx(wg[0] @ ug[dg[0]], rel=1e-6)


def test_land_passage_converges_to_the_reference_as_the_window_grows(tmp_path):
    """Same rail mesh and time step, land track: the window against the whole track. The
    difference is the truncation of the track, so it must shrink as the window's margin grows."""
    common = ["-q", "--mooring-spacing", "none", "--length", "60", "--speed", "300"]

    def run(solver, margin):
        out = tmp_path / f"{solver}{margin}.nc"
        run_cli("simulate", "-o", str(out), *common, "--solver", solver,
                "--set", f"numerics.{solver}.rail_element_length=0.3", "--set", f"numerics.{solver}.time_step=5e-4",
                "--set", f"numerics.{solver}.track_margin={margin}", check=True)
        with xr.open_dataset(out) as ds:
            return ds.load()

    reference = run("reference", 20)
    p0 = float(reference.static_wheel_load)
    gaps = []
    for margin in (5, 10, 20):
        f = run("fast", margin)
        gaps.append(float(np.max(np.abs(f.wheel_rail_force.values.astype(float)
                                        - reference.wheel_rail_force.values.astype(float)))))
    assert gaps[0] > 2 * gaps[1] > 4 * gaps[2]
    assert gaps[2] < 1e-4 * p0
    assert gaps[0] < 2e-3 * p0
    np.testing.assert_allclose(f.max_carbody_acceleration, reference.max_carbody_acceleration, rtol=1e-4)
    np.testing.assert_allclose(f.max_carbody_displacement, reference.max_carbody_displacement, rtol=1e-4)


@pytest.mark.parametrize("wet", [False, True])
def test_tube_with_track_mass_has_the_modes_of_tube_and_track(tmp_path, wet):
    """Below a few hertz the track moves with the tube: carrying it as mass (fast) gives the
    natural frequencies of the tube with the whole dynamic track on it (reference)."""
    freqs = {}
    for solver in ("fast", "reference"):
        out = tmp_path / f"{solver}.nc"
        run_cli("modes", "-o", str(out), "--mooring-spacing", "100", "--count", "8", "-q", "--solver", solver,
                *(["--wet"] if wet else []), "--set", "numerics.reference.tunnel_element_length=5",
                "--set", "numerics.reference.rail_element_length=0.6", check=True)
        with xr.open_dataset(out) as ds:
            freqs[solver] = ds.frequency.values
    np.testing.assert_allclose(freqs["fast"], freqs["reference"], rtol=1e-5)


@pytest.mark.slow
def test_frequency_domain_std_matches_a_long_time_domain_run(tmp_path):
    """The reference's Newmark integration of the whole track-tube structure over one full
    repeat period (1024 s) of an oblique JONSWAP sea, after a pre-run whose second half is also
    one full period (so both linearise the drag on the same, stationary, statistics): its
    sample standard deviation against the frequency-domain one, which needs no time stepping."""
    overrides = ["tunnel.length=200", "tunnel.mooring_spacing=50", "sea.heading=60", "run.pre_run=2048",
                 "run.points=[40.0, 100.0, 170.0]"]
    record = one_period_reference_record(tmp_path, overrides, 2)
    m = model(*overrides, quick=False)
    from sftrail.model.excitation import excitation
    system = fr.tube_system(m, 5.0)
    sigma = fr.displacement_std(m, system, excitation(m).loads, [40.0, 100.0, 170.0])
    # no sampling error: the record is one whole period; what is left is Newmark and the meshes
    np.testing.assert_allclose(record.std(axis=0), sigma, rtol=1e-4)
