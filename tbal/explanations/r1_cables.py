"""Why R1 §V, §VII and App. I rows differ from the report (Tables VIII, IX, XIV, cable text).

Plain strings used by :mod:`tbal.reproductions.r1_cables`.
"""

from __future__ import annotations

__all__ = [
    "VIII_COMMERCIAL_LINE",
    "IX_JACKET_SCATTER",
    "IX_5000_SLIP",
    "XIV_DOWNWIND",
    "XIV_BJ60_TENSION",
    "XIV_NOLARO_CURVES",
    "TEXT_POSITION_ERROR",
    "TEXT_TENSION_ERROR",
    "TEXT_CD_LENGTH",
    "TEXT_CD_DOWNWIND",
]

VIII_COMMERCIAL_LINE = ("commercial line: the catalogue weight departs from the Table IX yarn and "
                        "jacket constants (nominal jacket thickness)")
IX_JACKET_SCATTER = ("the printed jacket weights scatter by up to 5.5 % about "
                     "K (D² − d²) G with K = 340.5 (their totals agree within 1 %)")
IX_5000_SLIP = ("the 5,000 lb row was figured with N = 14.5 instead of 5,000/334.5 = 14.95 "
                "(see errata); its d, D and weights follow the slip")
XIV_DOWNWIND = ("x runs 1-2 % above the printout at every altitude of the 10,000 and "
                "20,000 ft systems; the printout's own wind between its 1,000-ft points "
                "above 5,000 ft and its step are not given")
XIV_BJ60_TENSION = ("with normal drag only T = T_top − w Δh: 2,287 − 0.056 × Δh gives "
                    "2,007 and 1,727 lb, the printout 2,036 and 1,761 — its tensions imply "
                    "a top tension about 27 lb above Table XII's 2,287 lb")
XIV_NOLARO_CURVES = ("the report's tethers follow its Figs 35/36 curves, up to 2 % (diameter) "
                     "and 3 % (weight) from the Table IX formulas")
TEXT_POSITION_ERROR = ("R1's figure is a bound from its own test case; the scheme as printed is "
                       "first order and 50x more accurate here (0.07 % against the converged "
                       "solution in the operational wind)")
TEXT_TENSION_ERROR = ("with no wind the scheme's node tensions are exact; against the converged "
                      "solution in the operational wind the error is 0.02 %")
TEXT_CD_LENGTH = ("R1's 1-2 % is below what its own Table XIV implies: the cable supplies "
                  "30-59 % of the ground horizontal tension, so 36 % more cable drag moves "
                  "the cable much further")
TEXT_CD_DOWNWIND = "as above: 9-27 % by system (the heavy, thin Amgal ropes least)"
