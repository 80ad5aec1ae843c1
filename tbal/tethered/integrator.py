"""Time-domain integration of the tethered balloon: releases and gusts (R3 §V).

The nonlinear 3-D equations of :mod:`tbal.tethered.equations`
(``M(q) q̈ = Q(q, q̇, t)``, state ``q = (γ_1..γ_N, σ_1..σ_N, θ, ψ, φ)``) are
integrated with :func:`scipy.integrate.solve_ivp`.  R3's release tests are
reproduced as R3 set them up: the confluence point is displaced aft or to the
right of its equilibrium, the tether tension is halved by an artificial
payload at the confluence point, and that payload is dropped at t = 1 s.
Gusts are uniform air velocities added to the steady wind as functions of
time; a wind change (:mod:`tbal.tethered.wind_shifts`) scales or turns the
whole wind profile, so that the added air velocity grows with height as the
wind does.

Integration is split at every discontinuity of the inputs (payload release,
gust start and end) so that no step straddles one.  The default method is
``Radau`` with the Jacobian formed by one vectorized call of the model: the
lightly damped higher tether modes (up to ≈ 7 rad/s) would force an explicit
method into steps far shorter than the slow modes of interest need.

Everything here takes its inputs as arguments; R3's own cases (Table VI
displacements, the §V release and gust settings) are built by
:mod:`tbal.tethered.cases`, and :mod:`tbal.tethered.simulation` exposes both.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from ..units import DEG, G0_FPS2
from ..validation import check_array
from .equations import coordinate_names, generalized_accelerations, point_positions
from .equilibrium import Equilibrium
from .equilibrium import equilibrium as _equilibrium
from .system import TetheredBalloon

__all__ = [
    "MAX_OUTPUT_POINTS",
    "MAX_DURATION_S",
    "displaced_coordinates",
    "artificial_payload_slug",
    "Simulation",
    "simulate",
    "release_test",
    "lateral_velocity_rates",
    "r3_lateral_program_conditions",
]

#: default cap on the output times of one :func:`simulate` run.
MAX_OUTPUT_POINTS: int = 200_000
#: default cap on the simulated time of one :func:`simulate` run, s (an hour of flight).
MAX_DURATION_S: float = 3600.0


def displaced_coordinates(
    system: TetheredBalloon,
    aft_ft: float = 0.0,
    right_ft: float = 0.0,
    equilibrium: Equilibrium | None = None,
) -> np.ndarray:
    """Coordinates with the confluence point pulled aft and/or to the right.

    The tether keeps its equilibrium shape and turns rigidly about the
    anchor: first about the lateral axis (every link elevation lowered by
    the same angle) until C lies ``aft_ft`` further downwind, then about the
    downwind axis until C lies ``right_ft`` to the right.  The balloon keeps
    its trim attitude (θ₀, ψ = φ = 0).

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    aft_ft : float
        Downwind displacement of C, ft (≥ 0, less than the slack available).
    right_ft : float
        Lateral displacement of C, ft (|right_ft| less than the tether's height).
    equilibrium : Equilibrium, optional
        The equilibrium to start from (default the system's equilibrium).

    Returns
    -------
    ndarray
        q, rad, shape ``(2N+3,)``.

    Raises
    ------
    ValueError
        If the displacement cannot be reached with the tether length.
    """
    eq = _equilibrium(system) if equilibrium is None else equilibrium
    n = system.n_links
    lengths = system.link_lengths_ft
    gam0 = np.asarray(eq.link_elevation_rad, float)
    q = np.array(eq.q, float)
    aft = float(check_array(aft_ft, "aft_ft", 0.0, unit="ft"))
    right = float(check_array(right_ft, "right_ft", unit="ft"))
    reach0 = float(np.sum(lengths * np.cos(gam0)))
    if aft > 0.0:
        # lower every link by the same angle d, at most until the lowest link is horizontal
        d_max = float(np.min(gam0))
        reach = lambda d: float(np.sum(lengths * np.cos(gam0 - d)))  # noqa: E731
        if reach(d_max) - reach0 <= aft:
            raise ValueError(
                f"aft_ft must be less than {reach(d_max) - reach0:.1f} ft for this tether; got {aft}"
            )
        d = brentq(lambda x: reach(x) - reach0 - aft, 0.0, d_max, xtol=1e-12)
        q[:n] = gam0 - d
    if right != 0.0:
        gam = q[:n].copy()
        height = float(np.sum(lengths * np.sin(gam)))
        if abs(right) >= height:
            raise ValueError(f"|right_ft| must be less than the tether height {height:.1f} ft; got {right}")
        chi = np.arcsin(right / height)
        # tilt the chain sideways about the downwind (X) axis through the anchor
        # link direction (cos γ cos σ, sin σ, sin γ cos σ) → (cos γ, sin γ sin χ, sin γ cos χ)
        q[:n] = np.arctan2(np.sin(gam) * np.cos(chi), np.cos(gam))
        q[n : 2 * n] = np.arcsin(np.sin(gam) * np.sin(chi))
    return q


def artificial_payload_slug(system: TetheredBalloon, tension_fraction: float = 0.5) -> float:
    """Extra payload at C that reduces the tether tension at C to a fraction.

    R3 simulated the pull of the release line by an artificial payload that
    halves the tether tension; this finds its mass from the equilibrium with
    the payload added (scipy ``brentq``).

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    tension_fraction : float
        Tension at C with the payload over the tension without it, in (0, 1).

    Returns
    -------
    float
        Added payload mass, slug.

    Raises
    ------
    ValueError
        If ``tension_fraction`` is outside (0, 1) or no equilibrium exists.
    """
    frac = float(check_array(tension_fraction, "tension_fraction", 0.0, 1.0, lo_open=True, hi_open=True))
    t0 = float(_equilibrium(system).tension_lb[-1])
    target = frac * t0
    net_lift = system.gross_lift_lb - system.balloon_weight_lb - system.payload_weight_lb
    if net_lift <= 0.0:
        raise ValueError("the system has no net lift to reduce")

    def resid(extra_slug: float) -> float:
        eq = _equilibrium(system.with_(payload_slug=system.payload_slug + extra_slug))
        return float(eq.tension_lb[-1]) - target

    hi = (1.0 - 0.1 * frac) * net_lift / G0_FPS2
    for _ in range(60):  # back off until the loaded system still has an equilibrium
        try:
            r_hi = resid(hi)
            break
        except ValueError:
            hi *= 0.95
    else:
        raise ValueError("no equilibrium found with the added payload")
    if r_hi > 0.0:
        raise ValueError(f"tension_fraction {frac} cannot be reached by added payload")
    return float(brentq(resid, 0.0, hi, xtol=1e-9, rtol=1e-10))


@dataclass(frozen=True)
class Simulation:
    """Time history of the nonlinear model.

    Attributes
    ----------
    system : TetheredBalloon
        The system after the release (the one that flies from ``release_time_s`` on).
    t_s : ndarray
        Output times, s.
    q : ndarray
        Coordinates at those times, rad, shape ``(len(t_s), 2N+3)``.
    qdot : ndarray
        Their rates, rad/s.
    q_equilibrium : ndarray
        Equilibrium coordinates of ``system``, rad.
    confluence_ft : ndarray
        Position of C from the anchor (X downwind, Y right, Z up), ft, shape ``(len(t_s), 3)``.
    confluence_equilibrium_ft : ndarray
        Equilibrium position of C, ft.
    release_time_s : float or None
        When the artificial payload was dropped (None if there was none).
    stopped_s : float or None
        Time at which the yaw from the wind's direction reached ``max_yaw_deg``
        and the integration stopped (None if it ran to the end).
    n_rhs : int
        Number of model evaluations (batched Jacobian columns count once per call).
    label : str
        Case description.
    """

    system: TetheredBalloon
    t_s: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    q_equilibrium: np.ndarray
    confluence_ft: np.ndarray
    confluence_equilibrium_ft: np.ndarray
    release_time_s: float | None = None
    stopped_s: float | None = None
    n_rhs: int = 0
    label: str = ""

    @property
    def coordinates(self) -> tuple[str, ...]:
        """Coordinate names in state order."""
        return coordinate_names(self.system.n_links)

    def coordinate(self, name: str) -> np.ndarray:
        """One coordinate's history, rad (e.g. ``"theta"``, ``"psi"``, ``"gamma_2"``).

        Parameters
        ----------
        name : str
            Coordinate name (see :attr:`coordinates`).

        Returns
        -------
        ndarray
        """
        names = self.coordinates
        if name not in names:
            raise ValueError(f"name must be one of {names}, got {name!r}")
        return self.q[:, names.index(name)]

    @property
    def aft_ft(self) -> np.ndarray:
        """Downwind displacement of C from its equilibrium, ft (R3's fore-and-aft motion)."""
        return self.confluence_ft[:, 0] - self.confluence_equilibrium_ft[0]

    @property
    def right_ft(self) -> np.ndarray:
        """Lateral displacement of C to the right of its equilibrium, ft (R3's cross range)."""
        return self.confluence_ft[:, 1] - self.confluence_equilibrium_ft[1]

    @property
    def up_ft(self) -> np.ndarray:
        """Vertical displacement of C from its equilibrium, ft."""
        return self.confluence_ft[:, 2] - self.confluence_equilibrium_ft[2]

    def to_frame(self) -> pd.DataFrame:
        """The history as a table.

        Returns
        -------
        pandas.DataFrame
            Index ``time_s``; a column ``<coordinate>_deg`` per coordinate
            (degrees), ``<coordinate>_rate_deg_s`` per rate, and
            ``aft_ft``, ``right_ft``, ``up_ft`` (confluence-point displacement
            from equilibrium, ft).
        """
        data = {f"{n}_deg": self.q[:, i] / DEG for i, n in enumerate(self.coordinates)}
        data.update({f"{n}_rate_deg_s": self.qdot[:, i] / DEG for i, n in enumerate(self.coordinates)})
        data.update(aft_ft=self.aft_ft, right_ft=self.right_ft, up_ft=self.up_ft)
        return pd.DataFrame(data, index=pd.Index(self.t_s, name="time_s"))


def _check_caps(duration_s: float, dt: float, max_points: float, max_duration_s: float) -> None:
    cap = float(check_array(max_points, "max_points", 1.0))
    longest = float(check_array(max_duration_s, "max_duration_s", 0.0, lo_open=True, unit="s"))
    if duration_s > longest:
        raise ValueError(f"duration_s must lie in (0, {longest:g}] s; got {duration_s:g} s "
                         f"(pass max_duration_s={duration_s:g} to go past the cap deliberately)")
    n = duration_s / dt + 1.0
    if n > cap:
        raise ValueError(
            f"duration_s / output_step_s asks for {n:,.0f} output times; the cap is {cap:,.0f} "
            f"(pass max_points={int(np.ceil(n))} to go past it deliberately)")


def _within(change, a: float, b: float):
    """``change`` read inside the segment [a, b): at its end, the value just before ``b``
    (a step at ``b`` belongs to the next segment)."""
    if change is None:
        return None
    b_left = b - 1e-9 * max(1.0, abs(b), b - a)
    return lambda t: change(min(t, b_left))


def _breakpoints(gusts, t_start: float, t_end: float, extra: Sequence[float]) -> list[float]:
    pts = set(float(x) for x in extra)
    for gust in gusts:
        if gust is not None:
            pts.update(getattr(gust, "breakpoints", ()))
    return sorted(t for t in pts if t_start < t < t_end)


def simulate(
    system: TetheredBalloon,
    duration_s: float,
    q0: np.ndarray | None = None,
    qdot0: np.ndarray | None = None,
    gust: Callable[[float], np.ndarray] | None = None,
    release_payload_slug: float = 0.0,
    release_time_s: float = 1.0,
    output_step_s: float = 0.5,
    method: str = "Radau",
    rtol: float = 1e-3,
    atol: float = 1e-5,
    start_time_s: float = 0.0,
    max_yaw_deg: float | None = None,
    label: str = "",
    max_points: int = MAX_OUTPUT_POINTS,
    max_duration_s: float = MAX_DURATION_S,
    wind_change: Callable[[float], np.ndarray] | None = None,
) -> Simulation:
    """Integrate the nonlinear 3-D equations of motion.

    Parameters
    ----------
    system : TetheredBalloon
        The system (as it flies after any release).
    duration_s : float
        Length of the simulation, s (> 0).
    q0 : ndarray, optional
        Initial coordinates, rad, ``(2N+3,)``; default the equilibrium.
    qdot0 : ndarray, optional
        Initial rates, rad/s; default zero.
    gust : callable, optional
        ``gust(t)`` → (X, Y, Z) air velocity added to the wind, ft/s; a
        :class:`Gust` or :class:`GustSequence` also tells the integrator
        where it switches.
    release_payload_slug : float
        Artificial payload at C (slug, ≥ 0) carried until ``release_time_s``.
    release_time_s : float
        When the artificial payload is dropped, s (> 0).
    output_step_s : float
        Spacing of the output times, s (> 0).
    method : str
        ``solve_ivp`` method; ``"Radau"`` and ``"BDF"`` use a vectorized
        finite-difference Jacobian.
    rtol, atol : float
        Integration tolerances (atol in rad and rad/s).  The defaults keep a
        150 ft release within 0.03 ft and 0.004° of a DOP853 solution at
        rtol 1e-8; tighten them for small disturbances.
    start_time_s : float
        Time of the initial state, s (≥ 0); the simulation covers
        ``start_time_s`` to ``start_time_s + duration_s`` and ``gust`` and
        ``release_time_s`` are read on that clock.
    max_yaw_deg : float, optional
        Stop the integration when the yaw from the wind's direction, |ψ − χ(t)|,
        reaches this angle, degrees (> 0): the balloon has turned away from the
        wind (see :attr:`Simulation.stopped_s`).  χ(t) is the turn of the wind
        made by ``wind_change`` (zero without one; a uniform gust does not count).
        Only an outward passage counts: a balloon that a step turn leaves beyond
        the limit is stopped only if it passes it again on its way out.
    label : str
        Case description.
    max_points : int
        Cap on the number of output times, ``duration_s / output_step_s + 1``
        (default :data:`MAX_OUTPUT_POINTS`); checked before anything is
        integrated or allocated.  Raise it to go past the cap deliberately.
    max_duration_s : float
        Cap on ``duration_s``, s (default :data:`MAX_DURATION_S`), which bounds
        the integration's work; raise it deliberately for a longer run.
    wind_change : callable, optional
        ``wind_change(t)`` → dimensionless (3,) vector f: the wind at every
        height h becomes U(h)·f (X, Y, Z) instead of U(h) along +X; a
        :class:`~tbal.tethered.wind_shifts.WindSpeedStep`,
        :class:`~tbal.tethered.wind_shifts.WindSpeedRamp`,
        :class:`~tbal.tethered.wind_shifts.WindDirectionShift` or
        :class:`~tbal.tethered.wind_shifts.WindChanges` also tells the
        integrator where it switches.

    Returns
    -------
    Simulation

    Raises
    ------
    ValueError
        For bad input, a run beyond the caps, or if the integration fails.
    """
    t_start = float(check_array(start_time_s, "start_time_s", 0.0, np.inf, unit="s"))
    t_end = t_start + float(check_array(duration_s, "duration_s", 0.0, np.inf, lo_open=True, unit="s"))
    dt = float(check_array(output_step_s, "output_step_s", 0.0, np.inf, lo_open=True, unit="s"))
    _check_caps(t_end - t_start, dt, max_points, max_duration_s)
    extra = float(check_array(release_payload_slug, "release_payload_slug", 0.0, unit="slug"))
    t_rel = float(check_array(release_time_s, "release_time_s", 0.0, np.inf, lo_open=True, unit="s"))
    n = system.n_coordinates
    eq = _equilibrium(system)
    q_init = np.array(eq.q, float) if q0 is None else check_array(q0, "q0")
    v_init = np.zeros(n) if qdot0 is None else check_array(qdot0, "qdot0")
    if q_init.shape != (n,) or v_init.shape != (n,):
        raise ValueError(f"q0 and qdot0 must have shape ({n},) (2 * n_links + 3)")
    if gust is not None and not callable(gust):
        raise ValueError("gust must be callable as gust(t) -> (3,) ft/s")
    if wind_change is not None and not callable(wind_change):
        raise ValueError("wind_change must be callable as wind_change(t) -> (3,) wind factor")
    loaded = system.with_(payload_slug=system.payload_slug + extra) if extra > 0.0 else system
    counter = [0]

    def rhs_for(sys_, wind_change):
        def rhs(t, y):
            counter[0] += 1
            if y.ndim == 1:
                return np.concatenate([y[n:], generalized_accelerations(sys_, y[:n], y[n:], t, gust,
                                                                        wind_change=wind_change)])
            qq, vv = y[:n].T, y[n:].T
            return np.concatenate([y[n:], generalized_accelerations(sys_, qq, vv, t, gust,
                                                                    wind_change=wind_change).T])

        return rhs

    t_out = t_start + np.arange(0.0, t_end - t_start + 0.5 * dt, dt)
    t_out = t_out[t_out <= t_end]
    inner = _breakpoints((gust, wind_change), t_start, t_end, [t_rel] if extra > 0.0 else [])
    edges = [t_start] + inner + [t_end]
    y = np.concatenate([q_init, v_init])
    ts, ys = [], []
    vectorized = method in ("Radau", "BDF")
    events = None
    if max_yaw_deg is not None:
        psi_lim = float(check_array(max_yaw_deg, "max_yaw_deg", 0.0, np.inf, lo_open=True, unit="deg")) * DEG
        i_psi = 2 * system.n_links + 1

        def yaw_limit_for(change):
            def yaw_limit(t, y):
                if change is None:
                    return psi_lim - abs(y[i_psi])
                f = np.asarray(change(t), float).reshape(3)
                turn = np.arctan2(-f[1], f[0])   # a veer (clockwise from above) turns the nose right
                return psi_lim - abs(y[i_psi] - turn)

            yaw_limit.terminal = True
            yaw_limit.direction = -1.0           # only on passing the limit outward
            return yaw_limit
    stopped = None
    for a, b in zip(edges[:-1], edges[1:]):
        sys_ = loaded if (extra > 0.0 and b <= t_rel) else system
        change = _within(wind_change, a, b)
        if max_yaw_deg is not None:
            events = yaw_limit_for(change)
        last = b == t_end
        sel = t_out[(t_out >= a) & ((t_out < b) | last)]
        t_eval = np.union1d(sel, [b])
        sol = solve_ivp(
            rhs_for(sys_, change), (a, b), y, method=method, t_eval=t_eval,
            rtol=rtol, atol=atol, vectorized=vectorized, events=events,
        )
        if not sol.success:
            raise ValueError(f"integration failed at t = {sol.t[-1]:.2f} s: {sol.message}")
        keep = np.isin(sol.t, sel)
        ts.append(sol.t[keep])
        ys.append(sol.y.T[keep])
        y = sol.y[:, -1]
        if sol.status == 1:
            stopped = float(sol.t_events[0][0])
            break
    t_all = np.concatenate(ts)
    y_all = np.concatenate(ys)
    q_hist, v_hist = y_all[:, :n], y_all[:, n:]
    pos = point_positions(system, q_hist)["confluence"]
    pos_eq = point_positions(system, np.asarray(eq.q))["confluence"]
    return Simulation(
        system=system, t_s=t_all, q=q_hist, qdot=v_hist, q_equilibrium=np.array(eq.q),
        confluence_ft=pos, confluence_equilibrium_ft=pos_eq,
        release_time_s=t_rel if extra > 0.0 else None, stopped_s=stopped, n_rhs=counter[0], label=label,
    )


def release_test(
    system: TetheredBalloon,
    duration_s: float = 300.0,
    aft_ft: float = 0.0,
    right_ft: float = 0.0,
    tension_fraction: float | None = 0.5,
    release_time_s: float = 1.0,
    gust: Callable[[float], np.ndarray] | None = None,
    output_step_s: float = 0.5,
    label: str = "",
    **kwargs,
) -> Simulation:
    """R3's release test: displace C, halve the tension, drop the payload at 1 s.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    duration_s : float
        Length of the simulation, s.
    aft_ft, right_ft : float
        Initial displacement of the confluence point, ft (see
        :func:`displaced_coordinates`).
    tension_fraction : float or None
        Tension at C while the artificial payload is carried, as a fraction
        of the equilibrium tension (R3: one half); None for no payload.
    release_time_s : float
        When the artificial payload is dropped, s.
    gust : callable, optional
        Gust input, see :func:`simulate`.
    output_step_s : float
        Output spacing, s.
    label : str
        Case description.
    **kwargs
        Passed to :func:`simulate` (``method``, ``rtol``, ``atol``).

    Returns
    -------
    Simulation
    """
    q0 = displaced_coordinates(system, aft_ft=aft_ft, right_ft=right_ft)
    extra = 0.0 if tension_fraction is None else artificial_payload_slug(system, tension_fraction)
    return simulate(
        system, duration_s, q0=q0, gust=gust, release_payload_slug=extra,
        release_time_s=release_time_s, output_step_s=output_step_s, label=label, **kwargs,
    )


def lateral_velocity_rates(system: TetheredBalloon, q: np.ndarray, velocity_fps: float) -> np.ndarray:
    """Equal link lateral rates σ̇ that move the confluence point sideways at a speed.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q : ndarray
        Coordinates, rad, ``(2N+3,)``.
    velocity_fps : float
        Velocity of C to the right (+Y), ft/s.

    Returns
    -------
    ndarray
        q̇ with only the σ_r entries set, rad/s.
    """
    v = float(check_array(velocity_fps, "velocity_fps", unit="ft/s"))
    n = system.n_links
    h = 1e-6
    dq = np.zeros(system.n_coordinates)
    dq[n : 2 * n] = h
    pos = point_positions(system, np.stack([q + dq, q - dq]))["confluence"]
    dy = (pos[0, 1] - pos[1, 1]) / (2 * h)  # dY_C / dσ with every σ_r moving together
    out = np.zeros(system.n_coordinates)
    out[n : 2 * n] = v / dy
    return out


def r3_lateral_program_conditions(system: TetheredBalloon) -> TetheredBalloon:
    """The system with wind and density taken as R3's lateral programs took them.

    R3's lateral printout (Table VIII, DYPRB = 0.041 lb/ft²) evaluated the
    wind profile and the air density at the balloon's height above the
    ground as if it were above sea level (6 ft/s at 1,120 ft MSL instead of
    17 ft/s at 5,833 ft MSL).  Placing the anchor at 0 ft MSL reproduces
    that for the whole nonlinear model: the balloon, the tether and the
    equilibrium all see the sea-level end of the profile.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    TetheredBalloon
        A copy with ``ground_altitude_ft = 0``.
    """
    return system.with_(ground_altitude_ft=0.0, label=f"{system.label} (R3 lateral program wind)")
