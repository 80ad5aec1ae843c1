"""Steady three-dimensional tether profile in a wind that varies with altitude (R1 App. I).

The cable hangs from a balloon that pulls its top end up with the total lift
``L_N`` and downwind with the drag ``D``.  Each element carries its weight ``w``
per foot, a pressure drag from the wind component normal to it (the cosine
principle, drag coefficient ``C_D`` on the diameter ``d``), and the tension at
its two ends.  With ``s`` the cable length from the balloon, ``t̂`` the unit
tangent pointing down the cable (spherical angles: ``φ`` from the upward
vertical, ``θ`` the azimuth from the x axis) and ``T`` the tension, R1's
equation set 3 is

.. math::

    \\frac{d}{ds}(T\\,\\hat t) + \\mathbf F'_{un} - w\\,\\hat z = 0, \\qquad
    \\frac{d\\mathbf r}{ds} = \\hat t,

with the normal drag per unit length ``F'_un = ½ ρ C_D d |u_n| u_n``, where
``u_n = u − (u·t̂) t̂`` and ``|u_n| = u [1 − sin²φ cos²(θ − α)]^½`` for a wind of
speed ``u`` blowing toward azimuth ``α``.

Coordinates follow the R1 printout (Table XIII): origin at the balloon, x
toward the wind at the top, z up, so the cable runs to negative x and z and
``φ`` is above 90° while the cable descends.

Two solvers are provided:

* ``method="difference"`` — R1 App. I §5: explicit steps of length ``ds``
  (200 ft by default), solving for θ, φ and T in turn from the tension
  components, with the angle increments taken through the tangent-difference
  identity (a quadrant-safe arctangent of the rotation between successive
  tension vectors), R1's alternate equation where sin θ is small, and
  positions summed from the angles at the start of each step;
* ``method="ode"`` — the same equations in vector form integrated by
  :func:`scipy.integrate.solve_ivp` (DOP853, tight tolerances) with events at
  the ground and where the cable turns horizontal.

Both stop at the ground (the last step interpolated to it) or where the cable
turns horizontal (R1: a second balloon is needed there), which the solution
reports in ``horizontal_at_ft``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Sequence

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.integrate import solve_ivp

from . import atmosphere, wind
from .tethers import Tether
from .validation import check_array, check_range

__all__ = [
    "DEFAULT_STEP_FT",
    "DEFAULT_CD",
    "PROFILE_COLUMNS",
    "CableSolution",
    "CableBatch",
    "normal_drag",
    "standard_density",
    "tabulated_operational_wind",
    "solve",
    "solve_many",
    "catenary",
    "link_moment",
    "link_damping",
]

#: R1 Table XIII step, ft.
DEFAULT_STEP_FT: float = 200.0
#: R1 §V cable drag coefficient.
DEFAULT_CD: float = 1.1
#: columns of :attr:`CableSolution.profile` (the Table XIII printout columns, plus altitude).
PROFILE_COLUMNS: tuple[str, ...] = (
    "x_ft", "y_ft", "z_ft", "theta_deg", "phi_deg", "tension_lb", "length_ft",
    "wind_fps", "diameter_ft", "weight_lb_per_ft", "altitude_ft",
)

Profile = Callable[[np.ndarray], ArrayLike]
_HALF_PI = 0.5 * math.pi


# --------------------------------------------------------------------------- inputs
def _profile_eval(fn: Profile, h: np.ndarray, name: str, lo: float) -> np.ndarray:
    """Evaluate an altitude profile on an array and check the values."""
    val = np.asarray(fn(h), dtype=float)
    if val.shape != h.shape:
        val = np.broadcast_to(val, h.shape)
    if not math.isfinite(float(val.sum())) or (lo > -math.inf and float(val.min()) < lo):
        bad = val[~(np.isfinite(val) & (val >= lo))].ravel()[0]
        raise ValueError(f"{name} must return finite values >= {lo:g}; got {bad!r}")
    return val


_DENSITY_TABLE_STEP_FT = 5.0
_DENSITY_TABLE_RANGE_FT = (-5000.0, 100_000.0)


@lru_cache(maxsize=1)
def _density_table() -> tuple[np.ndarray, np.ndarray]:
    lo, hi = _DENSITY_TABLE_RANGE_FT
    h = np.arange(lo, hi + 0.5 * _DENSITY_TABLE_STEP_FT, _DENSITY_TABLE_STEP_FT)
    return h, np.asarray(atmosphere.density(h), dtype=float)


def standard_density(altitude_ft: ArrayLike) -> float | np.ndarray:
    """1962 standard-atmosphere density, tabulated every 5 ft and interpolated linearly.

    The default density of :func:`solve`: :func:`tbal.atmosphere.density`
    evaluated once on a 5-ft grid from −5,000 to 100,000 ft (relative
    difference below 1e-7), and that function itself outside the grid.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude, ft.

    Returns
    -------
    float or ndarray
        Air density, slug/ft³.
    """
    h = np.asarray(altitude_ft, dtype=float)
    grid, rho = _density_table()
    if h.size and (float(h.min()) < grid[0] or float(h.max()) > grid[-1]):
        return atmosphere.density(altitude_ft)
    out = np.interp(h, grid, rho)
    return float(out) if out.ndim == 0 else out


def tabulated_operational_wind(
    spacing_ft: float = 1000.0, bottom_ft: float = 0.0, top_ft: float = 30_000.0
) -> wind.TabulatedWind:
    """The R1 operational wind sampled at regular altitudes and interpolated linearly.

    The velocity column of R1 Table XIII follows the operational fit
    ``0.8794 (h + 350)^0.415`` knots at whole thousands of feet and varies
    linearly in between (17.84 ft/s at 77 ft, where the fit gives 18.3 ft/s);
    this builds that profile.

    Parameters
    ----------
    spacing_ft : float
        Altitude interval of the samples, ft (> 0).
    bottom_ft, top_ft : float
        Lowest and highest sample altitude, ft (bottom > −350, top > bottom).

    Returns
    -------
    tbal.wind.TabulatedWind
        Speeds in ft/s at ``bottom_ft, bottom_ft + spacing_ft, ...`` up to at
        least ``top_ft``.
    """
    dh = float(_positive(spacing_ft, "spacing_ft", "ft"))
    lo = check_range(bottom_ft, "bottom_ft", -349.0, 155_000.0, "ft")
    hi = check_range(top_ft, "top_ft", lo, 155_000.0, "ft")
    if hi <= lo:
        raise ValueError("top_ft must lie above bottom_ft")
    nodes = lo + dh * np.arange(int(math.ceil((hi - lo) / dh)) + 1)
    speeds = np.asarray(wind.operational_wind_fps(nodes), dtype=float)
    return wind.TabulatedWind(tuple(nodes.tolist()), tuple(speeds.tolist()))


@dataclass(frozen=True)
class _Environment:
    wind: Profile
    direction: Profile | None
    density: Profile
    trusted: tuple[bool, bool]  # wind, density are tbal's own (no output checks needed)

    def at(self, h: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
        if self.trusted[0]:
            u = np.asarray(self.wind(h), dtype=float)
        else:
            u = _profile_eval(self.wind, h, "wind_fps", 0.0)
        a = None if self.direction is None else _profile_eval(
            self.direction, h, "wind_direction_rad", -np.inf)
        if self.trusted[1]:
            rho = np.asarray(self.density(h), dtype=float)
        else:
            rho = _profile_eval(self.density, h, "density", 0.0)
        return u, a, rho


def _environment(wind_fps: Profile | None, wind_direction_rad: Profile | None,
                 density: Profile | None) -> _Environment:
    for name, fn in (("wind_fps", wind_fps), ("wind_direction_rad", wind_direction_rad),
                     ("density", density)):
        if fn is not None and not callable(fn):
            raise ValueError(f"{name} must be a callable of altitude (ft), got {fn!r}")
    return _Environment(
        wind=wind.operational_wind_fps if wind_fps is None else wind_fps,
        direction=wind_direction_rad,
        density=standard_density if density is None else density,
        trusted=(wind_fps is None, density is None),
    )


def _positive(value: ArrayLike, name: str, unit: str) -> np.ndarray:
    return check_array(value, name, 0.0, np.inf, lo_open=True, hi_open=True, unit=unit)


# --------------------------------------------------------------------------- physics
def normal_drag(
    theta: ArrayLike, phi: ArrayLike, alpha: ArrayLike, speed_fps: ArrayLike,
    density: ArrayLike, diameter_ft: ArrayLike, cd: float = DEFAULT_CD,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Normal pressure drag per unit length on a cable element (R1 App. I §3).

    Parameters
    ----------
    theta, phi : array_like
        Azimuth and polar angle (from the upward vertical) of the element's
        down-cable tangent, rad.
    alpha : array_like
        Direction the wind blows toward, rad from the x axis.
    speed_fps : array_like
        Wind speed, ft/s.
    density : array_like
        Air density, slug/ft³.
    diameter_ft : array_like
        Cable diameter, ft.
    cd : float
        Drag coefficient on the diameter.

    Returns
    -------
    tuple of ndarray
        ``(F'x, F'y, F'z)``, lb/ft: ``D [cos α − sin²φ cos θ cos(θ−α)]``,
        ``D [sin α − sin²φ sin θ cos(θ−α)]``, ``−D sin φ cos φ cos(θ−α)`` with
        ``D = ½ ρ C_D d u² [1 − sin²φ cos²(θ−α)]^½``.
    """
    th, ph, a = (np.asarray(v, dtype=float) for v in (theta, phi, alpha))
    sp, cp = np.sin(ph), np.cos(ph)
    st, ct = np.sin(th), np.cos(th)
    cta = np.cos(th - a)
    u = np.asarray(speed_fps, dtype=float)
    q = (0.5 * cd) * np.asarray(density) * np.asarray(diameter_ft) * u * u * np.sqrt(
        np.maximum(1.0 - (sp * cta) ** 2, 0.0))
    s2c = sp * sp * cta
    return q * (np.cos(a) - s2c * ct), q * (np.sin(a) - s2c * st), -q * sp * cp * cta


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class CableSolution:
    """A steady cable profile from the balloon (first row) to its lower end (last row).

    Parameters
    ----------
    profile : pandas.DataFrame
        One row per step and one for the lower end, columns :data:`PROFILE_COLUMNS`:
        x, y, z (ft, origin at the balloon, x downwind at the top, z up),
        θ and φ of the down-cable tangent (deg; φ from the upward vertical),
        tension (lb), cable length from the balloon (ft), wind speed (ft/s),
        tether diameter (ft) and weight (lb/ft), altitude (ft).
    method : str
        ``"difference"`` or ``"ode"``.
    top_altitude_ft : float
        Balloon altitude, ft.
    ground_altitude_ft : float
        Altitude of the tether site, ft.
    horizontal_at_ft : float or None
        Altitude (ft) where the cable turned horizontal before reaching the
        ground (a second balloon is needed there), else None.
    """

    profile: pd.DataFrame = field(repr=False)
    method: str
    top_altitude_ft: float
    ground_altitude_ft: float
    horizontal_at_ft: float | None = None

    def _last(self, col: str) -> float:
        return float(self.profile[col].iloc[-1])

    @property
    def reached_ground(self) -> bool:
        """True when the cable reaches the ground (does not turn horizontal first)."""
        return self.horizontal_at_ft is None

    @property
    def length_ft(self) -> float:
        """Cable length from the balloon to the lower end, ft."""
        return self._last("length_ft")

    @property
    def downwind_ft(self) -> float:
        """Horizontal displacement of the top relative to the lower end, ft (positive downwind)."""
        return float(math.hypot(self._last("x_ft"), self._last("y_ft")))

    @property
    def bottom_phi_deg(self) -> float:
        """Printout angle PHI at the lower end (from the upward vertical), deg."""
        return self._last("phi_deg")

    @property
    def bottom_angle_deg(self) -> float:
        """θ_B of R1 Fig. 42: angle of the cable from the vertical at its lower end, deg."""
        return 180.0 - self.bottom_phi_deg

    @property
    def bottom_tension_lb(self) -> float:
        """Tension at the lower end, lb."""
        return self._last("tension_lb")

    @property
    def top_tension_lb(self) -> float:
        """Tension at the balloon, lb."""
        return float(self.profile["tension_lb"].iloc[0])

    @property
    def tether_weight_lb(self) -> float:
        """Weight of the cable out, lb."""
        p = self.profile
        seg = np.diff(p["length_ft"].to_numpy())
        w = p["weight_lb_per_ft"].to_numpy()[:-1]
        return float(np.sum(seg * w))

    def at_altitude(self, altitude_ft: ArrayLike) -> pd.DataFrame:
        """The profile interpolated (linearly in altitude) at given altitudes.

        Parameters
        ----------
        altitude_ft : float or array_like
            Altitudes within the solved cable, ft.

        Returns
        -------
        pandas.DataFrame
            Columns :data:`PROFILE_COLUMNS` plus ``cable_weight_lb`` (weight of
            the cable from the balloon down to that altitude).
        """
        p = self.profile
        lo, hi = float(p["altitude_ft"].min()), float(p["altitude_ft"].max())
        h = np.atleast_1d(check_array(altitude_ft, "altitude_ft", lo - 1e-6, hi + 1e-6,
                                      unit="ft"))
        alt = p["altitude_ft"].to_numpy()[::-1]
        out = {c: np.interp(h, alt, p[c].to_numpy()[::-1]) for c in PROFILE_COLUMNS}
        out["altitude_ft"] = h
        out["cable_weight_lb"] = out["length_ft"] * out["weight_lb_per_ft"]
        return pd.DataFrame(out)

    def to_frame(self) -> pd.DataFrame:
        """The profile table (a copy).

        Returns
        -------
        pandas.DataFrame
        """
        return self.profile.copy()


@dataclass(frozen=True)
class CableBatch:
    """End results of many cables solved at once by :func:`solve_many`.

    Parameters
    ----------
    length_ft, downwind_ft, bottom_phi_deg, bottom_tension_lb, top_tension_lb, tether_weight_lb : ndarray
        As the :class:`CableSolution` properties, one value per cable (ft, ft,
        deg, lb, lb, lb).
    horizontal_at_ft : ndarray
        Altitude where the cable turned horizontal (ft); NaN for cables that
        reached the ground (see ``reached_ground``).
    reached_ground : ndarray of bool
        Whether each cable reached the ground.
    solutions : tuple of CableSolution
        Full profiles, when requested (``profiles=True``), else empty.
    """

    length_ft: np.ndarray
    downwind_ft: np.ndarray
    bottom_phi_deg: np.ndarray
    bottom_tension_lb: np.ndarray
    top_tension_lb: np.ndarray
    tether_weight_lb: np.ndarray
    horizontal_at_ft: np.ndarray
    reached_ground: np.ndarray
    solutions: tuple[CableSolution, ...] = field(default=(), repr=False)

    def __len__(self) -> int:
        return int(self.length_ft.size)

    @property
    def bottom_angle_deg(self) -> np.ndarray:
        """θ_B: angle from the vertical at the lower end, deg."""
        return 180.0 - self.bottom_phi_deg

    def to_frame(self) -> pd.DataFrame:
        """One row per cable.

        Returns
        -------
        pandas.DataFrame
            Columns ``length_ft, downwind_ft, bottom_phi_deg, bottom_angle_deg,
            bottom_tension_lb, top_tension_lb, tether_weight_lb, horizontal_at_ft,
            reached_ground``.
        """
        return pd.DataFrame({
            "length_ft": self.length_ft, "downwind_ft": self.downwind_ft,
            "bottom_phi_deg": self.bottom_phi_deg, "bottom_angle_deg": self.bottom_angle_deg,
            "bottom_tension_lb": self.bottom_tension_lb, "top_tension_lb": self.top_tension_lb,
            "tether_weight_lb": self.tether_weight_lb, "horizontal_at_ft": self.horizontal_at_ft,
            "reached_ground": self.reached_ground,
        })


# --------------------------------------------------------------------------- checks
@dataclass(frozen=True)
class _Cases:
    diameter: np.ndarray
    weight: np.ndarray
    top: np.ndarray
    lift: np.ndarray
    drag: np.ndarray
    step: np.ndarray
    ground: np.ndarray
    max_length: np.ndarray

    @property
    def n(self) -> int:
        return int(self.top.size)


def _cases(diameter, weight, top, lift, drag, step, ground, max_length, cd) -> _Cases:
    diameter = _positive(diameter, "diameter_ft", "ft")
    weight = _positive(weight, "weight_lb_per_ft", "lb/ft")
    top = check_array(top, "top_altitude_ft", -349.0, 155_000.0, unit="ft")
    lift = _positive(lift, "lift_lb", "lb")
    drag = check_array(drag, "drag_lb", 0.0, np.inf, hi_open=True, unit="lb")
    step = _positive(DEFAULT_STEP_FT if step is None else step, "step_ft", "ft")
    ground = check_array(ground, "ground_altitude_ft", -349.0, 155_000.0, unit="ft")
    check_range(cd, "cd", 0.0, 10.0)
    arrays = np.broadcast_arrays(diameter, weight, top, lift, drag, step, ground)
    arrays = [np.ascontiguousarray(a, dtype=float).ravel() for a in arrays]
    d, w, t, li, dr, st, gr = arrays
    if np.any(t <= gr):
        raise ValueError("top_altitude_ft must lie above ground_altitude_ft")
    if max_length is None:
        ml = 10.0 * (t - gr) + 10.0 * st
    else:
        ml = np.broadcast_to(_positive(max_length, "max_length_ft", "ft"), t.shape).astype(float)
    return _Cases(d, w, t, li, dr, st, gr, ml)


def _top_state(c: _Cases, env: _Environment) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """θ0, φ0, T0 of the down-cable tangent at the balloon."""
    a_top = np.zeros(c.n) if env.direction is None else _profile_eval(
        env.direction, c.top, "wind_direction_rad", -np.inf)
    fx, fy = c.drag * np.cos(a_top), c.drag * np.sin(a_top)
    theta0 = a_top + math.pi
    phi0 = np.arctan2(np.hypot(fx, fy), -c.lift)
    return theta0, phi0, np.hypot(c.lift, c.drag)


# --------------------------------------------------------------------------- difference scheme
@dataclass(frozen=True)
class _Run:
    hist: dict[str, np.ndarray]  # each (n_nodes, n_cables)
    end_index: np.ndarray       # node i of the last full step
    end_frac: np.ndarray        # fraction of step i -> i+1 to the lower end
    horizontal: np.ndarray      # bool


class _NumpyOps:
    """Array operations of the difference step (many cables)."""

    sin, cos, arctan2, sqrt, hypot = np.sin, np.cos, np.arctan2, np.sqrt, np.hypot
    abs, maximum, minimum, where = np.abs, np.maximum, np.minimum, np.where

    @staticmethod
    def any(mask: np.ndarray) -> bool:
        return bool(mask.any())


class _ScalarOps:
    """The same operations on Python floats (one cable: no array overhead)."""

    sin, cos, arctan2, sqrt, hypot = math.sin, math.cos, math.atan2, math.sqrt, math.hypot
    abs, maximum, minimum, any = abs, max, min, bool

    @staticmethod
    def where(cond: bool, a: float, b: float) -> float:
        return a if cond else b


def _difference_kernel(ops, th, ph, tt, ds, w, qconst, top, ground, max_steps, env_at):
    """R1 App. I §5 steps for one cable (floats) or many (arrays), with ``ops`` as backend.

    ``env_at(h)`` returns wind speed, (cos α, sin α) and density at altitudes ``h``.
    Returns the node history and, per cable, the last step index, the
    fraction of it to the lower end and whether the cable turned horizontal.
    """
    x = y = z = th * 0.0
    active = (th == th)
    end_index = th * 0.0
    end_frac = th * 0.0 + 1.0
    horizontal = th != th
    hist: list[tuple] = []
    for k in range(max_steps + 1):
        u, ca, sa, rho = env_at(ops.maximum(top + z, ground))
        hist.append((th, ph, tt, x, y, z, u))
        if k == max_steps or not ops.any(active):
            break
        sp, cp = ops.sin(ph), ops.cos(ph)
        st, ct = ops.sin(th), ops.cos(th)
        cta = ct * ca + st * sa                  # cos(θ − α)
        sc = sp * cta
        q = qconst * rho * u * u * ops.sqrt(ops.maximum(1.0 - sc * sc, 0.0))
        fx = q * (ca - sp * sc * ct)
        fy = q * (sa - sp * sc * st)
        fz = -q * cp * sc
        tsp = tt * sp
        # θ_{i+1} − θ_i from tan θ_{i+1} = Hy/Hx by the tangent-difference identity
        dth = ops.arctan2(ds * (fx * st - fy * ct), tsp - ds * (fx * ct + fy * st))
        th1 = th + dth
        hx = tsp * ct - ds * fx                  # = T_{i+1} sin φ_{i+1} cos θ_{i+1}
        hy = tsp * st - ds * fy                  # = T_{i+1} sin φ_{i+1} sin θ_{i+1}
        vz = tt * cp + w * ds - ds * fz          # = T_{i+1} cos φ_{i+1}
        s1, c1 = ops.sin(th1), ops.cos(th1)
        use_sin = ops.abs(s1) >= ops.abs(c1)     # R1's alternate equation where sin θ -> 0
        hh = ops.where(use_sin, hy, hx) / ops.where(use_sin, s1, c1)
        # φ_{i+1} − φ_i from tan φ_{i+1} = hh / vz, by the same identity
        dph = ops.arctan2(hh * cp - vz * sp, vz * cp + hh * sp)
        ph1 = ph + dph
        cph1 = ops.cos(ph1)
        ok = ops.abs(cph1) > 1e-9
        tt1 = ops.where(ok, vz / ops.where(ok, cph1, 1.0), ops.hypot(hh, vz))
        x1 = x + ds * sp * ct
        y1 = y + ds * sp * st
        z1 = z + ds * cp
        # lower end within this step: the ground, or the cable turning horizontal
        h0 = top + z
        h1 = top + z1
        at_ground = active & (h1 <= ground)
        turned = active & (ph1 <= _HALF_PI)
        done = at_ground | turned
        if ops.any(done):
            fg = ops.where(at_ground, (h0 - ground) / ops.where(at_ground, h0 - h1, 1.0), math.inf)
            fh = ops.where(turned, (ph - _HALF_PI) / ops.where(turned, ph - ph1, 1.0), math.inf)
            end_frac = ops.where(done, ops.minimum(fg, fh), end_frac)
            horizontal = ops.where(done, fh < fg, horizontal)
            end_index = ops.where(done, k, end_index)
        th = ops.where(active, th1, th)
        ph = ops.where(active, ph1, ph)
        tt = ops.where(active, tt1, tt)
        x = ops.where(active, x1, x)
        y = ops.where(active, y1, y)
        z = ops.where(active, z1, z)
        active = active & ~done if ops is _NumpyOps else (active and not done)
    return hist, end_index, end_frac, horizontal, active


def _difference(c: _Cases, env: _Environment, cd: float) -> _Run:
    """R1 App. I §5 difference scheme: all cables stepped together."""
    th, ph, tt = _top_state(c, env)
    max_steps = int(np.ceil(np.max(c.max_length / c.step)))
    qconst = 0.5 * cd * c.diameter
    keys = ("theta", "phi", "tension", "x", "y", "z", "wind")
    if c.n == 1:
        ops = _ScalarOps
        buf = np.empty(1)

        def env_at(h):
            buf[0] = h
            u, a, rho = env.at(buf)
            if a is None:
                return float(u[0]), 1.0, 0.0, float(rho[0])
            return float(u[0]), math.cos(a[0]), math.sin(a[0]), float(rho[0])

        hist, i_end, f_end, horiz, active = _difference_kernel(
            ops, float(th[0]), float(ph[0]), float(tt[0]), float(c.step[0]),
            float(c.weight[0]), float(qconst[0]), float(c.top[0]), float(c.ground[0]),
            max_steps, env_at)
        arr = np.array(hist, dtype=float)
        hist_d = {k: arr[:, j:j + 1] for j, k in enumerate(keys)}
        i_end, f_end = np.array([int(i_end)]), np.array([float(f_end)])
        horiz, active = np.array([bool(horiz)]), np.array([bool(active)])
    else:
        def env_at(h):
            u, a, rho = env.at(h)
            if a is None:
                return u, 1.0, 0.0, rho
            return u, np.cos(a), np.sin(a), rho

        hist, i_end, f_end, horiz, active = _difference_kernel(
            _NumpyOps, th, ph, tt, c.step, c.weight, qconst, c.top, c.ground, max_steps, env_at)
        hist_d = {k: np.stack([row[j] for row in hist]) for j, k in enumerate(keys)}
        i_end = i_end.astype(np.int64)
    if np.any(active):
        raise ValueError(
            f"{int(np.sum(active))} cable(s) neither reached the ground nor turned horizontal "
            f"within max_length_ft (up to {float(np.max(c.max_length)):g} ft)"
        )
    return _Run(hist_d, np.asarray(i_end, dtype=np.int64), np.asarray(f_end, dtype=float),
                np.asarray(horiz, dtype=bool))


def _end_values(run: _Run, c: _Cases) -> dict[str, np.ndarray]:
    """Lower-end values, interpolated within the last step."""
    cols = np.arange(c.n)
    i, f = run.end_index, run.end_frac
    out = {}
    for key, arr in run.hist.items():
        if key == "wind":
            continue
        a0, a1 = arr[i, cols], arr[i + 1, cols]
        out[key] = a0 + f * (a1 - a0)
    out["length"] = (i + f) * c.step
    return out


def _profile_frame(x, y, z, theta, phi, tension, length, speed, diameter, weight,
                   top) -> pd.DataFrame:
    n = len(x)
    return pd.DataFrame({
        "x_ft": x, "y_ft": y, "z_ft": z,
        "theta_deg": np.degrees(theta), "phi_deg": np.degrees(phi),
        "tension_lb": tension, "length_ft": length, "wind_fps": speed,
        "diameter_ft": np.full(n, diameter), "weight_lb_per_ft": np.full(n, weight),
        "altitude_ft": top + np.asarray(z),
    })


def _solution_from_run(run: _Run, c: _Cases, env: _Environment, j: int) -> CableSolution:
    i = int(run.end_index[j])
    f = float(run.end_frac[j])
    hist = {k: v[: i + 2, j] for k, v in run.hist.items()}
    ends = {k: v[i] + f * (v[i + 1] - v[i]) for k, v in hist.items()}
    top, ground = float(c.top[j]), float(c.ground[j])
    h_end = top + ends["z"]
    speed_end = float(_profile_eval(env.wind, np.array([max(h_end, ground)]), "wind_fps", 0.0)[0])
    keep = slice(0, i + 1)
    length = np.arange(i + 1) * c.step[j]
    horiz = bool(run.horizontal[j])
    prof = _profile_frame(
        np.append(hist["x"][keep], ends["x"]), np.append(hist["y"][keep], ends["y"]),
        np.append(hist["z"][keep], ends["z"]), np.append(hist["theta"][keep], ends["theta"]),
        np.append(hist["phi"][keep], ends["phi"]),
        np.append(hist["tension"][keep], ends["tension"]),
        np.append(length, (i + f) * c.step[j]), np.append(hist["wind"][keep], speed_end),
        float(c.diameter[j]), float(c.weight[j]), top,
    )
    return CableSolution(prof, "difference", top, ground, float(h_end) if horiz else None)


# --------------------------------------------------------------------------- ODE
def _solve_ode(c: _Cases, env: _Environment, cd: float, rtol: float) -> CableSolution:
    th0, ph0, t0 = (float(v[0]) for v in _top_state(c, env))
    d, w = float(c.diameter[0]), float(c.weight[0])
    top, ground, ds = float(c.top[0]), float(c.ground[0]), float(c.step[0])
    qc = 0.5 * cd * d
    v0 = t0 * np.array([math.sin(ph0) * math.cos(th0), math.sin(ph0) * math.sin(th0),
                        math.cos(ph0)])
    buf = np.empty(1)

    def rhs(_s: float, yv: np.ndarray) -> np.ndarray:
        vx, vy, vz = yv[0], yv[1], yv[2]
        tension = math.sqrt(vx * vx + vy * vy + vz * vz)
        tx, ty, tz = vx / tension, vy / tension, vz / tension
        buf[0] = max(top + yv[5], ground)
        u, a, rho = env.at(buf)
        u0, rho0 = float(u[0]), float(rho[0])
        al = 0.0 if a is None else float(a[0])
        wx, wy = u0 * math.cos(al), u0 * math.sin(al)
        un = wx * tx + wy * ty
        nx, ny, nz = wx - un * tx, wy - un * ty, -un * tz
        q = qc * rho0 * math.sqrt(nx * nx + ny * ny + nz * nz)
        return np.array([-q * nx, -q * ny, -q * nz + w, tx, ty, tz])

    def hit_ground(_s: float, yv: np.ndarray) -> float:
        return top + yv[5] - ground

    def flat(_s: float, yv: np.ndarray) -> float:
        return yv[2]

    hit_ground.terminal = True
    hit_ground.direction = -1
    flat.terminal = True
    flat.direction = 1
    s_max = float(c.max_length[0])
    sol = solve_ivp(rhs, (0.0, s_max), np.concatenate([v0, np.zeros(3)]), method="DOP853",
                    rtol=rtol, atol=rtol * 1e-2, dense_output=True, events=(hit_ground, flat))
    if sol.status != 1:
        raise ValueError(
            f"the cable neither reached the ground nor turned horizontal within "
            f"max_length_ft = {s_max:g} ft"
        )
    horiz = sol.t_events[1].size > 0 and (
        sol.t_events[0].size == 0 or sol.t_events[1][0] < sol.t_events[0][0])
    s_end = float(sol.t[-1])
    s_nodes = np.arange(0.0, s_end, ds)
    if s_end - s_nodes[-1] < 1e-9 * ds:
        s_nodes = s_nodes[:-1]
    s_all = np.append(s_nodes, s_end)
    yy = sol.sol(s_all)
    yy[:, -1] = sol.y[:, -1]
    vx, vy, vz, x, y, z = yy
    theta = np.arctan2(vy, vx)
    theta = th0 + (theta - th0 + math.pi) % (2.0 * math.pi) - math.pi
    phi = np.arctan2(np.hypot(vx, vy), vz)
    h = np.maximum(top + z, ground)
    speed = _profile_eval(env.wind, h, "wind_fps", 0.0)
    prof = _profile_frame(x, y, z, theta, phi, np.sqrt(vx**2 + vy**2 + vz**2), s_all, speed,
                          d, w, top)
    return CableSolution(prof, "ode", top, ground, float(top + z[-1]) if horiz else None)


# --------------------------------------------------------------------------- public API
def solve(
    tether: Tether,
    top_altitude_ft: float,
    lift_lb: float,
    drag_lb: float,
    *,
    wind_fps: Profile | None = None,
    wind_direction_rad: Profile | None = None,
    density: Profile | None = None,
    cd: float = DEFAULT_CD,
    method: str = "difference",
    step_ft: float | None = None,
    ground_altitude_ft: float = 0.0,
    max_length_ft: float | None = None,
    rtol: float = 1e-10,
) -> CableSolution:
    """Steady 3-D profile of a tether from a balloon down to the ground (R1 App. I).

    Parameters
    ----------
    tether : Tether
        Cable diameter (drag reference, ft) and weight (lb/ft).
    top_altitude_ft : float
        Balloon (float) altitude, ft, above ``ground_altitude_ft``.
    lift_lb : float
        Upward force of the balloon on the cable top, L_N = L_S + L, lb (> 0).
    drag_lb : float
        Balloon drag, lb (≥ 0), applied downwind (along the wind at the top).
    wind_fps : callable, optional
        Wind speed (ft/s) as a function of altitude (ft, numpy arrays);
        default the R1 operational profile.
    wind_direction_rad : callable, optional
        Direction the wind blows toward (rad from x) as a function of altitude;
        default 0 everywhere.
    density : callable, optional
        Air density (slug/ft³) as a function of altitude; default the 1962
        standard atmosphere (:func:`standard_density`).
    cd : float
        Cable drag coefficient on its diameter (R1: 1.1).
    method : {"difference", "ode"}
        R1's difference scheme, or the adaptive integration of the same equations.
    step_ft : float, optional
        Cable length per step, ft (> 0); default 200 ft (Table XIII).  For
        ``"ode"`` it sets the spacing of the profile rows only.
    ground_altitude_ft : float
        Tether-site altitude, ft.
    max_length_ft : float, optional
        Longest cable to try, ft; default ten times the height.
    rtol : float
        Relative tolerance of the ``"ode"`` integration.

    Returns
    -------
    CableSolution
        The profile, ending at the ground or where the cable turns horizontal.

    Raises
    ------
    ValueError
        For non-positive weight, diameter, lift or step, negative or non-finite
        drag, a top at or below the ground, an unknown method, or a cable that
        does not end within ``max_length_ft``.
    """
    if not isinstance(tether, Tether):
        raise ValueError(f"tether must be a tbal.tethers.Tether, got {tether!r}")
    if method not in ("difference", "ode"):
        raise ValueError(f"method must be 'difference' or 'ode', got {method!r}")
    for name, val in (("top_altitude_ft", top_altitude_ft), ("lift_lb", lift_lb),
                      ("drag_lb", drag_lb), ("ground_altitude_ft", ground_altitude_ft)):
        if np.ndim(val) != 0:
            raise ValueError(f"{name} must be a scalar (use solve_many for arrays)")
    env = _environment(wind_fps, wind_direction_rad, density)
    c = _cases(tether.diameter_ft, tether.weight_lb_per_ft, top_altitude_ft, lift_lb, drag_lb,
               step_ft, ground_altitude_ft, max_length_ft, cd)
    if method == "ode":
        check_range(rtol, "rtol", 1e-13, 1e-3)
        return _solve_ode(c, env, float(cd), float(rtol))
    return _solution_from_run(_difference(c, env, float(cd)), c, env, 0)


def solve_many(
    tether: Tether | Sequence[Tether],
    top_altitude_ft: ArrayLike,
    lift_lb: ArrayLike,
    drag_lb: ArrayLike,
    *,
    wind_fps: Profile | None = None,
    wind_direction_rad: Profile | None = None,
    density: Profile | None = None,
    cd: float = DEFAULT_CD,
    step_ft: ArrayLike | None = None,
    ground_altitude_ft: ArrayLike = 0.0,
    max_length_ft: ArrayLike | None = None,
    profiles: bool = False,
) -> CableBatch:
    """Many cables by the R1 difference scheme at once (vectorized over cables).

    Every cable argument broadcasts against the others; each cable gives the
    same numbers as :func:`solve` with ``method="difference"``.

    Parameters
    ----------
    tether : Tether or sequence of Tether
        One tether for all cables, or one per cable.
    top_altitude_ft, lift_lb, drag_lb : array_like
        Balloon altitude (ft), total lift L_N (lb, > 0) and drag (lb, ≥ 0).
    wind_fps, wind_direction_rad, density : callable, optional
        Profiles of altitude (ft) as in :func:`solve`, shared by all cables.
    cd : float
        Cable drag coefficient.
    step_ft : array_like, optional
        Step per cable, ft (default 200 ft).
    ground_altitude_ft : array_like
        Tether-site altitude, ft.
    max_length_ft : array_like, optional
        Longest cable to try, ft (default ten times the height).
    profiles : bool
        Also return each cable's full :class:`CableSolution`.

    Returns
    -------
    CableBatch
        End values per cable (flattened in broadcast order).

    Raises
    ------
    ValueError
        As :func:`solve`, for any cable.
    """
    if isinstance(tether, Tether):
        diam, wt = tether.diameter_ft, tether.weight_lb_per_ft
    else:
        tethers = list(tether)
        if not tethers or not all(isinstance(t, Tether) for t in tethers):
            raise ValueError("tether must be a Tether or a non-empty sequence of Tether")
        diam = np.array([t.diameter_ft for t in tethers])
        wt = np.array([t.weight_lb_per_ft for t in tethers])
    env = _environment(wind_fps, wind_direction_rad, density)
    c = _cases(diam, wt, top_altitude_ft, lift_lb, drag_lb, step_ft, ground_altitude_ft,
               max_length_ft, cd)
    run = _difference(c, env, float(cd))
    e = _end_values(run, c)
    sols = tuple(_solution_from_run(run, c, env, j) for j in range(c.n)) if profiles else ()
    return CableBatch(
        length_ft=e["length"],
        downwind_ft=np.hypot(e["x"], e["y"]),
        bottom_phi_deg=np.degrees(e["phi"]),
        bottom_tension_lb=e["tension"],
        top_tension_lb=np.hypot(c.lift, c.drag),
        tether_weight_lb=e["length"] * c.weight,
        horizontal_at_ft=np.where(run.horizontal, c.top + e["z"], np.nan),
        reached_ground=~run.horizontal,
        solutions=sols,
    )


# --------------------------------------------------------------------------- exact case
def catenary(
    tether: Tether, lift_lb: float, horizontal_lb: float, length_ft: ArrayLike
) -> pd.DataFrame:
    """Exact zero-wind cable with a horizontal force at the top (R1 App. I §3 catenary).

    Parameters
    ----------
    tether : Tether
        Uniform cable (weight lb/ft).
    lift_lb : float
        Upward force at the top, lb (> 0).
    horizontal_lb : float
        Horizontal force at the top (along +x), lb (> 0).
    length_ft : float or array_like
        Cable lengths from the top, ft (≥ 0).

    Returns
    -------
    pandas.DataFrame
        Columns ``length_ft, x_ft, z_ft, tension_lb, phi_deg`` in the
        :class:`CableSolution` axes.
    """
    li = check_range(lift_lb, "lift_lb", 0.0, np.inf, "lb")
    hz = check_range(horizontal_lb, "horizontal_lb", 0.0, np.inf, "lb")
    if li <= 0 or hz <= 0:
        raise ValueError("lift_lb and horizontal_lb must be > 0 lb")
    s = np.atleast_1d(check_array(length_ft, "length_ft", 0.0, np.inf, unit="ft"))
    w = tether.weight_lb_per_ft
    v = li - w * s
    tension = np.hypot(hz, v)
    x = -(hz / w) * (np.arcsinh(li / hz) - np.arcsinh(v / hz))
    z = (tension - math.hypot(hz, li)) / w
    return pd.DataFrame({"length_ft": s, "x_ft": x, "z_ft": z, "tension_lb": tension,
                         "phi_deg": np.degrees(np.arctan2(hz, -v))})


# --------------------------------------------------------------------------- link damping
def link_moment(
    density: float, wind_fps: float, diameter_ft: float, link_length_ft: float,
    theta_rad: float, theta_dot_rad_s: ArrayLike = 0.0, u_fps: ArrayLike = 0.0,
    cd: float = DEFAULT_CD,
) -> float | np.ndarray:
    """Aerodynamic moment about the lower end of a straight cable link (R1 §V.2).

    ``M = ½ ρ C_D t cos²θ ∫₀ˢ (V + u + σ θ̇ cos θ)² σ dσ``, with uniform ρ and V.

    Parameters
    ----------
    density : float
        Air density, slug/ft³.
    wind_fps : float
        Wind speed V, ft/s.
    diameter_ft : float
        Cable diameter t, ft.
    link_length_ft : float
        Link length s, ft.
    theta_rad : float
        Link inclination from the vertical, rad.
    theta_dot_rad_s : float or array_like
        Link rotation rate, rad/s.
    u_fps : float or array_like
        Horizontal velocity of the link's lower end, ft/s.
    cd : float
        Drag coefficient (R1: 1.1, so ½ C_D = 0.55).

    Returns
    -------
    float or ndarray
        Moment, ft lb.
    """
    a = wind_fps + np.asarray(u_fps, dtype=float)
    b = np.asarray(theta_dot_rad_s, dtype=float) * math.cos(theta_rad)
    s = link_length_ft
    integral = a * a * s**2 / 2.0 + 2.0 * a * b * s**3 / 3.0 + b * b * s**4 / 4.0
    m = 0.5 * cd * density * diameter_ft * math.cos(theta_rad) ** 2 * integral
    return float(m) if np.ndim(m) == 0 else m


def link_damping(
    density: float, wind_fps: float, diameter_ft: float, link_length_ft: float,
    theta_rad: float, cd: float = DEFAULT_CD,
) -> tuple[float, float]:
    """Damping derivatives of a cable link at rest (R1 §V.2).

    Parameters
    ----------
    density : float
        Air density ρ, slug/ft³ (> 0).
    wind_fps : float
        Wind speed V, ft/s (≥ 0).
    diameter_ft : float
        Cable diameter t, ft (> 0).
    link_length_ft : float
        Link length s, ft (> 0).
    theta_rad : float
        Link inclination from the vertical, rad.
    cd : float
        Drag coefficient.

    Returns
    -------
    tuple of float
        ``(∂M/∂θ̇, ∂M/∂u)``: ``(C_D/3) ρ V t s³ cos³θ`` (R1: 0.366 ρ V t s³ cos³θ),
        ft lb s; and ``(C_D/2) ρ V t s² cos²θ`` (R1: 0.55 ρ V t s² cos²θ), lb s.
    """
    rho = float(_positive(density, "density", "slug/ft3"))
    v = check_range(wind_fps, "wind_fps", 0.0, np.inf, "ft/s")
    t = float(_positive(diameter_ft, "diameter_ft", "ft"))
    s = float(_positive(link_length_ft, "link_length_ft", "ft"))
    th = check_range(theta_rad, "theta_rad", -math.pi, math.pi, "rad")
    c = math.cos(th)
    return (cd / 3.0 * rho * v * t * s**3 * c**3, 0.5 * cd * rho * v * t * s**2 * c**2)
