"""Response of a tethered balloon to a wind change: excursion, altitude loss, tension, attitude.

:func:`wind_response` integrates the nonlinear model (:func:`tbal.tethered.integrator.simulate`)
from the equilibrium in the steady wind through one wind change of
:mod:`tbal.tethered.wind_shifts` (the whole profile scaled or turned) and summarizes it in a
:class:`WindResponse`: the confluence point's excursion downwind and across the original wind,
its altitude loss, the tether tension at the anchor and at the confluence point against the
tether's breaking strength over its safety factor, and the balloon's attitude.

Tension is quasi-static: the magnitude of the load carried above a node (weight, buoyancy,
aerodynamic and link drag forces at the moving state, :func:`tbal.tethered.equations.evaluate`),
without the inertia of the balloon and links.  :attr:`WindResponse.inertia_load_lb` bounds what
that leaves out: the balloon's mass with payload and its largest added mass times the
confluence point's acceleration.

A laterally unstable balloon diverges in yaw after a direction shift; the run stops when the yaw
from the wind passes ``yaw_limit_deg`` (:attr:`WindResponse.diverged`,
:attr:`WindResponse.time_to_yaw_limit_s`) and its summary covers the time until then.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import pandas as pd

from ..units import DEG
from ..validation import check_array
from .equations import evaluate, point_positions
from .equilibrium import equilibrium
from .integrator import Simulation, simulate
from .system import TetheredBalloon

__all__ = ["WindResponse", "wind_response"]


@dataclass(frozen=True)
class WindResponse:
    """Time histories and summary of one balloon's response to one wind change.

    Attributes
    ----------
    simulation : Simulation
        The integrated run.
    wind_change : callable
        The change (``f(t) -> (3,)``), e.g. a :class:`~tbal.tethered.wind_shifts.WindSpeedStep`.
    start_s : float
        When the change starts, s (its first breakpoint; 0 if it has none).
    downwind_ft, lateral_ft, up_ft : ndarray
        Displacement of the confluence point C from its initial equilibrium along the original
        wind (+X), to the right of it (+Y) and upward, ft.
    anchor_tension_lb, confluence_tension_lb : ndarray
        Quasi-static tether tension at the anchor and at C, lb.
    inertia_load_lb : ndarray
        Balloon mass (with payload and the largest added mass) times C's acceleration, lb: a
        bound on the inertial load the quasi-static tension leaves out.
    pitch_change_deg, yaw_from_wind_deg, roll_deg : ndarray
        Pitch from the initial trim, yaw from the wind's direction at the time (ψ − χ(t)) and
        roll, degrees.
    initial_anchor_tension_lb, final_anchor_tension_lb : float
        Anchor tension of the equilibrium before the change and of the equilibrium in the
        wind after it (the profile scaled by the change's last speed factor; a turn changes no
        tension), lb.
    allowable_tension_lb : float or None
        Breaking strength over safety factor, lb (None if not given).
    yaw_limit_deg : float
        Yaw from the wind at which the run stops, degrees.
    """

    simulation: Simulation
    wind_change: Callable[[float], np.ndarray]
    start_s: float
    downwind_ft: np.ndarray
    lateral_ft: np.ndarray
    up_ft: np.ndarray
    anchor_tension_lb: np.ndarray
    confluence_tension_lb: np.ndarray
    inertia_load_lb: np.ndarray
    pitch_change_deg: np.ndarray
    yaw_from_wind_deg: np.ndarray
    roll_deg: np.ndarray
    initial_anchor_tension_lb: float
    final_anchor_tension_lb: float
    allowable_tension_lb: float | None
    yaw_limit_deg: float

    @property
    def t_s(self) -> np.ndarray:
        """Output times, s."""
        return self.simulation.t_s

    @property
    def diverged(self) -> bool:
        """Whether the yaw from the wind passed :attr:`yaw_limit_deg` (the run stopped there)."""
        return self.simulation.stopped_s is not None

    @property
    def time_to_yaw_limit_s(self) -> float:
        """Time from the change's start to the yaw limit, s (NaN if never reached)."""
        s = self.simulation.stopped_s
        return np.nan if s is None else float(s - self.start_s)

    @property
    def peak_tension_lb(self) -> float:
        """Largest quasi-static tension at the anchor or at C, lb."""
        return float(max(self.anchor_tension_lb.max(), self.confluence_tension_lb.max()))

    @property
    def tension_over_allowable(self) -> float:
        """Peak tension over breaking strength ÷ safety factor (NaN without a rating)."""
        if self.allowable_tension_lb is None:
            return np.nan
        return self.peak_tension_lb / self.allowable_tension_lb

    def summary(self) -> dict[str, float | bool]:
        """The summary numbers of the run (until the yaw limit, if it was reached).

        Returns
        -------
        dict
            ``downwind_max_ft`` (largest downwind excursion of C), ``lateral_max_ft``
            (largest |lateral| excursion), ``altitude_loss_ft`` (largest drop of C, ≥ 0),
            ``anchor_tension_initial_lb``, ``anchor_tension_final_lb`` (the new equilibrium's),
            ``anchor_tension_peak_lb``, ``confluence_tension_peak_lb``, ``allowable_tension_lb``
            (NaN without a rating), ``tension_over_allowable``, ``inertia_load_max_lb``,
            ``pitch_change_max_deg``, ``yaw_from_wind_max_deg``, ``roll_max_deg`` (largest
            magnitudes), ``diverged`` and ``time_to_yaw_limit_s``.
        """
        return {
            "downwind_max_ft": float(self.downwind_ft.max()),
            "lateral_max_ft": float(np.abs(self.lateral_ft).max()),
            "altitude_loss_ft": float(max(0.0, -self.up_ft.min())),
            "anchor_tension_initial_lb": self.initial_anchor_tension_lb,
            "anchor_tension_final_lb": self.final_anchor_tension_lb,
            "anchor_tension_peak_lb": float(self.anchor_tension_lb.max()),
            "confluence_tension_peak_lb": float(self.confluence_tension_lb.max()),
            "allowable_tension_lb": np.nan if self.allowable_tension_lb is None
            else self.allowable_tension_lb,
            "tension_over_allowable": self.tension_over_allowable,
            "inertia_load_max_lb": float(self.inertia_load_lb.max()),
            "pitch_change_max_deg": float(np.abs(self.pitch_change_deg).max()),
            "yaw_from_wind_max_deg": float(np.abs(self.yaw_from_wind_deg).max()),
            "roll_max_deg": float(np.abs(self.roll_deg).max()),
            "diverged": self.diverged,
            "time_to_yaw_limit_s": self.time_to_yaw_limit_s,
        }

    def to_frame(self) -> pd.DataFrame:
        """The time histories as a table.

        Returns
        -------
        pandas.DataFrame
            Index ``time_s``; columns ``downwind_ft``, ``lateral_ft``, ``up_ft``,
            ``anchor_tension_lb``, ``confluence_tension_lb``, ``inertia_load_lb``,
            ``pitch_change_deg``, ``yaw_from_wind_deg``, ``roll_deg``.
        """
        return pd.DataFrame(
            {"downwind_ft": self.downwind_ft, "lateral_ft": self.lateral_ft, "up_ft": self.up_ft,
             "anchor_tension_lb": self.anchor_tension_lb,
             "confluence_tension_lb": self.confluence_tension_lb,
             "inertia_load_lb": self.inertia_load_lb, "pitch_change_deg": self.pitch_change_deg,
             "yaw_from_wind_deg": self.yaw_from_wind_deg, "roll_deg": self.roll_deg},
            index=pd.Index(self.t_s, name="time_s"))


def _allowable(breaking_strength_lb: float | None, safety_factor: float | None) -> float | None:
    if (breaking_strength_lb is None) != (safety_factor is None):
        raise ValueError("breaking_strength_lb and safety_factor must be given together "
                         "(the allowable tension is their ratio, lb)")
    if breaking_strength_lb is None:
        return None
    bs = float(check_array(breaking_strength_lb, "breaking_strength_lb", 0.0, lo_open=True, unit="lb"))
    sf = float(check_array(safety_factor, "safety_factor", 1.0, 10.0))
    return bs / sf


def _turn(wind_change, t: float) -> float:
    f = np.asarray(wind_change(t), float).reshape(3)
    return float(np.arctan2(-f[1], f[0]))


def wind_response(
    system: TetheredBalloon,
    wind_change: Callable[[float], np.ndarray],
    duration_s: float,
    *,
    breaking_strength_lb: float | None = None,
    safety_factor: float | None = None,
    yaw_limit_deg: float = 60.0,
    output_step_s: float = 1.0,
    label: str = "",
    **kwargs,
) -> WindResponse:
    """Simulate one wind change from the steady equilibrium and summarize the response.

    Parameters
    ----------
    system : TetheredBalloon
        The system in its steady wind (the run starts at its equilibrium, at rest).
    wind_change : callable
        ``f(t) -> (3,)`` wind factor (:mod:`tbal.tethered.wind_shifts`): the wind at every
        height h becomes U(h)·f(t).
    duration_s : float
        Simulated time, s (> 0, at most :data:`tbal.tethered.integrator.MAX_DURATION_S`).
    breaking_strength_lb : float, optional
        Tether breaking strength, lb (> 0); with ``safety_factor``.
    safety_factor : float, optional
        Tether factor of safety, in [1, 10] (R1: 2.00 NOLARO, 1.50 Amgal-Monitor).
    yaw_limit_deg : float
        Stop when the yaw from the wind's direction reaches this angle, degrees, in (0, 180].
    output_step_s : float
        Output spacing, s (> 0).
    label : str
        Case description.
    **kwargs
        Passed to :func:`~tbal.tethered.integrator.simulate` (``rtol``, ``atol``, ``method``,
        ``max_points``).

    Returns
    -------
    WindResponse

    Raises
    ------
    ValueError
        For bad input (naming the parameter and its range) or a failed integration.
    """
    if not callable(wind_change):
        raise ValueError("wind_change must be callable as wind_change(t) -> (3,) wind factor")
    allowable = _allowable(breaking_strength_lb, safety_factor)
    limit = float(check_array(yaw_limit_deg, "yaw_limit_deg", 0.0, 180.0, lo_open=True, unit="deg"))
    eq = equilibrium(system)
    sim = simulate(system, duration_s, wind_change=wind_change, output_step_s=output_step_s,
                   max_yaw_deg=limit, label=label, **kwargs)
    n = system.n_links
    tension = np.empty((sim.t_s.size, n + 1))
    qdd = np.empty_like(sim.q)
    factors = np.array([np.asarray(wind_change(float(t)), float).reshape(3) for t in sim.t_s])
    _, group = np.unique(factors, axis=0, return_inverse=True)
    for g in np.unique(group):              # one batched evaluation per distinct wind
        rows = np.flatnonzero(group.reshape(-1) == g)
        loads = evaluate(system, sim.q[rows], sim.qdot[rows], float(sim.t_s[rows[0]]),
                         wind_change=wind_change, accelerations=True)
        tension[rows], qdd[rows] = loads.tension_lb, loads.accelerations
    tens_a, tens_c = tension[:, 0], tension[:, -1]
    # C's acceleration along the trajectory: second difference of its position, exact to O(h²)
    h = 1e-2
    pos = [point_positions(system, sim.q + sgn * h * sim.qdot + 0.5 * h * h * qdd)["confluence"]
           for sgn in (1.0, -1.0)]
    a_c = (pos[0] - 2.0 * sim.confluence_ft + pos[1]) / (h * h)
    mass = system.mass_slug + system.payload_slug + max(
        system.added_mass_axial_slug, system.added_mass_lateral_slug, system.added_mass_vertical_slug)
    edges = tuple(getattr(wind_change, "breakpoints", ())) or (0.0,)
    start = float(min(edges))
    f_end = np.asarray(wind_change(max(float(max(edges)), float(sim.t_s[-1]))), float).reshape(3)
    final = equilibrium(system.with_(wind=system.wind.scaled(float(np.hypot(f_end[0], f_end[1])))))
    turn = np.array([_turn(wind_change, float(t)) for t in sim.t_s])
    return WindResponse(
        simulation=sim, wind_change=wind_change, start_s=start,
        downwind_ft=sim.aft_ft, lateral_ft=sim.right_ft, up_ft=sim.up_ft,
        anchor_tension_lb=np.asarray(tens_a), confluence_tension_lb=np.asarray(tens_c),
        inertia_load_lb=mass * np.linalg.norm(a_c, axis=-1),
        pitch_change_deg=(sim.q[:, 2 * n] - eq.q[2 * n]) / DEG,
        yaw_from_wind_deg=(sim.q[:, 2 * n + 1] - turn) / DEG, roll_deg=sim.q[:, 2 * n + 2] / DEG,
        initial_anchor_tension_lb=float(eq.tension_lb[0]),
        final_anchor_tension_lb=float(final.tension_lb[0]),
        allowable_tension_lb=allowable, yaw_limit_deg=limit)
