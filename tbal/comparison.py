"""A published number next to the value tbal computes for it, and the registry of reproductions.

A *reproduction* is a function registered with :func:`register` for one
(report, table); it returns :class:`Comparison` rows.  The reproductions live in
:mod:`tbal.reproductions` and import this module; :mod:`tbal.scorecard` runs them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable

import numpy as np

__all__ = ["Comparison", "Reproduction", "REGISTRY", "register"]


@dataclass(frozen=True)
class Comparison:
    """One published number next to the value ``tbal`` computes for it.

    Parameters
    ----------
    report : str
        Report id (``"R1"`` .. ``"R4"``).
    table : str
        Table (or text passage) id.
    item : str
        What is compared, e.g. ``"5000 ft density"``.
    published : float
        The report's value (corrected where listed in the errata).
    computed : float
        ``tbal``'s value for the same case.
    unit : str
        Unit of both values.
    tolerance : float
        Largest acceptable relative error (absolute where ``published`` is 0).
    explanation : str
        Why the row differs, where it does by more than "close".
    """

    report: str
    table: str
    item: str
    published: float
    computed: float
    unit: str
    tolerance: float
    explanation: str = ""

    @property
    def rel_error(self) -> float:
        """Relative error |computed − published| / |published| (absolute if published is 0)."""
        diff = abs(float(self.computed) - float(self.published))
        if not np.isfinite(diff):
            return float("inf")
        scale = abs(float(self.published))
        return diff / scale if scale > 0 else diff


Reproduction = Callable[[], Iterable[Comparison]]
#: every registered reproduction: "module.function" -> (report, table, function).
REGISTRY: dict[str, tuple[str, str, Reproduction]] = {}


def register(report: str, table: str) -> Callable[[Reproduction], Reproduction]:
    """Decorator registering a reproduction for one (report, table).

    Parameters
    ----------
    report : str
        Report id.
    table : str
        Table id.

    Returns
    -------
    callable
        The decorator; the function it decorates takes no arguments and returns
        an iterable of :class:`Comparison`.
    """

    def deco(fn: Reproduction) -> Reproduction:
        REGISTRY[f"{fn.__module__}.{fn.__qualname__}"] = (report, table, fn)
        return fn

    return deco
