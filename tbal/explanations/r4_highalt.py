"""Why the R4 rows differ from the report.

The texts carried by the rows of :mod:`tbal.reproductions.r4_highalt`.
"""

from __future__ import annotations

__all__ = ["K0_HELIUM", "K0_AIR", "MODE_2_FREQUENCY"]

#: K(0) with helium's ratio of specific heats (the "off" row of Table 1).
K0_HELIUM: str = (
    "eq. 6 with helium's ratio of specific heats 5/3 and the 1962-atmosphere pressure at "
    "rho_a gives 0.160 lb/ft; R4's 0.12 follows with the ratio for air, 1.4 (next row)"
)

#: K(0) with the ratio for air (the "fair" row of Table 1).
K0_AIR: str = "R4 prints two figures (0.12 ± 0.005, i.e. ± 4 %); P0 is not printed in R4"

#: Table 2's mode-2 frequency, printed to two decimals.
MODE_2_FREQUENCY: str = "printed to two decimals; 2π/46.1 s = 0.136 rad/s"
