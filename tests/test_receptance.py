"""The wheel-rail force, proven: both time-domain solvers against the frequency-domain
receptance solution of a harmonic irregularity (sftrail.analysis.receptance), the receptances against
closed forms and finite elements, and the deterministic defect's symmetry."""

import numpy as np
import pytest

from sftrail.numerics import beam
from sftrail import outputs
from sftrail.analysis import receptance
from sftrail.config import load_config
from sftrail.params import Model

AMPLITUDE = 1e-5  # m: 10 um, the Hertz law nearly linear (dynamic force a few % of the static load)


def land(speed, solver="fast", length=150.0, *extra):
    return Model.from_config(load_config(None, [
        "tunnel.mooring_spacing=none", f"tunnel.length={length}", "sea.state=calm", "run.pre_run=0",
        f"numerics.solver={solver}", "output.rate=2000", f"run.speed={speed}", *extra]))


FINE = ("numerics.fast.time_step=1e-4", "numerics.fast.tube_time_step=1e-3")   # the paper's time step


def relative(a, b):
    return float(np.max(np.abs(np.asarray(a) - b) / np.abs(b)))


def test_the_exact_beam_element_is_the_cubic_element_at_rest_and_fine_elements_in_motion():
    track = land(200).track
    ei, m = track.rail_bending_stiffness, track.rail_mass_per_length
    static = receptance.beam_dynamic_stiffness(ei, m, 0.6, 1e-3)
    assert relative(static, beam.stiffness(ei, 0.6)) < 1e-8
    for f in (50.0, 500.0):           # condensed chain of 40 cubic elements with consistent mass
        w = 2 * np.pi * f
        n, l = 40, 0.6 / 40
        d = np.zeros((2 * n + 2, 2 * n + 2))
        for e in range(n):
            d[2 * e:2 * e + 4, 2 * e:2 * e + 4] += beam.stiffness(ei, l) - w * w * beam.consistent_mass(m, l)
        b = [0, 1, 2 * n, 2 * n + 1]
        i = [k for k in range(2 * n + 2) if k not in b]
        fe = d[np.ix_(b, b)] - d[np.ix_(b, i)] @ np.linalg.solve(d[np.ix_(i, i)], d[np.ix_(i, b)])
        exact = receptance.beam_dynamic_stiffness(ei, m, 0.6, w)
        assert np.max(np.abs(exact - fe)) / np.max(np.abs(exact)) < 1e-7


def test_the_smeared_track_is_the_beam_on_elastic_foundation_and_close_to_the_discrete_one():
    """At v = 0 the wavenumber integral equals the closed form 1/(8 EI lambda^3) of an infinite
    beam on a (complex, frequency-dependent) foundation; the discrete supports, averaged over a
    bay, are within 0.3 % of it below 100 Hz (0.6 m bays)."""
    track = land(200).track
    for f in (5.0, 50.0, 90.0):
        w = 2 * np.pi * f
        kappa = receptance.support_stiffness(track, w) / track.sleeper_spacing - track.rail_mass_per_length * w * w
        lam = (kappa / (4 * track.rail_bending_stiffness)) ** 0.25
        closed = 1.0 / (8 * track.rail_bending_stiffness * lam**3)
        smeared = receptance.smeared_receptance(track, w, 0.0, [0.0])[0]
        assert abs(smeared - closed) / abs(closed) < 1e-5
        discrete = receptance.averaged_track_receptance(track, w, [0.0])[0, 0]
        assert abs(discrete - closed) / abs(closed) < 3e-3


def test_the_static_limit_is_the_statics_of_the_half_vehicle():
    """At 0.1 Hz the wheel-rail force of a long harmonic equals the contact and track springs in
    series under the imposed profile, the vehicle following it (quasi-static: p -> 0 as the
    suspension carries the carbody over the profile without dynamic force)."""
    m = land(200)
    p = receptance.harmonic_forces(m, m.run.speed / 0.1, AMPLITUDE, m.run.speed)
    assert np.max(np.abs(p)) < 1e-3 * AMPLITUDE * receptance.contact_stiffness(m)


CASES = [(200.0, wavelength) for wavelength in (1.0, 2.0, 5.0, 20.0)] + \
        [(320.0, wavelength) for wavelength in (1.0, 1.5, 3.0, 10.0)]


@pytest.mark.parametrize("speed,wavelength", CASES)
def test_the_fast_solver_converges_to_the_receptance_solution(speed, wavelength):
    """At the paper's time step the fast solver's wheel forces equal the receptance solution's
    within 0.5 % (complex amplitude, every wheel), wavelengths 1-20 m (3-89 Hz)."""
    m = land(speed, "fast", 150.0, *FINE)
    expected = receptance.harmonic_forces(m, wavelength, AMPLITUDE, m.run.speed)
    solved = receptance.time_domain_forces(m, wavelength, AMPLITUDE)
    assert relative(solved, expected) < 5e-3


def test_the_default_time_step_error_is_second_order():
    """The default 5e-4 s step is the fast solver's only departure: its error at 89 Hz falls four
    times when the step halves (Newmark's (w dt)^2 / 12 period error)."""
    errors = []
    for dt in (5e-4, 2.5e-4):
        m = land(320, "fast", 150.0, f"numerics.fast.time_step={dt}", f"numerics.fast.tube_time_step={10 * dt}")
        expected = receptance.harmonic_forces(m, 1.0, AMPLITUDE, m.run.speed)
        errors.append(relative(receptance.time_domain_forces(m, 1.0, AMPLITUDE), expected))
    assert errors[0] < 0.03
    assert 3.0 < errors[0] / errors[1] < 5.0


def test_the_moving_load_term_is_needed_at_speed():
    """Without the load's motion (the plain moving-irregularity model) the prediction is 8 % off at
    320 km/h near the P2 resonance; with it, 0.1 %."""
    m = land(320, "fast", 150.0, *FINE)
    solved = receptance.time_domain_forces(m, 1.5, AMPLITUDE)
    standing = receptance.harmonic_forces(m, 1.5, AMPLITUDE, m.run.speed, moving=False)
    moving = receptance.harmonic_forces(m, 1.5, AMPLITUDE, m.run.speed)
    assert relative(solved, standing) > 0.05 and relative(solved, moving) < 5e-3


def test_the_p2_resonance_sits_where_the_receptances_put_it():
    """The frequency of the largest leading-wheel force over a sweep at 320 km/h, from the fast
    solver and from the receptances, refined by a parabola: within 0.3 Hz."""
    m = land(320, "fast", 150.0, *FINE)
    v = m.run.speed
    f = np.arange(38.0, 58.0, 3.0)
    td = [abs(receptance.time_domain_forces(m, v / fi, AMPLITUDE)[0]) for fi in f]
    fine = np.linspace(38.0, 56.0, 181)
    fd = [abs(receptance.harmonic_forces(m, v / fi, AMPLITUDE, v)[0]) for fi in fine]
    i = int(np.argmax(td))
    a, b, _ = np.polyfit(f[i - 1:i + 2], td[i - 1:i + 2], 2)
    assert abs(-b / (2 * a) - fine[int(np.argmax(fd))]) < 0.3
    assert 40.0 < fine[int(np.argmax(fd))] < 55.0


@pytest.mark.slow
@pytest.mark.parametrize("speed,wavelength", [(200.0, 1.0), (320.0, 1.5)])
def test_the_reference_solver_agrees_with_the_receptance_solution(speed, wavelength):
    """The paper's discretisation (0.2 m elements, 1e-4 s, the whole track): within 0.5 %."""
    m = land(speed, "reference", 100.0)
    expected = receptance.harmonic_forces(m, wavelength, AMPLITUDE, m.run.speed)
    solved = receptance.time_domain_forces(m, wavelength, AMPLITUDE)
    assert relative(solved, expected) < 5e-3


# ---- the single defect ----------------------------------------------------------------------

DEFECT = ["irregularity.spectrum=defect", "irregularity.defect.length=1.0", "irregularity.defect.position=60.0"]


def test_the_defect_profile_is_a_symmetric_raised_cosine():
    from sftrail.model import irregularity

    m = land(200, "fast", 150.0, *DEFECT, "irregularity.defect.amplitude=-1e-3")
    profile = irregularity.realise(m.irregularity, np.random.default_rng(0))
    s = np.linspace(0.0, 0.5, 51)
    np.testing.assert_allclose(profile(60.5 + s), profile(60.5 - s), atol=1e-12)
    assert profile(60.5) == pytest.approx(-1e-3, rel=1e-6)
    assert profile(59.9) == 0.0 and profile(61.1) == 0.0
    assert np.all(profile(np.linspace(60.0, 61.0, 101)) <= 0.0)


def test_a_zero_defect_is_the_smooth_track_to_the_bit():
    smooth = outputs.simulate(land(200, "fast", 100.0, "irregularity.spectrum=none"))
    flat = outputs.simulate(land(200, "fast", 100.0, *DEFECT, "irregularity.defect.amplitude=0"))
    for name in ("wheel_rail_force", "carbody_displacement", "wheelset_displacement"):
        np.testing.assert_array_equal(flat.variables[name].data, smooth.variables[name].data)


def test_a_small_bump_and_dip_answer_with_opposite_forces():
    """The linearised response is odd in the defect's amplitude: the force change of a 0.1 mm bump
    is minus that of a 0.1 mm dip to within the Hertz law's curvature (2 % of the change)."""
    base = outputs.simulate(land(200, "fast", 100.0, "irregularity.spectrum=none")).variables["wheel_rail_force"].data
    change = {}
    for sign in (1, -1):
        run = outputs.simulate(land(200, "fast", 100.0, *DEFECT, f"irregularity.defect.amplitude={sign * 1e-4}"))
        change[sign] = run.variables["wheel_rail_force"].data - base
    scale = np.max(np.abs(change[1]))
    assert scale > 1e3                                    # the defect is felt: kilonewtons
    assert np.max(np.abs(change[1] + change[-1])) < 0.02 * scale


def test_the_random_wheel_force_has_the_receptance_solutions_standard_deviation():
    """On the German spectrum (its variance scaled by 1e-4: linear, no lift-off) at 320 km/h, the
    fast solver's dynamic wheel force over the steady 1.46 km has the standard deviation of
    sigma^2 = int |H(Omega)|^2 S(Omega) dOmega, within the sampling of two seeds (observed 0.5 %)."""
    extra = ("irregularity.spectra.german-low.roughness=4.032e-11",)
    m = land(320, "fast", 1500.0, *extra)
    sigma, _ = receptance.random_forces(m)
    smooth = outputs.simulate(land(320, "fast", 1500.0, *extra, "irregularity.spectrum=none"))
    base, t = smooth.variables["wheel_rail_force"].data[:, 0], smooth.variables["time"].data   # one car
    keep = (t * m.run.speed > receptance.STEADY_FROM) & (t * m.run.speed < 1500.0)
    variance = np.zeros(4)
    for seed in (0, 1):
        run = outputs.simulate(land(320, "fast", 1500.0, *extra, f"run.seed={seed}"))
        variance += np.var((run.variables["wheel_rail_force"].data[:, 0] - base)[keep], axis=0) / 2
    assert relative(np.sqrt(variance), sigma) < 0.04
