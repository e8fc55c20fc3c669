"""Shared by the benchmarks: run one command, return its wall time (s) and peak memory (MB)."""

from __future__ import annotations

import os
import subprocess
import time


def measure(command: list[str]) -> tuple[float, float]:
    """Wall time and peak resident memory of one child process (os.wait4 reports its own)."""
    started = time.perf_counter()
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - started
    err = proc.stderr.read().decode()
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{err}")
    return wall, usage.ru_maxrss / 1024.0  # ru_maxrss is in KiB on Linux
