"""Static aerodynamic coefficients and loads of the R1 balloons (R1 §II.5, Table XII).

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

The trim angles these coefficients are evaluated at come from :mod:`tbal.aero.trim`.
Every result that relies on an extrapolated trim or coefficient says so
(:func:`extrapolation_notes`, ``AeroLoads.extrapolated``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from .. import r1_inputs
from ..balloon.shapes import get as get_shape
from ..validation import check_array, scalar_or_array
from .trim import (CONDITIONS, design_ias_knots, design_wind_knots, dynamic_pressure,
                   trim_angle_deg, trim_model)

__all__ = [
    "ALPHA_ENVELOPE_DEG",
    "extrapolation_notes",
    "CoefficientFit",
    "AeroLoads",
    "coefficient_points",
    "fit",
    "coefficients",
    "loads",
]

#: angles of attack (deg) over which the coefficient fits are used, extrapolated
#: beyond their data (small-angle lift line, drag parabola).
ALPHA_ENVELOPE_DEG: tuple[float, float] = (0.0, 25.0)
#: which shape's coefficients stand in where R1 gives none.
_COEFF_SOURCE = {"vee": "vee", "bj": "bj", "gac1649_thin": "gac1649_thin", "gac1649_thick": "bj"}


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
    ias = np.atleast_1d(design_ias_knots(altitude_ft, condition, wind_knots))
    tol = 1e-9 * m.ias_max_knots
    out = ias[(ias < m.ias_min_knots - tol) | (ias > m.ias_max_knots + tol)]
    if alpha_deg is None:
        if out.size:
            held = ""
            if m.alpha_inf_bounded and float(out.max()) > m.ias_max_knots + tol:
                held = (f"; above {m.ias_max_knots:.4g} knots with its high-speed trim held at "
                        f"0° (the two Table VI trims fit {m.alpha_inf_deg:.3g}°)")
            notes.append(
                f"trim angle extrapolated by the moment-balance model: indicated airspeed "
                f"{_span(out)} knots outside R1 Table VI's {m.ias_min_knots:.4g} to "
                f"{m.ias_max_knots:.4g} knots ({m.shape} trims){held}")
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
