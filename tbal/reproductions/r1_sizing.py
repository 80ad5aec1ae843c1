"""R1 §II, §VI and App. II: shapes (Table II), weights (Tables V, VII, XII), systems (Table XII, §VI)."""

from __future__ import annotations

from functools import lru_cache

import pandas as pd

from .. import published, shapes, sizing, weights
from ..diagnostics.r1_sizing import published_weights, weight_calibration
from ..explanations import r1_sizing as why
from ..r1_inputs import TABLE_II_FIELDS, design_payload, table_vii_cases, table_xii_cases
from ..comparison import Comparison, register

# re-exported (importable from here as before): the case builders, which are R1's printed
# inputs (tbal.r1_inputs), and the weight-calibration evidence (tbal.diagnostics.r1_sizing)
__all__ = ["TABLE_II_FIELDS", "table_xii_cases", "table_xii_systems", "table_vii_cases",
           "published_weights", "weight_calibration",
           "section_vi_values"]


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
    w = weights.balloon_weight("vee", 100_000.0, design_payload(10_000.0), 10_000.0)
    rows = []
    for r in published.table("R1", "V").itertuples():
        if r.column in ("WINT", "WMF"):
            c = float(getattr(w, r.column.lower()))
            rows.append(Comparison("R1", "V", r.column, r.value, c, r.unit, 0.02))
    return rows


@register("R1", "VII")
def table_vii_weights() -> list[Comparison]:
    """R1 Table VII balloon-weight column: App. II weights of twelve sizes."""
    rows = []
    for r in table_vii_cases().itertuples(index=False):
        c = float(weights.balloon_weight(r.shape, r.volume_ft3, r.payload_lb, r.altitude_ft).total_lb)
        tol = 0.05 if r.shape == "bj" else 0.10
        expl = ""
        if abs(c / r.published_lb - 1) > 0.02:
            expl = why.VII_SHARED_OPERATING_TIME
        rows.append(Comparison("R1", "VII", f"{r.row} weight", r.published_lb, c, "lb", tol, expl))
    return rows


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
        return why.XII_AMGAL_SIZE.format(shortfall=sizing.R1_AMGAL_SHORTFALL)
    if column == "tether_od_in":
        return why.XII_NOLARO_DIAMETER
    if column in ("balloon_weight_lb", "net_static_lift_lb"):
        return why.XII_WEIGHT
    if system.startswith("bj"):
        return why.XII_BJ_COEFFICIENTS
    return why.XII_LOADS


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
    p10 = design_payload(10_000.0)
    p20 = design_payload(20_000.0)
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
            expl = why.SEC6_SELECTED_VOLUME
        if r.column == "minimum_static_volume_ft3" and abs(vals[key] / r.value - 1) > 0.02:
            expl = why.SEC6_MINIMUM_READ_OFF
        if r.column == "excess_buoyancy":
            tol = 0.15
            expl = why.SEC6_EXCESS_700K if "700000" in r.row else why.SEC6_EXCESS_ROUNDED
        rows.append(Comparison("R1", "sec6", f"{r.row} {r.column}", r.value, vals[key], r.unit,
                               tol, expl))
    return rows
