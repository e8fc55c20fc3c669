"""Convergence study of the fast solver's discretisation (how its defaults were chosen).

    python benchmarks/convergence.py

Each variant changes one setting of ``numerics.fast`` and is compared with a finer run of the
fast solver (time step 1e-4 s, tube step 5e-4 s; rail elements 0.2 m as the paper's), on a
300 m tunnel with the paper's 600 s pre-run: the land track at 200 and 320 km/h, and L_m =
25 m in the rough sea at 320 km/h. Printed: the largest relative difference of each metric
(minimum wheel force relative to the static load, as in benchmarks/agreement.py).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

BASE = ["--length", "300", "--pre-run", "600", "-q"]
CASES = {
    "land, 200 km/h": ["--mooring-spacing", "none", "--speed", "200"],
    "land, 320 km/h": ["--mooring-spacing", "none", "--speed", "320"],
    "L_m 25, rough, 320 km/h": ["--mooring-spacing", "25", "--speed", "320", "--sea", "rough"],
}


def fast(**settings) -> list[str]:
    return [x for key, value in settings.items() for x in ("--set", f"numerics.fast.{key}={value}")]


VARIANTS = {
    "fine (1e-4 s)": fast(time_step=1e-4, tube_time_step=5e-4),
    "default": [],
    "time step 1e-3 s": fast(time_step=1e-3, tube_time_step=3e-3),
    "rail 0.3 m": fast(rail_element_length=0.3),
    "rail 0.6 m": fast(rail_element_length=0.6),
    "margin 10 m": fast(track_margin=10),
    "tube 2.5 m": fast(tunnel_element_length=2.5),
    "tube step 5e-4 s": fast(tube_time_step=5e-4),
    "wave grid 0.01 s": fast(wave_grid_step=0.01),
}


def metrics(path: Path):
    with xr.open_dataset(path) as d:
        return (np.r_[float(d.max_carbody_displacement), float(d.max_carbody_acceleration),
                      float(d.max_sft_displacement.max()), d.max_wheel_rail_force.values,
                      d.min_wheel_rail_force.values], float(d.static_wheel_load))


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        print(f"{'case':26s} {'variant':18s} {'carbody z':>10s} {'carbody a':>10s} {'tube z':>10s} "
              f"{'max P':>10s} {'min P/P0':>10s}")
        for case, args in CASES.items():
            out = {}
            for variant, extra in VARIANTS.items():
                path = Path(tmp) / f"{len(out)}.nc"
                subprocess.run([sys.executable, "-m", "sftrail", "simulate", "-o", str(path), *BASE, *args, *extra],
                               check=True)
                out[variant] = metrics(path)
            ref, p0 = out["fine (1e-4 s)"]
            for variant in list(VARIANTS)[1:]:
                x, _ = out[variant]
                with np.errstate(invalid="ignore", divide="ignore"):
                    rel = np.abs(x - ref) / np.abs(ref)
                rel[7:] = np.abs(x - ref)[7:] / p0
                rel = np.nan_to_num(rel)
                print(f"{case:26s} {variant:18s} {rel[0]:10.1e} {rel[1]:10.1e} {rel[2]:10.1e} "
                      f"{rel[3:7].max():10.1e} {rel[7:].max():10.1e}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
