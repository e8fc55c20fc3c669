"""Lint and types, as part of the suite: ruff's rule set and mypy's settings are pyproject.toml's
(ruff over the package, the tests, the workflow's scripts and the benchmarks; mypy over the
package, the modules numba compiles left to numba, the public API annotated in full)."""

import subprocess
import sys

from conftest import ROOT


def run(*args):
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True)


def test_ruff_finds_nothing():
    proc = run("ruff", "check", "--no-cache", "src", "tests", "workflow/scripts", "benchmarks")
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_mypy_finds_nothing():
    proc = run("mypy", "--no-incremental", "--cache-dir", "/dev/null")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Success" in proc.stdout
