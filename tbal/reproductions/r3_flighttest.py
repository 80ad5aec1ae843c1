"""R3 §IV–V: the flight-test log and the comparison of measured and predicted motion.

The cases behind these rows (systems, releases, gust responses, thresholds) live in
:mod:`tbal.diagnostics.r3_runs` and are re-exported here.
"""

from __future__ import annotations

import numpy as np

from .. import flighttest as ft
from .. import published
from ..comparison import Comparison, register
from ..diagnostics.r3_runs import (  # noqa: F401  (re-exported: importable from here as before)
    NONLINEAR_BRACKET, NONLINEAR_XTOL, gust_cycle_frequency, gust_response, linear_threshold,
    nonlinear_threshold, program_system, run3_release, run5_pitch_fit, run5_release, system,
)

__all__ = [
    "system",
    "run5_release",
    "run3_release",
    "run5_pitch_fit",
    "program_system",
    "gust_response",
    "gust_cycle_frequency",
    "linear_threshold",
    "nonlinear_threshold",
]

_RUNS_WITH_TENSIONS = (1, 2, 3, 5)


def _c(row: str, column: str) -> float:
    return published.value("R3", "comparison", row, column)


@register("R3", "sec_IV")
def section_iv() -> list[Comparison]:
    """R3 §IV (table id ``sec_IV``, distinct from Table IV): the tether was payed
    out until its tension was halved before each release.

    Returns
    -------
    list of Comparison
    """
    rows = []
    for run in _RUNS_WITH_TENSIONS:
        rows.append(
            Comparison(
                "R3",
                "sec_IV",
                f"run {run} tension before release / after release",
                _c("release", "tension_fraction"),
                ft.release_tension_ratio(run),
                "",
                0.30,
                "§IV says 'reduced to one half'; the log's tensions after release fluctuate "
                "by ±5-20 % and the pre-release tension is rounded to 100 lb, so the halving is nominal",
            )
        )
    return rows


@register("R3", "comparison")
def section_v() -> list[Comparison]:
    """R3 §V: predicted and measured frequencies, damping and the damping threshold.

    Returns
    -------
    list of Comparison
    """
    lon5 = system(5).longitudinal().first_modes().query("imag > 0").iloc[0]
    lat_prog = program_system().lateral().first_modes().query("imag > 0").iloc[0]
    lat_real = system(3).lateral().first_modes().query("imag > 0").iloc[0]
    zeta = _c("run 3 lateral", "predicted_damping_ratio")
    x1, x2 = _c("run 3 lateral", "measured_amplitude_first"), _c("run 3 lateral", "measured_amplitude_second")
    f_cycle = gust_cycle_frequency(True)
    lo, hi = nonlinear_threshold()
    r3_lo, r3_hi = _c("damping sensitivity", "unstable_between_low"), _c("damping sensitivity", "unstable_between_high")
    gust, wind = _c("side gust", "speed"), _c("side gust", "steady_wind")
    C = Comparison
    return [
        C("R3", "comparison", "run 5 first longitudinal mode, damped frequency (predicted)",
          _c("run 5 longitudinal", "predicted_damped_frequency"), float(lon5.damped_frequency), "rad/s", 0.02),
        C("R3", "comparison", "run 5 pitch frequency: measured vs simulated",
          _c("run 5 longitudinal", "measured_pitch_frequency"), run5_pitch_fit().damped_frequency_rad_s,
          "rad/s", 0.20,
          "a measured value read from R3's Fig. 11 set against the simulation: R3 found its own prediction "
          "(0.1132) 13 % high as well; the flight was more damped and coupled with yaw"),
        C("R3", "comparison", "run 3 first lateral mode, damped frequency (R3 program wind)",
          _c("run 3 lateral", "predicted_damped_frequency"), float(lat_prog.damped_frequency), "rad/s", 0.02),
        C("R3", "comparison", "run 3 first lateral mode, damping ratio (R3 program wind)",
          zeta, float(lat_prog.damping_ratio), "", 0.10,
          "the damping of the first lateral mode depends on the point where sideslip and dynamic pressure "
          "are taken (see the stability chapters)"),
        C("R3", "comparison", "run 3 lateral frequency: measured vs predicted at the real wind",
          _c("run 3 lateral", "measured_frequency"), float(lat_real.damped_frequency), "rad/s", 0.30,
          f"at the {system(3).equilibrium().wind_fps:.0f} ft/s wind the balloon really flew in, the first "
          f"lateral mode is damped to ζ = {lat_real.damping_ratio:.2f} and its damped frequency falls; "
          "R3's 0.069 rad/s is for the 6 ft/s its lateral program used"),
        C("R3", "comparison", "log decrement for ζ = 0.264",
          _c("run 3 lateral", "predicted_log_decrement"), ft.log_decrement(zeta), "", 0.005),
        C("R3", "comparison", "amplitude ratio for ζ = 0.264",
          _c("run 3 lateral", "predicted_amplitude_ratio"), ft.amplitude_ratio(zeta), "", 0.005),
        C("R3", "comparison", "measured amplitude ratio 137/62",
          _c("run 3 lateral", "measured_amplitude_ratio"), x1 / x2, "", 0.005),
        C("R3", "comparison", "simulated cycle after the 40 s gust: frequency",
          _c("gust response", "simulated_frequency"), f_cycle, "rad/s", 0.05),
        C("R3", "comparison", "simulated cycle after the 40 s gust: period",
          _c("gust response", "simulated_period"), ft.period_from_frequency(f_cycle), "s", 0.05),
        C("R3", "comparison", "measured cycle: 90 s period as a frequency",
          _c("gust response", "measured_frequency"),
          ft.frequency_from_period(_c("gust response", "measured_period")), "rad/s", 0.005),
        C("R3", "comparison", "3 ft/s side gust on 17 ft/s as a shift of wind azimuth",
          _c("side gust", "equivalent_azimuth_shift"), float(np.degrees(np.arctan2(gust, wind))), "deg", 0.02),
        C("R3", "comparison", "lateral damping scale at which the simulation turns unstable",
          0.5 * (r3_lo + r3_hi), 0.5 * (lo + hi), "", 0.50,
          "R3 puts it between 81 and 85 %; the model diverges (the balloon turns away from the wind after "
          "the initial yaw rate of −2.7°/s) only below about half the estimated damping. The threshold "
          "depends on the initial yaw rate and on the static yaw data beyond ±20° sideslip, which R3 "
          "extrapolated (its Fig. 19, not printed) and tbal extends linearly"),
    ]
