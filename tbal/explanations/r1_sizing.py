"""Why R1 §II, §VI and App. II rows differ from the report (Tables VII, XII and §VI).

Plain strings and ``str.format`` templates used by :mod:`tbal.reproductions.r1_sizing`.
"""

from __future__ import annotations

__all__ = [
    "VII_SHARED_OPERATING_TIME",
    "XII_AMGAL_SIZE",
    "XII_NOLARO_DIAMETER",
    "XII_WEIGHT",
    "XII_BJ_COEFFICIENTS",
    "XII_LOADS",
    "SEC6_SELECTED_VOLUME",
    "SEC6_MINIMUM_READ_OFF",
    "SEC6_EXCESS_700K",
    "SEC6_EXCESS_ROUNDED",
]

VII_SHARED_OPERATING_TIME = (
    "the Vee and the 1649 share one calibrated operating time; the 1649 runs "
    "1-3 % light, the Vee 1.6-1.7 % heavy (the 1649's trim angles are the BJ's)")

#: template: ``shortfall`` is :data:`tbal.sizing.R1_AMGAL_SHORTFALL`.
XII_AMGAL_SIZE = ("Amgal size chosen with R1's own tolerance (up to "
                  "{shortfall:.0%} short of 1.5 T, see errata)")
XII_NOLARO_DIAMETER = "NOLARO diameter from the Table IX construction at the computed strength"
XII_WEIGHT = ("App. II weight with the calibrated operating time and ballonet "
              "(±3 % over Tables VII and XII); L_S is the small difference gross − W_B − P")
XII_BJ_COEFFICIENTS = ("BJ coefficients from one C_L line and C_D parabola through six "
                       "back-calculated trims (scatter ±2.4 %); L_S carries the weight error")
XII_LOADS = "loads carry the balloon-weight error through L_S"

SEC6_SELECTED_VOLUME = "largest volume the 1/4-in rope serves; R1 chose this balloon"
SEC6_MINIMUM_READ_OFF = ("R1 quotes a round figure read off its Figure 38; tbal's crossing of L_S "
                         "and the 1/4-in rope weight lies 1,500 ft³ higher")
SEC6_EXCESS_700K = ("excess buoyancy flattens near 10 %: a 1.8 % heavier balloon at 700,000 ft³ "
                    "would give R1's 10 %; R1 read the figure, tbal computes 8.9 %")
SEC6_EXCESS_ROUNDED = "R1 rounds to 'approximately 6 percent'"
