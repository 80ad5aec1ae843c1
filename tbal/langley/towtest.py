"""R2 tow-test reduction: upper-end cable forces, lift, drag and pitching moment (eqs 24-26), SI.

Set-up (R2 Figs 9-10): a load bar on the tow truck, pivoted at angle of attack
α_lb, holds two tow cables whose upper ends are attached to the balloon's load
band.  At the lower ends the tensions T1, T2 and angles φ1, φ2 are measured;
eqs 24-26 need them at the upper ends (T3, T4, φ3, φ4) and the balloon's own
angle α_t.  Each cable is integrated from its lower end to its upper end
(:mod:`tbal.langley.towcable`); the lower-end angles are then adjusted by the
smallest amounts (minimum-norm Newton steps) that bring the two upper ends to
their known distance apart, as R2 describes.  :func:`synthesize_tow_point` is
the forward model.

Conventions: x aft, z up; φ from the vertical, positive leaning aft going up;
α positive nose up; b1, b2, b3 are positive *forward* of the structural
centre of mass, h is the depth of the load band below the centre line; the
pitching moment is about the structural centre of mass (R2 eq. 26).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from ..validation import check_positive, check_range
from .towcable import TowCable, cable_lower_end, cable_upper_end

__all__ = [
    "tow_forces",
    "TowGeometry",
    "TowMeasurement",
    "TowReduction",
    "reduce_tow_point",
    "synthesize_tow_point",
]


def tow_forces(alpha_t_rad: ArrayLike, t3_n: ArrayLike, phi3_rad: ArrayLike, t4_n: ArrayLike,
               phi4_rad: ArrayLike, structural_weight_n: ArrayLike, buoyancy_n: ArrayLike, b1_m: ArrayLike,
               b2_m: ArrayLike, b3_m: ArrayLike, h_m: ArrayLike
) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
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

    def gap(ph: ArrayLike) -> float | np.ndarray:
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

    def forces(h3: ArrayLike) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
        h4 = drag_n - h3
        # V3 + V4 = vert ; kv0 V3 + kv1 V4 = rhs_m - kh0 h3 - kh1 h4
        v3, v4 = np.linalg.solve([[1.0, 1.0], [kv[0], kv[1]]], [vert, rhs_m - kh[0] * h3 - kh[1] * h4])
        if v3 <= 0 or v4 <= 0:
            raise ValueError("a tow cable would push: the lift does not exceed the net weight on both cables")
        return h3, v3, h4, v4

    def lower_ends(h3: ArrayLike) -> float | np.ndarray:
        h3, v3, h4, v4 = forces(h3)
        e1 = cable_lower_end(g.front_cable, np.hypot(h3, v3), np.arctan2(h3, v3), speed_ms, air_density_kg_m3, rtol)
        e2 = cable_lower_end(g.rear_cable, np.hypot(h4, v4), np.arctan2(h4, v4), speed_ms, air_density_kg_m3, rtol)
        p4 = np.array([d * ca, -d * sa])
        return e1, e2, np.array([e1.dx_m, e1.dz_m]), p4 + np.array([e2.dx_m, e2.dz_m])

    def gap(h3: ArrayLike) -> float | np.ndarray:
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
