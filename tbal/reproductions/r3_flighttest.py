"""R3 §IV–V: the flight-test log and the comparison of measured and predicted motion."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .. import flighttest as ft
from .. import published
from .. import simulate as sim
from ..scorecard import Comparison, register
from ..tethered import TetheredBalloon, flight_test_system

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
#: bracket and resolution of the nonlinear damping-threshold search.
NONLINEAR_BRACKET = (0.4, 0.6)
NONLINEAR_XTOL = 0.05


def _c(row: str, column: str) -> float:
    return published.value("R3", "comparison", row, column)


@lru_cache(maxsize=None)
def system(run: int, n_links: int = 3, wind_scale: float = 1.0, program_wind: bool = False) -> TetheredBalloon:
    """A flight-test system; with ``program_wind`` as R3's lateral programs saw the air.

    Parameters
    ----------
    run : int
        Test run (1-5).
    n_links : int
        Tether links.
    wind_scale : float
        Factor on the wind profile.
    program_wind : bool
        Take wind and density as R3's lateral programs did
        (:func:`tbal.simulate.r3_lateral_program_conditions`).

    Returns
    -------
    TetheredBalloon
    """
    s = flight_test_system(run, n_links=n_links, wind_scale=wind_scale)
    return sim.r3_lateral_program_conditions(s) if program_wind else s


def program_system() -> TetheredBalloon:
    """Run 3 with wind and density as R3's lateral programs took them.

    Returns
    -------
    TetheredBalloon
    """
    return system(3, program_wind=True)


@lru_cache(maxsize=None)
def run5_release(n_links: int = 3, wind_scale: float = 1.0, duration_s: float = 300.0) -> sim.Simulation:
    """R3 Fig. 11 case: run 5 released 150 ft aft.

    Parameters
    ----------
    n_links : int
        Tether links.
    wind_scale : float
        Factor on the wind profile.
    duration_s : float
        Length of the simulation, s.

    Returns
    -------
    Simulation
    """
    return sim.r3_run5_release(system(5, n_links, wind_scale), duration_s)


@lru_cache(maxsize=None)
def run5_pitch_fit(n_links: int = 3, wind_scale: float = 1.0, duration_s: float = 300.0) -> ft.DampedSinusoidFit:
    """Damped-sinusoid fit of the simulated run-5 balloon pitch from 5 s on.

    Parameters
    ----------
    n_links : int
        Tether links.
    wind_scale : float
        Factor on the wind profile.
    duration_s : float
        Length of the simulation, s.

    Returns
    -------
    DampedSinusoidFit
        Fit of θ(t), rad.
    """
    r = run5_release(n_links, wind_scale, duration_s)
    m = r.t_s >= 5.0
    return ft.fit_damped_sinusoid(r.t_s[m], r.coordinate("theta")[m])


@lru_cache(maxsize=None)
def run3_release(program_wind: bool = False, side_gust_fps: float = 0.0, n_links: int = 3,
                 wind_scale: float = 1.0, duration_s: float = 300.0) -> sim.Simulation:
    """R3 Figs 13 and 15 case: run 3 released 150 ft to the right.

    Parameters
    ----------
    program_wind : bool
        Use R3's lateral-program air (see :func:`system`).
    side_gust_fps : float
        Constant side gust from t = 0, ft/s.
    n_links : int
        Tether links.
    wind_scale : float
        Factor on the wind profile.
    duration_s : float
        Length of the simulation, s.

    Returns
    -------
    Simulation
    """
    return sim.r3_run3_release(system(3, n_links, wind_scale, program_wind), duration_s,
                               side_gust_fps=side_gust_fps)


def gust_response(program_wind: bool = True, scale: float = 1.0, max_yaw_deg: float | None = None,
                  n_links: int = 3, wind_scale: float = 1.0, gust_fps: float | None = None,
                  duration_s: float = 237.0) -> sim.Simulation:
    """R3 Figs 17/18 case: run 3 from 63 s with a 40 s side gust (to 300 s by default).

    Parameters
    ----------
    program_wind : bool
        Use R3's lateral-program air (see :func:`system`).
    scale : float
        Factor on the six lateral damping derivatives.
    max_yaw_deg : float, optional
        Stop when |ψ| reaches this yaw, degrees.
    n_links : int
        Tether links.
    wind_scale : float
        Factor on the wind profile.
    gust_fps : float, optional
        Side-gust speed, ft/s (default R3's 3 ft/s).
    duration_s : float
        Length of the simulation from 63 s, s.

    Returns
    -------
    Simulation
    """
    g = _c("side gust", "speed") if gust_fps is None else float(gust_fps)
    return _gust_response(bool(program_wind), float(scale), None if max_yaw_deg is None else float(max_yaw_deg),
                          int(n_links), float(wind_scale), g, float(duration_s))


@lru_cache(maxsize=None)
def _gust_response(program_wind: bool, scale: float, max_yaw_deg: float | None, n_links: int,
                   wind_scale: float, gust_fps: float, duration_s: float) -> sim.Simulation:
    return sim.r3_gust_response(system(3, n_links, wind_scale, program_wind), duration_s,
                                lateral_damping_scale=scale, max_yaw_deg=max_yaw_deg, gust_fps=gust_fps)


def gust_cycle_frequency(program_wind: bool = True, **kwargs) -> float:
    """Zero-crossing frequency of the simulated cross range from 110 s on, rad/s.

    Parameters
    ----------
    program_wind : bool
        Use R3's lateral-program air (see :func:`system`).
    **kwargs
        Passed to :func:`gust_response`.

    Returns
    -------
    float
        Damped frequency of the cycle R3 measured, rad/s.
    """
    r = gust_response(program_wind, **kwargs)
    m = r.t_s >= _c("gust response", "cycle_start")
    return ft.zero_crossing_frequency(r.t_s[m], r.right_ft[m])


@lru_cache(maxsize=None)
def linear_threshold(program_wind: bool = True) -> float:
    """Lateral damping scale at which the linear lateral roots turn unstable.

    Parameters
    ----------
    program_wind : bool
        Use R3's lateral-program air (see :func:`system`).

    Returns
    -------
    float
    """
    return sim.linear_damping_threshold(system(3, program_wind=program_wind), 0.0, 1.0)


@lru_cache(maxsize=None)
def nonlinear_threshold(program_wind: bool = True, duration_s: float = 237.0) -> tuple[float, float]:
    """Bracket of the damping scale below which the Fig. 17 case diverges.

    Parameters
    ----------
    program_wind : bool
        Use R3's lateral-program air (see :func:`system`).
    duration_s : float
        How long each trial runs from 63 s, s (a slow divergence needs longer).

    Returns
    -------
    tuple of float
        ``(divergent, bounded)`` damping scales.
    """
    def case(scale: float, max_yaw_deg: float | None = None) -> sim.Simulation:
        return gust_response(program_wind, round(float(scale), 6), max_yaw_deg, duration_s=duration_s)

    try:
        return sim.nonlinear_damping_threshold(case, *NONLINEAR_BRACKET, xtol=NONLINEAR_XTOL)
    except ValueError:  # the model moved the threshold out of the usual bracket
        return sim.nonlinear_damping_threshold(case, 0.05, 1.0, xtol=NONLINEAR_XTOL)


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
