"""R1 §IV aerodynamic derivatives: tables for the eight R1 systems and the R3 test balloon.

Reproduced numbers: the R3 Table V static derivatives (slopes of its sideslip
table), registered under R3/V, and the R3 Table IV coefficients interpolated at
the run-3 trim, which R3's Table IX printout lists as program inputs, registered
under R3/IV.
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

import numpy as np
import pandas as pd

from .. import atmosphere, derivatives, published
from ..mass import HullProfile
from ..scorecard import Comparison, register
from ..tethered_inputs import printout_wind_profile
from .r1_mass import r3_body, r3_mass_characteristics, table_xii_systems_inputs


def _table(table: str, column: str) -> tuple[np.ndarray, np.ndarray]:
    df = published.table("R3", table)
    df = df[(df["column"] == column) & df["row"].str.match(r"^-?\d+$")]
    x = df["row"].astype(float).to_numpy()
    order = np.argsort(x)
    return x[order], df["value"].to_numpy()[order]


def r3_trim_alpha_deg() -> float:
    """Run-3 trim pitch angle (α = θ), deg (R3 Table IX printout THEO)."""
    return published.value("R3", "IX", "equilibrium", "THEO")


def r3_longitudinal_coefficients(alpha_deg: float | None = None) -> derivatives.LongitudinalCoefficients:
    """R3 Table IV coefficients and slopes at an angle of attack (about the hull-volume centre).

    Parameters
    ----------
    alpha_deg : float, optional
        Angle of attack, deg (−10 to 25); the run-3 trim by default.

    Returns
    -------
    LongitudinalCoefficients
        ``C_L, C_D, C_m`` and their slopes (piecewise linear in Table IV), and the
        dynamic ``C_Lθ̇ = 2.11``, ``C_mθ̇ = −3.21`` per radian.
    """
    a = r3_trim_alpha_deg() if alpha_deg is None else alpha_deg
    vals = {}
    for name in ("CL", "CD", "Cm"):
        vals[name] = derivatives.table_slopes(*_table("IV", name), a)
    return derivatives.LongitudinalCoefficients(
        cl=float(vals["CL"][0]), cd=float(vals["CD"][0]), cm=float(vals["Cm"][0]),
        cl_alpha=float(vals["CL"][1]), cd_alpha=float(vals["CD"][1]), cm_alpha=float(vals["Cm"][1]),
        cl_q=published.value("R3", "IV", "dynamic", "CL_thetadot"),
        cm_q=published.value("R3", "IV", "dynamic", "Cm_thetadot"),
    )


def r3_lateral_coefficients() -> derivatives.LateralCoefficients:
    """R3 Table V coefficients: sideslip slopes at β = 0 and the dynamic coefficients.

    R3 writes the static derivatives on the yaw angle ψ = −β and on ``v/V = β``.

    Returns
    -------
    LateralCoefficients
    """
    s = {name: float(derivatives.table_slopes(*_table("V", name), 0.0)[1]) for name in ("CY", "Cn", "Cl")}

    def dyn(col):
        return published.value("R3", "V", "dynamic", col)

    return derivatives.LateralCoefficients(
        cy_beta=s["CY"], cn_beta=s["Cn"], cl_beta=s["Cl"],
        cy_p=dyn("CY_phidot"), cn_p=dyn("Cn_phidot"), cl_p=dyn("Cl_phidot"),
        cy_r=dyn("CY_psidot"), cn_r=dyn("Cn_psidot"), cl_r=dyn("Cl_psidot"),
    )


def r3_flight_condition() -> derivatives.FlightCondition:
    """Run-3 condition: standard density and printout wind at the trim altitude (R3 Table IX).

    Returns
    -------
    FlightCondition
    """
    h = published.value("R3", "IX", "equilibrium", "ALTITUDE")
    return derivatives.FlightCondition(float(atmosphere.density(h)), float(printout_wind_profile()(h)),
                                       published.value("R3", "I", "envelope", "capacity"))


@lru_cache(maxsize=1)
def r3_derivative_table() -> pd.DataFrame:
    """Dimensional derivatives of the R3 test balloon at the run-3 trim.

    Moments are taken about the hull-volume centre (R3 Tables IV-V) and, in a
    second column, about the dynamic centres with payload (pitch centre for the
    pitch plane, yaw centre for the lateral terms) computed by
    :func:`tbal.reproductions.r1_mass.r3_mass_characteristics`.

    Returns
    -------
    pandas.DataFrame
        Index: derivative; columns ``about_hull_centre``, ``about_dynamic_centre``, ``unit``.
    """
    cond = r3_flight_condition()
    lon = r3_longitudinal_coefficients()
    lat = r3_lateral_coefficients()
    body = r3_body()
    x_cv = HullProfile(body.k_l).integrals(1.0)["x_volume"] * float(body.length_ft)
    mc = r3_mass_characteristics(True)
    a = np.radians(r3_trim_alpha_deg())
    c = cond.length
    cm_d, cma_d = derivatives.transfer_pitching_moment(
        lon.cm, lon.cl, lon.cd, a, x_cv - float(mc.dc_pitch_x), 0.0 - float(mc.dc_pitch_z), c,
        slopes=(lon.cm_alpha, lon.cl_alpha, lon.cd_alpha))
    dx_yaw = x_cv - float(mc.dc_yaw_x)
    lat_d = derivatives.LateralCoefficients(
        cy_beta=lat.cy_beta, cl_beta=lat.cl_beta,
        cn_beta=float(derivatives.transfer_yawing_moment(lat.cn_beta, lat.cy_beta, dx_yaw, c)),
        cy_p=lat.cy_p, cn_p=float(derivatives.transfer_yawing_moment(lat.cn_p, lat.cy_p, dx_yaw, c)),
        cl_p=lat.cl_p, cy_r=lat.cy_r,
        cn_r=float(derivatives.transfer_yawing_moment(lat.cn_r, lat.cy_r, dx_yaw, c)), cl_r=lat.cl_r)
    lon_d = replace(lon, cm=float(cm_d), cm_alpha=float(cma_d))
    a_frame = pd.concat([derivatives.longitudinal_derivatives(cond, lon).to_frame(),
                         derivatives.lateral_derivatives(cond, lat).to_frame()])
    d_frame = pd.concat([derivatives.longitudinal_derivatives(cond, lon_d).to_frame(),
                         derivatives.lateral_derivatives(cond, lat_d).to_frame()])
    out = pd.DataFrame({"about_hull_centre": a_frame["value"], "about_dynamic_centre": d_frame["value"],
                        "unit": a_frame["unit"]})
    out.attrs.update(alpha_deg=r3_trim_alpha_deg(), speed_fps=cond.speed_fps, q_lb_ft2=cond.dynamic_pressure,
                     x_hull_centre=x_cv, dc_pitch_x=float(mc.dc_pitch_x), dc_yaw_x=float(mc.dc_yaw_x))
    return out


@lru_cache(maxsize=1)
def r1_system_derivative_tables() -> pd.DataFrame:
    """Derivative tables of the eight R1 Table XII systems at operational trim.

    Returns
    -------
    pandas.DataFrame
        Index: derivative; one column per system; ``unit`` column last.
    """
    cols = {}
    unit = None
    for key, r in table_xii_systems_inputs().iterrows():
        t = derivatives.trim_derivatives(r["shape"], r.volume_ft3, r.altitude_ft, r.weight_lb)
        cols[key] = t["value"]
        unit = t["unit"]
    out = pd.DataFrame(cols)
    out["unit"] = unit
    return out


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
        rows.append(Comparison("R3", "V", f"static {col}", p, c, "1/rad", 0.005))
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
        rows.append(Comparison("R3", "IV", f"Table IV at the run-3 trim: printout input {col}", p, c, unit, 0.01))
    return rows
