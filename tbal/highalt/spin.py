"""Spin of the train: the balloon's viscous spin torque (R4 eqs. 9 and 11) and torsion.

R4's eq. 9 (apparent inertia of the balloon) is lost from the text; only its symbols
survive (D, |θ̇|, μ_a, ρ_h, β_a = (|θ̇|/2ν_a)^½, β_h = (|θ̇|/2ν_h)^½).  The form used here
is the inertial part of the viscous torque on a sphere in rotary oscillation when the
Stokes layer (thickness 1/β) is thin compared with the radius, for the outer air and
the inner helium layers:

.. math:: I^{*} = \\frac{\\pi D^4}{12}\\left(\\frac{\\rho_a}{\\beta_a}
          + \\frac{\\rho_h}{\\beta_h}\\right)
          = \\frac{\\pi D^4}{6\\,|\\dot\\theta|}\\,(\\mu_a\\beta_a + \\mu_h\\beta_h)

With Table 1's properties it returns Table 1's pendulation value
I_11* = 0.064 × 10⁶ slug·ft² at the balloon pendulation frequency (Table 2, mode 2).
US customary units throughout.
"""

from __future__ import annotations

import numpy as np

from ..validation import check_array, check_positive
from .limits import POSITIVE_INERTIA, SYSTEM_LIMITS, check_limit

__all__ = ["stokes_layer_coefficient", "apparent_spin_inertia", "rate_for_apparent_inertia",
           "spin_damping", "rigid_connector_frequency"]


def stokes_layer_coefficient(D: float, rho_a: float, mu_a: float, rho_h: float,
                             mu_h: float) -> float:
    """``(π/12) D⁴ [ρ_a (2ν_a)^½ + ρ_h (2ν_h)^½]``, so that ``I* = coefficient / |θ̇|^½``.

    Parameters
    ----------
    D : float
        Balloon diameter, ft, in [1e-3, 1e5] (ranges: :data:`tbal.highalt.limits.SYSTEM_LIMITS`).
    rho_a, mu_a : float
        Air density, slug/ft³, in [1e-12, 1], and dynamic viscosity, slug/(ft·s), in
        [1e-10, 1e-3].
    rho_h, mu_h : float
        Helium density, slug/ft³, in [0, 1] (0 drops the inner layer), and viscosity,
        slug/(ft·s), in [1e-10, 1e-3].

    Returns
    -------
    float
        Coefficient, slug·ft²·(rad/s)^½.
    """
    D, rho_a, mu_a, rho_h = (float(check_limit(v, n, SYSTEM_LIMITS[n])) for v, n in
                             ((D, "D"), (rho_a, "rho_a"), (mu_a, "mu_a"), (rho_h, "rho_h")))
    term_h = 0.0
    if rho_h > 0:
        mu_h = float(check_limit(mu_h, "mu_h", SYSTEM_LIMITS["mu_h"]))
        term_h = rho_h * np.sqrt(2.0 * mu_h / rho_h)
    return float(np.pi / 12.0 * D**4 * (rho_a * np.sqrt(2.0 * mu_a / rho_a) + term_h))


def apparent_spin_inertia(rate, D: float, rho_a: float, mu_a: float, rho_h: float,
                          mu_h: float):
    """Apparent (added) moment of inertia of the balloon at an angular rate (R4 eq. 9).

    Parameters
    ----------
    rate : float or array_like
        Angular rate of the balloon motion, rad/s (> 0).
    D : float
        Balloon diameter, ft.
    rho_a, mu_a : float
        Air density, slug/ft³, and viscosity, slug/(ft·s).
    rho_h, mu_h : float
        Helium density, slug/ft³, and viscosity, slug/(ft·s).

    Returns
    -------
    float or ndarray
        Apparent inertia, slug·ft².
    """
    r = check_positive(rate, "rate", "rad/s")
    out = stokes_layer_coefficient(D, rho_a, mu_a, rho_h, mu_h) / np.sqrt(r)
    return float(out) if np.ndim(rate) == 0 else out


def rate_for_apparent_inertia(inertia, D: float, rho_a: float, mu_a: float, rho_h: float,
                              mu_h: float):
    """Inverse of :func:`apparent_spin_inertia`: the rate giving an apparent inertia.

    Parameters
    ----------
    inertia : float or array_like
        Apparent inertia, slug·ft², in [1e-12, 1e12] (smaller is no body; larger, beyond
        the range of the inertias).
    D : float
        Balloon diameter, ft.
    rho_a, mu_a : float
        Air density, slug/ft³, and viscosity, slug/(ft·s).
    rho_h, mu_h : float
        Helium density, slug/ft³, and viscosity, slug/(ft·s).

    Returns
    -------
    float or ndarray
        Rate, rad/s.
    """
    i = check_limit(inertia, "inertia", POSITIVE_INERTIA)
    out = (stokes_layer_coefficient(D, rho_a, mu_a, rho_h, mu_h) / i) ** 2
    return float(out) if np.ndim(inertia) == 0 else out


def spin_damping(spin_rate, alpha: float, rho_a: float, mu_a: float, D: float):
    """Aerodynamic spin damping c(1) of the balloon, R4 eq. 11.

    ``c(1) = α (ρ_a μ_a)^½ D⁴ |θ̇|^½`` (the linearized torque of a sphere spinning
    steadily in air, whose laminar boundary-layer torque grows as ``|θ̇|^{3/2}``).

    Parameters
    ----------
    spin_rate : float or array_like
        Estimated average balloon spin rate |θ̇_3(1)|, rad/s (≥ 0).
    alpha : float
        Spin-damping constant, in [0, 1000].
    rho_a, mu_a : float
        Air density, slug/ft³, in [1e-12, 1], and viscosity, slug/(ft·s), in [1e-10, 1e-3].
    D : float
        Balloon diameter, ft, in [1e-3, 1e5].

    Returns
    -------
    float or ndarray
        c(1), lb·ft·s/rad.
    """
    rate = check_array(spin_rate, "spin_rate", 0.0, unit="rad/s")
    alpha, rho_a, mu_a, D = (float(check_limit(v, n, SYSTEM_LIMITS[n])) for v, n in
                             ((alpha, "alpha"), (rho_a, "rho_a"), (mu_a, "mu_a"), (D, "D")))
    out = alpha * np.sqrt(rho_a * mu_a) * D**4 * np.sqrt(rate)
    return float(out) if np.ndim(spin_rate) == 0 else out


def rigid_connector_frequency(k2: float, i_balloon: float, i_platform: float) -> float:
    """Torsional frequency of the spin chain when the platform connector is rigid.

    With a massless suspension and ``k(3) → ∞`` the platform is locked to the
    suspension's lower end and turns against the balloon through ``k(2)`` alone: two
    inertias on one spring, ``Ω = [k(2) (1/I_b + 1/I_p)]^½``.  It is the upper limit of
    the torsional mode as ``k(3)`` grows.

    Parameters
    ----------
    k2 : float
        Suspension connector stiffness, lb·ft/rad, in [0, 1e12].
    i_balloon : float
        Balloon spin inertia, real plus apparent, slug·ft², in [1e-12, 1e12].
    i_platform : float
        Platform spin inertia, slug·ft², in [1e-12, 1e12].

    Returns
    -------
    float
        Ω, rad/s.
    """
    k2 = float(check_limit(k2, "k2", SYSTEM_LIMITS["k2"]))
    ib = float(check_limit(i_balloon, "i_balloon", POSITIVE_INERTIA))
    ip = float(check_limit(i_platform, "i_platform", POSITIVE_INERTIA))
    return float(np.sqrt(k2 * (1.0 / ib + 1.0 / ip)))
