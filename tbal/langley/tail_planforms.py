"""R2 Table IV: tail-fin derivatives of the three effective planforms A, B and C (Fig. 11).

R2 treats the four delta fins on the conical stern in three ways (its Fig. 11):

* **A** — the cone surface is a reflection plane and the stream runs along it:
  each fin, with its mirror image in the cone, is a wing of its own, whose
  root chord is the cone generator from the fin's root leading edge to the stern;
* **B** — the fins plus the cone's planform aft of the station where the fins'
  leading edges meet the hull (an unswept inner leading edge across the body);
* **C** — the fins' leading edges produced to the centre line: one delta wing.

Each planform is solved with the vortex lattice of
:mod:`tbal.langley.lifting_surface` for the modes R2 used (plunge, pitch,
roll), and the derivatives are formed as R2 defines them: tail-fin
contributions based on the balloon's S = V_b^(2/3) and c̄, moments about the
reference point, rates made non-dimensional by c̄/2V, per radian.  Lift comes
from the horizontal pair of fins only (the vertical ones carry none at α); roll
damping counts all four fins (planforms B and C as two crossed flat wings,
without their mutual interference).  The α̇ derivatives are quasi-steady
(apparent-mass) terms, without the wake lag of R2's oscillatory theory.

R2 prints no fin dimensions and does not place its reference point: the fin's
root leading-edge station, its tip semispan at the stern and the reference
point are inputs (:class:`FinGeometry`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..validation import check_positive, check_range
from .inertia import check_hull
from .lifting_surface import Lattice, build_lattice, solve_upwash

__all__ = ["FinGeometry", "TailDerivatives", "PLANFORMS", "planform_derivatives", "table_iv_derivatives",
           "fit_fin_geometry", "planform_outline"]

#: R2's three planform treatments (Fig. 11).
PLANFORMS: tuple[str, ...] = ("A", "B", "C")


@dataclass(frozen=True)
class FinGeometry:
    """Delta fins on the hull's stern and the moment reference point, m from the nose.

    Parameters
    ----------
    root_leading_edge_m : float
        Station of the fins' root leading edge on the hull.
    tip_semispan_m : float
        Fin tip distance from the axis, at the trailing edge (the hull's last station).
    reference_point_m : float
        Station of the moment reference point on the axis.
    """

    root_leading_edge_m: float
    tip_semispan_m: float
    reference_point_m: float


@dataclass(frozen=True)
class TailDerivatives:
    """Tail-fin contributions of one planform (R2 Table IV rows), per rad.

    Parameters
    ----------
    cl_alpha, cl_alphadot, cl_q, cm_alpha, cm_alphadot, cm_q, cl_p : float
        (C_Lα)_T, C_Lα̇, C_Lq, (C_mα)_T, C_mα̇, C_mq, C_lp (based on the balloon's S and c̄).
    planform_area_m2 : float
        Area of the planform's lifting wing (two fins, or the fins and body), m².
    """

    cl_alpha: float
    cl_alphadot: float
    cl_q: float
    cm_alpha: float
    cm_alphadot: float
    cm_q: float
    cl_p: float
    planform_area_m2: float

    def as_series(self) -> pd.Series:
        """The seven derivatives under Table IV's row names."""
        return pd.Series({"CL_alpha_T": self.cl_alpha, "CL_alphadot": self.cl_alphadot, "CL_q": self.cl_q,
                          "Cm_alpha_T": self.cm_alpha, "Cm_alphadot": self.cm_alphadot, "Cm_q": self.cm_q,
                          "Cl_p": self.cl_p})


@dataclass(frozen=True)
class _Surface:
    lat: Lattice
    to_x: object  # (ξ, η) → physical station from the nose, m
    to_r: object  # (ξ, η) → physical distance from the axis, m
    roll_symmetry: int


def _surface(planform: str, x: np.ndarray, r: np.ndarray, fin: FinGeometry, n_chord: int,
             n_span: int) -> _Surface:
    x_te = float(x[-1])
    x_le = float(check_range(fin.root_leading_edge_m, "fin.root_leading_edge_m", x[0], x_te, "m"))
    if x_le >= x_te:
        raise ValueError("fin.root_leading_edge_m must lie ahead of the hull's last station")
    r_le, r_te = float(np.interp(x_le, x, r)), float(r[-1])
    s_t = float(check_range(fin.tip_semispan_m, "fin.tip_semispan_m", r_le * (1 + 1e-9), np.inf, "m"))
    sweep = (x_te - x_le) / (s_t - r_le)  # dx/dη of the fins' leading edge
    if planform in ("B", "C"):
        if planform == "C":
            apex = x_le - r_le * sweep
            lat = build_lattice(lambda e: apex + sweep * e, lambda e: 0 * e + x_te, s_t, n_chord, n_span)
        else:
            lat = build_lattice(lambda e: x_le + sweep * np.maximum(e - r_le, 0.0), lambda e: 0 * e + x_te,
                                s_t, n_chord, n_span, breaks_m=(r_le,))
        return _Surface(lat, lambda xi, eta: xi, lambda xi, eta: eta, -1)
    if planform != "A":
        raise ValueError(f"planform must be one of {PLANFORMS}, got {planform!r}")
    # planform A: fin frame along the cone generator from the root leading edge to the stern
    c_root = float(np.hypot(x_te - x_le, r_le - r_te))
    cos_d, sin_d = (x_te - x_le) / c_root, (r_le - r_te) / c_root
    xi3 = (x_te - x_le) * cos_d - (s_t - r_le) * sin_d
    eta3 = (x_te - x_le) * sin_d + (s_t - r_le) * cos_d
    lat = build_lattice(lambda e: xi3 * e / eta3, lambda e: c_root + (xi3 - c_root) * e / eta3, eta3, n_chord,
                        n_span)
    return _Surface(lat, lambda xi, eta: x_le + xi * cos_d + eta * sin_d,
                    lambda xi, eta: r_le - xi * sin_d + eta * cos_d, 1)


def planform_derivatives(planform: str, stations_m: np.ndarray, radii_m: np.ndarray, fin: FinGeometry,
                         reference_area_m2: float, reference_length_m: float, n_chord: int = 8,
                         n_span: int = 16) -> TailDerivatives:
    """Table IV's seven tail-fin derivatives of one planform by the vortex lattice.

    Parameters
    ----------
    planform : {"A", "B", "C"}
        R2's planform treatment (Fig. 11).
    stations_m, radii_m : array_like
        Hull stations from the nose and radii, m (R2 Table I).
    fin : FinGeometry
        Fin geometry and moment reference point, m.
    reference_area_m2 : float
        S = V_b^(2/3), m² (> 0).
    reference_length_m : float
        c̄, m (> 0).
    n_chord, n_span : int
        Lattice panels per strip and strips per half planform.

    Returns
    -------
    TailDerivatives
        The derivatives, per rad, based on S and c̄.
    """
    x, r = check_hull(stations_m, radii_m)
    s_ref = float(check_positive(reference_area_m2, "reference_area_m2", "m²"))
    c = float(check_positive(reference_length_m, "reference_length_m", "m"))
    xr = float(check_range(fin.reference_point_m, "fin.reference_point_m", x[0], x[-1], "m"))
    srf = _surface(planform, x, r, fin, n_chord, n_span)
    lat = srf.lat
    xc, xb = srf.to_x(lat.xc, lat.yc), srf.to_x(0.5 * (lat.xa + lat.xb), 0.5 * (lat.ya + lat.yb))
    xm = srf.to_x(lat.xm, lat.yc)
    rb = srf.to_r(0.5 * (lat.xa + lat.xb), 0.5 * (lat.ya + lat.yb))
    alpha = solve_upwash(lat, np.ones_like(lat.xc))
    pitch = solve_upwash(lat, xc - xr)
    roll = solve_upwash(lat, srf.to_r(lat.xc, lat.yc), srf.roll_symmetry)
    # two halves of the lifting wing (horizontal fins); roll: all four fins
    l_a, m_a = 2 * alpha.lift.sum(), -2 * np.sum(alpha.lift * (xb - xr))
    l_q, m_q = 2 * pitch.lift.sum(), -2 * np.sum(pitch.lift * (xb - xr))
    phi_a = 2 * np.sum(alpha.phi_jump * lat.area)
    phi_m = -2 * np.sum(alpha.phi_jump * lat.area * (xm - xr))
    m_p = -4 * np.sum(roll.lift * rb)
    q = 0.5 * s_ref  # ½ρV²S with ρ = V = 1
    rate = 2.0 / c  # per (· c̄ / 2V)
    return TailDerivatives(
        cl_alpha=float(l_a / q), cl_alphadot=float(phi_a / q * rate), cl_q=float(l_q / q * rate),
        cm_alpha=float(m_a / (q * c)), cm_alphadot=float(phi_m / (q * c) * rate), cm_q=float(m_q / (q * c) * rate),
        cl_p=float(m_p / (q * c) * rate), planform_area_m2=float(2 * lat.area.sum()))


def table_iv_derivatives(stations_m: np.ndarray, radii_m: np.ndarray, fin: FinGeometry,
                         reference_area_m2: float, reference_length_m: float, n_chord: int = 8,
                         n_span: int = 16) -> pd.DataFrame:
    """All three planforms in R2 Table IV's layout.

    Parameters
    ----------
    stations_m, radii_m : array_like
        Hull stations and radii, m.
    fin : FinGeometry
        Fin geometry and reference point, m.
    reference_area_m2, reference_length_m : float
        S (m²) and c̄ (m).
    n_chord, n_span : int
        Lattice resolution.

    Returns
    -------
    pandas.DataFrame
        Index: Table IV's derivative names; columns ``planform_A`` .. ``planform_C``.
    """
    cols = {f"planform_{p}": planform_derivatives(p, stations_m, radii_m, fin, reference_area_m2,
                                                  reference_length_m, n_chord, n_span).as_series()
            for p in PLANFORMS}
    return pd.DataFrame(cols)


def fit_fin_geometry(stations_m: np.ndarray, radii_m: np.ndarray, reference_area_m2: float,
                     reference_length_m: float, cl_alpha: float, cm_alpha: float, cl_q: float,
                     planform: str = "C", start: FinGeometry = FinGeometry(5.0, 1.3, 4.5)) -> FinGeometry:
    """Fin geometry and reference point that give one planform's (C_Lα)_T, (C_mα)_T and C_Lq.

    Three numbers fix the three unknowns R2 does not print: the lift slope sets the
    fins' size, the pitch-rate lift their arm, and the moment slope the reference point.

    Parameters
    ----------
    stations_m, radii_m : array_like
        Hull stations and radii, m.
    reference_area_m2, reference_length_m : float
        S (m²) and c̄ (m).
    cl_alpha, cm_alpha, cl_q : float
        Target (C_Lα)_T (> 0), (C_mα)_T (< 0) and C_Lq (> 0), per rad.
    planform : {"A", "B", "C"}
        The planform the targets belong to.
    start : FinGeometry
        Starting guess, m.

    Returns
    -------
    FinGeometry
        The fitted root leading edge, tip semispan and reference point, m.
    """
    from scipy.optimize import least_squares

    targets = np.array([float(check_positive(cl_alpha, "cl_alpha", "1/rad")),
                        -float(check_positive(-cm_alpha, "-cm_alpha", "1/rad")),
                        float(check_positive(cl_q, "cl_q", "1/rad"))])
    x, r = check_hull(stations_m, radii_m)

    def residual(p):
        d = planform_derivatives(planform, x, r, FinGeometry(*p), reference_area_m2, reference_length_m)
        return np.array([d.cl_alpha, d.cm_alpha, d.cl_q]) / targets - 1.0

    lo = [float(x[0]) + 0.05 * float(x[-1] - x[0]), float(np.max(r)) * 0.5, float(x[0])]
    hi = [float(x[-1]) * 0.95, 3.0 * float(np.max(r)) + 1.0, float(x[-1])]
    sol = least_squares(residual, [start.root_leading_edge_m, start.tip_semispan_m, start.reference_point_m],
                        bounds=(lo, hi), xtol=1e-12, ftol=1e-12)
    if np.max(np.abs(sol.fun)) > 1e-6:
        raise ValueError("no fin geometry reproduces the three targets (largest residual "
                         f"{np.max(np.abs(sol.fun)):.2e}); check cl_alpha, cm_alpha and cl_q")
    return FinGeometry(*map(float, sol.x))


def planform_outline(planform: str, stations_m: np.ndarray, radii_m: np.ndarray,
                     fin: FinGeometry) -> np.ndarray:
    """Outline of one planform in the horizontal plane of the hull (R2 Fig. 11), m.

    Parameters
    ----------
    planform : {"A", "B", "C"}
        R2's planform treatment.
    stations_m, radii_m : array_like
        Hull stations and radii, m.
    fin : FinGeometry
        Fin geometry, m.

    Returns
    -------
    ndarray
        (n, 2) closed polygon of (x from the nose, y from the axis) for the starboard side
        (planform A: the exposed fin on the cone, the lifting surface that is reflected).
    """
    x, r = check_hull(stations_m, radii_m)
    x_le, x_te, s_t = fin.root_leading_edge_m, float(x[-1]), fin.tip_semispan_m
    r_le = float(np.interp(x_le, x, r))
    if planform == "A":
        pts = [(x_le, r_le), (x_te, s_t), (x_te, float(r[-1]))]
    elif planform == "B":
        pts = [(x_le, 0.0), (x_le, r_le), (x_te, s_t), (x_te, 0.0)]
    elif planform == "C":
        apex = x_le - r_le * (x_te - x_le) / (s_t - r_le)
        pts = [(apex, 0.0), (x_te, s_t), (x_te, 0.0)]
    else:
        raise ValueError(f"planform must be one of {PLANFORMS}, got {planform!r}")
    return np.array(pts + pts[:1], dtype=float)
