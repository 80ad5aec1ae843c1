"""Wind profiles: R1's operational and survival design winds, and tabulated profiles.

R1 §I specifies an operational wind of 10, 31, 40 and 54 knots at sea level,
5,000, 10,000 and 20,000 ft, fitted by ``v = 0.8794 (h + 350)^0.415`` knots,
and a survival wind of 1.3 times the operational one.  :func:`design_winds`
gives the pair a design is sized for: R1's profile at the design altitude, or
a site's own winds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from .units import DEG, KNOT_FPS
from .validation import check_array, scalar_or_array

__all__ = [
    "SURVIVAL_FACTOR",
    "MAX_DESIGN_WIND_KT",
    "operational_wind_knots",
    "survival_wind_knots",
    "operational_wind_fps",
    "survival_wind_fps",
    "TabulatedWind",
    "LinearTurn",
    "R1_PROFILE",
    "DesignWinds",
    "design_winds",
]

#: survival wind / operational wind (R1 §I).
SURVIVAL_FACTOR: float = 1.3

#: largest design wind a site may give, knots: twice the strongest winds measured at the
#: heights balloons fly (jet-stream cores of about 250 kt); past it no answer is physical.
MAX_DESIGN_WIND_KT: float = 500.0
_MIN_ALT_FT = -350.0
_MAX_ALT_FT = 155_000.0


def operational_wind_knots(altitude_ft: ArrayLike) -> float | np.ndarray:
    """R1 operational wind profile, ``0.8794 (h + 350)^0.415``.

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude above mean sea level, ft, in (-350, 155,000].

    Returns
    -------
    float or ndarray
        Wind speed, knots.

    Raises
    ------
    ValueError
        If an altitude is at or below -350 ft (where the fit has no value) or above
        155,000 ft.
    """
    h = check_array(
        altitude_ft, "altitude_ft", _MIN_ALT_FT, _MAX_ALT_FT, lo_open=True, unit="ft"
    )
    return scalar_or_array(0.8794 * (h + 350.0) ** 0.415, altitude_ft)


def survival_wind_knots(altitude_ft: ArrayLike) -> float | np.ndarray:
    """R1 survival wind: 1.3 times the operational wind.

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Wind speed, knots.
    """
    return SURVIVAL_FACTOR * operational_wind_knots(altitude_ft)


def operational_wind_fps(altitude_ft: ArrayLike) -> float | np.ndarray:
    """R1 operational wind profile in ft/s (the default wind of :mod:`tbal.cable`).

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Wind speed, ft/s.
    """
    return operational_wind_knots(altitude_ft) * KNOT_FPS


def survival_wind_fps(altitude_ft: ArrayLike) -> float | np.ndarray:
    """R1 survival wind profile in ft/s.

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Wind speed, ft/s.
    """
    return survival_wind_knots(altitude_ft) * KNOT_FPS


@dataclass(frozen=True)
class TabulatedWind:
    """A wind profile given at discrete altitudes, linearly interpolated.

    Calling the profile returns the speed; :meth:`direction_rad` returns the
    direction the wind blows toward, measured from the x axis.

    Parameters
    ----------
    altitudes_ft : sequence of float
        Strictly increasing altitudes, ft.
    speeds_fps : sequence of float
        Wind speed at each altitude (≥ 0), ft/s.
    directions_deg : sequence of float, optional
        Wind direction at each altitude, degrees; zero everywhere if omitted.

    Examples
    --------
    >>> w = TabulatedWind([0.0, 1000.0], [6.0, 16.0])
    >>> w(500.0)
    11.0
    """

    altitudes_ft: tuple[float, ...]
    speeds_fps: tuple[float, ...]
    directions_deg: tuple[float, ...] | None = field(default=None)

    def __post_init__(self) -> None:
        h = check_array(self.altitudes_ft, "altitudes_ft")
        v = check_array(self.speeds_fps, "speeds_fps", 0.0, np.inf, unit="ft/s")
        if h.ndim != 1 or h.size < 2:
            raise ValueError("altitudes_ft must be a 1-D sequence of at least 2 altitudes")
        if v.shape != h.shape:
            raise ValueError(
                f"speeds_fps must have one value per altitude ({h.size}), got {v.size}"
            )
        if np.any(np.diff(h) <= 0):
            raise ValueError("altitudes_ft must be strictly increasing")
        object.__setattr__(self, "altitudes_ft", tuple(float(x) for x in h))
        object.__setattr__(self, "speeds_fps", tuple(float(x) for x in v))
        if self.directions_deg is not None:
            d = check_array(self.directions_deg, "directions_deg")
            if d.shape != h.shape:
                raise ValueError(
                    f"directions_deg must have one value per altitude ({h.size}), got {d.size}"
                )
            object.__setattr__(self, "directions_deg", tuple(float(x) for x in d))

    @property
    def range_ft(self) -> tuple[float, float]:
        """Lowest and highest tabulated altitude, ft."""
        return self.altitudes_ft[0], self.altitudes_ft[-1]

    def _check(self, altitude_ft: ArrayLike) -> np.ndarray:
        lo, hi = self.range_ft
        return check_array(altitude_ft, "altitude_ft", lo, hi, unit="ft")

    def __call__(self, altitude_ft: ArrayLike) -> float | np.ndarray:
        """Wind speed at an altitude, linearly interpolated.

        Parameters
        ----------
        altitude_ft : float or array_like
            Altitude within the tabulated range, ft.

        Returns
        -------
        float or ndarray
            Wind speed, ft/s.

        Raises
        ------
        ValueError
            If an altitude lies outside the table.
        """
        h = self._check(altitude_ft)
        return scalar_or_array(np.interp(h, self.altitudes_ft, self.speeds_fps), altitude_ft)

    def direction_rad(self, altitude_ft: ArrayLike) -> float | np.ndarray:
        """Wind direction at an altitude, linearly interpolated.

        Parameters
        ----------
        altitude_ft : float or array_like
            Altitude within the tabulated range, ft.

        Returns
        -------
        float or ndarray
            Direction the wind blows toward, from the x axis, rad (0 where the
            profile has no directions).
        """
        h = self._check(altitude_ft)
        if self.directions_deg is None:
            return scalar_or_array(np.zeros_like(h), altitude_ft)
        d = np.interp(h, self.altitudes_ft, self.directions_deg) * DEG
        return scalar_or_array(d, altitude_ft)

    def scaled(self, factor: float) -> "TabulatedWind":
        """The same profile with every speed multiplied by ``factor`` (≥ 0).

        Parameters
        ----------
        factor : float
            Speed scale factor.

        Returns
        -------
        TabulatedWind
        """
        f = float(check_array(factor, "factor", 0.0, np.inf))
        return TabulatedWind(
            self.altitudes_ft, tuple(f * v for v in self.speeds_fps), self.directions_deg
        )


@dataclass(frozen=True)
class LinearTurn:
    """A wind direction that turns linearly with height, zero at a reference altitude.

    ``α(h) = turn_rad (h / top_altitude_ft − 1)``: the direction the wind blows
    toward is along x at ``top_altitude_ft`` and has turned by ``−turn_rad`` at
    sea level.  Callable, so it can be passed as ``wind_direction_rad`` to
    :func:`tbal.cable.solve`.

    Parameters
    ----------
    turn_rad : float
        Turn between sea level and the reference altitude, rad.
    top_altitude_ft : float
        Reference altitude (where the direction is 0), ft (> 0).
    """

    turn_rad: float
    top_altitude_ft: float

    def __post_init__(self) -> None:
        check_array(self.turn_rad, "turn_rad", -2 * np.pi, 2 * np.pi, unit="rad")
        check_array(self.top_altitude_ft, "top_altitude_ft", 0.0, _MAX_ALT_FT, lo_open=True,
                    unit="ft")

    def __call__(self, altitude_ft: ArrayLike) -> float | np.ndarray:
        """Direction at an altitude.

        Parameters
        ----------
        altitude_ft : float or array_like
            Altitude, ft.

        Returns
        -------
        float or ndarray
            Direction the wind blows toward, rad from the x axis.
        """
        h = np.asarray(altitude_ft, dtype=float)
        return self.turn_rad * (h / self.top_altitude_ft - 1.0)



#: :attr:`DesignWinds.source` of winds taken from R1's design profile.
R1_PROFILE: str = "r1_profile"


@dataclass(frozen=True)
class DesignWinds:
    """The survival and operational winds a design is sized for, and where they come from.

    Attributes
    ----------
    altitude_ft : float
        Design altitude the winds blow at, ft.
    survival_kt, operational_kt : float
        Survival wind (sizes the tether and the App. II weights) and operational
        wind (sets the cable profile), knots.
    source : str
        :data:`R1_PROFILE` (both from R1's §I profile at the altitude), ``"given"``
        (both given), ``"survival given"`` or ``"operational given"`` (the other
        one from R1's ratio :data:`SURVIVAL_FACTOR`).
    """

    altitude_ft: float
    survival_kt: float
    operational_kt: float
    source: str

    @property
    def from_r1_profile(self) -> bool:
        """True when both winds are R1's design profile at the altitude."""
        return self.source == R1_PROFILE

    @property
    def profile_scale(self) -> float:
        """Operational wind over R1's operational wind at the altitude (1 for R1's profile).

        The cable of a system hangs in R1's operational profile scaled by this
        factor, so the wind at the balloon is the operational wind.
        """
        if self.from_r1_profile:
            return 1.0
        return self.operational_kt / float(operational_wind_knots(self.altitude_ft))

    def describe(self) -> str:
        """One line: both winds and their source.

        Returns
        -------
        str
        """
        where = {
            R1_PROFILE: f"R1 §I design profile at {self.altitude_ft:,.0f} ft",
            "given": "given",
            "survival given": (f"survival given, operational = survival / {SURVIVAL_FACTOR:g} "
                               "(R1 §I)"),
            "operational given": (f"operational given, survival = {SURVIVAL_FACTOR:g} × "
                                  "operational (R1 §I)"),
        }[self.source]
        return (f"survival {self.survival_kt:.4g} kt, operational {self.operational_kt:.4g} kt "
                f"({where})")


def _wind_kt(value: object, name: str) -> float:
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number of knots in (0, {MAX_DESIGN_WIND_KT:g}] kt; "
                         f"got {value!r}") from None
    if not (np.isfinite(v) and 0.0 < v <= MAX_DESIGN_WIND_KT):
        raise ValueError(f"{name} must be a number of knots in (0, {MAX_DESIGN_WIND_KT:g}] kt "
                         f"(twice the strongest measured winds aloft); got {v:g} kt")
    return v


def design_winds(altitude_ft: float, survival_wind_kt: float | None = None,
                 operational_wind_kt: float | None = None) -> DesignWinds:
    """The design winds at an altitude: R1's profile unless a site's winds are given.

    With neither wind given both come from R1 §I at ``altitude_ft``
    (:func:`survival_wind_knots`, :func:`operational_wind_knots`), exactly as
    R1 sizes its systems.  With one given, the other follows R1's ratio,
    survival = :data:`SURVIVAL_FACTOR` × operational.

    Parameters
    ----------
    altitude_ft : float
        Design altitude, ft (above −350 ft).
    survival_wind_kt : float, optional
        Survival wind at the balloon, knots, in (0, :data:`MAX_DESIGN_WIND_KT`].
    operational_wind_kt : float, optional
        Operational wind at the balloon, knots, in (0, :data:`MAX_DESIGN_WIND_KT`], at most
        the survival wind.

    Returns
    -------
    DesignWinds

    Raises
    ------
    ValueError
        For a wind outside (0, :data:`MAX_DESIGN_WIND_KT`] kt, or a survival wind below
        the operational one (naming the argument).
    """
    h = float(check_array(altitude_ft, "altitude_ft", _MIN_ALT_FT, _MAX_ALT_FT, lo_open=True,
                          unit="ft"))
    if survival_wind_kt is None and operational_wind_kt is None:
        return DesignWinds(h, float(survival_wind_knots(h)), float(operational_wind_knots(h)),
                           R1_PROFILE)
    s = None if survival_wind_kt is None else _wind_kt(survival_wind_kt, "survival_wind_kt")
    o = None if operational_wind_kt is None else _wind_kt(operational_wind_kt,
                                                          "operational_wind_kt")
    if s is None:
        assert o is not None
        return DesignWinds(h, SURVIVAL_FACTOR * o, o, "operational given")
    if o is None:
        return DesignWinds(h, s, s / SURVIVAL_FACTOR, "survival given")
    if s < o:
        raise ValueError(
            f"survival_wind_kt = {s:g} kt is below operational_wind_kt = {o:g} kt: the survival "
            f"wind must be at least the operational one (R1 §I uses survival = "
            f"{SURVIVAL_FACTOR:g} × operational)")
    return DesignWinds(h, s, o, "given")
