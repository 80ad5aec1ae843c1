"""Static sizing and balloon/cable system summaries (R1 §VI, Figs 37-41, Table XII).

A system is a balloon shape and hull volume at a design altitude with a
payload and a tether construction.  Its no-wind *net static lift* is the
gross lift of the helium (97 % purity; the hull only for single hulls, hull
and inflated empennage for the Vee) less the balloon weight of R1 App. II
and the payload.  The survival wind (1.3 × operational) sizes the tether:
NOLARO to a breaking strength of 2.0 × the survival tension (any strength,
R1 Table IX), Amgal-Monitor to the next listed size at 1.5 × (R1 Table XI).

The static solution of R1 Figs 37-41 sets the net static lift against the
weight of a vertical tether from sea level to the design altitude, both as
functions of volume; where they cross is the smallest balloon that can
float its tether.  R1's *excess static buoyancy* is taken as the free lift
over the total weight lifted, ``(L_S − W_tether) / (W_B + P + W_tether)``
(for the 500,000 ft³ BJ at 20,000 ft, (7,504 − 6,485) / 16,018 = 6.4 %, the
"approximately 6 percent" of §VI).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from . import aero, atmosphere, cable, published, tethers
from .shapes import get as get_shape
from .units import IN_FT
from .validation import check_array, check_range
from .weights import HELIUM_PURITY, WeightBreakdown, balloon_weight

__all__ = [
    "TETHER_KINDS",
    "R1_AMGAL_SHORTFALL",
    "safety_factor",
    "SystemSummary",
    "system",
    "systems",
    "StaticSolution",
    "static_solution",
    "minimum_static_volume",
    "amgal_size_ranges",
]

#: shortfall allowance that reproduces R1's Amgal-Monitor selections: R1 pairs
#: sizes up to 2.7 % weaker than 1.5 × its survival tension (Table XII), and
#: tbal's BJ survival loads run up to 1-2 % above the printed ones.
R1_AMGAL_SHORTFALL: float = 0.05
#: tether constructions of R1 §V.
TETHER_KINDS: tuple[str, ...] = ("nolaro", "amgal")
#: default volume range searched by the static solution, ft³.
_VOLUME_RANGE = (5_000.0, 3_000_000.0)


def _kind(tether_kind: str) -> str:
    if tether_kind not in TETHER_KINDS:
        raise ValueError(f"tether_kind must be one of {', '.join(TETHER_KINDS)}; got {tether_kind!r}")
    return tether_kind


def _design_inputs(altitude_ft: float, payload_lb: float, amgal_shortfall: float) -> tuple[float, float, float]:
    """Checked design altitude (ft), payload (lb) and allowed Amgal shortfall."""
    return (
        check_range(altitude_ft, "altitude_ft", 0.0, 60_000.0, "ft"),
        check_range(payload_lb, "payload_lb", 0.0, np.inf, "lb"),
        check_range(amgal_shortfall, "amgal_shortfall", 0.0, 0.1),
    )


def safety_factor(tether_kind: str) -> float:
    """Tether factor of safety on the survival tension (R1 §I: NOLARO 2.0, Amgal 1.5).

    Parameters
    ----------
    tether_kind : {"nolaro", "amgal"}
        Tether construction.

    Returns
    -------
    float
    """
    return published.value("R1", "design", _kind(tether_kind), "safety_factor")


@lru_cache(maxsize=1)
def _nolaro_limit_lb() -> float:
    """Strongest NOLARO rope :func:`tbal.tethers.nolaro_construction` accepts, lb."""
    lo, hi = 1.0, 1.0e7
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        try:
            tethers.nolaro_construction(mid)
            lo = mid
        except ValueError:
            hi = mid
    return lo


def _tether_props(tether_kind: str, required_lb: np.ndarray, shortfall: float
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Breaking strength (lb), diameter (ft) and weight (lb/ft) of the sized tether.

    A requirement beyond the strongest construction gives ``inf`` for all three.
    """
    req = np.asarray(required_lb, dtype=float)
    if tether_kind == "nolaro":
        ok = req <= _nolaro_limit_lb()
        c = tethers.nolaro_construction(np.where(ok, req, 1.0).ravel())
        wt = np.where(ok, c["total_lb_per_kft"].to_numpy().reshape(req.shape) / 1000.0, np.inf)
        dia = np.where(ok, c["diameter_in"].to_numpy().reshape(req.shape) * IN_FT, np.inf)
        return np.where(ok, req, np.inf), dia, wt
    sizes = tethers.amgal_sizes()
    bs = sizes["breaking_strength_lb"].to_numpy()
    idx = np.searchsorted(bs, req * (1.0 - shortfall), side="left")
    ok = idx < len(bs)
    j = np.minimum(idx, len(bs) - 1)
    strength = np.where(ok, bs[j], np.inf)
    dia = np.where(ok, sizes["diameter_in"].to_numpy()[j] * IN_FT, np.inf)
    wt = np.where(ok, sizes["weight_lb_per_kft"].to_numpy()[j] / 1000.0, np.inf)
    return strength, dia, wt


@dataclass(frozen=True)
class SystemSummary:
    """One balloon/cable system: the R1 Table XII row and its Table XIV cable.

    Attributes
    ----------
    shape, tether_kind : str
        Shape name and tether construction.
    volume_ft3, helium_volume_ft3 : float
        Hull volume and helium-filled volume, ft³.
    altitude_ft, payload_lb : float
        Design altitude (ft) and payload (lb).
    gross_static_lift_lb, balloon_weight_lb, net_static_lift_lb : float
        Gross helium lift, W_B and L_S = gross − W_B − P, lb.
    survival, operational : AeroLoads
        Aerodynamic loads at trim in the two winds.
    total_lift_survival_lb, tension_survival_lb : float
        L_N = L_S + L and T = √(L_N² + D²) in the survival wind, lb.
    total_lift_operational_lb, tension_operational_lb : float
        The same in the operational wind, lb.
    safety_factor, required_breaking_strength_lb : float
        Factor of safety and SF × survival tension, lb.
    tether : Tether or None
        The sized tether (None when no construction is strong enough).
    vertical_tether_weight_lb : float
        Weight of a vertical tether from sea level to the design altitude, lb.
    excess_buoyancy : float
        Free lift over the weight lifted, (L_S − W_tether) / (W_B + P + W_tether);
        −1 when no tether is strong enough.
    cable : CableSolution or None
        Operational-wind cable profile (None if not solved or not possible).
    weights : WeightBreakdown
        The App. II weight breakdown.
    issues : tuple of str
        Why the system does not work, if it does not (empty when it does).
    """

    shape: str
    tether_kind: str
    volume_ft3: float
    helium_volume_ft3: float
    altitude_ft: float
    payload_lb: float
    gross_static_lift_lb: float
    balloon_weight_lb: float
    net_static_lift_lb: float
    survival: aero.AeroLoads
    operational: aero.AeroLoads
    total_lift_survival_lb: float
    tension_survival_lb: float
    total_lift_operational_lb: float
    tension_operational_lb: float
    safety_factor: float
    required_breaking_strength_lb: float
    tether: tethers.Tether | None
    vertical_tether_weight_lb: float
    excess_buoyancy: float
    cable: cable.CableSolution | None = field(repr=False)
    weights: WeightBreakdown = field(repr=False)
    issues: tuple[str, ...] = ()

    @property
    def feasible(self) -> bool:
        """True when the system floats its tether statically and in the operational wind."""
        return not self.issues

    def to_frame(self) -> pd.DataFrame:
        """The R1 Table XII row (with the Table XIV cable end values).

        Returns
        -------
        pandas.DataFrame
            One row; columns named as the ``r1_table_xii.csv`` columns, plus
            the cable results ``cable_length_ft``, ``cable_downwind_ft``,
            ``cable_bottom_angle_deg``, ``cable_bottom_tension_lb``,
            ``cable_weight_lb``.
        """
        t = self.tether
        row: dict[str, Any] = {
            "shape": self.shape,
            "altitude_ft": self.altitude_ft,
            "hull_volume_ft3": self.volume_ft3,
            "helium_volume_ft3": self.helium_volume_ft3,
            "gross_static_lift_lb": self.gross_static_lift_lb,
            "balloon_weight_lb": self.balloon_weight_lb,
            "payload_lb": self.payload_lb,
            "net_static_lift_lb": self.net_static_lift_lb,
            "lift_survival_lb": float(self.survival.lift_lb),
            "drag_survival_lb": float(self.survival.drag_lb),
            "total_lift_survival_lb": self.total_lift_survival_lb,
            "tension_survival_lb": self.tension_survival_lb,
            "lift_operational_lb": float(self.operational.lift_lb),
            "drag_operational_lb": float(self.operational.drag_lb),
            "total_lift_operational_lb": self.total_lift_operational_lb,
            "tension_operational_lb": self.tension_operational_lb,
            "tether_nolaro": 1.0 if self.tether_kind == "nolaro" else 0.0,
            "tether_od_in": t.diameter_in if t is not None else np.inf,
            "tether_breaking_strength_lb": t.breaking_strength_lb if t is not None else np.inf,
            "excess_buoyancy": self.excess_buoyancy,
        }
        c = self.cable
        for name, attr in (("cable_length_ft", "length_ft"), ("cable_downwind_ft", "downwind_ft"),
                           ("cable_bottom_angle_deg", "bottom_angle_deg"),
                           ("cable_bottom_tension_lb", "bottom_tension_lb"),
                           ("cable_weight_lb", "tether_weight_lb")):
            row[name] = float(getattr(c, attr)) if c is not None else np.nan
        return pd.DataFrame([row])


def system(
    shape: str,
    volume_ft3: float,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    *,
    operating_time_hr: float | None = None,
    amgal_shortfall: float = 0.0,
    solve_cable: bool = True,
) -> SystemSummary:
    """Design one balloon/cable system (an R1 Table XII row and its cable).

    Parameters
    ----------
    shape : str
        Shape name.
    volume_ft3 : float
        Hull volume, ft³ (> 0).
    altitude_ft : float
        Design altitude, ft (within the trim data of the shape).
    payload_lb : float
        Payload, lb (≥ 0).
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    operating_time_hr : float, optional
        Time at altitude for the battery, h; default
        :data:`tbal.weights.OPERATING_TIME_HR`.
    amgal_shortfall : float
        Fraction in [0, 0.1] by which a listed Amgal size may fall short of
        SF × T (R1's own selections fall up to 2.7 % short; 0 is the strict rule).
    solve_cable : bool
        Solve the operational cable profile with :func:`tbal.cable.solve`.

    Returns
    -------
    SystemSummary
        With ``issues`` naming what fails (no tether strong enough, no net
        static lift, static lift below the tether weight, a cable that turns
        horizontal) instead of raising.

    Raises
    ------
    ValueError
        For bad inputs (volume, payload, altitude, unknown shape or tether).
    """
    s = get_shape(shape)
    kind = _kind(tether_kind)
    vol = check_range(volume_ft3, "volume_ft3", 0.0, np.inf, "ft³")
    if vol <= 0.0:
        raise ValueError(f"volume_ft3 must be > 0 ft³, got {vol!r}")
    h, pay, short = _design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    kw = {} if operating_time_hr is None else {"operating_time_hr": operating_time_hr}
    wb = balloon_weight(s, vol, pay, h, **kw)
    g = s.geometry(vol, h)
    he_vol = float(s.helium_volume_ft3(g))
    gross = he_vol * float(atmosphere.helium_unit_lift(h, HELIUM_PURITY))
    w_b = float(wb.total_lb)
    l_s = gross - w_b - pay
    surv = aero.loads(s.name, vol, h, "survival")
    oper = aero.loads(s.name, vol, h, "operational")
    ln_s = l_s + float(surv.lift_lb)
    t_s = float(np.hypot(ln_s, surv.drag_lb))
    ln_o = l_s + float(oper.lift_lb)
    t_o = float(np.hypot(ln_o, oper.drag_lb))
    sf = safety_factor(kind)
    req = sf * t_s
    issues: list[str] = []
    strength, _, wt = _tether_props(kind, np.asarray(req), short)
    tether: tethers.Tether | None
    if not np.isfinite(strength):
        tether = None
        issues.append(f"no {kind} tether reaches the required {req:,.0f} lb breaking strength")
        w_t = np.inf
    else:
        tether = tethers.nolaro(req) if kind == "nolaro" else tethers.amgal(float(strength))
        w_t = float(wt) * h
    excess = (l_s - w_t) / (gross - l_s + w_t) if np.isfinite(w_t) else -1.0
    if l_s <= 0.0:
        issues.append(f"no net static lift: L_S = {l_s:,.0f} lb")
    elif w_t > l_s:
        issues.append(
            f"net static lift {l_s:,.0f} lb cannot carry the {w_t:,.0f} lb vertical tether"
        )
    sol = None
    if solve_cable and tether is not None and ln_o > 0.0:
        sol = cable.solve(tether, h, ln_o, float(oper.drag_lb))
        if not sol.reached_ground:
            issues.append(
                f"operational cable turns horizontal at {sol.horizontal_at_ft:,.0f} ft"
            )
    return SystemSummary(
        shape=s.name, tether_kind=kind, volume_ft3=vol, helium_volume_ft3=he_vol,
        altitude_ft=h, payload_lb=pay, gross_static_lift_lb=gross, balloon_weight_lb=w_b,
        net_static_lift_lb=l_s, survival=surv, operational=oper,
        total_lift_survival_lb=ln_s, tension_survival_lb=t_s,
        total_lift_operational_lb=ln_o, tension_operational_lb=t_o,
        safety_factor=sf, required_breaking_strength_lb=req, tether=tether,
        vertical_tether_weight_lb=w_t, excess_buoyancy=float(excess), cable=sol,
        weights=wb, issues=tuple(issues),
    )


def systems(
    shape: str,
    volume_ft3: ArrayLike,
    altitude_ft: float,
    payload_lb: ArrayLike,
    tether_kind: str,
    *,
    amgal_shortfall: float = 0.0,
    solve_cable: bool = True,
) -> pd.DataFrame:
    """Many designs of one shape at once, with the batch cable solver.

    Parameters
    ----------
    shape : str
        Shape name.
    volume_ft3 : array_like
        Hull volumes, ft³ (> 0).
    altitude_ft : float
        Design altitude, ft.
    payload_lb : array_like
        Payloads, lb (≥ 0), broadcast against the volumes.
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    amgal_shortfall : float
        As :func:`system`.
    solve_cable : bool
        Solve the operational cables with :func:`tbal.cable.solve_many`
        (only for designs that have a tether and positive total lift).

    Returns
    -------
    pandas.DataFrame
        One row per design: the Table XII columns, ``excess_buoyancy``,
        ``feasible`` and the cable end values (NaN where no cable was solved).
    """
    s = get_shape(shape)
    kind = _kind(tether_kind)
    h = check_range(altitude_ft, "altitude_ft", 0.0, 60_000.0, "ft")
    short = check_range(amgal_shortfall, "amgal_shortfall", 0.0, 0.1)
    vol = check_array(volume_ft3, "volume_ft3", 0.0, np.inf, lo_open=True, unit="ft³")
    pay = check_array(payload_lb, "payload_lb", 0.0, np.inf, unit="lb")
    vol, pay = (np.ravel(a) for a in np.broadcast_arrays(vol, pay))
    wb = balloon_weight(s, vol, pay, h)
    g = s.geometry(vol, h)
    gross = np.asarray(s.helium_volume_ft3(g)) * float(atmosphere.helium_unit_lift(h, HELIUM_PURITY))
    w_b = np.asarray(wb.total_lb)
    l_s = gross - w_b - pay
    surv = aero.loads(s.name, vol, h, "survival")
    oper = aero.loads(s.name, vol, h, "operational")
    ln_s = l_s + surv.lift_lb
    t_s = np.hypot(ln_s, surv.drag_lb)
    ln_o = l_s + oper.lift_lb
    t_o = np.hypot(ln_o, oper.drag_lb)
    req = safety_factor(kind) * t_s
    strength, dia, wt = _tether_props(kind, req, short)
    w_t = wt * h
    has_tether = np.isfinite(strength)
    static_ok = (l_s > 0.0) & (w_t <= l_s)
    df = pd.DataFrame({
        "hull_volume_ft3": vol, "payload_lb": pay, "gross_static_lift_lb": gross,
        "balloon_weight_lb": w_b, "net_static_lift_lb": l_s,
        "lift_survival_lb": surv.lift_lb, "drag_survival_lb": surv.drag_lb,
        "total_lift_survival_lb": ln_s, "tension_survival_lb": t_s,
        "lift_operational_lb": oper.lift_lb, "drag_operational_lb": oper.drag_lb,
        "total_lift_operational_lb": ln_o, "tension_operational_lb": t_o,
        "tether_od_in": dia / IN_FT, "tether_breaking_strength_lb": strength,
        "vertical_tether_weight_lb": w_t,
        "excess_buoyancy": np.where(has_tether, (l_s - np.where(has_tether, w_t, 0.0))
                                    / (gross - l_s + np.where(has_tether, w_t, 0.0)), -1.0),
    })
    for col in ("cable_length_ft", "cable_downwind_ft", "cable_bottom_angle_deg",
                "cable_bottom_tension_lb", "cable_weight_lb"):
        df[col] = np.nan
    df["cable_reached_ground"] = False
    solvable = has_tether & (ln_o > 0.0)
    if solve_cable and solvable.any():
        idx = np.flatnonzero(solvable)
        tl = [tethers.Tether(name=kind, breaking_strength_lb=float(strength[i]),
                             diameter_ft=float(dia[i]), weight_lb_per_ft=float(wt[i]))
              for i in idx]
        batch = cable.solve_many(tl, h, ln_o[idx], oper.drag_lb[idx])
        df.loc[idx, "cable_length_ft"] = batch.length_ft
        df.loc[idx, "cable_downwind_ft"] = batch.downwind_ft
        df.loc[idx, "cable_bottom_angle_deg"] = batch.bottom_angle_deg
        df.loc[idx, "cable_bottom_tension_lb"] = batch.bottom_tension_lb
        df.loc[idx, "cable_weight_lb"] = batch.tether_weight_lb
        df.loc[idx, "cable_reached_ground"] = batch.reached_ground
    df["feasible"] = has_tether & static_ok & (df["cable_reached_ground"] | (not solve_cable))
    df.insert(0, "shape", s.name)
    df.insert(1, "altitude_ft", h)
    return df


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
            tether_kind: str, shortfall: float) -> dict[str, np.ndarray]:
    s = get_shape(shape)
    wb = balloon_weight(s, volumes, payload_lb, altitude_ft)
    g = s.geometry(volumes, altitude_ft)
    gross = np.asarray(s.helium_volume_ft3(g)) * float(
        atmosphere.helium_unit_lift(altitude_ft, HELIUM_PURITY))
    l_s = gross - np.asarray(wb.total_lb) - payload_lb
    surv = aero.loads(s.name, volumes, altitude_ft, "survival")
    t_s = np.hypot(l_s + surv.lift_lb, surv.drag_lb)
    req = safety_factor(tether_kind) * t_s
    strength, _, wt = _tether_props(tether_kind, req, shortfall)
    return dict(gross=np.atleast_1d(gross), wb=np.atleast_1d(wb.total_lb),
                ls=np.atleast_1d(l_s), t=np.atleast_1d(t_s), req=np.atleast_1d(req),
                bs=np.atleast_1d(strength), wt=np.atleast_1d(wt * altitude_ft))


def static_solution(
    shape: str,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    volumes_ft3: ArrayLike | None = None,
    *,
    amgal_shortfall: float = 0.0,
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

    Returns
    -------
    StaticSolution
    """
    kind = _kind(tether_kind)
    h, pay, short = _design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    v = (np.linspace(20_000.0, 800_000.0, 400) if volumes_ft3 is None
         else np.atleast_1d(check_array(volumes_ft3, "volumes_ft3", 0.0, np.inf, lo_open=True,
                                        unit="ft³")))
    c = _curves(shape, v, h, pay, kind, short)
    return StaticSolution(
        shape=get_shape(shape).name, tether_kind=kind, altitude_ft=h, payload_lb=pay,
        volume_ft3=v, gross_static_lift_lb=c["gross"], balloon_weight_lb=c["wb"],
        net_static_lift_lb=c["ls"], tension_survival_lb=c["t"],
        required_breaking_strength_lb=c["req"], breaking_strength_lb=c["bs"],
        tether_weight_lb=c["wt"],
    )


def minimum_static_volume(
    shape: str,
    altitude_ft: float,
    payload_lb: float,
    tether_kind: str,
    *,
    excess_buoyancy: float = 0.0,
    volume_range_ft3: tuple[float, float] = _VOLUME_RANGE,
    amgal_shortfall: float = 0.0,
    tether_strength_lb: float | None = None,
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
        Hold the tether fixed at the Amgal size of this strength (lb) instead
        of sizing it from the survival tension (R1 §VI: "the minimum size
        possible with a 1/4-inch rope").

    Returns
    -------
    float
        Volume, ft³, where the margin first reaches ``excess_buoyancy``.

    Raises
    ------
    ValueError
        If no volume in the range gives a static solution (R1 §VI: none with
        wire rope at 20,000 ft).
    """
    kind = _kind(tether_kind)
    h, pay, short = _design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    ex = check_range(excess_buoyancy, "excess_buoyancy", 0.0, 0.499)
    lo, hi = (float(x) for x in volume_range_ft3)
    if not 0.0 < lo < hi:
        raise ValueError(f"volume_range_ft3 must be increasing and positive, got {volume_range_ft3!r}")
    fixed_wt = None
    if tether_strength_lb is not None:
        t = tethers.amgal(tether_strength_lb) if kind == "amgal" else tethers.nolaro(tether_strength_lb)
        fixed_wt = t.weight_lb_per_ft * h

    def margin(v: np.ndarray) -> np.ndarray:
        c = _curves(shape, np.atleast_1d(np.asarray(v, dtype=float)), h, pay, kind, short)
        wt = c["wt"] if fixed_wt is None else np.full_like(c["wt"], fixed_wt)
        lifted = c["gross"] - c["ls"] + wt
        with np.errstate(invalid="ignore"):
            m = (c["ls"] - wt) / lifted - ex
        return np.where(np.isfinite(wt), m, -1.0)

    grid = np.geomspace(lo, hi, 600)
    m = margin(grid)
    ok = np.flatnonzero(m >= 0.0)
    if ok.size == 0:
        what = "" if ex == 0 else f" with {ex:.0%} excess buoyancy"
        raise ValueError(
            f"no static solution{what} for {shape} at {h:,.0f} ft with {kind} tether "
            f"between {lo:,.0f} and {hi:,.0f} ft³"
        )
    i = int(ok[0])
    if i == 0:
        return float(grid[0])
    a, b = grid[i - 1], grid[i]
    # within one tether size the margin is continuous; at a size step it drops,
    # so the first crossing to non-negative lies inside a continuous stretch
    return float(brentq(lambda x: float(margin(np.array([x]))[0]), a, b, xtol=1.0))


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
    h, pay, short = _design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    lo, hi = volume_range_ft3
    grid = np.geomspace(lo, hi, 1500)
    c = _curves(shape, grid, h, pay, "amgal", short)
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
