"""The public API: the session of docs/api.md runs as written, and its names are what a notebook
needs, each loaded only when used."""

from __future__ import annotations

import re
import subprocess
import sys

from conftest import ROOT


def test_the_documented_session_runs_as_written():
    session = re.search(r"```python\n(.*?)```", (ROOT / "docs/api.md").read_text(), re.S).group(1)
    session += ("assert set(run.dims) >= {'time', 'x', 'car', 'wheelset'} and run.attrs['param.tunnel.length'] == 300\n"
                "assert chart.largest_safe_spacing.dims == ('peak_period',) and chart.attrs['sftrail_version'] == "
                "sftrail.__version__\n")
    proc = subprocess.run([sys.executable, "-c", session], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert re.match(r"carbody 0\.\d{3} m/s2, tube \d+\.\d{2} mm", proc.stdout), proc.stdout


def test_the_public_names_load_lazily_and_are_all_listed():
    code = ("import sys, sftrail; light = 'numba' not in sys.modules and 'sftrail.solvers' not in sys.modules; "
            "missing = [n for n in sftrail.__all__ if getattr(sftrail, n, None) is None]; "
            "print(light, missing, set(sftrail.__all__) <= set(dir(sftrail)))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["True", "[]", "True"], out


def test_open_results_reads_through_the_integrity_check(tmp_path):
    import pytest

    import sftrail

    with pytest.raises(NotADirectoryError):
        sftrail.open_results(tmp_path / "absent")
    (tmp_path / "aggregate").mkdir()
    (tmp_path / "aggregate" / "speeds.nc").write_bytes(b"not a netcdf file")
    tree = sftrail.open_results(tmp_path)
    assert tree.aggregates == ["speeds"] and tree.runs == []
    with pytest.raises(ValueError, match="damaged"):
        tree.aggregate("speeds")
    with pytest.raises(FileNotFoundError, match="speeds"):
        tree.aggregate("rough")
    assert [p.kind for p in tree.problems()] == ["damaged"]
