"""Named unit-conversion constants.

This is the only place in :mod:`tbal` where conversion factors live.  Every
constant converts *from* the unit in its name *to* SI, e.g. ``FT_M`` metres
per foot, so ``length_m = length_ft * FT_M``.
"""

from __future__ import annotations

__all__ = [
    "FT_M",
    "IN_FT",
    "LB_N",
    "SLUG_KG",
    "KNOT_FPS",
    "KNOT_MS",
    "PSF_PA",
    "G0_MS2",
    "G0_FPS2",
    "SLUG_FT3_KG_M3",
    "DEG",
    "kelvin_to_rankine",
]

#: metres per international foot (exact).
FT_M: float = 0.3048
#: feet per inch (exact).
IN_FT: float = 1.0 / 12.0
#: newtons per pound-force (exact, from the avoirdupois pound and g0).
LB_N: float = 4.4482216152605
#: standard gravity, m/s^2 (exact).
G0_MS2: float = 9.80665
#: standard gravity, ft/s^2.
G0_FPS2: float = G0_MS2 / FT_M
#: kilograms per slug (1 lbf s^2 / ft).
SLUG_KG: float = LB_N / FT_M
#: feet per second per knot (1 knot = 1852 m / 3600 s).
KNOT_FPS: float = 1852.0 / 3600.0 / FT_M
#: metres per second per knot.
KNOT_MS: float = 1852.0 / 3600.0
#: pascals per pound-force per square foot.
PSF_PA: float = LB_N / FT_M**2
#: kg/m^3 per slug/ft^3.
SLUG_FT3_KG_M3: float = SLUG_KG / FT_M**3
#: radians per degree.
DEG: float = 3.141592653589793 / 180.0


def kelvin_to_rankine(temperature_k: float) -> float:
    """Convert a temperature from kelvin to degrees Rankine.

    Parameters
    ----------
    temperature_k : float or array_like
        Absolute temperature, K.

    Returns
    -------
    float or ndarray
        Absolute temperature, °R.
    """
    return temperature_k * 1.8
