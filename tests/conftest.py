"""Shared helpers: small, fast discretisations of the real model for the test suite."""

from __future__ import annotations

import subprocess
import sys

import pytest
import xarray as xr

from sftrail.config import load_config
from sftrail.params import Model

# A short tunnel, coarse meshes and a short pre-run: the physics is the paper's, the cost is not.
QUICK = [
    "tunnel.length=120", "tunnel.mooring_spacing=40", "run.pre_run=20",
    "numerics.reference.time_step=5e-4", "numerics.reference.rail_element_length=0.6",
    "numerics.reference.tunnel_element_length=2.0", "numerics.reference.pre_run_time_step=0.1",
]


def model(*overrides: str, quick: bool = True) -> Model:
    return Model.from_config(load_config(None, (QUICK if quick else []) + list(overrides)))


def run_cli(*args: str, check: bool = False) -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, "-m", "sftrail", *args], capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"sftrail {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr}")
    return proc


def quick_args() -> list[str]:
    out = []
    for item in QUICK:
        out += ["--set", item]
    return out


@pytest.fixture(scope="session")
def quick_run(tmp_path_factory):
    """One quick default-case passage through the command line, shared by contract tests."""
    path = tmp_path_factory.mktemp("run") / "run.nc"
    run_cli("simulate", "-o", str(path), "-q", *quick_args(), check=True)
    with xr.open_dataset(path) as ds:
        yield ds.load()
