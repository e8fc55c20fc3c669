"""Average-acceleration Newmark against the exact response of a harmonically forced SDOF."""

import numpy as np
import pytest

from sftrail.numerics.newmark import integrate_linear


def exact_sdof(m, c, k, f0, omega, t):
    """Exact u(t) of m u'' + c u' + k u = f0 sin(omega t) from rest."""
    wn = np.sqrt(k / m)
    zeta = c / (2 * m * wn)
    wd = wn * np.sqrt(1 - zeta**2)
    r = omega / wn
    den = (1 - r**2) ** 2 + (2 * zeta * r) ** 2
    a = f0 / k * (1 - r**2) / den           # sin coefficient
    b = -f0 / k * 2 * zeta * r / den        # cos coefficient
    # homogeneous part fitted to u(0) = 0, u'(0) = 0
    c1 = -b
    c2 = (zeta * wn * c1 - a * omega) / wd
    return a * np.sin(omega * t) + b * np.cos(omega * t) + np.exp(-zeta * wn * t) * (c1 * np.cos(wd * t) + c2 * np.sin(wd * t))


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_forced_sdof_converges_second_order(zeta):
    m, k, f0, omega = 2.0, 800.0, 10.0, 13.0
    c = 2 * zeta * np.sqrt(k * m)
    errors = []
    for dt in (2e-3, 1e-3):
        n = int(round(3.0 / dt))
        u = integrate_linear(m, c, k, lambda t: f0 * np.sin(omega * t), [0.0], [0.0], dt, n)[0][:, 0]
        t = np.arange(n + 1) * dt
        errors.append(np.max(np.abs(u - exact_sdof(m, c, k, f0, omega, t))))
    peak = f0 / k * 10
    assert errors[1] < 1e-3 * peak
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.1)


def test_free_vibration_amplitude_is_conserved():
    """No numerical damping: the undamped oscillator keeps its energy exactly."""
    m, k = 1.0, 100.0
    dt = 0.05  # coarse: 12.6 steps per period
    u, v = integrate_linear(m, 0.0, k, lambda t: 0.0, [0.01], [0.0], dt, 2000)
    energy = 0.5 * k * u[:, 0] ** 2 + 0.5 * m * v[:, 0] ** 2
    np.testing.assert_allclose(energy, 0.5 * k * 0.01**2, rtol=1e-10)
