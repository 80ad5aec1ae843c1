"""R3: a balloon on an N-link tether — nonlinear model, equilibrium, linear stability.

This module is the public face of three submodules:

* :mod:`tbal.tethered_inputs` — :class:`TetheredBalloon` (frozen system
  description) and :func:`flight_test_system` for R3's runs 1–5;
* :mod:`tbal.tethered_dynamics` — the nonlinear 3-D equations of motion;
* :mod:`tbal.tethered_linear` — :func:`equilibrium`, the linearized
  :func:`longitudinal` and :func:`lateral` models (:class:`LinearModel`, with a
  ``control.StateSpace``, characteristic polynomial and labelled modes).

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

Examples
--------
>>> from tbal.tethered import flight_test_system
>>> sys3 = flight_test_system(3)
>>> round(sys3.equilibrium().theta_deg, 1)
-1.4
"""

from __future__ import annotations

from .tethered_dynamics import (coordinate_names, generalized_accelerations,
                                generalized_forces, index, mass_matrix, point_positions,
                                state_derivative)
from .tethered_inputs import (FAIR_SITE_ALTITUDE_FT, FLIGHT_TEST_RUNS, TetheredBalloon,
                              flight_test_system, pilot_balloon_wind, pilot_reading_wind,
                              printout_case, printout_wind_profile, wind_from_deg,
                              wind_toward_deg, wind_vector_ne)
from .tethered_linear import (Equilibrium, LinearModel, confluence_offset_ne, equilibrium,
                              label_mode, lateral, lateral_lag_deg, link_convergence, linearize,
                              longitudinal, nearest_mode)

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
