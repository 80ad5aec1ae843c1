"""The minimum static volumes of many design points at once (R1 §VI, Figs 37-41).

:func:`minimum_static_volumes` solves the sizing of :func:`tbal.sizing.static.minimum_static_volume`
for many (altitude, payload) points in a few vectorized passes instead of one
root-find each: the same margin (:func:`tbal.sizing.static.sizing_margin`), the same
decade extension below the range, the same first crossing on the same 600-volume
geometric grid, then a bisection of every point's bracket at once to a hundredth of
the scalar root's 1 ft³ tolerance.  A point without a solution gets the reason the
scalar function gives (it is asked for that point), never a silent NaN.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from ..balloon.shapes import get as get_shape
from ..validation import check_array, check_range
from ..wind import design_winds
from .rules import held_tether, tether_kind_checked, volume_range_checked
from .static import (VOLUME_FLOOR_FT3, VOLUME_RANGE_FT3, XTOL_FT3, minimum_static_volume,
                     sizing_margin)

__all__ = ["GRID_POINTS", "BATCH_XTOL_FT3", "VolumeSweep", "minimum_static_volumes"]

#: volumes of the geometric grid on which the first crossing is found (as the scalar solve).
GRID_POINTS: int = 600
#: width, ft³, to which every bracket is bisected: 1/100 of the scalar root's tolerance, so
#: batch and point-by-point volumes agree within that tolerance.
BATCH_XTOL_FT3: float = XTOL_FT3 / 100.0
#: bisections are stopped after this many halvings (a bracket of 3e6 ft³ needs 29).
_MAX_BISECTIONS = 80
#: points whose grids are evaluated together (256 × 600 volumes: a few tens of MB).
_GRID_CHUNK = 256


@dataclass(frozen=True)
class VolumeSweep:
    """Minimum static volumes of many design points.

    Attributes
    ----------
    shape, tether_kind : str
        Shape name and tether construction.
    altitude_ft, payload_lb : ndarray
        The design points: altitude (ft) and payload (lb), one entry each.
    excess_buoyancy : float
        Required excess buoyancy.
    volume_ft3 : ndarray
        Minimum static volume, ft³; NaN exactly where ``reasons`` holds why.
    reasons : tuple of str
        Per point, ``""`` when solved, else why there is no solution (the message of
        :func:`tbal.sizing.static.minimum_static_volume`).
    """

    shape: str
    tether_kind: str
    altitude_ft: np.ndarray
    payload_lb: np.ndarray
    excess_buoyancy: float
    volume_ft3: np.ndarray
    reasons: tuple[str, ...]

    @property
    def solved(self) -> np.ndarray:
        """True where a volume was found."""
        return np.array([not r for r in self.reasons], dtype=bool)

    def to_frame(self) -> pd.DataFrame:
        """One row per design point.

        Returns
        -------
        pandas.DataFrame
            Columns ``altitude_ft, payload_lb, minimum_volume_ft3, reason``.
        """
        return pd.DataFrame({"altitude_ft": self.altitude_ft, "payload_lb": self.payload_lb,
                             "minimum_volume_ft3": self.volume_ft3,
                             "reason": list(self.reasons)})


def minimum_static_volumes(
    shape: str,
    altitude_ft: ArrayLike,
    payload_lb: ArrayLike,
    tether_kind: str,
    *,
    excess_buoyancy: float = 0.0,
    volume_range_ft3: tuple[float, float] = VOLUME_RANGE_FT3,
    amgal_shortfall: float = 0.0,
    tether_strength_lb: float | None = None,
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
) -> VolumeSweep:
    """Minimum static volumes of many (altitude, payload) points in one vectorized solve.

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : array_like
        Design altitudes, ft, in [0, 60,000].
    payload_lb : array_like
        Payloads, lb (≥ 0), broadcast against the altitudes.
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    excess_buoyancy, volume_range_ft3, amgal_shortfall, tether_strength_lb
        As :func:`tbal.sizing.static.minimum_static_volume`.
    survival_wind_kt, operational_wind_kt : float, optional
        The site's design winds at the balloon, knots, the same at every point; None:
        R1's profile at each point's altitude (:func:`tbal.wind.design_winds`).

    Returns
    -------
    VolumeSweep
        The volumes in the order of the broadcast (flattened) points; each agrees with
        :func:`tbal.sizing.static.minimum_static_volume` for its point within its 1 ft³
        tolerance.

    Raises
    ------
    ValueError
        For an input out of range (naming it); a point without a static solution is
        not an error of the batch: its reason is in the result.
    """
    get_shape(shape)
    kind = tether_kind_checked(tether_kind)
    h = check_array(altitude_ft, "altitude_ft", 0.0, 60_000.0, unit="ft")
    pay = check_array(payload_lb, "payload_lb", 0.0, np.inf, unit="lb")
    h, pay = (np.ravel(a).copy() for a in np.broadcast_arrays(h, pay))
    short = check_range(amgal_shortfall, "amgal_shortfall", 0.0, 0.1)
    ex = check_range(excess_buoyancy, "excess_buoyancy", 0.0, 0.499)
    lo0, hi = volume_range_checked(volume_range_ft3)
    fixed_wt = (None if tether_strength_lb is None
                else held_tether(kind, tether_strength_lb).weight_lb_per_ft * h)

    v_s = None  # R1's profile at each altitude, or the site's survival wind at every point
    if h.size and (survival_wind_kt is not None or operational_wind_kt is not None):
        v_s = design_winds(float(h[0]), survival_wind_kt, operational_wind_kt).survival_kt

    def margin(v: np.ndarray, idx: np.ndarray) -> np.ndarray:
        """The margin at volumes ``v`` (one row per point of ``idx``, or one per point)."""
        cols = (slice(None),) + (None,) * (v.ndim - 1)
        wt = None if fixed_wt is None else fixed_wt[idx][cols]
        return sizing_margin(shape, v, h[idx][cols], pay[idx][cols], kind, ex, short, wt, v_s)

    n = h.size
    failed = np.zeros(n, dtype=bool)
    lo = np.full(n, lo0)
    todo = np.arange(n)
    while todo.size:  # the decade extension below the range, for every point at once
        met = margin(lo[todo], todo) >= 0.0
        at_floor = met & (lo[todo] <= VOLUME_FLOOR_FT3)
        failed[todo[at_floor]] = True
        todo = todo[met & ~at_floor]
        lo[todo] = np.maximum(lo[todo] / 10.0, VOLUME_FLOOR_FT3)
    live = np.flatnonzero(~failed)
    a = np.full(n, np.nan)
    b = np.full(n, np.nan)
    for start in range(0, live.size, _GRID_CHUNK):  # in chunks: bounded memory
        part = live[start:start + _GRID_CHUNK]
        grid = np.geomspace(lo[part], hi, GRID_POINTS, axis=1)
        ok = margin(grid, part) >= 0.0
        found = ok.any(axis=1)
        first = np.argmax(ok, axis=1)  # >= 1: the margin is negative at each grid[:, 0]
        failed[part[~found]] = True
        rows = np.flatnonzero(found)
        a[part[rows]] = grid[rows, first[rows] - 1]
        b[part[rows]] = grid[rows, first[rows]]
    todo = np.flatnonzero(~failed)
    for _ in range(_MAX_BISECTIONS):  # margin(a) < 0 <= margin(b) inside one tether size
        todo = todo[b[todo] - a[todo] > BATCH_XTOL_FT3]
        if not todo.size:
            break
        mid = 0.5 * (a[todo] + b[todo])
        up = margin(mid, todo) >= 0.0
        b[todo[up]] = mid[up]
        a[todo[~up]] = mid[~up]
    volume = np.where(failed, np.nan, 0.5 * (a + b))
    reasons = [""] * n
    for i in np.flatnonzero(failed):  # the scalar solve says why, in its own words
        try:  # (it shares the margin and grid, so it fails too)
            volume[i] = minimum_static_volume(
                shape, float(h[i]), float(pay[i]), kind, excess_buoyancy=ex,
                volume_range_ft3=(lo0, hi), amgal_shortfall=short,
                tether_strength_lb=tether_strength_lb, survival_wind_kt=survival_wind_kt,
                operational_wind_kt=operational_wind_kt)
        except ValueError as exc:
            reasons[i] = str(exc)
    return VolumeSweep(shape=get_shape(shape).name, tether_kind=kind, altitude_ft=h,
                       payload_lb=pay, excess_buoyancy=ex, volume_ft3=volume,
                       reasons=tuple(reasons))
