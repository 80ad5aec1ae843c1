"""Time-domain response of the tethered balloon to releases and gusts (R3 §V).

The nonlinear 3-D equations of :mod:`tbal.tethered`
(``M(q) q̈ = Q(q, q̇, t)``, state ``q = (γ_1..γ_N, σ_1..σ_N, θ, ψ, φ)``) are
integrated with :func:`scipy.integrate.solve_ivp`.  R3's release tests are
reproduced as R3 set them up: the confluence point is displaced aft or to the
right of its equilibrium, the tether tension is halved by an artificial
payload at the confluence point, and that payload is dropped at t = 1 s.
Gusts are uniform air velocities added to the steady wind as functions of
time.

Integration is split at every discontinuity of the inputs (payload release,
gust start and end) so that no step straddles one.  The default method is
``Radau`` with the Jacobian formed by one vectorized call of the model: the
lightly damped higher tether modes (up to ≈ 7 rad/s) would force an explicit
method into steps far shorter than the slow modes of interest need.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from . import published
from . import tethered as td
from .units import DEG, G0_FPS2
from .validation import check_array

if TYPE_CHECKING:  # pragma: no cover
    from .tethered import TetheredBalloon
    from .tethered import Equilibrium

__all__ = [
    "Gust",
    "GustSequence",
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

#: the six lateral rate derivatives R3 scales in its Figure 18.
LATERAL_DAMPING_DERIVATIVES: tuple[str, ...] = ("cy_r", "cn_r", "cl_r", "cy_p", "cn_p", "cl_p")


@dataclass(frozen=True)
class Gust:
    """A uniform gust: air velocity added to the steady wind for a time.

    Parameters
    ----------
    along_fps : float
        Component along the steady wind (+X, downwind), ft/s.
    lateral_fps : float
        Component to the right (+Y), ft/s.
    vertical_fps : float
        Upward component (+Z), ft/s.
    start_s : float
        Time the gust starts, s (≥ 0).
    duration_s : float
        How long it lasts, s (> 0; ``inf`` for a constant gust).

    Examples
    --------
    >>> g = Gust(lateral_fps=3.0, start_s=1.0, duration_s=40.0)
    >>> g(10.0)
    array([0., 3., 0.])
    """

    along_fps: float = 0.0
    lateral_fps: float = 0.0
    vertical_fps: float = 0.0
    start_s: float = 0.0
    duration_s: float = float("inf")

    def __post_init__(self) -> None:
        for name in ("along_fps", "lateral_fps", "vertical_fps"):
            object.__setattr__(self, name, float(check_array(getattr(self, name), name, unit="ft/s")))
        object.__setattr__(self, "start_s", float(check_array(self.start_s, "start_s", 0.0, unit="s")))
        d = float(np.asarray(self.duration_s, float))
        if not d > 0.0:
            raise ValueError(f"duration_s must lie in (0, inf] s; got {self.duration_s!r}")
        object.__setattr__(self, "duration_s", d)

    @property
    def end_s(self) -> float:
        """Time the gust ends, s (``inf`` for a constant gust)."""
        return self.start_s + self.duration_s

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times at which the gust switches, s."""
        return tuple(t for t in (self.start_s, self.end_s) if np.isfinite(t))

    @property
    def vector_fps(self) -> np.ndarray:
        """(X, Y, Z) components while the gust blows, ft/s."""
        return np.array([self.along_fps, self.lateral_fps, self.vertical_fps])

    def __call__(self, t: float) -> np.ndarray:
        """Gust velocity (X, Y, Z) at time ``t`` (s), ft/s."""
        on = self.start_s <= t < self.end_s
        return self.vector_fps if on else np.zeros(3)


@dataclass(frozen=True)
class GustSequence:
    """Sum of several gusts (each a :class:`Gust`).

    Parameters
    ----------
    gusts : sequence of Gust
        The gusts; their velocities add.
    """

    gusts: tuple[Gust, ...]

    def __post_init__(self) -> None:
        g = tuple(self.gusts)
        if not all(isinstance(x, Gust) for x in g):
            raise ValueError("gusts must be a sequence of tbal.simulate.Gust")
        object.__setattr__(self, "gusts", g)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times at which any gust switches, s (sorted)."""
        return tuple(sorted({t for g in self.gusts for t in g.breakpoints}))

    def __call__(self, t: float) -> np.ndarray:
        """Total gust velocity (X, Y, Z) at time ``t`` (s), ft/s."""
        out = np.zeros(3)
        for g in self.gusts:
            out = out + g(t)
        return out


def scale_lateral_damping(system: "TetheredBalloon", factor: float) -> "TetheredBalloon":
    """The system with R3's six lateral aerodynamic damping derivatives scaled.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    factor : float
        Scale on C_Yr, C_nr, C_lr, C_Yp, C_np, C_lp (≥ 0; 1 = as estimated).

    Returns
    -------
    TetheredBalloon
    """
    f = float(check_array(factor, "factor", 0.0, np.inf))
    return system.with_(**{k: f * getattr(system, k) for k in LATERAL_DAMPING_DERIVATIVES})


def displaced_coordinates(
    system: "TetheredBalloon",
    aft_ft: float = 0.0,
    right_ft: float = 0.0,
    equilibrium: "Equilibrium | None" = None,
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
        The equilibrium to start from (default ``system.equilibrium()``).

    Returns
    -------
    ndarray
        q, rad, shape ``(2N+3,)``.

    Raises
    ------
    ValueError
        If the displacement cannot be reached with the tether length.
    """
    eq = system.equilibrium() if equilibrium is None else equilibrium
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


def artificial_payload_slug(system: "TetheredBalloon", tension_fraction: float = 0.5) -> float:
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
    t0 = float(system.equilibrium().tension_lb[-1])
    target = frac * t0
    net_lift = system.gross_lift_lb - system.balloon_weight_lb - system.payload_weight_lb
    if net_lift <= 0.0:
        raise ValueError("the system has no net lift to reduce")

    def resid(extra_slug: float) -> float:
        eq = system.with_(payload_slug=system.payload_slug + extra_slug).equilibrium()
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
        Time at which |ψ| reached ``max_yaw_deg`` and the integration stopped
        (None if it ran to the end).
    n_rhs : int
        Number of model evaluations (batched Jacobian columns count once per call).
    label : str
        Case description.
    """

    system: "TetheredBalloon"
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
        return td.coordinate_names(self.system.n_links)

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


def _breakpoints(gust, t_start: float, t_end: float, extra: Sequence[float]) -> list[float]:
    pts = set(float(x) for x in extra)
    if gust is not None:
        pts.update(getattr(gust, "breakpoints", ()))
    return sorted(t for t in pts if t_start < t < t_end)


def simulate(
    system: "TetheredBalloon",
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
        Stop the integration when |ψ| reaches this yaw, degrees (> 0): the
        balloon has turned away from the wind (see :attr:`Simulation.stopped_s`).
    label : str
        Case description.

    Returns
    -------
    Simulation

    Raises
    ------
    ValueError
        For bad input, or if the integration fails.
    """
    t_start = float(check_array(start_time_s, "start_time_s", 0.0, np.inf, unit="s"))
    t_end = t_start + float(check_array(duration_s, "duration_s", 0.0, np.inf, lo_open=True, unit="s"))
    dt = float(check_array(output_step_s, "output_step_s", 0.0, np.inf, lo_open=True, unit="s"))
    extra = float(check_array(release_payload_slug, "release_payload_slug", 0.0, unit="slug"))
    t_rel = float(check_array(release_time_s, "release_time_s", 0.0, np.inf, lo_open=True, unit="s"))
    n = system.n_coordinates
    eq = system.equilibrium()
    q_init = np.array(eq.q, float) if q0 is None else check_array(q0, "q0")
    v_init = np.zeros(n) if qdot0 is None else check_array(qdot0, "qdot0")
    if q_init.shape != (n,) or v_init.shape != (n,):
        raise ValueError(f"q0 and qdot0 must have shape ({n},) (2 * n_links + 3)")
    if gust is not None and not callable(gust):
        raise ValueError("gust must be callable as gust(t) -> (3,) ft/s")
    loaded = system.with_(payload_slug=system.payload_slug + extra) if extra > 0.0 else system
    counter = [0]

    def rhs_for(sys_):
        def rhs(t, y):
            counter[0] += 1
            if y.ndim == 1:
                return np.concatenate([y[n:], td.generalized_accelerations(sys_, y[:n], y[n:], t, gust)])
            qq, vv = y[:n].T, y[n:].T
            return np.concatenate([y[n:], td.generalized_accelerations(sys_, qq, vv, t, gust).T])

        return rhs

    t_out = t_start + np.arange(0.0, t_end - t_start + 0.5 * dt, dt)
    t_out = t_out[t_out <= t_end]
    edges = [t_start] + _breakpoints(gust, t_start, t_end, [t_rel] if extra > 0.0 else []) + [t_end]
    y = np.concatenate([q_init, v_init])
    ts, ys = [], []
    vectorized = method in ("Radau", "BDF")
    events = None
    if max_yaw_deg is not None:
        psi_lim = float(check_array(max_yaw_deg, "max_yaw_deg", 0.0, np.inf, lo_open=True, unit="deg")) * DEG
        i_psi = 2 * system.n_links + 1

        def yaw_limit(t, y):
            return psi_lim - abs(y[i_psi])

        yaw_limit.terminal = True
        events = yaw_limit
    stopped = None
    for a, b in zip(edges[:-1], edges[1:]):
        sys_ = loaded if (extra > 0.0 and b <= t_rel) else system
        last = b == t_end
        sel = t_out[(t_out >= a) & ((t_out < b) | last)]
        t_eval = np.union1d(sel, [b])
        sol = solve_ivp(
            rhs_for(sys_), (a, b), y, method=method, t_eval=t_eval,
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
    pos = td.point_positions(system, q_hist)["confluence"]
    pos_eq = td.point_positions(system, np.asarray(eq.q))["confluence"]
    return Simulation(
        system=system, t_s=t_all, q=q_hist, qdot=v_hist, q_equilibrium=np.array(eq.q),
        confluence_ft=pos, confluence_equilibrium_ft=pos_eq,
        release_time_s=t_rel if extra > 0.0 else None, stopped_s=stopped, n_rhs=counter[0], label=label,
    )


def release_test(
    system: "TetheredBalloon",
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


def lateral_velocity_rates(system: "TetheredBalloon", q: np.ndarray, velocity_fps: float) -> np.ndarray:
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
    pos = td.point_positions(system, np.stack([q + dq, q - dq]))["confluence"]
    dy = (pos[0, 1] - pos[1, 1]) / (2 * h)  # dY_C / dσ with every σ_r moving together
    out = np.zeros(system.n_coordinates)
    out[n : 2 * n] = v / dy
    return out


def _c(row: str, column: str) -> float:
    return published.value("R3", "comparison", row, column)


def _r3_system(run: int, system: "TetheredBalloon | None") -> "TetheredBalloon":
    if system is not None:
        return system
    from .tethered import flight_test_system

    return flight_test_system(run)


def r3_lateral_program_conditions(system: "TetheredBalloon") -> "TetheredBalloon":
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


def r3_run5_release(
    system: "TetheredBalloon | None" = None, duration_s: float = 300.0, **kwargs
) -> Simulation:
    """R3 Figure 11: longitudinal test run 5, released 150 ft aft of equilibrium.

    The displacement comes from Table VI, the halved tension and the 1 s
    release from §V (``r3_comparison.csv``).

    Parameters
    ----------
    system : TetheredBalloon, optional
        Default ``flight_test_system(5)``.
    duration_s : float
        Length of the simulation, s.
    **kwargs
        Passed to :func:`simulate`.

    Returns
    -------
    Simulation
    """
    return release_test(
        _r3_system(5, system), duration_s,
        aft_ft=published.value("R3", "VI", "run 5", "displacement_aft"),
        tension_fraction=_c("release", "tension_fraction"),
        release_time_s=_c("release", "payload_drop_time"), label="run 5 release", **kwargs,
    )


def r3_run3_release(
    system: "TetheredBalloon | None" = None,
    duration_s: float = 300.0,
    side_gust_fps: float = 0.0,
    **kwargs,
) -> Simulation:
    """R3 Figures 13 and 15: lateral test run 3, released 150 ft to the right.

    Parameters
    ----------
    system : TetheredBalloon, optional
        Default ``flight_test_system(3)``.
    duration_s : float
        Length of the simulation, s.
    side_gust_fps : float
        Constant side gust to the right from t = 0 (R3 Fig. 15: 3 ft/s), ft/s.
    **kwargs
        Passed to :func:`simulate`.

    Returns
    -------
    Simulation
    """
    gust = Gust(lateral_fps=side_gust_fps) if side_gust_fps else None
    return release_test(
        _r3_system(3, system), duration_s,
        right_ft=published.value("R3", "VI", "run 3", "displacement_right"),
        tension_fraction=_c("release", "tension_fraction"),
        release_time_s=_c("release", "payload_drop_time"), gust=gust,
        label=f"run 3 release{f', {side_gust_fps:g} ft/s side gust' if side_gust_fps else ''}",
        **kwargs,
    )


def r3_gust_response(
    system: "TetheredBalloon | None" = None,
    duration_s: float = 237.0,
    lateral_damping_scale: float = 1.0,
    gust_fps: float | None = None,
    **kwargs,
) -> Simulation:
    """R3 Figures 17 and 18: run 3 from its state at 63 s, with a 40 s side gust.

    At 63 s the balloon yaw is zero, its yaw rate −2.7°/s and the
    confluence point moves to the right at 3 ft/s; a 3 ft/s side gust then
    blows for 40 s.  The tether starts in its equilibrium shape.

    Parameters
    ----------
    system : TetheredBalloon, optional
        Default ``flight_test_system(3)``.
    duration_s : float
        Length of the simulation from 63 s, s.
    lateral_damping_scale : float
        Factor on the six lateral damping derivatives (R3 Fig. 18: 1.0, 0.9,
        0.85, 0.81).
    gust_fps : float, optional
        Side-gust speed, ft/s; default R3's 3 ft/s.
    **kwargs
        Passed to :func:`simulate`.

    Returns
    -------
    Simulation
    """
    s = scale_lateral_damping(_r3_system(3, system), lateral_damping_scale)
    t0 = _c("gust response", "start_time")
    n = s.n_links
    q0 = np.array(s.equilibrium().q, float)
    q0[2 * n + 1] = _c("gust response", "initial_yaw") * DEG
    qd0 = lateral_velocity_rates(s, q0, _c("gust response", "initial_lateral_velocity"))
    qd0[2 * n + 1] = _c("gust response", "initial_yaw_rate") * DEG
    g = _c("side gust", "speed") if gust_fps is None else float(check_array(gust_fps, "gust_fps", unit="ft/s"))
    gust = Gust(lateral_fps=g, start_s=t0, duration_s=_c("gust response", "gust_duration"))
    return simulate(
        s, duration_s, q0=q0, qdot0=qd0, gust=gust, start_time_s=t0,
        label=f"gust response, lateral damping {100 * lateral_damping_scale:.0f} %", **kwargs,
    )


def diverges(
    simulate_case: Callable[[float], "Simulation"],
    scale: float,
    max_yaw_deg: float = 90.0,
) -> bool:
    """Whether a lateral simulation at one damping scale departs without bound.

    A run counts as divergent if the integration breaks down (the motion
    leaves the range where the model holds) or the balloon yaw exceeds
    ``max_yaw_deg`` (the balloon turns away from the wind).  The case is
    simulated with ``max_yaw_deg`` as a stop condition.

    Parameters
    ----------
    simulate_case : callable
        ``simulate_case(scale, max_yaw_deg=...)`` → :class:`Simulation`.
    scale : float
        Lateral damping scale passed to ``simulate_case``.
    max_yaw_deg : float
        Yaw beyond which the motion counts as divergent, degrees.

    Returns
    -------
    bool
    """
    try:
        r = simulate_case(scale, max_yaw_deg=max_yaw_deg)
    except (ValueError, np.linalg.LinAlgError):
        return True
    return r.stopped_s is not None


def linear_damping_threshold(
    system: "TetheredBalloon", lo: float = 0.0, hi: float = 1.0, xtol: float = 1e-4
) -> float:
    """Lateral damping scale below which the linear lateral model is unstable.

    Parameters
    ----------
    system : TetheredBalloon
        The system (its lateral damping derivatives are scaled).
    lo, hi : float
        Bracket of scales: unstable at ``lo``, stable at ``hi``.
    xtol : float
        Tolerance on the scale.

    Returns
    -------
    float
        The scale at which the largest real part of the lateral roots is zero.

    Raises
    ------
    ValueError
        If the bracket does not straddle the boundary.
    """
    def growth(f: float) -> float:
        return float(np.max(scale_lateral_damping(system, f).lateral().poles().real))

    g_lo, g_hi = growth(lo), growth(hi)
    if not (g_lo > 0.0 > g_hi):
        raise ValueError(
            f"the lateral roots must be unstable at lo={lo} and stable at hi={hi} "
            f"(largest real parts {g_lo:.3g}, {g_hi:.3g} 1/s)"
        )
    return float(brentq(growth, lo, hi, xtol=xtol))


def nonlinear_damping_threshold(
    simulate_case: Callable[[float], "Simulation"],
    lo: float,
    hi: float,
    xtol: float = 0.02,
) -> tuple[float, float]:
    """Bracket of the lateral damping scale below which a simulation diverges.

    Bisection on :func:`diverges`.

    Parameters
    ----------
    simulate_case : callable
        ``simulate_case(scale, max_yaw_deg=...)`` → :class:`Simulation`.
    lo, hi : float
        Scales at which the simulation diverges (``lo``) and does not (``hi``).
    xtol : float
        Width of the returned bracket.

    Returns
    -------
    tuple of float
        ``(divergent, bounded)`` scales less than ``xtol`` apart.

    Raises
    ------
    ValueError
        If ``lo`` does not diverge or ``hi`` does.
    """
    if not lo < hi:
        raise ValueError(f"lo must be less than hi, got {lo}, {hi}")
    if not diverges(simulate_case, lo):
        raise ValueError(f"the simulation must diverge at lo={lo}")
    if diverges(simulate_case, hi):
        raise ValueError(f"the simulation must stay bounded at hi={hi}")
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        if diverges(simulate_case, mid):
            lo = mid
        else:
            hi = mid
    return lo, hi
