"""sftrail.study.integrity: reading a file once for use (load) judges it exactly as the scan's
check does, on a whole run file and on the faults tests/test_faults.py makes in a study."""

import shutil

import numpy as np
import pytest
import xarray as xr

from conftest import quick_args, run_cli
from sftrail.study import integrity


@pytest.fixture(scope="module")
def run_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("integrity") / "runs" / "seed0.nc"
    path.parent.mkdir()
    run_cli("simulate", "-o", str(path), "-q", *quick_args(), "--seed", "0", check=True)
    return path


def truncated(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def zeroed(path):
    with open(path, "r+b") as handle:
        handle.seek(path.stat().st_size // 2)
        handle.write(b"\0" * 4096)


def emptied(path):
    path.write_bytes(b"")     # what a full disk mid-copy leaves


def not_netcdf(path):
    path.write_bytes(b"garbage")


def renamed_seed(path):
    path.rename(path.with_name("seed3.nc"))
    return path.with_name("seed3.nc")


def test_load_gives_the_file_as_xarray_reads_it(run_file):
    ds, problem = integrity.load(run_file)
    assert problem is None and integrity.check(run_file) is None
    with xr.open_dataset(run_file) as reference:
        reference.load()
    xr.testing.assert_identical(ds, reference)
    assert ds["time"].size > 1 and np.isfinite(ds["max_sft_displacement"].values).all()


@pytest.mark.parametrize("fault", [truncated, zeroed, emptied, not_netcdf, renamed_seed])
def test_load_judges_a_bad_file_as_check_does(run_file, tmp_path, fault):
    path = tmp_path / "runs" / run_file.name
    path.parent.mkdir()
    shutil.copy(run_file, path)
    path = fault(path) or path
    ds, problem = integrity.load(path)
    assert problem is not None and problem == integrity.check(path)
    assert (ds is None) == (problem.kind == "damaged")
