"""Time-domain simulation of the tethered balloon (R3 §V): one place to import it from.

This module gathers the simulation API (it was ``tbal.simulate``):

* :mod:`tbal.tethered.gusts` — :class:`Gust`, :class:`GustSequence` (uniform air
  velocity added to the wind);
* :mod:`tbal.tethered.wind_shifts` — :class:`WindSpeedStep`, :class:`WindSpeedRamp`,
  :class:`WindDirectionShift`, :class:`WindChanges` (the whole wind profile scaled or turned);
* :mod:`tbal.tethered.wind_response` — :func:`wind_response`, :class:`WindResponse`
  (excursion, altitude loss, tension and attitude after a wind change);
* :mod:`tbal.tethered.integrator` — :func:`simulate` (``solve_ivp`` on the
  equations of :mod:`tbal.tethered.equations`), :class:`Simulation`,
  :func:`release_test`, :func:`displaced_coordinates`,
  :func:`artificial_payload_slug`, :func:`lateral_velocity_rates`,
  :func:`r3_lateral_program_conditions`; the caps on one run's work,
  :data:`MAX_OUTPUT_POINTS` and :data:`MAX_DURATION_S`;
* :mod:`tbal.tethered.damping` — :func:`scale_lateral_damping` and the damping
  thresholds (:func:`diverges`, :func:`linear_damping_threshold`,
  :func:`nonlinear_damping_threshold`);
* :mod:`tbal.tethered.cases` — R3's simulated cases built from the published
  tables (:func:`r3_run5_release`, :func:`r3_run3_release`,
  :func:`r3_gust_response`).

Examples
--------
>>> from tbal.tethered import simulation as sim
>>> sim.Gust(lateral_fps=3.0, start_s=1.0)(2.0)
array([0., 3., 0.])
"""

from __future__ import annotations

from .cases import r3_gust_response, r3_run3_release, r3_run5_release
from .damping import (LATERAL_DAMPING_DERIVATIVES, diverges, linear_damping_threshold,
                      nonlinear_damping_threshold, scale_lateral_damping)
from .gusts import Gust, GustSequence
from .wind_response import WindResponse, wind_response
from .wind_shifts import WindChanges, WindDirectionShift, WindSpeedRamp, WindSpeedStep
from .integrator import (MAX_DURATION_S, MAX_OUTPUT_POINTS, Simulation, artificial_payload_slug,
                         displaced_coordinates, lateral_velocity_rates, r3_lateral_program_conditions, release_test,
                         simulate)

__all__ = [
    "MAX_OUTPUT_POINTS",
    "MAX_DURATION_S",
    "Gust",
    "GustSequence",
    "WindSpeedStep",
    "WindSpeedRamp",
    "WindDirectionShift",
    "WindChanges",
    "WindResponse",
    "wind_response",
    "LATERAL_DAMPING_DERIVATIVES",
    "scale_lateral_damping",
    "displaced_coordinates",
    "artificial_payload_slug",
    "Simulation",
    "simulate",
    "release_test",
    "lateral_velocity_rates",
    "r3_run5_release",
    "r3_run3_release",
    "r3_gust_response",
    "r3_lateral_program_conditions",
    "diverges",
    "linear_damping_threshold",
    "nonlinear_damping_threshold",
]
