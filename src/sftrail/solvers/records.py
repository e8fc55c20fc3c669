"""What a solver hands back: the records of a passage (or of the tube alone) and the solution
that describes the discretisation and the drag that produced them. Both solvers fill the same
types, so everything downstream (outputs, indices) is solver-blind."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Passage:
    """Recorded results of a train's passage (output rate) and the step-rate maxima; C cars, W = 4 C
    wheels from the head."""

    time: np.ndarray                      # (n,) s
    carbody_displacement: np.ndarray      # (n, C) m
    carbody_acceleration: np.ndarray      # (n, C) m s-2
    sft_displacement: np.ndarray          # (n, points) m
    wheelset_displacement: np.ndarray     # (n, W) m
    wheel_rail_force: np.ndarray          # (n, W) N
    max_carbody_displacement: np.ndarray  # (C,) m
    max_carbody_acceleration: np.ndarray  # (C,) m s-2
    max_sft_displacement: np.ndarray      # (points,) m
    max_wheel_rail_force: np.ndarray      # (W,) N
    min_wheel_rail_force: np.ndarray      # (W,) N
    contact_loss_duration: np.ndarray     # (W,) s
    contact_loss_events: np.ndarray       # (W,)
    contact_iterations_max: int
    static_wheel_load: np.ndarray         # (W,) N
    steps: int

    @property
    def cars(self) -> int:
        return self.carbody_displacement.shape[1]


@dataclass
class TubeHistory:
    """The tube under waves without the train: displacement at the points and its maxima."""

    time: np.ndarray
    sft_displacement: np.ndarray
    max_sft_displacement: np.ndarray


@dataclass
class Solution:
    """A solver's result: the record, the drag, the discretisation."""

    record: Passage | TubeHistory
    drag: np.ndarray | None             # b per element of the tube mesh, N s/m^2
    element_x: np.ndarray | None        # m, tube element midpoints
    element_length: float
    dofs: int
    rayleigh: tuple[float, float, float]
    drag_iterations: int
    drag_change: float


def record_step(model) -> float | None:
    """s, the solver time step the run's records are taken from; None where they are evaluated
    exactly at any time (the fast solver's tube without a train: the steady wave response)."""
    num = model.numerics
    if num.solver == "reference":
        return num.reference.time_step if model.run.train else num.reference.no_train_time_step
    return num.fast.time_step if model.run.train else None


def record_rate(model) -> float:
    """Hz, the rate the run's records have: output.rate, or the nearest whole fraction of the
    solver's rate when output.rate is not one (records are every n-th step)."""
    dt = record_step(model)
    if dt is None:
        return model.output.rate
    return 1.0 / (output_stride(dt, model.output.rate) * dt)


MAX_STRIDE = 2**62   # steps between samples where the rate is all but zero (one sample, the first)


def output_stride(dt: float, rate: float) -> int:
    """Solver steps per output sample: the output rate, at most the solver's."""
    product = rate * dt
    return max(1, int(round(min(1.0 / product, MAX_STRIDE)))) if product > 0 else MAX_STRIDE
