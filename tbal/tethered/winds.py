"""Wind directions of R3's pilot-balloon readings: "coming from" and "blowing toward".

Pilot-balloon readings (R3 Table VI) give the bearing the wind comes *from*,
degrees true.  :class:`tbal.wind.TabulatedWind` stores the direction the wind
blows *toward*.  :func:`pilot_reading_wind` is the one place that converts (via
:func:`wind_toward_deg`); every :class:`TabulatedWind` made from readings holds
"toward" bearings, degrees clockwise from true north (x axis north, y axis
east), and :func:`wind_vector_ne` turns them into (north, east) wind
components.  :func:`wind_from_deg` converts back for display.  R3's own runs
are read by :func:`tbal.tethered.cases.pilot_balloon_wind`.
"""

from __future__ import annotations

import numpy as np

from ..validation import check_array
from ..wind import TabulatedWind

__all__ = ["wind_toward_deg", "wind_from_deg", "wind_vector_ne", "pilot_reading_wind",
           "relative_wind_turn_deg", "direction_spread_deg"]


def wind_toward_deg(from_deg: "np.ndarray | list[float] | float") -> np.ndarray:
    """Bearing the wind blows toward, from the bearing it comes from.

    Parameters
    ----------
    from_deg : float or array_like
        Meteorological wind direction (where the wind comes from), degrees
        true, one value per altitude in profile order.

    Returns
    -------
    ndarray
        Direction the wind blows toward, degrees clockwise from true north,
        unwrapped along the profile (no 360° jumps, so linear interpolation
        between altitudes turns the short way); the first value in [0, 360).
    """
    d = np.atleast_1d(check_array(from_deg, "from_deg")).astype(float)
    toward = np.mod(d + 180.0, 360.0)
    return np.degrees(np.unwrap(np.radians(toward)))


def wind_from_deg(toward_deg: "np.ndarray | list[float] | float") -> np.ndarray:
    """Meteorological direction (coming from) of a "toward" bearing.

    Parameters
    ----------
    toward_deg : float or array_like
        Direction the wind blows toward, degrees clockwise from true north.

    Returns
    -------
    ndarray
        Direction the wind comes from, degrees true in [0, 360).
    """
    d = np.atleast_1d(check_array(toward_deg, "toward_deg")).astype(float)
    return np.mod(d + 180.0, 360.0)


def wind_vector_ne(wind: TabulatedWind, altitude_ft: "np.ndarray | float") -> np.ndarray:
    """Horizontal wind vector (north, east) of a profile with "toward" directions.

    Parameters
    ----------
    wind : TabulatedWind
        Profile whose ``direction_rad`` is the bearing the wind blows toward,
        clockwise from true north (as :func:`pilot_reading_wind` builds it).
    altitude_ft : float or array_like
        Altitude within the profile, ft MSL.

    Returns
    -------
    ndarray
        Shape ``(..., 2)``: wind velocity toward the north and toward the
        east, ft/s.
    """
    speed = np.asarray(wind(altitude_ft), float)
    a = np.asarray(wind.direction_rad(altitude_ft), float)
    return np.stack([speed * np.cos(a), speed * np.sin(a)], axis=-1)


def pilot_reading_wind(altitudes_ft: "np.ndarray | list[float]", speeds_fps: "np.ndarray | list[float]",
                       from_deg: "np.ndarray | list[float]") -> TabulatedWind:
    """A wind profile from pilot-balloon readings (direction the wind comes from).

    Parameters
    ----------
    altitudes_ft : array_like
        Increasing altitudes, ft MSL.
    speeds_fps : array_like
        Wind speed at each altitude, ft/s.
    from_deg : array_like
        Direction the wind comes from at each altitude, degrees true.

    Returns
    -------
    TabulatedWind
        The profile with ``directions_deg`` converted to the bearing the wind
        blows toward (:func:`wind_toward_deg`), as ``TabulatedWind`` defines it.
    """
    return TabulatedWind(tuple(float(h) for h in altitudes_ft), tuple(float(v) for v in speeds_fps),
                         tuple(float(d) for d in wind_toward_deg(from_deg)))


def relative_wind_turn_deg(side_fps: "np.ndarray | float", steady_fps: "np.ndarray | float") -> np.ndarray:
    """Angle by which a side gust turns the relative wind, arctan(side / steady).

    Parameters
    ----------
    side_fps : float or array_like
        Side-gust speed, ft/s (positive to the right).
    steady_fps : float or array_like
        Steady wind speed, ft/s (> 0).

    Returns
    -------
    ndarray
        Turn of the wind direction, degrees (positive: toward the gust's side).
    """
    side = check_array(side_fps, "side_fps", unit="ft/s")
    steady = check_array(steady_fps, "steady_fps", 0.0, np.inf, lo_open=True, unit="ft/s")
    return np.degrees(np.arctan2(side, steady))


def direction_spread_deg(directions_deg: "np.ndarray | list[float]") -> float:
    """How far a set of wind directions spreads: the narrowest arc holding them all.

    Bearings wrap at 360°, so 350° and 10° spread by 20°, not 340°.

    Parameters
    ----------
    directions_deg : array_like
        Bearings, degrees (any convention, "from" or "toward", as long as one is used).

    Returns
    -------
    float
        Width of the narrowest arc containing every bearing, degrees, in [0, 360).
    """
    d = check_array(directions_deg, "directions_deg", unit="deg").reshape(-1)
    if d.size == 0:
        raise ValueError("directions_deg must hold at least one bearing, deg")
    b = np.sort(np.mod(d, 360.0))
    gaps = np.diff(np.concatenate([b, [b[0] + 360.0]]))
    return float(360.0 - gaps.max())
