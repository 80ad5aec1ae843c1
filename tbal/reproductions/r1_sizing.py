"""R1 §II, §VI and App. II: shapes (Table II), weights (Tables V, VII, XII), systems (Table XII, §VI)."""

from __future__ import annotations

import re
from functools import lru_cache

import pandas as pd

from .. import published, shapes, sizing, weights
from ..scorecard import Comparison, register

__all__ = ["TABLE_II_FIELDS", "table_xii_cases", "table_xii_systems", "table_vii_cases",
           "published_weights", "weight_calibration",
           "section_vi_values"]

#: Table II column -> Geometry attribute.
TABLE_II_FIELDS = {
    "hull_volume": "volume_ft3",
    "hull_length": "hull_length_ft",
    "projected_length": "projected_length_ft",
    "max_diameter": "max_diameter_ft",
    "hull_wetted_area": "hull_wetted_area_ft2",
    "horizontal_projected_area": "horizontal_tail_projected_area_ft2",
    "horizontal_wetted_area": "horizontal_tail_wetted_area_ft2",
    "horizontal_volume": "horizontal_tail_volume_ft3",
    "vertical_projected_area": "vertical_tail_projected_area_ft2",
    "vertical_wetted_area": "vertical_tail_wetted_area_ft2",
    "vertical_volume": "vertical_tail_volume_ft3",
    "total_wetted_area": "total_wetted_area_ft2",
    "total_volume": "total_volume_ft3",
}

_VII_SHAPE = {"BJ": "bj", "Vee": "vee", "GAC 1649 thin fins": "gac1649_thin"}


def _design_payload(altitude_ft: float) -> float:
    return published.value("R1", "design", str(int(altitude_ft)), "payload")


@register("R1", "II")
def table_ii() -> list[Comparison]:
    """R1 Table II: dimensions of the four shapes at 100,000 ft³ (eqs 4-16)."""
    rows = []
    for r in published.table("R1", "II").itertuples():
        g = shapes.get(r.row).geometry(r.value if r.column == "hull_volume" else 100_000.0)
        if r.column in TABLE_II_FIELDS:
            c = float(getattr(g, TABLE_II_FIELDS[r.column]))
        elif r.column == "fineness_ratio":
            c = float(g.hull_length_ft / g.max_diameter_ft)
        else:
            c = float(g.n_ht if r.column == "n_horizontal" else g.n_vt)
        # Table II prints the fineness ratio to one decimal: BJ 2.49 -> 2.5 (0.4 %)
        rows.append(Comparison("R1", "II", f"{r.row} {r.column}", r.value, c, r.unit, 0.01))
    return rows


@register("R1", "V")
def table_v() -> list[Comparison]:
    """R1 Table V: the legible and identified printout values (Vee, 100,000 ft³, 10,000 ft)."""
    w = weights.balloon_weight("vee", 100_000.0, _design_payload(10_000.0), 10_000.0)
    rows = []
    for r in published.table("R1", "V").itertuples():
        if r.column in ("WINT", "WMF"):
            c = float(getattr(w, r.column.lower()))
            rows.append(Comparison("R1", "V", r.column, r.value, c, r.unit, 0.02))
    return rows


def table_vii_cases() -> pd.DataFrame:
    """The twelve R1 Table VII balloons: shape, volume, altitude, payload, published weight.

    Returns
    -------
    pandas.DataFrame
    """
    out = []
    t = published.table("R1", "VII")
    for r in t[t["column"] == "weight"].itertuples():
        m = re.match(r"(BJ|Vee|GAC 1649 thin fins) (\d+) ft3 (\d+) ft", r.row)
        h = float(m.group(3))
        out.append((r.row, _VII_SHAPE[m.group(1)], float(m.group(2)), h, _design_payload(h),
                    r.value))
    return pd.DataFrame(out, columns=["row", "shape", "volume_ft3", "altitude_ft", "payload_lb",
                                      "published_lb"])


@register("R1", "VII")
def table_vii_weights() -> list[Comparison]:
    """R1 Table VII balloon-weight column: App. II weights of twelve sizes."""
    rows = []
    for r in table_vii_cases().itertuples(index=False):
        c = float(weights.balloon_weight(r.shape, r.volume_ft3, r.payload_lb, r.altitude_ft).total_lb)
        tol = 0.05 if r.shape == "bj" else 0.10
        expl = ""
        if abs(c / r.published_lb - 1) > 0.02:
            expl = ("the Vee and the 1649 share one calibrated operating time; the 1649 runs "
                    "1-3 % light, the Vee 1.6-1.7 % heavy (the 1649's trim angles are the BJ's)")
        rows.append(Comparison("R1", "VII", f"{r.row} weight", r.published_lb, c, "lb", tol, expl))
    return rows


def table_xii_cases() -> pd.DataFrame:
    """Inputs of the eight R1 Table XII systems.

    Returns
    -------
    pandas.DataFrame
        Index: system key; columns ``shape, volume_ft3, altitude_ft, payload_lb, tether_kind``.
    """
    t = published.wide("R1", "XII")
    shape = ["gac1649_thin" if k.startswith("gac1649") else k.split("_")[0] for k in t.index]
    return pd.DataFrame({
        "shape": shape,
        "volume_ft3": t["hull_volume_ft3"].to_numpy(),
        "altitude_ft": t["altitude_ft"].to_numpy(),
        "payload_lb": t["payload_lb"].to_numpy(),
        "tether_kind": ["nolaro" if x == 1 else "amgal" for x in t["tether_nolaro"]],
    }, index=t.index)


@lru_cache(maxsize=1)
def table_xii_systems() -> pd.DataFrame:
    """The eight Table XII systems designed by :func:`tbal.sizing.system`.

    Returns
    -------
    pandas.DataFrame
        Index: system key; the :meth:`SystemSummary.to_frame` columns.
    """
    frames = []
    for key, r in table_xii_cases().iterrows():
        s = sizing.system(r["shape"], r.volume_ft3, r.altitude_ft, r.payload_lb, r.tether_kind,
                          amgal_shortfall=sizing.R1_AMGAL_SHORTFALL)
        frames.append(s.to_frame().set_index(pd.Index([key])))
    return pd.concat(frames)


_XII_INPUTS = ("altitude_ft", "hull_volume_ft3", "payload_lb", "tether_nolaro")


def _xii_explanation(system: str, column: str, published_value: float, computed: float) -> str:
    """Why a Table XII row differs by more than 2 %."""
    if published_value == 0 or abs(computed / published_value - 1.0) <= 0.02:
        return ""
    if column.startswith("tether_") and system.endswith("amgal"):
        return (f"Amgal size chosen with R1's own tolerance (up to "
                f"{sizing.R1_AMGAL_SHORTFALL:.0%} short of 1.5 T, see errata)")
    if column == "tether_od_in":
        return "NOLARO diameter from the Table IX construction at the computed strength"
    if column in ("balloon_weight_lb", "net_static_lift_lb"):
        return ("App. II weight with the calibrated operating time and ballonet "
                "(±3 % over Tables VII and XII); L_S is the small difference gross − W_B − P")
    if system.startswith("bj"):
        return ("BJ coefficients from one C_L line and C_D parabola through six "
                "back-calculated trims (scatter ±2.4 %); L_S carries the weight error")
    return "loads carry the balloon-weight error through L_S"


@register("R1", "XII")
def table_xii() -> list[Comparison]:
    """R1 Table XII: every computed column of the eight balloon/cable systems."""
    comp = table_xii_systems()
    rows = []
    for r in published.table("R1", "XII").itertuples():
        if r.column in _XII_INPUTS:
            continue
        c = float(comp.loc[r.row, r.column])
        rows.append(Comparison("R1", "XII", f"{r.row} {r.column}", r.value, c, r.unit, 0.05,
                               _xii_explanation(r.row, r.column, r.value, c)))
    return rows


@lru_cache(maxsize=1)
def section_vi_values() -> dict[tuple[str, str], float]:
    """tbal's values for the numbers R1 §VI quotes, keyed as ``r1_sizing_text.csv``.

    Returns
    -------
    dict
        (row, column) -> computed value.
    """
    p10 = _design_payload(10_000.0)
    p20 = _design_payload(20_000.0)
    rng = sizing.amgal_size_ranges("bj", 10_000.0, p10, amgal_shortfall=sizing.R1_AMGAL_SHORTFALL)
    rng = rng.set_index("nominal")
    ss = sizing.static_solution("bj", 20_000.0, p20, "nolaro", [500_000.0, 700_000.0])
    return {
        ("bj 10000 ft 1/4-in Amgal", "minimum_static_volume_ft3"):
            float(rng.loc["1/4", "static_minimum_ft3"]),
        ("bj 10000 ft 1/4-in Amgal", "selected_volume_ft3"):
            float(rng.loc["1/4", "strength_limit_ft3"]),
        ("bj 10000 ft 5/16-in Amgal", "minimum_static_volume_ft3"):
            float(rng.loc["5/16", "static_minimum_ft3"]),
        ("bj 10000 ft 5/16-in Amgal", "largest_volume_ft3"):
            float(rng.loc["5/16", "strength_limit_ft3"]),
        ("bj 20000 ft NOLARO", "minimum_static_volume_ft3"):
            sizing.minimum_static_volume("bj", 20_000.0, p20, "nolaro"),
        ("bj 20000 ft NOLARO 500000 ft3", "excess_buoyancy"): float(ss.excess_buoyancy[0]),
        ("bj 20000 ft NOLARO 700000 ft3", "excess_buoyancy"): float(ss.excess_buoyancy[1]),
    }


@register("R1", "sec6")
def section_vi() -> list[Comparison]:
    """Numbers quoted in R1 §VI: static minima, the wire-rope stair step, excess buoyancy."""
    vals = section_vi_values()
    rows = []
    for r in published.table("R1", "sec6").itertuples():
        key = (r.row, r.column)
        if key not in vals:
            continue  # the Amgal safety-factor rows are errata, not computations
        tol, expl = 0.05, ""
        if r.column == "selected_volume_ft3":
            expl = "largest volume the 1/4-in rope serves; R1 chose this balloon"
        if r.column == "minimum_static_volume_ft3" and abs(vals[key] / r.value - 1) > 0.02:
            expl = ("R1 quotes a round figure read off its Figure 38; tbal's crossing of L_S "
                    "and the 1/4-in rope weight lies 1,500 ft³ higher")
        if r.column == "excess_buoyancy":
            tol = 0.15
            expl = ("excess buoyancy flattens near 10 %: a 1.8 % heavier balloon at 700,000 ft³ "
                    "would give R1's 10 %; R1 read the figure, tbal computes 8.9 %"
                    if "700000" in r.row else "R1 rounds to 'approximately 6 percent'")
        rows.append(Comparison("R1", "sec6", f"{r.row} {r.column}", r.value, vals[key], r.unit,
                               tol, expl))
    return rows


def published_weights() -> pd.DataFrame:
    """The twenty published balloon weights (Tables VII and XII) with their inputs.

    Returns
    -------
    pandas.DataFrame
        Columns ``source, row, shape, volume_ft3, altitude_ft, payload_lb, published_lb``.
    """
    vii = table_vii_cases().assign(source="VII")
    xii = table_xii_cases().reset_index(names="row")
    xii["published_lb"] = [published.value("R1", "XII", k, "balloon_weight_lb") for k in xii["row"]]
    xii["source"] = "XII"
    cols = ["source", "row", "shape", "volume_ft3", "altitude_ft", "payload_lb", "published_lb"]
    return pd.concat([vii[cols], xii[cols]], ignore_index=True)


def weight_calibration(operating_times_hr=(0.0, 72.0, 168.0, 240.0, 336.0, 480.0, 720.0)) -> dict[str, pd.DataFrame]:
    """Evidence for the two calibrated weight inputs and the ballonet reading.

    Parameters
    ----------
    operating_times_hr : sequence of float
        Operating times tried for the shapes with a battery, h.

    Returns
    -------
    dict of pandas.DataFrame
        ``"operating_time"``: RMS and mean log error of the Vee and GAC 1649
        weights against t; ``"bj_pressurization"``: RMS error of the BJ weights
        for each pressurisation reading, with and without the ballonet
        temperature margin; ``"cases"``: every published weight next to the
        adopted model.
    """
    import numpy as np

    pw = published_weights()

    def ratios(sel, **kw):
        return np.array([
            float(weights.balloon_weight(r["shape"], r.volume_ft3, r.payload_lb, r.altitude_ft, **kw).total_lb)
            / r.published_lb for _, r in sel.iterrows()])

    batt = pw[pw["shape"] != "bj"]
    t_rows = []
    for t in operating_times_hr:
        lr = np.log(ratios(batt, operating_time_hr=float(t)))
        t_rows.append((float(t), float(np.sqrt(np.mean(lr**2))), float(np.mean(lr))))
    bj = pw[pw["shape"] == "bj"]
    p_rows = []
    for margin in (True, False):
        for press in ("blower", "ram", "none"):
            lr = np.log(ratios(bj, pressurization=press, ballonet_temperature_margin=margin))
            p_rows.append((press, margin, float(np.sqrt(np.mean(lr**2))), float(np.exp(lr.min()) - 1),
                           float(np.exp(lr.max()) - 1)))
    cases = pw.copy()
    cases["computed_lb"] = [float(weights.balloon_weight(r["shape"], r.volume_ft3, r.payload_lb,
                                                         r.altitude_ft).total_lb)
                            for _, r in pw.iterrows()]
    cases["error"] = cases["computed_lb"] / cases["published_lb"] - 1
    return {
        "operating_time": pd.DataFrame(t_rows, columns=["operating_time_hr", "rms_log_error", "mean_log_error"]),
        "bj_pressurization": pd.DataFrame(p_rows, columns=["pressurization", "ballonet_temperature_margin",
                                                           "rms_log_error", "min_error", "max_error"]),
        "cases": cases,
    }
