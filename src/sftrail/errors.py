"""Every error sftrail raises on purpose: a configuration value it refuses, and each way a run
can fail, with the exit code the command line returns (docs/reliability.md)."""

from __future__ import annotations

from typing import Any


class ConfigError(ValueError):
    """A configuration value is unknown or outside what the model allows (exit code 2)."""

    def __init__(self, parameter: str, value: Any, allowed: str):
        self.parameter = parameter
        self.value = value
        self.allowed = allowed
        super().__init__(f"{parameter}={value!r}: {allowed}")


class SimulationError(RuntimeError):
    """The numerical solution failed; ``exit_code`` tells the command line which way."""

    exit_code = 3


class NumericalError(SimulationError):
    """Non-finite, diverged beyond ``numerics.divergence_limit``, or unfactorisable."""

    exit_code = 3


class ContactConvergenceError(SimulationError):
    """The contact iteration did not reach the tolerance of Eq. 20."""

    exit_code = 4
