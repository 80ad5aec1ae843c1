"""R1 §I: standard atmosphere (Table I), design wind profile, Table VI airspeeds."""

from __future__ import annotations

from .. import atmosphere, published, wind
from ..comparison import Comparison, register

__all__: list[str] = []  # registered rows only (tbal.scorecard runs them)

_TABLE_I = {
    "density": (lambda h: atmosphere.density(h), "slug/ft³", 0.005),
    "density_ratio": (lambda h: atmosphere.density_ratio(h), "", 0.005),
    "pressure": (lambda h: atmosphere.pressure(h), "lb/ft²", 0.005),
    "buoyancy_100": (lambda h: atmosphere.helium_unit_lift(h, 1.0), "lb/ft³", 0.005),
    "buoyancy_97": (lambda h: atmosphere.helium_unit_lift(h, 0.97), "lb/ft³", 0.005),
}


@register("R1", "I")
def table_i() -> list[Comparison]:
    """R1 Table I: density, density ratio, pressure and unit helium lift, 0-20,000 ft."""
    rows = []
    for r in published.table("R1", "I").itertuples():
        fn, unit, tol = _TABLE_I[r.column]
        rows.append(
            Comparison("R1", "I", f"{r.row} ft {r.column}", r.value, fn(float(r.row)), unit, tol)
        )
    return rows


@register("R1", "wind")
def wind_profile() -> list[Comparison]:
    """R1 §I wind table against the 0.8794 (h + 350)^0.415 fit (printed to whole knots)."""
    rows = []
    for r in published.table("R1", "wind").itertuples():
        h = float(r.row)
        fn = wind.operational_wind_knots if r.column == "operational" else wind.survival_wind_knots
        # the table prints whole knots (operational) and one decimal (survival):
        # rounding alone allows 0.5/31 = 1.6 % at 5,000 ft and 0.5/54 at 20,000 ft
        rows.append(Comparison("R1", "wind", f"{r.row} ft {r.column}", r.value, fn(h), "knots", 0.02))
    return rows


@register("R1", "VI")
def table_vi_airspeeds() -> list[Comparison]:
    """R1 Table VI: true and indicated airspeeds and density ratios at five altitudes."""
    rows = []
    for r in published.table("R1", "VI").itertuples():
        h = float(r.row)
        if r.column.startswith("alpha"):
            continue  # trim angles are inputs read from R1 Fig. 24, not computed
        if r.column == "tas_operational":
            c = wind.operational_wind_knots(h)
        elif r.column == "tas_survival":
            c = wind.survival_wind_knots(h)
        elif r.column == "density_ratio":
            c = atmosphere.density_ratio(h)
        elif r.column == "sqrt_density_ratio":
            c = atmosphere.density_ratio(h) ** 0.5
        elif r.column == "ias_operational":
            c = atmosphere.indicated_airspeed(wind.operational_wind_knots(h), h)
        else:
            c = atmosphere.indicated_airspeed(wind.survival_wind_knots(h), h)
        rows.append(Comparison("R1", "VI", f"{r.row} ft {r.column}", r.value, c, r.unit, 0.005))
    return rows
