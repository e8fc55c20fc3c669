"""A results tree opened from Python: its aggregates, its run files and its problems, each file
read once, through the same integrity check as the workflow's scripts (``integrity.load``)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from . import integrity

if TYPE_CHECKING:
    import xarray as xr


@dataclass(frozen=True)
class Results:
    """A ``results/`` directory written by the workflow (or by hand with ``sftrail simulate``)."""

    root: Path

    @property
    def aggregates(self) -> list[str]:
        """Names of the aggregates (``results/aggregate/<name>.nc``), sorted."""
        return sorted(p.stem for p in (self.root / "aggregate").glob("*.nc"))

    @property
    def runs(self) -> list[Path]:
        """Every run file under ``results/runs``, sorted."""
        return sorted(p for p in (self.root / "runs").rglob("*.nc") if not p.name.startswith("."))

    def aggregate(self, name: str) -> xr.Dataset:
        """The aggregate ``name`` as an xarray.Dataset in memory (the file closed)."""
        path = self.root / "aggregate" / f"{name}.nc"
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no aggregate {name!r}; the tree has: {', '.join(self.aggregates) or 'none'}")
        return self.open(path)

    def open(self, path: str | Path) -> xr.Dataset:
        """Any NetCDF file of the tree as an xarray.Dataset in memory, after its integrity check."""
        ds, problem = integrity.load(path)
        if problem is not None:
            raise ValueError(problem.line())
        return ds

    def problems(self, study_config: dict | None = None) -> list[integrity.Problem]:
        """Damaged, foreign (against ``study_config`` when given) and left-over files (``sftrail check``)."""
        return integrity.scan(self.root, study_config)[1]


def open_results(root: str | Path = "results") -> Results:
    """The results tree at ``root`` (a directory)."""
    root = Path(root)
    if not root.is_dir():
        raise NotADirectoryError(f"{root}: not a results directory")
    return Results(root)
