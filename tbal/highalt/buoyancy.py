"""Buoyancy and bounce of the balloon at float: R4 eqs. 6 and 8 and Table 1's D.

A zero-pressure balloon raised by ``dz`` expands adiabatically while the air thins and
loses lift ``K(0) dz`` (eq. 6); it carries an apparent mass ``m0* = k ρ_a V_b`` (eq. 8).
US customary units throughout.
"""

from __future__ import annotations

import numpy as np

from .. import atmosphere
from ..validation import check_positive
from .limits import (ADDED_MASS_COEFFICIENT, SYSTEM_LIMITS, TRAIN_MASS, Limit,
                     check_limit)

__all__ = ["equivalent_diameter", "apparent_mass", "buoyancy_spring", "bounce_period",
           "helium_density"]


def equivalent_diameter(V_b: float) -> float:
    """Diameter of the sphere of volume ``V_b`` (Table 1's D), ``(6 V_b / π)^(1/3)``.

    Parameters
    ----------
    V_b : float
        Balloon volume, ft³, in [1e-6, 1e10] (:data:`tbal.highalt.limits.SYSTEM_LIMITS`).

    Returns
    -------
    float
        D, ft.
    """
    V_b = float(check_limit(V_b, "V_b", SYSTEM_LIMITS["V_b"]))
    return float((6.0 * V_b / np.pi) ** (1.0 / 3.0))


def apparent_mass(rho_a: float, V_b: float, k: float = 0.5) -> float:
    """Apparent (added) mass ``m0* = k ρ_a V_b`` of eq. 8.

    Parameters
    ----------
    rho_a : float
        Air density, slug/ft³, in [1e-12, 1].
    V_b : float
        Balloon volume, ft³, in [1e-6, 1e10].
    k : float
        Added-mass coefficient of the balloon shape (1/2 for a sphere), in [0, 100].

    Returns
    -------
    float
        m0*, slug.
    """
    k = float(check_limit(k, "k", ADDED_MASS_COEFFICIENT))
    return k * float(check_limit(rho_a, "rho_a", SYSTEM_LIMITS["rho_a"])) * float(
        check_limit(V_b, "V_b", SYSTEM_LIMITS["V_b"]))


def buoyancy_spring(V_b: float, g: float, rho_a: float, P0: float,
                    gamma_h: float = 5.0 / 3.0) -> float:
    """Buoyancy spring K(0) of eq. 6, ``V_b g² ρ_a² (γ − 1) / (γ P_0)``.

    R4 prints the expression with a leading minus, the sign of the restoring force.

    Parameters
    ----------
    V_b : float
        Balloon volume, ft³, in [1e-6, 1e10].
    g : float
        Gravity, ft/s², in [0.1, 1000].
    rho_a : float
        Air density, slug/ft³, in [1e-12, 1].
    P0 : float
        Air pressure at float, lb/ft², in [1e-6, 1e6].
    gamma_h : float
        Ratio of specific heats of the lifting gas, in (1, 1.7].

    Returns
    -------
    float
        K(0), lb/ft.
    """
    for v, name in ((V_b, "V_b"), (g, "g"), (rho_a, "rho_a"), (P0, "P0")):
        check_limit(v, name, SYSTEM_LIMITS[name])
    gam = float(check_limit(gamma_h, "gamma_h", SYSTEM_LIMITS["gamma_h"]))
    return float(V_b * g**2 * rho_a**2 * (gam - 1.0) / (gam * P0))


_BOUNCE_SPRING = Limit(1e-30, SYSTEM_LIMITS["K0"].hi, "lb/ft",
                       "on a weaker spring even the lightest balloon, 1e-6 slug, bounces once "
                       "in 200,000 years; above, see K0's range")


def bounce_period(K0: float, mass: float) -> float:
    """Period of the balloon's bounce on its buoyancy spring, ``2π (m / K(0))^½``.

    In R4's plane 3 the vertical coordinate u_3 is uncoupled from the spin, so it
    oscillates alone with the translating mass ``m0* + σ0`` on the spring K(0).

    Parameters
    ----------
    K0 : float
        Buoyancy spring, lb/ft, in [1e-30, 1e8] (on a weaker one even the lightest balloon
        bounces once in 200,000 years).
    mass : float
        Mass moving vertically (the train plus the apparent mass), slug, in [1e-6, 1e8].

    Returns
    -------
    float
        Period, s.
    """
    K0 = float(check_limit(K0, "K0", _BOUNCE_SPRING))
    mass = float(check_limit(mass, "mass", TRAIN_MASS))
    return float(2.0 * np.pi * np.sqrt(mass / K0))


def helium_density(rho_a: float) -> float:
    """Density of helium at the pressure and temperature of air of density ``rho_a``.

    Ideal gases at one pressure and temperature: ``ρ_He = ρ_a M_He / M_air`` (the
    molar masses of :mod:`tbal.atmosphere`).

    Parameters
    ----------
    rho_a : float
        Air density, any unit (slug/ft³ here; > 0).

    Returns
    -------
    float
        Helium density, unit of ``rho_a``.
    """
    rho_a = float(check_positive(rho_a, "rho_a"))
    return rho_a * (atmosphere.M_HELIUM / atmosphere.M_AIR)
