"""Diagnostics of the R1 §I chapter: standard-atmosphere air data at one altitude."""

from __future__ import annotations

import pandas as pd

from .. import atmosphere

__all__ = ["AIR_DATA", "air_data", "differences"]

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


def differences(card: pd.DataFrame) -> pd.DataFrame:
    """The rows outside their asserted agreement, one line per table, basis and reason.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard` (one or several tables concatenated).

    Returns
    -------
    pandas.DataFrame
        Columns ``table, basis, rows, error (%)`` (the range of relative errors, %),
        ``example`` (the first row's item) and ``why`` (the rows' explanation).
    """
    cols = ["table", "basis", "rows", "error (%)", "example", "why"]
    out = card[~card["within"]]
    if out.empty:
        return pd.DataFrame(columns=cols)
    g = (out.assign(err=100 * out["rel_error"])
         .groupby(["table", "basis", "explanation"], sort=False)
         .agg(rows=("item", "size"), lo=("err", "min"), hi=("err", "max"), example=("item", "first"))
         .reset_index())
    g["error (%)"] = [f"{lo:.2g}" if f"{lo:.2g}" == f"{hi:.2g}" else f"{lo:.2g}-{hi:.2g}"
                      for lo, hi in zip(g["lo"], g["hi"])]
    return g.rename(columns={"explanation": "why"})[cols]
