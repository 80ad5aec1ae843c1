"""Balloon/cable systems and their static sizing (R1 §VI).

=====================================================  ==============================
R1                                                     module
=====================================================  ==============================
§I, §V, §VI design rules: tether kinds, factors of     :mod:`.rules` (``safety_factor``)
safety, the tether sized to a strength
§VI Table XII system summaries with the Table XIV      :mod:`.summaries` (``system``,
cable                                                  ``systems``)
§VI Figs 37-41 static solution and minimum volume;     :mod:`.static` (``size``,
Amgal size ranges                                      ``minimum_static_volume``)
§VI minimum volumes of many design points at once      :mod:`.batch`
                                                       (``minimum_static_volumes``)
=====================================================  ==============================

Units: ft, ft³, lb, knots.
"""

from . import batch, rules, static, summaries
from .rules import (TETHER_KINDS, R1_AMGAL_SHORTFALL, safety_factor)
from .static import (StaticSolution, static_solution, minimum_static_volume, SizingResult, size, amgal_size_ranges,
                     sizing_result)
from .batch import VolumeSweep, minimum_static_volumes
from .summaries import (SystemSummary, system, systems)

__all__ = [
    "TETHER_KINDS",
    "R1_AMGAL_SHORTFALL",
    "safety_factor",
    "SystemSummary",
    "system",
    "systems",
    "StaticSolution",
    "static_solution",
    "minimum_static_volume",
    "SizingResult",
    "size",
    "sizing_result",
    "amgal_size_ranges",
    "VolumeSweep",
    "minimum_static_volumes",
]
