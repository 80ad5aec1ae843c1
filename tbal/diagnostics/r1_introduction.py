"""Diagnostics of the R1 §I chapter: standard-atmosphere air data at one altitude."""

from __future__ import annotations

import pandas as pd

from .. import atmosphere

__all__ = ["AIR_DATA", "air_data"]

#: quantities of :func:`air_data`, with their units.
AIR_DATA: tuple[str, ...] = ("temperature_k", "pressure_lb_ft2", "density_slug_ft3",
                             "density_ratio", "helium_unit_lift_lb_ft3")


def air_data(altitude_ft: float, purity: float) -> pd.Series:
    """1962 standard-atmosphere air data and unit helium lift at one altitude.

    Parameters
    ----------
    altitude_ft : float
        Altitude, ft.
    purity : float
        Helium purity, fraction in (0, 1].

    Returns
    -------
    pandas.Series
        Index :data:`AIR_DATA`: temperature (K), pressure (lb/ft²), density
        (slug/ft³), density ratio ρ/ρ₀ and unit helium lift (lb/ft³).
    """
    return pd.Series([float(atmosphere.temperature(altitude_ft)),
                      float(atmosphere.pressure(altitude_ft)),
                      float(atmosphere.density(altitude_ft)),
                      float(atmosphere.density_ratio(altitude_ft)),
                      float(atmosphere.helium_unit_lift(altitude_ft, purity))], index=list(AIR_DATA))
