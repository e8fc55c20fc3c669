"""Running safety in a vertical model: the wheel-load reduction and the dynamic load ratio.

With P_static the static load of one wheel and P_min, P_max the extreme contact forces of that
wheel during the passage (N):

- wheel-load reduction ratio  dP/P = (P_static - P_min) / P_static  (1 at lift-off; the usual
  limits are 0.6, allowable, and 0.8, dangerous, e.g. GB/T 5599 and TB 10761);
- dynamic load ratio  P_max / P_static  (the dynamic amplification of the wheel load).
"""

from __future__ import annotations

import numpy as np


def wheel_load_reduction(min_force, static_load: float):
    """(P_static - P_min) / P_static per wheel (dimensionless); P in N, compression positive."""
    return (static_load - np.asarray(min_force, dtype=float)) / static_load


def dynamic_load_ratio(max_force, static_load: float):
    """P_max / P_static per wheel (dimensionless)."""
    return np.asarray(max_force, dtype=float) / static_load
