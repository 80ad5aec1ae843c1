"""Uniform gusts for the tethered-balloon simulation: air velocity added to the wind.

A :class:`Gust` blows a constant (X downwind, Y right, Z up) velocity for a
time; a :class:`GustSequence` adds several.  Both are callables ``g(t) -> (3,)
ft/s`` and tell the integrator (:func:`tbal.tethered.integrator.simulate`)
where they switch (``breakpoints``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..validation import check_array

__all__ = ["Gust", "GustSequence"]


@dataclass(frozen=True)
class Gust:
    """A uniform gust: air velocity added to the steady wind for a time.

    Parameters
    ----------
    along_fps : float
        Component along the steady wind (+X, downwind), ft/s.
    lateral_fps : float
        Component to the right (+Y), ft/s.
    vertical_fps : float
        Upward component (+Z), ft/s.
    start_s : float
        Time the gust starts, s (≥ 0).
    duration_s : float
        How long it lasts, s (> 0; ``inf`` for a constant gust).

    Examples
    --------
    >>> g = Gust(lateral_fps=3.0, start_s=1.0, duration_s=40.0)
    >>> g(10.0)
    array([0., 3., 0.])
    """

    along_fps: float = 0.0
    lateral_fps: float = 0.0
    vertical_fps: float = 0.0
    start_s: float = 0.0
    duration_s: float = float("inf")

    def __post_init__(self) -> None:
        for name in ("along_fps", "lateral_fps", "vertical_fps"):
            object.__setattr__(self, name, float(check_array(getattr(self, name), name, unit="ft/s")))
        object.__setattr__(self, "start_s", float(check_array(self.start_s, "start_s", 0.0, unit="s")))
        d = float(np.asarray(self.duration_s, float))
        if not d > 0.0:
            raise ValueError(f"duration_s must lie in (0, inf] s; got {self.duration_s!r}")
        object.__setattr__(self, "duration_s", d)

    @property
    def end_s(self) -> float:
        """Time the gust ends, s (``inf`` for a constant gust)."""
        return self.start_s + self.duration_s

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times at which the gust switches, s."""
        return tuple(t for t in (self.start_s, self.end_s) if np.isfinite(t))

    @property
    def vector_fps(self) -> np.ndarray:
        """(X, Y, Z) components while the gust blows, ft/s."""
        return np.array([self.along_fps, self.lateral_fps, self.vertical_fps])

    def __call__(self, t: float) -> np.ndarray:
        """Gust velocity (X, Y, Z) at time ``t`` (s), ft/s."""
        on = self.start_s <= t < self.end_s
        return self.vector_fps if on else np.zeros(3)


@dataclass(frozen=True)
class GustSequence:
    """Sum of several gusts (each a :class:`Gust`).

    Parameters
    ----------
    gusts : sequence of Gust
        The gusts; their velocities add.
    """

    gusts: tuple[Gust, ...]

    def __post_init__(self) -> None:
        g = tuple(self.gusts)
        if not all(isinstance(x, Gust) for x in g):
            raise ValueError("gusts must be a sequence of tbal.tethered.simulation.Gust")
        object.__setattr__(self, "gusts", g)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times at which any gust switches, s (sorted)."""
        return tuple(sorted({t for g in self.gusts for t in g.breakpoints}))

    def __call__(self, t: float) -> np.ndarray:
        """Total gust velocity (X, Y, Z) at time ``t`` (s), ft/s."""
        out = np.zeros(3)
        for g in self.gusts:
            out = out + g(t)
        return out
