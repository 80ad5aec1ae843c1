"""R2 pendulum tests for masses and inertias (eqs 9-23, appendix A1-A11), SI units.

Every extraction is paired with its forward model (the measurement a test
would give for known properties), and every function broadcasts over numpy
arrays so that a Monte Carlo run is one vectorized call.

Tests
-----
* Inverted bifilar pendulum (R2 Fig. 5, eq. 9): axial apparent mass m_x,a.
* Trifilar roll pendulum (Fig. 6, eqs 10-13): roll inertias, vacuum versus
  atmosphere, air versus helium inflation.
* Compound pendulum about a knife edge (Fig. 7, eqs 14-18): the balloon hangs
  nose down below a support frame; l_Q is the distance from the knife edge to
  the nose, so structure, gas and apparent mass lie l_Q − a, l_Q − b and
  l_Q − c below it.
* Chamber-density method (Figs 12-13): roll or knife-edge inertias measured
  at several vacuum-chamber densities ρ and fitted by the straight line
  I(ρ) = I_vac + (dI/dρ) ρ, whose intercept is the structure (and frame) and
  whose slope is the gas and apparent mass, which both scale with ρ.
* Bifilar yaw pendulum (Fig. 8, eqs 19-23, A1-A11): helium-filled balloon on
  two cables, coupled side translation and yaw; a mode's frequency ω and node
  line x_n (from the elastic axis) are measured.

Equations 18-23 hold six unknowns once I_zz,g is taken from analysis (R2's
suggestion); :func:`yaw_properties` solves them in closed form: eliminating
l_x, c, I_zz,a and I_zz leaves one equation *linear* in m_y,t whose
coefficient is −(l_Q − l_e − x_n)², so the conditioning depends on where the
knife edge is relative to the node line — the reason R2's long support frames
gave errors above 80 %.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
import pandas as pd
import scipy.linalg

from .units import G0_MS2
from .validation import check_array, check_positive, check_range

__all__ = [
    "axial_apparent_mass_from_bifilar",
    "bifilar_axial_period",
    "axial_condition_number",
    "trifilar_tension",
    "trifilar_roll_inertia",
    "trifilar_period",
    "roll_inertia_increment",
    "separate_gas_and_apparent_roll",
    "compound_restoring_moment",
    "compound_inertia",
    "compound_period",
    "compound_inertia_model",
    "bifilar_yaw_stiffness",
    "bifilar_yaw_modes",
    "bifilar_two_mode_properties",
    "CompoundPendulumTest",
    "BifilarYawTest",
    "YawProperties",
    "yaw_properties",
    "YawTruth",
    "YawSetup",
    "synthesize_yaw_tests",
    "Scatter",
    "monte_carlo_yaw",
    "monte_carlo_axial_apparent_mass",
    "error_summary",
    "yaw_error_sweep",
    "chamber_inertia",
    "DensityFit",
    "fit_inertia_vs_density",
    "monte_carlo_density_fit",
]

_TWO_PI = 2.0 * np.pi


def _pos(value, name, unit=""):
    return check_positive(value, name, unit)


def _out(x):
    return float(x) if np.ndim(x) == 0 else np.asarray(x)


# --------------------------------------------------------------------- eq. 9
def axial_apparent_mass_from_bifilar(t1_n, t2_n, period_s, cable_length_m, m_s_kg, m_g_kg):
    """Axial apparent mass from the inverted bifilar pendulum, R2 eq. 9.

    m_x,a = (T1 + T2) P² / (4π² l_1) − (m_s + m_g).

    Parameters
    ----------
    t1_n, t2_n : float or array_like
        Tensions in the two tether cables, N.
    period_s : float or array_like
        Period of the fore-and-aft oscillation, s.
    cable_length_m : float or array_like
        Tether-cable length l_1, m.
    m_s_kg, m_g_kg : float or array_like
        Structural and gas masses, kg.

    Returns
    -------
    float or ndarray
        m_x,a, kg (negative values are possible with noisy data).
    """
    t = _pos(t1_n, "t1_n", "N") + _pos(t2_n, "t2_n", "N")
    p = _pos(period_s, "period_s", "s")
    l1 = _pos(cable_length_m, "cable_length_m", "m")
    ms = check_array(m_s_kg, "m_s_kg", 0.0, unit="kg")
    mg = check_array(m_g_kg, "m_g_kg", 0.0, unit="kg")
    return _out(t * p**2 / (_TWO_PI**2 * l1) - (ms + mg))


def bifilar_axial_period(m_x_t_kg, tension_sum_n, cable_length_m):
    """Forward model of eq. 9: P = 2π √(l_1 m_x,t / (T1 + T2)).

    Parameters
    ----------
    m_x_t_kg : float or array_like
        Total axial mass m_s + m_g + m_x,a, kg.
    tension_sum_n : float or array_like
        T1 + T2, N.
    cable_length_m : float or array_like
        l_1, m.

    Returns
    -------
    float or ndarray
        Period, s.
    """
    m = _pos(m_x_t_kg, "m_x_t_kg", "kg")
    t = _pos(tension_sum_n, "tension_sum_n", "N")
    l1 = _pos(cable_length_m, "cable_length_m", "m")
    return _out(_TWO_PI * np.sqrt(l1 * m / t))


def axial_condition_number(m_x_a_kg, m_s_kg, m_g_kg):
    """Error amplification of eq. 9: relative error of m_x,a per relative error of m_x,t.

    Parameters
    ----------
    m_x_a_kg, m_s_kg, m_g_kg : float or array_like
        Apparent, structural and gas masses, kg.

    Returns
    -------
    float or ndarray
        (m_s + m_g + m_x,a) / m_x,a — large when m_x,a ≪ m_s + m_g.
    """
    ma = _pos(m_x_a_kg, "m_x_a_kg", "kg")
    return _out((ma + check_array(m_s_kg, "m_s_kg", 0.0) + check_array(m_g_kg, "m_g_kg", 0.0)) / ma)


# ------------------------------------------------------------ eqs 10 to 13
def trifilar_tension(m_s_kg, m_f_kg, buoyancy_n, g_ms2: float = G0_MS2):
    """Sum of the trifilar cable tensions, R2 eq. 11: T = m_s g + m_f g − B.

    Parameters
    ----------
    m_s_kg, m_f_kg : float or array_like
        Structural and support-frame masses, kg.
    buoyancy_n : float or array_like
        Net buoyancy, N (0 in vacuum).
    g_ms2 : float
        Acceleration of gravity, m/s².

    Returns
    -------
    float or ndarray
        T, N (its magnitude sets the restoring moment; negative when the
        buoyant balloon is tethered from the floor).
    """
    return _out(check_array(m_s_kg, "m_s_kg", 0.0) * g_ms2 + check_array(m_f_kg, "m_f_kg", 0.0) * g_ms2
                - check_array(buoyancy_n, "buoyancy_n"))


def trifilar_roll_inertia(tension_sum_n, period_s, radius_m, cable_length_m):
    """Roll inertia from the trifilar pendulum, R2 eq. 10: I_xx = (T/l_2)(A P / 2π)².

    Parameters
    ----------
    tension_sum_n : float or array_like
        |T|, sum of cable tensions, N.
    period_s : float or array_like
        Roll period, s.
    radius_m : float or array_like
        Distance A from the axis to each cable, m.
    cable_length_m : float or array_like
        Cable length l_2, m.

    Returns
    -------
    float or ndarray
        Total roll inertia (frame included), kg m².
    """
    t = np.abs(check_array(tension_sum_n, "tension_sum_n"))
    if np.any(t == 0):
        raise ValueError("tension_sum_n must be non-zero (no restoring moment)")
    p = _pos(period_s, "period_s", "s")
    a = _pos(radius_m, "radius_m", "m")
    l2 = _pos(cable_length_m, "cable_length_m", "m")
    return _out(t / l2 * (a * p / _TWO_PI) ** 2)


def trifilar_period(inertia_kg_m2, tension_sum_n, radius_m, cable_length_m):
    """Forward model of eq. 10: P = (2π / A) √(I l_2 / |T|).

    Parameters
    ----------
    inertia_kg_m2 : float or array_like
        Total roll inertia, kg m².
    tension_sum_n : float or array_like
        Sum of cable tensions, N (non-zero).
    radius_m, cable_length_m : float or array_like
        A and l_2, m.

    Returns
    -------
    float or ndarray
        Period, s.
    """
    i = _pos(inertia_kg_m2, "inertia_kg_m2", "kg m²")
    t = np.abs(check_array(tension_sum_n, "tension_sum_n"))
    if np.any(t == 0):
        raise ValueError("tension_sum_n must be non-zero (no restoring moment)")
    return _out(_TWO_PI / _pos(radius_m, "radius_m", "m")
                * np.sqrt(i * _pos(cable_length_m, "cable_length_m", "m") / t))


def roll_inertia_increment(tension_sum_n, period_s, tension_sum_vac_n, period_vac_s, radius_m, cable_length_m):
    """Gas-plus-apparent roll inertia, R2 eq. 12: ΔI_xx = A²[T P² − (T P²)_vac]/(4π² l_2).

    Parameters
    ----------
    tension_sum_n, period_s : float or array_like
        |T| (N) and period (s) at atmospheric density.
    tension_sum_vac_n, period_vac_s : float or array_like
        The same in vacuum.
    radius_m, cable_length_m : float or array_like
        A and l_2, m.

    Returns
    -------
    float or ndarray
        I_xx,a + I_xx,g, kg m².
    """
    return _out(trifilar_roll_inertia(tension_sum_n, period_s, radius_m, cable_length_m)
                - trifilar_roll_inertia(tension_sum_vac_n, period_vac_s, radius_m, cable_length_m))


def separate_gas_and_apparent_roll(delta_air_kg_m2, delta_helium_kg_m2, rt_ratio):
    """Split ΔI_xx of air- and helium-filled tests into I_xx,a and I_xx,g (R2 eq. 13).

    With (I_xx,g)_air = r (I_xx,g)_He, r = (R̄T*)_He / (R̄T*)_air at equal
    pressures: ΔI_air = I_xx,a + r I_g,He and ΔI_He = I_xx,a + I_g,He.

    Parameters
    ----------
    delta_air_kg_m2, delta_helium_kg_m2 : float or array_like
        ΔI_xx of the air- and helium-filled tests, kg m².
    rt_ratio : float or array_like
        r (> 1; ≈ 7.24 for air over helium at one temperature).

    Returns
    -------
    i_xx_a_kg_m2, i_xx_g_helium_kg_m2 : float or ndarray
        Apparent-mass and helium roll inertias, kg m².
    """
    da = check_array(delta_air_kg_m2, "delta_air_kg_m2")
    dh = check_array(delta_helium_kg_m2, "delta_helium_kg_m2")
    r = check_array(rt_ratio, "rt_ratio", 1.0, lo_open=True)
    ig = (da - dh) / (r - 1.0)
    return _out(dh - ig), _out(ig)


# ------------------------------------------------------------ eqs 14 to 18
def compound_restoring_moment(ballast_kg, l_q_m, buoyancy_n, b_m, m_s_kg, a_m, m_f_kg, l_f_m, g_ms2: float = G0_MS2):
    """Restoring stiffness K of the compound pendulum, R2 eq. 14.

    K = m_w g l_Q − B (l_Q − b) + m_s g (l_Q − a) + m_f g l_f.

    Parameters
    ----------
    ballast_kg : float or array_like
        Nose ballast m_w, kg.
    l_q_m : float or array_like
        Knife edge to nose l_Q, m.
    buoyancy_n : float or array_like
        Net buoyancy B of the inflation gas, N (0 in vacuum).
    b_m, a_m : float or array_like
        Nose to centre of buoyancy and to structural centre of mass, m.
    m_s_kg, m_f_kg : float or array_like
        Structure and frame masses, kg.
    l_f_m : float or array_like
        Knife edge to frame centre of gravity, m.
    g_ms2 : float
        Gravity, m/s².

    Returns
    -------
    float or ndarray
        K, N m/rad.
    """
    lq = check_array(l_q_m, "l_q_m", 0.0, unit="m")
    k = (check_array(ballast_kg, "ballast_kg", 0.0) * g_ms2 * lq
         - check_array(buoyancy_n, "buoyancy_n") * (lq - b_m)
         + check_array(m_s_kg, "m_s_kg", 0.0) * g_ms2 * (lq - a_m)
         + check_array(m_f_kg, "m_f_kg", 0.0) * g_ms2 * check_array(l_f_m, "l_f_m"))
    return _out(k)


def compound_inertia(restoring_moment_n_m, period_s):
    """Inertia about the knife edge, R2 eq. 15: I_Q = K P² / (4π²).

    Parameters
    ----------
    restoring_moment_n_m : float or array_like
        K, N m/rad (> 0 for a stable pendulum).
    period_s : float or array_like
        Period, s.

    Returns
    -------
    float or ndarray
        I_Q, kg m².
    """
    k = check_array(restoring_moment_n_m, "restoring_moment_n_m", 0.0, lo_open=True, unit="N m")
    return _out(k * _pos(period_s, "period_s", "s") ** 2 / _TWO_PI**2)


def compound_period(inertia_kg_m2, restoring_moment_n_m):
    """Forward model of eq. 15: P = 2π √(I_Q / K).

    Parameters
    ----------
    inertia_kg_m2 : float or array_like
        I_Q, kg m².
    restoring_moment_n_m : float or array_like
        K, N m/rad.

    Returns
    -------
    float or ndarray
        Period, s.

    Raises
    ------
    ValueError
        If K ≤ 0 (the balloon would float up: more ballast is needed).
    """
    k = check_array(restoring_moment_n_m, "restoring_moment_n_m", 0.0, lo_open=True, unit="N m")
    return _out(_TWO_PI * np.sqrt(_pos(inertia_kg_m2, "inertia_kg_m2", "kg m²") / k))


def compound_inertia_model(l_q_m, i_zz_s, m_s_kg, a_m, i_zz_f, m_f_kg, l_f_m, i_zz_g, m_g_kg, b_m,
                           i_zz_a, m_y_a_kg, c_m, ballast_kg):
    """Inertia about the knife edge from the components, R2 eq. 16 (parallel axes).

    Parameters
    ----------
    l_q_m : float or array_like
        Knife edge to nose, m.
    i_zz_s, i_zz_f, i_zz_g, i_zz_a : float or array_like
        Own yaw inertias of structure, frame, gas and apparent mass, kg m².
    m_s_kg, m_f_kg, m_g_kg, m_y_a_kg : float or array_like
        Their masses, kg.
    a_m, b_m, c_m : float or array_like
        Nose to the structure, gas and apparent-mass centroids, m.
    l_f_m : float or array_like
        Knife edge to frame centre of gravity, m.
    ballast_kg : float or array_like
        Nose ballast, kg (its own inertia neglected).

    Returns
    -------
    float or ndarray
        I_Q, kg m².
    """
    lq = np.asarray(l_q_m, dtype=float)
    return _out(i_zz_s + m_s_kg * (lq - a_m) ** 2 + i_zz_f + m_f_kg * np.asarray(l_f_m) ** 2
                + i_zz_g + m_g_kg * (lq - b_m) ** 2 + i_zz_a + m_y_a_kg * (lq - c_m) ** 2
                + ballast_kg * lq**2)


# ----------------------------------------------------- appendix A1 to A11
def bifilar_yaw_stiffness(t1_n, t2_n, cable_length_m, front_cable_m, cable_spacing_m):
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
                      cable_length_m: float, front_cable_m: float, cable_spacing_m: float):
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


def bifilar_two_mode_properties(omega_rad_s, node_line_m, t1_n, t2_n, cable_length_m, front_cable_m,
                                cable_spacing_m):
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


def yaw_properties(compound: CompoundPendulumTest, bifilar: BifilarYawTest, m_s_kg, a_m, m_g_kg, b_m,
                   i_zz_g_kg_m2, g_ms2: float = G0_MS2) -> YawProperties:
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
    ls = float(check_array(s.frame_length_m, "frame_length_m", 0.0, unit="m"))
    lq = float(check_array(s.l_q_m, "knife_edge_m", 0.0, lo_open=True, unit="m"))
    mf = s.frame_mass_per_length_kg_m * ls
    lf = 0.5 * ls
    i_f = mf * ls**2 / 12.0
    if s.air_inflated:
        gas_m, gas_i, buoy = t.air_gas_mass_kg, t.air_gas_inertia_kg_m2, 0.0
    else:
        gas_m, gas_i, buoy = t.m_g_kg, t.i_zz_g, t.buoyancy_n
    k_atm = compound_restoring_moment(s.ballast_kg, lq, buoy, t.b_m, t.m_s_kg, t.a_m, mf, lf, g_ms2)
    k_vac = compound_restoring_moment(s.ballast_kg, lq, 0.0, t.b_m, t.m_s_kg, t.a_m, mf, lf, g_ms2)
    if min(k_atm, k_vac) <= 0:
        raise ValueError(f"the compound pendulum is unstable (K = {min(k_atm, k_vac):.4g} N m): increase "
                         "ballast_kg or move the knife edge (knife_edge_m) further from the nose")
    iq = compound_inertia_model(lq, t.i_zz_s, t.m_s_kg, t.a_m, i_f, mf, lf, gas_i, gas_m, t.b_m,
                                t.i_zz_a, t.m_y_a_kg, t.c_m, s.ballast_kg)
    iq_vac = compound_inertia_model(lq, t.i_zz_s, t.m_s_kg, t.a_m, i_f, mf, lf, 0.0, 0.0, t.b_m,
                                    0.0, 0.0, t.c_m, s.ballast_kg)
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


@dataclass(frozen=True)
class Scatter:
    """Relative 1-σ scatter of the measured quantities (normal, independent).

    Parameters
    ----------
    period : float
        Periods of all pendulum tests.
    tension : float
        Cable tensions.
    node_line : float
        Node-line position x_n.
    mass : float
        Structural and gas masses m_s, m_g (aerostatic results).
    position : float
        Centre positions a and b.
    """

    period: float = 0.01
    tension: float = 0.01
    node_line: float = 0.01
    mass: float = 0.0
    position: float = 0.0


def _noisy(rng: np.random.Generator, value, sigma: float, n: int):
    return np.asarray(value, dtype=float) * (1.0 + sigma * rng.standard_normal(n))


def monte_carlo_yaw(truth: YawTruth, setup: YawSetup, scatter: Scatter = Scatter(), n_samples: int = 2000,
                    seed: int = 0) -> pd.DataFrame:
    """Monte Carlo error propagation through eqs 15-23 (vectorized over samples).

    Parameters
    ----------
    truth : YawTruth
        Balloon properties.
    setup : YawSetup
        Test set-up.
    scatter : Scatter
        Relative scatter of each measured quantity.
    n_samples : int
        Number of samples.
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    pandas.DataFrame
        One row per sample, the :class:`YawProperties` fields as columns.
    """
    n = int(check_range(n_samples, "n_samples", 1, 10_000_000))
    for f in fields(scatter):
        check_range(getattr(scatter, f.name), f"scatter.{f.name}", 0.0, 0.5)
    cp, bf = synthesize_yaw_tests(truth, setup)
    rng = np.random.default_rng(seed)
    cp_n = replace(cp, period_s=_noisy(rng, cp.period_s, scatter.period, n),
                   period_vacuum_s=_noisy(rng, cp.period_vacuum_s, scatter.period, n))
    bf_n = replace(bf, omega_rad_s=_noisy(rng, bf.omega_rad_s, scatter.period, n),
                   node_line_m=_noisy(rng, bf.node_line_m, scatter.node_line, n),
                   t1_n=_noisy(rng, bf.t1_n, scatter.tension, n), t2_n=_noisy(rng, bf.t2_n, scatter.tension, n))
    ms = _noisy(rng, truth.m_s_kg, scatter.mass, n)
    mg = _noisy(rng, truth.m_g_kg, scatter.mass, n)
    a = _noisy(rng, truth.a_m, scatter.position, n)
    b = _noisy(rng, truth.b_m, scatter.position, n)
    return yaw_properties(cp_n, bf_n, ms, a, mg, b, truth.i_zz_g).to_frame()


def error_summary(samples: pd.DataFrame, truth: dict[str, float]) -> pd.DataFrame:
    """Robust relative-error statistics of Monte Carlo samples.

    Parameters
    ----------
    samples : pandas.DataFrame
        Samples, one column per property.
    truth : dict
        True value of each column to summarize.

    Returns
    -------
    pandas.DataFrame
        Index: property; columns ``true``, ``median``, ``spread`` (half the
        16-84 % range over |true|, the 1-σ relative error for a normal
        distribution) and ``p_over_80`` (fraction with |error| > 80 %).
    """
    rows = {}
    for key, tv in truth.items():
        x = np.asarray(samples[key], dtype=float)
        p16, p50, p84 = np.percentile(x, [16, 50, 84])
        rows[key] = {"true": tv, "median": p50, "spread": 0.5 * (p84 - p16) / abs(tv),
                     "p_over_80": float(np.mean(np.abs(x - tv) > 0.8 * abs(tv)))}
    return pd.DataFrame.from_dict(rows, orient="index")


def yaw_error_sweep(truth: YawTruth, setups, scatter: Scatter = Scatter(), n_samples: int = 1000,
                    seed: int = 0) -> pd.DataFrame:
    """1-σ relative errors of the yaw-test results over a family of set-ups.

    Parameters
    ----------
    truth : YawTruth
        Balloon properties.
    setups : sequence of YawSetup
        The set-ups to compare (e.g. a range of frame lengths or knife-edge stations).
    scatter : Scatter
        Relative scatter of the measurements.
    n_samples : int
        Monte Carlo samples per set-up.
    seed : int
        Seed of :func:`numpy.random.default_rng` (the same for every set-up).

    Returns
    -------
    pandas.DataFrame
        One row per set-up: ``frame_length_m``, ``l_q_m``, ``node_line_station_m``
        (l_e + x_n of the excited mode), the ``spread`` of each property of
        :class:`YawProperties` and ``worst`` (their maximum).
    """
    tv = {"i_zz_s": truth.i_zz_s, "i_zz_a": truth.i_zz_a, "m_y_a": truth.m_y_a_kg, "c_m": truth.c_m,
          **truth.totals()}
    rows = []
    for s in setups:
        _, bf = synthesize_yaw_tests(truth, s)
        le = bifilar_yaw_stiffness(bf.t1_n, bf.t2_n, bf.cable_length_m, bf.front_cable_m, bf.cable_spacing_m)[2]
        spread = error_summary(monte_carlo_yaw(truth, s, scatter, n_samples, seed), tv)["spread"]
        rows.append({"frame_length_m": s.frame_length_m, "l_q_m": s.l_q_m, "node_line_station_m": le + bf.node_line_m,
                     **spread.to_dict(), "worst": float(spread.max())})
    return pd.DataFrame(rows)


def monte_carlo_axial_apparent_mass(m_s_kg: float, m_g_kg: float, m_x_a_kg: float, tension_sum_n: float,
                                    cable_length_m: float, scatter: Scatter = Scatter(), n_samples: int = 2000,
                                    n_repeats: int = 1, seed: int = 0) -> np.ndarray:
    """Monte Carlo of eq. 9 with scattered periods, tensions and masses.

    Parameters
    ----------
    m_s_kg, m_g_kg, m_x_a_kg : float
        True structural, gas and axial apparent masses, kg.
    tension_sum_n : float
        True T1 + T2 (split equally), N.
    cable_length_m : float
        l_1, m.
    scatter : Scatter
        Relative scatter (``period``, ``tension``, ``mass`` used).
    n_samples : int
        Number of samples.
    n_repeats : int
        Tests averaged per sample (R2 averaged three).
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    ndarray
        Samples of m_x,a, kg.
    """
    n = int(check_range(n_samples, "n_samples", 1, 10_000_000))
    k = int(check_range(n_repeats, "n_repeats", 1, 1000))
    rng = np.random.default_rng(seed)
    p = bifilar_axial_period(m_s_kg + m_g_kg + m_x_a_kg, tension_sum_n, cable_length_m)
    shape = (k, n)
    per = p * (1.0 + scatter.period * rng.standard_normal(shape))
    t1 = 0.5 * tension_sum_n * (1.0 + scatter.tension * rng.standard_normal(shape))
    t2 = 0.5 * tension_sum_n * (1.0 + scatter.tension * rng.standard_normal(shape))
    ms = m_s_kg * (1.0 + scatter.mass * rng.standard_normal(n))
    mg = m_g_kg * (1.0 + scatter.mass * rng.standard_normal(n))
    mxt = np.mean((t1 + t2) * per**2 / (_TWO_PI**2 * cable_length_m), axis=0)
    return mxt - (ms + mg)


# ------------------------------------------------- chamber-density method
def chamber_inertia(density_kg_m3, inertia_vacuum_kg_m2, increment_kg_m2, reference_density_kg_m3):
    """Forward model of the chamber-density method: I(ρ) = I_vac + ΔI ρ / ρ_ref.

    The inflation gas (at the chamber's pressure and temperature) and the
    apparent mass of the surrounding air both scale with the chamber density,
    so the measured inertia is a straight line in ρ (R2 Figs 12 and 13).

    Parameters
    ----------
    density_kg_m3 : float or array_like
        Chamber air density ρ, kg/m³ (≥ 0).
    inertia_vacuum_kg_m2 : float or array_like
        Inertia at ρ = 0 (structure, frame, ballast), kg m².
    increment_kg_m2 : float or array_like
        Gas-plus-apparent inertia ΔI at the reference density, kg m² (eqs 12, 18).
    reference_density_kg_m3 : float
        Density at which ``increment_kg_m2`` applies, kg/m³ (> 0).

    Returns
    -------
    float or ndarray
        I(ρ), kg m².
    """
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³")
    ref = float(_pos(reference_density_kg_m3, "reference_density_kg_m3", "kg/m³"))
    return _out(np.asarray(inertia_vacuum_kg_m2, dtype=float) + np.asarray(increment_kg_m2, dtype=float) * rho / ref)


@dataclass(frozen=True)
class DensityFit:
    """Weighted straight-line fit I(ρ) = I_vac + S ρ of chamber-density tests.

    Arrays (one entry per data set) when several data sets were fitted at once.

    Parameters
    ----------
    intercept_kg_m2 : float or ndarray
        I_vac, the inertia extrapolated to vacuum, kg m².
    slope_m5 : float or ndarray
        S = dI/dρ, kg m² per kg/m³ (= m⁵).
    intercept_se_kg_m2 : float or ndarray
        Standard error of the intercept, kg m².
    slope_se_m5 : float or ndarray
        Standard error of the slope, m⁵.
    covariance_intercept_slope : float or ndarray
        Covariance of intercept and slope, kg m² · m⁵.
    dof : int
        Degrees of freedom, number of densities − 2.
    chi2 : float or ndarray
        Weighted sum of squared residuals.
    """

    intercept_kg_m2: float | np.ndarray
    slope_m5: float | np.ndarray
    intercept_se_kg_m2: float | np.ndarray
    slope_se_m5: float | np.ndarray
    covariance_intercept_slope: float | np.ndarray
    dof: int
    chi2: float | np.ndarray

    def at(self, density_kg_m3: float) -> tuple[float | np.ndarray, float | np.ndarray]:
        """The fitted inertia at a chamber density and its standard error.

        Parameters
        ----------
        density_kg_m3 : float
            Chamber density ρ, kg/m³ (0: vacuum; 1.225: standard atmosphere).

        Returns
        -------
        value_kg_m2, se_kg_m2 : float or ndarray
            I_vac + S ρ and √(σ_I² + ρ² σ_S² + 2 ρ cov), kg m².
        """
        rho = float(check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³"))
        var = (np.asarray(self.intercept_se_kg_m2) ** 2 + rho**2 * np.asarray(self.slope_se_m5) ** 2
               + 2.0 * rho * np.asarray(self.covariance_intercept_slope))
        return _out(self.intercept_kg_m2 + self.slope_m5 * rho), _out(np.sqrt(np.maximum(var, 0.0)))

    def increment(self, density_kg_m3: float) -> tuple[float | np.ndarray, float | np.ndarray]:
        """Gas-plus-apparent inertia S ρ at a chamber density and its standard error.

        Parameters
        ----------
        density_kg_m3 : float
            Chamber density ρ, kg/m³.

        Returns
        -------
        value_kg_m2, se_kg_m2 : float or ndarray
            S ρ and ρ σ_S, kg m².
        """
        rho = float(check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³"))
        return _out(self.slope_m5 * rho), _out(self.slope_se_m5 * rho)

    def to_frame(self, reference_density_kg_m3: float = 1.225) -> pd.DataFrame:
        """Vacuum intercept, slope and the values at a reference density.

        Parameters
        ----------
        reference_density_kg_m3 : float
            Density of the "atmosphere" rows, kg/m³.

        Returns
        -------
        pandas.DataFrame
            Index: quantity; columns ``value``, ``se``, ``unit`` (first data set
            if several were fitted).
        """
        first = lambda v: float(np.ravel(v)[0])  # noqa: E731
        at, at_se = self.at(reference_density_kg_m3)
        inc, inc_se = self.increment(reference_density_kg_m3)
        rows = [("I_vac (intercept)", first(self.intercept_kg_m2), first(self.intercept_se_kg_m2), "kg m²"),
                ("dI/dρ (slope)", first(self.slope_m5), first(self.slope_se_m5), "m⁵"),
                (f"I at ρ = {reference_density_kg_m3:g} kg/m³", first(at), first(at_se), "kg m²"),
                (f"ΔI = slope × {reference_density_kg_m3:g} kg/m³", first(inc), first(inc_se), "kg m²")]
        return pd.DataFrame(rows, columns=["quantity", "value", "se", "unit"]).set_index("quantity")


def fit_inertia_vs_density(density_kg_m3, inertia_kg_m2, sigma_kg_m2=None) -> DensityFit:
    """Weighted least-squares straight line through chamber-density tests (R2 Figs 12-13).

    Parameters
    ----------
    density_kg_m3 : array_like
        Chamber densities ρ_i, kg/m³ (≥ 0, at least two distinct values).
    inertia_kg_m2 : array_like
        Measured inertias I_i, kg m², shape (n,) or (n, k) for k data sets
        measured at the same densities (fitted in one call).
    sigma_kg_m2 : float or array_like, optional
        1-σ uncertainty of each I_i, kg m² (scalar or shape (n,)).  Given, the
        weights are 1/σ_i² and the standard errors follow from σ alone (valid
        with two densities).  Omitted, the points are weighted equally and the
        standard errors are scaled by the residuals, which needs three or more
        densities.

    Returns
    -------
    DensityFit
        Intercept I_vac, slope dI/dρ, their standard errors and covariance.

    Raises
    ------
    ValueError
        For fewer than two distinct densities, mismatched shapes, σ ≤ 0, or no
        σ with only two densities.
    """
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³").ravel()
    y = np.asarray(inertia_kg_m2, dtype=float)
    if y.shape[0] != rho.size or y.ndim > 2:
        raise ValueError(f"inertia_kg_m2 must have shape (n,) or (n, k) with n = {rho.size} densities, "
                         f"got {y.shape}")
    if not np.all(np.isfinite(y)):
        raise ValueError("inertia_kg_m2 must be finite")
    if np.unique(rho).size < 2:
        raise ValueError("density_kg_m3 must hold at least two distinct densities")
    n = rho.size
    if sigma_kg_m2 is None:
        if n < 3:
            raise ValueError("with two densities the scatter cannot be estimated: give sigma_kg_m2")
        sig = np.ones(n)
    else:
        sig = np.broadcast_to(check_positive(sigma_kg_m2, "sigma_kg_m2", "kg m²"), (n,)).astype(float)
    a = np.column_stack([np.ones(n), rho]) / sig[:, None]
    yw = (y.T / sig).T
    coef, _, rank, _ = scipy.linalg.lstsq(a, yw)
    cov = scipy.linalg.pinvh(a.T @ a)
    resid = yw - a @ coef
    chi2 = np.sum(resid**2, axis=0)
    dof = n - 2
    scale = chi2 / dof if sigma_kg_m2 is None else np.ones_like(chi2)
    return DensityFit(
        intercept_kg_m2=_out(coef[0]), slope_m5=_out(coef[1]),
        intercept_se_kg_m2=_out(np.sqrt(cov[0, 0] * scale)), slope_se_m5=_out(np.sqrt(cov[1, 1] * scale)),
        covariance_intercept_slope=_out(cov[0, 1] * scale), dof=dof, chi2=_out(chi2))


def monte_carlo_density_fit(density_kg_m3, inertia_vacuum_kg_m2: float, increment_kg_m2: float,
                            reference_density_kg_m3: float, relative_scatter: float = 0.01,
                            n_samples: int = 2000, seed: int = 0) -> pd.DataFrame:
    """Monte Carlo of the chamber-density method with scattered inertia points.

    Each point I(ρ_i) of :func:`chamber_inertia` gets normal relative scatter
    σ_i = ``relative_scatter`` · I(ρ_i); every sample is fitted with
    :func:`fit_inertia_vs_density` using those σ_i as weights.

    Parameters
    ----------
    density_kg_m3 : array_like
        Chamber densities of the tests, kg/m³ (≥ 2 distinct values).
    inertia_vacuum_kg_m2 : float
        True inertia in vacuum, kg m².
    increment_kg_m2 : float
        True gas-plus-apparent inertia at the reference density, kg m².
    reference_density_kg_m3 : float
        Reference (atmospheric) density, kg/m³.
    relative_scatter : float
        1-σ relative scatter of each inertia point (R2: below 0.01), in [0, 0.5].
    n_samples : int
        Number of samples.
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    pandas.DataFrame
        One row per sample: ``vacuum`` (intercept), ``increment`` (slope × ρ_ref)
        and ``reference`` (the line at ρ_ref), kg m², plus ``increment_se``,
        the fit's own standard error of the increment.
    """
    n = int(check_range(n_samples, "n_samples", 1, 10_000_000))
    s = float(check_range(relative_scatter, "relative_scatter", 0.0, 0.5))
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³").ravel()
    ref = float(_pos(reference_density_kg_m3, "reference_density_kg_m3", "kg/m³"))
    true = np.asarray(chamber_inertia(rho, inertia_vacuum_kg_m2, increment_kg_m2, ref), dtype=float).ravel()
    if np.any(true <= 0.0):
        raise ValueError("the modelled inertias must be > 0 at every density")
    rng = np.random.default_rng(seed)
    y = true[:, None] * (1.0 + s * rng.standard_normal((rho.size, n)))
    fit = fit_inertia_vs_density(rho, y, np.maximum(s, 1e-12) * true)
    inc, inc_se = fit.increment(ref)
    at, _ = fit.at(ref)
    return pd.DataFrame({"vacuum": np.atleast_1d(fit.intercept_kg_m2), "increment": np.atleast_1d(inc),
                         "reference": np.atleast_1d(at), "increment_se": np.broadcast_to(inc_se, (n,))})
