"""R2 tow cables: 2-D profile of a cable with weight and normal drag in a uniform wind, SI.

Each tow cable of R2's tow test (Figs 9-10) is integrated along its length as
a 2-D cable with weight and normal drag (cross-flow principle) in the uniform
relative wind of the towed balloon.  Conventions: x points aft (downwind in
the truck's frame), z up; cable angles φ are measured from the vertical,
positive when the cable leans aft going up.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ..validation import check_array, check_positive, check_range

__all__ = ["TowCable", "CableEnd", "cable_upper_end", "cable_lower_end"]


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
