"""R4's idealized LACATE system, built from its Table 1 (a case builder).

This module reads :mod:`tbal.published`: R4 Table 1 (US customary column) gives every
field of :class:`~tbal.highalt.model.LinkedBalloonSystem` it prints, and
:func:`lacate` documents and sets the four it does not.
"""

from __future__ import annotations

from dataclasses import fields
from functools import lru_cache

from scipy.optimize import brentq

from .. import atmosphere, published
from ..validation import check_positive
from .model import LinkedBalloonSystem

__all__ = ["float_pressure", "lacate"]


def float_pressure(rho_a: float) -> float:
    """Pressure of the 1962 U.S. Standard Atmosphere where its density equals ``rho_a``.

    Parameters
    ----------
    rho_a : float
        Air density, slug/ft³.

    Returns
    -------
    float
        Pressure, lb/ft².
    """
    rho = float(check_positive(rho_a, "rho_a", "slug/ft³"))
    lo, hi = 0.0, atmosphere.MAX_ALTITUDE_FT
    d_lo, d_hi = atmosphere.density(lo), atmosphere.density(hi)
    if not d_hi <= rho <= d_lo:
        raise ValueError(f"rho_a must lie in [{d_hi:.4g}, {d_lo:.4g}] slug/ft³ (0 to "
                         f"{hi:g} ft); got {rho:g}")
    h = brentq(lambda z: atmosphere.density(z) - rho, lo, hi, xtol=1e-6)
    return float(atmosphere.pressure(h))


@lru_cache(maxsize=1)
def _lacate_inputs() -> tuple[tuple[str, float], ...]:
    t1 = published.table("R4", "1")
    us = t1[t1["column"] == "us"]
    values = dict(zip(us["row"], us["value"].astype(float)))
    values.update(I33_2=0.0, k3=values["k2"], P0=float_pressure(values["rho_a"]),
                  gamma_h=5.0 / 3.0)
    return tuple(values.items())


def lacate(**changes: float) -> LinkedBalloonSystem:
    """R4's idealized LACATE system (Table 1), optionally with fields changed.

    Four inputs R4 does not print are set as follows:

    * ``I33_2 = 0``: the suspension link is point masses on a line (idealization 1);
    * ``k3 = k2``: the platform hangs from a ring-and-clevis connector like the
      suspension's (R4 says all links were so connected but prints no k(3));
    * ``P0``: the 1962 standard-atmosphere pressure where the density equals ρ_a;
    * ``gamma_h = 5/3`` (helium).

    Parameters
    ----------
    **changes : float
        Fields to change (see :class:`LinkedBalloonSystem`).

    Returns
    -------
    LinkedBalloonSystem
    """
    values = dict(_lacate_inputs())
    values.update(changes)
    names = {f.name for f in fields(LinkedBalloonSystem)}
    unknown = set(values) - names
    if unknown:
        raise ValueError(f"unknown LinkedBalloonSystem fields: {sorted(unknown)}")
    return LinkedBalloonSystem(**values)
