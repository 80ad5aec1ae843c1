"""Valid ranges of the R4 model's inputs, each with the physical reason for its bounds.

R4's Table 1 describes one balloon train (LACATE: a 3.9 × 10⁷ ft³ balloon of about
100 slug on links of 15 to 222 ft).  The model itself holds for any train of the same
build, so the ranges below are set by physics, not by LACATE: each spans the balloons and
payloads that exist (the largest balloons flown hold about 6 × 10⁷ ft³ and lift a few
tonnes) with several orders of magnitude to spare, and each stays where the model's
arithmetic is exact to rounding.  Values beyond them describe no balloon train; in the
model they only square or multiply into overflow (a length of 10¹⁵⁰ ft gives
``r² σ`` = inf) or push a mass or inertia below the rounding of the others, where the
equations lose it.  R4's own inputs lie well inside every range.

=================  =====================  ==========================================
field(s)           range                  reason for the bounds
=================  =====================  ==========================================
m0, m1, m2, m3     [1e-6, 1e6] slug       15 mg to 14,600 t: from a toy balloon's
                                          fitting to about 2,000 times the heaviest
                                          balloon train flown
m0_star            [0, 1e7] slug          a sphere's added mass, half the air it
                                          displaces, is 1.2e7 slug for the largest
                                          volume (1e10 ft³) at sea level
r1, r2, r3, D      [1e-3, 1e5] ft         a clevis (0.01 in) to 19 miles: beyond any
                                          suspension and any balloon diameter
eps1, eps2, eps3   [-1e5, 1e5] ft         the centre of buoyancy lies inside the
                                          balloon, so within its largest size
inertias I…        [0, 1e12] slug·ft²     a shell of 1e6 slug and 1,000 ft radius
                                          holds 7e11 slug·ft²
g                  [0.1, 1000] ft/s²      every body with an atmosphere, Pluto
                                          (2 ft/s²) to Jupiter (81 ft/s²)
V_b                [1e-6, 1e10] ft³       a 0.15-in bubble to 170 times the largest
                                          balloon flown
rho_a              [1e-12, 1] slug/ft³    far above any float altitude to 8 times
                                          the air at Venus's surface
rho_h              [0, 1] slug/ft³        as the air (0 drops the gas's layer)
mu_a, mu_h         [1e-10, 1e-3]          gas viscosities lie between 2e-8 and
                   slug/(ft·s)            2e-6 slug/(ft·s)
alpha              [0, 1000]              the spin-damping constant of eq. 11 is of
                                          order 1 (R4: 0.16)
k2, k3             [0, 1e12] lb·ft/rad    a steel shaft 1 ft thick and 1 ft long
                                          (1.7e8 lb·ft/rad) is already a rigid
                                          joint; the margin lets a stiffness
                                          approach the rigid limit
                                          (``rigid_connector_frequency``)
c1, c2, c3         0 or [1e-6, 1e8]       below 1e-6 a damper on a massless link
                   lb·ft·s/rad            relaxes within nanoseconds (LACATE's
                                          connectors), which the time response
                                          cannot resolve: give 0
C1_0, C2_0, C3_0   [0, 1e8] lb·s/ft       1e8 lb of drag at 1 ft/s is thousands of
                                          times the weight of the heaviest
                                          balloon train
K0                 [0, 1e8] lb/ft         the buoyancy spring of eq. 6 of a 1e10
                                          ft³ balloon at sea level is about 1e4
                                          lb/ft
P0                 [1e-6, 1e6] lb/ft²     near vacuum to 5 times Venus's surface
                                          pressure
gamma_h            (1, 1.7]               no gas exceeds 5/3 (monatomic); 1.7
                                          leaves room for a rounded 1.67
=================  =====================  ==========================================

A gust pulse (:class:`tbal.highalt.GustPulse`) takes velocities within ±1,000 ft/s (the
strongest winds measured, in tornadoes and jet streams, stay below 450 ft/s), times up
to 10⁶ s (11.6 days, far beyond any gust) and rise and fall times of at least 1 μs (no
gust rises nearly so fast; shorter ramps divide into overflowing accelerations).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..validation import check_array

__all__ = ["Limit", "SYSTEM_LIMITS", "GUST_SPEED_MAX", "GUST_TIME_MAX", "GUST_RAMP_MIN",
           "RELATIVE_SPEED", "DRAG_COEFFICIENT", "AREA", "TRAIN_MASS", "ADDED_MASS_COEFFICIENT",
           "POSITIVE_INERTIA", "check_limit", "check_system_field"]


@dataclass(frozen=True)
class Limit:
    """The valid range of one input.

    Parameters
    ----------
    lo, hi : float
        Bounds (closed unless ``lo_open``).
    unit : str
        Unit of the input.
    reason : str
        Why the range ends there (shown in the error message).
    lo_open : bool
        Whether ``lo`` itself is excluded.
    zero_ok : bool
        Whether 0 is valid below ``lo`` (a term switched off).
    """

    lo: float
    hi: float
    unit: str
    reason: str
    lo_open: bool = False
    zero_ok: bool = False


def _limits(names: tuple[str, ...], limit: Limit) -> dict[str, Limit]:
    return dict.fromkeys(names, limit)


_MASS = Limit(1e-6, 1e6, "slug", "15 mg to 14,600 t, beyond any balloon train")
_LENGTH = Limit(1e-3, 1e5, "ft", "0.01 in to 19 miles, beyond any suspension or balloon")
_INERTIA = Limit(0.0, 1e12, "slug·ft²",
                 "a shell of 1e6 slug and 1,000 ft radius holds 7e11 slug·ft²")
_DAMPING = Limit(1e-6, 1e8, "lb·ft·s/rad",
                 "0 for none; below 1e-6 a damper on a massless link relaxes within "
                 "nanoseconds, faster than the response resolves", zero_ok=True)

#: valid range of every :class:`tbal.highalt.LinkedBalloonSystem` field (reasons above).
SYSTEM_LIMITS: dict[str, Limit] = {
    **_limits(("m0", "m1", "m2", "m3"), _MASS),
    "m0_star": Limit(0.0, 1e7, "slug", "half the air a 1e10 ft³ balloon displaces at sea "
                     "level is 1.2e7 slug"),
    **_limits(("r1", "r2", "r3", "D"), _LENGTH),
    **_limits(("eps1", "eps2", "eps3"), Limit(-1e5, 1e5, "ft",
                                             "the centre of buoyancy lies inside the balloon")),
    **_limits(("I11_1", "I22_1", "I33_1", "I11_star", "I22_star", "I33_star", "I33_2",
               "I11_3", "I22_3", "I33_3"), _INERTIA),
    "g": Limit(0.1, 1000.0, "ft/s²", "every body with an atmosphere, Pluto to Jupiter"),
    "V_b": Limit(1e-6, 1e10, "ft³", "170 times the largest balloon flown"),
    "rho_a": Limit(1e-12, 1.0, "slug/ft³",
                   "far above any float altitude to 8 times Venus's surface air"),
    "rho_h": Limit(0.0, 1.0, "slug/ft³", "no lifting gas is denser than 1 slug/ft³"),
    **_limits(("mu_a", "mu_h"), Limit(1e-10, 1e-3, "slug/(ft·s)",
                                     "gas viscosities lie between 2e-8 and 2e-6 slug/(ft·s)")),
    "alpha": Limit(0.0, 1000.0, "", "the spin-damping constant of eq. 11 is of order 1"),
    **_limits(("k2", "k3"), Limit(0.0, 1e12, "lb·ft/rad",
                                  "a 1-ft steel shaft is already rigid at 1.7e8 lb·ft/rad; "
                                  "use rigid_connector_frequency for the limit")),
    **_limits(("c1", "c2", "c3"), _DAMPING),
    **_limits(("C1_0", "C2_0", "C3_0"), Limit(0.0, 1e8, "lb·s/ft",
                                              "1e8 lb of drag at 1 ft/s is thousands of times "
                                              "the heaviest balloon train's weight")),
    "K0": Limit(0.0, 1e8, "lb/ft", "the buoyancy spring of a 1e10 ft³ balloon at sea level "
                "is about 1e4 lb/ft"),
    "P0": Limit(1e-6, 1e6, "lb/ft²", "near vacuum to 5 times Venus's surface pressure"),
    "gamma_h": Limit(1.0, 1.7, "", "no gas exceeds 5/3 (monatomic)", lo_open=True),
}

#: largest gust velocity magnitude, ft/s (measured winds stay below 450 ft/s).
GUST_SPEED_MAX: float = 1e3
#: longest gust time (delay, width, period), s (11.6 days).
GUST_TIME_MAX: float = 1e6
#: shortest rise or fall time of a gust, s.
GUST_RAMP_MIN: float = 1e-6


#: relative speed of balloon and air, ft/s (as a gust's velocity).
RELATIVE_SPEED = Limit(0.0, GUST_SPEED_MAX, "ft/s", "measured winds stay below 450 ft/s")
#: drag coefficient: up to the sphere fit's value at its smallest Reynolds number.
DRAG_COEFFICIENT = Limit(0.0, 1e14, "", "the sphere drag fit reaches 2.4e13 at Re = 1e-12")
#: projected area, ft² (the diameters' range squared).
AREA = Limit(1e-6, 1e10, "ft²", "the area of a sphere 1e-3 to 1e5 ft across")
#: a mass moving with the balloon (σ0 plus the added mass), slug.
TRAIN_MASS = Limit(1e-6, 1e8, "slug", "four masses of at most 1e6 slug and an added mass of "
                   "at most 1e7 slug")
#: added-mass coefficient k of eq. 8 (1/2 for a sphere).
ADDED_MASS_COEFFICIENT = Limit(0.0, 100.0, "", "added-mass coefficients of bodies are of "
                               "order 1 (a sphere's is 1/2)")
#: a moment of inertia that must be positive, slug·ft².
POSITIVE_INERTIA = Limit(1e-12, 1e12, "slug·ft²", "smaller is no body; larger, see the "
                         "inertias' range")


def check_system_field(name: str, value: float) -> float:
    """Check one :class:`tbal.highalt.LinkedBalloonSystem` field against :data:`SYSTEM_LIMITS`.

    Parameters
    ----------
    name : str
        Field name (a key of :data:`SYSTEM_LIMITS`).
    value : float
        The value, in the field's unit.

    Returns
    -------
    float
        ``value`` as a float.

    Raises
    ------
    ValueError
        If ``value`` is not a finite scalar inside the field's range; the message names
        the field, its range and unit, and the reason for the range.
    """
    lim = SYSTEM_LIMITS[name]
    if np.ndim(value) != 0:
        raise ValueError(f"{name} must be a scalar; got shape {np.shape(value)}")
    return float(check_limit(value, name, lim))


def check_limit(value: Any, name: str, limit: Limit) -> np.ndarray:
    """Check that every element of ``value`` is finite and inside ``limit``.

    Parameters
    ----------
    value : float or array_like
        The input, in ``limit.unit``.
    name : str
        Parameter name used in the error message.
    limit : Limit
        Its valid range.

    Returns
    -------
    ndarray
        ``value`` as a float array.

    Raises
    ------
    ValueError
        Naming the parameter, its range and unit, and the reason for the range.
    """
    arr = check_array(value, name, unit=limit.unit)
    inside = arr if not limit.zero_ok else arr[arr != 0.0]
    try:
        check_array(inside, name, limit.lo, limit.hi, lo_open=limit.lo_open, unit=limit.unit)
    except ValueError as exc:
        msg = str(exc)
        if limit.zero_ok:
            msg = msg.replace(" must lie in ", " must be 0 or lie in ", 1)
        raise ValueError(f"{msg} ({limit.reason})") from None
    return arr
