"""A synthetic R2 tow campaign: forward model, scatter, reduction and refit (eqs 24-26, Fig. 15), SI.

R2 prints no tow data, only the fitted curves of Fig. 15.  This module plays
the experiment forwards from a :class:`~tbal.langley.towfit.TowPolynomials`:
for each angle and speed the curves' forces are turned into truck-end
measurements (:func:`~tbal.langley.towtest.synthesize_tow_point`), scattered
(:class:`TowScatter`; each angle also gets a buoyancy error common to its
runs, R2's temperature drift) and reduced as R2 did
(:func:`~tbal.langley.towtest.reduce_tow_point`).  The per-angle straight
lines in dynamic pressure and the polynomial refit close the loop.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd

from ..validation import check_array, check_positive
from .towfit import TowPolynomials, coefficient_from_dynamic_pressure, fit_powers
from .towtest import TowGeometry, TowMeasurement, reduce_tow_point, synthesize_tow_point

__all__ = ["TowScatter", "synthetic_tow_campaign", "per_angle_coefficients", "refit_polynomials"]


@dataclass(frozen=True)
class TowScatter:
    """1-σ scatter of the synthetic tow measurements (normal, independent).

    Parameters
    ----------
    tension : float
        Relative scatter of each measured lower-end tension.
    angle_rad : float
        Absolute scatter of each measured lower-end cable angle, rad.
    buoyancy_n : float
        Buoyancy error common to all runs at one angle of attack, N.
    """

    tension: float = 0.01
    angle_rad: float = float(np.radians(0.2))
    buoyancy_n: float = 4.0


def synthetic_tow_campaign(geom: TowGeometry, poly: TowPolynomials, alpha_rad: ArrayLike,
                           speeds_ms: ArrayLike, air_density_kg_m3: float, scatter: TowScatter = TowScatter(),
                           seed: int = 0) -> pd.DataFrame:
    """Synthesize, scatter and reduce a tow campaign over angles and speeds.

    For each angle the true buoyancy is ``geom.buoyancy_n`` plus a common error;
    the reduction assumes ``geom.buoyancy_n``.  Random draws, in order: one
    buoyancy error per angle, then per speed the two tensions and two angles.

    Parameters
    ----------
    geom : TowGeometry
        Rig and balloon (its buoyancy is the one the reduction assumes).
    poly : TowPolynomials
        The coefficient curves that generate the true forces.
    alpha_rad : array_like
        Balloon angles of attack, rad.
    speeds_ms : array_like
        Tow speeds at every angle, m/s (> 0).
    air_density_kg_m3 : float
        Air density, kg/m³.
    scatter : TowScatter
        Measurement scatter.
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    pandas.DataFrame
        One row per run: ``alpha_set_deg, speed_ms, q_pa, alpha_lb_deg, alpha_t_deg, L_n, D_n, M_n_m,
        dphi1_deg, dphi2_deg`` (reduced values and the angle adjustments made).
    """
    angles = np.atleast_1d(check_array(alpha_rad, "alpha_rad", -0.5 * np.pi, 0.5 * np.pi, unit="rad"))
    speeds = np.atleast_1d(check_positive(speeds_ms, "speeds_ms", "m/s"))
    rho = float(check_positive(air_density_kg_m3, "air_density_kg_m3", "kg/m³"))
    rng = np.random.default_rng(seed)
    rows = []
    for a in angles:
        a = float(a)
        true_geom = replace(geom, buoyancy_n=geom.buoyancy_n + scatter.buoyancy_n * rng.standard_normal())
        for v in speeds:
            v = float(v)
            q = 0.5 * rho * v * v
            f = poly.forces(a, q, geom.reference_area_m2, geom.reference_length_m)
            m = synthesize_tow_point(true_geom, a, *f, v, rho)
            noisy = TowMeasurement(
                m.alpha_lb_rad, m.t1_n * (1 + scatter.tension * rng.standard_normal()),
                m.t2_n * (1 + scatter.tension * rng.standard_normal()),
                m.phi1_rad + scatter.angle_rad * rng.standard_normal(),
                m.phi2_rad + scatter.angle_rad * rng.standard_normal(), v, rho)
            red = reduce_tow_point(geom, noisy)
            rows.append({"alpha_set_deg": float(np.degrees(a)), "speed_ms": v, "q_pa": q,
                         "alpha_lb_deg": np.degrees(m.alpha_lb_rad), "alpha_t_deg": np.degrees(red.alpha_t_rad),
                         "L_n": red.lift_n, "D_n": red.drag_n, "M_n_m": red.moment_n_m,
                         "dphi1_deg": np.degrees(red.dphi1_rad), "dphi2_deg": np.degrees(red.dphi2_rad)})
    return pd.DataFrame(rows)


def per_angle_coefficients(runs: pd.DataFrame, reference_area_m2: float, reference_length_m: float) -> pd.DataFrame:
    """C_L, C_D, C_m per angle from straight lines in dynamic pressure (intercepts absorb buoyancy errors).

    Parameters
    ----------
    runs : pandas.DataFrame
        Output of :func:`synthetic_tow_campaign` (or measured runs with the same columns).
    reference_area_m2 : float
        S, m².
    reference_length_m : float
        c̄, m.

    Returns
    -------
    pandas.DataFrame
        One row per set angle: ``alpha_t_deg`` (mean reduced angle), ``CL, CD, Cm``.
    """
    s = float(check_positive(reference_area_m2, "reference_area_m2", "m²"))
    c = float(check_positive(reference_length_m, "reference_length_m", "m"))
    out = []
    for _, grp in runs.groupby("alpha_set_deg"):
        cl, _ = coefficient_from_dynamic_pressure(grp.q_pa, grp.L_n, s)
        cd, _ = coefficient_from_dynamic_pressure(grp.q_pa, grp.D_n, s)
        cm, _ = coefficient_from_dynamic_pressure(grp.q_pa, grp.M_n_m, s * c)
        out.append({"alpha_t_deg": grp.alpha_t_deg.mean(), "CL": cl, "CD": cd, "Cm": cm})
    return pd.DataFrame(out)


def refit_polynomials(per_angle: pd.DataFrame, alpha0_rad: float) -> TowPolynomials:
    """Refit R2's polynomial forms (C_L odd, C_D even about α₀, C_m linear) to per-angle coefficients.

    Parameters
    ----------
    per_angle : pandas.DataFrame
        Output of :func:`per_angle_coefficients`.
    alpha0_rad : float
        Centre α₀ of the C_L and C_D expansions, rad.

    Returns
    -------
    TowPolynomials
        The refitted curves.
    """
    a = np.radians(per_angle.alpha_t_deg)
    return TowPolynomials(float(alpha0_rad),
                          tuple(fit_powers(a, per_angle.CL, TowPolynomials.CL_POWERS, alpha0_rad)),
                          tuple(fit_powers(a, per_angle.CD, TowPolynomials.CD_POWERS, alpha0_rad)),
                          tuple(fit_powers(a, per_angle.Cm, TowPolynomials.CM_POWERS)))
