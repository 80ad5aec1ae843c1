"""Trim angles and static aerodynamic coefficients of the R1 balloons (R1 §II.3, §II.5).

R1 defines the lift and drag coefficients on the hull volume to the two-thirds
power, ``C = F / (q ∀^(2/3))`` (both hulls for the Vee).  Its coefficient
curves (Figs 5-7) are not legible in the text, so the coefficients here are
back-calculated from the survival and operational loads of R1 Table XII at the
trim angles of R1 Table VI (Figure 24's equilibrium pitch angles):

* BJ: six distinct trims (5,000, 10,000 and 20,000 ft, survival and
  operational) give ``C_L(α)`` (least-squares line) and ``C_D(α)``
  (least-squares parabola).
* Vee-Balloon: two trims at 10,000 ft; straight lines through them.
* GAC No. 1649 thin fins: two load cases at 10,000 ft; R1 tabulates no trim
  angles for it, so the BJ's trim curve (a single hull of similar fineness)
  is assumed and straight lines drawn through the two points.
* GAC No. 1649 thick fins: no loads are given; R1 §II.2e states its
  performance is comparable to the BJ's, so the BJ coefficients are used.

The trim angle is a function of the indicated (sea-level equivalent)
airspeed alone (R1 Fig. 24), interpolated linearly in the Table VI points.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from . import atmosphere, r1_inputs, wind
from .shapes import get as get_shape
from .units import KNOT_FPS
from .validation import check_array, scalar_or_array

__all__ = [
    "CONDITIONS",
    "CoefficientFit",
    "AeroLoads",
    "dynamic_pressure",
    "design_wind_knots",
    "trim_points",
    "trim_angle_deg",
    "coefficient_points",
    "fit",
    "coefficients",
    "loads",
]

#: wind conditions of R1: survival = 1.3 x operational.
CONDITIONS: tuple[str, ...] = ("survival", "operational")

#: which shape's trim curve / coefficients stand in where R1 gives none.
_TRIM_SOURCE = {"vee": "vee", "bj": "bj", "gac1649_thin": "bj", "gac1649_thick": "bj"}
_COEFF_SOURCE = {"vee": "vee", "bj": "bj", "gac1649_thin": "gac1649_thin", "gac1649_thick": "bj"}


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


def trim_angle_deg(
    shape: str, altitude_ft: ArrayLike, condition: str = "survival", wind_knots: ArrayLike | None = None
) -> float | np.ndarray:
    """Equilibrium angle of attack at a design wind (R1 Table VI / Fig. 24).

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float or array_like
        Altitude, ft.
    condition : {"survival", "operational"}
        Wind condition (ignored when ``wind_knots`` is given).
    wind_knots : float or array_like, optional
        True wind speed, knots; default the R1 design wind of ``condition``.

    Returns
    -------
    float or ndarray
        Trim angle of attack, deg.

    Raises
    ------
    ValueError
        If the indicated airspeed lies outside the tabulated trim points.
    """
    pts = _trim_table(_TRIM_SOURCE[get_shape(shape).name])
    v = design_wind_knots(altitude_ft, condition) if wind_knots is None else wind_knots
    ias = np.asarray(atmosphere.indicated_airspeed(v, altitude_ft), dtype=float)
    lo, hi = float(pts["ias_knots"].iloc[0]), float(pts["ias_knots"].iloc[-1])
    check_array(ias, "indicated airspeed", lo * (1 - 1e-9), hi * (1 + 1e-9), unit="knots")
    return scalar_or_array(np.interp(ias, pts["ias_knots"], pts["alpha_deg"]), ias)


def coefficient_points() -> pd.DataFrame:
    """Lift and drag coefficients back-calculated from R1 Table XII loads.

    ``C_L = L / (q ∀^(2/3))`` and ``C_D = D / (q ∀^(2/3))`` with ``q`` from
    the R1 design wind and the 1962 atmosphere, ``∀`` the hull volume, at
    the trim angle of :func:`trim_angle_deg`.

    Returns
    -------
    pandas.DataFrame
        Columns ``system, shape, altitude_ft, volume_ft3, condition, alpha_deg,
        q_lb_ft2, lift_lb, drag_lb, cl, cd``.
    """
    rows = []
    for _, r in r1_inputs.table_xii_loads().iterrows():
        system, shape = str(r["system"]), str(r["shape"])
        h = float(r["altitude_ft"])
        vol = float(r["hull_volume_ft3"])
        for cond in CONDITIONS:
            q = float(dynamic_pressure(h, design_wind_knots(h, cond)))
            lift = float(r[f"lift_{cond}_lb"])
            drag = float(r[f"drag_{cond}_lb"])
            a = float(trim_angle_deg(shape, h, cond))
            ref = q * vol ** (2.0 / 3.0)
            rows.append((system, shape, h, vol, cond, a, q, lift, drag, lift / ref, drag / ref))
    return pd.DataFrame(
        rows,
        columns=["system", "shape", "altitude_ft", "volume_ft3", "condition", "alpha_deg",
                 "q_lb_ft2", "lift_lb", "drag_lb", "cl", "cd"],
    )


@dataclass(frozen=True)
class CoefficientFit:
    """Polynomial fits ``C_L(α)``, ``C_D(α)`` valid on a range of angles.

    Parameters
    ----------
    shape : str
        Shape the fit applies to.
    source : str
        Shape whose Table XII loads the fit was made from.
    alpha_min_deg, alpha_max_deg : float
        Range of the data, deg.
    cl_poly, cd_poly : tuple of float
        Polynomial coefficients in α (deg), highest power first (numpy.polyval order).
    alpha_deg, cl, cd : tuple of float
        The fitted points.
    """

    shape: str
    source: str
    alpha_min_deg: float
    alpha_max_deg: float
    cl_poly: tuple[float, ...]
    cd_poly: tuple[float, ...]
    alpha_deg: tuple[float, ...]
    cl: tuple[float, ...]
    cd: tuple[float, ...]

    def _alpha(self, alpha_deg: ArrayLike) -> np.ndarray:
        # the data are printed to 0.1°: allow half a tenth beyond the fitted range
        return check_array(alpha_deg, "alpha_deg", self.alpha_min_deg - 0.05,
                           self.alpha_max_deg + 0.05, unit="deg")

    def lift_coefficient(self, alpha_deg: ArrayLike) -> float | np.ndarray:
        """Lift coefficient on ∀^(2/3) at an angle of attack.

        Parameters
        ----------
        alpha_deg : float or array_like
            Angle of attack, deg, within the data range.

        Returns
        -------
        float or ndarray
            C_L.
        """
        a = self._alpha(alpha_deg)
        return scalar_or_array(np.polyval(self.cl_poly, a), a)

    def drag_coefficient(self, alpha_deg: ArrayLike) -> float | np.ndarray:
        """Drag coefficient on ∀^(2/3) at an angle of attack.

        Parameters
        ----------
        alpha_deg : float or array_like
            Angle of attack, deg, within the data range.

        Returns
        -------
        float or ndarray
            C_D.
        """
        a = self._alpha(alpha_deg)
        return scalar_or_array(np.polyval(self.cd_poly, a), a)


@lru_cache(maxsize=None)
def fit(shape: str) -> CoefficientFit:
    """Fit ``C_L(α)`` and ``C_D(α)`` to the back-calculated coefficients.

    Parameters
    ----------
    shape : str
        Shape name (see the module notes for the shapes without data).

    Returns
    -------
    CoefficientFit
        BJ: line for C_L, parabola for C_D over its six trims; other shapes:
        lines through their two points.
    """
    name = get_shape(shape).name
    src = _COEFF_SOURCE[name]
    pts = coefficient_points()
    pts = pts[pts["shape"] == src].groupby("alpha_deg", as_index=False)[["cl", "cd"]].mean()
    a = pts["alpha_deg"].to_numpy()
    cl = pts["cl"].to_numpy()
    cd = pts["cd"].to_numpy()
    deg_cd = 2 if len(a) > 3 else 1
    return CoefficientFit(
        shape=name,
        source=src,
        alpha_min_deg=float(a.min()),
        alpha_max_deg=float(a.max()),
        cl_poly=tuple(float(c) for c in np.polyfit(a, cl, 1)),
        cd_poly=tuple(float(c) for c in np.polyfit(a, cd, deg_cd)),
        alpha_deg=tuple(float(x) for x in a),
        cl=tuple(float(x) for x in cl),
        cd=tuple(float(x) for x in cd),
    )


def coefficients(shape: str, alpha_deg: ArrayLike) -> tuple[Any, Any]:
    """Lift and drag coefficients of a shape at an angle of attack.

    Parameters
    ----------
    shape : str
        Shape name.
    alpha_deg : float or array_like
        Angle of attack, deg, within the shape's data range.

    Returns
    -------
    tuple
        ``(C_L, C_D)`` on ∀^(2/3).

    Raises
    ------
    ValueError
        If α is outside the coefficient data.
    """
    f = fit(get_shape(shape).name)
    return f.lift_coefficient(alpha_deg), f.drag_coefficient(alpha_deg)


@dataclass(frozen=True)
class AeroLoads:
    """Aerodynamic loads on a balloon at trim.

    Attributes
    ----------
    q_lb_ft2 : float or ndarray
        Dynamic pressure, lb/ft².
    alpha_deg : float or ndarray
        Trim angle of attack, deg.
    cl, cd : float or ndarray
        Lift and drag coefficients on ∀^(2/3).
    lift_lb, drag_lb : float or ndarray
        Aerodynamic lift and drag, lb.
    """

    q_lb_ft2: Any
    alpha_deg: Any
    cl: Any
    cd: Any
    lift_lb: Any
    drag_lb: Any


def loads(
    shape: str,
    volume_ft3: ArrayLike,
    altitude_ft: ArrayLike,
    condition: str = "survival",
    wind_knots: ArrayLike | None = None,
    alpha_deg: ArrayLike | None = None,
) -> AeroLoads:
    """Aerodynamic lift and drag at trim in a design wind.

    Parameters
    ----------
    shape : str
        Shape name.
    volume_ft3 : float or array_like
        Hull volume, ft³ (> 0).
    altitude_ft : float or array_like
        Altitude, ft.
    condition : {"survival", "operational"}
        Design wind (used for defaults).
    wind_knots : float or array_like, optional
        Wind speed, knots; default the R1 design wind of ``condition``.
    alpha_deg : float or array_like, optional
        Angle of attack, deg; default the trim angle at that wind.

    Returns
    -------
    AeroLoads
    """
    vol = check_array(volume_ft3, "volume_ft3", 0.0, np.inf, lo_open=True, unit="ft³")
    v = design_wind_knots(altitude_ft, condition) if wind_knots is None else wind_knots
    a = trim_angle_deg(shape, altitude_ft, condition, wind_knots=v) if alpha_deg is None else alpha_deg
    cl, cd = coefficients(shape, a)
    q = dynamic_pressure(altitude_ft, v)
    ref = np.asarray(q) * vol ** (2.0 / 3.0)
    like = np.broadcast_arrays(ref, np.asarray(cl))[0]
    return AeroLoads(
        q_lb_ft2=q,
        alpha_deg=a,
        cl=cl,
        cd=cd,
        lift_lb=scalar_or_array(np.asarray(cl) * ref, like),
        drag_lb=scalar_or_array(np.asarray(cd) * ref, like),
    )
