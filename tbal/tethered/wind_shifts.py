"""Changes of the whole wind profile for the simulation: speed steps and ramps, direction shifts.

The model's steady wind is a profile U(h) blowing along +X.  A wind change multiplies it by a
dimensionless vector f(t): the wind at every height h becomes U(h)·f(t), with

    f(t) = s(t) · (cos χ(t), −sin χ(t), 0),

s the speed factor (the profile keeps its shape and scales as a whole) and χ the turn of its
direction.  Unlike a uniform :class:`~tbal.tethered.gusts.Gust`, the air velocity a change adds,
U(h)·(f(t) − e_X), depends on height as the wind does: a 30° turn adds 2 U(h) sin 15° across the
wind at every height, more at the balloon than along the tether's low links.

Sign of a turn: a positive χ veers the wind (clockwise seen from above: from blowing along +X
toward −Y), so that the new wind comes from the balloon's right and the balloon faces it with its
nose yawed right by χ (ψ = +χ, :mod:`tbal.tethered.equations`).

Each change is a callable ``f(t) -> (3,)`` with the ``breakpoints`` (s) where it switches or
starts and ends a ramp, which :func:`tbal.tethered.integrator.simulate` takes as
``wind_change``: :class:`WindSpeedStep`, :class:`WindSpeedRamp`, :class:`WindDirectionShift`,
and :class:`WindChanges` (several at once: speed factors multiply, turns add).

Examples
--------
>>> WindSpeedStep(1.3, start_s=2.0)(5.0)
array([1.3, 0. , 0. ])
>>> f = WindDirectionShift(90.0, start_s=0.0, ramp_s=10.0)
>>> f(10.0).round(6).tolist()
[0.0, -1.0, 0.0]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import DEG
from ..validation import check_array

__all__ = ["MAX_SPEED_FACTOR", "WindChange", "WindSpeedStep", "WindSpeedRamp", "WindDirectionShift", "WindChanges"]

#: largest speed factor accepted, a wind ten times the steady profile.
MAX_SPEED_FACTOR: float = 10.0


def _fraction(t: float, start_s: float, ramp_s: float) -> float:
    """0 before ``start_s``, 1 after ``start_s + ramp_s``, linear between (a step if ramp_s = 0)."""
    if t < start_s:
        return 0.0
    if ramp_s <= 0.0 or t >= start_s + ramp_s:
        return 1.0
    return (t - start_s) / ramp_s


def _vector(speed: float, turn_rad: float) -> np.ndarray:
    return np.array([speed * np.cos(turn_rad), 0.0 - speed * np.sin(turn_rad), 0.0])


def _factor(value: float, name: str) -> float:
    return float(check_array(value, name, 0.0, MAX_SPEED_FACTOR, lo_open=True))


def _start(value: float) -> float:
    return float(check_array(value, "start_s", 0.0, unit="s"))


def _edges(start_s: float, ramp_s: float) -> tuple[float, ...]:
    return (start_s,) if ramp_s == 0.0 else (start_s, start_s + ramp_s)


class WindChange:
    """What every wind change shares: f(t) = s(t)·(cos χ(t), −sin χ(t), 0).

    A subclass gives its speed factor :meth:`speed_factor` or its turn :meth:`turn_rad`
    (each unchanged by default: one and zero) and its ``breakpoints``.
    """

    def speed_factor(self, t: float) -> float:
        """Speed factor s(t) of the wind profile (unchanged by default: one).

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Wind speed over the steady speed at every height.
        """
        return 1.0

    def turn_rad(self, t: float) -> float:
        """Turn χ(t) of the wind's direction (none by default: zero).

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Turn, rad (positive veers the wind).
        """
        return 0.0

    def __call__(self, t: float) -> np.ndarray:
        """Wind factor f(t): the wind at height h is U(h)·f(t).

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        ndarray
            (X, Y, Z) components, dimensionless, shape (3,).
        """
        return _vector(self.speed_factor(t), self.turn_rad(t))


@dataclass(frozen=True)
class WindSpeedStep(WindChange):
    """The whole wind profile scaled by a factor from a time on: U(h) → factor·U(h).

    Parameters
    ----------
    factor : float
        New speed over the steady speed at every height, in (0, 10] (R1's survival wind
        over its operational wind is a factor of the same profile).
    start_s : float
        Time of the step, s (≥ 0).
    """

    factor: float
    start_s: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "factor", _factor(self.factor, "factor"))
        object.__setattr__(self, "start_s", _start(self.start_s))

    @classmethod
    def from_speeds(cls, from_fps: float, to_fps: float, start_s: float = 0.0) -> "WindSpeedStep":
        """The step from a wind speed V0 to V1 at one height (the profile keeps its shape).

        Parameters
        ----------
        from_fps : float
            Steady wind speed V0 at the reference height, ft/s (> 0).
        to_fps : float
            Wind speed V1 after the step at that height, ft/s (> 0).
        start_s : float
            Time of the step, s (≥ 0).

        Returns
        -------
        WindSpeedStep
        """
        return cls(_ratio(from_fps, to_fps), start_s)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Time of the step, s."""
        return (self.start_s,)

    def speed_factor(self, t: float) -> float:
        """Speed factor s(t) of the wind profile.

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Wind speed over the steady speed at every height.
        """
        return self.factor if t >= self.start_s else 1.0


def _ratio(from_fps: float, to_fps: float) -> float:
    v0 = float(check_array(from_fps, "from_fps", 0.0, lo_open=True, unit="ft/s"))
    v1 = float(check_array(to_fps, "to_fps", 0.0, MAX_SPEED_FACTOR * v0, lo_open=True, unit="ft/s"))
    return v1 / v0


@dataclass(frozen=True)
class WindSpeedRamp(WindChange):
    """The whole wind profile scaled linearly from one factor to another over a time.

    Parameters
    ----------
    to_factor : float
        Speed factor at the end of the ramp, in (0, 10].
    ramp_s : float
        Duration of the ramp, s (> 0).
    start_s : float
        Time the ramp starts, s (≥ 0).
    from_factor : float
        Speed factor before and at the start of the ramp, in (0, 10] (1: the steady wind).
    """

    to_factor: float
    ramp_s: float
    start_s: float = 0.0
    from_factor: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "to_factor", _factor(self.to_factor, "to_factor"))
        object.__setattr__(self, "from_factor", _factor(self.from_factor, "from_factor"))
        object.__setattr__(self, "start_s", _start(self.start_s))
        object.__setattr__(self, "ramp_s", float(check_array(self.ramp_s, "ramp_s", 0.0, lo_open=True,
                                                             unit="s")))

    @classmethod
    def from_speeds(cls, from_fps: float, to_fps: float, ramp_s: float,
                    start_s: float = 0.0) -> "WindSpeedRamp":
        """The ramp from the steady wind speed V0 to V1 at one height over ``ramp_s``.

        Parameters
        ----------
        from_fps : float
            Steady wind speed V0 at the reference height, ft/s (> 0).
        to_fps : float
            Wind speed V1 at the end of the ramp at that height, ft/s (> 0).
        ramp_s : float
            Duration of the ramp, s (> 0).
        start_s : float
            Time the ramp starts, s (≥ 0).

        Returns
        -------
        WindSpeedRamp
        """
        return cls(_ratio(from_fps, to_fps), ramp_s, start_s)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Start and end of the ramp, s."""
        return _edges(self.start_s, self.ramp_s)

    def speed_factor(self, t: float) -> float:
        """Speed factor s(t) of the wind profile.

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Wind speed over the steady speed at every height.
        """
        a = _fraction(t, self.start_s, self.ramp_s)
        return self.from_factor + a * (self.to_factor - self.from_factor)


@dataclass(frozen=True)
class WindDirectionShift(WindChange):
    """The whole wind profile turned by an angle, at once or over a time.

    Parameters
    ----------
    turn_deg : float
        Turn of the wind's direction, degrees in [−180, 180]; positive veers it (clockwise
        seen from above), so the balloon must yaw nose right to face it.
    start_s : float
        Time the shift starts, s (≥ 0).
    ramp_s : float
        Duration of the turn, s (≥ 0; 0 = a step).
    """

    turn_deg: float
    start_s: float = 0.0
    ramp_s: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "turn_deg", float(check_array(self.turn_deg, "turn_deg", -180.0, 180.0,
                                                               unit="deg")))
        object.__setattr__(self, "start_s", _start(self.start_s))
        object.__setattr__(self, "ramp_s", float(check_array(self.ramp_s, "ramp_s", 0.0, unit="s")))

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Start (and end, for a ramp) of the turn, s."""
        return _edges(self.start_s, self.ramp_s)

    def turn_rad(self, t: float) -> float:
        """Turn χ(t) of the wind's direction.

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Turn, rad (positive veers the wind).
        """
        return _fraction(t, self.start_s, self.ramp_s) * self.turn_deg * DEG


@dataclass(frozen=True)
class WindChanges(WindChange):
    """Several wind changes at once: their speed factors multiply and their turns add.

    Parameters
    ----------
    changes : sequence of WindSpeedStep, WindSpeedRamp or WindDirectionShift
        The changes (at least one).
    """

    changes: tuple

    def __post_init__(self) -> None:
        c = tuple(self.changes)
        if not c or not all(isinstance(x, WindChange) and not isinstance(x, WindChanges) for x in c):
            raise ValueError("changes must be a non-empty sequence of WindSpeedStep, WindSpeedRamp "
                             "or WindDirectionShift")
        object.__setattr__(self, "changes", c)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times at which any change switches, s (sorted)."""
        return tuple(sorted({t for c in self.changes for t in c.breakpoints}))

    def speed_factor(self, t: float) -> float:
        """Speed factor s(t): the product of the changes' factors.

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Wind speed over the steady speed at every height.
        """
        return float(np.prod([c.speed_factor(t) for c in self.changes]))

    def turn_rad(self, t: float) -> float:
        """Turn χ(t) of the wind's direction: the sum of the changes' turns.

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        float
            Turn, rad (positive veers the wind).
        """
        return float(sum(c.turn_rad(t) for c in self.changes))

