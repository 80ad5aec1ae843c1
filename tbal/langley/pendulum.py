"""R2 pendulum tests for the axial apparent mass, roll and knife-edge inertias (eqs 9-18), SI.

Every extraction is paired with its forward model (the measurement a test
would give for known properties), and every function broadcasts over numpy
arrays so that a Monte Carlo run is one vectorized call.

* Inverted bifilar pendulum (R2 Fig. 5, eq. 9): axial apparent mass m_x,a.
* Trifilar roll pendulum (Fig. 6, eqs 10-13): roll inertias, vacuum versus
  atmosphere, air versus helium inflation (:func:`synthesize_trifilar_tests`
  and :func:`reduce_trifilar_tests` run the whole three-test campaign).
* Compound pendulum about a knife edge (Fig. 7, eqs 14-18): the balloon hangs
  nose down below a support frame; l_Q is the distance from the knife edge to
  the nose, so structure, gas and apparent mass lie l_Q − a, l_Q − b and
  l_Q − c below it.

The bifilar yaw pendulum and the combined solution of eqs 19-23 are in
:mod:`tbal.langley.yaw_pendulum`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..atmosphere import M_AIR, M_HELIUM
from ..units import G0_MS2
from ..validation import check_array, check_positive
from .aerostatics import gas_constant

__all__ = [
    "axial_apparent_mass_from_bifilar",
    "bifilar_axial_period",
    "axial_condition_number",
    "trifilar_tension",
    "trifilar_roll_inertia",
    "trifilar_period",
    "roll_inertia_increment",
    "separate_gas_and_apparent_roll",
    "gas_rt_ratio",
    "roll_inertia_increments",
    "TrifilarTests",
    "synthesize_trifilar_tests",
    "reduce_trifilar_tests",
    "compound_restoring_moment",
    "compound_inertia",
    "compound_period",
    "compound_inertia_model",
    "frame_rod_inertia",
]

_TWO_PI = 2.0 * np.pi


def _pos(value, name, unit=""):
    return check_positive(value, name, unit)


def _out(x):
    return float(x) if np.ndim(x) == 0 else np.asarray(x)


# --------------------------------------------------------------------- eq. 9
def axial_apparent_mass_from_bifilar(t1_n: ArrayLike, t2_n: ArrayLike, period_s: ArrayLike,
                                     cable_length_m: ArrayLike, m_s_kg: ArrayLike, m_g_kg: ArrayLike
) -> float | np.ndarray:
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


def bifilar_axial_period(m_x_t_kg: ArrayLike, tension_sum_n: ArrayLike, cable_length_m: ArrayLike
) -> float | np.ndarray:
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


def axial_condition_number(m_x_a_kg: ArrayLike, m_s_kg: ArrayLike, m_g_kg: ArrayLike) -> float | np.ndarray:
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
def trifilar_tension(m_s_kg: ArrayLike, m_f_kg: ArrayLike, buoyancy_n: ArrayLike, g_ms2: float = G0_MS2
) -> float | np.ndarray:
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


def trifilar_roll_inertia(tension_sum_n: ArrayLike, period_s: ArrayLike, radius_m: ArrayLike,
                          cable_length_m: ArrayLike) -> float | np.ndarray:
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


def trifilar_period(inertia_kg_m2: ArrayLike, tension_sum_n: ArrayLike, radius_m: ArrayLike,
                    cable_length_m: ArrayLike) -> float | np.ndarray:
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


def roll_inertia_increment(tension_sum_n: ArrayLike, period_s: ArrayLike, tension_sum_vac_n: ArrayLike,
                           period_vac_s: ArrayLike, radius_m: ArrayLike, cable_length_m: ArrayLike
) -> float | np.ndarray:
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


def separate_gas_and_apparent_roll(delta_air_kg_m2: ArrayLike, delta_helium_kg_m2: ArrayLike,
                                   rt_ratio: ArrayLike) -> tuple[float | np.ndarray, float | np.ndarray]:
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


def gas_rt_ratio(gas_molar_mass_kg_kmol: float = M_HELIUM, air_molar_mass_kg_kmol: float = M_AIR) -> float:
    """Ratio r = (R̄T*)_gas / (R̄T*)_air of eq. 13 at one temperature and pressure.

    At equal pressure and temperature it is the ratio of the air and gas
    densities, M_air / M_gas (≈ 7.24 for helium).

    Parameters
    ----------
    gas_molar_mass_kg_kmol : float
        Molecular weight of the lifting gas, kg/kmol (default helium).
    air_molar_mass_kg_kmol : float
        Molecular weight of air, kg/kmol.

    Returns
    -------
    float
        r (dimensionless).
    """
    return float(gas_constant(gas_molar_mass_kg_kmol) / gas_constant(air_molar_mass_kg_kmol))


def roll_inertia_increments(i_xx_a_kg_m2: ArrayLike, i_xx_g_helium_kg_m2: ArrayLike, rt_ratio: ArrayLike
) -> tuple[float | np.ndarray, float | np.ndarray]:
    """Gas-plus-apparent roll inertias ΔI_xx of the air- and helium-filled tests (eq. 13, forward).

    ΔI_air = I_xx,a + r I_xx,g,He and ΔI_He = I_xx,a + I_xx,g,He (inverse:
    :func:`separate_gas_and_apparent_roll`).

    Parameters
    ----------
    i_xx_a_kg_m2 : float or array_like
        Apparent roll inertia, kg m².
    i_xx_g_helium_kg_m2 : float or array_like
        Roll inertia of the helium, kg m².
    rt_ratio : float or array_like
        r of eq. 13 (see :func:`gas_rt_ratio`).

    Returns
    -------
    delta_air_kg_m2, delta_helium_kg_m2 : float or ndarray
        ΔI_xx of the air- and helium-filled tests, kg m².
    """
    ia = check_array(i_xx_a_kg_m2, "i_xx_a_kg_m2", 0.0, unit="kg m²")
    ig = check_array(i_xx_g_helium_kg_m2, "i_xx_g_helium_kg_m2", 0.0, unit="kg m²")
    r = check_array(rt_ratio, "rt_ratio", 1.0, lo_open=True)
    return _out(ia + r * ig), _out(ia + ig)


@dataclass(frozen=True)
class TrifilarTests:
    """The three trifilar roll tests of R2 (vacuum, air-filled, helium-filled).

    Parameters
    ----------
    tension_vacuum_n, tension_air_n, tension_helium_n : float or ndarray
        Sum of the cable tensions T of each test, N (eq. 11).
    period_vacuum_s, period_air_s, period_helium_s : float or ndarray
        Roll period of each test, s.
    radius_m : float
        Distance A from the axis to each cable, m.
    cable_length_m : float
        Cable length l_2, m.
    """

    tension_vacuum_n: float | np.ndarray
    period_vacuum_s: float | np.ndarray
    tension_air_n: float | np.ndarray
    period_air_s: float | np.ndarray
    tension_helium_n: float | np.ndarray
    period_helium_s: float | np.ndarray
    radius_m: float
    cable_length_m: float


def synthesize_trifilar_tests(i_xx_s_kg_m2: float, i_xx_a_kg_m2: float, i_xx_g_helium_kg_m2: float,
                              rt_ratio: float, m_s_kg: float, frame_mass_kg: float, frame_inertia_kg_m2: float,
                              helium_buoyancy_n: float, radius_m: float, cable_length_m: float,
                              g_ms2: float = G0_MS2) -> TrifilarTests:
    """Forward model of the three roll tests: tensions (eq. 11) and periods (eq. 10).

    Vacuum: structure and frame.  Air-filled (no net buoyancy): plus the
    apparent roll inertia and the air's, r I_xx,g,He.  Helium-filled: plus the
    apparent and helium roll inertias, with the helium's buoyancy in T.

    Parameters
    ----------
    i_xx_s_kg_m2, i_xx_a_kg_m2, i_xx_g_helium_kg_m2 : float
        Structural, apparent and helium roll inertias, kg m².
    rt_ratio : float
        r of eq. 13 (see :func:`gas_rt_ratio`).
    m_s_kg : float
        Structural mass, kg.
    frame_mass_kg, frame_inertia_kg_m2 : float
        Support frame: mass (kg) and roll inertia (kg m²).
    helium_buoyancy_n : float
        Net buoyancy of the helium-filled balloon, N.
    radius_m, cable_length_m : float
        A and l_2, m.
    g_ms2 : float
        Gravity, m/s².

    Returns
    -------
    TrifilarTests
        Tensions and periods of the three tests.
    """
    t_vac = trifilar_tension(m_s_kg, frame_mass_kg, 0.0, g_ms2)
    t_air = trifilar_tension(m_s_kg, frame_mass_kg, 0.0, g_ms2)
    t_he = trifilar_tension(m_s_kg, frame_mass_kg, helium_buoyancy_n, g_ms2)
    base = i_xx_s_kg_m2 + frame_inertia_kg_m2
    d_air, d_he = roll_inertia_increments(i_xx_a_kg_m2, i_xx_g_helium_kg_m2, rt_ratio)
    p_vac = trifilar_period(base, t_vac, radius_m, cable_length_m)
    p_air = trifilar_period(base + d_air, t_air, radius_m, cable_length_m)
    p_he = trifilar_period(base + d_he, t_he, radius_m, cable_length_m)
    return TrifilarTests(t_vac, p_vac, t_air, p_air, t_he, p_he, float(radius_m), float(cable_length_m))


def reduce_trifilar_tests(tests: TrifilarTests, frame_inertia_kg_m2: float, rt_ratio: float
                          ) -> tuple[float | np.ndarray, float | np.ndarray, float | np.ndarray]:
    """Structural, apparent and helium roll inertias from the three roll tests (eqs 10-13).

    Parameters
    ----------
    tests : TrifilarTests
        Measured tensions and periods.
    frame_inertia_kg_m2 : float
        Roll inertia of the support frame, kg m².
    rt_ratio : float
        r of eq. 13.

    Returns
    -------
    i_xx_s, i_xx_a, i_xx_g_helium : float or ndarray
        Roll inertias, kg m².
    """
    t, a, l2 = tests, tests.radius_m, tests.cable_length_m
    i_s = trifilar_roll_inertia(t.tension_vacuum_n, t.period_vacuum_s, a, l2) - frame_inertia_kg_m2
    d_air = roll_inertia_increment(t.tension_air_n, t.period_air_s, t.tension_vacuum_n, t.period_vacuum_s, a, l2)
    d_he = roll_inertia_increment(t.tension_helium_n, t.period_helium_s, t.tension_vacuum_n, t.period_vacuum_s, a, l2)
    i_a, i_g = separate_gas_and_apparent_roll(d_air, d_he, rt_ratio)
    return _out(i_s), i_a, i_g


# ------------------------------------------------------------ eqs 14 to 18
def compound_restoring_moment(ballast_kg: ArrayLike, l_q_m: ArrayLike, buoyancy_n: ArrayLike, b_m: ArrayLike,
                              m_s_kg: ArrayLike, a_m: ArrayLike, m_f_kg: ArrayLike, l_f_m: ArrayLike,
                              g_ms2: float = G0_MS2) -> float | np.ndarray:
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


def compound_inertia(restoring_moment_n_m: ArrayLike, period_s: ArrayLike) -> float | np.ndarray:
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


def compound_period(inertia_kg_m2: ArrayLike, restoring_moment_n_m: ArrayLike) -> float | np.ndarray:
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


def compound_inertia_model(l_q_m: ArrayLike, i_zz_s: ArrayLike, m_s_kg: ArrayLike, a_m: ArrayLike,
                           i_zz_f: ArrayLike, m_f_kg: ArrayLike, l_f_m: ArrayLike, i_zz_g: ArrayLike,
                           m_g_kg: ArrayLike, b_m: ArrayLike, i_zz_a: ArrayLike, m_y_a_kg: ArrayLike,
                           c_m: ArrayLike, ballast_kg: ArrayLike) -> float | np.ndarray:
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




def frame_rod_inertia(mass_kg: float | np.ndarray, length_m: float | np.ndarray) -> float | np.ndarray:
    """Own inertia of a uniform support-frame rod about its centre, m l² / 12.

    Parameters
    ----------
    mass_kg : float or array_like
        Rod mass, kg (≥ 0).
    length_m : float or array_like
        Rod length, m (≥ 0).

    Returns
    -------
    float or ndarray
        Inertia about a transverse axis through the rod's centre, kg m².
    """
    m = check_array(mass_kg, "mass_kg", 0.0, unit="kg")
    ell = check_array(length_m, "length_m", 0.0, unit="m")
    return _out(m * ell**2 / 12.0)
