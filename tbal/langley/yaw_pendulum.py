"""R2 bifilar yaw pendulum and the combined yaw solution (eqs 15-23, A1-A11), SI units.

Bifilar yaw pendulum (Fig. 8, eqs 19-23, A1-A11): helium-filled balloon on
two cables, coupled side translation and yaw; a mode's frequency ω and node
line x_n (from the elastic axis) are measured.

Equations 18-23 hold six unknowns once I_zz,g is taken from analysis (R2's
suggestion); :func:`yaw_properties` solves them in closed form: eliminating
l_x, c, I_zz,a and I_zz leaves one equation *linear* in m_y,t whose
coefficient is −(l_Q − l_e − x_n)², so the conditioning depends on where the
knife edge is relative to the node line — the reason R2's long support frames
gave errors above 80 %.  :func:`synthesize_yaw_tests` is the forward model of
the compound (knife-edge) and bifilar tests for known properties
(:class:`YawTruth`, :class:`YawSetup`); the Monte Carlo studies built on it are
in :mod:`tbal.langley.pendulum_montecarlo`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd
import scipy.linalg

from ..units import G0_MS2
from ..validation import check_array, check_positive, check_range
from .pendulum import (compound_inertia, compound_inertia_model, compound_period, compound_restoring_moment,
                       frame_rod_inertia)

__all__ = [
    "bifilar_yaw_stiffness",
    "bifilar_yaw_modes",
    "bifilar_two_mode_properties",
    "CompoundPendulumTest",
    "BifilarYawTest",
    "YawProperties",
    "yaw_properties",
    "YawTruth",
    "YawSetup",
    "KnifeEdgeInertias",
    "knife_edge_inertias",
    "synthesize_yaw_tests",
]


def _pos(value, name, unit=""):
    return check_positive(value, name, unit)


def _out(x):
    return float(x) if np.ndim(x) == 0 else np.asarray(x)


# ----------------------------------------------------- appendix A1 to A11
def bifilar_yaw_stiffness(t1_n: ArrayLike, t2_n: ArrayLike, cable_length_m: ArrayLike,
                          front_cable_m: ArrayLike, cable_spacing_m: ArrayLike
) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
    """Stiffnesses and elastic axis of the bifilar yaw pendulum (A3, A6, A7).

    Parameters
    ----------
    t1_n, t2_n : float or array_like
        Front and rear cable tensions, N.
    cable_length_m : float or array_like
        Cable length l_1, m.
    front_cable_m : float or array_like
        Nose to front cable l_FC, m.
    cable_spacing_m : float or array_like
        Distance between the cables l_TH, m.

    Returns
    -------
    k_yy, k_psi_psi, l_e : float or ndarray
        Side stiffness (N/m), yaw stiffness (N m/rad) and nose to elastic axis (m).
    """
    t1, t2 = _pos(t1_n, "t1_n", "N"), _pos(t2_n, "t2_n", "N")
    l1 = _pos(cable_length_m, "cable_length_m", "m")
    lth = _pos(cable_spacing_m, "cable_spacing_m", "m")
    lf = t2 * lth / (t1 + t2)
    lr = lth - lf
    return _out((t1 + t2) / l1), _out((t1 * lf**2 + t2 * lr**2) / l1), _out(
        check_array(front_cable_m, "front_cable_m", 0.0, unit="m") + lf)


def bifilar_yaw_modes(m_y_t_kg: float, i_zz_kg_m2: float, l_x_m: float, t1_n: float, t2_n: float,
                      cable_length_m: float, front_cable_m: float, cable_spacing_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Forward model of the bifilar yaw pendulum: both modes of eqs A4-A5.

    Parameters
    ----------
    m_y_t_kg : float
        Total lateral mass, kg.
    i_zz_kg_m2 : float
        Yaw inertia about the centre of mass l_x, kg m².
    l_x_m : float
        Nose to centre of mass, m.
    t1_n, t2_n, cable_length_m, front_cable_m, cable_spacing_m : float
        As in :func:`bifilar_yaw_stiffness`.

    Returns
    -------
    omega_rad_s, node_line_m : ndarray
        Frequencies (rad/s, ascending) and node lines x_n = y_3/ψ from the
        elastic axis (m) of the two modes.
    """
    m = float(_pos(m_y_t_kg, "m_y_t_kg", "kg"))
    i = float(_pos(i_zz_kg_m2, "i_zz_kg_m2", "kg m²"))
    kyy, kpp, le = bifilar_yaw_stiffness(t1_n, t2_n, cable_length_m, front_cable_m, cable_spacing_m)
    e = l_x_m - le
    mass = np.array([[m, -m * e], [0.0, i]])
    stiff = np.array([[kyy, 0.0], [kyy * e, kpp]])
    lam, vec = scipy.linalg.eig(stiff, mass)
    order = np.argsort(lam.real)
    lam, vec = lam.real[order], vec.real[:, order]
    if np.any(lam <= 0):
        raise ValueError("the bifilar pendulum has no oscillatory mode for these inputs")
    return np.sqrt(lam), vec[0] / vec[1]


def bifilar_two_mode_properties(omega_rad_s: ArrayLike, node_line_m: ArrayLike, t1_n: ArrayLike,
                                t2_n: ArrayLike, cable_length_m: ArrayLike, front_cable_m: ArrayLike,
                                cable_spacing_m: ArrayLike
) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
    """m_y,t, l_x and I_zz from *both* bifilar modes (eqs A10-A11 written for each mode).

    Eq. A10 for two modes is linear in m_y,t and m_y,t (l_x − l_e); eq. A11 then
    gives I_zz (least squares over the two modes).  This needs no compound
    pendulum, but the apparent mass is then only known through m_y,t − m_s − m_g.

    Parameters
    ----------
    omega_rad_s : array_like, shape (2, ...)
        Frequencies of the two modes, rad/s.
    node_line_m : array_like, shape (2, ...)
        Their node lines from the elastic axis, m (distinct).
    t1_n, t2_n, cable_length_m, front_cable_m, cable_spacing_m : float or array_like
        As in :func:`bifilar_yaw_stiffness`.

    Returns
    -------
    m_y_t, l_x_m, i_zz : float or ndarray
        Total lateral mass (kg), nose to centre of mass (m), yaw inertia (kg m²).
    """
    om = _pos(omega_rad_s, "omega_rad_s", "rad/s")
    xn = check_array(node_line_m, "node_line_m", unit="m")
    if om.shape[:1] != (2,) or xn.shape != om.shape:
        raise ValueError("omega_rad_s and node_line_m need a leading axis of length 2 (one entry per mode)")
    if np.any(np.abs(xn[0] - xn[1]) < 1e-12):
        raise ValueError("the two node lines must differ")
    kyy, kpp, le = bifilar_yaw_stiffness(t1_n, t2_n, cable_length_m, front_cable_m, cable_spacing_m)
    a = kyy / om**2
    # m - (m e) / x_n,i = A_i  ->  solve for m and p = m e
    p = (a[0] - a[1]) / (1.0 / xn[1] - 1.0 / xn[0])
    m = a[0] + p / xn[0]
    e = p / m
    i_each = (kpp / om**2) + e * xn * a
    return _out(m), _out(le + e), _out(i_each.mean(axis=0))


# ----------------------------------------------------- combined solution
@dataclass(frozen=True)
class CompoundPendulumTest:
    """Measurements and set-up of the compound-pendulum test (R2 Fig. 7).

    Parameters
    ----------
    period_s : float or ndarray
        Period at atmospheric density, s.
    period_vacuum_s : float or ndarray
        Period in vacuum, s.
    l_q_m : float
        Knife edge to nose, m.
    ballast_kg : float
        Nose ballast m_w, kg.
    buoyancy_n : float or ndarray
        Net buoyancy of the inflation gas during the atmospheric test, N
        (≈ 0 for air inflation).
    gas_mass_kg : float or ndarray
        Mass of that inflation gas, kg.
    gas_inertia_kg_m2 : float or ndarray
        Its own yaw inertia, kg m² (analytical, e.g. :func:`tbal.langley.gas_properties`).
    frame_mass_kg, frame_cg_m, frame_inertia_kg_m2 : float
        Support frame: mass (kg), knife edge to centre of gravity (m), own
        inertia (kg m²).
    """

    period_s: float | np.ndarray
    period_vacuum_s: float | np.ndarray
    l_q_m: float
    ballast_kg: float
    buoyancy_n: float | np.ndarray
    gas_mass_kg: float | np.ndarray
    gas_inertia_kg_m2: float | np.ndarray
    frame_mass_kg: float = 0.0
    frame_cg_m: float = 0.0
    frame_inertia_kg_m2: float = 0.0


@dataclass(frozen=True)
class BifilarYawTest:
    """Measurements and set-up of the bifilar yaw pendulum (R2 Fig. 8).

    Parameters
    ----------
    omega_rad_s : float or ndarray
        Frequency of the excited mode, rad/s.
    node_line_m : float or ndarray
        Node line x_n from the elastic axis (positive aft), m.
    t1_n, t2_n : float or ndarray
        Front and rear cable tensions, N.
    cable_length_m : float
        l_1, m.
    front_cable_m : float
        l_FC, m.
    cable_spacing_m : float
        l_TH, m.
    """

    omega_rad_s: float | np.ndarray
    node_line_m: float | np.ndarray
    t1_n: float | np.ndarray
    t2_n: float | np.ndarray
    cable_length_m: float
    front_cable_m: float
    cable_spacing_m: float


@dataclass(frozen=True)
class YawProperties:
    """Solution of R2 eqs 15-23 (arrays when the inputs are).

    Parameters
    ----------
    i_zz_s : float or ndarray
        Structural yaw inertia, kg m².
    i_zz_a : float or ndarray
        Apparent yaw inertia about c, kg m².
    m_y_a : float or ndarray
        Lateral apparent mass, kg.
    c_m : float or ndarray
        Nose to apparent-mass centroid, m.
    m_y_t : float or ndarray
        Total lateral mass, kg.
    l_x_m : float or ndarray
        Nose to centre of mass, m.
    i_zz : float or ndarray
        Total yaw inertia about l_x, kg m².
    """

    i_zz_s: float | np.ndarray
    i_zz_a: float | np.ndarray
    m_y_a: float | np.ndarray
    c_m: float | np.ndarray
    m_y_t: float | np.ndarray
    l_x_m: float | np.ndarray
    i_zz: float | np.ndarray

    def to_frame(self) -> pd.DataFrame:
        """The properties as columns (one row per sample).

        Returns
        -------
        pandas.DataFrame
            Columns named as the fields.
        """
        return pd.DataFrame({f.name: np.atleast_1d(getattr(self, f.name)) for f in fields(self)})


def yaw_properties(compound: CompoundPendulumTest, bifilar: BifilarYawTest, m_s_kg: ArrayLike, a_m: ArrayLike,
                   m_g_kg: ArrayLike, b_m: ArrayLike, i_zz_g_kg_m2: ArrayLike, g_ms2: float = G0_MS2
) -> YawProperties:
    """Yaw inertias and lateral masses from the compound and bifilar tests (eqs 15-23).

    Parameters
    ----------
    compound : CompoundPendulumTest
        Knife-edge test, atmosphere and vacuum.
    bifilar : BifilarYawTest
        Helium-filled bifilar test (one mode).
    m_s_kg, a_m : float or array_like
        Structural mass (kg) and nose to its centre (m).
    m_g_kg, b_m : float or array_like
        Helium mass in the bifilar test (kg) and nose to centre of buoyancy (m).
    i_zz_g_kg_m2 : float or array_like
        Analytical yaw inertia of the helium, kg m² (R2's seventh equation).
    g_ms2 : float
        Gravity, m/s².

    Returns
    -------
    YawProperties
        I_zz,s, I_zz,a, m_y,a, c, m_y,t, l_x, I_zz.

    Raises
    ------
    ValueError
        If the knife edge is on the node line (l_Q = l_e + x_n), where the
        equations are singular.
    """
    cp = compound
    lq = check_array(cp.l_q_m, "l_q_m", 0.0, unit="m")
    k_vac = compound_restoring_moment(cp.ballast_kg, lq, 0.0, b_m, m_s_kg, a_m, cp.frame_mass_kg, cp.frame_cg_m, g_ms2)
    k_atm = compound_restoring_moment(cp.ballast_kg, lq, cp.buoyancy_n, b_m, m_s_kg, a_m, cp.frame_mass_kg,
                                      cp.frame_cg_m, g_ms2)
    iq_vac = compound_inertia(k_vac, cp.period_vacuum_s)
    iq = compound_inertia(k_atm, cp.period_s)
    i_zz_s = (iq_vac - m_s_kg * (lq - a_m) ** 2 - cp.frame_inertia_kg_m2
              - cp.frame_mass_kg * np.asarray(cp.frame_cg_m) ** 2 - cp.ballast_kg * lq**2)
    # eq. 18: D = I_zz,a + m_y,a (l_Q - c)^2
    d = iq - iq_vac - cp.gas_inertia_kg_m2 - cp.gas_mass_kg * (lq - b_m) ** 2
    bf = bifilar
    kyy, kpp, le = bifilar_yaw_stiffness(bf.t1_n, bf.t2_n, bf.cable_length_m, bf.front_cable_m, bf.cable_spacing_m)
    w2 = _pos(bf.omega_rad_s, "omega_rad_s", "rad/s") ** 2
    xn = check_array(bf.node_line_m, "node_line_m", unit="m")
    a_ = kyy / w2
    b_ = kpp / w2
    m0 = m_s_kg + m_g_kg
    s0 = m_s_kg * a_m + m_g_kg * b_m
    c0 = i_zz_s + m_s_kg * a_m**2 + i_zz_g_kg_m2 + m_g_kg * b_m**2 + d
    denom = (lq - xn - le) ** 2
    if np.any(denom < 1e-12):
        raise ValueError("l_q_m equals the node-line station l_e + x_n: eqs 18-23 are singular there")
    m_yt = (c0 + m0 * lq**2 - 2.0 * lq * (a_ * xn + s0) + a_ * xn * (xn + 2.0 * le) - b_) / denom
    m_ya = m_yt - m0
    l_x = xn + le - a_ * xn / m_yt
    w = m_yt * l_x - s0
    c = w / m_ya
    i_zz_a = d - m_ya * (lq - c) ** 2
    i_zz = b_ + (l_x - le) * xn * a_
    return YawProperties(_out(i_zz_s), _out(i_zz_a), _out(m_ya), _out(c), _out(m_yt), _out(l_x), _out(i_zz))


# ----------------------------------------------------------- Monte Carlo
@dataclass(frozen=True)
class YawTruth:
    """Known balloon properties from which the yaw tests are synthesized (SI).

    Parameters
    ----------
    m_s_kg, a_m, i_zz_s : float
        Structure: mass, nose to centre (m), own yaw inertia (kg m²).
    m_g_kg, b_m, i_zz_g : float
        Helium: mass, nose to centroid (m), own yaw inertia (kg m²).
    m_y_a_kg, c_m, i_zz_a : float
        Lateral apparent mass, nose to centroid (m), own yaw inertia (kg m²).
    buoyancy_n : float
        Net helium buoyancy, N.
    air_gas_mass_kg, air_gas_inertia_kg_m2 : float
        Inflation air of the air-filled compound test: mass and own yaw inertia.
    """

    m_s_kg: float = 8.58
    a_m: float = 4.72
    i_zz_s: float = 56.5
    m_g_kg: float = 3.22
    b_m: float = 2.58
    i_zz_g: float = 7.90
    m_y_a_kg: float = 23.9
    c_m: float = 3.56
    i_zz_a: float = 76.5
    buoyancy_n: float = 190.0
    air_gas_mass_kg: float = 23.3
    air_gas_inertia_kg_m2: float = 57.2

    def totals(self) -> dict[str, float]:
        """m_y,t, l_x and I_zz of the helium-filled balloon (eqs 21-23).

        Returns
        -------
        dict
            Keys ``m_y_t, l_x_m, i_zz``.
        """
        m = self.m_s_kg + self.m_g_kg + self.m_y_a_kg
        lx = (self.m_s_kg * self.a_m + self.m_g_kg * self.b_m + self.m_y_a_kg * self.c_m) / m
        izz = (self.i_zz_s + self.m_s_kg * (self.a_m - lx) ** 2 + self.i_zz_g + self.m_g_kg * (lx - self.b_m) ** 2
               + self.i_zz_a + self.m_y_a_kg * (lx - self.c_m) ** 2)
        return {"m_y_t": m, "l_x_m": lx, "i_zz": izz}


@dataclass(frozen=True)
class YawSetup:
    """Test set-up for the synthesized compound and bifilar tests.

    Parameters
    ----------
    frame_length_m : float
        Support-frame length l_S, m; the frame holds the tail, so l_Q = l_S + length.
    length_m : float
        Balloon length c̄, m.
    ballast_kg : float
        Nose ballast, kg.
    frame_mass_per_length_kg_m : float
        Frame mass per unit length (uniform bar, centre at l_S/2), kg/m.
    air_inflated : bool
        Compound test with air (True) or helium inflation.
    cable_length_m, front_cable_m, cable_spacing_m : float
        Bifilar set-up l_1, l_FC, l_TH, m.
    mode : int
        Excited bifilar mode, 0 (lower) or 1.
    knife_edge_m : float, optional
        Distance l_Q from the knife edge to the nose, m, when the frame holds
        the balloon elsewhere than at its tail (default ``frame_length_m + length_m``).
    """

    frame_length_m: float = 9.24
    length_m: float = 7.64
    ballast_kg: float = 4.48
    frame_mass_per_length_kg_m: float = 1.0
    air_inflated: bool = True
    cable_length_m: float = 3.0
    front_cable_m: float = 0.3
    cable_spacing_m: float = 3.0
    mode: int = 0
    knife_edge_m: float | None = None

    @property
    def l_q_m(self) -> float:
        """Knife edge to nose l_Q, m."""
        return self.frame_length_m + self.length_m if self.knife_edge_m is None else float(self.knife_edge_m)


@dataclass(frozen=True)
class KnifeEdgeInertias:
    """Compound-pendulum set-up and the inertias about the knife edge (eq. 16).

    Parameters
    ----------
    l_q_m : float
        Knife edge to nose, m.
    frame_mass_kg, frame_cg_m, frame_inertia_kg_m2 : float
        Uniform frame rod: mass (kg), knife edge to its centre (m), own inertia (kg m²).
    gas_mass_kg, gas_inertia_kg_m2 : float
        Inflation gas of the test (air or helium): mass (kg) and own yaw inertia (kg m²).
    vacuum_kg_m2 : float
        I_Q in vacuum: structure, frame and ballast, kg m².
    atmosphere_kg_m2 : float
        I_Q at the reference density: plus inflation gas and apparent mass, kg m².
    """

    l_q_m: float
    frame_mass_kg: float
    frame_cg_m: float
    frame_inertia_kg_m2: float
    gas_mass_kg: float
    gas_inertia_kg_m2: float
    vacuum_kg_m2: float
    atmosphere_kg_m2: float

    @property
    def increment_kg_m2(self) -> float:
        """Gas-plus-apparent inertia about the knife edge, I_Q − I_Q,vac, kg m²."""
        return self.atmosphere_kg_m2 - self.vacuum_kg_m2


def knife_edge_inertias(truth: YawTruth, setup: YawSetup) -> KnifeEdgeInertias:
    """Inertias about the knife edge in vacuum and at the reference density (eq. 16).

    The frame is a uniform rod of ``frame_mass_per_length_kg_m`` × l_S hung from
    the knife edge (centre l_S / 2 below it, own inertia m l² / 12); the gas is
    the air of the air-filled test or the helium, as ``setup.air_inflated`` says.

    Parameters
    ----------
    truth : YawTruth
        Balloon properties.
    setup : YawSetup
        Test set-up.

    Returns
    -------
    KnifeEdgeInertias
        l_Q, the frame, the gas and both inertias about the knife edge.
    """
    t, s = truth, setup
    ls = float(check_array(s.frame_length_m, "frame_length_m", 0.0, unit="m"))
    lq = float(check_array(s.l_q_m, "knife_edge_m", 0.0, lo_open=True, unit="m"))
    mf = s.frame_mass_per_length_kg_m * ls
    lf = 0.5 * ls
    i_f = float(frame_rod_inertia(mf, ls))
    if s.air_inflated:
        gas_m, gas_i = t.air_gas_mass_kg, t.air_gas_inertia_kg_m2
    else:
        gas_m, gas_i = t.m_g_kg, t.i_zz_g
    iq = compound_inertia_model(lq, t.i_zz_s, t.m_s_kg, t.a_m, i_f, mf, lf, gas_i, gas_m, t.b_m,
                                t.i_zz_a, t.m_y_a_kg, t.c_m, s.ballast_kg)
    iq_vac = compound_inertia_model(lq, t.i_zz_s, t.m_s_kg, t.a_m, i_f, mf, lf, 0.0, 0.0, t.b_m,
                                    0.0, 0.0, t.c_m, s.ballast_kg)
    return KnifeEdgeInertias(lq, mf, lf, i_f, gas_m, gas_i, float(iq_vac), float(iq))


def synthesize_yaw_tests(truth: YawTruth, setup: YawSetup, g_ms2: float = G0_MS2
                         ) -> tuple[CompoundPendulumTest, BifilarYawTest]:
    """Forward model: the compound and bifilar measurements for known properties.

    Parameters
    ----------
    truth : YawTruth
        Balloon properties.
    setup : YawSetup
        Test set-up.
    g_ms2 : float
        Gravity, m/s².

    Returns
    -------
    CompoundPendulumTest, BifilarYawTest
        Noise-free measurements.

    Raises
    ------
    ValueError
        If the compound pendulum is unstable (K ≤ 0) or a bifilar cable slack.
    """
    t, s = truth, setup
    ke = knife_edge_inertias(t, s)
    lq, mf, lf, i_f = ke.l_q_m, ke.frame_mass_kg, ke.frame_cg_m, ke.frame_inertia_kg_m2
    gas_m, gas_i = ke.gas_mass_kg, ke.gas_inertia_kg_m2
    buoy = 0.0 if s.air_inflated else t.buoyancy_n
    k_atm = compound_restoring_moment(s.ballast_kg, lq, buoy, t.b_m, t.m_s_kg, t.a_m, mf, lf, g_ms2)
    k_vac = compound_restoring_moment(s.ballast_kg, lq, 0.0, t.b_m, t.m_s_kg, t.a_m, mf, lf, g_ms2)
    if min(k_atm, k_vac) <= 0:
        raise ValueError(f"the compound pendulum is unstable (K = {min(k_atm, k_vac):.4g} N m): increase "
                         "ballast_kg or move the knife edge (knife_edge_m) further from the nose")
    iq, iq_vac = ke.atmosphere_kg_m2, ke.vacuum_kg_m2
    cp = CompoundPendulumTest(compound_period(iq, k_atm), compound_period(iq_vac, k_vac), lq, s.ballast_kg,
                              buoy, gas_m, gas_i, mf, lf, i_f)
    # bifilar cable tensions: net lift B - m_s g shared so that no moment remains
    lift = t.buoyancy_n - t.m_s_kg * g_ms2
    moment = t.buoyancy_n * t.b_m - t.m_s_kg * g_ms2 * t.a_m  # about the nose
    t2 = (moment - lift * s.front_cable_m) / s.cable_spacing_m
    t1 = lift - t2
    if min(t1, t2) <= 0:
        raise ValueError("a bifilar cable would be slack: front_cable_m and cable_spacing_m must straddle "
                         f"the net-lift station {moment / lift:.3f} m")
    tot = t.totals()
    om, xn = bifilar_yaw_modes(tot["m_y_t"], tot["i_zz"], tot["l_x_m"], t1, t2, s.cable_length_m,
                               s.front_cable_m, s.cable_spacing_m)
    mode = int(check_range(s.mode, "mode", 0, 1))
    bf = BifilarYawTest(float(om[mode]), float(xn[mode]), t1, t2, s.cable_length_m, s.front_cable_m,
                        s.cable_spacing_m)
    return cp, bf
