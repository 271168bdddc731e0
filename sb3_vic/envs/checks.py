"""Checks of robot kwargs: one-line ValueErrors naming the value and what is allowed."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def ordered_pair(name: str, value: Any, minimum: float, maximum: float = math.inf) -> tuple[float, float]:
    """``value`` as ``(low, high)`` floats; ValueError unless finite with ``minimum <= low <= high <= maximum``."""
    try:
        low, high = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high) of numbers, got {value!r}") from None
    if not (np.isfinite(low) and np.isfinite(high)) or not minimum <= low <= high <= maximum:
        bounds = f"{minimum} <= low <= high" + (f" <= {maximum}" if maximum < math.inf else "")
        raise ValueError(f"{name} must be a finite pair with {bounds}, got {value!r}")
    return low, high


def nonnegative(**values: float) -> dict[str, float]:
    """``values`` as floats; ValueError naming the first that is not a finite number >= 0."""
    for name, value in values.items():
        number = isinstance(value, (int, float, np.number)) and not isinstance(value, bool)
        if not (number and np.isfinite(value) and value >= 0):
            raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
    return {name: float(value) for name, value in values.items()}
