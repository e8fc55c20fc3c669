"""What a command will cost, before it starts: the memory of its largest arrays and its steps.

A run's arrays grow with the tube's length (its degrees of freedom times the sea's components),
the passage or record duration (time samples times the channels recorded) and, in the fast
solver's passage, the tube's wave response on its time grid. The estimate counts those arrays
(float64, complex128 where complex, the intermediate of each product once) from the inputs
alone, above the interpreter and the compiled code (about 200 MB, which no input changes). It is
meant to refuse the runaway input (a 10,000 km tunnel, a 30-year record) before a byte is
allocated, not to budget a run to the megabyte: for the default run it is ~20 MB where the
process's peak is ~220 MB.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from ..params import Model

BYTES = 8                  # float64
COMPLEX = 16               # complex128
DOFS_PER_NODE = 2          # beam elements: displacement and rotation
RECORD_COPIES = 2          # the record and its float32 copy at the write, with margin
CHUNK = 4096              # time samples evaluated at once where records are built in chunks
LIMIT_SHARE = 0.5          # of the machine's memory, when numerics.memory_limit is null


# the inputs each term grows with, for the message that refuses a run
DRIVEN_BY = {
    "tube wave response": "tunnel.length / numerics.fast.tunnel_element_length, the sea's components",
    "passage wave grid": "tunnel.length, run.speed, numerics.fast.wave_grid_step",
    "records": "the record's duration (tunnel.length / run.speed, or run.duration) x output.rate x run.points",
    "record phasors": "the sea's components",
    "reference matrices": "tunnel.length / numerics.reference element lengths",
    "wave record": "the duration x output.wave_rate",
    "wave phasors": "the sea's components",
    "phasors": "the sea's components",
}


@dataclass(frozen=True)
class Cost:
    memory: float                      # bytes, the arrays the estimate counts
    steps: int                         # solver time steps (0: none, a frequency-domain answer)
    drivers: tuple[tuple[str, float], ...]   # (what, bytes), largest first

    def describe(self) -> str:
        parts = ", ".join(f"{what} {size_text(size)}" for what, size in self.drivers[:2])
        steps = f" and {self.steps:,} solver steps" if self.steps else ""
        return f"about {size_text(self.memory)} ({parts}){steps}; {self.drivers[0][0]} grows with {DRIVEN_BY[self.drivers[0][0]]}"


def size_text(n: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if n >= scale:
            return f"{n / scale:.3g} {unit}"
    return f"{n / 1e3:.3g} kB"


def machine_memory() -> float:
    """bytes of physical memory, or 0 where the system does not say."""
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 0.0


def memory_limit(model: Model) -> float:
    """bytes: numerics.memory_limit, or half the machine's memory when it is null."""
    if model.numerics.memory_limit is not None:
        return model.numerics.memory_limit
    return LIMIT_SHARE * machine_memory() or float("inf")


def components(model: Model) -> float:
    """Wave components on the grid (the load truncation only drops some): an upper bound."""
    sea = model.sea
    return max(1.0, (sea.frequency_max - sea.frequency_min) * sea.repeat_period)


def tube_dofs(model: Model) -> float:
    if not model.tunnel.present:
        return 0.0
    return DOFS_PER_NODE * (model.tunnel.length / model.numerics.fast.tunnel_element_length + 1)


def simulate(model: Model) -> Cost:
    """`sftrail simulate`: the tube's wave response, the passage's wave grid (fast solver), the
    reference's banded matrices, the records; steps of the passage or the no-train record."""
    from ..solvers.records import record_rate, record_step

    num, run = model.numerics, model.run
    points = len(run.points)
    drivers = {}
    n_tube = tube_dofs(model)
    drivers["tube wave response"] = n_tube * components(model) * COMPLEX * 2
    if run.train:
        duration = (model.tunnel.length + model.train.span(model.vehicle)) / run.speed
        wheels = 4 * model.train.cars
        channels = 1 + 2 * model.train.cars + points + 2 * wheels
        if num.solver == "fast" and n_tube:
            grid = duration / num.fast.wave_grid_step + 4
            drivers["passage wave grid"] = grid * (2 * n_tube * BYTES + 2 * n_tube * COMPLEX + components(model) * COMPLEX)
    else:
        duration = run.duration
        channels = 1 + points
        if num.solver == "fast" and n_tube:
            drivers["record phasors"] = CHUNK * components(model) * COMPLEX * 2
    samples = duration * record_rate(model) + 1
    drivers["records"] = samples * channels * BYTES * RECORD_COPIES
    if num.solver == "reference":
        ref = num.reference
        length = model.tunnel.length + 2 * ref.track_margin
        dofs = DOFS_PER_NODE * length * (1 / ref.rail_element_length + (1 / ref.tunnel_element_length
                                                                         if model.tunnel.present else 0)) + length / model.track.sleeper_spacing * 2
        bandwidth = 2 * DOFS_PER_NODE * (ref.tunnel_element_length / ref.rail_element_length + 2) + 8
        drivers["reference matrices"] = dofs * bandwidth * BYTES * 6   # K, C, M, the factor, its copies
    dt = record_step(model)
    steps = int(duration / dt) if dt else 0
    return _cost(drivers, steps)


def waves(model: Model, duration: float) -> Cost:
    """`sftrail waves`: the elevation record and its spectrum."""
    samples = duration * model.output.wave_rate + 1
    return _cost({"wave record": samples * BYTES * 4, "wave phasors": CHUNK * components(model) * BYTES * 2}, 0)


def maxima(model: Model, records: int, rate: float) -> Cost:
    """`sftrail maxima`: random-phase records of the tube's response at the observation points."""
    duration = (model.tunnel.length + model.train.span(model.vehicle)) / model.run.speed
    samples = duration * rate + 1
    points = len(model.run.points)
    return _cost({"tube wave response": tube_dofs(model) * components(model) * COMPLEX * 2,
                  "records": records * samples * points * BYTES * 2,
                  "phasors": samples * components(model) * COMPLEX}, 0)


def _cost(drivers: dict, steps: int) -> Cost:
    ranked = tuple(sorted(drivers.items(), key=lambda kv: -kv[1]))
    return Cost(float(sum(drivers.values())), int(steps), ranked)
