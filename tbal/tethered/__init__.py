"""R3: a balloon on an N-link tether — nonlinear model, equilibrium, linear stability, simulation.

Where things are (each module one concern):

* :mod:`~tbal.tethered.system` — :class:`TetheredBalloon`, the frozen system
  description, and :class:`~tbal.tethered.system.CoefficientTable`, the one
  interpolator of its aerodynamic tables;
* :mod:`~tbal.tethered.coordinates` — coordinate names and index groups;
* :mod:`~tbal.tethered.equations` — the nonlinear 3-D equations of motion
  (one implementation; :func:`~tbal.tethered.equations.evaluate` is the
  contract, per-system constants in :mod:`~tbal.tethered.constants`);
* :mod:`~tbal.tethered.equilibrium` — :func:`equilibrium`, :class:`Equilibrium`;
* :mod:`~tbal.tethered.linear` — :func:`linearize`, :func:`longitudinal`,
  :func:`lateral` (:class:`LinearModel`, with a ``control.StateSpace``,
  characteristic polynomial and labelled modes); :mod:`~tbal.tethered.modes`
  labels and finds modes;
* :mod:`~tbal.tethered.simulation` — the time-domain API (gusts, integrator,
  damping thresholds, R3's simulated cases);
* :mod:`~tbal.tethered.winds` — wind-direction conventions of pilot-balloon readings;
* :mod:`~tbal.tethered.cases` — everything that reads R3's published tables:
  :func:`flight_test_system` for runs 1–5, :func:`printout_case`, the wind profiles.

Nonlinear model
---------------
Coordinates (rad), ``n = 2N + 3``::

    q = (γ_1..γ_N, σ_1..σ_N, θ, ψ, φ)

γ_r link elevation in the X–Z plane (anchor link first), σ_r the link's
lateral angle toward +Y, θ balloon pitch (nose up), ψ yaw (nose right), φ roll
(right side down).  World axes X downwind, Y right (facing into the wind),
Z up, origin at the anchor.  :func:`generalized_accelerations` returns q̈
(rad/s²) for given q, q̇ (rad/s), time t (s), an optional uniform gust
``gust(t) -> (3,) ft/s`` and an optional force at the confluence point
``confluence_force(t) -> (3,) lb``.  :func:`state_derivative` wraps it for
``solve_ivp`` with the state ``y = (q, q̇)``.  Index groups: :func:`index`.
Inertia terms with products of velocities are neglected (as in R3), so
``M(q) q̈ = Q(q, q̇, t)`` with :func:`mass_matrix` (slug·ft²) and
:func:`generalized_forces` (ft·lb per rad); all functions accept a leading
batch dimension.  :func:`point_positions` gives the nodes, C, G, B, A and the
dynamic centre in world axes for any q.  The per-system constants of these
equations are prepared once and cached on the frozen system, so one q̈ call
costs tens of microseconds (``benchmarks/bench_r3_modes.py``).

Linear models
-------------
``system.longitudinal()`` (θ, γ₁..γ_N) and ``system.lateral()`` (ψ, φ,
σ₁..σ_N) are the Jacobians of the nonlinear model at ``system.equilibrium()``.
These convenience methods (and ``system.generalized_accelerations``) are the
functions of :mod:`~tbal.tethered.equations`, :mod:`~tbal.tethered.equilibrium`
and :mod:`~tbal.tethered.linear`, attached to :class:`TetheredBalloon` here,
so that the system module imports none of the modules built on it.

Examples
--------
>>> from tbal.tethered import flight_test_system
>>> sys3 = flight_test_system(3)
>>> round(sys3.equilibrium().theta_deg, 1)
-1.4
"""

from __future__ import annotations

from .cases import (FLIGHT_TEST_RUNS, flight_test_system, pilot_balloon_wind, printout_case,
                    printout_wind_profile)
from .equations import (coordinate_names, generalized_accelerations, generalized_forces, index,
                        mass_matrix, point_positions, state_derivative)
from .equilibrium import Equilibrium, confluence_offset_ne, equilibrium
from .linear import LinearModel, lateral, lateral_lag_deg, linearize, link_convergence, longitudinal
from .modes import label_mode, nearest_mode
from .system import FAIR_SITE_ALTITUDE_FT, TetheredBalloon
from .winds import pilot_reading_wind, wind_from_deg, wind_toward_deg, wind_vector_ne

__all__ = [
    "TetheredBalloon", "flight_test_system", "pilot_balloon_wind", "printout_wind_profile",
    "FAIR_SITE_ALTITUDE_FT", "FLIGHT_TEST_RUNS",
    "pilot_reading_wind", "wind_toward_deg", "wind_from_deg", "wind_vector_ne",
    "coordinate_names", "index", "mass_matrix", "generalized_forces",
    "generalized_accelerations", "state_derivative", "point_positions",
    "Equilibrium", "LinearModel", "equilibrium", "linearize", "longitudinal", "lateral",
    "label_mode", "nearest_mode", "printout_case", "link_convergence",
    "lateral_lag_deg", "confluence_offset_ne",
]

# the system's convenience methods: system.equilibrium() is equilibrium(system), ...
TetheredBalloon.generalized_accelerations = generalized_accelerations
TetheredBalloon.equilibrium = equilibrium
TetheredBalloon.longitudinal = longitudinal
TetheredBalloon.lateral = lateral
