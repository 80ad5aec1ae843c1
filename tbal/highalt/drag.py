"""Translational damping of the balloon: the linearized drag of R4's eqs. 10 and 11.

R4 linearizes the aerodynamic drag on the balloon about an estimated average relative
velocity |u̇_i − w_i| between balloon and air, so that the drag along body axis x_i is
``−C_i(0) (u̇_i − w_i)`` (eq. 10) with the equivalent damping coefficient (eq. 11)

.. math:: C_i^{(0)} = \\frac{\\xi_i\\,\\rho_a}{2}\\,A_i\\,\\left|\\dot u_i^{(0)} - w_i^{(0)}\\right| ,

ξ_i the drag coefficient and A_i the projected area normal to x_i.  The force is then
``−C (u̇ − w)``: the ``+C w`` part is a gust force and the ``−C u̇`` part a damper,
which :func:`tbal.highalt.matrices.pendulation_matrices` places in ``F`` and ``C``.
R4 gives no ξ_i; :func:`sphere_drag_coefficient` supplies the standard sphere curve
for an estimate.  US customary units (ft, slug, lb, s).
"""

from __future__ import annotations

import numpy as np

from ..validation import check_array
from .limits import (AREA, DRAG_COEFFICIENT, RELATIVE_SPEED, SYSTEM_LIMITS, TRAIN_MASS, Limit,
                     check_limit)

__all__ = ["SPHERE_DRAG_MAX_REYNOLDS", "SPHERE_DRAG_MIN_REYNOLDS", "translational_damping",
           "sphere_projected_area", "reynolds_number", "sphere_drag_coefficient", "drift_time_constant"]

#: largest Reynolds number of the Schiller–Naumann sphere-drag correlation.
SPHERE_DRAG_MAX_REYNOLDS: float = 1000.0
#: smallest Reynolds number of the sphere fit (24/Re stays far from overflow).
SPHERE_DRAG_MIN_REYNOLDS: float = 1e-12


def translational_damping(drag_coefficient, rho_a: float, area: float, relative_speed):
    """Equivalent translational damping coefficient C_i(0) of R4 eq. 11.

    The quadratic drag ``(ξ ρ_a / 2) A |v| v`` linearized about the estimated average
    relative speed ``|v|`` between balloon and air: ``C = ξ ρ_a A |v| / 2``.

    Parameters
    ----------
    drag_coefficient : float or array_like
        Drag coefficient ξ_i of the balloon along the axis, dimensionless, in [0, 1e14]
        (the sphere fit's value at its smallest Reynolds number, 1e-12; ranges with their
        reasons in :mod:`tbal.highalt.limits`).
    rho_a : float
        Air density at float, slug/ft³, in [1e-12, 1].
    area : float
        Projected cross-sectional area normal to the axis, ft², in [1e-6, 1e10].
    relative_speed : float or array_like
        Estimated average relative speed |u̇_i − w_i|, ft/s, in [0, 1000].

    Returns
    -------
    float or ndarray
        C_i(0), lb·s/ft (slug/s).
    """
    xi = check_limit(drag_coefficient, "drag_coefficient", DRAG_COEFFICIENT)
    rho = check_limit(rho_a, "rho_a", SYSTEM_LIMITS["rho_a"])
    a = check_limit(area, "area", AREA)
    v = check_limit(relative_speed, "relative_speed", RELATIVE_SPEED)
    out = 0.5 * xi * rho * a * v
    return float(out) if out.ndim == 0 else out


def sphere_projected_area(D: float) -> float:
    """Projected area ``π D² / 4`` of a sphere of diameter ``D`` (R4 eq. 11's A_i).

    Parameters
    ----------
    D : float
        Diameter, ft, in [1e-3, 1e5], e.g. Table 1's equivalent-sphere D.

    Returns
    -------
    float
        Area, ft².
    """
    D = float(check_limit(D, "D", SYSTEM_LIMITS["D"]))
    return float(np.pi * D**2 / 4.0)


def reynolds_number(speed, D: float, rho_a: float, mu_a: float):
    """Reynolds number ``ρ_a |v| D / μ_a`` of the balloon moving through the air.

    Parameters
    ----------
    speed : float or array_like
        Relative speed, ft/s, in [0, 1000].
    D : float
        Diameter, ft, in [1e-3, 1e5].
    rho_a : float
        Air density, slug/ft³, in [1e-12, 1].
    mu_a : float
        Air dynamic viscosity, slug/(ft·s), in [1e-10, 1e-3].

    Returns
    -------
    float or ndarray
        Reynolds number, dimensionless.
    """
    v = check_limit(speed, "speed", RELATIVE_SPEED)
    out = (check_limit(rho_a, "rho_a", SYSTEM_LIMITS["rho_a"]) * v
           * check_limit(D, "D", SYSTEM_LIMITS["D"])
           / check_limit(mu_a, "mu_a", SYSTEM_LIMITS["mu_a"]))
    return float(out) if out.ndim == 0 else out


def sphere_drag_coefficient(reynolds):
    """Drag coefficient of a sphere, Schiller–Naumann: ``24/Re (1 + 0.15 Re^0.687)``.

    The standard fit to measured sphere drag for ``0 < Re ≤ 1000`` (within about 5 %);
    above that the coefficient levels off near 0.44 and the fit is not used.

    Parameters
    ----------
    reynolds : float or array_like
        Reynolds number, dimensionless, in [1e-12, :data:`SPHERE_DRAG_MAX_REYNOLDS`]
        (below 1e-12 the coefficient, 24/Re, heads for overflow; the damping it gives,
        ξ ρ_a A |v| / 2, is then Stokes's 3π μ_a D, which needs no coefficient).

    Returns
    -------
    float or ndarray
        ξ, dimensionless.
    """
    re = check_array(reynolds, "reynolds", SPHERE_DRAG_MIN_REYNOLDS, SPHERE_DRAG_MAX_REYNOLDS)
    out = 24.0 / re * (1.0 + 0.15 * re**0.687)
    return float(out) if out.ndim == 0 else out


_DRIFT_DAMPING = Limit(1e-12, SYSTEM_LIMITS["C1_0"].hi, "lb·s/ft",
                       "0 for none; a weaker damper brings 1e8 slug to the air's speed in "
                       "1e20 s, longer than the age of the universe", zero_ok=True)


def drift_time_constant(mass: float, damping: float) -> float:
    """Time in which the damper brings the balloon's drift to the air's speed, ``m / C``, s.

    With the translational damping ``C`` the rigid drift of the whole train (Table 2's
    zero-frequency mode) obeys ``m (v̇ − …) = −C (v − w)``, so it relaxes to the gust
    speed with this time constant.

    Parameters
    ----------
    mass : float
        Mass drifting with the balloon, ``m0* + σ0``, slug, in [1e-6, 1e8].
    damping : float
        Translational damping C_i(0), lb·s/ft, 0 (giving infinity) or in [1e-12, 1e8]
        (a weaker damper takes longer than the age of the universe).

    Returns
    -------
    float
        Time constant, s (``inf`` without damping).
    """
    m = float(check_limit(mass, "mass", TRAIN_MASS))
    c = float(check_limit(damping, "damping", _DRIFT_DAMPING))
    return float("inf") if c == 0.0 else m / c
