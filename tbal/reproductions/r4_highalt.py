"""R4: LACATE Table 1 (derived properties) and Table 2 (modal analysis)."""

from __future__ import annotations

from .. import published
from ..explanations.r4_highalt import K0_AIR, K0_HELIUM, MODE_2_FREQUENCY
from ..highalt import lacate
from ..comparison import Comparison, register

__all__ = ["table_1_derived", "table_2_modes"]


@register("R4", "1")
def table_1_derived() -> list[Comparison]:
    """R4 Table 1: the properties R4 derived from the others (D, m0*, I11*, K(0))."""
    s = lacate()
    pub = lambda row: published.value("R4", "1", row, "us")  # noqa: E731
    omega_2 = s.modes(1).frequencies[1]
    rows = [
        Comparison("R4", "1", "D = (6 V_b/π)^(1/3)", pub("D"), s.equivalent_diameter(), "ft",
                   0.005),
        Comparison("R4", "1", "m0* = ρ_a V_b / 2 (sphere)", pub("m0_star"), s.apparent_mass(0.5),
                   "slug", 0.005),
        Comparison("R4", "1", "I11* from eq. 9 at the balloon pendulation frequency",
                   pub("I11_star"), s.apparent_spin_inertia(omega_2), "slug·ft²", 0.01),
        Comparison("R4", "1", "K(0) from eq. 6, γ = 5/3 (helium)", pub("K0"),
                   s.buoyancy_spring(), "lb/ft", 0.40, K0_HELIUM),
        Comparison("R4", "1", "K(0) from eq. 6, γ = 1.4", pub("K0"),
                   s.replace(gamma_h=1.4).buoyancy_spring(), "lb/ft", 0.05, K0_AIR),
    ]
    return rows


@register("R4", "2")
def table_2_modes() -> list[Comparison]:
    """R4 Table 2: natural frequencies, periods and eigenvectors of the pendulation plane."""
    res = lacate().modal_analysis(1)
    rows = []
    for r in published.table("R4", "2").itertuples():
        mode = int(r.row)
        if r.column == "frequency":
            computed = res.loc[mode, "frequency_rad_s"]
            # two decimals printed: 0.14 stands for 0.135 .. 0.145 (± 3.6 %)
            tol, why = (0.036, MODE_2_FREQUENCY) if mode == 2 else (0.01, "")
            unit = "rad/s"
        elif r.column == "period":
            computed, tol, why, unit = res.loc[mode, "period_s"], 0.01, "", "s"
        else:
            coord = {"x_u": "x_u1", "x_theta1": "x_theta1_1", "x_theta2": "x_theta1_2",
                     "x_theta3": "x_theta1_3"}[r.column]
            computed, tol, why, unit = res.loc[mode, coord], 0.05, "", r.unit
        rows.append(Comparison("R4", "2", f"mode {mode} {r.column}", r.value, float(computed),
                               unit, tol, why))
    return rows
