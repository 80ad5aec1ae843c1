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

from ..validation import check_array, check_positive

__all__ = ["SPHERE_DRAG_MAX_REYNOLDS", "translational_damping", "sphere_projected_area",
           "reynolds_number", "sphere_drag_coefficient", "drift_time_constant"]

#: largest Reynolds number of the Schiller–Naumann sphere-drag correlation.
SPHERE_DRAG_MAX_REYNOLDS: float = 1000.0


def translational_damping(drag_coefficient, rho_a: float, area: float, relative_speed):
    """Equivalent translational damping coefficient C_i(0) of R4 eq. 11.

    The quadratic drag ``(ξ ρ_a / 2) A |v| v`` linearized about the estimated average
    relative speed ``|v|`` between balloon and air: ``C = ξ ρ_a A |v| / 2``.

    Parameters
    ----------
    drag_coefficient : float or array_like
        Drag coefficient ξ_i of the balloon along the axis, dimensionless (≥ 0).
    rho_a : float
        Air density at float, slug/ft³ (> 0).
    area : float
        Projected cross-sectional area normal to the axis, ft² (> 0).
    relative_speed : float or array_like
        Estimated average relative speed |u̇_i − w_i|, ft/s (≥ 0).

    Returns
    -------
    float or ndarray
        C_i(0), lb·s/ft (slug/s).
    """
    xi = check_array(drag_coefficient, "drag_coefficient", 0.0)
    rho = check_positive(rho_a, "rho_a", "slug/ft³")
    a = check_positive(area, "area", "ft²")
    v = check_array(relative_speed, "relative_speed", 0.0, unit="ft/s")
    out = 0.5 * xi * rho * a * v
    return float(out) if out.ndim == 0 else out


def sphere_projected_area(D: float) -> float:
    """Projected area ``π D² / 4`` of a sphere of diameter ``D`` (R4 eq. 11's A_i).

    Parameters
    ----------
    D : float
        Diameter, ft (> 0), e.g. Table 1's equivalent-sphere D.

    Returns
    -------
    float
        Area, ft².
    """
    D = float(check_positive(D, "D", "ft"))
    return float(np.pi * D**2 / 4.0)


def reynolds_number(speed, D: float, rho_a: float, mu_a: float):
    """Reynolds number ``ρ_a |v| D / μ_a`` of the balloon moving through the air.

    Parameters
    ----------
    speed : float or array_like
        Relative speed, ft/s (≥ 0).
    D : float
        Diameter, ft (> 0).
    rho_a : float
        Air density, slug/ft³ (> 0).
    mu_a : float
        Air dynamic viscosity, slug/(ft·s) (> 0).

    Returns
    -------
    float or ndarray
        Reynolds number, dimensionless.
    """
    v = check_array(speed, "speed", 0.0, unit="ft/s")
    out = (check_positive(rho_a, "rho_a", "slug/ft³") * v * check_positive(D, "D", "ft")
           / check_positive(mu_a, "mu_a", "slug/(ft·s)"))
    return float(out) if out.ndim == 0 else out


def sphere_drag_coefficient(reynolds):
    """Drag coefficient of a sphere, Schiller–Naumann: ``24/Re (1 + 0.15 Re^0.687)``.

    The standard fit to measured sphere drag for ``0 < Re ≤ 1000`` (within about 5 %);
    above that the coefficient levels off near 0.44 and the fit is not used.

    Parameters
    ----------
    reynolds : float or array_like
        Reynolds number, dimensionless, in (0, :data:`SPHERE_DRAG_MAX_REYNOLDS`].

    Returns
    -------
    float or ndarray
        ξ, dimensionless.
    """
    re = check_array(reynolds, "reynolds", 0.0, SPHERE_DRAG_MAX_REYNOLDS, lo_open=True)
    out = 24.0 / re * (1.0 + 0.15 * re**0.687)
    return float(out) if out.ndim == 0 else out


def drift_time_constant(mass: float, damping: float) -> float:
    """Time in which the damper brings the balloon's drift to the air's speed, ``m / C``, s.

    With the translational damping ``C`` the rigid drift of the whole train (Table 2's
    zero-frequency mode) obeys ``m (v̇ − …) = −C (v − w)``, so it relaxes to the gust
    speed with this time constant.

    Parameters
    ----------
    mass : float
        Mass drifting with the balloon, ``m0* + σ0``, slug (> 0).
    damping : float
        Translational damping C_i(0), lb·s/ft (≥ 0; 0 gives infinity).

    Returns
    -------
    float
        Time constant, s (``inf`` without damping).
    """
    m = float(check_positive(mass, "mass", "slug"))
    c = float(check_array(damping, "damping", 0.0, unit="lb·s/ft"))
    return float("inf") if c == 0.0 else m / c
