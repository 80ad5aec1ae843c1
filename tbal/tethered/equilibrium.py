"""R3 tethered balloon: static equilibrium in the steady wind.

:func:`equilibrium` solves Q(q, 0) = 0 of the nonlinear model
(:mod:`tbal.tethered.equations`) for the balloon pitch and the link
elevations; :class:`Equilibrium` carries the trim, the positions and the
tether tensions (from :func:`tbal.tethered.equations.evaluate`).
:func:`confluence_offset_ne` places the confluence point on the map.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd
from scipy import optimize

from ..units import DEG
from .equations import evaluate, generalized_forces, index, point_positions
from .system import TetheredBalloon

__all__ = ["Equilibrium", "equilibrium", "confluence_offset_ne", "clear_equilibrium_cache"]


@dataclass(frozen=True)
class Equilibrium:
    """Static equilibrium of the balloon on its tether in the steady wind.

    Attributes
    ----------
    q : ndarray
        Full coordinate vector (2N+3,), rad (σ = ψ = φ = 0).
    theta_rad : float
        Balloon pitch θ₀ (nose up +), rad; equals the angle of attack.
    link_elevation_rad : ndarray
        γ_r from the anchor up, rad (R3's X10(r)).
    node_downwind_ft, node_altitude_ft : ndarray
        Link end points from the anchor (N+1), ft.
    cg_downwind_ft, cg_altitude_ft : float
        Balloon centre of gravity from the anchor, ft (R3 prints −downwind as RANGE).
    tension_lb : ndarray
        Tether tension at the nodes (N+1), anchor first, lb.
    dynamic_pressure_psf : float
        q̄ at the balloon, lb/ft².
    wind_fps : float
        Wind speed at the balloon (G), ft/s.
    lift_lb, drag_lb : float
        Balloon aerodynamic lift (up) and drag (downwind), lb: the wind is horizontal.
    """

    q: np.ndarray
    theta_rad: float
    link_elevation_rad: np.ndarray
    node_downwind_ft: np.ndarray
    node_altitude_ft: np.ndarray
    cg_downwind_ft: float
    cg_altitude_ft: float
    tension_lb: np.ndarray
    dynamic_pressure_psf: float
    wind_fps: float
    lift_lb: float
    drag_lb: float

    @property
    def theta_deg(self) -> float:
        """θ₀, degrees (R3 THEO)."""
        return float(self.theta_rad / DEG)

    @property
    def link_elevation_deg(self) -> np.ndarray:
        """γ_r, degrees (R3 X10)."""
        return self.link_elevation_rad / DEG

    @property
    def r3_range_ft(self) -> float:
        """R3's RANGE: −(downwind distance of G from the anchor), ft."""
        return -self.cg_downwind_ft

    def to_frame(self) -> pd.DataFrame:
        """The equilibrium as a one-column table (R3 printout names).

        Returns
        -------
        pandas.DataFrame
            Index: quantity; column ``value``.
        """
        d = {"THEO (deg)": self.theta_deg}
        for i, g in enumerate(self.link_elevation_deg, 1):
            d[f"X10({i}) (deg)"] = float(g)
        d.update({"RANGE (ft)": self.r3_range_ft, "ALTITUDE (ft AGL)": self.cg_altitude_ft,
                  "DYPRB (lb/ft2)": self.dynamic_pressure_psf, "wind at G (ft/s)": self.wind_fps,
                  "tension at C (lb)": float(self.tension_lb[-1]),
                  "tension at anchor (lb)": float(self.tension_lb[0])})
        return pd.DataFrame({"value": d})


def _q_full(system: TetheredBalloon, x: np.ndarray) -> np.ndarray:
    n_l = system.n_links
    q = np.zeros(system.n_coordinates)
    q[:n_l] = x[1:]
    q[2 * n_l] = x[0]
    return q


@lru_cache(maxsize=256)
def _equilibrium_cached(system: TetheredBalloon) -> Equilibrium:
    n_l = system.n_links
    idx = index(n_l)["longitudinal"]
    still = np.zeros(system.n_coordinates)

    def resid(x: np.ndarray) -> np.ndarray:
        return generalized_forces(system, _q_full(system, x), still)[idx]

    free_lift = system.free_lift_lb
    if free_lift <= 0:
        raise ValueError(f"no static equilibrium: the free lift must be positive, got "
                         f"{free_lift:.1f} lb (gross lift minus balloon, payload and tether weight)")
    x0 = np.concatenate([[0.0], np.full(n_l, 85.0 * DEG)])
    sol = optimize.root(resid, x0, method="hybr", options={"xtol": 1e-12})
    scale = system.gross_lift_lb * system.tether_length_ft
    if not sol.success or np.max(np.abs(resid(sol.x))) > 1e-7 * scale:
        raise ValueError(f"no static equilibrium found for {system.label or 'the system'}: "
                         f"{sol.message}")
    if np.any(sol.x[1:] <= 0.0) or np.any(sol.x[1:] >= np.pi):
        raise ValueError("no static equilibrium above the ground: a link elevation left "
                         "(0, 180) deg")
    q = _q_full(system, sol.x)
    loads = evaluate(system, q, still)
    pos = point_positions(system, q)
    nodes = pos["nodes"]
    f = loads.aero_force_lb
    return Equilibrium(
        q=q, theta_rad=float(sol.x[0]), link_elevation_rad=sol.x[1:].copy(),
        node_downwind_ft=nodes[:, 0].copy(), node_altitude_ft=nodes[:, 2].copy(),
        cg_downwind_ft=float(pos["cg"][0]), cg_altitude_ft=float(pos["cg"][2]),
        tension_lb=loads.tension_lb, dynamic_pressure_psf=float(loads.dynamic_pressure_psf),
        wind_fps=float(loads.airspeed_fps), lift_lb=float(f[2]), drag_lb=float(f[0]),
    )


def clear_equilibrium_cache() -> None:
    """Forget the memoized equilibria (for timing a cold solve).

    Returns
    -------
    None
    """
    _equilibrium_cached.cache_clear()


def equilibrium(system: TetheredBalloon) -> Equilibrium:
    """Static equilibrium: balloon pitch, link angles, positions and tensions.

    Solves Q(q, 0) = 0 for (θ, γ₁..γ_N) with σ = ψ = φ = 0 (scipy ``root``);
    the moment balance about C gives θ₀, the force balance down the chain the
    link angles.  Results are memoized per (frozen) system.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    Equilibrium

    Raises
    ------
    ValueError
        If the free lift is not positive, the solver does not converge, or a
        link would lie below the horizontal.
    """
    return _equilibrium_cached(system)


def confluence_offset_ne(system: TetheredBalloon) -> tuple[float, float]:
    """Position of the confluence point C on the map, relative to the anchor.

    The N-link model is planar: the tether leans downwind along the wind at
    C's altitude.  The wind profile's ``direction_rad`` is the bearing the
    wind blows *toward*, clockwise from true north (as
    :func:`tbal.tethered.winds.pilot_reading_wind` stores pilot-balloon
    readings); a profile without directions blows toward north.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    tuple of float
        (north, east) offset of C from the anchor, ft.
    """
    eq = equilibrium(system)
    h = system.ground_altitude_ft + float(eq.node_altitude_ft[-1])
    lo, hi = system.wind.range_ft
    a = float(system.wind.direction_rad(min(max(h, lo), hi)))
    reach = float(eq.node_downwind_ft[-1])
    return reach * float(np.cos(a)), reach * float(np.sin(a))
