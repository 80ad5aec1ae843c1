"""R1 §V, §VII and App. I: tether constructions (Tables VIII, IX), cable profiles (XIII, XIV),
the difference-scheme error analysis and the cable drag-coefficient study."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from .. import cable, published, tethers
from ..explanations import r1_cables as why
from ..r1_inputs import table_xiii_case, table_xiv_systems, table_xiv_tether
from ..comparison import Comparison, register

# table_xiv_tether and table_xiv_systems are R1's printed inputs (tbal.r1_inputs),
# re-exported here
__all__ = [
    "r1_wind",
    "table_xiv_tether",
    "table_xiv_systems",
    "table_xiii_solution",
    "table_xiv_solutions",
    "table_xiv_comparison",
    "error_study",
    "cd_study",
]

# Table IX column -> (tolerance, explanation where the printed value scatters)
_IX = {
    "bs_per_yarn_lb": (0.005, ""),
    "yarns": (0.005, ""),
    "bundle_diameter_in": (0.02, ""),
    "diameter_in": (0.02, ""),
    "yarn_lb_per_kft": (0.03, ""),
    "jacket_lb_per_kft": (0.06, why.IX_JACKET_SCATTER),
    "total_lb_per_kft": (0.03, ""),
}

_XIV_TOL = {"x_ft": 0.03, "tension_lb": 0.02, "length_ft": 0.02, "phi_deg": 0.01,
            "tether_weight_lb": 0.01}


def r1_wind():
    """The operational wind as R1's cable program used it (fit at 1,000-ft points).

    Returns
    -------
    tbal.wind.TabulatedWind
        :func:`tbal.cable.tabulated_operational_wind` with 1,000-ft spacing.
    """
    return cable.tabulated_operational_wind(spacing_ft=1000.0)


@lru_cache(maxsize=4)
def table_xiii_solution(step_ft: float = 200.0, tabulated_wind: bool = True) -> cable.CableSolution:
    """R1 Table XIII case solved by the difference scheme.

    Parameters
    ----------
    step_ft : float
        Step, ft.
    tabulated_wind : bool
        Use the wind as R1's program did (fit at 1,000-ft points) rather than the fit.

    Returns
    -------
    CableSolution
    """
    c = table_xiii_case()
    return cable.solve(c.tether, c.top_altitude_ft, c.lift_lb, c.drag_lb,
                       wind_fps=r1_wind() if tabulated_wind else None, step_ft=step_ft)


@lru_cache(maxsize=8)
def table_xiv_solutions(cd: float = cable.DEFAULT_CD, tabulated_wind: bool = True,
                        method: str = "difference") -> dict[str, cable.CableSolution]:
    """The eight Table XIV cables, keyed by system.

    Parameters
    ----------
    cd : float
        Cable drag coefficient.
    tabulated_wind : bool
        R1's tabulated wind (True) or the fit (False).
    method : {"difference", "ode"}
        Solver.

    Returns
    -------
    dict of str to CableSolution
    """
    sy = table_xiv_systems()
    w = r1_wind() if tabulated_wind else None
    ts = [table_xiv_tether(s) for s in sy.index]
    if method == "difference":
        b = cable.solve_many(ts, sy["altitude_ft"].to_numpy(), sy["lift_lb"].to_numpy(),
                             sy["drag_lb"].to_numpy(), cd=cd, wind_fps=w, profiles=True)
        return dict(zip(sy.index, b.solutions))
    return {
        s: cable.solve(t, float(sy.loc[s, "altitude_ft"]), float(sy.loc[s, "lift_lb"]),
                       float(sy.loc[s, "drag_lb"]), cd=cd, wind_fps=w, method=method)
        for s, t in zip(sy.index, ts)
    }


def table_xiv_comparison(solutions: dict[str, cable.CableSolution] | None = None) -> pd.DataFrame:
    """Published and computed Table XIV values side by side.

    Parameters
    ----------
    solutions : dict, optional
        Solutions keyed by system (default :func:`table_xiv_solutions`).

    Returns
    -------
    pandas.DataFrame
        One row per system and tabulated altitude; for each of ``x_ft, phi_deg,
        tension_lb, length_ft, tether_weight_lb`` a published and a computed column.
    """
    sols = table_xiv_solutions() if solutions is None else solutions
    xiv = published.wide("R1", "XIV")
    rows = []
    for key in [k for k in xiv.index if "@" in k]:
        system, alt = key.split("@")
        h = 0.0 if alt == "SL" else float(alt)
        r = sols[system].at_altitude(h).iloc[0]
        comp = {"x_ft": -r["x_ft"], "phi_deg": r["phi_deg"], "tension_lb": r["tension_lb"],
                "length_ft": r["length_ft"], "tether_weight_lb": r["cable_weight_lb"]}
        row = {"system": system, "altitude_ft": h}
        for col, val in comp.items():
            row[f"{col}_published"] = xiv.loc[key, col]
            row[f"{col}_computed"] = val
        rows.append(row)
    return pd.DataFrame(rows)


@lru_cache(maxsize=2)
def error_study(n_steps: tuple[int, ...] = (25, 50, 100, 200, 240, 500, 1000)) -> pd.DataFrame:
    """Error of the difference scheme at half the cable length against ds/L (R1 App. I §4).

    Two references: the exact zero-wind catenary with Table XIII's top forces,
    and the converged ODE solution of Table XIII in the operational wind.

    Parameters
    ----------
    n_steps : tuple of int
        Steps per cable length (L/ds), divisors of 6,000; the comparison is at
        node ``round(L/ds / 2)`` (L/2, or the node next to it for odd counts).

    Returns
    -------
    pandas.DataFrame
        Columns ``case, steps, ds_over_length, position_error_pct`` (distance to
        the reference point at the same s over its distance from the balloon),
        ``tension_error_pct`` (against the reference tension at the same
        altitude), ``length_error_pct, downwind_error_pct`` (at the ground).
    """
    c = table_xiii_case()
    t = tethers.Tether("NOLARO", c.tether.breaking_strength_lb, c.tether.diameter_ft,
                       c.tether.weight_lb_per_ft)
    top, lift, drag = c.top_altitude_ft, c.lift_lb, c.drag_lb
    n = np.asarray(n_steps, dtype=float)
    if np.any(6000 % n != 0):
        raise ValueError(f"n_steps must divide 6000, got {n_steps!r}")
    rows = []
    for case, wfun in (("catenary", lambda h: np.zeros_like(h)), ("ode", None)):
        ref = cable.solve(t, top, lift, drag, wind_fps=wfun, method="ode", rtol=1e-12)
        length = ref.length_ft
        fine = cable.solve(t, top, lift, drag, wind_fps=wfun, method="ode", rtol=1e-12,
                           step_ft=length / 6000.0).profile
        b = cable.solve_many(t, top, lift, drag, wind_fps=wfun, step_ft=length / n,
                             profiles=True)
        for k, sol in zip(n, b.solutions):
            p = sol.profile
            i = int(round(k / 2))
            r = p.iloc[i]
            if case == "catenary":
                e = cable.catenary(t, lift, drag, float(r["length_ft"])).iloc[0]
                ex, ez = float(e["x_ft"]), float(e["z_ft"])
            else:
                o = fine.iloc[int(round(i * 6000 / k))]
                ex, ez = float(o["x_ft"]), float(o["z_ft"])
            # tension of the reference at the altitude of the computed point: T_top + w z
            t_ref = ref.top_tension_lb + t.weight_lb_per_ft * float(r["z_ft"])
            rows.append({
                "case": case, "steps": int(k), "ds_over_length": 1.0 / k,
                "position_error_pct": 100.0 * float(np.hypot(r["x_ft"] - ex, r["z_ft"] - ez))
                / float(np.hypot(ex, ez)),
                "tension_error_pct": 100.0 * abs(float(r["tension_lb"]) - t_ref) / t_ref,
                "length_error_pct": 100.0 * (sol.length_ft / length - 1.0),
                "downwind_error_pct": 100.0 * (sol.downwind_ft / ref.downwind_ft - 1.0),
            })
    return pd.DataFrame(rows)


@lru_cache(maxsize=2)
def cd_study(cd_high: float = 1.5) -> pd.DataFrame:
    """Tether out and downwind displacement at C_D = ``cd_high`` against C_D = 1.1 (R1 §V).

    Parameters
    ----------
    cd_high : float
        The larger drag coefficient.

    Returns
    -------
    pandas.DataFrame
        Index system (the six 10,000-ft systems); columns ``length_increase_pct,
        downwind_increase_pct`` and ``cable_drag_share_pct``: the share of the
        ground horizontal tension that the cable's own drag supplies in R1 Table XIV
        (``1 − D / (T sin θ_B)``, from the printed numbers only).
    """
    base = table_xiv_solutions(cable.DEFAULT_CD)
    high = table_xiv_solutions(float(cd_high))
    sy = table_xiv_systems()
    xiv = published.wide("R1", "XIV")
    rows = {}
    for s in sy.index[sy["altitude_ft"] == 10_000.0]:
        g = xiv.loc[f"{s}@SL"]
        h_ground = g["tension_lb"] * np.sin(np.radians(180.0 - g["phi_deg"]))
        rows[s] = {
            "length_increase_pct": 100.0 * (high[s].length_ft / base[s].length_ft - 1.0),
            "downwind_increase_pct": 100.0 * (high[s].downwind_ft / base[s].downwind_ft - 1.0),
            "cable_drag_share_pct": 100.0 * (1.0 - sy.loc[s, "drag_lb"] / h_ground),
        }
    return pd.DataFrame.from_dict(rows, orient="index")


# --------------------------------------------------------------------------- registered
@register("R1", "VIII")
def table_viii() -> list[Comparison]:
    """R1 Table VIII: yarn-bundle diameter 0.071 √N and weight 1.68 N + K (D² − d²) G."""
    rows = []
    for key, r in published.wide("R1", "VIII").iterrows():
        d = tethers.nolaro_bundle_diameter_in(r["strands"])
        rows.append(Comparison("R1", "VIII", f"{key} polyester diameter", r["polyester_diameter_in"],
                               d, "in", 0.005))
        w = tethers.nolaro_weight_lb_per_kft(r["strands"], r["jacket_thickness_in"])
        err = abs(w / r["weight_lb_per_kft"] - 1.0)
        why_w = why.VIII_COMMERCIAL_LINE if err > 0.02 else ""
        rows.append(Comparison("R1", "VIII", f"{key} weight", r["weight_lb_per_kft"], w,
                               "lb/1000 ft", 0.10, why_w))
    return rows


@register("R1", "IX")
def table_ix() -> list[Comparison]:
    """R1 Table IX: NOLARO with a 0.040-in polyethylene jacket, 2,000-100,000 lb."""
    rows = []
    for r in published.table("R1", "IX").itertuples():
        got = float(tethers.nolaro_construction(float(r.row))[r.column].iloc[0])
        tol, expl = _IX[r.column]
        rel = abs(got / r.value - 1.0)
        if r.row == "5000" and r.column != "yarns" and rel > 0.005:
            expl = why.IX_5000_SLIP
        elif rel <= 0.02:
            expl = ""
        rows.append(Comparison("R1", "IX", f"{r.row} lb {r.column}", r.value, got, r.unit, tol,
                               expl))
    return rows


@register("R1", "XIII")
def table_xiii() -> list[Comparison]:
    """R1 Table XIII: every legible printout cell of the BJ 46,000 ft³ cable."""
    p = table_xiii_solution().profile.set_index("length_ft")
    rows = []
    for r in published.table("R1", "XIII").itertuples():
        if r.row in ("inputs",):
            continue
        if r.row == "5800":
            inp = published.wide("R1", "XIII").loc["inputs"]
            got = 5800.0 * inp["weight_lb_per_ft"]
            rows.append(Comparison("R1", "XIII", "5800 ft cable weight", r.value, got, "lb", 1e-4))
            continue
        got = float(p.loc[float(r.row), r.column])
        rows.append(Comparison("R1", "XIII", f"{r.row} ft {r.column}", r.value, got, r.unit, 0.01))
    return rows


@register("R1", "XIV")
def table_xiv() -> list[Comparison]:
    """R1 Table XIV: the eight cable solutions at every tabulated altitude, and the NOLARO tethers."""
    rows = []
    comp = table_xiv_comparison()
    xiv = published.wide("R1", "XIV")
    for r in comp.itertuples():
        alt = "SL" if r.altitude_ft == 0 else f"{r.altitude_ft:.0f}"
        for col, tol in _XIV_TOL.items():
            pub = getattr(r, f"{col}_published")
            if np.isnan(pub) or pub == 0.0:
                continue
            got = getattr(r, f"{col}_computed")
            expl = ""
            if abs(got / pub - 1.0) > 0.02:
                expl = why.XIV_DOWNWIND
            if r.system == "bj_60k_nolaro" and col == "tension_lb":
                expl = why.XIV_BJ60_TENSION
            rows.append(Comparison("R1", "XIV", f"{r.system} {alt} {col}", pub, got,
                                   {"x_ft": "ft", "phi_deg": "deg", "tension_lb": "lb",
                                    "length_ft": "ft", "tether_weight_lb": "lb"}[col], tol, expl))
    for s in xiv.index:
        if "@" in s or xiv.loc[s, "tether_nolaro"] != 1:
            continue
        t = tethers.nolaro(float(xiv.loc[s, "breaking_strength_lb"]))
        for col, got, unit in (("diameter_ft", t.diameter_ft, "ft"),
                               ("weight_lb_per_ft", t.weight_lb_per_ft, "lb/ft")):
            pub = float(xiv.loc[s, col])
            expl = why.XIV_NOLARO_CURVES if abs(got / pub - 1) > 0.02 else ""
            rows.append(Comparison("R1", "XIV", f"{s} NOLARO {col}", pub, got, unit, 0.035, expl))
    return rows


@register("R1", "cable_text")
def cable_text() -> list[Comparison]:
    """R1 App. I §4 error figures and the §V C_D = 1.5 study."""
    text = published.wide("R1", "cable_text")
    err = error_study()
    cat = err[(err["case"] == "catenary") & (err["steps"] == 200)].iloc[0]
    rows = [
        Comparison("R1", "cable_text", "position error at L/2, ds/L = 1/200 (catenary)",
                   text.loc["app_i_error", "position_error_half_length_pct"],
                   float(cat["position_error_pct"]), "%", 1.0, why.TEXT_POSITION_ERROR),
        Comparison("R1", "cable_text", "tension error at L/2, ds/L = 1/200 (catenary)",
                   text.loc["app_i_error", "tension_error_half_length_pct"],
                   float(cat["tension_error_pct"]), "%", 1.0, why.TEXT_TENSION_ERROR),
    ]
    cd = cd_study(float(text.loc["cd_study", "cd_alternative"]))
    mid_len = 0.5 * (text.loc["cd_study", "tether_out_increase_min_pct"]
                     + text.loc["cd_study", "tether_out_increase_max_pct"])
    mid_x = 0.5 * (text.loc["cd_study", "downwind_increase_min_pct"]
                   + text.loc["cd_study", "downwind_increase_max_pct"])
    rows += [
        Comparison("R1", "cable_text", "C_D 1.5 vs 1.1: more tether out (mean of six systems)",
                   mid_len, float(cd["length_increase_pct"].mean()), "%", 3.0,
                   why.TEXT_CD_LENGTH),
        Comparison("R1", "cable_text", "C_D 1.5 vs 1.1: more downwind displacement (mean)",
                   mid_x, float(cd["downwind_increase_pct"].mean()), "%", 3.0,
                   why.TEXT_CD_DOWNWIND),
    ]
    return rows
