"""The result of one evaluation of the equations of motion (:func:`tbal.tethered.equations.evaluate`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["MotionLoads"]


@dataclass(frozen=True)
class MotionLoads:
    """One evaluation of the equations of motion (single state or batch ``...``).

    Attributes
    ----------
    generalized_forces : ndarray
        Q, ft·lb per rad, shape ``(..., 2N+3)``.
    accelerations : ndarray or None
        q̈, rad/s², same shape (None unless asked for).
    link_force_lb : ndarray
        Weight plus normal drag on each link, world axes (X downwind, Y right,
        Z up), ``(..., N, 3)``, lb.
    top_force_lb : ndarray
        Force of the balloon and payload on C (aerodynamic force plus gross
        lift minus balloon and payload weight), ``(..., 3)``, lb.
    tension_lb : ndarray
        Tether tension at the nodes, anchor first, ``(..., N+1)``, lb (the
        magnitude of the static load carried above each node: exact at rest).
    aero_force_lb : ndarray
        Balloon aerodynamic force, world axes, ``(..., 3)``, lb.
    aero_moment_ftlb : ndarray
        Aerodynamic moment about A, body axes (roll, pitch, yaw), ``(..., 3)``, ft·lb.
    dynamic_pressure_psf : ndarray
        q̄ at the airspeed point, lb/ft².
    airspeed_fps : ndarray
        Airspeed at the airspeed point, ft/s.
    alpha_rad, beta_rad : ndarray
        Angle of attack and sideslip, rad.
    """

    generalized_forces: np.ndarray
    accelerations: np.ndarray | None
    link_force_lb: np.ndarray
    top_force_lb: np.ndarray
    tension_lb: np.ndarray
    aero_force_lb: np.ndarray
    aero_moment_ftlb: np.ndarray
    dynamic_pressure_psf: np.ndarray
    airspeed_fps: np.ndarray
    alpha_rad: np.ndarray
    beta_rad: np.ndarray
