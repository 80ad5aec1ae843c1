"""R2 dynamic and lateral stability derivatives (Table IV and the lateral estimates).

Table IV (lifting-surface theory for three effective tail planforms) is
published input data, read with :func:`tbal.langley.cases.table_iv`.  Beside it,
:func:`slender_tail_lift_slope` gives a slender wing–body estimate of the
tail's lift-curve slope (an *estimate*, not R2's method), and
:func:`lateral_derivatives` builds R2's lateral derivatives from the
longitudinal ones as functions of the trim angle α_t.  All derivatives are
based on S = V_b^(2/3) and c̄ of the whole balloon, per radian.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd

from ..validation import check_array, check_positive

__all__ = [
    "tail_arm_ratio",
    "slender_tail_lift_slope",
    "slender_tail_semispan",
    "LongitudinalDerivatives",
    "lateral_derivatives",
]


def tail_arm_ratio(cl_alpha_tail: float, cm_alpha_tail: float) -> float:
    """Tail aerodynamic-centre arm l_T / c̄ implied by the tail's slopes: −C_mα,T / C_Lα,T.

    Parameters
    ----------
    cl_alpha_tail : float
        (C_Lα)_T, 1/rad (> 0).
    cm_alpha_tail : float
        (C_mα)_T about the reference point, 1/rad.

    Returns
    -------
    float
        l_T / c̄ (positive aft of the reference point).
    """
    return float(-cm_alpha_tail / float(check_positive(cl_alpha_tail, "cl_alpha_tail", "1/rad")))


def slender_tail_lift_slope(semispan_m: ArrayLike, body_radius_m: ArrayLike, reference_area_m2: float
) -> float | np.ndarray:
    """Slender wing–body lift slope of the tail (Spreiter), an estimate beside Table IV.

    L / (q α) = 2π s² (1 − r²/s² + r⁴/s⁴) at the station of largest span
    (the vertical fins of a cruciform tail add nothing in slender theory).

    Parameters
    ----------
    semispan_m : float or array_like
        Tail semispan s from the axis to the tip, m.
    body_radius_m : float or array_like
        Body radius r at that station, m (0 ≤ r ≤ s).
    reference_area_m2 : float
        Reference area S, m².

    Returns
    -------
    float or ndarray
        (C_Lα)_T based on S, 1/rad.
    """
    s = check_positive(semispan_m, "semispan_m", "m")
    r = check_array(body_radius_m, "body_radius_m", 0.0, unit="m")
    if np.any(r > s):
        raise ValueError("body_radius_m must not exceed semispan_m")
    ref = float(check_positive(reference_area_m2, "reference_area_m2", "m²"))
    x = (r / s) ** 2
    out = 2.0 * np.pi * s**2 * (1.0 - x + x**2) / ref
    return float(out) if np.ndim(out) == 0 else out


def slender_tail_semispan(cl_alpha_tail: float, body_radius_m: float, reference_area_m2: float) -> float:
    """Tail semispan at which :func:`slender_tail_lift_slope` gives a stated lift slope.

    Solves s⁴ − (r² + C S / 2π) s² + r⁴ = 0 for the root with s ≥ r.

    Parameters
    ----------
    cl_alpha_tail : float
        (C_Lα)_T based on S, 1/rad (> 0).
    body_radius_m : float
        Body radius at the tail's largest span, m.
    reference_area_m2 : float
        Reference area S, m².

    Returns
    -------
    float
        Semispan s, m.
    """
    c = float(check_positive(cl_alpha_tail, "cl_alpha_tail", "1/rad"))
    r = float(check_array(body_radius_m, "body_radius_m", 0.0, unit="m"))
    ref = float(check_positive(reference_area_m2, "reference_area_m2", "m²"))
    k = r * r + c * ref / (2.0 * np.pi)
    return float(np.sqrt(0.5 * (k + np.sqrt(k * k - 4.0 * r**4))))


@dataclass(frozen=True)
class LongitudinalDerivatives:
    """Longitudinal derivatives at α_t = 0 feeding the lateral estimates (per rad).

    Parameters
    ----------
    cl_alpha, cm_alpha : float
        Measured static slopes of the whole balloon at α_t = 0.
    cl_alphadot, cm_alphadot, cl_q, cm_q : float
        Dynamic derivatives (Table IV).
    cl_alpha_tail : float
        (C_Lα)_T of the tail (planform A in R2).
    l_t_over_c : float
        Tail arm l_T / c̄.
    cl_p : float
        Roll damping C_lp (Table IV).
    """

    cl_alpha: float
    cm_alpha: float
    cl_alphadot: float
    cm_alphadot: float
    cl_q: float
    cm_q: float
    cl_alpha_tail: float
    l_t_over_c: float
    cl_p: float


def lateral_derivatives(lon: LongitudinalDerivatives, alpha_t_rad: ArrayLike) -> pd.DataFrame:
    """R2's lateral derivatives from the longitudinal ones, at trim angles α_t.

    C_Yβ = −C_Lα, C_nβ = −C_mα, C_Yβ̇ = −C_Lα̇, C_nβ̇ = −C_mα̇, C_Yr = C_Lq,
    C_nr = C_mq (all at α_t = 0); C_lβ = −C_mα sin α_t,
    C_lr = −C_Yr (l_T/c̄) sin α_t, C_Yp = 2 (C_Lα)_T (l_T/c̄) sin α_t,
    C_np = −(C_Lα)_T (l_T/c̄)² sin 2α_t, C_lβ̇ = 0, C_lp from Table IV.

    Parameters
    ----------
    lon : LongitudinalDerivatives
        Longitudinal inputs.
    alpha_t_rad : float or array_like
        Trim angles of attack, rad.

    Returns
    -------
    pandas.DataFrame
        One row per α_t (index ``alpha_t_deg``), one column per derivative.
    """
    for f in fields(lon):
        check_array(getattr(lon, f.name), f"lon.{f.name}")
    a = np.atleast_1d(check_array(alpha_t_rad, "alpha_t_rad", -0.5 * np.pi, 0.5 * np.pi, unit="rad"))
    one = np.ones_like(a)
    s, lt = np.sin(a), lon.l_t_over_c
    cyr = lon.cl_q
    data = {
        "CY_beta": -lon.cl_alpha * one,
        "Cn_beta": -lon.cm_alpha * one,
        "CY_betadot": -lon.cl_alphadot * one,
        "Cn_betadot": -lon.cm_alphadot * one,
        "CY_r": cyr * one,
        "Cn_r": lon.cm_q * one,
        "Cl_beta": -lon.cm_alpha * s,
        "Cl_betadot": 0.0 * one,
        "Cl_r": -cyr * lt * s,
        "CY_p": 2.0 * lon.cl_alpha_tail * lt * s,
        "Cn_p": -lon.cl_alpha_tail * lt**2 * np.sin(2.0 * a),
        "Cl_p": lon.cl_p * one,
    }
    return pd.DataFrame(data, index=pd.Index(np.degrees(a), name="alpha_t_deg"))
