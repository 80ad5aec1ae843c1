"""R1's design rules for a balloon/cable system (R1 §I, §V, §VI): the tether constructions,
their factors of safety on the survival tension, and the tether sized to a required strength.

Shared by the system summaries (:mod:`tbal.sizing.summaries`) and the static
sizing search (:mod:`tbal.sizing`).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from .. import r1_inputs
from ..cable import tethers
from ..units import IN_FT
from ..validation import check_range

__all__ = [
    "held_tether",
    "volume_range_checked",
    "TETHER_KINDS",
    "R1_AMGAL_SHORTFALL",
    "tether_kind_checked",
    "design_inputs",
    "safety_factor",
    "sized_tether",
]

#: shortfall allowance that reproduces R1's Amgal-Monitor selections: R1 pairs
#: sizes up to 2.7 % weaker than 1.5 × its survival tension (Table XII), and
#: tbal's BJ survival loads run up to 1-2 % above the printed ones.
R1_AMGAL_SHORTFALL: float = 0.05
#: tether constructions of R1 §V.
TETHER_KINDS: tuple[str, ...] = ("nolaro", "amgal")
def tether_kind_checked(tether_kind: str) -> str:
    """Check a tether construction name.

    Parameters
    ----------
    tether_kind : str
        One of :data:`TETHER_KINDS`.

    Returns
    -------
    str
        The name, unchanged.

    Raises
    ------
    ValueError
        If the name is not one of :data:`TETHER_KINDS`.
    """
    if tether_kind not in TETHER_KINDS:
        raise ValueError(f"tether_kind must be one of {', '.join(TETHER_KINDS)}; got {tether_kind!r}")
    return tether_kind


def design_inputs(altitude_ft: float, payload_lb: float, amgal_shortfall: float
                  ) -> tuple[float, float, float]:
    """Check the design altitude, payload and allowed Amgal shortfall of a sizing.

    Parameters
    ----------
    altitude_ft : float
        Design altitude, ft, in [0, 60,000].
    payload_lb : float
        Payload, lb (≥ 0).
    amgal_shortfall : float
        Fraction in [0, 0.1] by which a listed Amgal size may fall short of SF × T.

    Returns
    -------
    tuple of float
        ``(altitude_ft, payload_lb, amgal_shortfall)`` as floats.

    Raises
    ------
    ValueError
        If a value is outside its range.
    """
    return (
        check_range(altitude_ft, "altitude_ft", 0.0, 60_000.0, "ft"),
        check_range(payload_lb, "payload_lb", 0.0, np.inf, "lb"),
        check_range(amgal_shortfall, "amgal_shortfall", 0.0, 0.1),
    )


def safety_factor(tether_kind: str) -> float:
    """Tether factor of safety on the survival tension (R1 §I: NOLARO 2.0, Amgal 1.5).

    Parameters
    ----------
    tether_kind : {"nolaro", "amgal"}
        Tether construction.

    Returns
    -------
    float
    """
    return r1_inputs.design_safety_factor(tether_kind_checked(tether_kind))


@lru_cache(maxsize=1)
def _nolaro_limit_lb() -> float:
    """Strongest NOLARO rope :func:`tbal.cable.tethers.nolaro_construction` accepts, lb."""
    lo, hi = 1.0, 1.0e7
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        try:
            tethers.nolaro_construction(mid)
            lo = mid
        except ValueError:
            hi = mid
    return lo


def sized_tether(tether_kind: str, required_lb: ArrayLike, shortfall: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Breaking strength, diameter and weight of the tether sized to a required strength.

    NOLARO: at exactly the required strength, as R1 read its Table IX inside the
    table's range and from the Table IX relations beyond it
    (:func:`tbal.cable.tethers.nolaro_properties`, ``rule="auto"``); Amgal-Monitor:
    the first listed size (Table XI) whose strength reaches the requirement
    less the allowed shortfall.

    Parameters
    ----------
    tether_kind : {"nolaro", "amgal"}
        Tether construction.
    required_lb : array_like
        Required breaking strength, lb.
    shortfall : float
        Fraction by which an Amgal size may fall short of the requirement.

    Returns
    -------
    tuple of ndarray
        Breaking strength (lb), diameter (ft) and weight (lb/ft); ``inf`` for
        all three where no construction is strong enough.
    """
    req = np.asarray(required_lb, dtype=float)
    if tether_kind == "nolaro":
        ok = req <= _nolaro_limit_lb()
        d_in, w_kft = tethers.nolaro_properties(np.where(ok, req, 1.0), rule="auto")
        wt = np.where(ok, w_kft / 1000.0, np.inf)
        dia = np.where(ok, d_in * IN_FT, np.inf)
        return np.where(ok, req, np.inf), dia, wt
    sizes = tethers.amgal_sizes()
    bs = sizes["breaking_strength_lb"].to_numpy()
    idx = np.searchsorted(bs, req * (1.0 - shortfall), side="left")
    ok = idx < len(bs)
    j = np.minimum(idx, len(bs) - 1)
    strength = np.where(ok, bs[j], np.inf)
    dia = np.where(ok, sizes["diameter_in"].to_numpy()[j] * IN_FT, np.inf)
    wt = np.where(ok, sizes["weight_lb_per_kft"].to_numpy()[j] / 1000.0, np.inf)
    return strength, dia, wt


def held_tether(tether_kind: str, tether_strength_lb: float) -> tethers.Tether:
    """The tether a sizing holds at a given breaking strength (``tether_strength_lb``).

    Parameters
    ----------
    tether_kind : {"nolaro", "amgal"}
        Tether construction (checked).
    tether_strength_lb : float
        Breaking strength, lb: NOLARO from R1 Table IX (outside it, its construction
        relations) or the Amgal size of this strength.

    Returns
    -------
    tbal.cable.tethers.Tether

    Raises
    ------
    ValueError
        Naming ``tether_strength_lb`` when no such tether exists.
    """
    try:
        return (tethers.amgal(tether_strength_lb) if tether_kind == "amgal"
                else tethers.nolaro(tether_strength_lb, rule="auto"))
    except ValueError as exc:  # name the caller's argument, not the tether's
        raise ValueError(f"tether_strength_lb: {exc}") from None


def volume_range_checked(volume_range_ft3: tuple[float, float]) -> tuple[float, float]:
    """The volumes a sizing searches, ft³, checked increasing and positive.

    Parameters
    ----------
    volume_range_ft3 : tuple of float
        (lowest, highest) volume, ft³.

    Returns
    -------
    tuple of float

    Raises
    ------
    ValueError
        Naming ``volume_range_ft3`` unless 0 < lowest < highest.
    """
    lo, hi = (float(x) for x in volume_range_ft3)
    if not 0.0 < lo < hi:
        raise ValueError(f"volume_range_ft3 must be increasing and positive, got {volume_range_ft3!r}")
    return lo, hi
