"""Nonlinear Hertzian wheel-rail contact (paper Eq. 17).

F = (delta / G)^(3/2) for an indentation delta > 0 (m), else 0: the wheel may lose contact.
The indentation is delta = rail displacement + irregularity - wheel displacement (all upward).
"""

from __future__ import annotations

import numpy as np


def hertz_force(indentation, hertz_constant: float):
    """Contact force (N, compression positive) for an indentation (m); G in m N^(-2/3)."""
    d = np.maximum(np.asarray(indentation, dtype=float), 0.0)
    return (d / hertz_constant) ** 1.5


def hertz_stiffness(indentation, hertz_constant: float):
    """dF/d(delta), N/m: 3/2 delta^(1/2) / G^(3/2), zero out of contact."""
    d = np.maximum(np.asarray(indentation, dtype=float), 0.0)
    return 1.5 * np.sqrt(d) / hertz_constant**1.5


def static_indentation(force: float, hertz_constant: float) -> float:
    """Indentation (m) that carries ``force`` (N): G F^(2/3)."""
    return hertz_constant * force ** (2.0 / 3.0)
