"""Frequency-domain tunnel response and the design chart against closed forms.

With closely spaced moorings the tube is a beam on an elastic foundation k_f = k_m / L_m. In a
beam sea (every point loaded in phase) and far from the shores (the end effect decays over
(4 EI / k_f)^(1/4), about 95 m at L_m = 10 m, against 750 m to the middle) the tube moves as
one oscillator per metre: m u'' + c u' + k_f u = (1 + Ca) rho A du/dt, with the Rayleigh
damping c = alpha m_tube + beta k_f of the uniform motion (no drag: Cd = 0).
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from conftest import one_period_reference_record
from sftrail.analysis import design
from sftrail.solvers import frequency_response as fr
from sftrail.config import load_config
from sftrail.params import Model
from sftrail.model.excitation import excitation

SHARE = 0.5   # the modelled rail line carries half the tube (docs/model.md)


def model(**overrides):
    cfg = load_config(None, [f"{k}={v}" for k, v in overrides.items()])
    return Model.from_config(cfg)


def airy_vertical_velocity(amplitude, omega, depth, water_depth, g):
    """|w| = a w sinh(k (h - d)) / sinh(k h), k from w^2 = g k tanh(k h), written out here."""
    k = np.array([brentq(lambda k, w=w: g * k * np.tanh(k * water_depth) - w**2, 1e-8, 10 * w**2 / g + 1)
                  for w in omega])
    return amplitude * omega * np.sinh(k * (water_depth - depth)) / np.sinh(k * water_depth)


def oscillator_std(m: Model, loads, alpha, beta):
    t = m.tunnel
    rho, g = m.sea.water_density, m.sea.gravity
    area = np.pi * t.outer_diameter**2 / 4
    ca = m.hydro.added_mass_coefficient
    mass = SHARE * (t.mass_per_length + ca * rho * area) + m.track.mass_per_length
    k_f = SHARE * t.mooring_stiffness / t.mooring_spacing
    c = SHARE * (alpha * t.mass_per_length + beta * t.mooring_stiffness / t.mooring_spacing)
    w = loads.omega
    u = airy_vertical_velocity(loads.amplitude, w, t.depth, t.water_depth, g)
    force = SHARE * (1 + ca) * rho * area * w * u
    response = force / np.abs(k_f - mass * w**2 + 1j * w * c)
    return np.sqrt(0.5 * np.sum(response**2)), np.sqrt((k_f + SHARE * t.bending_stiffness * (np.pi / t.length) ** 4)
                                                       / mass) / (2 * np.pi)


@pytest.mark.parametrize("period", [5.0, 9.0])
def test_beam_sea_on_dense_moorings_is_one_oscillator(period):
    m = model(**{"tunnel.mooring_spacing": 10, "hydrodynamics.drag_coefficient": 0, "sea.heading": 90,
                 "sea.states.operational.peak_period": period})
    system = fr.tube_system(m, 5.0)
    loads = excitation(m).loads
    alpha, beta, _ = system.rayleigh
    expected, _ = oscillator_std(m, loads, alpha, beta)
    sigma = fr.displacement_std(m, system, loads, [750.0])
    assert float(sigma[0]) == pytest.approx(expected, rel=1e-4)   # measured 3e-5


def test_design_chart_first_wet_mode_is_the_foundation_frequency():
    m = model(**{"hydrodynamics.drag_coefficient": 0, "sea.heading": 90})
    chart = design.chart(m, [10.0, 20.0], [5.0], limit=1.0)
    for i, spacing in enumerate((10.0, 20.0)):
        mi = model(**{"tunnel.mooring_spacing": spacing, "hydrodynamics.drag_coefficient": 0})
        system = fr.tube_system(mi, 5.0)
        _, f1 = oscillator_std(mi, excitation(mi).loads, *system.rayleigh[:2])
        assert chart.first_wet_frequency[i] == pytest.approx(f1, rel=1e-5)   # measured 3e-6


def test_design_chart_holds_the_largest_std_along_the_tube():
    m = model(**{"tunnel.length": 600, "hydrodynamics.drag_coefficient": 0})
    chart = design.chart(m, [50.0, 100.0], [5.0, 8.0], limit=1.0)
    case = model(**{"tunnel.length": 600, "hydrodynamics.drag_coefficient": 0, "tunnel.mooring_spacing": 100,
                    "sea.states.operational.peak_period": 8.0})
    system = fr.tube_system(case, 5.0)
    along = fr.displacement_std(case, system, excitation(case).loads, np.arange(5.0, 600.0, 5.0))
    assert chart.displacement_std[1, 1] == pytest.approx(along.max(), rel=1e-12)
    # moorings at 100 ... 500 m: the tube is symmetric, the largest value comes twice (x and L - x);
    # the chart names the first from x = 0 of those equal to the largest to the last bits
    np.testing.assert_allclose(along, along[::-1], rtol=1e-9)
    first = np.flatnonzero(along >= along.max() * (1 - 1e-9))[0]
    assert chart.worst_position[1, 1] == pytest.approx(5.0 + 5.0 * first)
    assert chart.worst_position[1, 1] <= 300.0


def test_largest_safe_spacing_counts_only_unbroken_safe_spacings():
    spacing = [10, 20, 30, 40]
    sigma = np.array([[0.1, 0.1, 2.0],
                      [0.2, 0.9, 2.0],
                      [0.5, 1.5, 2.0],
                      [0.9, 0.5, 2.0]])   # column 1 dips back under the limit at 40 m: not counted
    safe = design.largest_safe_spacing(spacing, sigma, 1.0)
    np.testing.assert_array_equal(safe, [40.0, 20.0, np.nan])


@pytest.mark.slow
def test_the_sensitivity_fast_path_is_the_time_domain_std_at_a_sample_point(tmp_path):
    """The tube's std of a frequency-domain sensitivity point (design.tube_answers, inputs away
    from the defaults) against the reference solver's Newmark integration of the whole
    track-tube structure over one full repeat period (1024 s) after a pre-run whose second half
    is one period too: the same point's time-domain answer, without sampling error."""
    point = ["hydrodynamics.drag_coefficient=1.1", "tunnel.damping_ratio=0.04", "tunnel.mooring_stiffness=8.0e+7",
             "tunnel.length=200", "tunnel.mooring_spacing=50", "run.pre_run=2048",
             "run.points=[" + ", ".join(f"{x:g}" for x in np.arange(5.0, 200.0, 5.0)) + "]"]
    record = one_period_reference_record(tmp_path, point, 2.5)
    answer = design.tube_answers(Model.from_config(load_config(None, point)), [50.0], 0.01)
    time_domain = record.std(axis=0).max()
    print(f"tube std: frequency domain {answer['tube_displacement_std']:.6e} m, time domain {time_domain:.6e} m")
    # what is left is Newmark's period error at 0.05 s and the two meshes, as in test_fast's check
    assert answer["tube_displacement_std"] == pytest.approx(time_domain, rel=1e-4)
