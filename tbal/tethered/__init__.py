"""R3: a balloon on an N-link tether — nonlinear model, equilibrium, linear stability, simulation.

Where each part of the report lives (each module one concern):

=====================================================  ==============================
R3                                                     module
=====================================================  ==============================
§II.A the system: balloon, N-link tether, payload;     :mod:`.system` (``TetheredBalloon``,
aerodynamic tables (Tables IV-V) as interpolators      ``CoefficientTable``)
§II.A coordinates γ, σ, θ, ψ, φ and index groups       :mod:`.coordinates`
§II.A nonlinear equations of motion (the one           :mod:`.equations`, constants in
implementation) and the nodes, C, G, B, A in world     :mod:`.constants`
axes
§II.B static equilibrium (Table III, VIII printouts)   :mod:`.equilibrium` (``equilibrium``)
§II.B linear stability: longitudinal (8th order) and   :mod:`.linear` (``linearize``,
lateral (10th order) roots, Tables VIII-IX             ``longitudinal``, ``lateral``)
modes: labels, nearest printed mode                    :mod:`.modes`
§II.C, §V simulation: gusts, integrator, damping       :mod:`.simulation` (API), :mod:`.gusts`,
thresholds, R3's simulated cases                       :mod:`.integrator`, :mod:`.damping`
beyond R3: wind changes of the whole profile (speed    :mod:`.wind_shifts`,
steps and ramps, direction shifts) and the response    :mod:`.wind_response`
to them (excursion, tension, attitude)                 (``wind_response``)
§IV pilot-balloon winds and their direction            :mod:`.winds`
conventions
Tables I-IX, VI flight log: runs 1-5, printout case    :mod:`.cases` (``flight_test_system``,
and wind profiles (the module reading R3's tables)     ``printout_case``, ``r3_value``)
beyond R3: any balloon from its geometry — R1 §III     :mod:`.builder` (``BalloonDesign``,
masses, component-breakdown aerodynamics, bridle by    ``build``, ``BuiltBalloon``),
moment balance, tether, wind; every input's source     :mod:`.estimates`, :mod:`.provenance`
                                                       (``Provenance``)
R3's balloon from Table I geometry against Tables      :mod:`.geometry_cases`
II, IV, V, VIII, IX and the run-3 flight test          (``r3_geometry_comparison``)
R1's eight Table XII systems from their geometry in    :mod:`.r1_geometry`
the operational wind                                   (``r1_system_design``,
                                                       ``r1_geometry_systems``)
R2's 7.64 m balloon from Table I geometry against      :mod:`.r2_geometry`
Tables III, IV and the Fig. 15 tow tests               (``r2_geometry_comparison``)
beyond R3: how many links a system needs — its         :mod:`.link_count`
equilibrium and lowest modes against the link count    (``links_needed``)
=====================================================  ==============================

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

R1's systems and R2's balloon from their geometry and the link-count study are reached
through their modules (``from tbal.tethered.link_count import links_needed``, ``from tbal.tethered.r1_geometry import r1_geometry_systems``, ``from
tbal.tethered.r2_geometry import r2_geometry_comparison``): this package does not import
them, so that R3's reproductions import neither R1's sizing nor R2's tables.

Examples
--------
>>> from tbal.tethered import flight_test_system
>>> sys3 = flight_test_system(3)
>>> round(sys3.equilibrium().theta_deg, 1)
-1.4
"""

from __future__ import annotations

from .builder import BalloonDesign, BuiltBalloon, build
from .cases import (FLIGHT_TEST_RUNS, flight_test_system, pilot_balloon_wind, printout_case,
                    printout_wind_profile, r3_value)
from .equations import (coordinate_names, generalized_accelerations, generalized_forces, index,
                        mass_matrix, point_positions, state_derivative)
from .equilibrium import Equilibrium, confluence_offset_ne, equilibrium
from .geometry_cases import r3_design, r3_from_geometry, r3_geometry_comparison
from .linear import LinearModel, lateral, lateral_lag_deg, linearize, link_convergence, longitudinal
from .modes import label_mode, nearest_mode
from .provenance import Provenance, ProvenanceEntry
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
    "BalloonDesign", "BuiltBalloon", "build", "Provenance", "ProvenanceEntry",
    "r3_value", "r3_design", "r3_from_geometry", "r3_geometry_comparison",
]

# the system's convenience methods: system.equilibrium() is equilibrium(system), ...
TetheredBalloon.generalized_accelerations = generalized_accelerations
TetheredBalloon.equilibrium = equilibrium
TetheredBalloon.longitudinal = longitudinal
TetheredBalloon.lateral = lateral
