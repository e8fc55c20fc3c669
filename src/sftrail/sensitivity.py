"""Global sensitivity analysis of the study's answers: which uncertain inputs move them (SALib).

The methods are SALib's (Herman & Usher 2017, doi:10.21105/joss.00097): Morris elementary
effects for screening (Morris 1991; mu* of Campolongo et al. 2007) and Sobol' first-order and
total indices from Saltelli's sampling (Saltelli et al. 2010) with bootstrap confidence
intervals. The samplers work in the unit hypercube; each input's marginal distribution maps
its unit coordinate to a value by the inverse distribution function (uniform, normal or
lognormal, each within bounds). Sobol' indices are invariant under such monotone maps, and the
Morris effects are per unit of each input's probability (its whole range = 1), which makes
inputs of different units comparable.

Sample points are rows of the unit sample; the first rows of a larger Sobol' sample are those
of a smaller one with the same seed (a scrambled Sobol' sequence is a sequence), so enlarging
a study adds points and keeps the ones already run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import ConfigError

DISTRIBUTIONS = ("uniform", "normal", "lognormal", "integer")
METHODS = ("morris", "sobol")
MORRIS_LEVELS = 4  # grid levels of a Morris trajectory (Saltelli et al. 2008, Global Sensitivity Analysis, ch. 3)


@dataclass(frozen=True)
class Input:
    """One uncertain input: a model key (or ``run.seed``) and its distribution within bounds.

    uniform: on [low, high]. normal: mean, std, truncated to [low, high]. lognormal: the
    normal's mean and std are of ln(value) (median exp(mean)), truncated to [low, high].
    integer: uniform on the integers low..high (the seed of the sea and the track).
    """

    key: str
    distribution: str
    low: float
    high: float
    mean: float = math.nan
    std: float = math.nan
    units: str = ""

    def __post_init__(self):
        where = f"study.sensitivity input {self.key}"
        if self.distribution not in DISTRIBUTIONS:
            raise ConfigError(where, self.distribution, "distribution must be one of " + ", ".join(DISTRIBUTIONS))
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.low < self.high):
            raise ConfigError(where, [self.low, self.high], "bounds must be finite numbers with low < high")
        if self.distribution == "lognormal" and self.low <= 0:
            raise ConfigError(where, self.low, "a lognormal input needs low > 0")
        if self.distribution in ("normal", "lognormal") and not (math.isfinite(self.mean) and self.std > 0):
            raise ConfigError(where, [self.mean, self.std], "a normal or lognormal input needs a mean and a std > 0")
        if self.distribution == "integer" and (self.low != int(self.low) or self.high != int(self.high)):
            raise ConfigError(where, [self.low, self.high], "an integer input needs integer bounds")

    def values(self, unit) -> np.ndarray:
        """The input's values at unit coordinates u in [0, 1] (inverse distribution function)."""
        u = np.clip(np.asarray(unit, dtype=float), 0.0, 1.0)
        if self.distribution == "uniform":
            return self.low + u * (self.high - self.low)
        if self.distribution == "integer":
            count = int(self.high - self.low) + 1
            return self.low + np.minimum(np.floor(u * count), count - 1)
        from scipy.stats import norm

        if self.distribution == "normal":
            a, b = self.low, self.high
            lo, hi = norm.cdf((a - self.mean) / self.std), norm.cdf((b - self.mean) / self.std)
            return np.clip(self.mean + self.std * norm.ppf(lo + u * (hi - lo)), a, b)
        a, b = math.log(self.low), math.log(self.high)
        lo, hi = norm.cdf((a - self.mean) / self.std), norm.cdf((b - self.mean) / self.std)
        return np.clip(np.exp(self.mean + self.std * norm.ppf(lo + u * (hi - lo))), self.low, self.high)


def unit_problem(inputs) -> dict:
    """SALib's problem definition of the inputs on the unit hypercube."""
    names = [i.key for i in inputs]
    if len(set(names)) != len(names):
        raise ConfigError("study.sensitivity inputs", names, "each input may appear once")
    if len(names) < 2:
        raise ConfigError("study.sensitivity inputs", names, "needs at least two inputs")
    return {"num_vars": len(names), "names": names, "bounds": [[0.0, 1.0]] * len(names)}


def unit_sample(inputs, method: str, size: int, seed: int) -> np.ndarray:
    """Unit sample (points, inputs). morris: ``size`` trajectories of len(inputs) + 1 points;
    sobol: Saltelli's scheme on ``size`` base points (a power of 2), size (len(inputs) + 2) points."""
    problem = unit_problem(inputs)
    if method == "morris":
        from SALib.sample import morris

        if size < 2:
            raise ConfigError("study.sensitivity size", size, "Morris needs at least 2 trajectories")
        return morris.sample(problem, int(size), num_levels=MORRIS_LEVELS, seed=int(seed))
    if method == "sobol":
        from SALib.sample import sobol

        if size < 2 or size & (size - 1):
            raise ConfigError("study.sensitivity size", size, "Sobol' needs a power of 2 of base points (>= 2)")
        return sobol.sample(problem, int(size), calc_second_order=False, scramble=True, seed=int(seed))
    raise ConfigError("study.sensitivity method", method, "must be one of " + ", ".join(METHODS))


def values(inputs, unit: np.ndarray) -> np.ndarray:
    """Each sample point's input values (points, inputs), in the inputs' own units."""
    unit = np.atleast_2d(unit)
    return np.column_stack([inp.values(unit[:, k]) for k, inp in enumerate(inputs)])


def analyse(inputs, method: str, unit: np.ndarray, output: np.ndarray, seed: int) -> dict[str, np.ndarray]:
    """Indices per input of one output (points,): morris mu_star, mu, sigma, mu_star_conf (per
    unit of each input's probability range); sobol S1, S1_conf, ST, ST_conf (95 % intervals)."""
    problem = unit_problem(inputs)
    output = np.asarray(output, dtype=float)
    if output.shape != (unit.shape[0],) or not np.all(np.isfinite(output)):
        raise ValueError(f"the output needs one finite value per sample point ({unit.shape[0]}), got {output.shape}")
    if method == "morris":
        from SALib.analyze import morris

        r = morris.analyze(problem, unit, output, num_levels=MORRIS_LEVELS, seed=int(seed))
        return {k: np.asarray(r[k], dtype=float) for k in ("mu_star", "mu", "sigma", "mu_star_conf")}
    if method == "sobol":
        from SALib.analyze import sobol

        r = sobol.analyze(problem, output, calc_second_order=False, seed=int(seed))
        return {k: np.asarray(r[k], dtype=float) for k in ("S1", "S1_conf", "ST", "ST_conf")}
    raise ConfigError("study.sensitivity method", method, "must be one of " + ", ".join(METHODS))
