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


@pytest.mark.agreement
@pytest.mark.parametrize("case", [
    {"sea": "operational", "heading": 90, "mooring": 25, "speed": 320, "seed": 0, "cars": 2},
    {"sea": "operational", "heading": 90, "mooring": "none", "speed": 320, "seed": 0, "cars": 8},
])
def test_fast_agrees_with_reference_for_a_train(tmp_path, case):
    """A train on the window that spans it, against the reference carrying every car on its whole
    track: every car's maxima and every wheel's within the matrix's 1 %."""
    agreement = _agreement()
    files = [agreement.run(case, solver, tmp_path, 150.0, 300.0, []) for solver in ("fast", "reference")]
    d = agreement.compare(*files)
    assert all(d[m] < 0.01 for m in agreement.METRICS), d
    assert d["carbody_record_rms"] < 0.01, d
