"""Balloon/cable system summaries (R1 §VI, Table XII with its Table XIV cable).

A system is a balloon shape and hull volume at a design altitude with a
payload and a tether construction.  Its no-wind *net static lift* is the
gross lift of the helium (97 % purity; the hull only for single hulls, hull
and inflated empennage for the Vee) less the balloon weight of R1 App. II
and the payload.  The survival wind (1.3 × operational) sizes the tether
(:func:`tbal.sizing.rules.sized_tether`) and the App. II weights; the operational
wind sets the cable profile.  Both are R1's design profile at the design altitude
unless a site's winds are given (:func:`tbal.wind.design_winds`); the cable then
hangs in R1's operational profile scaled to the given operational wind at the
balloon.  R1's *excess static buoyancy* is the free lift over the total weight
lifted, ``(L_S − W_tether) / (W_B + P + W_tether)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from .. import aero, atmosphere, cable
from .. import wind as r1_wind
from ..cable import tethers
from ..balloon.shapes import get as get_shape
from .rules import design_inputs, safety_factor, sized_tether, tether_kind_checked
from ..units import IN_FT
from ..validation import check_array, check_range
from ..weights import HELIUM_PURITY, WeightBreakdown, balloon_weight

__all__ = ["SystemSummary", "system", "systems"]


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
        The engineering checks the system fails (empty when it passes them):
        a tether strong enough for SF × survival tension, static lift carrying
        the vertical tether, the operational cable reaching the ground with its
        top and bottom tension within breaking strength / SF.
    extrapolation : tuple of str
        Why the trim, coefficients or weights rely on extrapolation beyond
        R1's data (empty when they do not).
    winds : tbal.wind.DesignWinds
        The survival and operational winds used and whether they are R1's profile.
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
    extrapolation: tuple[str, ...] = ()
    winds: r1_wind.DesignWinds | None = None

    @property
    def feasible(self) -> bool:
        """True when the system passes every check of ``issues``."""
        return not self.issues

    @property
    def reasons(self) -> tuple[str, ...]:
        """The failed checks (the same as ``issues``)."""
        return self.issues

    @property
    def extrapolated(self) -> bool:
        """True when a model is used beyond R1's data (see ``extrapolation``)."""
        return bool(self.extrapolation)

    def to_frame(self) -> pd.DataFrame:
        """The R1 Table XII row (with the Table XIV cable end values).

        Returns
        -------
        pandas.DataFrame
            One row; columns named as the ``r1_table_xii.csv`` columns, plus
            the cable results ``cable_length_ft``, ``cable_downwind_ft``,
            ``cable_bottom_angle_deg``, ``cable_bottom_tension_lb``,
            ``cable_weight_lb``, then the design winds ``survival_wind_kt``,
            ``operational_wind_kt`` and ``wind_source`` (:attr:`tbal.wind.DesignWinds.source`).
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
        w = self.winds
        row["survival_wind_kt"] = w.survival_kt if w is not None else np.nan
        row["operational_wind_kt"] = w.operational_kt if w is not None else np.nan
        row["wind_source"] = w.source if w is not None else ""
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
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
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
    survival_wind_kt, operational_wind_kt : float, optional
        The site's design winds at the balloon, knots (finite, > 0, survival ≥
        operational); None: R1's design profile at ``altitude_ft``, one given:
        the other by R1's 1.3 ratio (:func:`tbal.wind.design_winds`).

    Returns
    -------
    SystemSummary
        With ``issues`` naming the checks that fail (no tether strong enough,
        a listed Amgal size short of SF × survival tension, static lift below
        the tether weight, an operational cable that turns horizontal or whose
        tension exceeds breaking strength / SF) and ``extrapolation`` naming
        any model used beyond R1's data.

    Raises
    ------
    ValueError
        For bad inputs (volume, payload, altitude, unknown shape or tether),
        and when the balloon has no net static lift (nothing to tether).
    """
    s = get_shape(shape)
    kind = tether_kind_checked(tether_kind)
    vol = check_range(volume_ft3, "volume_ft3", 0.0, np.inf, "ft³")
    if vol <= 0.0:
        raise ValueError(f"volume_ft3 must be > 0 ft³, got {vol!r}")
    h, pay, short = design_inputs(altitude_ft, payload_lb, amgal_shortfall)
    winds = r1_wind.design_winds(h, survival_wind_kt, operational_wind_kt)
    kw = {} if operating_time_hr is None else {"operating_time_hr": operating_time_hr}
    wb = balloon_weight(s, vol, pay, h, wind_knots=winds.survival_kt, **kw)
    g = s.geometry(vol, h)
    he_vol = float(s.helium_volume_ft3(g))
    gross = he_vol * float(atmosphere.helium_unit_lift(h, HELIUM_PURITY))
    w_b = float(wb.total_lb)
    l_s = gross - w_b - pay
    surv = aero.loads(s.name, vol, h, "survival", wind_knots=winds.survival_kt)
    oper = aero.loads(s.name, vol, h, "operational", wind_knots=winds.operational_kt)
    if l_s <= 0.0:
        raise ValueError(
            f"no net static lift: the {vol:,.0f} ft³ {s.name} lifts {gross:,.0f} lb gross at "
            f"{h:,.0f} ft, less than its {w_b:,.0f} lb weight and the {pay:,.0f} lb payload "
            f"(L_S = {l_s:,.0f} lb); use a larger volume_ft3 or a smaller payload_lb")
    ln_s = l_s + float(surv.lift_lb)
    t_s = float(np.hypot(ln_s, surv.drag_lb))
    ln_o = l_s + float(oper.lift_lb)
    t_o = float(np.hypot(ln_o, oper.drag_lb))
    sf = safety_factor(kind)
    req = sf * t_s
    issues: list[str] = []
    strength, _, wt = sized_tether(kind, np.asarray(req), short)
    tether: tethers.Tether | None
    if not np.isfinite(strength):
        tether = None
        issues.append(f"no {kind} tether reaches the required {req:,.0f} lb breaking strength")
        w_t = np.inf
    else:
        tether = (tethers.nolaro(req, rule="auto") if kind == "nolaro"
                  else tethers.amgal(float(strength)))
        w_t = float(wt) * h
        if tether.breaking_strength_lb < req * (1.0 - 1e-9):
            issues.append(
                f"the {tether.breaking_strength_lb:,.0f} lb tether is "
                f"{1.0 - tether.breaking_strength_lb / req:.1%} short of SF × survival tension "
                f"= {sf:g} × {t_s:,.0f} = {req:,.0f} lb (amgal_shortfall = {short:g})")
    excess = (l_s - w_t) / (gross - l_s + w_t) if np.isfinite(w_t) else -1.0
    if w_t > l_s:
        issues.append(
            f"net static lift {l_s:,.0f} lb cannot carry the {w_t:,.0f} lb vertical tether"
        )
    sol = None
    if solve_cable and tether is not None and ln_o > 0.0 and h > 0.0:  # no cable at 0 ft
        sol = cable.solve(tether, h, ln_o, float(oper.drag_lb), safety_factor=sf,
                          wind_fps=_cable_wind(winds))
        issues.extend(f"operational cable: {r}" for r in sol.reasons)
    notes = surv.extrapolation + oper.extrapolation + wb.extrapolation
    if tether is not None and kind == "nolaro" and tethers.nolaro_rule_for(req) != "r1":
        lo, hi = tethers.NOLARO_R1_RANGE_LB
        notes += (f"the {req:,.0f} lb NOLARO tether lies outside R1 Table IX "
                  f"({lo:,.0f}–{hi:,.0f} lb): built from the Table IX construction relations",)
    notes = tuple(dict.fromkeys(notes))
    return SystemSummary(
        shape=s.name, tether_kind=kind, volume_ft3=vol, helium_volume_ft3=he_vol,
        altitude_ft=h, payload_lb=pay, gross_static_lift_lb=gross, balloon_weight_lb=w_b,
        net_static_lift_lb=l_s, survival=surv, operational=oper,
        total_lift_survival_lb=ln_s, tension_survival_lb=t_s,
        total_lift_operational_lb=ln_o, tension_operational_lb=t_o,
        safety_factor=sf, required_breaking_strength_lb=req, tether=tether,
        vertical_tether_weight_lb=w_t, excess_buoyancy=float(excess), cable=sol,
        weights=wb, issues=tuple(issues), extrapolation=notes, winds=winds,
    )


def _cable_wind(winds: r1_wind.DesignWinds):
    """The cable's wind profile: R1's operational one, scaled to a given operational wind."""
    if winds.from_r1_profile:
        return None  # tbal.cable's default, R1's operational profile
    scale = winds.profile_scale
    return lambda h: scale * r1_wind.operational_wind_fps(h)


def systems(
    shape: str,
    volume_ft3: ArrayLike,
    altitude_ft: float,
    payload_lb: ArrayLike,
    tether_kind: str,
    *,
    amgal_shortfall: float = 0.0,
    solve_cable: bool = True,
    survival_wind_kt: float | None = None,
    operational_wind_kt: float | None = None,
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
    survival_wind_kt, operational_wind_kt : float, optional
        As :func:`system`.

    Returns
    -------
    pandas.DataFrame
        One row per design: the Table XII columns, ``excess_buoyancy``,
        ``feasible`` (the checks of :func:`system`), ``extrapolated``, the
        cable end values (NaN where no cable was solved) and the design winds
        ``survival_wind_kt``, ``operational_wind_kt``, ``wind_source``.
    """
    s = get_shape(shape)
    kind = tether_kind_checked(tether_kind)
    h = check_range(altitude_ft, "altitude_ft", 0.0, 60_000.0, "ft")
    short = check_range(amgal_shortfall, "amgal_shortfall", 0.0, 0.1)
    vol = check_array(volume_ft3, "volume_ft3", 0.0, np.inf, lo_open=True, unit="ft³")
    pay = check_array(payload_lb, "payload_lb", 0.0, np.inf, unit="lb")
    vol, pay = (np.ravel(a) for a in np.broadcast_arrays(vol, pay))
    winds = r1_wind.design_winds(h, survival_wind_kt, operational_wind_kt)
    wb = balloon_weight(s, vol, pay, h, wind_knots=winds.survival_kt)
    g = s.geometry(vol, h)
    gross = np.asarray(s.helium_volume_ft3(g)) * float(atmosphere.helium_unit_lift(h, HELIUM_PURITY))
    w_b = np.asarray(wb.total_lb)
    l_s = gross - w_b - pay
    surv = aero.loads(s.name, vol, h, "survival", wind_knots=winds.survival_kt)
    oper = aero.loads(s.name, vol, h, "operational", wind_knots=winds.operational_kt)
    ln_s = l_s + surv.lift_lb
    t_s = np.hypot(ln_s, surv.drag_lb)
    ln_o = l_s + oper.lift_lb
    t_o = np.hypot(ln_o, oper.drag_lb)
    req = safety_factor(kind) * t_s
    strength, dia, wt = sized_tether(kind, req, short)
    w_t = np.where(np.isfinite(wt), np.where(np.isfinite(wt), wt, 0.0) * h, np.inf)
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
    solvable = has_tether & (ln_o > 0.0) & (h > 0.0)
    if solve_cable and solvable.any():
        idx = np.flatnonzero(solvable)
        tl = [tethers.Tether(name=kind, breaking_strength_lb=float(strength[i]),
                             diameter_ft=float(dia[i]), weight_lb_per_ft=float(wt[i]))
              for i in idx]
        batch = cable.solve_many(tl, h, ln_o[idx], oper.drag_lb[idx], wind_fps=_cable_wind(winds))
        df.loc[idx, "cable_length_ft"] = batch.length_ft
        df.loc[idx, "cable_downwind_ft"] = batch.downwind_ft
        df.loc[idx, "cable_bottom_angle_deg"] = batch.bottom_angle_deg
        df.loc[idx, "cable_bottom_tension_lb"] = batch.bottom_tension_lb
        df.loc[idx, "cable_weight_lb"] = batch.tether_weight_lb
        df.loc[idx, "cable_reached_ground"] = batch.reached_ground
    allowed = np.where(has_tether, strength, 0.0) / safety_factor(kind)
    strong = has_tether & (strength >= req * (1.0 - 1e-9))
    if solve_cable and h > 0.0:
        cable_ok = df["cable_reached_ground"].to_numpy(bool) & (
            np.hypot(ln_o, oper.drag_lb) <= allowed) & ~(
            df["cable_bottom_tension_lb"].to_numpy(float) > allowed)
    else:
        cable_ok = np.ones(len(df), dtype=bool)
    df["feasible"] = strong & static_ok & cable_ok
    df["extrapolated"] = bool(surv.extrapolation or oper.extrapolation or wb.extrapolation)
    df.insert(0, "shape", s.name)
    df.insert(1, "altitude_ft", h)
    df["survival_wind_kt"] = winds.survival_kt
    df["operational_wind_kt"] = winds.operational_kt
    df["wind_source"] = winds.source
    return df
