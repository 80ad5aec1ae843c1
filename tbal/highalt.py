"""Generalized pendulation, spin and bounce model of a high-altitude balloon train (R4).

The balloon (link 1, mass ``m0`` at its centre of mass), a suspension link
(point masses ``m1`` at the balloon's lower end and ``m2`` at the suspension's
lower end) and a research platform (``m3``) hang from one another through
spherical joints.  For small motion about float equilibrium R4's Lagrange
equations (its eq. 13) split into four uncoupled problems

.. math:: M_i \\ddot q_i + C_i \\dot q_i + K_i q_i = F_i\\,[w, \\dot w]^T

* planes 1 and 2: translation and pendulation, ``q = (u_i, θ_i(1), θ_i(2), θ_i(3))``
  (ft, rad), horizontal displacement of the mass ``m_k`` being
  ``u_i + (-1)^i Σ_{j≤k} r_j θ_i(j)``;
* plane 3: bounce and spin, ``q = (u_3, θ_3(1), θ_3(2), θ_3(3))``.

Units are US customary throughout (ft, slug, lb, s, rad), as R4's Table 1.
The gust enters through the six inputs :data:`GUST_INPUTS` (gust velocity
components, ft/s, and their rates, ft/s², along the platform body axes).

Coordinates with zero inertia (the torsional inertia of the suspension link is
zero for point masses on a line) are eliminated exactly: by static condensation
when they carry no damping, as first-order states when they do.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import lru_cache
from typing import Iterator, Literal

import control
import numpy as np
import pandas as pd
import scipy.linalg
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from . import atmosphere, published
from .units import FT_M
from .validation import check_array, check_positive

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
    "sensitivity",
    "added_inertia_iteration",
]

#: the three uncoupled problems of eq. 13 (1, 2: pendulation planes; 3: bounce and spin).
PLANES: tuple[int, ...] = (1, 2, 3)

#: generalized coordinates of each plane (ft for ``u``, rad for the link angles).
COORDINATES: dict[int, tuple[str, ...]] = {
    i: (f"u{i}", f"theta{i}_1", f"theta{i}_2", f"theta{i}_3") for i in PLANES
}

#: gust inputs of :meth:`LinkedBalloonSystem.matrices` and ``state_space``:
#: velocity components (ft/s) then their rates (ft/s²) along the platform body axes.
GUST_INPUTS: tuple[str, ...] = ("w1", "w2", "w3", "w1_dot", "w2_dot", "w3_dot")

#: sign conventions for the moment of the dynamic buoyancy force about the balloon's
#: centre of mass: ``"eq13"`` as R4's eq. 13 prints it, ``"consistent"`` with the
#: centre of buoyancy lying ``eps3`` below the centre of mass as R4's potential (eq. 6) puts it.
GUST_MOMENTS: tuple[str, ...] = ("eq13", "consistent")

#: time-propagation methods of :meth:`LinkedBalloonSystem.gust_response`.
METHODS: tuple[str, ...] = ("exact", "ivp")

_POSITIVE = ("m0", "m1", "m2", "m3", "r1", "r2", "r3", "g", "V_b", "D", "rho_a", "mu_a", "mu_h",
             "P0")
_NONNEGATIVE = ("m0_star", "I11_1", "I22_1", "I33_1", "I11_star", "I22_star", "I33_star",
                "I33_2", "I11_3", "I22_3", "I33_3", "rho_h", "alpha", "k2", "k3", "c1", "c2",
                "c3", "C1_0", "C2_0", "C3_0", "K0")
_UNITS = {
    "m0": "slug", "m0_star": "slug", "m1": "slug", "m2": "slug", "m3": "slug",
    "r1": "ft", "r2": "ft", "r3": "ft", "eps1": "ft", "eps2": "ft", "eps3": "ft", "D": "ft",
    "g": "ft/s²", "V_b": "ft³", "rho_a": "slug/ft³", "rho_h": "slug/ft³",
    "mu_a": "slug/(ft·s)", "mu_h": "slug/(ft·s)", "alpha": "", "k2": "lb·ft/rad",
    "k3": "lb·ft/rad", "c1": "lb·ft·s/rad", "c2": "lb·ft·s/rad", "c3": "lb·ft·s/rad",
    "C1_0": "lb·s/ft", "C2_0": "lb·s/ft", "C3_0": "lb·s/ft", "K0": "lb/ft", "P0": "lb/ft²",
    "gamma_h": "",
}


def _unit(name: str) -> str:
    return _UNITS.get(name, "slug·ft²")


@dataclass(frozen=True)
class PlaneMatrices:
    """The matrices of one uncoupled problem of R4's eq. 13.

    Unpacks as ``M, C, K, F = system.matrices(plane)``.

    Parameters
    ----------
    plane : int
        1, 2 (pendulation) or 3 (bounce and spin).
    M : ndarray, shape (4, 4)
        Mass matrix (slug, slug·ft, slug·ft²).
    C : ndarray, shape (4, 4)
        Damping matrix (lb·s/ft, lb·ft·s/rad).
    K : ndarray, shape (4, 4)
        Stiffness matrix (lb/ft, lb·ft/rad).
    F : ndarray, shape (4, 6)
        Gust-force matrix: the generalized force is ``F @ [w1, w2, w3, ẇ1, ẇ2, ẇ3]``.
    coordinates : tuple of str
        Names of the generalized coordinates.
    """

    plane: int
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    F: np.ndarray
    coordinates: tuple[str, ...]

    def __iter__(self) -> Iterator[np.ndarray]:
        return iter((self.M, self.C, self.K, self.F))

    def to_frame(self, which: str = "M") -> pd.DataFrame:
        """One matrix as a labelled DataFrame.

        Parameters
        ----------
        which : {"M", "C", "K", "F"}
            The matrix.

        Returns
        -------
        pandas.DataFrame
        """
        if which not in ("M", "C", "K", "F"):
            raise ValueError(f"which must be one of 'M', 'C', 'K', 'F'; got {which!r}")
        cols = GUST_INPUTS if which == "F" else self.coordinates
        return pd.DataFrame(getattr(self, which), index=list(self.coordinates), columns=list(cols))


@dataclass(frozen=True)
class ModalResult:
    """Undamped modes of one plane, ``(K − Ω² M) X = 0`` (R4 eq. 17).

    Parameters
    ----------
    plane : int
        The plane.
    frequencies : ndarray
        Natural frequencies Ω, rad/s, ascending.
    shapes : ndarray, shape (4, n)
        Eigenvectors normalized to their first non-zero component (column per mode).
    mass_normalized : ndarray, shape (4, n)
        The same eigenvectors scaled to ``Xᵀ M X = 1``.
    coordinates : tuple of str
        Names of the rows of ``shapes``.
    """

    plane: int
    frequencies: np.ndarray
    shapes: np.ndarray
    mass_normalized: np.ndarray
    coordinates: tuple[str, ...]

    @property
    def periods(self) -> np.ndarray:
        """Periods 2π/Ω, s (infinite for a zero-frequency mode)."""
        with np.errstate(divide="ignore"):
            return np.where(self.frequencies > 0, 2 * np.pi / np.where(
                self.frequencies > 0, self.frequencies, 1.0), np.inf)

    def to_frame(self) -> pd.DataFrame:
        """Frequencies, periods and normalized eigenvectors, one row per mode.

        Returns
        -------
        pandas.DataFrame
            Index ``mode`` (1 ..), columns ``frequency_rad_s``, ``period_s`` and
            ``x_<coordinate>``.
        """
        df = pd.DataFrame({"frequency_rad_s": self.frequencies, "period_s": self.periods})
        for k, name in enumerate(self.coordinates):
            df[f"x_{name}"] = self.shapes[k]
        df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
        return df


@dataclass(frozen=True)
class GustPulse:
    """Periodic trapezoidal gust-velocity pulse of R4 Fig. 5.

    The gust holds ``vorig`` until ``tdelay``, rises linearly to ``vpeak`` in
    ``trise``, holds it for ``width``, falls back in ``tfall`` and repeats every
    ``trepeat`` (all times in s; velocities in any one unit, ft/s in this module).

    Parameters
    ----------
    vorig, vpeak : float
        Base and peak gust velocity.
    tdelay : float
        Delay before the first pulse, s (≥ 0).
    trise, tfall : float
        Rise and fall times, s (> 0).
    width : float
        Time at ``vpeak``, s (≥ 0).
    trepeat : float
        Period, s (≥ trise + width + tfall).
    """

    vorig: float
    vpeak: float
    tdelay: float
    trise: float
    width: float
    tfall: float
    trepeat: float

    def __post_init__(self) -> None:
        check_array(self.vorig, "vorig")
        check_array(self.vpeak, "vpeak")
        check_array(self.tdelay, "tdelay", 0.0, unit="s")
        check_positive(self.trise, "trise", "s")
        check_array(self.width, "width", 0.0, unit="s")
        check_positive(self.tfall, "tfall", "s")
        check_array(self.trepeat, "trepeat", self.trise + self.width + self.tfall, unit="s")

    def velocity(self, t: np.ndarray | float) -> np.ndarray | float:
        """Gust velocity; see :func:`gust_pulse`.

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        float or ndarray
            Gust velocity (unit of ``vpeak``).
        """
        return gust_pulse(t, self.vorig, self.vpeak, self.tdelay, self.trise, self.width,
                          self.tfall, self.trepeat)

    def rate(self, t: np.ndarray | float) -> np.ndarray | float:
        """Gust acceleration; see :func:`gust_pulse_rate`.

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        float or ndarray
            Gust acceleration (unit of ``vpeak`` per second).
        """
        return gust_pulse_rate(t, self.vorig, self.vpeak, self.tdelay, self.trise, self.width,
                               self.tfall, self.trepeat)

    def breakpoints(self, t_end: float) -> np.ndarray:
        """Times in (0, t_end) where the pulse has a corner, s.

        Parameters
        ----------
        t_end : float
            End of the interval, s.

        Returns
        -------
        ndarray
            Sorted corner times.
        """
        n = int(np.ceil(max(t_end - self.tdelay, 0.0) / self.trepeat)) + 1
        starts = self.tdelay + self.trepeat * np.arange(n)
        offsets = np.array([0.0, self.trise, self.trise + self.width,
                            self.trise + self.width + self.tfall])
        pts = np.unique((starts[:, None] + offsets[None, :]).ravel())
        return pts[(pts > 0) & (pts < t_end)]


def _pulse_phase(t, vorig, vpeak, tdelay, trise, width, tfall, trepeat):
    pulse = GustPulse(vorig, vpeak, tdelay, trise, width, tfall, trepeat)  # validates
    tt = np.asarray(check_array(t, "t", unit="s"), dtype=float)
    phase = np.mod(tt - pulse.tdelay, pulse.trepeat)
    started = tt >= pulse.tdelay
    return tt, phase, started


def gust_pulse(t, vorig: float, vpeak: float, tdelay: float, trise: float, width: float,
               tfall: float, trepeat: float):
    """Gust velocity of R4's periodic trapezoidal pulse (its Fig. 5).

    Parameters
    ----------
    t : float or array_like
        Time, s.
    vorig, vpeak : float
        Base and peak velocity (any unit; the result has the same unit).
    tdelay : float
        Delay before the first pulse, s.
    trise : float
        Rise time, s.
    width : float
        Time held at ``vpeak``, s.
    tfall : float
        Fall time, s.
    trepeat : float
        Repetition period, s.

    Returns
    -------
    float or ndarray
        Gust velocity at ``t``.
    """
    tt, ph, started = _pulse_phase(t, vorig, vpeak, tdelay, trise, width, tfall, trepeat)
    dv = vpeak - vorig
    shape = np.select(
        [ph < trise, ph < trise + width, ph < trise + width + tfall],
        [ph / trise, np.ones_like(ph), 1.0 - (ph - trise - width) / tfall],
        default=0.0,
    )
    out = vorig + dv * np.where(started, shape, 0.0)
    return float(out) if np.ndim(t) == 0 else out


def gust_pulse_rate(t, vorig: float, vpeak: float, tdelay: float, trise: float, width: float,
                    tfall: float, trepeat: float):
    """Time derivative of :func:`gust_pulse` (piecewise constant, right-continuous).

    Parameters
    ----------
    t : float or array_like
        Time, s.
    vorig, vpeak : float
        Base and peak velocity.
    tdelay, trise, width, tfall, trepeat : float
        Pulse times, s (see :func:`gust_pulse`).

    Returns
    -------
    float or ndarray
        Gust acceleration at ``t`` (velocity unit per second).
    """
    tt, ph, started = _pulse_phase(t, vorig, vpeak, tdelay, trise, width, tfall, trepeat)
    dv = vpeak - vorig
    slope = np.select(
        [ph < trise, ph < trise + width, ph < trise + width + tfall],
        [np.full_like(ph, 1.0 / trise), np.zeros_like(ph), np.full_like(ph, -1.0 / tfall)],
        default=0.0,
    )
    out = dv * np.where(started, slope, 0.0)
    return float(out) if np.ndim(t) == 0 else out


def gust_case(case: int) -> GustPulse:
    """R4's gust pulse for its case 1 or 2 (Fig. 5), velocities converted to ft/s.

    Parameters
    ----------
    case : int
        1 or 2.

    Returns
    -------
    GustPulse
    """
    if case not in (1, 2):
        raise ValueError(f"case must be 1 or 2 (R4 Fig. 5); got {case!r}")
    return _gust_case(int(case))


@lru_cache(maxsize=2)
def _gust_case(case: int) -> GustPulse:
    v = published.wide("R4", "fig_5")[f"case_{case}"].astype(float).to_dict()
    return GustPulse(vorig=v["vorig"] / FT_M, vpeak=v["vpeak"] / FT_M, tdelay=v["tdelay"],
                     trise=v["trise"], width=v["width"], tfall=v["tfall"],
                     trepeat=v["trepeat"])


@dataclass(frozen=True)
class Response:
    """Time histories of one plane's coordinates.

    Parameters
    ----------
    plane : int
        The plane.
    t : ndarray
        Times, s.
    q : ndarray, shape (4, n)
        Coordinates (ft, rad).
    qdot : ndarray, shape (4, n)
        Their rates (ft/s, rad/s).
    w, wdot : ndarray
        Gust velocity (ft/s) and acceleration (ft/s²) along the plane's axis.
    coordinates : tuple of str
        Row names of ``q``.
    """

    plane: int
    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    w: np.ndarray
    wdot: np.ndarray
    coordinates: tuple[str, ...]

    def to_frame(self) -> pd.DataFrame:
        """All histories as columns, indexed by time.

        Returns
        -------
        pandas.DataFrame
            Index ``t_s``; columns the coordinates, ``<coordinate>_dot``, ``w``, ``w_dot``.
        """
        data = {name: self.q[k] for k, name in enumerate(self.coordinates)}
        data.update({f"{name}_dot": self.qdot[k] for k, name in enumerate(self.coordinates)})
        data["w"] = self.w
        data["w_dot"] = self.wdot
        return pd.DataFrame(data, index=pd.Index(self.t, name="t_s"))


def _check_plane(plane: int) -> int:
    if plane not in PLANES:
        raise ValueError(f"plane must be 1, 2 or 3; got {plane!r}")
    return int(plane)


def _check_moment(gust_moment: str) -> str:
    if gust_moment not in GUST_MOMENTS:
        raise ValueError(f"gust_moment must be one of {GUST_MOMENTS}; got {gust_moment!r}")
    return gust_moment


@dataclass(frozen=True, kw_only=True)
class LinkedBalloonSystem:
    """A balloon, a suspension link and a platform as three linked bodies (R4 Table 1).

    Every field is a symbol of R4's Table 1 (US customary units); fields R4 does
    not print (``I33_2``, ``k3``, ``P0``, ``gamma_h``) are documented in :func:`lacate`.

    Parameters
    ----------
    m0 : float
        Balloon shell and gas mass, slug (> 0).
    m0_star : float
        Apparent (added) mass of the balloon, slug (≥ 0).
    m1, m2, m3 : float
        Masses at the lower ends of links 1, 2, 3, slug (> 0); ``m3`` is the platform.
    r1, r2, r3 : float
        Link lengths, ft (> 0): balloon centre of mass to ``m1``, ``m1`` to ``m2``,
        ``m2`` to ``m3``.
    I11_1, I22_1, I33_1 : float
        Balloon principal moments of inertia, slug·ft² (≥ 0).
    I11_star, I22_star, I33_star : float
        Apparent (added) moments of inertia of the balloon, slug·ft² (≥ 0).
    I33_2 : float
        Torsional inertia of the suspension link, slug·ft² (≥ 0).
    I11_3, I22_3, I33_3 : float
        Platform moments of inertia, slug·ft² (≥ 0).
    eps1, eps2, eps3 : float
        Position of the centre of buoyancy relative to the balloon centre of mass, ft;
        ``eps3`` measured downward along the balloon axis (eq. 6).
    g : float
        Gravity at float altitude, ft/s² (> 0).
    V_b : float
        Balloon volume, ft³ (> 0).
    D : float
        Diameter of the sphere of volume ``V_b``, ft (> 0).
    rho_a, rho_h : float
        Air and helium density at float, slug/ft³ (> 0, ≥ 0).
    mu_a, mu_h : float
        Air and helium dynamic viscosity, slug/(ft·s) (> 0).
    alpha : float
        Spin-damping constant of eq. 11 (≥ 0).
    k2, k3 : float
        Torsional stiffness of the suspension and platform connectors, lb·ft/rad (≥ 0).
    c1, c2, c3 : float
        Torsional damping of the balloon (aerodynamic), suspension and platform
        connectors, lb·ft·s/rad (≥ 0).
    C1_0, C2_0, C3_0 : float
        Translational damping of the balloon along x1, x2, x3, lb·s/ft (≥ 0).
    K0 : float
        Buoyancy spring of eq. 6, lb/ft (≥ 0).
    P0 : float
        Air pressure at float, lb/ft² (> 0).
    gamma_h : float
        Ratio of specific heats of the lifting gas (> 1).
    """

    m0: float
    m0_star: float
    m1: float
    m2: float
    m3: float
    r1: float
    r2: float
    r3: float
    I11_1: float
    I22_1: float
    I33_1: float
    I11_star: float
    I22_star: float
    I33_star: float
    I33_2: float = 0.0
    I11_3: float = 0.0
    I22_3: float = 0.0
    I33_3: float
    eps1: float = 0.0
    eps2: float = 0.0
    eps3: float
    g: float
    V_b: float
    D: float
    rho_a: float
    rho_h: float
    mu_a: float
    mu_h: float
    alpha: float
    k2: float
    k3: float
    c1: float = 0.0
    c2: float = 0.0
    c3: float = 0.0
    C1_0: float = 0.0
    C2_0: float = 0.0
    C3_0: float = 0.0
    K0: float
    P0: float
    gamma_h: float = 5.0 / 3.0

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name in _POSITIVE:
                check_positive(v, f.name, _unit(f.name))
            elif f.name in _NONNEGATIVE:
                check_array(v, f.name, 0.0, unit=_unit(f.name))
            elif f.name == "gamma_h":
                check_array(v, f.name, 1.0, lo_open=True)
            else:
                check_array(v, f.name, unit=_unit(f.name))
            if np.ndim(v) != 0:
                raise ValueError(f"{f.name} must be a scalar; got shape {np.shape(v)}")
            object.__setattr__(self, f.name, float(v))

    # ------------------------------------------------------------------ basics
    def replace(self, **changes: float) -> "LinkedBalloonSystem":
        """A copy with some fields changed (validated again).

        Parameters
        ----------
        **changes : float
            Field names and new values.

        Returns
        -------
        LinkedBalloonSystem
        """
        return replace(self, **changes)

    def to_frame(self) -> pd.DataFrame:
        """Every field with its unit.

        Returns
        -------
        pandas.DataFrame
            Index field name, columns ``value`` and ``unit``.
        """
        names = [f.name for f in fields(self)]
        return pd.DataFrame({"value": [getattr(self, n) for n in names],
                             "unit": [_unit(n) if n != "alpha" else "" for n in names]},
                            index=pd.Index(names, name="symbol"))

    def sigma(self, i: int) -> float:
        """σ_i, the mass of the train below and including ``m_i``, slug.

        Parameters
        ----------
        i : int
            0 .. 3 (σ_0 includes the balloon, m0).

        Returns
        -------
        float
        """
        masses = (self.m0, self.m1, self.m2, self.m3)
        if i not in (0, 1, 2, 3):
            raise ValueError(f"i must be 0, 1, 2 or 3; got {i!r}")
        return float(sum(masses[i:]))

    # --------------------------------------------------------------- matrices
    def matrices(self, plane: int, gust_moment: Literal["eq13", "consistent"] = "eq13"
                 ) -> PlaneMatrices:
        """M, C, K and the gust-force matrix of one plane (R4 eq. 13).

        Parameters
        ----------
        plane : int
            1 or 2 (translation and pendulation), 3 (bounce and spin).
        gust_moment : {"eq13", "consistent"}
            Sign of the dynamic-buoyancy moment on the balloon (see :data:`GUST_MOMENTS`).

        Returns
        -------
        PlaneMatrices
        """
        plane = _check_plane(plane)
        _check_moment(gust_moment)
        s0, s1, s2, s3 = (self.sigma(i) for i in range(4))
        rhoV = self.rho_a * self.V_b
        F = np.zeros((4, len(GUST_INPUTS)))
        if plane in (1, 2):
            s = (-1.0) ** plane
            r = np.array([self.r1, self.r2, self.r3])
            sig = np.array([s1, s2, s3])
            i_ball = (self.I22_1 + self.I22_star) if plane == 1 else (self.I11_1 + self.I11_star)
            i_plat = self.I22_3 if plane == 1 else self.I11_3
            M = np.empty((4, 4))
            M[0, 0] = self.m0_star + s0
            M[0, 1:] = M[1:, 0] = s * r * sig
            # kinetic energy of the chain: m_k moves with Σ_{j≤k} r_j θ_j, so the
            # (j, l) entry is r_j r_l σ_max(j, l)
            jj, ll = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
            M[1:, 1:] = np.outer(r, r) * sig[np.maximum(jj, ll)]
            M[1, 1] += i_ball
            M[3, 3] += i_plat
            K = np.diag([0.0, (self.r1 * s1 - self.eps3 * s0) * self.g, self.r2 * s2 * self.g,
                         self.r3 * s3 * self.g])
            C = np.diag([self.C1_0 if plane == 1 else self.C2_0, 0.0, 0.0, 0.0])
            w, wd = plane - 1, 3 + plane - 1
            F[0, w] = self.C1_0 if plane == 1 else self.C2_0
            F[0, wd] = rhoV + self.m0_star
            moment_sign = -s if gust_moment == "eq13" else s
            F[1, wd] = moment_sign * rhoV * self.eps3
        else:
            M = np.diag([self.m0_star + s0, self.I33_star + self.I33_1, self.I33_2, self.I33_3])
            k2, k3, c1, c2, c3 = self.k2, self.k3, self.c1, self.c2, self.c3
            K = np.array([[self.K0, 0, 0, 0], [0, k2, -k2, 0], [0, -k2, k2 + k3, -k3],
                          [0, 0, -k3, k3]], dtype=float)
            C = np.array([[self.C3_0, 0, 0, 0], [0, c1 + c2, -c2, 0], [0, -c2, c2 + c3, -c3],
                          [0, 0, -c3, c3]], dtype=float)
            F[0, 2] = self.C3_0
            F[0, 5] = rhoV + self.m0_star
            F[1, 4] = rhoV * self.eps1
            F[1, 3] = -rhoV * self.eps2
        return PlaneMatrices(plane, M, C, K, F, COORDINATES[plane])

    # ------------------------------------------------------- eqs 6, 8, 9 and 11
    def equivalent_diameter(self) -> float:
        """Diameter of the sphere whose volume is ``V_b``, ft (Table 1's D).

        Returns
        -------
        float
            ``(6 V_b / π)^(1/3)``, ft.
        """
        return float((6.0 * self.V_b / np.pi) ** (1.0 / 3.0))

    def apparent_mass(self, k: float = 0.5) -> float:
        """Apparent (added) mass ``m0* = k ρ_a V_b`` of eq. 8, slug.

        Parameters
        ----------
        k : float
            Added-mass coefficient of the balloon shape (1/2 for a sphere), ≥ 0.

        Returns
        -------
        float
            m0*, slug.
        """
        k = float(check_array(k, "k", 0.0))
        return k * self.rho_a * self.V_b

    def buoyancy_spring(self) -> float:
        """Buoyancy spring K(0) of eq. 6, lb/ft.

        ``K(0) = V_b g² ρ_a² (γ − 1) / (γ P_0)``: a zero-pressure balloon raised by
        ``dz`` expands adiabatically while the air thins, losing lift
        ``K(0) dz`` (R4 prints the expression with a leading minus, the sign of
        the restoring force).

        Returns
        -------
        float
            K(0), lb/ft.
        """
        gam = self.gamma_h
        return float(self.V_b * self.g**2 * self.rho_a**2 * (gam - 1.0) / (gam * self.P0))

    def spin_damping(self, spin_rate):
        """Aerodynamic spin damping c(1) of the balloon, eq. 11.

        ``c(1) = α (ρ_a μ_a)^½ D⁴ |θ̇|^½`` (the linearized torque of a sphere
        spinning steadily in air, whose laminar boundary-layer torque grows as
        ``|θ̇|^{3/2}``).

        Parameters
        ----------
        spin_rate : float or array_like
            Estimated average balloon spin rate |θ̇_3(1)|, rad/s (≥ 0).

        Returns
        -------
        float or ndarray
            c(1), lb·ft·s/rad.
        """
        rate = check_array(spin_rate, "spin_rate", 0.0, unit="rad/s")
        out = self.alpha * np.sqrt(self.rho_a * self.mu_a) * self.D**4 * np.sqrt(rate)
        return float(out) if np.ndim(spin_rate) == 0 else out

    def _layer_coefficient(self) -> float:
        # (π/12) D⁴ [ρ_a (2ν_a)^½ + ρ_h (2ν_h)^½]; I* = coefficient / rate^½
        nu_a = self.mu_a / self.rho_a
        term_h = 0.0
        if self.rho_h > 0:
            term_h = self.rho_h * np.sqrt(2.0 * self.mu_h / self.rho_h)
        return float(np.pi / 12.0 * self.D**4 * (self.rho_a * np.sqrt(2.0 * nu_a) + term_h))

    def apparent_spin_inertia(self, rate):
        """Apparent (added) moment of inertia of the balloon, R4's eq. 9.

        R4's eq. 9 is lost from the text; only its symbols survive (D, |θ̇_3(1)|,
        μ_a, ρ_h, β_a = (|θ̇|/2ν_a)^½, β_h = (|θ̇|/2ν_h)^½).  The form used here is
        the inertial part of the viscous torque on a sphere in rotary oscillation
        when the Stokes layer (thickness 1/β) is thin compared with the radius,
        taken for the outer air and the inner helium layers:

        .. math:: I^{*} = \\frac{\\pi D^4}{12}\\left(\\frac{\\rho_a}{\\beta_a}
                  + \\frac{\\rho_h}{\\beta_h}\\right)
                  = \\frac{\\pi D^4}{6\\,|\\dot\\theta|}\\,(\\mu_a\\beta_a + \\mu_h\\beta_h)

        It uses exactly eq. 9's symbols, and with Table 1's properties it returns
        Table 1's pendulation value I_11* = 0.064 × 10⁶ slug·ft² at the balloon
        pendulation frequency (Table 2, mode 2).

        Parameters
        ----------
        rate : float or array_like
            Angular rate of the balloon motion, rad/s (> 0).

        Returns
        -------
        float or ndarray
            Apparent inertia, slug·ft².
        """
        r = check_positive(rate, "rate", "rad/s")
        out = self._layer_coefficient() / np.sqrt(r)
        return float(out) if np.ndim(rate) == 0 else out

    def rate_for_apparent_inertia(self, inertia):
        """Inverse of :meth:`apparent_spin_inertia`: the rate giving an apparent inertia.

        Parameters
        ----------
        inertia : float or array_like
            Apparent inertia, slug·ft² (> 0).

        Returns
        -------
        float or ndarray
            Rate, rad/s.
        """
        i = check_positive(inertia, "inertia", "slug·ft²")
        out = (self._layer_coefficient() / i) ** 2
        return float(out) if np.ndim(inertia) == 0 else out

    # ----------------------------------------------------------------- modes
    def _partition(self, plane: int) -> tuple[PlaneMatrices, np.ndarray, np.ndarray]:
        mats = self.matrices(plane)
        diag = np.diag(mats.M)
        scale = np.max(np.abs(mats.M))
        massless = np.isclose(diag, 0.0, rtol=0.0, atol=1e-14 * scale)
        if massless.any():
            off = mats.M[np.ix_(massless, ~massless)]
            if np.any(off != 0.0):
                raise ValueError(f"plane {plane}: a zero-inertia coordinate is inertially coupled")
        a = np.flatnonzero(~massless)
        b = np.flatnonzero(massless)
        return mats, a, b

    def _condense(self, mats: PlaneMatrices, a: np.ndarray, b: np.ndarray):
        K = mats.K
        if b.size == 0:
            return K, np.zeros((0, a.size))
        Kbb = K[np.ix_(b, b)]
        if np.linalg.matrix_rank(Kbb) < b.size:
            names = [mats.coordinates[k] for k in b]
            raise ValueError(
                f"plane {mats.plane}: coordinates {names} have zero inertia and no stiffness; "
                "give them inertia or connect them with k2 + k3 > 0")
        T = -np.linalg.solve(Kbb, K[np.ix_(b, a)])  # q_b = T q_a
        Kc = K[np.ix_(a, a)] + K[np.ix_(a, b)] @ T
        return 0.5 * (Kc + Kc.T), T

    def modes(self, plane: int) -> ModalResult:
        """Undamped natural frequencies and mode shapes of one plane (eq. 17).

        Solves the symmetric generalized problem ``K X = Ω² M X`` with
        :func:`scipy.linalg.eigh`; coordinates with zero inertia are condensed out
        statically (they then follow the others without lag).

        Parameters
        ----------
        plane : int
            1, 2 or 3.

        Returns
        -------
        ModalResult

        Raises
        ------
        ValueError
            If the plane is statically unstable (a negative stiffness eigenvalue,
            e.g. ``eps3 σ0 > r1 σ1``).
        """
        mats, a, b = self._partition(plane)
        Kc, T = self._condense(mats, a, b)
        Maa = mats.M[np.ix_(a, a)]
        lam, vec = scipy.linalg.eigh(Kc, Maa)
        tol = 1e-9 * max(np.max(np.abs(lam)), 1e-300)
        if np.any(lam < -tol):
            raise ValueError(
                f"plane {plane} is statically unstable (K has a negative mode, Ω² = "
                f"{lam.min():.3g} 1/s²); for pendulation eps3 must stay below "
                f"r1 σ1 / σ0 = {self.r1 * self.sigma(1) / self.sigma(0):.4g} ft")
        lam = np.where(lam < tol, 0.0, lam)
        full = np.zeros((4, a.size))
        full[a] = vec
        full[b] = T @ vec
        shapes = np.empty_like(full)
        for n in range(full.shape[1]):
            col = full[:, n]
            first = np.flatnonzero(np.abs(col) > 1e-9 * np.max(np.abs(col)))[0]
            shapes[:, n] = col / col[first]
            full[:, n] = col * np.sign(col[first])
        return ModalResult(plane, np.sqrt(lam), shapes, full, mats.coordinates)

    def modal_analysis(self, plane: int) -> pd.DataFrame:
        """R4 Table 2 for any system: frequency, period and normalized eigenvector per mode.

        Parameters
        ----------
        plane : int
            1, 2 or 3.

        Returns
        -------
        pandas.DataFrame
            See :meth:`ModalResult.to_frame`.
        """
        return self.modes(plane).to_frame()

    # ----------------------------------------------------------- state space
    def _state_matrices(self, plane: int, gust_moment: str = "eq13"):
        mats = self.matrices(plane, gust_moment)
        _, a, b = self._partition(plane)
        M, C, K, F = mats
        na, nb = a.size, b.size
        nin = F.shape[1]
        if nb == 0:
            Minv = np.linalg.inv(M)
            A = np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ K, -Minv @ C]])
            B = np.vstack([np.zeros((4, nin)), Minv @ F])
            return A, B, np.eye(8), np.zeros((8, nin)), np.eye(8)
        Cbb = C[np.ix_(b, b)]
        Cab, Cba = C[np.ix_(a, b)], C[np.ix_(b, a)]
        Maa_inv = np.linalg.inv(M[np.ix_(a, a)])
        Kaa, Kab, Kba, Kbb = (K[np.ix_(a, a)], K[np.ix_(a, b)], K[np.ix_(b, a)],
                              K[np.ix_(b, b)])
        Fa, Fb = F[a], F[b]
        Caa = C[np.ix_(a, a)]
        if not np.any(Cbb) and not np.any(Cab) and not np.any(Cba):
            # static condensation: q_b = T q_a + Kbb⁻¹ Fb u
            if np.any(Fb):
                raise ValueError(f"plane {plane}: gust force acts on a zero-inertia coordinate")
            _, T = self._condense(mats, a, b)
            Kc = Kaa + Kab @ T
            A = np.block([[np.zeros((na, na)), np.eye(na)],
                          [-Maa_inv @ Kc, -Maa_inv @ Caa]])
            B = np.vstack([np.zeros((na, nin)), Maa_inv @ Fa])
            Cq = np.zeros((4, 2 * na))
            Cv = np.zeros((4, 2 * na))
            Cq[a, :na] = np.eye(na)
            Cq[b, :na] = T
            Cv[a, na:] = np.eye(na)
            Cv[b, na:] = T
            S = np.zeros((2 * na, 8))
            S[:na, a] = np.eye(na)
            S[na:, 4 + a] = np.eye(na)
            return A, B, np.vstack([Cq, Cv]), np.zeros((8, nin)), S
        if np.linalg.matrix_rank(Cbb) < nb:
            raise ValueError(
                f"plane {plane}: zero-inertia coordinates must be either all undamped or "
                "each damped (nonsingular damping block)")
        # first-order states q_b: Cbb q̇_b = Fb u − Cba v − Kba q_a − Kbb q_b
        Cbb_inv = np.linalg.inv(Cbb)
        qb_dot = np.hstack([-Cbb_inv @ Kba, -Cbb_inv @ Kbb, -Cbb_inv @ Cba])  # on [q_a, q_b, v]
        qb_dot_u = Cbb_inv @ Fb
        v_dot = -Maa_inv @ (np.hstack([Kaa, Kab, Caa]) + Cab @ qb_dot)
        v_dot_u = Maa_inv @ (Fa - Cab @ qb_dot_u)
        n = 2 * na + nb
        A = np.vstack([np.hstack([np.zeros((na, na + nb)), np.eye(na)]), qb_dot, v_dot])
        B = np.vstack([np.zeros((na, nin)), qb_dot_u, v_dot_u])
        Cout = np.zeros((8, n))
        Dout = np.zeros((8, nin))
        Cout[a, :na] = np.eye(na)
        Cout[b, na:na + nb] = np.eye(nb)
        Cout[4 + a, na + nb:] = np.eye(na)
        Cout[4 + b] = qb_dot
        Dout[4 + b] = qb_dot_u
        S = np.zeros((n, 8))
        S[:na, a] = np.eye(na)
        S[na:na + nb, b] = np.eye(nb)
        S[na + nb:, 4 + a] = np.eye(na)
        return A, B, Cout, Dout, S

    def state_space(self, plane: int, gust_moment: Literal["eq13", "consistent"] = "eq13"
                    ) -> control.StateSpace:
        """State-variable form ξ̇ = A ξ + P of eq. 15, as a ``control.StateSpace``.

        Inputs are the six gust signals :data:`GUST_INPUTS`; outputs are the four
        coordinates then their rates.  Zero-inertia coordinates are condensed out
        (undamped) or kept as first-order states (damped).

        Parameters
        ----------
        plane : int
            1, 2 or 3.
        gust_moment : {"eq13", "consistent"}
            See :data:`GUST_MOMENTS`.

        Returns
        -------
        control.StateSpace
        """
        A, B, Cout, Dout, _ = self._state_matrices(_check_plane(plane),
                                                   _check_moment(gust_moment))
        names = COORDINATES[plane]
        return control.StateSpace(
            A, B, Cout, Dout, inputs=list(GUST_INPUTS),
            outputs=list(names) + [f"{n}_dot" for n in names], name=f"plane{plane}")

    # --------------------------------------------------------------- response
    def _simulate(self, plane: int, t_end: float, n_points: int, gust: GustPulse | None,
                  q0: np.ndarray | None, qdot0: np.ndarray | None,
                  gust_moment: str, method: str = "exact") -> Response:
        plane = _check_plane(plane)
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}; got {method!r}")
        t_end = float(check_positive(t_end, "t_end", "s"))
        if int(n_points) < 2:
            raise ValueError(f"n_points must be at least 2; got {n_points!r}")
        A, B, Cout, Dout, S = self._state_matrices(plane, _check_moment(gust_moment))
        axis = plane - 1

        def inputs(t):
            u = np.zeros(len(GUST_INPUTS))
            if gust is not None:
                u[axis] = gust.velocity(t)
                u[3 + axis] = gust.rate(t)
            return u

        # initial state: the retained coordinates and rates (condensed ones follow)
        y0 = np.concatenate([np.zeros(4) if q0 is None else np.asarray(q0, float),
                             np.zeros(4) if qdot0 is None else np.asarray(qdot0, float)])
        x0 = S @ y0
        t_eval = np.linspace(0.0, t_end, int(n_points))
        corners = gust.breakpoints(t_end) if gust is not None else np.zeros(0)
        if method == "exact":
            xs = _propagate_exact(A, B, x0, t_eval, corners, gust, axis)
        else:
            xs = _propagate_ivp(A, B, x0, t_eval, corners, inputs)
        U = np.zeros((len(GUST_INPUTS), t_eval.size))
        if gust is not None:
            U[axis] = gust.velocity(t_eval)
            U[3 + axis] = gust.rate(t_eval)
        Y = Cout @ xs + Dout @ U
        return Response(plane, t_eval, Y[:4], Y[4:], U[axis], U[3 + axis], COORDINATES[plane])

    def gust_response(self, plane: int, case: int | GustPulse, t_end: float = 100.0, *,
                      n_points: int = 2001,
                      gust_moment: Literal["eq13", "consistent"] = "eq13",
                      method: Literal["exact", "ivp"] = "exact") -> Response:
        """Response of one plane, from rest, to a gust pulse along the plane's axis.

        The pulse acts along x_1 for plane 1, x_2 for plane 2 and x_3 (vertical)
        for plane 3.  Between the pulse corners the gust is affine in time, so the
        response is propagated exactly there (``method="exact"``: matrix exponential
        of the state equations augmented with the gust and its rate), or integrated
        with ``solve_ivp`` (DOP853, ``method="ivp"``) piece by piece.

        Parameters
        ----------
        plane : int
            1, 2 or 3.
        case : int or GustPulse
            R4's case 1 or 2 (Fig. 5), or any pulse (velocities in ft/s).
        t_end : float
            Duration, s.
        n_points : int
            Number of output times (uniform from 0 to ``t_end``).
        gust_moment : {"eq13", "consistent"}
            See :data:`GUST_MOMENTS`.
        method : {"exact", "ivp"}
            Propagation method (see above).

        Returns
        -------
        Response
        """
        gust = case if isinstance(case, GustPulse) else gust_case(case)
        return self._simulate(plane, t_end, n_points, gust, None, None, gust_moment, method)

    def initial_response(self, plane: int, q0, t_end: float = 100.0, *, qdot0=None,
                         n_points: int = 2001) -> Response:
        """Free (unforced) response of one plane from an initial displacement.

        Parameters
        ----------
        plane : int
            1, 2 or 3.
        q0 : array_like, shape (4,)
            Initial coordinates (ft, rad).  An undamped zero-inertia coordinate is
            condensed out and follows the others, so its entry is not used.
        t_end : float
            Duration, s.
        qdot0 : array_like, shape (4,), optional
            Initial rates (ft/s, rad/s); zero by default.  Entries of zero-inertia
            coordinates are not used (their rates follow from the equations).
        n_points : int
            Number of output times.

        Returns
        -------
        Response
        """
        q0 = check_array(q0, "q0")
        if q0.shape != (4,):
            raise ValueError(f"q0 must have 4 components; got shape {q0.shape}")
        if qdot0 is not None:
            qdot0 = check_array(qdot0, "qdot0")
            if qdot0.shape != (4,):
                raise ValueError(f"qdot0 must have 4 components; got shape {qdot0.shape}")
        return self._simulate(plane, t_end, n_points, None, q0, qdot0, "eq13")

    def modal_participation(self, response: Response, coordinate: int = 3) -> pd.DataFrame:
        """How much each undamped mode contributes to one coordinate of a response.

        The response is projected on the mass-normalized modes, ``η = Φᵀ M q``, and
        mode ``n`` contributes ``Φ_jn η_n(t)`` to coordinate ``j`` (exact: the sum
        over modes returns the response).

        Parameters
        ----------
        response : Response
            A response of this system.
        coordinate : int
            Row of the coordinate (0 .. 3; 3 is the platform angle).

        Returns
        -------
        pandas.DataFrame
            Index ``mode``; columns ``frequency_rad_s``, ``peak`` and ``peak_rate``
            (largest |contribution| to the coordinate and to its rate, rad and rad/s
            or ft and ft/s), ``share`` and ``share_rate`` (fractions of the sum of
            the peaks).
        """
        if coordinate not in (0, 1, 2, 3):
            raise ValueError(f"coordinate must be 0, 1, 2 or 3; got {coordinate!r}")
        res = self.modes(response.plane)
        mats, a, _ = self._partition(response.plane)
        phi = res.mass_normalized
        proj = phi[a].T @ mats.M[np.ix_(a, a)]
        eta = proj @ response.q[a]
        eta_dot = proj @ response.qdot[a]
        contrib = phi[coordinate][:, None] * eta
        contrib_rate = phi[coordinate][:, None] * eta_dot
        peak = np.max(np.abs(contrib), axis=1)
        peak_rate = np.max(np.abs(contrib_rate), axis=1)
        df = pd.DataFrame({
            "frequency_rad_s": res.frequencies,
            "peak": peak,
            "peak_rate": peak_rate,
            "share": peak / peak.sum() if peak.sum() > 0 else peak,
            "share_rate": peak_rate / peak_rate.sum() if peak_rate.sum() > 0 else peak_rate,
        })
        df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
        return df

    def modal_gust_gains(self, plane: int, case: int | GustPulse, coordinate: int = 3, *,
                         gust_moment: Literal["eq13", "consistent"] = "eq13") -> pd.DataFrame:
        """Why a gust pulse excites some modes more than others.

        One pulse drives mode ``n`` (mass-normalized shape Φ_n, frequency Ω_n) through
        the modal force ``Γ_n f(t)``, ``Γ_n = Φ_nᵀ F``; after the pulse the undamped mode
        swings with rate amplitude ``|Φ_jn Γ_n F̂(Ω_n)|`` in coordinate ``j``, where
        ``F̂`` is the Fourier transform of the pulse (its ẇ part, and its w part through
        the translational damping).  The angle amplitude is that divided by Ω_n.

        Parameters
        ----------
        plane : int
            1, 2 or 3.
        case : int or GustPulse
            R4's case 1 or 2, or any pulse (ft/s); the pulse acts along the plane's axis.
        coordinate : int
            Row of the coordinate (3: the platform angle).
        gust_moment : {"eq13", "consistent"}
            See :data:`GUST_MOMENTS`.

        Returns
        -------
        pandas.DataFrame
            Index ``mode``; columns ``frequency_rad_s``, ``modal_force`` (Γ_n for ẇ, in
            slug^½ per unit of ẇ), ``shape`` (Φ_jn, slug^-½), ``pulse_spectrum``
            (|ŵ̇(Ω_n)|, ft/s), ``rate_amplitude`` and ``amplitude`` after one pulse
            (rad/s and rad, or ft/s and ft); a zero-frequency mode with a non-zero
            drive has an infinite (drifting) ``amplitude``.
        """
        if coordinate not in (0, 1, 2, 3):
            raise ValueError(f"coordinate must be 0, 1, 2 or 3; got {coordinate!r}")
        gust = case if isinstance(case, GustPulse) else gust_case(case)
        res = self.modes(plane)
        F = self.matrices(plane, gust_moment).F
        axis = plane - 1
        gamma_wd = res.mass_normalized.T @ F[:, 3 + axis]
        gamma_w = res.mass_normalized.T @ F[:, axis]
        om = res.frequencies
        dv = gust.vpeak - gust.vorig
        tr, wd, tf = gust.trise, gust.width, gust.tfall
        with np.errstate(divide="ignore", invalid="ignore"):
            iw = 1j * np.where(om > 0, om, 1.0)
            rise = np.where(om > 0, (1 - np.exp(-iw * tr)) / (iw * tr), 1.0)
            fall = np.where(om > 0, (1 - np.exp(-iw * tf)) / (iw * tf), 1.0)
            spec_rate = dv * (rise - np.exp(-iw * (tr + wd)) * fall)
            spec_rate = np.where(om > 0, spec_rate, 0.0)
            # transform of the pulse velocity itself (area dv·(tr/2 + wd + tf/2) at Ω = 0)
            spec_w = np.where(om > 0, spec_rate / iw, dv * (tr / 2 + wd + tf / 2))
        drive = np.abs(gamma_wd * spec_rate + gamma_w * spec_w)
        shape = res.mass_normalized[coordinate]
        rate_amp = np.abs(shape) * drive
        amp = np.where(om > 0, rate_amp / np.where(om > 0, om, 1.0),
                       np.where(rate_amp > 0, np.inf, 0.0))
        df = pd.DataFrame({"frequency_rad_s": om, "modal_force": gamma_wd, "shape": shape,
                           "pulse_spectrum": np.abs(spec_rate), "rate_amplitude": rate_amp,
                           "amplitude": amp})
        df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
        return df

    def chain_positions(self, plane: int, q) -> pd.DataFrame:
        """Positions of the balloon centre, the joints and the platform for coordinates ``q``.

        Parameters
        ----------
        plane : int
            1 or 2.
        q : array_like, shape (4,)
            Coordinates (ft, rad), e.g. a mode shape times a scale.

        Returns
        -------
        pandas.DataFrame
            Index ``m0, m1, m2, m3``; columns ``x_ft`` (horizontal, along the plane's
            axis) and ``z_ft`` (height above the balloon centre in equilibrium).
        """
        if _check_plane(plane) == 3:
            raise ValueError("chain_positions is for the pendulation planes 1 and 2; got 3")
        q = check_array(q, "q")
        if q.shape != (4,):
            raise ValueError(f"q must have 4 components; got shape {q.shape}")
        s = (-1.0) ** plane
        r = np.array([self.r1, self.r2, self.r3])
        x = q[0] + s * np.concatenate([[0.0], np.cumsum(r * q[1:])])
        z = -np.concatenate([[0.0], np.cumsum(r)])
        return pd.DataFrame({"x_ft": x, "z_ft": z}, index=["m0", "m1", "m2", "m3"])


def _propagate_exact(A: np.ndarray, B: np.ndarray, x0: np.ndarray, t_eval: np.ndarray,
                     corners: np.ndarray, gust: GustPulse | None, axis: int) -> np.ndarray:
    """States at ``t_eval`` for a gust that is affine between ``corners`` (exact).

    The state is augmented with the gust inputs ``u`` and their rates ``s``
    (constant between corners): ``d/dt [x, u, s] = [[A, B, 0], [0, 0, I], [0, 0, 0]]
    [x, u, s]``, whose matrix exponential advances all three exactly.
    """
    n, m = B.shape
    aug = np.zeros((n + 2 * m, n + 2 * m))
    aug[:n, :n] = A
    aug[:n, n:n + m] = B
    aug[n:n + m, n + m:] = np.eye(m)
    times = np.union1d(t_eval, corners)
    steps = np.diff(times)
    w = np.zeros((m // 2, times.size))           # gust velocity at the step starts
    w_rate = np.zeros((m // 2, steps.size))      # gust rate over each step (constant)
    if gust is not None:
        w[axis] = gust.velocity(times)
        w_rate[axis] = gust.rate(times[:-1] + 0.5 * steps)
    u_all = np.vstack([w[:, :-1], w_rate])                       # (m, steps)
    s_all = np.vstack([w_rate, np.zeros_like(w_rate)])           # (m, steps)
    keys = np.round(steps, 12)
    transition = np.empty((steps.size, n, n))
    forcing = np.empty((n, steps.size))
    for key in np.unique(keys):
        sel = keys == key
        phi = scipy.linalg.expm(aug * steps[sel][0])
        transition[sel] = phi[:n, :n]
        forcing[:, sel] = phi[:n, n:n + m] @ u_all[:, sel] + phi[:n, n + m:] @ s_all[:, sel]
    xs = np.empty((n, times.size))
    xs[:, 0] = x = x0
    for k in range(steps.size):
        x = transition[k] @ x + forcing[:, k]
        xs[:, k + 1] = x
    return xs[:, np.searchsorted(times, t_eval)]


def _propagate_ivp(A: np.ndarray, B: np.ndarray, x0: np.ndarray, t_eval: np.ndarray,
                   corners: np.ndarray, inputs) -> np.ndarray:
    """States at ``t_eval`` by ``solve_ivp`` (DOP853), restarted at every corner."""
    edges = [float(t_eval[0]), *corners, float(t_eval[-1])]
    xs = np.zeros((A.shape[0], t_eval.size))
    xs[:, 0] = x = x0
    for lo, hi in zip(edges[:-1], edges[1:]):
        # on a segment the gust is affine in t (its rate constant): take both from
        # the segment's interior so the corners never blur
        mid = 0.5 * (lo + hi)
        u_mid = inputs(mid)
        slope = np.concatenate([u_mid[3:], np.zeros(3)])
        b0, b1 = B @ u_mid, B @ slope
        sel = np.flatnonzero((t_eval > lo) & (t_eval < hi))
        sol = solve_ivp(lambda t, z: A @ z + b0 + b1 * (t - mid), (lo, hi), x, method="DOP853",
                        t_eval=np.append(t_eval[sel], hi), rtol=1e-10, atol=1e-14)
        if not sol.success:
            raise RuntimeError(f"integration failed on [{lo}, {hi}] s: {sol.message}")
        xs[:, sel] = sol.y[:, :-1]
        x = sol.y[:, -1]
        xs[:, t_eval == hi] = x[:, None]
    return xs


# ---------------------------------------------------------------------- LACATE
def float_pressure(rho_a: float) -> float:
    """Pressure of the 1962 U.S. Standard Atmosphere where its density equals ``rho_a``.

    Parameters
    ----------
    rho_a : float
        Air density, slug/ft³.

    Returns
    -------
    float
        Pressure, lb/ft².
    """
    rho = float(check_positive(rho_a, "rho_a", "slug/ft³"))
    lo, hi = 0.0, atmosphere.MAX_ALTITUDE_FT
    d_lo, d_hi = atmosphere.density(lo), atmosphere.density(hi)
    if not d_hi <= rho <= d_lo:
        raise ValueError(f"rho_a must lie in [{d_hi:.4g}, {d_lo:.4g}] slug/ft³ (0 to "
                         f"{hi:g} ft); got {rho:g}")
    h = brentq(lambda z: atmosphere.density(z) - rho, lo, hi, xtol=1e-6)
    return float(atmosphere.pressure(h))


@lru_cache(maxsize=1)
def _lacate_inputs() -> tuple[tuple[str, float], ...]:
    t1 = published.table("R4", "1")
    us = t1[t1["column"] == "us"]
    values = dict(zip(us["row"], us["value"].astype(float)))
    values.update(I33_2=0.0, k3=values["k2"], P0=float_pressure(values["rho_a"]),
                  gamma_h=5.0 / 3.0)
    return tuple(values.items())


def lacate(**changes: float) -> LinkedBalloonSystem:
    """R4's idealized LACATE system (Table 1), optionally with fields changed.

    Four inputs R4 does not print are set as follows:

    * ``I33_2 = 0``: the suspension link is point masses on a line (idealization 1);
    * ``k3 = k2``: the platform hangs from a ring-and-clevis connector like the
      suspension's (R4 says all links were so connected but prints no k(3));
    * ``P0``: the 1962 standard-atmosphere pressure where the density equals ρ_a;
    * ``gamma_h = 5/3`` (helium).

    Parameters
    ----------
    **changes : float
        Fields to change (see :class:`LinkedBalloonSystem`).

    Returns
    -------
    LinkedBalloonSystem
    """
    values = dict(_lacate_inputs())
    values.update(changes)
    names = {f.name for f in fields(LinkedBalloonSystem)}
    unknown = set(values) - names
    if unknown:
        raise ValueError(f"unknown LinkedBalloonSystem fields: {sorted(unknown)}")
    return LinkedBalloonSystem(**values)


# ------------------------------------------------------------ beyond R4: sweeps
def sensitivity(system: LinkedBalloonSystem, parameters: tuple[str, ...] = ("eps3", "r1", "m3"),
                change: float = 0.2, plane: int = 1) -> pd.DataFrame:
    """How the natural frequencies move when parameters change by ± ``change``.

    Parameters
    ----------
    system : LinkedBalloonSystem
        The base system.
    parameters : tuple of str
        Field names to vary, one at a time.
    change : float
        Relative change, e.g. 0.2 for ± 20 % (in (0, 1)).
    plane : int
        Plane whose modes are compared.

    Returns
    -------
    pandas.DataFrame
        Index (parameter, factor); columns ``value`` and ``omega_<n>`` (rad/s) and
        ``change_<n>`` (relative change from the base system) for each mode.
    """
    change = float(check_array(change, "change", 0.0, 1.0, lo_open=True, hi_open=True))
    names = {f.name for f in fields(LinkedBalloonSystem)}
    base = system.modes(plane).frequencies
    rows, index = [], []
    for p in parameters:
        if p not in names:
            raise ValueError(f"unknown parameter {p!r}; choose from {sorted(names)}")
        for factor in (1.0 - change, 1.0, 1.0 + change):
            v = getattr(system, p) * factor
            om = system.replace(**{p: v}).modes(plane).frequencies
            row = {"value": v}
            for n, (o, b) in enumerate(zip(om, base), start=1):
                row[f"omega_{n}"] = o
                row[f"change_{n}"] = (o - b) / b if b > 0 else o - b
            rows.append(row)
            index.append((p, factor))
    return pd.DataFrame(rows, index=pd.MultiIndex.from_tuples(index, names=["parameter",
                                                                             "factor"]))


def added_inertia_iteration(system: LinkedBalloonSystem, plane: int = 1, mode: int = 2,
                            n_iter: int = 8) -> pd.DataFrame:
    """Make the balloon's apparent pendulation inertia consistent with its own frequency.

    Eq. 9 gives the apparent inertia at a rate; the balloon's pendulation mode
    (Table 2, mode 2) sets the rate.  Starting from ``system``, each step
    evaluates :meth:`LinkedBalloonSystem.apparent_spin_inertia` at the current
    frequency of ``mode`` and recomputes the modes.

    Parameters
    ----------
    system : LinkedBalloonSystem
        Starting system.
    plane : int
        1 or 2.
    mode : int
        Mode whose frequency sets the rate (1-based).
    n_iter : int
        Number of steps (≥ 1).

    Returns
    -------
    pandas.DataFrame
        Index ``iteration`` (0 = the starting system); columns ``apparent_inertia``
        (slug·ft²) and ``omega_1`` .. ``omega_4`` (rad/s).
    """
    if _check_plane(plane) == 3:
        raise ValueError("added_inertia_iteration is for the pendulation planes 1 and 2")
    if int(n_iter) < 1:
        raise ValueError(f"n_iter must be at least 1; got {n_iter!r}")
    key = "I22_star" if plane == 1 else "I11_star"
    sysk = system
    rows = []
    for k in range(int(n_iter) + 1):
        om = sysk.modes(plane).frequencies
        if not 1 <= mode <= om.size or om[mode - 1] <= 0:
            raise ValueError(f"mode must index a non-zero frequency (2 .. {om.size}); got {mode!r}")
        rows.append({"apparent_inertia": getattr(sysk, key),
                     **{f"omega_{n}": o for n, o in enumerate(om, start=1)}})
        sysk = sysk.replace(**{key: sysk.apparent_spin_inertia(om[mode - 1])})
    return pd.DataFrame(rows, index=pd.RangeIndex(len(rows), name="iteration"))
