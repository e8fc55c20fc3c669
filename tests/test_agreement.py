"""The fast solver against the reference (the paper's discretisation) on a short tunnel.

The corner cases of benchmarks/agreement.py's matrix, with the same tolerance (1 %); the full
matrix and its results are in docs/performance.md.
"""

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _agreement():
    spec = importlib.util.spec_from_file_location("agreement", ROOT / "benchmarks" / "agreement.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.agreement
def test_fast_agrees_with_reference_within_one_percent(tmp_path, capsys):
    agreement = _agreement()
    status = agreement.main(["--cases", "ci", "--length", "150", "--pre-run", "300", "--folder", str(tmp_path)])
    table = capsys.readouterr().out
    print(table)
    assert status == 0, table
    for case in agreement.ci_matrix():
        d = agreement.compare(tmp_path / f"{agreement.name(case)}_fast.nc",
                              tmp_path / f"{agreement.name(case)}_reference.nc")
        # the same waves and irregularity: the records themselves agree, not just their extremes
        assert d["carbody_record_rms"] < 0.01, (case, d)
