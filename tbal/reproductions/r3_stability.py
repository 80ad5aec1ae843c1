"""R3 §V stability printouts: Tables VIII (lateral) and IX (longitudinal), run 5's first mode."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import published
from ..comparison import Comparison, register
from ..diagnostics.r3_stability import (  # noqa: F401  (re-exported: importable from here as before)
    mode_comparison, polynomial_comparison, printed_modes, printout_model,
)
from ..tethered import LinearModel, nearest_mode, printout_case

__all__ = ["printed_modes", "mode_comparison", "polynomial_comparison"]

# tolerances: the targets (natural frequency 10 %, damping ratio 25 %)
_TOL = {"natural_frequency": 0.10, "damped_frequency": 0.10, "damping_ratio": 0.25,
        "real": 0.25, "time_to_half": 0.25}
_WHY_ROLL = ("roll-mode damping depends on the side-force arm in R3's roll equation (RKA·sin θ "
             "as the printout implies; the body arm RKA gives 38 % less) and on the sign of IXZB")
_WHY_ZETA = ("damping comes from terms R3 does not print exactly (which point's velocity sets α, "
             "q̄ and β; link drag at the midpoint); those choices move ζ by several per cent")


def _root_rows(table: str, model: LinearModel) -> list[Comparison]:
    rows = []
    modes = model.modes()
    for name, r in printed_modes(table).iterrows():
        if np.isnan(r.get("natural_frequency", np.nan)):
            continue
        real = bool(r["imag"] == 0)
        c = nearest_mode(modes, r["natural_frequency"], real)
        cols = ["natural_frequency", "time_to_half"] if real else \
            ["natural_frequency", "damped_frequency", "damping_ratio"]
        for col in cols:
            pub_v = float(r[col])
            comp_v = float(c[col])
            err = abs(comp_v - pub_v) / abs(pub_v)
            why = ""
            if err > 0.02:
                why = _WHY_ROLL if (table == "VIII" and abs(pub_v - 0.07116) < 1e-6) else _WHY_ZETA
            unit = {"natural_frequency": "rad/s", "damped_frequency": "rad/s",
                    "damping_ratio": "", "time_to_half": "s"}[col]
            rows.append(Comparison("R3", table, f"{name} ({c['label']}) {col}", pub_v, comp_v,
                                   unit, _TOL[col], why))
    return rows


def _polynomial_rows(table: str, model: LinearModel) -> list[Comparison]:
    df = polynomial_comparison(table, model)
    rows = []
    for k, r in df.iterrows():
        err = abs(r["ratio"] - 1.0)
        why = ("coefficients combine all roots; the lightly damped tether modes' damping errors "
               "dominate the middle coefficients") if err > 0.02 else ""
        rows.append(Comparison("R3", table, f"characteristic polynomial {k} (common scale)",
                               r["printed"], r["computed"], "", 0.35, why))
    return rows


def _shape_rows(table: str, model: LinearModel, modes_wanted: dict[int, tuple[str, ...]]
                ) -> list[Comparison]:
    """Mode-shape magnitudes (normalized as printed) and off-axis phases."""
    modes = model.modes()
    pm = printed_modes(table)
    rows = []
    for m, coords in modes_wanted.items():
        r = pm.loc[f"mode {m}"]
        sign = int(r.get("vector_imag_sign", 1)) if not np.isnan(r.get("vector_imag_sign", np.nan)) else 1
        real = bool(r.get("imag", 1.0) == 0)
        wn = r.get("natural_frequency", np.nan)
        if np.isnan(wn):  # root cut off the printed list: the highest mode
            wn = float(modes["natural_frequency"].max())
        c = nearest_mode(modes, wn, real, sign)
        for name, col in coords:
            mag = float(r[f"{col}_magnitude"])
            comp = float(c[f"{name}_magnitude"])
            err = abs(comp - mag) / mag
            why = ("shapes are printed normalized to the balloon angle; where it is a small part "
                   "of the mode its ratio to the links is sensitive to the damping terms") if err > 0.02 else ""
            rows.append(Comparison("R3", table, f"mode {m} {name}/{model.coordinates[0]} magnitude",
                                   mag, comp, "rad/rad", 0.35, why))
            ph = float(r[f"{col}_phase"])
            if 20.0 < ph < 340.0:
                cp = float(c[f"{name}_phase_deg"])
                cp = ph + ((cp - ph + 180.0) % 360.0 - 180.0)
                why = "phase relative to the balloon angle; see the magnitude row" if abs(cp - ph) > 0.02 * ph else ""
                rows.append(Comparison("R3", table, f"mode {m} {name} phase", ph, cp, "deg",
                                       0.35, why))
    return rows


def _equilibrium_rows(table: str) -> list[Comparison]:
    sys_ = printout_case(table)
    eq = sys_.equilibrium()
    pub = published.wide("R3", table).loc["equilibrium"]
    out = [Comparison("R3", table, "trim pitch THEO", pub["THEO"], eq.theta_deg, "deg", 0.02,
                      "θ₀ follows from a moment balance of nearly cancelling buoyancy, weight and "
                      "aerodynamic moments about C; 0.01° on 1.4°")]
    for i, g in enumerate(eq.link_elevation_deg, 1):
        out.append(Comparison("R3", table, f"link elevation X10({i})", pub[f"X10({i})"], float(g),
                              "deg", 0.005))
    out.append(Comparison("R3", table, "RANGE of G", pub["RANGE"], eq.r3_range_ft, "ft", 0.02))
    alt = eq.cg_altitude_ft + (sys_.ground_altitude_ft if table == "IX" else 0.0)
    out.append(Comparison("R3", table, "ALTITUDE of G", pub["ALTITUDE"], alt,
                          "ft MSL" if table == "IX" else "ft", 0.005))
    return out


@register("R3", "IX")
def table_ix() -> list[Comparison]:
    """R3 Table IX: run-3 longitudinal equilibrium, roots, polynomial and mode shapes."""
    model = printout_model("IX")
    rows = _equilibrium_rows("IX")
    rows.append(Comparison("R3", "IX", "dynamic pressure DYPRB",
                           published.value("R3", "IX", "equilibrium", "DYPRB"),
                           model.equilibrium.dynamic_pressure_psf, "lb/ft²", 0.01))
    rows += _root_rows("IX", model)
    rows += _polynomial_rows("IX", model)
    rows += _shape_rows("IX", model, {m: (("gamma_1", "link1"), ("gamma_2", "link2"),
                                          ("gamma_3", "link3")) for m in (1, 2, 3, 4)})
    return rows


@register("R3", "VIII")
def table_viii() -> list[Comparison]:
    """R3 Table VIII: run-3 lateral roots, polynomial and mode shapes (printout's q̄ = 0.041)."""
    model = printout_model("VIII")
    rows = _equilibrium_rows("VIII")
    rows.append(Comparison("R3", "VIII", "dynamic pressure DYPRB (lateral program)",
                           published.value("R3", "VIII", "equilibrium", "DYPRB"),
                           model.dynamic_pressure_psf, "lb/ft²", 0.02,
                           "printed to two figures"))
    rows += _root_rows("VIII", model)
    rows += _polynomial_rows("VIII", model)
    coords = (("phi", "phi"), ("sigma_1", "link1"), ("sigma_2", "link2"), ("sigma_3", "link3"))
    rows += _shape_rows("VIII", model, {m: coords for m in (1, 2, 4, 5, 6)})
    return rows


@register("R3", "VII")
def table_vii() -> list[Comparison]:
    """R3 §V.B: run 5's first longitudinal mode (Table VII not printed), from the model."""
    model = printout_case("VII").longitudinal()
    pub = published.value("R3", "VII", "run 5 mode 1", "damped_frequency")
    c = nearest_mode(model.modes(), pub, False)
    return [Comparison("R3", "VII", f"run 5 first mode ({c['label']}) damped frequency", pub,
                       float(c["damped_frequency"]), "rad/s", 0.10)]
