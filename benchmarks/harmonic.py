"""The wheel-rail force over a harmonic irregularity: the time-domain solvers against the
frequency-domain receptance solution (sftrail.analysis.receptance), in steady state.

    python benchmarks/harmonic.py                    # fast solver, speeds x wavelengths, and the P2 sweep
    python benchmarks/harmonic.py --reference        # the reference solver too (about 40 s a case)

Land track of ``--length`` m (no tube: at these frequencies it would not move), calm sea,
amplitude ``--amplitude`` m (Hertz nearly linear). For each case: the dynamic force amplitude of
each wheel from the receptances (with and without the load's motion) and from the solver, and
the largest relative difference of the complex amplitudes over the wheels, and Newmark's
period error (w dt)^2 / 12 at the solver's time step, which is what the fast solver's default
5e-4 s step adds (it converges at second order: tests/test_receptance.py). Exit status 1 if
the reference solver differs from the receptance solution by more than ``--tolerance``.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from sftrail.analysis import receptance
from sftrail.config import load_config
from sftrail.params import Model

SPEEDS = (200.0, 240.0, 280.0, 320.0)          # km/h
WAVELENGTHS = (1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0)   # m


def model(solver: str, speed_kmh: float, length: float) -> Model:
    return Model.from_config(load_config(None, [
        "tunnel.mooring_spacing=none", f"tunnel.length={length}", "sea.state=calm", "run.pre_run=0",
        f"numerics.solver={solver}", "output.rate=2000", f"run.speed={speed_kmh}"]))


def compare(solver: str, speed_kmh: float, wavelength: float, amplitude: float, length: float) -> dict:
    m = model(solver, speed_kmh, length)
    v = m.run.speed
    moving = receptance.harmonic_forces(m, wavelength, amplitude, v)
    standing = receptance.harmonic_forces(m, wavelength, amplitude, v, moving=False)
    solved = receptance.time_domain_forces(m, wavelength, amplitude)
    dt = (m.numerics.fast if m.numerics.solver == "fast" else m.numerics.reference).time_step
    return {"speed": speed_kmh, "wavelength": wavelength, "frequency": v / wavelength,
            "period_error": (2 * np.pi * v / wavelength * dt) ** 2 / 12,
            "fd": np.abs(moving), "standing": np.abs(standing), "td": np.abs(solved),
            "error": float(np.max(np.abs(solved - moving) / np.abs(moving))),
            "error_standing": float(np.max(np.abs(solved - standing) / np.abs(standing)))}


def p2_sweep(solver: str, speed_kmh: float, amplitude: float, length: float, frequencies) -> tuple[float, float]:
    """The frequency of the largest leading-wheel force over ``frequencies`` (Hz), from the solver and
    from the receptances, refined by a parabola through the largest three."""
    m = model(solver, speed_kmh, length)
    v = m.run.speed
    fd = [abs(receptance.harmonic_forces(m, v / f, amplitude, v)[0]) for f in frequencies]
    td = [abs(receptance.time_domain_forces(m, v / f, amplitude)[0]) for f in frequencies]
    return peak(frequencies, td), peak(frequencies, fd)


def peak(x, y) -> float:
    i = int(np.clip(np.argmax(y), 1, len(y) - 2))
    a, b, c = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
    return float(-b / (2 * a))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--reference", action="store_true", help="also the reference solver (slow)")
    p.add_argument("--amplitude", type=float, default=1e-5)
    p.add_argument("--length", type=float, default=150.0)
    p.add_argument("--tolerance", type=float, default=0.005, help="for the reference solver")
    args = p.parse_args(argv)
    worst = 0.0
    print("| solver | v (km/h) | λ (m) | f (Hz) | |p| receptance (N), wheels 1, 2 | |p| solver (N) | difference "
          "| (ωΔt)²/12 | difference from standing wheels |")
    print("|---|---|---|---|---|---|---|---|---|")
    solvers = ["fast"] + (["reference"] if args.reference else [])
    for solver in solvers:
        cases = [(v, lam) for v in SPEEDS for lam in WAVELENGTHS]
        if solver == "reference":
            cases = [(200.0, 1.0), (320.0, 1.0), (320.0, 1.5), (320.0, 2.0), (320.0, 3.0), (200.0, 20.0)]
        for v, lam in cases:
            r = compare(solver, v, lam, args.amplitude, args.length)
            if solver == "reference":
                worst = max(worst, r["error"])
            print(f"| {solver} | {v:g} | {lam:g} | {r['frequency']:.1f} | {r['fd'][0]:.1f}, {r['fd'][1]:.1f} | "
                  f"{r['td'][0]:.1f}, {r['td'][1]:.1f} | {r['error']:.2%} | {r['period_error']:.2%} | "
                  f"{r['error_standing']:.2%} |", flush=True)
    frequencies = np.arange(35.0, 62.5, 2.5)
    td_peak, fd_peak = p2_sweep("fast", 320.0, args.amplitude, args.length, frequencies)
    print(f"\nP2 resonance at 320 km/h (leading wheel, {frequencies[0]:g}-{frequencies[-1]:g} Hz): "
          f"fast solver {td_peak:.2f} Hz, receptances {fd_peak:.2f} Hz")
    if args.reference:
        print(f"reference solver: largest difference {worst:.2%} (tolerance {args.tolerance:.1%})")
    return 0 if worst <= args.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
