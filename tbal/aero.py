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

Beyond the Table VI points (below 10 knots IAS or above 51 knots for the BJ,
outside 35-45.6 knots for the Vee) the trim comes from a pitching-moment
balance: a static restoring moment ``K (α − α₀)`` against an aerodynamic moment
``q C (α∞ − α)`` gives ``α = (α₀ V_c² + α∞ V²) / (V² + V_c²)`` with ``V`` the
indicated airspeed (q ∝ V²) and ``V_c² ∝ K / C``.  Its three constants are a
least-squares fit to the BJ's ten trims (residuals below 0.12°); the Vee's two
trims fix its α₀ and α∞ with the BJ's ``V_c``.  The model is shifted to pass
through the last tabulated point, so the trim is continuous and unchanged
inside the table.  The coefficient lines and parabola are likewise used beyond
their fitted angles, inside :data:`ALPHA_ENVELOPE_DEG`.  Every result that
relies on either extrapolation says so (:func:`extrapolation_notes`,
``AeroLoads.extrapolated``).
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
    "ALPHA_ENVELOPE_DEG",
    "TrimModel",
    "trim_model",
    "extrapolation_notes",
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
#: angles of attack (deg) over which the coefficient fits are used, extrapolated
#: beyond their data (small-angle lift line, drag parabola).
ALPHA_ENVELOPE_DEG: tuple[float, float] = (0.0, 25.0)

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


def _ias(altitude_ft: ArrayLike, condition: str, wind_knots: ArrayLike | None) -> np.ndarray:
    v = design_wind_knots(altitude_ft, condition) if wind_knots is None else check_array(
        wind_knots, "wind_knots", 0.0, np.inf, unit="knots")
    return np.asarray(atmosphere.indicated_airspeed(v, altitude_ft), dtype=float)


def trim_angle_deg(
    shape: str, altitude_ft: ArrayLike, condition: str = "survival", wind_knots: ArrayLike | None = None
) -> float | np.ndarray:
    """Equilibrium angle of attack at a design wind (R1 Table VI / Fig. 24).

    Inside the tabulated indicated airspeeds the Table VI points are
    interpolated linearly; beyond them the moment-balance model of
    :func:`trim_model` is used, shifted to the last tabulated point (flagged
    by :func:`extrapolation_notes`).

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
    ias = _ias(altitude_ft, condition, wind_knots)
    m = _trim_model(name)
    xs, ys = pts["ias_knots"].to_numpy(), pts["alpha_deg"].to_numpy()
    alpha = np.interp(ias, xs, ys)
    lo_fix = ys[0] - m.model_deg(xs[0])
    hi_fix = ys[-1] - m.model_deg(xs[-1])
    alpha = np.where(ias < xs[0], m.model_deg(ias) + lo_fix, alpha)
    alpha = np.where(ias > xs[-1], m.model_deg(ias) + hi_fix, alpha)
    return scalar_or_array(alpha, ias)


def _span(x: np.ndarray) -> str:
    lo, hi = float(np.min(x)), float(np.max(x))
    return f"{lo:.4g}" if np.isclose(lo, hi) else f"{lo:.4g} to {hi:.4g}"


def extrapolation_notes(
    shape: str, altitude_ft: ArrayLike, condition: str = "survival",
    wind_knots: ArrayLike | None = None, alpha_deg: ArrayLike | None = None,
) -> tuple[str, ...]:
    """Why a trim or coefficient at these inputs relies on extrapolation, if it does.

    Parameters
    ----------
    shape : str
        Shape name.
    altitude_ft : float or array_like
        Altitude, ft.
    condition : {"survival", "operational"}
        Wind condition (ignored when ``wind_knots`` is given).
    wind_knots : float or array_like, optional
        True wind speed, knots; default the R1 design wind.
    alpha_deg : float or array_like, optional
        Angle of attack used, deg; default the trim angle.

    Returns
    -------
    tuple of str
        Empty when every value lies inside R1's data; otherwise one sentence
        per model extrapolated (trim beyond Table VI, coefficients beyond the
        back-calculated angles).
    """
    name = get_shape(shape).name
    notes = []
    m = trim_model(name)
    ias = np.atleast_1d(_ias(altitude_ft, condition, wind_knots))
    tol = 1e-9 * m.ias_max_knots
    out = ias[(ias < m.ias_min_knots - tol) | (ias > m.ias_max_knots + tol)]
    if alpha_deg is None:
        if out.size:
            notes.append(
                f"trim angle extrapolated by the moment-balance model: indicated airspeed "
                f"{_span(out)} knots outside R1 Table VI's {m.ias_min_knots:.4g} to "
                f"{m.ias_max_knots:.4g} knots ({m.shape} trims)")
        a = np.atleast_1d(np.asarray(trim_angle_deg(name, altitude_ft, condition, wind_knots)))
    else:
        a = np.atleast_1d(np.asarray(alpha_deg, dtype=float))
    f = fit(name)
    bad = a[(a < f.alpha_min_deg - 0.05) | (a > f.alpha_max_deg + 0.05)]
    if bad.size:
        notes.append(
            f"C_L and C_D extrapolated: angle of attack {_span(bad)} deg outside the "
            f"{f.alpha_min_deg:.4g} to {f.alpha_max_deg:.4g} deg back-calculated from "
            f"R1 Table XII ({f.source} loads)")
    return tuple(notes)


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
        # used beyond the data inside the envelope (extrapolation_notes flags it), never outside
        lo, hi = ALPHA_ENVELOPE_DEG
        a = check_array(alpha_deg, "alpha_deg", -np.inf, np.inf, unit="deg")
        if np.any((a < lo) | (a > hi)):
            bad = float(a[(a < lo) | (a > hi)].ravel()[0])
            raise ValueError(
                f"angle of attack must be in [{lo:g}, {hi:g}] deg, the envelope of the "
                f"{self.shape} coefficient model (R1 data {self.alpha_min_deg:g} to "
                f"{self.alpha_max_deg:g} deg); got {bad:g} deg: the wind is outside "
                f"what the extrapolated trim supports")
        return a

    def lift_coefficient(self, alpha_deg: ArrayLike) -> float | np.ndarray:
        """Lift coefficient on ∀^(2/3) at an angle of attack.

        Parameters
        ----------
        alpha_deg : float or array_like
            Angle of attack, deg, in :data:`ALPHA_ENVELOPE_DEG` (extrapolated
            beyond the data range).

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
            Angle of attack, deg, in :data:`ALPHA_ENVELOPE_DEG` (extrapolated
            beyond the data range).

        Returns
        -------
        float or ndarray
            C_D.
        """
        a = self._alpha(alpha_deg)
        return scalar_or_array(np.polyval(self.cd_poly, a), a)


@lru_cache(maxsize=None)
def fit(shape: str, exclude: tuple[str, ...] = ()) -> CoefficientFit:
    """Fit ``C_L(α)`` and ``C_D(α)`` to the back-calculated coefficients.

    Parameters
    ----------
    shape : str
        Shape name (see the module notes for the shapes without data).
    exclude : tuple of str
        Table XII systems left out (leave-one-system-out folds); default none.

    Returns
    -------
    CoefficientFit
        BJ: line for C_L, parabola for C_D over its six trims; other shapes:
        lines through their two points (C_D a line below four distinct trims).

    Raises
    ------
    ValueError
        If ``exclude`` names an unknown system or leaves fewer than two trims.
    """
    src = _COEFF_SOURCE[name := get_shape(shape).name]
    pts = coefficient_points()
    if set(exclude) - set(pts["system"]):
        raise ValueError(f"exclude must name Table XII systems {tuple(pts['system'].unique())}; got {exclude}")
    pts = pts[(pts["shape"] == src) & ~pts["system"].isin(exclude)]
    pts = pts.groupby("alpha_deg", as_index=False)[["cl", "cd"]].mean()
    if len(pts) < 2:
        raise ValueError(f"exclude={exclude} leaves {len(pts)} {src} trim(s); a fit needs two")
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
        Angle of attack, deg, in :data:`ALPHA_ENVELOPE_DEG` (beyond the
        shape's data the fits are extrapolated: see :func:`extrapolation_notes`).

    Returns
    -------
    tuple
        ``(C_L, C_D)`` on ∀^(2/3).

    Raises
    ------
    ValueError
        If α is outside :data:`ALPHA_ENVELOPE_DEG`.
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
    extrapolation : tuple of str
        Why the trim or coefficients rely on extrapolation beyond R1's data
        (empty when they do not).
    """

    q_lb_ft2: Any
    alpha_deg: Any
    cl: Any
    cd: Any
    lift_lb: Any
    drag_lb: Any
    extrapolation: tuple[str, ...] = ()

    @property
    def extrapolated(self) -> bool:
        """True when the loads rely on the trim or coefficient model beyond R1's data."""
        return bool(self.extrapolation)


def loads(
    shape: str,
    volume_ft3: ArrayLike,
    altitude_ft: ArrayLike,
    condition: str = "survival",
    wind_knots: ArrayLike | None = None,
    alpha_deg: ArrayLike | None = None,
    coefficient_fit: CoefficientFit | None = None,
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
    coefficient_fit : CoefficientFit, optional
        Coefficients; default :func:`fit` of ``shape`` (or a leave-one-out
        fold, ``fit(shape, exclude=...)``).

    Returns
    -------
    AeroLoads
        With ``extrapolation`` naming any model used beyond R1's data.
    """
    vol = check_array(volume_ft3, "volume_ft3", 0.0, np.inf, lo_open=True, unit="ft³")
    v = design_wind_knots(altitude_ft, condition) if wind_knots is None else wind_knots
    a = trim_angle_deg(shape, altitude_ft, condition, wind_knots=v) if alpha_deg is None else alpha_deg
    cl, cd = (coefficients(shape, a) if coefficient_fit is None else
              (coefficient_fit.lift_coefficient(a), coefficient_fit.drag_coefficient(a)))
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
        extrapolation=extrapolation_notes(shape, altitude_ft, condition, v, alpha_deg),
    )
