"""R2 tow-test reduction: cable correction, lift, drag and pitching moment (eqs 24-26), SI.

Set-up (R2 Figs 9-10): a load bar on the tow truck, pivoted at angle of attack
α_lb, holds two tow cables whose upper ends are attached to the balloon's load
band.  At the lower ends the tensions T1, T2 and angles φ1, φ2 are measured;
eqs 24-26 need them at the upper ends (T3, T4, φ3, φ4) and the balloon's own
angle α_t.  Each cable is integrated from its lower end to its upper end as a
2-D cable with weight and normal drag in the uniform relative wind (the
balloon is towed in calm air); the lower-end angles are then adjusted by the
smallest amounts (minimum-norm Newton steps) that bring the two upper ends to
their known distance apart, as R2 describes.

Conventions: x points aft (downwind in the truck's frame), z up; cable angles
φ are measured from the vertical, positive when the cable leans aft going up;
α positive nose up; b1, b2, b3 are positive *forward* of the structural
centre of mass, h is the depth of the load band below the centre line; the
pitching moment is about the structural centre of mass (R2 eq. 26).

Fits: per angle of attack, L, D and M_Y are straight lines in dynamic
pressure (slope = coefficient × S or S c̄, intercept absorbing buoyancy
error); across angles, least squares in powers of (α − α₀): C_L odd, C_D
even, C_m linear (R2 Fig. 15).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.linalg
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from .validation import check_array, check_positive, check_range

__all__ = [
    "TowCable",
    "CableEnd",
    "cable_upper_end",
    "cable_lower_end",
    "tow_forces",
    "TowGeometry",
    "TowMeasurement",
    "TowReduction",
    "reduce_tow_point",
    "synthesize_tow_point",
    "coefficient_from_dynamic_pressure",
    "fit_powers",
    "TowPolynomials",
    "published_polynomials",
]


@dataclass(frozen=True)
class TowCable:
    """A tow cable.

    Parameters
    ----------
    length_m : float
        Unstretched length, m.
    diameter_m : float
        Diameter, m.
    weight_n_per_m : float
        Weight per unit length, N/m.
    cd : float
        Normal drag coefficient (cross-flow principle).
    """

    length_m: float
    diameter_m: float
    weight_n_per_m: float
    cd: float = 1.1


@dataclass(frozen=True)
class CableEnd:
    """Cable end state relative to the other end.

    Parameters
    ----------
    dx_m, dz_m : float
        Position relative to the other end (x aft, z up), m.
    tension_n : float
        Tension, N.
    angle_rad : float
        Angle from the vertical (positive leaning aft going up), rad.
    """

    dx_m: float
    dz_m: float
    tension_n: float
    angle_rad: float


def _rhs(cable: TowCable, q_pa: float):
    w, dn = cable.weight_n_per_m, q_pa * cable.diameter_m * cable.cd

    def f(_s, y):
        _, _, t, phi = y
        c, s = np.cos(phi), np.sin(phi)
        return [s, c, w * c, -(dn * c * c + w * s) / t]

    return f


def _integrate(cable: TowCable, q_pa: float, tension: float, angle: float, upward: bool, rtol: float) -> CableEnd:
    check_positive(cable.length_m, "cable.length_m", "m")
    check_positive(cable.diameter_m, "cable.diameter_m", "m")
    check_array(cable.weight_n_per_m, "cable.weight_n_per_m", 0.0, unit="N/m")
    check_positive(tension, "tension_n", "N")
    check_range(angle, "angle_rad", -0.5 * np.pi, 0.5 * np.pi, "rad")
    span = (0.0, cable.length_m) if upward else (cable.length_m, 0.0)

    def slack(_s, y):
        return y[2] - 1e-9 * tension

    slack.terminal = True
    sol = solve_ivp(_rhs(cable, q_pa), span, [0.0, 0.0, tension, angle], method="DOP853", rtol=rtol,
                    atol=rtol * 1e-3, events=slack)
    if sol.status != 0:
        raise ValueError("the cable goes slack before its other end: tension_n too small for its weight")
    x, z, t, phi = sol.y[:, -1]
    if abs(phi) >= 0.5 * np.pi:
        raise ValueError("the cable turns horizontal along its length: inconsistent tension and angle")
    return CableEnd(float(x), float(z), float(t), float(phi))


def cable_upper_end(cable: TowCable, lower_tension_n: float, lower_angle_rad: float, speed_ms: float,
                    air_density_kg_m3: float, rtol: float = 1e-11) -> CableEnd:
    """Upper end of a tow cable from its lower-end tension and angle.

    Parameters
    ----------
    cable : TowCable
        The cable.
    lower_tension_n : float
        Tension at the load bar, N.
    lower_angle_rad : float
        Angle from the vertical at the load bar, rad.
    speed_ms : float
        Relative wind (tow speed), m/s.
    air_density_kg_m3 : float
        Air density, kg/m³.
    rtol : float
        Relative tolerance of the integration.

    Returns
    -------
    CableEnd
        Upper end relative to the lower end.
    """
    v = float(check_array(speed_ms, "speed_ms", 0.0, unit="m/s"))
    q = 0.5 * float(check_positive(air_density_kg_m3, "air_density_kg_m3", "kg/m³")) * v * v
    return _integrate(cable, q, lower_tension_n, lower_angle_rad, True, rtol)


def cable_lower_end(cable: TowCable, upper_tension_n: float, upper_angle_rad: float, speed_ms: float,
                    air_density_kg_m3: float, rtol: float = 1e-11) -> CableEnd:
    """Lower end of a tow cable from its upper-end tension and angle (inverse of :func:`cable_upper_end`).

    Parameters
    ----------
    cable : TowCable
        The cable.
    upper_tension_n : float
        Tension at the balloon, N.
    upper_angle_rad : float
        Angle from the vertical at the balloon, rad.
    speed_ms : float
        Tow speed, m/s.
    air_density_kg_m3 : float
        Air density, kg/m³.
    rtol : float
        Relative tolerance of the integration.

    Returns
    -------
    CableEnd
        Lower end relative to the upper end.
    """
    v = float(check_array(speed_ms, "speed_ms", 0.0, unit="m/s"))
    q = 0.5 * float(check_positive(air_density_kg_m3, "air_density_kg_m3", "kg/m³")) * v * v
    return _integrate(cable, q, upper_tension_n, upper_angle_rad, False, rtol)


def tow_forces(alpha_t_rad, t3_n, phi3_rad, t4_n, phi4_rad, structural_weight_n, buoyancy_n, b1_m, b2_m, b3_m, h_m):
    """Lift, drag and pitching moment from the upper-end cable forces, R2 eqs 24-26.

    Parameters
    ----------
    alpha_t_rad : float or array_like
        Balloon angle of attack, rad.
    t3_n, t4_n : float or array_like
        Front and rear cable tensions at the balloon, N.
    phi3_rad, phi4_rad : float or array_like
        Their angles from the vertical, rad.
    structural_weight_n, buoyancy_n : float or array_like
        W_s and B, N.
    b1_m, b2_m, b3_m : float
        Front attachment, rear attachment and centre of buoyancy, forward of
        the structural centre of mass, m.
    h_m : float
        Load-band depth below the centre line, m.

    Returns
    -------
    lift_n, drag_n, moment_n_m : float or ndarray
        L (N), D (N) and M_Y about the structural centre of mass (N m, nose up).
    """
    a = np.asarray(alpha_t_rad, dtype=float)
    lift = structural_weight_n - buoyancy_n + t3_n * np.cos(phi3_rad) + t4_n * np.cos(phi4_rad)
    drag = t3_n * np.sin(phi3_rad) + t4_n * np.sin(phi4_rad)
    mom = (-b3_m * buoyancy_n * np.cos(a)
           + t3_n * (b1_m * np.cos(phi3_rad - a) - h_m * np.sin(phi3_rad - a))
           + t4_n * (b2_m * np.cos(phi4_rad - a) - h_m * np.sin(phi4_rad - a)))
    f = (lambda v: float(v) if np.ndim(v) == 0 else v)
    return f(lift), f(drag), f(mom)


@dataclass(frozen=True)
class TowGeometry:
    """Balloon, load bar and cables of a tow test.

    Parameters
    ----------
    front_cable, rear_cable : TowCable
        The two tow cables.
    b1_m, b2_m, b3_m : float
        Front and rear attachments and centre of buoyancy forward of the
        structural centre of mass, m; the load-bar spacing equals b1 − b2.
    h_m : float
        Load-band depth below the centre line, m.
    structural_weight_n : float
        W_s, N.
    buoyancy_n : float
        B assumed in the reduction, N.
    reference_area_m2 : float
        S = V_b^(2/3), m².
    reference_length_m : float
        c̄, m.
    """

    front_cable: TowCable
    rear_cable: TowCable
    b1_m: float
    b2_m: float
    b3_m: float
    h_m: float
    structural_weight_n: float
    buoyancy_n: float
    reference_area_m2: float
    reference_length_m: float

    @property
    def spacing_m(self) -> float:
        """Distance between the cable attachments (load bar and balloon), m."""
        return self.b1_m - self.b2_m


@dataclass(frozen=True)
class TowMeasurement:
    """What the truck records at one steady condition.

    Parameters
    ----------
    alpha_lb_rad : float
        Load-bar angle of attack, rad.
    t1_n, t2_n : float
        Front and rear cable tensions at the load bar, N.
    phi1_rad, phi2_rad : float
        Front and rear cable angles from the vertical at the load bar, rad.
    speed_ms : float
        Airspeed, m/s.
    air_density_kg_m3 : float
        Air density, kg/m³.
    """

    alpha_lb_rad: float
    t1_n: float
    t2_n: float
    phi1_rad: float
    phi2_rad: float
    speed_ms: float
    air_density_kg_m3: float

    @property
    def dynamic_pressure_pa(self) -> float:
        """ρV²/2, Pa."""
        return 0.5 * self.air_density_kg_m3 * self.speed_ms**2


@dataclass(frozen=True)
class TowReduction:
    """One reduced tow-test point.

    Parameters
    ----------
    alpha_t_rad : float
        Balloon angle of attack, rad.
    t3_n, t4_n : float
        Upper-end tensions, N.
    phi3_rad, phi4_rad : float
        Upper-end angles, rad.
    lift_n, drag_n, moment_n_m : float
        L, D (N), M_Y (N m).
    dphi1_rad, dphi2_rad : float
        Adjustments applied to the measured lower-end angles, rad.
    iterations : int
        Corrections made.
    spacing_error_m : float
        Remaining error of the upper-end spacing, m.
    """

    alpha_t_rad: float
    t3_n: float
    t4_n: float
    phi3_rad: float
    phi4_rad: float
    lift_n: float
    drag_n: float
    moment_n_m: float
    dphi1_rad: float
    dphi2_rad: float
    iterations: int
    spacing_error_m: float


def _upper_ends(geom: TowGeometry, m: TowMeasurement, phi1: float, phi2: float, rtol: float):
    d = geom.spacing_m
    p2 = np.array([d * np.cos(m.alpha_lb_rad), -d * np.sin(m.alpha_lb_rad)])
    e1 = cable_upper_end(geom.front_cable, m.t1_n, phi1, m.speed_ms, m.air_density_kg_m3, rtol)
    e2 = cable_upper_end(geom.rear_cable, m.t2_n, phi2, m.speed_ms, m.air_density_kg_m3, rtol)
    p3 = np.array([e1.dx_m, e1.dz_m])
    p4 = p2 + np.array([e2.dx_m, e2.dz_m])
    return e1, e2, p3, p4


def reduce_tow_point(geom: TowGeometry, m: TowMeasurement, max_iterations: int = 20, tol_m: float = 1e-10,
                     rtol: float = 1e-11) -> TowReduction:
    """Lower-end measurements → balloon-end forces → L, D, M_Y (R2's iterative procedure).

    Parameters
    ----------
    geom : TowGeometry
        Test geometry.
    m : TowMeasurement
        Truck-end measurements.
    max_iterations : int
        Largest number of angle corrections (R2 could afford one; 0 skips them).
    tol_m : float
        Spacing error at which the corrections stop, m.
    rtol : float
        Relative tolerance of the cable integrations.

    Returns
    -------
    TowReduction
        α_t, upper-end forces, L, D, M_Y and the angle adjustments made.
    """
    check_positive(geom.spacing_m, "b1_m - b2_m", "m")
    n_max = int(check_range(max_iterations, "max_iterations", 0, 1000))
    d = geom.spacing_m
    phi = np.array([m.phi1_rad, m.phi2_rad], dtype=float)
    step = 1e-6

    def gap(ph):
        *_, p3, p4 = _upper_ends(geom, m, ph[0], ph[1], rtol)
        return float(np.hypot(*(p4 - p3)) - d)

    it = 0
    err = gap(phi)
    while it < n_max and abs(err) > tol_m:
        grad = np.array([(gap(phi + step * np.eye(2)[k]) - gap(phi - step * np.eye(2)[k])) / (2 * step)
                         for k in range(2)])
        phi = phi - err * grad / float(grad @ grad)
        err = gap(phi)
        it += 1
    e1, e2, p3, p4 = _upper_ends(geom, m, phi[0], phi[1], rtol)
    dv = p4 - p3
    alpha_t = float(np.arctan2(-dv[1], dv[0]))
    lift, drag, mom = tow_forces(alpha_t, e1.tension_n, e1.angle_rad, e2.tension_n, e2.angle_rad,
                                 geom.structural_weight_n, geom.buoyancy_n, geom.b1_m, geom.b2_m, geom.b3_m, geom.h_m)
    return TowReduction(alpha_t, e1.tension_n, e2.tension_n, e1.angle_rad, e2.angle_rad, lift, drag, mom,
                        float(phi[0] - m.phi1_rad), float(phi[1] - m.phi2_rad), it, err)


def synthesize_tow_point(geom: TowGeometry, alpha_t_rad: float, lift_n: float, drag_n: float, moment_n_m: float,
                         speed_ms: float, air_density_kg_m3: float, rtol: float = 1e-11) -> TowMeasurement:
    """Forward model: the truck-end measurements for given balloon forces.

    Parameters
    ----------
    geom : TowGeometry
        Test geometry (its ``buoyancy_n`` is the true buoyancy here).
    alpha_t_rad : float
        Balloon angle of attack, rad.
    lift_n, drag_n, moment_n_m : float
        Aerodynamic L, D (N, D > 0) and M_Y (N m).
    speed_ms : float
        Tow speed, m/s.
    air_density_kg_m3 : float
        Air density, kg/m³.
    rtol : float
        Relative tolerance of the cable integrations.

    Returns
    -------
    TowMeasurement
        α_lb, T1, φ1, T2, φ2 consistent with eqs 24-26 and the cable profiles.

    Raises
    ------
    ValueError
        If no split of the drag between the cables closes the geometry.
    """
    g = geom
    a = float(alpha_t_rad)
    check_positive(drag_n, "drag_n", "N")
    vert = lift_n - g.structural_weight_n + g.buoyancy_n
    rhs_m = moment_n_m + g.b3_m * g.buoyancy_n * np.cos(a)
    ca, sa = np.cos(a), np.sin(a)
    kv = [b * ca + g.h_m * sa for b in (g.b1_m, g.b2_m)]
    kh = [b * sa - g.h_m * ca for b in (g.b1_m, g.b2_m)]
    d = g.spacing_m

    def forces(h3):
        h4 = drag_n - h3
        # V3 + V4 = vert ; kv0 V3 + kv1 V4 = rhs_m - kh0 h3 - kh1 h4
        v3, v4 = np.linalg.solve([[1.0, 1.0], [kv[0], kv[1]]], [vert, rhs_m - kh[0] * h3 - kh[1] * h4])
        if v3 <= 0 or v4 <= 0:
            raise ValueError("a tow cable would push: the lift does not exceed the net weight on both cables")
        return h3, v3, h4, v4

    def lower_ends(h3):
        h3, v3, h4, v4 = forces(h3)
        e1 = cable_lower_end(g.front_cable, np.hypot(h3, v3), np.arctan2(h3, v3), speed_ms, air_density_kg_m3, rtol)
        e2 = cable_lower_end(g.rear_cable, np.hypot(h4, v4), np.arctan2(h4, v4), speed_ms, air_density_kg_m3, rtol)
        p4 = np.array([d * ca, -d * sa])
        return e1, e2, np.array([e1.dx_m, e1.dz_m]), p4 + np.array([e2.dx_m, e2.dz_m])

    def gap(h3):
        *_, p1, p2 = lower_ends(h3)
        return float(np.hypot(*(p2 - p1)) - d)

    # scan the share of drag on the front cable for a sign change of the spacing error
    grid = np.linspace(-2.0, 3.0, 101) * drag_n
    vals = []
    for h in grid:
        try:
            vals.append(gap(h))
        except ValueError:
            vals.append(np.nan)
    vals = np.array(vals)
    ok = np.isfinite(vals[:-1]) & np.isfinite(vals[1:]) & (np.sign(vals[:-1]) != np.sign(vals[1:]))
    if not ok.any():
        raise ValueError("no split of drag_n between the cables puts the lower ends on the load bar")
    best = None
    for k in np.flatnonzero(ok):
        h3 = brentq(gap, grid[k], grid[k + 1], xtol=1e-14 * drag_n, rtol=1e-15)
        e1, e2, p1, p2 = lower_ends(h3)
        dv = p2 - p1
        alpha_lb = float(np.arctan2(-dv[1], dv[0]))
        # the physical branch is the one closest to the zero-wind parallelogram
        if best is None or abs(alpha_lb - a) < abs(best[0] - a):
            best = (alpha_lb, e1, e2)
    alpha_lb, e1, e2 = best
    return TowMeasurement(alpha_lb, e1.tension_n, e2.tension_n, e1.angle_rad, e2.angle_rad,
                          float(speed_ms), float(air_density_kg_m3))


def coefficient_from_dynamic_pressure(dynamic_pressure_pa, force, reference: float) -> tuple[float, float]:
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


def fit_powers(alpha_rad, values, powers, alpha0_rad: float = 0.0, weights=None) -> np.ndarray:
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

    def lift_coefficient(self, alpha_rad):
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

    def drag_coefficient(self, alpha_rad):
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

    def moment_coefficient(self, alpha_rad):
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

    def slopes(self, alpha_rad):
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

    def to_frame(self, alpha_deg) -> pd.DataFrame:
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
        return pd.DataFrame({"CL": self.lift_coefficient(a), "CD": self.drag_coefficient(a), "Cm": self.moment_coefficient(a),
                             "CL_alpha": s[0], "CD_alpha": s[1], "Cm_alpha": s[2]},
                            index=pd.Index(np.degrees(a), name="alpha_deg"))


def published_polynomials() -> TowPolynomials:
    """R2's Fig. 15 curves, read from ``tbal/data/published/r2_text.csv``.

    Returns
    -------
    TowPolynomials
        α₀ = 0.023 rad and the printed coefficients.
    """
    from . import published

    def v(col):
        return published.value("R2", "text", "tow_fit", col)

    return TowPolynomials(v("alpha_0"), (v("CL_1"), v("CL_3"), v("CL_5")), (v("CD_0"), v("CD_6")),
                          (v("Cm_0"), v("Cm_1")))
