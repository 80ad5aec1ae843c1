"""Trim angles of the R1 balloons against indicated airspeed (R1 §II.3, Table VI, Fig. 24).

The trim angle is a function of the indicated (sea-level equivalent)
airspeed alone (R1 Fig. 24), interpolated linearly in the Table VI points.

Beyond the Table VI points (below 10 knots IAS or above 51 knots for the BJ,
outside 35-45.6 knots for the Vee) the trim comes from a pitching-moment
balance about the confluence point, linearised in α (the static trim of a
tethered aerostat, Rajani, Pant & Sudhakar 2010, *J. Aircraft* 47(5); the
same balance :func:`tbal.tethered.estimates.confluence_for_trim` solves): a
static restoring moment ``K (α − α₀)`` against an aerodynamic moment
``q C (α∞ − α)`` gives

    (T1)   α(V) = (α₀ V_c² + α∞ V²) / (V² + V_c²),

with ``V`` the indicated airspeed (q ∝ V²), ``V_c² ∝ K / C``, α₀ the calm-air
trim and α∞ the trim where the aerodynamic moment dominates.  Its three
constants are a least-squares fit to the BJ's ten trims (residuals below
0.12°); the Vee's two trims fix its α₀ and α∞ with the BJ's ``V_c``.  Below
the first tabulated point (T1) is shifted to pass through it.  Above the last
one (T1) is used with α∞ no lower than 0°, so that a balloon flying nose-up
on its lift never trims nose-down however strong the wind: the BJ's α∞
(16.7°) is kept and (T1) shifted to the last point; the Vee's two trims give
α∞ = −8.7° (its trim falls from 9.9° to 5.7° between them, faster than the
1/V² that any balance (T1) with α∞ ≥ 0 allows), so above 45.6 knots its trim
follows (T1) with α∞ = 0 and α₀ set by the last point,
``α = α_last (V_last² + V_c²) / (V² + V_c²)``: positive, falling towards 0°,
continuous at the table's edge (:meth:`TrimModel.above_table_deg`).  R1
ascribes the Vee's falling trim to the bungee links of its aft suspension
(§II.3), which no rigid-body balance models: the Vee built from its geometry
(:mod:`tbal.tethered.r1_geometry`) trims *higher* in a stronger wind, so it
is no model of R1's Vee beyond the table either, and every Vee trim outside
Table VI remains an estimate.  Inside the table the trim is the table's,
unchanged.  The coefficient lines and parabola are likewise used beyond
their fitted angles, inside :data:`ALPHA_ENVELOPE_DEG`.  Every result that
relies on either extrapolation says so (:func:`extrapolation_notes`,
``AeroLoads.extrapolated``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from .. import atmosphere, r1_inputs, wind
from ..balloon.shapes import get as get_shape
from ..units import KNOT_FPS
from ..validation import check_array, scalar_or_array

__all__ = [
    "CONDITIONS",
    "TrimModel",
    "trim_model",
    "dynamic_pressure",
    "design_wind_knots",
    "design_ias_knots",
    "trim_points",
    "trim_angle_deg",
]

#: wind conditions of R1: survival = 1.3 x operational.
CONDITIONS: tuple[str, ...] = ("survival", "operational")

#: which shape's trim curve stands in where R1 gives none.
_TRIM_SOURCE = {"vee": "vee", "bj": "bj", "gac1649_thin": "bj", "gac1649_thick": "bj"}


def _condition(condition: str) -> str:
    if condition not in CONDITIONS:
        raise ValueError(f"condition must be one of {', '.join(CONDITIONS)}; got {condition!r}")
    return condition


def design_wind_knots(altitude_ft: ArrayLike, condition: str = "survival") -> float | np.ndarray:
    """Design wind speed at altitude (R1 §I profile), knots.

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude, ft.
    condition : {"survival", "operational"}
        Wind condition.

    Returns
    -------
    float or ndarray
        Wind speed, knots.
    """
    if _condition(condition) == "survival":
        return wind.survival_wind_knots(altitude_ft)
    return wind.operational_wind_knots(altitude_ft)


def dynamic_pressure(altitude_ft: ArrayLike, wind_knots: ArrayLike) -> float | np.ndarray:
    """Dynamic pressure ``q = ½ ρ V²`` of a wind at altitude.

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude, ft (1962 U.S. Standard Atmosphere density).
    wind_knots : float or array_like
        True wind speed, knots, ≥ 0.

    Returns
    -------
    float or ndarray
        Dynamic pressure, lb/ft².
    """
    v = check_array(wind_knots, "wind_knots", 0.0, np.inf, unit="knots") * KNOT_FPS
    rho = np.asarray(atmosphere.density(altitude_ft), dtype=float)
    q = 0.5 * rho * v * v
    return scalar_or_array(q, np.broadcast_arrays(q, np.asarray(altitude_ft, float))[0])


@lru_cache(maxsize=None)
def _trim_table(source: str) -> pd.DataFrame:
    rows = []
    for r in r1_inputs.trim_angles(source).itertuples():
        h, cond = float(r.altitude_ft), str(r.condition)
        ias = float(atmosphere.indicated_airspeed(design_wind_knots(h, cond), h))
        rows.append((h, cond, ias, float(r.alpha_deg)))
    df = pd.DataFrame(rows, columns=["altitude_ft", "condition", "ias_knots", "alpha_deg"])
    return df.sort_values("ias_knots", ignore_index=True)


def trim_points(shape: str) -> pd.DataFrame:
    """Trim angle against indicated airspeed, from R1 Table VI.

    Parameters
    ----------
    shape : str
        Shape name; the GAC No. 1649 shapes use the BJ's points (R1 gives none).

    Returns
    -------
    pandas.DataFrame
        Columns ``altitude_ft, condition, ias_knots, alpha_deg``, by increasing IAS.
    """
    return _trim_table(_TRIM_SOURCE[get_shape(shape).name]).copy()


@dataclass(frozen=True)
class TrimModel:
    """Pitching-moment-balance trim ``α(V) = (α₀ V_c² + α∞ V²) / (V² + V_c²)`` of one shape.

    Attributes
    ----------
    shape : str
        Shape whose Table VI trims the model was fitted to.
    alpha0_deg, alpha_inf_deg : float
        Trim in calm air and at very high airspeed, deg.
    v_c_knots : float
        Indicated airspeed where the aerodynamic moment equals the static one, knots.
    ias_min_knots, ias_max_knots : float
        Range of the tabulated trims, knots (inside it the table is interpolated).
    """

    shape: str
    alpha0_deg: float
    alpha_inf_deg: float
    v_c_knots: float
    ias_min_knots: float
    ias_max_knots: float

    @property
    def alpha_inf_bounded(self) -> bool:
        """True when the fitted α∞ is negative, so above the table α∞ is held at 0° (the Vee)."""
        return self.alpha_inf_deg < 0.0

    def above_table_deg(self, ias_knots: ArrayLike, alpha_last_deg: float) -> np.ndarray:
        """The trim above the last tabulated airspeed: (T1) with α∞ ≥ 0, through the last point.

        With the fitted α∞ ≥ 0, (T1) shifted by the last point's residual; with
        a negative fitted α∞ (the Vee), (T1) with α∞ = 0 and α₀ fixed by the last
        point, ``α_last (V_last² + V_c²) / (V² + V_c²)``, which lies in
        (0, α_last] for every V ≥ V_last.

        Parameters
        ----------
        ias_knots : float or array_like
            Indicated airspeed, knots (≥ :attr:`ias_max_knots`).
        alpha_last_deg : float
            Trim at :attr:`ias_max_knots` (the last Table VI point), deg.

        Returns
        -------
        ndarray
            Trim angle, deg.
        """
        if not self.alpha_inf_bounded:
            return self.model_deg(ias_knots) + (alpha_last_deg - self.model_deg(self.ias_max_knots))
        v2 = np.asarray(ias_knots, dtype=float) ** 2
        c2 = self.v_c_knots**2
        return alpha_last_deg * (self.ias_max_knots**2 + c2) / (v2 + c2)

    def model_deg(self, ias_knots: ArrayLike) -> np.ndarray:
        """The moment-balance trim at an indicated airspeed (not anchored to the table).

        Parameters
        ----------
        ias_knots : float or array_like
            Indicated airspeed, knots (≥ 0).

        Returns
        -------
        ndarray
            Trim angle, deg.
        """
        v2 = np.asarray(ias_knots, dtype=float) ** 2
        c2 = self.v_c_knots**2
        return (self.alpha0_deg * c2 + self.alpha_inf_deg * v2) / (v2 + c2)


def _model_columns(v: np.ndarray, v_c: float) -> np.ndarray:
    c2 = v_c * v_c
    return np.column_stack([c2 / (v * v + c2), v * v / (v * v + c2)])


@lru_cache(maxsize=None)
def _trim_model(source: str) -> TrimModel:
    bj = _trim_table("bj")
    vb, ab = bj["ias_knots"].to_numpy(), bj["alpha_deg"].to_numpy()
    # V_c from the BJ's ten trims: for each V_c, α₀ and α∞ are linear least squares
    def sse(v_c: float) -> float:
        x = _model_columns(vb, v_c)
        coef = np.linalg.lstsq(x, ab, rcond=None)[0]
        return float(np.sum((x @ coef - ab) ** 2))

    grid = np.linspace(5.0, 120.0, 231)
    j = int(np.argmin([sse(g) for g in grid]))
    from scipy.optimize import minimize_scalar
    v_c = float(minimize_scalar(sse, bounds=(grid[max(j - 1, 0)], grid[min(j + 1, 230)]),
                                method="bounded", options={"xatol": 1e-8}).x)
    pts = _trim_table(source)
    v, a = pts["ias_knots"].to_numpy(), pts["alpha_deg"].to_numpy()
    a0, ainf = np.linalg.lstsq(_model_columns(v, v_c), a, rcond=None)[0]
    return TrimModel(source, float(a0), float(ainf), v_c, float(v.min()), float(v.max()))


def trim_model(shape: str) -> TrimModel:
    """The moment-balance trim model used beyond a shape's Table VI points.

    Parameters
    ----------
    shape : str
        Shape name (the GAC No. 1649 shapes use the BJ's model).

    Returns
    -------
    TrimModel
    """
    return _trim_model(_TRIM_SOURCE[get_shape(shape).name])


def design_ias_knots(altitude_ft: ArrayLike, condition: str = "survival",
                     wind_knots: ArrayLike | None = None) -> np.ndarray:
    """Indicated (sea-level equivalent) airspeed of a wind at altitude, knots.

    Parameters
    ----------
    altitude_ft : float or array_like
        Altitude, ft.
    condition : {"survival", "operational"}
        R1 design wind condition (ignored when ``wind_knots`` is given).
    wind_knots : float or array_like, optional
        True wind speed, knots, ≥ 0; default the R1 design wind.

    Returns
    -------
    ndarray
        Indicated airspeed, knots.
    """
    v = design_wind_knots(altitude_ft, condition) if wind_knots is None else check_array(
        wind_knots, "wind_knots", 0.0, np.inf, unit="knots")
    return np.asarray(atmosphere.indicated_airspeed(v, altitude_ft), dtype=float)


def trim_angle_deg(
    shape: str, altitude_ft: ArrayLike, condition: str = "survival", wind_knots: ArrayLike | None = None
) -> float | np.ndarray:
    """Equilibrium angle of attack at a design wind (R1 Table VI / Fig. 24).

    Inside the tabulated indicated airspeeds the Table VI points are
    interpolated linearly; beyond them the moment-balance law (T1) of
    :func:`trim_model` (Rajani, Pant & Sudhakar 2010, linearised; module
    notes) is used, continuous at the table's edges: below the table shifted
    to the first point, above it with α∞ ≥ 0 through the last point
    (:meth:`TrimModel.above_table_deg`), so the trim stays positive at any
    airspeed.  Either is an estimate, flagged by :func:`extrapolation_notes`.

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float or array_like
        Altitude, ft.
    condition : {"survival", "operational"}
        Wind condition (ignored when ``wind_knots`` is given).
    wind_knots : float or array_like, optional
        True wind speed, knots (≥ 0); default the R1 design wind of ``condition``.

    Returns
    -------
    float or ndarray
        Trim angle of attack, deg.
    """
    name = _TRIM_SOURCE[get_shape(shape).name]
    pts = _trim_table(name)
    ias = design_ias_knots(altitude_ft, condition, wind_knots)
    m = _trim_model(name)
    xs, ys = pts["ias_knots"].to_numpy(), pts["alpha_deg"].to_numpy()
    alpha = np.interp(ias, xs, ys)
    lo_fix = ys[0] - m.model_deg(xs[0])
    alpha = np.where(ias < xs[0], m.model_deg(ias) + lo_fix, alpha)
    alpha = np.where(ias > xs[-1], m.above_table_deg(ias, float(ys[-1])), alpha)
    return scalar_or_array(alpha, ias)


