"""The 10-DOF vehicle against statics and closed-form frequencies; Hertz contact."""

import numpy as np
import pytest
import scipy.linalg as sla

from sftrail.model import contact, vehicle

from conftest import model, run_cli

V = model().vehicle


def fixed_wheel_frequencies():
    vm = vehicle.vehicle_matrices(V, 9.81)
    free = np.arange(6)
    w2 = sla.eigh(vm.stiffness[np.ix_(free, free)], vm.mass[np.ix_(free, free)], eigvals_only=True)
    return np.sort(np.sqrt(w2) / (2 * np.pi))


def two_dof(m1, m2, k_link, k2_ground, inertia_scale=1.0):
    """Frequencies of m1 -k_link- m2 -k2_ground- ground (Hz)."""
    k = np.array([[k_link, -k_link], [-k_link, k_link + k2_ground]])
    w2 = sla.eigh(k, np.diag([m1, m2]), eigvals_only=True)
    return np.sqrt(w2) / (2 * np.pi)


def test_frequencies_with_wheelsets_held():
    v = V
    # whole vehicle: 2 secondary springs per bogie, 4 axle boxes per bogie
    k2, k1 = 2 * v.secondary_stiffness, 4 * v.primary_stiffness
    bounce = two_dof(v.carbody_mass / 2, v.bogie_mass, k2, k1)                  # carbody on 2 bogies (symmetric)
    lc = v.bogie_semi_distance
    pitch = two_dof(v.carbody_pitch_inertia / (2 * lc**2), v.bogie_mass, k2, k1)  # antisymmetric: pitch / lc
    bogie_pitch = np.sqrt(k1 * v.wheelset_semi_distance**2 / v.bogie_pitch_inertia) / (2 * np.pi)
    expected = np.sort(np.concatenate([bounce, pitch, [bogie_pitch, bogie_pitch]]))
    np.testing.assert_allclose(fixed_wheel_frequencies(), expected, rtol=1e-10)


def test_static_wheel_load_is_weight_over_wheels():
    vm = vehicle.vehicle_matrices(V, 9.81)
    whole = V.carbody_mass + 2 * V.bogie_mass + 4 * V.wheelset_mass
    assert vm.static_wheel_load == pytest.approx(9.81 * whole / 8)


def test_static_state_balances_gravity():
    vm = vehicle.vehicle_matrices(V, 9.81)
    q = vehicle.static_state(vm, np.full(4, -1e-3))
    residual = vm.stiffness @ q - vm.gravity_load
    # bodies in equilibrium; what the wheelsets still need is the upward contact force, the static load
    np.testing.assert_allclose(residual[:6], 0, atol=1e-6)
    np.testing.assert_allclose(residual[6:], vm.static_wheel_load, rtol=1e-10)


def test_hertz_law():
    g = 4.57e-8 * 0.43**-0.149
    p = 68_000.0
    d = contact.static_indentation(p, g)
    assert contact.hertz_force(d, g) == pytest.approx(p)
    assert contact.hertz_force(-1e-6, g) == 0.0
    h = 1e-9
    assert contact.hertz_stiffness(d, g) == pytest.approx((contact.hertz_force(d + h, g) - contact.hertz_force(d - h, g)) / (2 * h), rel=1e-6)


@pytest.mark.parametrize("solver", ["fast", "reference"])
def test_smooth_stiff_track_keeps_static_wheel_loads(tmp_path, solver):
    """On a smooth land track made nearly rigid, wheel loads stay at the static load."""
    out = tmp_path / "rigid.nc"
    run_cli("simulate", "-o", str(out), "-q", "--mooring-spacing", "none", "--irregularity", "none",
            "--length", "60", "--sea", "calm", "--pre-run", "0",
            "--set", "track.pad_stiffness=1e12", "--set", "track.ballast_stiffness=1e12",
            "--set", "track.subgrade_stiffness=1e12", "--set", "track.rail_youngs_modulus=1e15",
            "--solver", solver, "--set", f"numerics.{solver}.rail_element_length=0.6",
            "--set", f"numerics.{solver}.time_step=1e-3", "--set", "numerics.fast.tube_time_step=1e-3", check=True)
    import xarray as xr
    with xr.open_dataset(out) as ds:
        force = ds.wheel_rail_force.values
        p0 = float(ds.static_wheel_load)
        zc = float(ds.max_carbody_displacement)
    whole = V.carbody_mass + 2 * V.bogie_mass + 4 * V.wheelset_mass
    assert p0 == pytest.approx(9.81 * whole / 8)
    np.testing.assert_allclose(force, p0, rtol=2e-3)
    assert zc < 1e-5
