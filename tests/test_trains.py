"""Trains of several cars (docs/model.md, "Trains") against statics, superposition and the single car."""

import numpy as np
import pytest
import xarray as xr

from sftrail.model import vehicle
from sftrail.params import Train
from sftrail.model.track import RAIL_LINES

from conftest import model, run_cli
from test_tunnel import hetenyi

V = model().vehicle
GRAVITY = 9.81


def test_an_independent_train_is_its_car_repeated_behind_itself():
    car = vehicle.vehicle_matrices(V, GRAVITY)
    train = vehicle.train_matrices(V, Train(3, 26.0, (V.carbody_mass,) * 3, "independent", 0.0, 0.0), GRAVITY)
    n = vehicle.N_DOF
    for k in range(3):
        block = slice(n * k, n * (k + 1))
        for name in ("mass", "damping", "stiffness"):
            whole = getattr(train, name)
            np.testing.assert_array_equal(whole[block, block], getattr(car, name))
            outside = np.delete(whole[block], np.arange(n * k, n * (k + 1)), axis=1)
            assert not outside.any(), name
        np.testing.assert_allclose(train.wheel_offsets[4 * k:4 * k + 4], car.wheel_offsets - 26.0 * k)
    np.testing.assert_allclose(train.static_wheel_loads, car.static_wheel_load)


def _held_on_stiff_springs(vm, k_support=1e14):
    """A second method for the static wheel loads: the whole train on very stiff wheel springs."""
    k = vm.stiffness.copy()
    k[vm.wheel_dofs, vm.wheel_dofs] += k_support
    q = np.linalg.solve(k, vm.gravity_load)
    return -k_support * q[vm.wheel_dofs]


@pytest.mark.parametrize("masses", [(43862.5,) * 3, (60000.0, 43862.5, 35000.0)])
def test_each_wheel_carries_its_static_share(masses):
    """Coupled cars are statically indeterminate: their wheel loads against the train held on stiff
    springs; together they carry the train's weight; cars of equal mass load their couplers not at all."""
    train = Train(3, 25.0, masses, "coupled", 5e6, 0.0)
    vm = vehicle.train_matrices(V, train, GRAVITY)
    loads = vm.static_wheel_loads
    np.testing.assert_allclose(loads, _held_on_stiff_springs(vm), rtol=1e-6)
    half_weight = GRAVITY * (sum(masses) + 3 * (2 * V.bogie_mass + 4 * V.wheelset_mass)) / 2
    assert loads.sum() == pytest.approx(half_weight, rel=1e-12)
    quarter = [GRAVITY * (m + 2 * V.bogie_mass + 4 * V.wheelset_mass) / 8 for m in masses]
    if len(set(masses)) == 1:
        np.testing.assert_allclose(loads, np.repeat(quarter, 4), rtol=1e-9)
    else:   # the heavy leading car hands load to its lighter neighbour through the coupler
        assert loads[3] < quarter[0] and loads[4] > quarter[1]


def _run(tmp_path, name, *settings, solver="fast", common=()):
    out = tmp_path / f"{name}.nc"
    run_cli("simulate", "-o", str(out), "-q", "--solver", solver, *common,
            *(x for s in settings for x in ("--set", s)), check=True)
    with xr.open_dataset(out) as ds:
        return ds.load()


RIGID_LAND = ("--mooring-spacing", "none", "--irregularity", "none", "--length", "60", "--sea", "calm",
              "--pre-run", "0", "--set", "track.pad_stiffness=1e12", "--set", "track.ballast_stiffness=1e12",
              "--set", "track.subgrade_stiffness=1e12", "--set", "track.rail_youngs_modulus=1e15")


@pytest.mark.parametrize("solver", ["fast", "reference"])
def test_a_coupled_train_on_a_rigid_track_keeps_its_static_loads(tmp_path, solver):
    ds = _run(tmp_path, "rigid", "train.cars=3", "train.coupling=coupled", "train.carbody_masses=[60000, 43862.5, 35000]",
              f"numerics.{solver}.rail_element_length=0.6", f"numerics.{solver}.time_step=1e-3",
              "numerics.fast.tube_time_step=1e-3", solver=solver, common=RIGID_LAND)
    loads = ds.static_wheel_loads.values.astype(float)
    assert np.ptp(loads) > 0.05 * loads.mean()      # the shares differ: the test can tell them apart
    force = ds.wheel_rail_force.values.astype(float)
    np.testing.assert_allclose(force, np.broadcast_to(loads, force.shape), rtol=2e-3)
    assert float(ds.max_carbody_displacement) < 1e-5


@pytest.mark.parametrize("solver, cars", [("fast", 4), ("reference", 2)])
def test_a_slow_train_deflects_the_tube_as_its_wheels_superposed(tmp_path, solver, cars):
    """Calm sea, smooth track, a slow coupled train with a heavy leading car: the tube's deflection
    at one point is the sum of the Hetenyi deflections of every wheel's static load."""
    spacing, inertia, length, speed_kmh = 10.0, 78.0, 300.0, 18.0
    masses = [60000.0] + [43862.5] * (cars - 1)
    ds = _run(tmp_path, "hetenyi", f"train.cars={cars}", "train.coupling=coupled",
              f"train.carbody_masses={masses}", f"tunnel.second_moment_of_area={inertia}",
              f"numerics.{solver}.tunnel_element_length=2", f"numerics.{solver}.rail_element_length=0.6",
              f"numerics.{solver}.time_step=4e-3", "numerics.fast.tube_time_step=4e-3", solver=solver,
              common=("--sea", "calm", "--irregularity", "none", "--mooring-spacing", str(spacing),
                      "--length", str(length), "--speed", str(speed_kmh), "--pre-run", "0", "--points", "150"))
    m = model(f"tunnel.second_moment_of_area={inertia}", f"tunnel.mooring_spacing={spacing}",
              f"train.cars={cars}", "train.coupling=coupled", f"train.carbody_masses={masses}", quick=False)
    vm = vehicle.train_matrices(m.vehicle, m.train, m.sea.gravity)
    np.testing.assert_allclose(ds.static_wheel_loads.values.ravel(), vm.static_wheel_loads, rtol=1e-6)
    t = ds.time.values
    w = ds.sft_displacement.sel(x=150.0).values.astype(float)
    xw = (vm.wheel_offsets - vm.wheel_offsets[0])[None, :] + speed_kmh / 3.6 * t[:, None]
    k = m.tunnel.mooring_stiffness / spacing / RAIL_LINES
    ei = m.tunnel.bending_stiffness / RAIL_LINES
    expected = np.sum([hetenyi(150.0 - xw[:, i], p, k, ei) for i, p in enumerate(vm.static_wheel_loads)], axis=0)
    first_car = np.sum([hetenyi(150.0 - xw[:, i], vm.static_wheel_loads[i], k, ei) for i in range(4)], axis=0)
    assert expected.min() < 1.3 * first_car.min()    # the cars load the point together: not one car's answer
    assert w.min() == pytest.approx(expected.min(), rel=0.02)
    assert np.max(np.abs(w - expected)) < 0.03 * np.abs(expected).max()


QUICK_FAST = ("numerics.fast.rail_element_length=0.6", "numerics.fast.time_step=1e-3",
              "numerics.fast.tube_time_step=1e-3")
LAND = ("--mooring-spacing", "none", "--length", "120", "--sea", "calm", "--pre-run", "0", "--speed", "180",
        "--irregularity", "defect")


def test_couplers_of_zero_stiffness_are_independent_cars(tmp_path):
    common = ("--length", "120", "--mooring-spacing", "40", "--pre-run", "60", "--seed", "3")
    independent = _run(tmp_path, "independent", "train.cars=2", *QUICK_FAST, common=common)
    coupled = _run(tmp_path, "coupled", "train.cars=2", "train.coupling=coupled", "train.coupler_stiffness=0",
                   "train.coupler_damping=0", *QUICK_FAST, common=common)
    # the same equations; only the static loads are computed another way (a solve, not a quarter of
    # the weight), which moves the records at round-off, amplified to ~1e-7 of the acceleration
    # record's largest value as a one-ulp change of any input is (docs/performance.md)
    for name in ("carbody_displacement", "carbody_acceleration", "wheel_rail_force", "sft_displacement"):
        a, b = independent[name].values.astype(float), coupled[name].values.astype(float)
        assert np.max(np.abs(a - b)) <= 1e-6 * np.max(np.abs(a)), name


def test_far_apart_cars_ride_as_one_car_shifted_in_time(tmp_path):
    """Land track, a dip 60 m in, two cars 50 m apart at 50 m/s: each car's wheel forces over the dip
    are the single car's, the second's one second later. What couples them is the rail, whose
    deflection under one car has died out long before the other (e^-(beta 30 m)). What separates
    them: the window's ends (a 20 m margin: 1e-5 of the dip's force for the first car) and, for the
    second, a start transient that it met 1 s before the dip instead of 1.2 s (2e-4 of it)."""
    settings = (*QUICK_FAST, "numerics.fast.track_margin=20", "irregularity.defect.position=60")
    single = _run(tmp_path, "one", *settings, common=LAND)
    train = _run(tmp_path, "two", "train.cars=2", "train.car_spacing=50", *settings, common=LAND)
    rate, shift = 200.0, 200               # samples per second; 50 m / 50 m/s
    f1 = single.wheel_rail_force.values[:, 0].astype(float)
    f2 = train.wheel_rail_force.values.astype(float)
    p0 = float(single.static_wheel_load)
    over = slice(int(1.0 * rate), int(2.2 * rate))   # the first car's wheels over the dip, and after
    dip = np.max(np.abs(f1[over] - p0))
    assert dip > 0.2 * p0                             # the dip is felt
    np.testing.assert_allclose(f2[over, 0], f1[over], atol=5e-5 * dip)
    later = slice(over.start + shift, over.stop + shift)
    np.testing.assert_allclose(f2[later, 1], f1[over], atol=5e-4 * dip)
