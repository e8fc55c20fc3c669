"""Benchmark: one fast run at each speed and at tunnel lengths of 750, 1500 and 3000 m.

    python benchmarks/scaling.py

Whole ``sftrail simulate`` processes (imports included), median of ``--repeat``. The cost of a
run should grow linearly with the passage time (L + wheelbase) / v: the last column divides
the wall time, less the fixed cost of a run (a passage over zero length, extrapolated from the
lengths), by the passage time.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

from _measure import measure

WHEELBASE_SPAN = 20.0  # m, first to last wheelset (config vehicle section)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--speeds", default="200,240,280,320")
    p.add_argument("--lengths", default="750,1500,3000")
    args = p.parse_args(argv)
    speeds = [float(s) for s in args.speeds.split(",")]
    lengths = [float(s) for s in args.lengths.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "run.nc")

        def run(length, speed):
            cmd = [sys.executable, "-m", "sftrail", "simulate", "-o", out, "-q", "--length", str(length),
                   "--speed", str(speed)]
            measure(cmd)
            samples = [measure(cmd) for _ in range(args.repeat)]
            return statistics.median(w for w, _ in samples), max(m for _, m in samples)

        for length in lengths:
            for speed in (speeds if length == 1500 else [speeds[0]]):
                wall, mem = run(length, speed)
                rows.append((length, speed, (length + WHEELBASE_SPAN) / (speed / 3.6), wall, mem))
    at_first_speed = [(r[2], r[3]) for r in rows if r[1] == speeds[0]]
    passage, wall = np.array(at_first_speed).T
    slope, fixed = np.polyfit(passage, wall, 1)
    print(f"{'length m':>9s} {'speed km/h':>10s} {'passage s':>10s} {'wall s':>8s} {'peak MB':>8s} {'(wall-fixed)/passage':>21s}")
    for length, speed, t_pass, w, mem in rows:
        print(f"{length:9.0f} {speed:10.0f} {t_pass:10.2f} {w:8.2f} {mem:8.0f} {(w - fixed) / t_pass:21.4f}")
    print(f"fit over lengths at {speeds[0]:.0f} km/h: wall = {fixed:.2f} s + {slope:.4f} s per second of passage")
    return 0


if __name__ == "__main__":
    sys.exit(main())
