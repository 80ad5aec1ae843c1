"""Input validation shared by the physics modules.

Every public function of :mod:`tbal` checks its inputs with these helpers so
that bad input raises a :class:`ValueError` naming the parameter and the
valid range, instead of propagating NaN.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["check_array", "check_positive", "check_range", "scalar_or_array"]


def _as_float(value: Any, name: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {value!r}") from exc
    return arr


def check_array(
    value: Any,
    name: str,
    lo: float = -np.inf,
    hi: float = np.inf,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    unit: str = "",
) -> np.ndarray:
    """Convert to a float array and check that every element is finite and in range.

    Parameters
    ----------
    value : array_like
        The input to check.
    name : str
        Parameter name used in the error message.
    lo, hi : float
        Bounds of the valid interval.
    lo_open, hi_open : bool
        Whether the respective bound is excluded.
    unit : str
        Unit shown in the error message.

    Returns
    -------
    ndarray
        ``value`` as a float array.

    Raises
    ------
    ValueError
        If ``value`` is not numeric, not finite, or outside the interval.
    """
    arr = _as_float(value, name)
    if arr.ndim == 0:  # the common scalar case, without array reductions
        v = float(arr)
        if (math.isfinite(v) and (v > lo if lo_open else v >= lo)
                and (v < hi if hi_open else v <= hi)):
            return arr
    elif arr.size == 0:
        return arr
    else:
        a_min, a_max = float(arr.min()), float(arr.max())  # NaN propagates into both
        if (math.isfinite(a_min) and math.isfinite(a_max) and (a_min > lo if lo_open else a_min >= lo)
                and (a_max < hi if hi_open else a_max <= hi)):
            return arr
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    below = arr <= lo if lo_open else arr < lo
    above = arr >= hi if hi_open else arr > hi
    if np.any(below) or np.any(above):
        left = "(" if lo_open or lo == -np.inf else "["
        right = ")" if hi_open or hi == np.inf else "]"
        bad = arr[below | above].ravel()[0]
        u = f" {unit}" if unit else ""
        raise ValueError(
            f"{name} must lie in {left}{lo:g}, {hi:g}{right}{u}; got {bad:g}{u}"
        )
    return arr


def check_positive(value: Any, name: str, unit: str = "") -> np.ndarray:
    """Check that ``value`` is finite and strictly positive (see :func:`check_array`).

    Parameters
    ----------
    value : array_like
        The input to check.
    name : str
        Parameter name used in the error message.
    unit : str
        Unit shown in the error message.

    Returns
    -------
    ndarray
        ``value`` as a float array.
    """
    return check_array(value, name, 0.0, np.inf, lo_open=True, unit=unit)


def check_range(value: float, name: str, lo: float, hi: float, unit: str = "") -> float:
    """Check a scalar and return it as a Python float (see :func:`check_array`).

    Parameters
    ----------
    value : float
        The input to check.
    name : str
        Parameter name used in the error message.
    lo, hi : float
        Closed bounds of the valid interval.
    unit : str
        Unit shown in the error message.

    Returns
    -------
    float
        ``value`` as a float.
    """
    arr = check_array(value, name, lo, hi, unit=unit)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got shape {arr.shape}")
    return float(arr)


def scalar_or_array(result: np.ndarray, like: Any) -> float | np.ndarray:
    """Return a Python float when the input ``like`` was a scalar, else the array.

    Parameters
    ----------
    result : ndarray
        Computed values.
    like : array_like
        The original input whose dimensionality decides the return type.

    Returns
    -------
    float or ndarray
    """
    if np.ndim(like) == 0:
        return float(result)
    return result
