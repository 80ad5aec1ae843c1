"""Generalized pendulation, spin and bounce model of a high-altitude balloon train (R4).

R4 (the LACATE generalized model) idealizes a balloon, its suspension and a research
platform as three linked bodies; for small motion about float its Lagrange equations
(eq. 13) split into two pendulation planes and a bounce-and-spin problem.  Where each
part of the report lives:

=====================================================  ==============================
R4                                                     module
=====================================================  ==============================
§ 2 idealization, Table 1 symbols                      :mod:`.model` (``LinkedBalloonSystem``)
§ 3 kinematics, Lagrange's equations, eq. 13           :mod:`.matrices`
eq. 6 buoyancy spring, eq. 8 apparent mass, bounce     :mod:`.buoyancy`
eq. 9 apparent inertia, eq. 11 spin damping, torsion   :mod:`.spin`
eq. 17 modal analysis, Table 2, modal participation    :mod:`.modal`
eq. 15 state equations, time response (Figs 6–9)       :mod:`.response`
Fig. 5 gust pulse                                      :mod:`.gusts`
eq. 14 gust in the platform's axes, turning platform   :mod:`.platform_axes`
eqs 10–11 translational damping of the balloon         :mod:`.drag`
Fig. 5 cases 1 and 2 (read from the published tables)  :mod:`.gust_cases`
Table 1 LACATE inputs, ``lacate()``, float pressure    :mod:`.lacate_case`
beyond R4: sensitivity, eq. 9 self-consistency         :mod:`.sweeps`
=====================================================  ==============================

Units are US customary throughout (ft, slug, lb, s, rad), as R4's Table 1.
"""

from __future__ import annotations

from .drag import (drift_time_constant, sphere_drag_coefficient, sphere_projected_area,
                   translational_damping)
from .gust_cases import gust_case
from .gusts import GustPulse, gust_pulse, gust_pulse_rate
from .lacate_case import float_pressure, lacate
from .matrices import COORDINATES, GUST_INPUTS, GUST_MOMENTS, PLANES, PlaneMatrices
from .modal import ModalResult
from .platform_axes import (TurningPlatformResponse, gust_in_platform_axes,
                            turning_platform_response)
from .model import LinkedBalloonSystem
from .response import METHODS, Response
from .sweeps import added_inertia_iteration, sensitivity

__all__ = [
    "PLANES",
    "COORDINATES",
    "GUST_INPUTS",
    "GUST_MOMENTS",
    "METHODS",
    "LinkedBalloonSystem",
    "PlaneMatrices",
    "ModalResult",
    "GustPulse",
    "Response",
    "lacate",
    "float_pressure",
    "gust_pulse",
    "gust_pulse_rate",
    "gust_case",
    "TurningPlatformResponse",
    "gust_in_platform_axes",
    "turning_platform_response",
    "translational_damping",
    "sphere_projected_area",
    "sphere_drag_coefficient",
    "drift_time_constant",
    "sensitivity",
    "added_inertia_iteration",
]
