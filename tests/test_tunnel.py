"""The tube against closed forms: smeared-spring modes, SDOF wave response, Hetenyi deflection."""

import numpy as np
import pytest
import xarray as xr

from sftrail.model import tunnel as tube
from sftrail.model.hydrodynamics import added_mass_per_length, inertia_force_coefficient
from sftrail.model.track import RAIL_LINES
from sftrail.model.waves import vertical_transfer, wavenumber

from conftest import model, run_cli


def smeared_frequency(n, t, mass):
    """Pinned beam on a uniform foundation k/L_m: w_n^2 = (k/L_m + EI (n pi/L)^4) / m."""
    return np.sqrt((t.mooring_stiffness / t.mooring_spacing + t.bending_stiffness * (n * np.pi / t.length) ** 4)
                   / mass) / (2 * np.pi)


def test_tube_modes_match_beam_on_smeared_springs():
    m = model("tunnel.length=1500", "tunnel.mooring_spacing=25", "numerics.reference.tunnel_element_length=5", quick=False)
    t = m.tunnel
    mesh = tube.tube_mesh(t, m.numerics.reference.tunnel_element_length)
    k, mm = tube.tube_matrices(t, mesh)
    free = tube.free_dofs(mesh)
    f, _ = tube.natural_frequencies(k[free][:, free], mm[free][:, free], 6)
    expected = smeared_frequency(np.arange(1, 7), t, t.mass_per_length)
    np.testing.assert_allclose(f, expected, rtol=2e-3)


def test_paper_first_frequency_at_150_m(tmp_path):
    """Dry tube with both track lines: about 0.23 Hz at L_m = 150 m (paper section 3.1)."""
    out = tmp_path / "modes.nc"
    run_cli("modes", "-o", str(out), "--mooring-spacing", "150", "--count", "3", "-q",
            "--set", "numerics.reference.tunnel_element_length=5", "--set", "numerics.reference.rail_element_length=0.6", check=True)
    m = model(quick=False)
    with xr.open_dataset(out) as ds:
        f1 = float(ds.frequency[0])
        shape = ds.shape.isel(mode=0).values
    mass = m.tunnel.mass_per_length + RAIL_LINES * m.track.mass_per_length
    t = model("tunnel.mooring_spacing=150", quick=False).tunnel
    assert f1 == pytest.approx(smeared_frequency(1, t, mass), rel=0.02)
    assert f1 == pytest.approx(0.23, abs=0.01)
    assert np.max(shape) == pytest.approx(1.0)


def test_wet_modes_are_lower_by_the_added_mass(tmp_path):
    out_dry, out_wet = tmp_path / "dry.nc", tmp_path / "wet.nc"
    common = ["--mooring-spacing", "25", "--count", "2", "-q", "--set", "numerics.reference.tunnel_element_length=5",
              "--set", "numerics.reference.rail_element_length=0.6"]
    run_cli("modes", "-o", str(out_dry), *common, check=True)
    run_cli("modes", "-o", str(out_wet), "--wet", *common, check=True)
    m = model(quick=False)
    dry_mass = m.tunnel.mass_per_length + RAIL_LINES * m.track.mass_per_length
    wet_mass = dry_mass + added_mass_per_length(1.0, 1025.0, 23.0)
    with xr.open_dataset(out_dry) as d, xr.open_dataset(out_wet) as w:
        ratio = float(w.frequency[0] / d.frequency[0])
    assert ratio == pytest.approx(np.sqrt(dry_mass / wet_mass), rel=5e-3)


SOLVER_MESHES = {
    "fast": ["--solver", "fast", "--set", "numerics.fast.tunnel_element_length=5"],
    "reference": ["--solver", "reference", "--set", "numerics.reference.tunnel_element_length=5",
                  "--set", "numerics.reference.rail_element_length=0.6"],
}


@pytest.mark.parametrize("solver", ["fast", "reference"])
def test_regular_beam_sea_gives_sdof_amplitude(tmp_path, solver):
    """Cd = 0, regular beam sea, far from the ends: each metre is a damped SDOF oscillator."""
    height, period, spacing = 2.0, 8.0, 25.0
    out = tmp_path / "sdof.nc"
    args = ["simulate", "-o", str(out), "-q", "--no-train", "--sea", "regular", "--wave-height", str(height),
            "--wave-period", str(period), "--drag-coefficient", "0", "--mooring-spacing", str(spacing),
            "--length", "1500", "--pre-run", "240", "--duration", "64", "--points", "750", *SOLVER_MESHES[solver],
            "--set", "numerics.reference.no_train_time_step=0.02", "--set", "numerics.reference.pre_run_time_step=0.02"]
    run_cli(*args, check=True)
    with xr.open_dataset(out) as ds:
        t = ds.time.values
        w = ds.sft_displacement.sel(x=750.0).values.astype(float)
        alpha, beta = ds.attrs["rayleigh_alpha_per_s"], ds.attrs["rayleigh_beta_s"]
    omega = 2 * np.pi / period
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t)])
    amplitude = np.hypot(*np.linalg.lstsq(basis, w, rcond=None)[0])

    m = model(quick=False)
    tt = m.tunnel
    k_wave = wavenumber(np.array([omega]), tt.water_depth)[0]
    accel = height / 2 * omega**2 * vertical_transfer(k_wave, tt.depth, tt.water_depth)
    force = inertia_force_coefficient(1.0, 1025.0, tt.outer_diameter) * accel          # N/m
    stiffness = tt.mooring_stiffness / spacing                                           # N/m per m
    mass = tt.mass_per_length + RAIL_LINES * m.track.mass_per_length + added_mass_per_length(1.0, 1025.0, tt.outer_diameter)
    damping = alpha * tt.mass_per_length + beta * stiffness
    expected = force / np.hypot(stiffness - omega**2 * mass, damping * omega)
    assert amplitude == pytest.approx(expected, rel=0.01)


def hetenyi(x, p, k, ei):
    """Deflection (upward) of an infinite beam on a Winkler foundation under a downward load p."""
    b = (k / (4 * ei)) ** 0.25
    s = np.abs(x)
    return -p * b / (2 * k) * np.exp(-b * s) * (np.cos(b * s) + np.sin(b * s))


@pytest.mark.parametrize("solver", ["fast", "reference"])
def test_slow_vehicle_gives_hetenyi_deflection(tmp_path, solver):
    """A calm sea and a slow vehicle on a smooth track: the tube deflects as a beam on springs."""
    spacing, inertia, length, speed_kmh = 10.0, 78.0, 300.0, 18.0
    out = tmp_path / "hetenyi.nc"
    run_cli("simulate", "-o", str(out), "-q", "--sea", "calm", "--irregularity", "none",
            "--mooring-spacing", str(spacing), "--length", str(length), "--speed", str(speed_kmh),
            "--pre-run", "0", "--points", "150",
            "--set", f"tunnel.second_moment_of_area={inertia}", "--solver", solver,
            *(f"--set=numerics.{solver}.{key}" for key in (
                "tunnel_element_length=2", "rail_element_length=0.6", "time_step=4e-3")),
            "--set", "numerics.fast.tube_time_step=4e-3", check=True)
    m = model(f"tunnel.second_moment_of_area={inertia}", f"tunnel.mooring_spacing={spacing}", quick=False)
    with xr.open_dataset(out) as ds:
        t = ds.time.values
        w = ds.sft_displacement.sel(x=150.0).values.astype(float)
        p = float(ds.static_wheel_load)
    from sftrail.model.vehicle import wheel_offsets
    offsets = wheel_offsets(m.vehicle) - wheel_offsets(m.vehicle)[0]
    xw = offsets[None, :] + speed_kmh / 3.6 * t[:, None]
    # the modelled half: half the tube (k/2, EI/2) under one wheel per axle: same deflection as whole
    k = m.tunnel.mooring_stiffness / spacing / RAIL_LINES
    ei = m.tunnel.bending_stiffness / RAIL_LINES
    expected = hetenyi(150.0 - xw, p, k, ei).sum(axis=1)
    assert w.min() == pytest.approx(expected.min(), rel=0.02)
    assert np.max(np.abs(w - expected)) < 0.03 * np.abs(expected).max()


def test_a_depth_to_the_crown_puts_the_axis_half_a_diameter_deeper():
    crown = model("tunnel.depth=40", "tunnel.depth_reference=crown").tunnel
    assert crown.depth == 40.0 + 23.0 / 2 and crown.nominal_depth == 40.0     # Table 1: D = 23 m
    assert model("tunnel.depth=40").tunnel.depth == 40.0


def test_rayleigh_coefficients_give_the_ratio_at_both_anchors():
    alpha, beta = tube.rayleigh_coefficients(0.025, 0.2, 0.4)
    for f in (0.2, 0.4):
        w = 2 * np.pi * f
        assert (alpha / w + beta * w) / 2 == pytest.approx(0.025)


def test_paper_mesh_agrees_with_a_coarse_mesh(tmp_path):
    """The 0.2 m mesh of the paper and a 0.6 m / 1.2 m mesh give the same tube response: the
    tube is smooth on the scale of metres, so the answers must not depend on round-off either
    (the total-form Newmark step lost percents to cancellation on the fine mesh)."""
    common = ["--no-train", "--length", "1500", "--mooring-spacing", "100", "--pre-run", "200",
              "--duration", "1", "--points", "96,480,800", "--drag-coefficient", "0", "-q",
              "--solver", "reference", "--set", "hydrodynamics.drag_max_iterations=1"]
    fine, coarse = tmp_path / "fine.nc", tmp_path / "coarse.nc"
    run_cli("simulate", "-o", str(fine), *common, check=True)
    run_cli("simulate", "-o", str(coarse), *common, "--set", "numerics.reference.rail_element_length=0.6",
            "--set", "numerics.reference.tunnel_element_length=1.2", check=True)
    with xr.open_dataset(fine) as f, xr.open_dataset(coarse) as c:
        a = f.sft_displacement.isel(time=0).values.astype(float)
        b = c.sft_displacement.isel(time=0).values.astype(float)
    np.testing.assert_allclose(a, b, rtol=1e-3)
