"""The commands of ``sftrail`` as Python functions for a notebook (docs/api.md): a model from a
configuration, and each product of the command line as an xarray.Dataset in memory, the
variables, units and attributes its file would hold. Nothing is written."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from . import outputs
from .config import load_config
from .params import Model

if TYPE_CHECKING:
    import xarray as xr

Log = Callable[[str], None] | None


def build_model(config: str | Path | None = None, settings: Iterable[str] = ()) -> Model:
    """The model of the package's defaults, merged with the file ``config`` and the
    ``section.key=value`` ``settings`` (as ``--config`` and ``--set`` do), checked and in SI."""
    return Model.from_config(load_config(config, list(settings)))


def simulate(model: Model, log: Log = None) -> xr.Dataset:
    """One run (``sftrail simulate``): the passage, or the tube under waves without the train,
    by the model's ``numerics.solver``; an xarray.Dataset."""
    return outputs.simulate(model, log=log).to_xarray()


def sea(model: Model, duration: float = 600.0, segment: float = 100.0) -> xr.Dataset:
    """A wave elevation record of ``duration`` s at the tunnel entrance, its Welch PSD over
    segments of ``segment`` s and the target spectrum (``sftrail waves``)."""
    return outputs.sea(model, duration, segment).to_xarray()


def modes(model: Model, count: int = 10, wet: bool = False) -> xr.Dataset:
    """Natural frequencies (Hz) and tube mode shapes of the track-tube structure (``sftrail modes``),
    with the added mass of the water when ``wet``."""
    return outputs.modes(model, count, wet).to_xarray()


def spectral(model: Model, log: Log = None) -> xr.Dataset:
    """The tube's stationary response to the model's sea in the frequency domain, no seed
    (``sftrail spectral``): standard deviations, up-crossing rate and bandwidth per point."""
    return outputs.spectral(model, log=log).to_xarray()


def passage_maxima(model: Model, records: int = 1000, rate: float = 40.0, log: Log = None) -> xr.Dataset:
    """The largest tube displacement of a passage predicted without Monte Carlo of the train
    (``sftrail maxima``): ``records`` random-phase records sampled at ``rate`` Hz."""
    return outputs.passage_maxima(model, records, rate, log=log).to_xarray()


def design_chart(model: Model, spacings: Sequence[float], periods: Sequence[float], limit: float,
                 log: Log = None) -> xr.Dataset:
    """The design chart (``sftrail design``): the tube's largest displacement std over mooring
    ``spacings`` (m) and peak ``periods`` (s), and the largest spacing that keeps it under
    ``limit`` (m)."""
    return outputs.design_chart(model, spacings, periods, limit, log=log).to_xarray()
