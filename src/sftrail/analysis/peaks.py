"""The largest absolute value of a stationary Gaussian process over a duration (Vanmarcke).

For a zero-mean process with spectral moments m0, m1, m2 (m_j = int w^j S(w) dw), the
zero up-crossing rate is nu0 = sqrt(m2/m0) / 2 pi and the bandwidth delta = sqrt(1 - m1^2 / (m0 m2)).
Vanmarcke (1975) corrects the Poisson up-crossing model for the clumping of crossings of a
narrow-band process (double barrier +-r sigma, with the empirical delta^1.2):

    P(max |u| <= r sigma) = (1 - e^{-r^2/2}) exp(-2 nu0 T (1 - exp(-sqrt(pi/2) delta^1.2 r)) / (e^{r^2/2} - 1)).

The Poisson model alone overestimates the median largest wave response of a 27 s passage by
about 10 %; this form is within about 2 % (tests/test_peaks.py).
"""

from __future__ import annotations

import numpy as np

BISECTIONS = 60


def crossings_and_bandwidth(m0, m1, m2):
    """Zero up-crossing rate nu0 (Hz) and bandwidth delta (-) from spectral moments (w in rad/s)."""
    m0, m1, m2 = (np.asarray(m, dtype=float) for m in (m0, m1, m2))
    with np.errstate(divide="ignore", invalid="ignore"):
        nu0 = np.where(m0 > 0, np.sqrt(m2 / m0) / (2 * np.pi), 0.0)
        delta = np.where(m0 * m2 > 0, np.sqrt(np.clip(1.0 - m1**2 / (m0 * m2), 0.0, 1.0)), 0.0)
    return nu0, delta


def maximum_cdf(r, crossings, bandwidth):
    """P(max |u| <= r sigma) over a duration with ``crossings`` = nu0 T expected up-crossings of 0."""
    r = np.asarray(r, dtype=float)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        clump = 1.0 - np.exp(-np.sqrt(np.pi / 2) * np.asarray(bandwidth) ** 1.2 * r)
        rate = np.where(r > 0, clump / np.expm1(0.5 * r**2), np.inf)
        return np.where(r > 0, -np.expm1(-0.5 * r**2) * np.exp(-2.0 * np.asarray(crossings) * rate), 0.0)


def maximum_quantile(sigma, crossings, bandwidth, probability):
    """The value (units of sigma) that max |u| stays below with ``probability`` (bisection on r)."""
    sigma, crossings, bandwidth = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                                        for a in (sigma, crossings, bandwidth)))
    low, high = np.zeros(sigma.shape), np.full(sigma.shape, 40.0)
    for _ in range(BISECTIONS):
        mid = 0.5 * (low + high)
        below = maximum_cdf(mid, crossings, bandwidth) < probability
        low, high = np.where(below, mid, low), np.where(below, high, mid)
    return sigma * 0.5 * (low + high)
