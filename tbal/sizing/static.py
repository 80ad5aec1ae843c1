"""Static sizing of a balloon/cable system (R1 §VI, Figs 37-41).

A system is a balloon shape and hull volume at a design altitude with a
payload and a tether construction.  Its no-wind *net static lift* is the
gross lift of the helium (97 % purity; the hull only for single hulls, hull
and inflated empennage for the Vee) less the balloon weight of R1 App. II
and the payload.  The survival wind (1.3 × operational) sizes the tether:
NOLARO to a breaking strength of 2.0 × the survival tension (any strength,
R1 Table IX), Amgal-Monitor to the next listed size at 1.5 × (R1 Table XI).
The winds are R1's design profile at the design altitude unless a site's own
are given (``survival_wind_kt``, ``operational_wind_kt``; :func:`tbal.wind.design_winds`):
the survival wind then sizes the tether and the App. II weights, the
operational one the cable of the sized system.

The static solution of R1 Figs 37-41 sets the net static lift against the
weight of a vertical tether from sea level to the design altitude, both as
functions of volume; where they cross is the smallest balloon that can
float its tether.  R1's *excess static buoyancy* is taken as the free lift
over the total weight lifted, ``(L_S − W_tether) / (W_B + P + W_tether)``
(for the 500,000 ft³ BJ at 20,000 ft, (7,504 − 6,485) / 16,018 = 6.4 %, the
"approximately 6 percent" of §VI).

The system summaries of Table XII live in :mod:`tbal.sizing.summaries` and the
design rules (safety factors, tether selection) in :mod:`tbal.sizing.rules`;
:mod:`tbal.sizing` exports the public names of all three.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .. import aero, atmosphere
from .. import wind as r1_wind
from ..cable import tethers
from .summaries import SystemSummary, system
from ..balloon.shapes import get as get_shape
from .rules import (design_inputs, held_tether, safety_factor, sized_tether, tether_kind_checked,
                    volume_range_checked)
from ..validation import check_array, check_range
from ..weights import HELIUM_PURITY, balloon_weight

__all__ = [
    "VOLUME_RANGE_FT3",
    "VOLUME_FLOOR_FT3",
    "XTOL_FT3",
    "StaticSolution",
    "sizing_margin",
    "static_solution",
    "minimum_static_volume",
    "SizingResult",
    "size",
    "sizing_result",
    "amgal_size_ranges",
]

#: default volume range searched by the static solution, ft³.
VOLUME_RANGE_FT3 = (5_000.0, 3_000_000.0)
#: the search extends below the range's lower end, by decades, down to this volume, ft³.
VOLUME_FLOOR_FT3 = 10.0
#: absolute tolerance of the sizing root, ft³.
XTOL_FT3 = 1.0


@dataclass(frozen=True)
class StaticSolution:
    """The curves of R1 Figs 37-41 for one shape, altitude, payload and tether.

    Attributes
    ----------
    shape, tether_kind : str
        Shape name and tether construction.
    altitude_ft, payload_lb : float
        Design altitude (ft) and payload (lb).
    volume_ft3 : ndarray
        Hull volumes, ft³.
    gross_static_lift_lb, balloon_weight_lb, net_static_lift_lb : ndarray
        Gross lift, W_B and L_S, lb.
    tension_survival_lb, required_breaking_strength_lb, breaking_strength_lb : ndarray
        Survival tension, SF × T and the sized tether's strength, lb
        (``inf`` where no construction is strong enough).
    tether_weight_lb : ndarray
        Weight of a vertical tether from sea level to the design altitude, lb
        (``inf`` where no construction is strong enough).
    winds : tbal.wind.DesignWinds
        The design winds (the survival one loads the tether).
    """

    shape: str
    tether_kind: str
    altitude_ft: float
    payload_lb: float
    volume_ft3: np.ndarray
    gross_static_lift_lb: np.ndarray
    balloon_weight_lb: np.ndarray
    net_static_lift_lb: np.ndarray
    tension_survival_lb: np.ndarray
    required_breaking_strength_lb: np.ndarray
    breaking_strength_lb: np.ndarray
    tether_weight_lb: np.ndarray
    winds: r1_wind.DesignWinds

    @property
    def excess_buoyancy(self) -> np.ndarray:
        """Free lift over the weight lifted, (L_S − W_t) / (W_B + P + W_t) (−1 without a tether)."""
        lifted = self.gross_static_lift_lb - self.net_static_lift_lb + self.tether_weight_lb
        with np.errstate(invalid="ignore"):
            out = (self.net_static_lift_lb - self.tether_weight_lb) / lifted
        return np.where(np.isfinite(self.tether_weight_lb), out, -1.0)

    def to_frame(self) -> pd.DataFrame:
        """The curves, one row per volume.

        Returns
        -------
        pandas.DataFrame
        """
        return pd.DataFrame({
            "volume_ft3": self.volume_ft3,
            "gross_static_lift_lb": self.gross_static_lift_lb,
            "balloon_weight_lb": self.balloon_weight_lb,
            "net_static_lift_lb": self.net_static_lift_lb,
            "tension_survival_lb": self.tension_survival_lb,
            "required_breaking_strength_lb": self.required_breaking_strength_lb,
            "breaking_strength_lb": self.breaking_strength_lb,
            "tether_weight_lb": self.tether_weight_lb,
            "excess_buoyancy": self.excess_buoyancy,
        })


def _curves(shape: str, volumes: np.ndarray, altitude_ft: float, payload_lb: float,
            tether_kind: str, shortfall: float, survival_wind_kt: ArrayLike | None
            ) -> dict[str, np.ndarray]:
    s = get_shape(shape)
    wb = balloon_weight(s, volumes, payload_lb, altitude_ft, wind_knots=survival_wind_kt)
    g = s.geometry(volumes, altitude_ft)
    gross = np.asarray(s.helium_volume_ft3(g)) * np.asarray(
        atmosphere.helium_unit_lift(altitude_ft, HELIUM_PURITY))
    l_s = gross - np.asarray(wb.total_lb) - payload_lb
    surv = aero.loads(s.name, volumes, altitude_ft, "survival", wind_knots=survival_wind_kt)
    t_s = np.hypot(l_s + surv.lift_lb, surv.drag_lb)
    req = safety_factor(tether_kind) * t_s
    strength, _, wt = sized_tether(tether_kind, req, shortfall)
    return dict(gross=np.atleast_1d(gross), wb=np.atleast_1d(wb.total_lb),
                ls=np.atleast_1d(l_s), t=np.atleast_1d(t_s), req=np.atleast_1d(req),
                bs=np.atleast_1d(strength),
                wt=np.atleast_1d(np.where(np.isfinite(wt), np.where(np.isfinite(wt), wt, 0.0)
                                          * altitude_ft, np.inf)))


def sizing_margin(
    shape: str,
    volumes_ft3: np.ndarray,
    altitude_ft: ArrayLike,
    payload_lb: ArrayLike,
    tether_kind: str,
    excess_buoyancy: float,
    amgal_shortfall: float,
    tether_weight_lb: ArrayLike | None = None,
    survival_wind_kt: ArrayLike | None = None,
) -> np.ndarray:
    """The sizing margin, free lift over the weight lifted less the required excess.

    ``(L_S − W_t) / (W_B + P + W_t) − excess_buoyancy``, elementwise over volumes,
    altitudes and payloads (broadcast); its first sign change from negative to
    non-negative in volume is the minimum static volume.  Inputs are taken as
    checked (:func:`minimum_static_volume` and :func:`tbal.sizing.batch.minimum_static_volumes`
    check them).

    Parameters
    ----------
    shape : str
        Shape name.
    volumes_ft3 : ndarray
        Hull volumes, ft³ (> 0).
    altitude_ft, payload_lb : array_like
        Design altitudes (ft) and payloads (lb), broadcast against the volumes.
    tether_kind : {"nolaro", "amgal"}
        Tether construction (checked).
    excess_buoyancy : float
        Required excess, in [0, 0.5).
    amgal_shortfall : float
        As :func:`system`.
    tether_weight_lb : array_like, optional
        Weight of a vertical tether held at a fixed size, lb; by default the
        tether sized to SF × survival tension.
    survival_wind_kt : array_like, optional
        Survival wind at the balloon, knots, broadcast against the volumes; by default
        R1's profile at each altitude (:func:`tbal.wind.design_winds`).

    Returns
    -------
    ndarray
        The margin (−1 where no tether is strong enough).
    """
    v, h, pay = np.broadcast_arrays(np.asarray(volumes_ft3, dtype=float),
                                    np.asarray(altitude_ft, dtype=float),
                                    np.asarray(payload_lb, dtype=float))
    shp = v.shape
    v_s = (None if survival_wind_kt is None
           else np.broadcast_to(np.asarray(survival_wind_kt, dtype=float), shp).ravel())
    c = _curves(shape, v.ravel(), h.ravel(), pay.ravel(), tether_kind, amgal_shortfall, v_s)
    wt = (c["wt"] if tether_weight_lb is None
          else np.broadcast_to(np.asarray(tether_weight_lb, dtype=float), shp).ravel())
    lifted = c["gross"] - c["ls"] + wt
    with np.errstate(invalid="ignore"):
        m = (c["ls"] - wt) / lifted - excess_buoyancy
    return np.where(np.isfinite(wt), m, -1.0).reshape(shp)


def static_solution(
    shape: str,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    volumes_ft3: ArrayLike | None = None,
    *,
    amgal_shortfall: float = 0.0,
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
) -> StaticSolution:
    """Net static lift and vertical tether weight against volume (R1 Figs 37-41).

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float
        Design altitude, ft.
    payload_lb : float
        Payload, lb (≥ 0).
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    volumes_ft3 : array_like, optional
        Hull volumes, ft³ (> 0); default 400 volumes from 20,000 to 800,000 ft³.
    amgal_shortfall : float
        As :func:`system`.
    survival_wind_kt, operational_wind_kt : float, optional
        Design winds at the balloon, knots; None: R1's profile at the altitude
        (:func:`tbal.wind.design_winds`).  The survival wind loads the tether.

    Returns
    -------
    StaticSolution
    """
    kind = tether_kind_checked(tether_kind)
    h, pay, short = design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    v = (np.linspace(20_000.0, 800_000.0, 400) if volumes_ft3 is None
         else np.atleast_1d(check_array(volumes_ft3, "volumes_ft3", 0.0, np.inf, lo_open=True,
                                        unit="ft³")))
    winds = r1_wind.design_winds(h, survival_wind_kt, operational_wind_kt)
    c = _curves(shape, v, h, pay, kind, short, winds.survival_kt)
    return StaticSolution(
        shape=get_shape(shape).name, tether_kind=kind, altitude_ft=h, payload_lb=pay,
        volume_ft3=v, gross_static_lift_lb=c["gross"], balloon_weight_lb=c["wb"],
        net_static_lift_lb=c["ls"], tension_survival_lb=c["t"],
        required_breaking_strength_lb=c["req"], breaking_strength_lb=c["bs"],
        tether_weight_lb=c["wt"], winds=winds,
    )


def minimum_static_volume(
    shape: str,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    *,
    excess_buoyancy: float = 0.0,
    volume_range_ft3: tuple[float, float] = VOLUME_RANGE_FT3,
    amgal_shortfall: float = 0.0,
    tether_strength_lb: float | None = None,
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
) -> float:
    """Smallest hull volume whose net static lift carries its vertical tether.

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float
        Design altitude, ft.
    payload_lb : float
        Payload, lb (≥ 0).
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    excess_buoyancy : float
        Required free lift over the weight lifted, (L_S − W_t) / (W_B + P + W_t), in [0, 0.5).
    volume_range_ft3 : tuple of float
        Volumes searched, ft³.
    amgal_shortfall : float
        As :func:`system`.
    tether_strength_lb : float, optional
        Hold the tether fixed at this breaking strength (lb) instead of sizing
        it from the survival tension (R1 §VI: "the minimum size possible with
        a 1/4-inch rope"): a tether of ``tether_kind``, NOLARO from R1 Table IX
        (outside it, its construction relations) or the Amgal size of this strength.
    survival_wind_kt, operational_wind_kt : float, optional
        As :func:`static_solution`.

    Returns
    -------
    float
        Volume, ft³, where the margin first reaches ``excess_buoyancy``: a root
        found strictly inside a bracket where the margin changes sign (within
        1 ft³).  When the margin is already met at the range's lower end (a
        small payload), the search extends below it by decades down to 10 ft³.

    Raises
    ------
    ValueError
        If no volume in the range gives a static solution (R1 §VI: none with
        wire rope at 20,000 ft), or if even the 10 ft³ floor meets the margin.
    """
    kind = tether_kind_checked(tether_kind)
    h, pay, short = design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    ex = check_range(excess_buoyancy, "excess_buoyancy", 0.0, 0.499)
    dw = r1_wind.design_winds(h, survival_wind_kt, operational_wind_kt)
    v_s = dw.survival_kt
    lo, hi = volume_range_checked(volume_range_ft3)
    fixed_wt = (None if tether_strength_lb is None
                else held_tether(kind, tether_strength_lb).weight_lb_per_ft * h)

    def margin(v: np.ndarray) -> np.ndarray:
        return sizing_margin(shape, np.atleast_1d(np.asarray(v, dtype=float)), h, pay, kind,
                             ex, short, fixed_wt, v_s)

    while float(margin(np.array([lo]))[0]) >= 0.0:
        if lo <= VOLUME_FLOOR_FT3:
            raise ValueError(
                f"the margin is met even at {lo:g} ft³ for {shape} at {h:,.0f} ft with a "
                f"{pay:,.0f} lb payload: the sizing has no crossing above the "
                f"{VOLUME_FLOOR_FT3:g} ft³ floor")
        lo = max(lo / 10.0, VOLUME_FLOOR_FT3)
    grid = np.geomspace(lo, hi, 600)
    m = margin(grid)
    ok = np.flatnonzero(m >= 0.0)
    if ok.size == 0:
        what = "" if ex == 0 else f" with {ex:.0%} excess buoyancy"
        raise ValueError(
            f"no static solution{what} for {shape} at {h:,.0f} ft (payload_lb = {pay:,.6g} lb) "
            f"with {kind} tether "
            + ("" if dw.from_r1_profile else f"in a {v_s:.4g} kt survival wind ")
            + f"between {lo:,.0f} and {hi:,.0f} ft³: at every volume the net static lift falls "
            f"short of the vertical tether's weight, or no tether is strong enough"
        )
    i = int(ok[0])  # >= 1: the margin is negative at grid[0] (checked above)
    a, b = grid[i - 1], grid[i]
    # within one tether size the margin is continuous; at a size step it drops,
    # so the first crossing to non-negative lies inside a continuous stretch
    return float(brentq(lambda x: float(margin(np.array([x]))[0]), a, b, xtol=XTOL_FT3))


@dataclass(frozen=True)
class SizingResult:
    """A minimum static volume with the engineering checks of the system it gives.

    Attributes
    ----------
    shape, tether_kind : str
        Shape name and tether construction.
    altitude_ft, payload_lb, excess_buoyancy : float
        Design altitude (ft), payload (lb) and required excess buoyancy.
    volume_ft3 : float
        Minimum static volume, ft³ (:func:`minimum_static_volume`).
    system : SystemSummary
        The system at that volume plus the 1 ft³ root tolerance (where the
        static margin is met), with its operational cable.
    reasons : tuple of str
        The checks that system fails (tether strength, operational cable).
    extrapolation : tuple of str
        The models used beyond R1's data.
    winds : tbal.wind.DesignWinds
        The design winds the system was sized for and whether they are R1's profile.
    """

    shape: str
    tether_kind: str
    altitude_ft: float
    payload_lb: float
    excess_buoyancy: float
    volume_ft3: float
    system: SystemSummary
    reasons: tuple[str, ...]
    extrapolation: tuple[str, ...]
    winds: r1_wind.DesignWinds

    @property
    def feasible(self) -> bool:
        """True when the sized system passes every check."""
        return not self.reasons

    @property
    def extrapolated(self) -> bool:
        """True when the sizing relies on a model beyond R1's data."""
        return bool(self.extrapolation)


def size(
    shape: str,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    *,
    excess_buoyancy: float = 0.0,
    amgal_shortfall: float = 0.0,
    tether_strength_lb: float | None = None,
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
) -> SizingResult:
    """Minimum static volume and the checks of the system it gives.

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float
        Design altitude, ft, in [0, 60,000].
    payload_lb : float
        Payload, lb (≥ 0).
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    excess_buoyancy, amgal_shortfall, tether_strength_lb
        As :func:`minimum_static_volume`.
    survival_wind_kt, operational_wind_kt : float, optional
        The site's design winds at the balloon, knots (finite, > 0, survival ≥
        operational); None: R1's design profile at the altitude, one given: the
        other by R1's 1.3 ratio (:func:`tbal.wind.design_winds`).  The survival
        wind sizes the tether and the weights, the operational one the cable.

    Returns
    -------
    SizingResult

    Raises
    ------
    ValueError
        As :func:`minimum_static_volume` (no static solution).
    """
    winds = dict(survival_wind_kt=survival_wind_kt, operational_wind_kt=operational_wind_kt)
    v = minimum_static_volume(shape, altitude_ft, payload_lb, tether_kind,
                              excess_buoyancy=excess_buoyancy, amgal_shortfall=amgal_shortfall,
                              tether_strength_lb=tether_strength_lb, **winds)
    return sizing_result(shape, altitude_ft, payload_lb, tether_kind, v,
                         excess_buoyancy=excess_buoyancy, amgal_shortfall=amgal_shortfall,
                         tether_strength_lb=tether_strength_lb, **winds)


def sizing_result(
    shape: str,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    volume_ft3: float,
    *,
    excess_buoyancy: float = 0.0,
    amgal_shortfall: float = 0.0,
    tether_strength_lb: float | None = None,
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
) -> SizingResult:
    """The checks of the system a minimum static volume gives (the second half of :func:`size`).

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float
        Design altitude, ft, in [0, 60,000].
    payload_lb : float
        Payload, lb (≥ 0).
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    volume_ft3 : float
        The minimum static volume, ft³ (:func:`minimum_static_volume`, or one
        point of :func:`tbal.sizing.batch.minimum_static_volumes`).
    excess_buoyancy, amgal_shortfall, tether_strength_lb, survival_wind_kt, operational_wind_kt
        As :func:`minimum_static_volume`.

    Returns
    -------
    SizingResult
        The system at ``volume_ft3`` plus the 1 ft³ root tolerance, with its checks.

    Raises
    ------
    ValueError
        For inputs :func:`system` refuses.
    """
    v = float(volume_ft3)
    summ = system(shape, v + XTOL_FT3, altitude_ft, payload_lb, tether_kind,
                  amgal_shortfall=amgal_shortfall, survival_wind_kt=survival_wind_kt,
                  operational_wind_kt=operational_wind_kt)
    reasons = list(summ.issues)
    if tether_strength_lb is not None:
        # the tether is held at a given size: its static weight is the sizing criterion
        reasons = [r for r in reasons if "vertical tether" not in r and "short of SF" not in r]
        fixed = held_tether(summ.tether_kind, tether_strength_lb)
        if fixed.breaking_strength_lb < summ.required_breaking_strength_lb:
            reasons.append(
                f"the fixed {fixed.breaking_strength_lb:,.0f} lb tether is below SF × survival "
                f"tension = {summ.required_breaking_strength_lb:,.0f} lb")
    return SizingResult(
        shape=summ.shape, tether_kind=summ.tether_kind, altitude_ft=summ.altitude_ft,
        payload_lb=summ.payload_lb, excess_buoyancy=float(excess_buoyancy), volume_ft3=v,
        system=summ, reasons=tuple(reasons), extrapolation=summ.extrapolation,
        winds=summ.winds)


def _first_crossing(x: np.ndarray, y: np.ndarray) -> float:
    """First x where y turns non-negative (linear interpolation); the grid start
    if y starts non-negative, NaN if it never does."""
    ok = np.flatnonzero(y >= 0.0)
    if ok.size == 0:
        return float("nan")
    j = int(ok[0])
    if j == 0:
        return float(x[0])
    return float(x[j - 1] + (x[j] - x[j - 1]) * (-y[j - 1]) / (y[j] - y[j - 1]))


def amgal_size_ranges(
    shape: str, altitude_ft: float, payload_lb: float, *, amgal_shortfall: float = 0.0,
    volume_range_ft3: tuple[float, float] = (10_000.0, 2_000_000.0),
) -> pd.DataFrame:
    """Volumes each Amgal-Monitor size can serve (R1 §VI stair-step discussion).

    For each size: the volume where it stops being strong enough (SF × survival
    tension reaches its breaking strength) and the smallest volume that floats
    it statically; the size is usable between the larger of the static minimum
    and the previous size's strength limit, and its own strength limit.

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float
        Design altitude, ft.
    payload_lb : float
        Payload, lb.
    amgal_shortfall : float
        As :func:`system`.
    volume_range_ft3 : tuple of float
        Volumes searched, ft³.

    Returns
    -------
    pandas.DataFrame
        Columns ``nominal, breaking_strength_lb, static_minimum_ft3,
        strength_limit_ft3, usable``; sizes that no volume in the range can
        use have ``usable`` False and NaN limits where none exists.
    """
    h, pay, short = design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    lo, hi = volume_range_ft3
    grid = np.geomspace(lo, hi, 1500)
    c = _curves(shape, grid, h, pay, "amgal", short, r1_wind.design_winds(h).survival_kt)
    sizes = tethers.amgal_sizes()
    # SF x T and L_S are smooth and increasing in volume: invert them on the grid
    need = c["req"] * (1.0 - short)
    rows = []
    for r in sizes.itertuples():
        bs = float(r.breaking_strength_lb)
        limit = _first_crossing(grid, need - bs)
        wt = float(r.weight_lb_per_kft) / 1000.0 * h
        smin = _first_crossing(grid, c["ls"] - wt)
        usable = bool(np.isfinite(smin) and np.isfinite(limit) and smin < limit)
        rows.append((r.nominal, bs, smin, limit, usable))
    return pd.DataFrame(rows, columns=["nominal", "breaking_strength_lb", "static_minimum_ft3",
                                       "strength_limit_ft3", "usable"])
