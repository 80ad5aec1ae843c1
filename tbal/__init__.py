"""tbal — tethered and high-altitude balloon analysis.

Reproduces four reports: R1 (Goodyear 1971, definition of tethered balloon
systems), R2 (NASA Langley 1973, stability parameters), R3 (Goodyear 1973,
dynamic behaviour and flight test) and R4 (LACATE generalized model).
"""

from . import atmosphere, published, scorecard, units, wind
from .atmosphere import (
    density,
    density_ratio,
    helium_unit_lift,
    indicated_airspeed,
    pressure,
    temperature,
)
from .wind import TabulatedWind, operational_wind_knots, survival_wind_knots

__version__ = "0.1.0"

__all__ = [
    "atmosphere",
    "published",
    "scorecard",
    "units",
    "wind",
    "density",
    "density_ratio",
    "helium_unit_lift",
    "indicated_airspeed",
    "pressure",
    "temperature",
    "TabulatedWind",
    "operational_wind_knots",
    "survival_wind_knots",
]
