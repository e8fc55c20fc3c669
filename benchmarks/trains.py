"""Benchmark: what a car costs. Trains of 1, 2, 4, 8 and 16 cars through the default case.

    python benchmarks/trains.py                          # fast solver, the default 1500 m tunnel
    python benchmarks/trains.py --cars 1 8 --repeat 5 --set tunnel.length=300
    python benchmarks/trains.py --cars 1 --repeat 10 --pythonpath OLD/src     # one car: OLD's sftrail vs this one

Each run is a whole ``sftrail simulate`` process (imports and the compiled loop's loading
included), repeated ``--repeat`` times, the median reported, with the run's own passage steps
and wall time from the file: wall time per passage step and per car-step, and peak memory.
The cost per step grows with the train because the travelling track window spans the whole
train plus its margins, and the contact problem has four wheels per car.

With ``--pythonpath``, the one-car run is also timed with that source tree first on the path
(e.g. a checkout of the previous main), alternating the two commands in one invocation so that
the ratio holds on a noisy machine.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import tempfile
from pathlib import Path

import netCDF4

from _measure import measure


def simulate(out: Path, cars: int | None, settings: list[str]) -> list[str]:
    """The command of one run; ``cars`` None: no --cars option (a baseline from before trains)."""
    return [sys.executable, "-m", "sftrail", "simulate", "-o", str(out), "-q",
            *(["--cars", str(cars)] if cars else []), *(x for s in settings for x in ("--set", s))]


def attributes(path: Path) -> tuple[int, float]:
    with netCDF4.Dataset(path) as ds:
        return int(ds.passage_steps), float(ds.wall_time_s)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cars", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--pythonpath", help="a source tree (its src/) to time the one-car run against")
    args = p.parse_args(argv)
    print(f"machine: {platform.node()} ({os.cpu_count()} cores), python {platform.python_version()}")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.nc"
        measure(simulate(out, 1, args.set))     # fills numba's cache
        print(f"{'cars':>5s} {'wall s':>8s} {'in-run s':>9s} {'steps':>7s} {'us/step':>8s} {'us/car-step':>12s} "
              f"{'peak MB':>8s}")
        one = None
        for cars in args.cars:
            walls, mems, inner = [], [], []
            for _ in range(args.repeat):
                wall, mem = measure(simulate(out, cars, args.set))
                steps, in_run = attributes(out)
                walls.append(wall)
                mems.append(mem)
                inner.append(in_run)
            wall, in_run = statistics.median(walls), statistics.median(inner)
            per_step = 1e6 * in_run / steps
            one = per_step if cars == 1 else one
            print(f"{cars:5d} {wall:8.2f} {in_run:9.2f} {steps:7d} {per_step:8.1f} {per_step / cars:12.1f} "
                  f"{max(mems):8.0f}" + (f"   x{per_step / one:.1f} of one car's step" if one else ""))
        if args.pythonpath:
            cmd = simulate(out, 1, args.set)
            old_cmd = ["env", f"PYTHONPATH={args.pythonpath}", *simulate(out, None, args.set)]

            def measure_old():
                return measure(old_cmd)[0]

            measure_old()                                               # its cache
            old, new = [], []
            for _ in range(args.repeat):
                old.append(measure_old())
                new.append(measure(cmd)[0])
            print(f"one car, whole process: baseline {statistics.median(old):.2f} s, this tree "
                  f"{statistics.median(new):.2f} s, ratio new/baseline {statistics.median(new) / statistics.median(old):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
