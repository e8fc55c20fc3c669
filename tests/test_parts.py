"""The compiled parts both solvers step with (contact.py, newmark.py, beam.py, irregularity.py)
against closed forms, and the guard that keeps the fast kernel's numba cache in step with them."""

import numpy as np
import pytest
from scipy.optimize import brentq

from sftrail.numerics import beam, newmark
from sftrail.model import contact
from sftrail.solvers.fast import builders, cache, kernel

G = 5.18e-8  # m N^-2/3, the wheel's Hertz constant


def test_hertz_law_and_its_slope():
    d = np.array([-1e-4, 0.0, 1e-5, 4e-5])
    np.testing.assert_allclose(contact.hertz_force(d, G), [0.0, 0.0, (1e-5 / G) ** 1.5, (4e-5 / G) ** 1.5])
    h = 1e-9
    slope = (contact.hertz_force(d[2:] + h, G) - contact.hertz_force(d[2:] - h, G)) / (2 * h)
    np.testing.assert_allclose(contact.hertz_stiffness(d[2:], G), slope, rtol=1e-6)
    assert contact.static_indentation(68745.0, G) == pytest.approx(G * 68745.0 ** (2 / 3))


def solve(gap, compliance, rail, vehicle, p, tolerance, max_iterations, block=None):
    n = p.size
    block = n if block is None else block
    return contact.solve_contacts(gap, compliance, rail, vehicle, p, G, tolerance, max_iterations, block,
                                  np.zeros((block, block)), np.zeros(n), np.zeros(n))


def test_block_newton_of_a_train_finds_the_coupled_fixed_point():
    """Eight wheels (two cars) whose rail couples the cars' neighbouring wheels: Newton in blocks of
    four converges to the same forces as exact Newton on all eight, and both satisfy the Hertz
    equations p = F(gap - C p) that scipy's root finder solves independently."""
    from scipy.optimize import fsolve
    rng = np.random.default_rng(5)
    x = np.array([0.0, 2.5, 17.5, 20.0, 25.0, 27.5, 42.5, 45.0])
    rail = 1.5e-9 * np.exp(-np.abs(x[:, None] - x[None, :]) / 1.2)      # decaying rail coupling, m/N
    compliance = rail + np.diag(rng.uniform(1e-10, 2e-10, 8))
    gap = rng.uniform(4e-4, 6e-4, 8)
    hertz = lambda p: np.maximum(gap - compliance @ p, 0.0) ** 1.5 / G ** 1.5  # noqa: E731
    exact = fsolve(lambda p: p - hertz(p), np.full(8, 7e4), xtol=1e-13)
    results = []
    for block in (8, 4):
        p = np.full(8, 7e4)
        iterations, change = solve(gap, compliance, rail, np.zeros((0, 8)), p, 1e-13, 100, block)
        assert 0 < iterations < 100 and change < 1e-13
        results.append(p)
    np.testing.assert_allclose(results[0], exact, rtol=1e-8)
    np.testing.assert_allclose(results[1], exact, rtol=1e-8)
    assert contact.newton_block(4, 1) == 4 and contact.newton_block(32, 8) == 4


def test_one_contact_on_a_spring_solves_its_scalar_equation():
    """One wheel, compliance c (track + wheel) and free gap g: p = ((g - c p) / G)^1.5, whose root
    brentq finds independently; Newton stops by Eq. 20 on c dp."""
    c, gap = 1.2e-8, 1.5e-3
    exact = brentq(lambda p: p - (max(gap - c * p, 0.0) / G) ** 1.5, 0.0, gap / c)
    p = np.array([5e4])
    iterations, change = solve(np.array([gap]), np.array([[c]]), np.array([[c]]), np.zeros((0, 1)), p, 1e-12, 50)
    assert 0 < iterations < 20 and change < 1e-12
    assert p[0] == pytest.approx(exact, rel=1e-9)


def test_a_wheel_above_the_rail_carries_nothing_and_a_hopeless_iteration_says_so():
    p = np.array([1e4])
    iterations, _ = solve(np.array([-1e-3]), np.array([[1e-8]]), np.array([[1e-8]]), np.zeros((0, 1)), p, 1e-10, 50)
    assert iterations > 0 and p[0] == 0.0
    p = np.array([0.0])
    iterations, change = solve(np.array([2e-3]), np.array([[1e-8]]), np.array([[1e-8]]), np.zeros((0, 1)), p, 1e-30, 2)
    assert iterations == contact.NOT_CONVERGED and change > 0


def test_lift_offs_are_counted_once_per_loss_of_contact():
    p_max, p_min = np.zeros(2), np.full(2, 1e9)
    steps, events, in_contact = np.zeros(2, dtype=np.int64), np.zeros(2, dtype=np.int64), np.ones(2, dtype=bool)
    for forces in ([5.0, 1.0], [0.0, 2.0], [0.0, 3.0], [4.0, 0.0], [0.0, 1.0]):
        contact.count_lift_off(np.array(forces), p_max, p_min, steps, events, in_contact)
    assert list(steps) == [3, 1] and list(events) == [2, 1]
    assert list(p_max) == [5.0, 3.0] and list(p_min) == [0.0, 0.0]


def test_newmark_end_of_step_is_exact_for_constant_acceleration():
    """Average acceleration: a body under a constant acceleration g, stepped exactly as
    u1 = u + v dt + g dt^2 / 2, ends with v + g dt and acceleration g."""
    nm = newmark.Newmark(0.01)
    u, v, g = 0.3, -1.2, 9.81
    u1 = u + v * nm.dt + 0.5 * g * nm.dt**2
    v1, a1 = newmark.end_of_step(nm.coefficients(), u, v, g, u1)
    assert a1 == pytest.approx(g, rel=1e-9) and v1 == pytest.approx(v + g * nm.dt, rel=1e-12)
    general = newmark.Newmark(0.01, beta=0.3025, gamma=0.6)      # gamma is honoured, not assumed 1/2
    a_expected = general.a0 * (u1 - u) - general.a2 * v - general.a3 * g
    v2, a2 = newmark.end_of_step(general.coefficients(), u, v, g, u1)
    assert a2 == pytest.approx(a_expected) and v2 == pytest.approx(v + 0.01 * (0.4 * g + 0.6 * a_expected))


def test_hermite_shape_functions_interpolate_a_cubic_exactly():
    """Nodal values and slopes of w(s) = 1 + 2 s - s^2 + 0.5 s^3 on an element of 0.6 m
    reproduce w everywhere inside (the cubics' defining property)."""
    length = 0.6
    w = lambda s: 1 + 2 * s - s**2 + 0.5 * s**3                      # noqa: E731
    dw = lambda s: 2 - 2 * s + 1.5 * s**2                            # noqa: E731
    nodal = np.array([w(0.0), dw(0.0), w(length), dw(length)])
    xi = np.linspace(0.0, 1.0, 11)
    np.testing.assert_allclose(beam.shape_functions(xi, length) @ nodal, w(xi * length), rtol=1e-13)
    out = np.empty(4)
    beam.hermite(0.25, length, out)
    assert out[0] + out[2] == pytest.approx(1.0)


def test_the_kernel_cache_is_dropped_when_a_part_changes(monkeypatch, tmp_path):
    """numba would not notice a changed part; the stamp of the parts' sources does. (A stand-in
    cache, so that the real kernel's stays.)"""
    flushed = []

    class Cache:
        cache_path = str(tmp_path)

        def flush(self):
            flushed.append(1)

    class Function:
        _cache = Cache()

    functions = (Function(), Function())
    assert cache.refresh(functions) is True and len(flushed) == 2          # no stamp yet: dropped
    assert cache.refresh(functions) is False and len(flushed) == 2         # in step: kept
    assert (tmp_path / cache.STAMP).read_text() == cache.parts_digest()
    assert cache.refresh(functions, digest="a part changed") is True and len(flushed) == 4
    assert cache.refresh(kernel.CACHED) is False   # the real kernel's stamp, written at import, holds


@pytest.mark.parametrize("coupling", ["coupled", "independent"])
def test_the_vehicle_parts_march_a_train_as_newmark_does(coupling):
    """The kernel's vehicle half-steps (free response, then the wheel forces through the compliance)
    against a dense Newmark march of M q'' + C q' + K q = g + B p(t): a coupled train of unequal
    cars (the dense path), and the same cars uncoupled (the per-car blocks)."""
    from conftest import model
    from sftrail.model import vehicle

    m = model("train.cars=3", f"train.coupling={coupling}", "train.carbody_masses=[60000, 40000, 45000]")
    vm = vehicle.train_matrices(m.vehicle, m.train, 0.0)   # no weight: the motion is all the forces'
    dt, n_steps, w = 5e-4, 400, vm.wheel_dofs.size
    nm = newmark.Newmark(dt)
    inverse = np.linalg.inv(nm.effective(vm.stiffness, vm.damping, vm.mass))
    compliance = np.ascontiguousarray(inverse[:, vm.wheel_dofs])
    rng = np.random.default_rng(2)
    phase, amplitude = rng.uniform(0, 2 * np.pi, w), rng.uniform(1e3, 5e3, w)
    p_of = lambda t: amplitude * np.sin(2 * np.pi * 7.0 * t + phase) * (t > 0)  # noqa: E731
    q = np.zeros(vm.gravity_load.size)
    mass = np.diag(vm.mass).copy()
    train = kernel.Train(
        wheel_dofs=vm.wheel_dofs, carbody_dofs=vm.carbody_dofs, bounce_dofs=vm.bounce_dofs, effective_inverse=inverse,
        compliance=compliance, mass=mass, damping=np.ascontiguousarray(vm.damping), gravity=vm.gravity_load.copy(),
        q=q.copy(), qd=np.zeros(q.size), qdd=np.zeros(q.size), q_start=q.copy(), carbody0=q[vm.carbody_dofs].copy(),
        limit=1.0, independent=coupling == "independent")
    steps = kernel.Steps(n=n_steps, dt=dt, newmark=nm.coefficients(), stride=1, speed=0.0, offsets=np.zeros(w),
                         wave_t0=0.0, wave_step=1.0, substeps=1, tube_newmark=nm.coefficients())
    work = kernel.scratch(window_dofs=1, tube_dofs=1, vehicle_dofs=q.size, wheels=w, points=0, sleepers=0, block=1)
    marched = [q.copy()]
    for step in range(1, n_steps + 1):
        kernel._free_vehicle(steps, train, work)
        work.p[:] = p_of(step * dt)
        assert kernel._finish_vehicle(steps, train, work) == -1
        marched.append(train.q.copy())
    b = np.zeros((q.size, w))
    b[vm.wheel_dofs, np.arange(w)] = 1.0
    dense, _ = newmark.integrate_linear(vm.mass, vm.damping, vm.stiffness, lambda t: vm.gravity_load + b @ p_of(t),
                                        q, np.zeros(q.size), dt, n_steps)
    motion = np.abs(dense - q).max()
    assert motion > 1e-5                                  # the forces move the train
    np.testing.assert_allclose(np.array(marched), dense, rtol=0, atol=1e-10 * motion)   # round-off over 400 steps


def test_the_windows_inverse_band_holds_the_inverse_to_its_reach():
    from conftest import model
    from sftrail.model import window
    from sftrail.numerics.banded import BandedCholesky

    m = model(quick=False)
    win = window.track_window(m.track, 0.6, 120)
    chol = BandedCholesky(newmark.Newmark(5e-4).effective(win.stiffness, win.damping, win.mass))
    dense = np.linalg.inv(newmark.Newmark(5e-4).effective(win.stiffness, win.damping, win.mass).toarray())
    middle = win.rail_rows[win.rail_rows.shape[0] // 2]
    reach = builders._reach(chol, middle[middle >= 0])
    assert 0 < reach < win.n // 4                         # a band, not the whole matrix
    band = builders._band_of_inverse(chol, reach, chunk=37)   # chunks that do not divide n
    i, d = np.indices(band.shape)
    j = i + d - reach
    inside = (j >= 0) & (j < win.n)
    np.testing.assert_allclose(band[inside], dense[i[inside], j[inside]], rtol=1e-9, atol=1e-12 * np.abs(dense).max())
    assert not band[~inside].any()
    # beyond the reach of a middle rail row the inverse is below the tolerance of its diagonal
    r = int(middle[middle >= 0][0])
    far = np.abs(np.arange(win.n) - r) > reach
    assert np.all(np.abs(dense[r, far]) <= 1e-16 * abs(dense[r, r]))   # 1e-17 by the banded solve; LAPACK inv differs at round-off
