"""R1 §IV aerodynamic derivatives: tables for the eight R1 systems and the R3 test balloon.

Reproduced numbers: the R3 Table V static derivatives (slopes of its sideslip
table), registered under R3/V, and the R3 Table IV coefficients interpolated at
the run-3 trim, which R3's Table IX printout lists as program inputs, registered
under R3/IV.  The computations are in :mod:`tbal.diagnostics.r1_derivatives` (whose
names stay importable from here).
"""

from __future__ import annotations

from .. import derivatives, published
from ..diagnostics.r1_derivatives import (  # noqa: F401  (re-exported: importable from here as before)
    r1_system_derivative_tables,
    r3_derivative_table,
    r3_flight_condition,
    r3_lateral_coefficients,
    r3_longitudinal_coefficients,
    r3_trim_alpha_deg,
)
from ..comparison import Comparison, register
# the R1 §III rows register first, as they always have (the scorecard lists rows in registration order)
from .r1_mass import r3_body, r3_mass_characteristics, table_xii_systems_inputs  # noqa: F401

__all__ = ["r3_static_derivatives", "r3_trim_coefficients"]


@register("R3", "V")
def r3_static_derivatives() -> list[Comparison]:
    """R3 Table V static derivatives as slopes of its sideslip coefficients (ψ = −β, v/V = β)."""
    lat = r3_lateral_coefficients()
    pairs = {
        "CY_psi": -lat.cy_beta, "CY_v": lat.cy_beta, "Cn_psi": -lat.cn_beta, "Cn_v": lat.cn_beta,
        "Cl_psi": -lat.cl_beta, "Cl_v": lat.cl_beta,
    }
    rows = []
    for col, c in pairs.items():
        p = published.value("R3", "V", "static", col)
        # Table V prints the slopes to 3 figures
        rows.append(Comparison("R3", "V", f"static {col}", p, c, "1/rad", 0.005, basis="arithmetic",
                               calibration="slope of R3's own sideslip coefficient table (ψ = −β, v/V = β)"))
    return rows


@register("R3", "IV")
def r3_trim_coefficients() -> list[Comparison]:
    """R3 Table IV interpolated at the run-3 trim, as the Table IX printout lists it."""
    lon = r3_longitudinal_coefficients()
    cd_q = derivatives.INDUCED_DRAG_FACTOR * lon.cl * lon.cl_q
    pairs = {"CMB": (lon.cm, ""), "CMAB": (lon.cm_alpha, "1/rad"), "CDB": (lon.cd, ""),
             "CDAB": (lon.cd_alpha, "1/rad"), "CDTDB": (cd_q, "1/rad")}
    rows = []
    for col, (c, unit) in pairs.items():
        p = published.value("R3", "IX", "input", col)
        rows.append(Comparison("R3", "IV", f"Table IV at the run-3 trim: printout input {col}", p, c, unit, 0.01,
                               # CDTDB = k C_L C_Lq uses tbal's induced-drag relation: a model, not arithmetic
                               basis="independent" if col == "CDTDB" else "arithmetic",
                               calibration="" if col == "CDTDB" else
                               "interpolation in R3's own Table IV at the run-3 trim angle"))
    return rows
