"""R4's two gust cases (its Fig. 5), read from the published tables.

A case builder: it reads :mod:`tbal.published` and hands the physics a
:class:`~tbal.highalt.gusts.GustPulse`.  It imports nothing from the model, so the
model can accept a case number (``system.gust_response(1, 1)``) without a cycle.
"""

from __future__ import annotations

from functools import lru_cache

from .. import published
from ..units import FT_M
from .gusts import GustPulse

__all__ = ["gust_case"]


def gust_case(case: int) -> GustPulse:
    """R4's gust pulse for its case 1 or 2 (Fig. 5), velocities converted to ft/s.

    Parameters
    ----------
    case : int
        1 or 2.

    Returns
    -------
    GustPulse
    """
    if case not in (1, 2):
        raise ValueError(f"case must be 1 or 2 (R4 Fig. 5); got {case!r}")
    return _gust_case(int(case))


@lru_cache(maxsize=2)
def _gust_case(case: int) -> GustPulse:
    v = published.wide("R4", "fig_5")[f"case_{case}"].astype(float).to_dict()
    return GustPulse(vorig=v["vorig"] / FT_M, vpeak=v["vpeak"] / FT_M, tdelay=v["tdelay"],
                     trise=v["trise"], width=v["width"], tfall=v["tfall"],
                     trepeat=v["trepeat"])
