"""The LACATE model: balloon, suspension and platform as three linked bodies (R4 §§ 2–4).

The balloon (link 1, mass ``m0`` at its centre of mass), a suspension link
(point masses ``m1`` at the balloon's lower end and ``m2`` at the suspension's
lower end) and a research platform (``m3``) hang from one another through
spherical joints.  :class:`LinkedBalloonSystem` holds R4's Table 1 inputs and
delegates each concern to a module of free functions: the matrices of eq. 13
(:mod:`.matrices`), the modes (:mod:`.modal`), the time response (:mod:`.response`),
buoyancy (:mod:`.buoyancy`) and spin (:mod:`.spin`).  Units are US customary
throughout (ft, slug, lb, s, rad), as R4's Table 1.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Literal

import control
import pandas as pd

from ..validation import check_array
from . import buoyancy, modal, spin
from . import response as _response
from .gust_cases import gust_case
from .gusts import GustPulse
from .limits import check_system_field
from .matrices import (COORDINATES, GUST_INPUTS, PlaneMatrices, check_gust_moment,
                       check_plane, chain_positions, pendulation_matrices,
                       spin_bounce_matrices)
from .modal import ModalResult
from .response import Response

__all__ = ["LinkedBalloonSystem", "FIELD_UNITS"]

#: unit of each :class:`LinkedBalloonSystem` field (inertias not listed are slug·ft²).
FIELD_UNITS: dict[str, str] = {
    "m0": "slug", "m0_star": "slug", "m1": "slug", "m2": "slug", "m3": "slug",
    "r1": "ft", "r2": "ft", "r3": "ft", "eps1": "ft", "eps2": "ft", "eps3": "ft", "D": "ft",
    "g": "ft/s²", "V_b": "ft³", "rho_a": "slug/ft³", "rho_h": "slug/ft³",
    "mu_a": "slug/(ft·s)", "mu_h": "slug/(ft·s)", "alpha": "", "k2": "lb·ft/rad",
    "k3": "lb·ft/rad", "c1": "lb·ft·s/rad", "c2": "lb·ft·s/rad", "c3": "lb·ft·s/rad",
    "C1_0": "lb·s/ft", "C2_0": "lb·s/ft", "C3_0": "lb·s/ft", "K0": "lb/ft", "P0": "lb/ft²",
    "gamma_h": "",
}


def _unit(name: str) -> str:
    return FIELD_UNITS.get(name, "slug·ft²")


@dataclass(frozen=True, kw_only=True)
class LinkedBalloonSystem:
    """A balloon, a suspension link and a platform as three linked bodies (R4 Table 1).

    Every field is a symbol of R4's Table 1 (US customary units); fields R4 does
    not print (``I33_2``, ``k3``, ``P0``, ``gamma_h``) are documented in
    :func:`tbal.highalt.lacate`.  Each field must lie in its range of
    :data:`tbal.highalt.limits.SYSTEM_LIMITS`, which spans every balloon train that exists
    with orders of magnitude to spare (the module gives the reason for each bound); a value
    outside is refused with a ``ValueError`` naming the field, its range and unit.

    Parameters
    ----------
    m0 : float
        Balloon shell and gas mass, slug, in [1e-6, 1e6].
    m0_star : float
        Apparent (added) mass of the balloon, slug, in [0, 1e7].
    m1, m2, m3 : float
        Masses at the lower ends of links 1, 2, 3, slug, in [1e-6, 1e6]; ``m3`` is the
        platform.
    r1, r2, r3 : float
        Link lengths, ft, in [1e-3, 1e5]: balloon centre of mass to ``m1``, ``m1`` to ``m2``,
        ``m2`` to ``m3``.
    I11_1, I22_1, I33_1 : float
        Balloon principal moments of inertia, slug·ft², in [0, 1e12] (as every inertia).
    I11_star, I22_star, I33_star : float
        Apparent (added) moments of inertia of the balloon, slug·ft².
    I33_2 : float
        Torsional inertia of the suspension link, slug·ft².
    I11_3, I22_3, I33_3 : float
        Platform moments of inertia, slug·ft².
    eps1, eps2, eps3 : float
        Position of the centre of buoyancy relative to the balloon centre of mass, ft,
        in [-1e5, 1e5]; ``eps3`` measured downward along the balloon axis (eq. 6).
    g : float
        Gravity at float altitude, ft/s², in [0.1, 1000].
    V_b : float
        Balloon volume, ft³, in [1e-6, 1e10].
    D : float
        Diameter of the sphere of volume ``V_b``, ft, in [1e-3, 1e5].
    rho_a, rho_h : float
        Air and helium density at float, slug/ft³, in [1e-12, 1] and [0, 1].
    mu_a, mu_h : float
        Air and helium dynamic viscosity, slug/(ft·s), in [1e-10, 1e-3].
    alpha : float
        Spin-damping constant of eq. 11, in [0, 1000].
    k2, k3 : float
        Torsional stiffness of the suspension and platform connectors, lb·ft/rad, in
        [0, 1e12].
    c1, c2, c3 : float
        Torsional damping of the balloon (aerodynamic), suspension and platform
        connectors, lb·ft·s/rad, 0 or in [1e-6, 1e8].
    C1_0, C2_0, C3_0 : float
        Translational damping of the balloon along x1, x2, x3, lb·s/ft, in [0, 1e8].
    K0 : float
        Buoyancy spring of eq. 6, lb/ft, in [0, 1e8].
    P0 : float
        Air pressure at float, lb/ft², in [1e-6, 1e6].
    gamma_h : float
        Ratio of specific heats of the lifting gas, in (1, 1.7].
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
            object.__setattr__(self, f.name, check_system_field(f.name, getattr(self, f.name)))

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
            Sign of the dynamic-buoyancy moment on the balloon (see ``GUST_MOMENTS``).

        Returns
        -------
        PlaneMatrices
        """
        plane = check_plane(plane)
        check_gust_moment(gust_moment)
        s0 = self.sigma(0)
        common = dict(m_translation=self.m0_star + s0, rho_V=self.rho_a * self.V_b,
                      m0_star=self.m0_star)
        if plane == 3:
            return spin_bounce_matrices(
                i_balloon=self.I33_star + self.I33_1, I33_2=self.I33_2, I33_3=self.I33_3,
                k2=self.k2, k3=self.k3, c1=self.c1, c2=self.c2, c3=self.c3, K0=self.K0,
                C3_0=self.C3_0, eps1=self.eps1, eps2=self.eps2, **common)
        i_ball = (self.I22_1 + self.I22_star) if plane == 1 else (self.I11_1 + self.I11_star)
        return pendulation_matrices(
            plane, r=(self.r1, self.r2, self.r3), sigma=[self.sigma(i) for i in (1, 2, 3)],
            i_balloon=i_ball, i_platform=self.I22_3 if plane == 1 else self.I11_3,
            eps3=self.eps3, sigma0=s0, g=self.g, C0=self.C1_0 if plane == 1 else self.C2_0,
            gust_moment=gust_moment, **common)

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
            See :func:`tbal.highalt.matrices.chain_positions`.
        """
        return chain_positions(plane, q, (self.r1, self.r2, self.r3))

    # ------------------------------------------------------- eqs 6, 8, 9 and 11
    def equivalent_diameter(self) -> float:
        """Diameter of the sphere whose volume is ``V_b``, ft (Table 1's D).

        Returns
        -------
        float
            ``(6 V_b / π)^(1/3)``, ft.
        """
        return buoyancy.equivalent_diameter(self.V_b)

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
        return buoyancy.apparent_mass(self.rho_a, self.V_b, k)

    def buoyancy_spring(self) -> float:
        """Buoyancy spring K(0) of eq. 6, lb/ft (:func:`tbal.highalt.buoyancy.buoyancy_spring`).

        Returns
        -------
        float
            K(0), lb/ft.
        """
        return buoyancy.buoyancy_spring(self.V_b, self.g, self.rho_a, self.P0, self.gamma_h)

    def bounce_period(self, K0: float | None = None) -> float:
        """Period of the balloon's bounce, ``2π ((m0* + σ0) / K(0))^½``, s.

        Parameters
        ----------
        K0 : float, optional
            Buoyancy spring, lb/ft; default the field ``K0`` (Table 1's 0.12).

        Returns
        -------
        float
            Period, s.
        """
        k0 = self.K0 if K0 is None else K0
        return buoyancy.bounce_period(k0, self.m0_star + self.sigma(0))

    def spin_damping(self, spin_rate):
        """Aerodynamic spin damping c(1) of the balloon, eq. 11.

        Parameters
        ----------
        spin_rate : float or array_like
            Estimated average balloon spin rate |θ̇_3(1)|, rad/s (≥ 0).

        Returns
        -------
        float or ndarray
            c(1), lb·ft·s/rad (see :func:`tbal.highalt.spin.spin_damping`).
        """
        return spin.spin_damping(spin_rate, self.alpha, self.rho_a, self.mu_a, self.D)

    def apparent_spin_inertia(self, rate):
        """Apparent (added) moment of inertia of the balloon, R4's eq. 9.

        See :mod:`tbal.highalt.spin` for the form of the lost eq. 9.

        Parameters
        ----------
        rate : float or array_like
            Angular rate of the balloon motion, rad/s (> 0).

        Returns
        -------
        float or ndarray
            Apparent inertia, slug·ft².
        """
        return spin.apparent_spin_inertia(rate, self.D, self.rho_a, self.mu_a, self.rho_h,
                                          self.mu_h)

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
        return spin.rate_for_apparent_inertia(inertia, self.D, self.rho_a, self.mu_a,
                                              self.rho_h, self.mu_h)

    def rigid_connector_frequency(self) -> float:
        """Torsional frequency with a rigid platform connector (the limit k(3) → ∞), rad/s.

        Returns
        -------
        float
            ``[k(2) (1/(I33(1) + I33*) + 1/I33(3))]^½`` (see
            :func:`tbal.highalt.spin.rigid_connector_frequency`).
        """
        return spin.rigid_connector_frequency(self.k2, self.I33_1 + self.I33_star, self.I33_3)

    # ----------------------------------------------------------------- modes
    def modes(self, plane: int) -> ModalResult:
        """Undamped natural frequencies and mode shapes of one plane (eq. 17).

        Parameters
        ----------
        plane : int
            1, 2 or 3.

        Returns
        -------
        ModalResult
            See :func:`tbal.highalt.modal.solve_modes`.

        Raises
        ------
        ValueError
            If the plane is statically unstable (e.g. ``eps3 σ0 > r1 σ1``).
        """
        hint = (f"; for pendulation eps3 must stay below r1 σ1 / σ0 = "
                f"{self.r1 * self.sigma(1) / self.sigma(0):.4g} ft (σ0 = m0 + m1 + m2 + m3, "
                "σ1 = m1 + m2 + m3)")
        return modal.solve_modes(self.matrices(plane), hint)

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

    # --------------------------------------------------------------- response
    def state_space(self, plane: int, gust_moment: Literal["eq13", "consistent"] = "eq13"
                    ) -> control.StateSpace:
        """State-variable form ξ̇ = A ξ + P of eq. 15, as a ``control.StateSpace``.

        Inputs are the six gust signals ``GUST_INPUTS``; outputs are the four
        coordinates then their rates.  Zero-inertia coordinates are condensed out
        (undamped) or kept as first-order states (damped).

        Parameters
        ----------
        plane : int
            1, 2 or 3.
        gust_moment : {"eq13", "consistent"}
            See ``GUST_MOMENTS``.

        Returns
        -------
        control.StateSpace
        """
        sm = _response.state_matrices(self.matrices(plane, gust_moment))
        names = COORDINATES[plane]
        return control.StateSpace(
            sm.A, sm.B, sm.C, sm.D, inputs=list(GUST_INPUTS),
            outputs=list(names) + [f"{n}_dot" for n in names], name=f"plane{plane}")

    def gust_response(self, plane: int, case: int | GustPulse, t_end: float = 100.0, *,
                      n_points: int = 2001,
                      gust_moment: Literal["eq13", "consistent"] = "eq13",
                      method: Literal["exact", "ivp"] = "exact",
                      max_points: int = _response.MAX_POINTS) -> Response:
        """Response of one plane, from rest, to a gust pulse along the plane's axis.

        The pulse acts along x_1 for plane 1, x_2 for plane 2 and x_3 (vertical)
        for plane 3 (see :func:`tbal.highalt.response.simulate`).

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
            See ``GUST_MOMENTS``.
        method : {"exact", "ivp"}
            Exact propagation between the pulse corners, or ``solve_ivp`` (DOP853).
        max_points : int
            Cap on output times plus gust corners, checked before allocation.

        Returns
        -------
        Response
        """
        gust = case if isinstance(case, GustPulse) else gust_case(case)
        mats = self.matrices(plane, gust_moment)
        return _response.simulate(mats, t_end, n_points, gust, method=method,
                                  max_points=max_points)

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
        return _response.simulate(self.matrices(plane), t_end, n_points, None, q0, qdot0)

    def modal_participation(self, response: Response, coordinate: int = 3) -> pd.DataFrame:
        """How much each undamped mode contributes to one coordinate of a response.

        Parameters
        ----------
        response : Response
            A response of this system.
        coordinate : int
            Row of the coordinate (0 .. 3; 3 is the platform angle).

        Returns
        -------
        pandas.DataFrame
            See :func:`tbal.highalt.modal.modal_participation`.
        """
        if coordinate not in (0, 1, 2, 3):
            raise ValueError(f"coordinate must be 0, 1, 2 or 3; got {coordinate!r}")
        return modal.modal_participation(self.matrices(response.plane), self.modes(response.plane),
                                         response.q, response.qdot, coordinate)

    def modal_gust_gains(self, plane: int, case: int | GustPulse, coordinate: int = 3, *,
                         gust_moment: Literal["eq13", "consistent"] = "eq13") -> pd.DataFrame:
        """Why a gust pulse excites some modes more than others.

        Parameters
        ----------
        plane : int
            1, 2 or 3.
        case : int or GustPulse
            R4's case 1 or 2, or any pulse (ft/s); the pulse acts along the plane's axis.
        coordinate : int
            Row of the coordinate (3: the platform angle).
        gust_moment : {"eq13", "consistent"}
            See ``GUST_MOMENTS``.

        Returns
        -------
        pandas.DataFrame
            See :func:`tbal.highalt.modal.modal_gust_gains`.
        """
        if coordinate not in (0, 1, 2, 3):
            raise ValueError(f"coordinate must be 0, 1, 2 or 3; got {coordinate!r}")
        gust = case if isinstance(case, GustPulse) else gust_case(case)
        return modal.modal_gust_gains(self.matrices(plane, gust_moment), self.modes(plane),
                                      gust, coordinate)
