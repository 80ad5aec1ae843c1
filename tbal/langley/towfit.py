"""R2 tow-test fits: coefficients from dynamic-pressure sweeps and the Fig. 15 polynomials, SI.

Per angle of attack, L, D and M_Y are straight lines in dynamic pressure
(slope = coefficient × S or S c̄, intercept absorbing buoyancy error); across
angles, least squares in powers of (α − α₀): C_L odd, C_D even, C_m linear
(R2 Fig. 15).  R2's printed curves are read by
:func:`tbal.langley.cases.published_polynomials`.
"""

from __future__ import annotations

from typing import Sequence

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd
import scipy.linalg

from ..validation import check_array, check_positive

__all__ = ["coefficient_from_dynamic_pressure", "fit_powers", "TowPolynomials"]


def coefficient_from_dynamic_pressure(dynamic_pressure_pa: ArrayLike, force: ArrayLike, reference: float
) -> tuple[float, float]:
    """Per-angle straight-line fit of a force (or moment) against ρV²/2.

    Parameters
    ----------
    dynamic_pressure_pa : array_like
        ρV²/2 of the runs at one angle of attack, Pa (at least two distinct).
    force : array_like
        L, D (N) or M_Y (N m) of those runs.
    reference : float
        S (m²) for forces or S c̄ (m³) for moments.

    Returns
    -------
    coefficient, intercept : float
        Slope over ``reference`` (the coefficient) and the intercept (N or N m),
        which absorbs a buoyancy error common to the runs.
    """
    q = check_array(dynamic_pressure_pa, "dynamic_pressure_pa", 0.0, unit="Pa").ravel()
    f = check_array(force, "force").ravel()
    if q.size != f.size or np.unique(q).size < 2:
        raise ValueError("need at least two distinct dynamic pressures, matching force in length")
    ref = float(check_positive(reference, "reference"))
    sol, *_ = scipy.linalg.lstsq(np.column_stack([q, np.ones_like(q)]), f)
    return float(sol[0] / ref), float(sol[1])


def fit_powers(alpha_rad: ArrayLike, values: ArrayLike, powers: Sequence[int], alpha0_rad: float = 0.0,
               weights: ArrayLike | None = None) -> np.ndarray:
    """Weighted least squares of values against Σ c_k (α − α₀)^p_k.

    Parameters
    ----------
    alpha_rad : array_like
        Angles of attack, rad.
    values : array_like
        Coefficients measured at those angles.
    powers : sequence of int
        Powers kept (odd for C_L, even for C_D, (0, 1) for C_m).
    alpha0_rad : float
        Centre α₀ of the expansion, rad.
    weights : array_like, optional
        Relative weights (default equal).

    Returns
    -------
    ndarray
        The coefficients c_k, in the order of ``powers``.
    """
    a = check_array(alpha_rad, "alpha_rad").ravel() - alpha0_rad
    y = check_array(values, "values").ravel()
    p = [int(k) for k in powers]
    if a.size != y.size or a.size < len(p):
        raise ValueError(f"need at least {len(p)} points for {len(p)} powers, matching in length")
    w = np.ones_like(a) if weights is None else check_array(weights, "weights", 0.0, lo_open=True).ravel()
    sw = np.sqrt(w)
    sol, *_ = scipy.linalg.lstsq(np.column_stack([a**k for k in p]) * sw[:, None], y * sw)
    return sol


@dataclass(frozen=True)
class TowPolynomials:
    """R2's least-squares curves of Fig. 15.

    Parameters
    ----------
    alpha0_rad : float
        Angle of zero lift and minimum drag, rad.
    cl : tuple of float
        C_L coefficients of (α − α₀), (α − α₀)³, (α − α₀)⁵.
    cd : tuple of float
        C_D coefficients of 1 and (α − α₀)⁶.
    cm : tuple of float
        C_m coefficients of 1 and α (about the reference point, not α − α₀).
    """

    alpha0_rad: float
    cl: tuple[float, float, float]
    cd: tuple[float, float]
    cm: tuple[float, float]

    CL_POWERS = (1, 3, 5)
    CD_POWERS = (0, 6)
    CM_POWERS = (0, 1)

    def _eval(self, alpha, coef, powers, centre, deriv=False):
        x = np.asarray(alpha, dtype=float) - centre
        if deriv:
            out = sum(c * k * x ** (k - 1) for c, k in zip(coef, powers) if k > 0)
        else:
            out = sum(c * x**k for c, k in zip(coef, powers))
        out = out + 0.0 * x
        return float(out) if np.ndim(out) == 0 else out

    def lift_coefficient(self, alpha_rad: ArrayLike) -> float | np.ndarray:
        """Lift coefficient C_L(α_t).

        Parameters
        ----------
        alpha_rad : float or array_like
            Angle of attack, rad.

        Returns
        -------
        float or ndarray
            C_L.
        """
        return self._eval(alpha_rad, self.cl, self.CL_POWERS, self.alpha0_rad)

    def drag_coefficient(self, alpha_rad: ArrayLike) -> float | np.ndarray:
        """Drag coefficient C_D(α_t).

        Parameters
        ----------
        alpha_rad : float or array_like
            Angle of attack, rad.

        Returns
        -------
        float or ndarray
            C_D.
        """
        return self._eval(alpha_rad, self.cd, self.CD_POWERS, self.alpha0_rad)

    def moment_coefficient(self, alpha_rad: ArrayLike) -> float | np.ndarray:
        """Pitching-moment coefficient C_m(α_t) about the reference point.

        Parameters
        ----------
        alpha_rad : float or array_like
            Angle of attack, rad.

        Returns
        -------
        float or ndarray
            C_m.
        """
        return self._eval(alpha_rad, self.cm, self.CM_POWERS, 0.0)

    def slopes(self, alpha_rad: ArrayLike) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
        """Derivatives C_Lα, C_Dα, C_mα (per rad).

        Parameters
        ----------
        alpha_rad : float or array_like
            Angle of attack, rad.

        Returns
        -------
        cl_alpha, cd_alpha, cm_alpha : float or ndarray
            Slopes, 1/rad.
        """
        return (self._eval(alpha_rad, self.cl, self.CL_POWERS, self.alpha0_rad, True),
                self._eval(alpha_rad, self.cd, self.CD_POWERS, self.alpha0_rad, True),
                self._eval(alpha_rad, self.cm, self.CM_POWERS, 0.0, True))

    def forces(self, alpha_rad: ArrayLike, dynamic_pressure_pa: ArrayLike, reference_area_m2: float,
               reference_length_m: float) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
        """Lift, drag and pitching moment the curves give at an angle and dynamic pressure.

        Parameters
        ----------
        alpha_rad : float or array_like
            Angle of attack, rad.
        dynamic_pressure_pa : float or array_like
            ρV²/2, Pa.
        reference_area_m2 : float
            S, m².
        reference_length_m : float
            c̄, m.

        Returns
        -------
        lift_n, drag_n, moment_n_m : float or ndarray
            C_L q S, C_D q S (N) and C_m q S c̄ (N m).
        """
        q = check_array(dynamic_pressure_pa, "dynamic_pressure_pa", 0.0, unit="Pa")
        q = float(q) if np.ndim(q) == 0 else q
        s = float(check_positive(reference_area_m2, "reference_area_m2", "m²"))
        c = float(check_positive(reference_length_m, "reference_length_m", "m"))
        return (self.lift_coefficient(alpha_rad) * q * s, self.drag_coefficient(alpha_rad) * q * s,
                self.moment_coefficient(alpha_rad) * q * s * c)

    def to_frame(self, alpha_deg: ArrayLike) -> pd.DataFrame:
        """C_L, C_D, C_m and their slopes on a grid of angles.

        Parameters
        ----------
        alpha_deg : array_like
            Angles of attack, degrees.

        Returns
        -------
        pandas.DataFrame
            Index ``alpha_deg``; columns ``CL, CD, Cm, CL_alpha, CD_alpha, Cm_alpha``.
        """
        a = np.radians(np.atleast_1d(np.asarray(alpha_deg, dtype=float)))
        s = self.slopes(a)
        return pd.DataFrame({"CL": self.lift_coefficient(a), "CD": self.drag_coefficient(a),
                             "Cm": self.moment_coefficient(a), "CL_alpha": s[0], "CD_alpha": s[1], "Cm_alpha": s[2]},
                            index=pd.Index(np.degrees(a), name="alpha_deg"))
