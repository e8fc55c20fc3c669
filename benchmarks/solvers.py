"""Benchmark: the default case with the reference and the fast solver, side by side.

    python benchmarks/solvers.py                 # the paper's default case (the reference takes ~30 min)
    python benchmarks/solvers.py --length 300    # a shorter tunnel, same discretisations

Both runs are whole ``sftrail simulate`` processes, started the way Snakemake starts a job
(imports and loading of the compiled step loop included), on the same machine in the same
invocation, so the ratio holds even on a noisy shared machine. The fast run is repeated
(``--repeat``) and its median reported; its first run also fills numba's on-disk cache.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import sys
import tempfile
from pathlib import Path

from _measure import measure


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--length", type=float, help="m, tunnel length (default: the configured 1500 m)")
    p.add_argument("--repeat", type=int, default=5, help="fast runs (median reported)")
    p.add_argument("--skip-reference", action="store_true", help="time the fast solver only")
    args = p.parse_args(argv)
    extra = ["--length", str(args.length)] if args.length else []
    with tempfile.TemporaryDirectory() as tmp:
        def command(solver, k):
            return [sys.executable, "-m", "sftrail", "simulate", "-o", str(Path(tmp) / f"{solver}{k}.nc"), "-q",
                    "--solver", solver, *extra]

        measure(command("fast", "warm"))  # numba cache
        fast = [measure(command("fast", k)) for k in range(args.repeat)]
        wall_fast = statistics.median(w for w, _ in fast)
        mem_fast = max(m for _, m in fast)
        size = (Path(tmp) / "fast0.nc").stat().st_size / 1e6
        print(f"machine: {platform.node()} {platform.processor() or platform.machine()}, python {platform.python_version()}")
        print(f"case: default{' with length ' + str(args.length) + ' m' if args.length else ''}")
        print(f"fast       wall {wall_fast:8.2f} s (median of {args.repeat}: "
              f"{', '.join(f'{w:.2f}' for w, _ in fast)})  peak memory {mem_fast:7.0f} MB  file {size:.2f} MB")
        if not args.skip_reference:
            wall_ref, mem_ref = measure(command("reference", 0))
            print(f"reference  wall {wall_ref:8.2f} s  peak memory {mem_ref:7.0f} MB")
            print(f"ratio reference / fast: {wall_ref / wall_fast:.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
