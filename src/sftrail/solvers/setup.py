"""What both solvers' passages share: the train and the steps set up from the model, the records
they fill, the Passage made from them, and the errors a passage raises."""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from ..errors import ContactConvergenceError, NumericalError
from ..model import vehicle
from ..params import Model
from .records import Passage, output_stride

# the arrays a passage fills: at the output rate t (s), carbody displacement zc (m) and
# acceleration ac (m s-2) per car, tube displacement sft (m) per point, wheelset displacement zw
# (m) and wheel-rail force p (N) per wheel; at every step the maxima max_zc, max_ac, max_sft, the
# force's extremes p_max, p_min, the lift-off counts loss_steps, loss_events; and summary, the
# fast kernel's (time, value, worst contact iterations) of how it ended
Records = namedtuple("Records", "t zc ac sft zw p max_sft p_max p_min loss_steps loss_events max_zc max_ac summary")


@dataclass(frozen=True)
class PassageSetup:
    """A passage's train and steps: the train's matrices, its wheels' offsets from the first (m),
    the time the last wheel needs to leave the tunnel (s), the steps of ``dt`` (s) and the output
    stride, the observation points (m)."""

    train: vehicle.VehicleMatrices
    hertz: float
    offsets: np.ndarray
    duration: float
    dt: float
    steps: int
    stride: int
    points: np.ndarray

    @property
    def wheels(self) -> int:
        return self.offsets.size

    @property
    def outputs(self) -> int:
        """Records at the output rate, the entry's included."""
        return self.steps // self.stride + 1


def passage_setup(model: Model, dt: float) -> PassageSetup:
    """The train and steps of a passage at time step ``dt`` (s): first wheelset at x = 0 on entry,
    the last one off the tunnel at the end."""
    train = vehicle.train_matrices(model.vehicle, model.train, model.sea.gravity)
    duration = (model.tunnel.length + model.train.span(model.vehicle)) / model.run.speed
    return PassageSetup(
        train=train, hertz=model.contact.hertz_constant, offsets=train.wheel_offsets - train.wheel_offsets[0],
        duration=duration, dt=dt, steps=int(np.ceil(duration / dt - 1e-9)), stride=output_stride(dt, model.output.rate),
        points=np.asarray(model.run.points, dtype=float),
    )


def empty_records(setup: PassageSetup, force: np.ndarray) -> Records:
    """Zeroed records of a passage, the force's extremes starting at ``force`` (N, per wheel)."""
    n_out, cars, wheels, points = setup.outputs, setup.train.cars, setup.wheels, setup.points.size
    return Records(
        t=np.zeros(n_out), zc=np.zeros((n_out, cars)), ac=np.zeros((n_out, cars)), sft=np.zeros((n_out, points)),
        zw=np.zeros((n_out, wheels)), p=np.zeros((n_out, wheels)), max_sft=np.zeros(points),
        p_max=force.copy(), p_min=force.copy(), loss_steps=np.zeros(wheels, dtype=np.int64),
        loss_events=np.zeros(wheels, dtype=np.int64), max_zc=np.zeros(cars), max_ac=np.zeros(cars),
        summary=np.zeros(3),
    )


def passage_of(rec: Records, setup: PassageSetup, contact_iterations: int, static_wheel_load: np.ndarray) -> Passage:
    """The Passage of filled records."""
    n = setup.outputs
    return Passage(
        time=rec.t[:n], carbody_displacement=rec.zc[:n], carbody_acceleration=rec.ac[:n],
        sft_displacement=rec.sft[:n], wheelset_displacement=rec.zw[:n], wheel_rail_force=rec.p[:n],
        max_carbody_displacement=rec.max_zc, max_carbody_acceleration=rec.max_ac, max_sft_displacement=rec.max_sft,
        max_wheel_rail_force=rec.p_max, min_wheel_rail_force=rec.p_min,
        contact_loss_duration=rec.loss_steps * setup.dt, contact_loss_events=rec.loss_events,
        contact_iterations_max=int(contact_iterations), static_wheel_load=static_wheel_load, steps=setup.steps,
    )


def contact_failed(model: Model, time: float, change: float) -> ContactConvergenceError:
    """The contact iteration (Eq. 20) did not converge at ``time`` (s), its last change ``change`` (m)."""
    num = model.numerics
    return ContactConvergenceError(
        f"contact iteration did not reach {num.contact_tolerance:g} m in {num.contact_max_iterations} "
        f"iterations at t = {time:.5f} s (last change {change:.3g} m)")


def diverged(model: Model, displacement: float, time: float) -> NumericalError:
    """A vehicle displacement (m, from its static place) beyond numerics.divergence_limit by ``time`` (s)."""
    limit = model.numerics.divergence_limit
    return NumericalError(f"the run diverged: a vehicle displacement of {displacement:.3g} m (from its static place) "
                          f"by t = {time:.4f} s exceeds numerics.divergence_limit = {limit:g} m")


def non_finite(time: float) -> NumericalError:
    """The response was no longer finite by ``time`` (s)."""
    return NumericalError(f"response became non-finite by t = {time:.4f} s")
