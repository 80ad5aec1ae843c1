"""Stability maps: a tethered balloon's equilibrium and least-damped modes against wind speed.

Beyond the reports.  :func:`stability_map` follows a system's static equilibrium
(:mod:`tbal.tethered.equilibrium`) from near-calm to the survival wind — its wind profile
scaled as a whole, as the equilibrium's own continuation in wind speed does, each solve
starting from the last solved state — and linearizes it there
(:mod:`tbal.tethered.linear`): per wind, C's altitude and downwind distance, the tension at
both ends of the tether, the pitch trim, and for each motion (longitudinal, lateral) the
least-damped resolved mode with its natural frequency, damping ratio, period, time to half
(or double) amplitude and whether every root of the motion is stable.

The mode reported is the least-damped of the motion's low modes that the N-link chain
resolves (:mod:`tbal.tethered.resolved_modes`): the least-damped root of all is the chain's
highest link mode, whose frequency rises with N and whose damping ratio falls toward zero
(:mod:`tbal.tethered.link_count`), a product of the discretization.  The verdict
(``stable``, ``max_real_1_s``) still takes every root: an unstable root anywhere, resolved
or not, makes the motion unstable.

The survival wind is R1's: :data:`tbal.wind.SURVIVAL_FACTOR` times the profile's wind at the
reference altitude (R1 §I: 1.3 × operational).

:mod:`tbal.tethered.stability_band` repeats the map over the inputs no report measured.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Callable

import numpy as np
import pandas as pd

from ..units import KNOT_FPS
from ..validation import check_array, check_positive
from ..wind import SURVIVAL_FACTOR
from .equilibrium import Equilibrium, equilibrium, equilibrium_from
from .linear import lateral, longitudinal
from .resolved_modes import reported_roots
from .system import TetheredBalloon

__all__ = ["MOTIONS", "MAX_WINDS", "MotionVerdict", "MapPoint", "StabilityMap", "stability_map",
           "reference_winds_kt", "motion_verdict", "NEUTRAL_1_S", "clear_map_cache"]

#: the two motions of R3's linear models.
MOTIONS: tuple[str, ...] = ("longitudinal", "lateral")
#: the most winds one map takes.
MAX_WINDS: int = 400
#: a root with real part below this (1/s) counts as stable: the calm-air yaw and roll of
#: an axisymmetric balloon are neutral to rounding.
NEUTRAL_1_S: float = 1e-9


@dataclass(frozen=True)
class MotionVerdict:
    """The least-damped resolved mode of one motion at one wind, and its verdict.

    The mode is the least-damped of the motion's low roots that the chain resolves
    (:func:`tbal.tethered.resolved_modes.reported_roots`); ``max_real_1_s`` and ``stable``
    take every root, resolved or not.

    Attributes
    ----------
    natural_frequency_rad_s : float
        |s| of the least-damped resolved root, rad/s.
    damping_ratio : float
        Its damping ratio (−1 for a real root growing, +1 for a real root decaying).
    period_s : float
        2π / damped frequency, s (inf for a real root).
    time_to_half_s : float
        ln 2 / (−Re s), s; negative: time to double.
    max_real_1_s : float
        Largest real part of any root of the motion, 1/s (> 0: unstable).
    stable : bool
        Every root of the motion has a non-positive real part.
    label : str
        The mode's label (:mod:`tbal.tethered.modes`).
    lowest_frequency_rad_s : float
        Natural frequency of the motion's slowest oscillatory mode (the balloon swinging
        on its tether near calm; R3's "first" mode), rad/s; NaN if it has none.
    lowest_damping_ratio : float
        That mode's damping ratio (NaN if none).
    excluded_roots : int
        Roots (real roots, and complex pairs once) the mode was not chosen from: above the
        low band or not resolved by the chain.
    resolved : bool
        Whether the mode reported is resolved (False only when the chain resolves none of
        the low band: too few links; the mode is then the band's least-damped).
    """

    natural_frequency_rad_s: float
    damping_ratio: float
    period_s: float
    time_to_half_s: float
    max_real_1_s: float
    stable: bool
    label: str
    lowest_frequency_rad_s: float = float("nan")
    lowest_damping_ratio: float = float("nan")
    excluded_roots: int = 0
    resolved: bool = True


def motion_verdict(model) -> MotionVerdict:
    """The least-damped resolved mode of a linear model and whether all its roots are stable.

    Parameters
    ----------
    model : LinearModel
        :class:`tbal.tethered.linear.LinearModel`.

    Returns
    -------
    MotionVerdict
    """
    m = model.first_modes()
    mask, ok = reported_roots(m["natural_frequency"].to_numpy(), (m["imag"] > 0).to_numpy())
    cand = np.flatnonzero(mask)
    i = int(cand[np.argmin(m["damping_ratio"].to_numpy()[cand])])
    r = m.iloc[i]
    wd = float(r["damped_frequency"])
    top = float(m["real"].max())
    osc = m[m["imag"] > 0].sort_values("natural_frequency")
    return MotionVerdict(float(r["natural_frequency"]), float(r["damping_ratio"]),
                         float(2 * np.pi / wd) if wd > 0 else float("inf"),
                         float(r["time_to_half"]), top, bool(top <= NEUTRAL_1_S), str(r["label"]),
                         float(osc["natural_frequency"].iloc[0]) if len(osc) else float("nan"),
                         float(osc["damping_ratio"].iloc[0]) if len(osc) else float("nan"),
                         int(mask.size - cand.size), ok)


@dataclass(frozen=True)
class MapPoint:
    """Equilibrium and the two motions' verdicts at one wind.

    Attributes
    ----------
    wind_kt : float
        Wind of the scaled profile at the reference altitude, kt.
    wind_factor : float
        Factor on the system's wind profile.
    wind_at_balloon_kt : float
        Wind at the balloon in the equilibrium, kt.
    altitude_ft, downwind_ft : float
        C above and downwind of the anchor, ft.
    top_tension_lb, bottom_tension_lb : float
        Tether tension at C and at the anchor, lb.
    theta_deg : float
        Pitch trim, deg.
    longitudinal, lateral : MotionVerdict or None
        None where there is no equilibrium.
    reason : str
        Why there is no equilibrium (empty otherwise).
    """

    wind_kt: float
    wind_factor: float
    wind_at_balloon_kt: float
    altitude_ft: float
    downwind_ft: float
    top_tension_lb: float
    bottom_tension_lb: float
    theta_deg: float
    longitudinal: MotionVerdict | None
    lateral: MotionVerdict | None
    reason: str = ""


_NAN = float("nan")


@dataclass(frozen=True)
class StabilityMap:
    """A system's equilibrium and stability against wind speed.

    Attributes
    ----------
    label : str
        The system's label.
    reference_altitude_ft : float
        Altitude (ft MSL) whose wind labels the points.
    reference_wind_kt : float
        The system's own wind there (R1's operational wind for an R1 system), kt.
    survival_wind_kt : float
        :data:`tbal.wind.SURVIVAL_FACTOR` × ``reference_wind_kt``, kt.
    points : tuple of MapPoint
        One per wind, in the order given.
    """

    label: str
    reference_altitude_ft: float
    reference_wind_kt: float
    survival_wind_kt: float
    points: tuple[MapPoint, ...]

    def to_frame(self) -> pd.DataFrame:
        """One row per wind and motion.

        Returns
        -------
        pandas.DataFrame
            Columns ``wind_kt``, ``motion``, ``natural_frequency_rad_s``, ``damping_ratio``,
            ``period_s``, ``time_to_half_s``, ``max_real_1_s``, ``stable``, ``label``,
            ``lowest_frequency_rad_s``, ``lowest_damping_ratio``, ``excluded_roots``,
            ``resolved`` (:class:`MotionVerdict`), ``wind_factor``, ``wind_at_balloon_kt``, ``altitude_ft``, ``downwind_ft``,
            ``tension_lb`` (at C), ``anchor_tension_lb``, ``theta_deg``, ``reason``.
        """
        rows = []
        for p in self.points:
            for motion in MOTIONS:
                v = getattr(p, motion)
                rows.append(dict(
                    wind_kt=p.wind_kt, motion=motion,
                    natural_frequency_rad_s=v.natural_frequency_rad_s if v else _NAN,
                    damping_ratio=v.damping_ratio if v else _NAN,
                    period_s=v.period_s if v else _NAN,
                    time_to_half_s=v.time_to_half_s if v else _NAN,
                    max_real_1_s=v.max_real_1_s if v else _NAN,
                    stable=v.stable if v else None, label=v.label if v else "",
                    lowest_frequency_rad_s=v.lowest_frequency_rad_s if v else _NAN,
                    lowest_damping_ratio=v.lowest_damping_ratio if v else _NAN,
                    excluded_roots=v.excluded_roots if v else 0,
                    resolved=v.resolved if v else None,
                    wind_factor=p.wind_factor, wind_at_balloon_kt=p.wind_at_balloon_kt,
                    altitude_ft=p.altitude_ft, downwind_ft=p.downwind_ft,
                    tension_lb=p.top_tension_lb, anchor_tension_lb=p.bottom_tension_lb,
                    theta_deg=p.theta_deg, reason=p.reason))
        return pd.DataFrame(rows)

    def verdict(self, motion: str) -> str:
        """One phrase: stable or unstable at every wind solved, or where it changes.

        Parameters
        ----------
        motion : str
            ``"longitudinal"`` or ``"lateral"``.

        Returns
        -------
        str
        """
        if motion not in MOTIONS:
            raise ValueError(f"motion must be one of {MOTIONS}, got {motion!r}")
        pts = [(p.wind_kt, getattr(p, motion).stable) for p in self.points
               if getattr(p, motion) is not None]
        if not pts:
            return "no equilibrium"
        flags = [s for _, s in pts]
        span = f"{pts[0][0]:.0f}–{pts[-1][0]:.0f} kt"
        if all(flags):
            return f"stable at {span}"
        if not any(flags):
            return f"unstable at {span}"
        changes = [f"{'stable' if b else 'unstable'} from {w:.0f} kt"
                   for (_, a), (w, b) in zip(pts, pts[1:]) if a != b]
        return f"{'stable' if flags[0] else 'unstable'} at {pts[0][0]:.0f} kt, " + ", ".join(changes)


def _reference(system: TetheredBalloon, altitude_ft: float | None) -> tuple[float, float]:
    lo, hi = system.wind.range_ft
    h = (system.ground_altitude_ft + float(equilibrium(system).node_altitude_ft[-1])
         if altitude_ft is None else float(altitude_ft))
    if not lo <= h <= hi:
        raise ValueError(f"reference_altitude_ft must lie in the wind profile's range "
                         f"[{lo}, {hi}] ft, got {h}")
    return h, float(system.wind(h)) / KNOT_FPS


def reference_winds_kt(reference_wind_kt: float, n: int = 20, calm_kt: float = 1.0) -> tuple[float, ...]:
    """``n`` winds from ``calm_kt`` to the survival wind, kt.

    Parameters
    ----------
    reference_wind_kt : float
        The operational wind at the reference altitude, kt (> 0).
    n : int
        Number of winds (2 … :data:`MAX_WINDS`).
    calm_kt : float
        The first, near-calm wind, kt (> 0).

    Returns
    -------
    tuple of float
    """
    check_positive(reference_wind_kt, "reference_wind_kt", "kt")
    check_positive(calm_kt, "calm_kt", "kt")
    if not isinstance(n, (int, np.integer)) or not 2 <= n <= MAX_WINDS:
        raise ValueError(f"n must be an integer in [2, {MAX_WINDS}], got {n!r}")
    return tuple(float(v) for v in np.linspace(calm_kt, SURVIVAL_FACTOR * reference_wind_kt, n))


def _point(system: TetheredBalloon, wind_kt: float, factor: float,
           start: Equilibrium | None) -> tuple[MapPoint, Equilibrium | None]:
    s = system if factor == 1.0 else replace(system, wind=system.wind.scaled(factor))
    try:
        eq = equilibrium_from(s, start)
    except ValueError as err:
        return MapPoint(wind_kt, factor, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN, None, None,
                        str(err).splitlines()[0]), None
    return MapPoint(wind_kt, factor, eq.wind_fps / KNOT_FPS, float(eq.node_altitude_ft[-1]),
                    float(eq.node_downwind_ft[-1]), float(eq.tension_lb[-1]),
                    float(eq.tension_lb[0]), eq.theta_deg, motion_verdict(longitudinal(s, eq)),
                    motion_verdict(lateral(s, eq))), eq


@lru_cache(maxsize=512)
def _map_cached(system: TetheredBalloon, winds_kt: tuple[float, ...] | None,
                reference_altitude_ft: float | None, n_winds: int) -> StabilityMap:
    return _solve_map(system, winds_kt, reference_altitude_ft, n_winds, None)


def _solve_map(system: TetheredBalloon, winds_kt: tuple[float, ...] | None,
               reference_altitude_ft: float | None, n_winds: int,
               on_wind: Callable[[], object] | None) -> StabilityMap:
    h, v_ref = _reference(system, reference_altitude_ft)
    if v_ref <= 0.0:
        raise ValueError(f"the system's wind at the reference altitude {h:.0f} ft is calm; "
                         "no wind profile to scale")
    winds = reference_winds_kt(v_ref, n_winds) if winds_kt is None else winds_kt
    order = np.argsort(winds, kind="stable")
    pts: list[MapPoint | None] = [None] * len(winds)
    start = None
    for i in order:
        w = winds[i]
        pts[i], eq = _point(system, w, w / v_ref, start)
        start = eq if eq is not None else start
        if on_wind is not None:
            on_wind()
    return StabilityMap(system.label, h, v_ref, SURVIVAL_FACTOR * v_ref, tuple(pts))


def clear_map_cache() -> None:
    """Forget the memoized maps (for timing a cold map).

    Returns
    -------
    None
    """
    _map_cached.cache_clear()


def stability_map(system: TetheredBalloon, winds_kt=None, *, reference_altitude_ft: float | None = None,
                  n_winds: int = 20, max_winds: int = MAX_WINDS,
                  on_wind: Callable[[], object] | None = None) -> StabilityMap:
    """Equilibrium and least-damped resolved modes of both motions against wind speed.

    Each wind scales the system's whole wind profile by ``wind / reference wind`` (the
    reference wind being the profile's at ``reference_altitude_ft``); the winds are solved
    in increasing order, each equilibrium starting from the last one solved
    (:func:`tbal.tethered.equilibrium.equilibrium_from`), falling back to the full search.
    A wind with no equilibrium (e.g. a balloon with negative free lift in a light wind)
    gets a point without verdicts and the one-line reason.  Memoized per (frozen) input.

    Parameters
    ----------
    system : TetheredBalloon
        The system (its wind profile is the operational one, e.g. R1's).
    winds_kt : sequence of float, optional
        Winds at the reference altitude, kt (≥ 0, finite, at most :data:`MAX_WINDS`);
        ``n_winds`` from 1 kt to the survival wind by default (:func:`reference_winds_kt`).
    reference_altitude_ft : float, optional
        Altitude of the wind that labels the points, ft MSL; C's altitude in the
        system's own wind by default.
    n_winds : int
        Number of default winds.
    max_winds : int
        Cap on the number of winds (default :data:`MAX_WINDS`); raise it deliberately
        for a finer map (each wind is one equilibrium and two linearizations).
    on_wind : callable, optional
        Called with no argument after each wind is solved (a progress bar's
        ``update``); the map is then solved afresh rather than taken from the memo.

    Returns
    -------
    StabilityMap

    Raises
    ------
    ValueError
        For winds that are negative or not finite (naming ``winds_kt``), too many winds,
        or a reference altitude outside the wind profile.
    """
    if winds_kt is not None:
        w = check_array(winds_kt, "winds_kt", 0.0, np.inf, unit="kt").ravel()
        if not 1 <= w.size <= max_winds:
            raise ValueError(f"winds_kt must hold 1 to {max_winds} winds (max_winds), "
                             f"got {w.size}")
        winds_kt = tuple(float(v) for v in w)
    h = None if reference_altitude_ft is None else float(reference_altitude_ft)
    if on_wind is not None:
        return _solve_map(system, winds_kt, h, int(n_winds), on_wind)
    return _map_cached(system, winds_kt, h, int(n_winds))

