"""Tests of tbal.highalt: R4's generalized balloon-train model (LACATE)."""


import control
import numpy as np
import pytest
from numpy.testing import assert_allclose

from scipy.integrate import quad

from tbal import highalt as h
from tbal import published
from tbal.highalt import buoyancy, gusts, matrices, modal, response, spin
from tbal.units import FT_M, LB_N, SLUG_FT3_KG_M3, SLUG_KG


@pytest.fixture(scope="module")
def sys():
    return h.lacate()


@pytest.fixture(scope="module")
def responses(sys):
    return {case: sys.gust_response(1, case, 100.0, n_points=1001) for case in (1, 2)}


# --- Table 1 -----------------------------------------------------------------------------

_T1 = published.table("R4", "1")
_US = _T1[_T1["column"] == "us"]
_SI = _T1[_T1["column"] == "si"]
_TO_SI = {
    "slug": SLUG_KG, "ft": FT_M, "ft/s2": FT_M, "slug·ft2": SLUG_KG * FT_M**2,
    "ft3": FT_M**3, "slug/(ft·s)": SLUG_KG / FT_M, "slug/ft3": SLUG_FT3_KG_M3,
    "lb/ft": LB_N / FT_M, "lb·ft/rad": LB_N / FT_M,  # k2: R4 converts it as lb/ft → N/m
}


@pytest.mark.parametrize("row", _US["row"].tolist())
def test_lacate_holds_table_1(sys, row):
    # R4 Table 1, column "us"
    assert getattr(sys, row) == published.value("R4", "1", row, "us")


@pytest.mark.parametrize("row", _SI["row"].tolist())
def test_table_1_si_column_converts_the_us_column(row):
    # R4 Table 1 prints both unit systems to three figures: they agree to 0.5 %
    us = _US[_US["row"] == row].iloc[0]
    si = published.value("R4", "1", row, "si")
    assert_allclose(us["value"] * _TO_SI[us["unit"]], si, rtol=0.005, atol=1e-12)


def test_lacate_unprinted_inputs(sys):
    assert sys.I33_2 == 0.0 and sys.k3 == sys.k2 and sys.gamma_h == pytest.approx(5 / 3)
    assert_allclose(sys.P0, h.float_pressure(sys.rho_a))
    assert 5.5 < sys.P0 < 6.5  # lb/ft², near 40 km


def test_lacate_changes_and_unknown_field():
    assert h.lacate(m3=12.0).m3 == 12.0
    with pytest.raises(ValueError, match="unknown"):
        h.lacate(mass=1.0)


def test_derived_table_1_values(sys):
    # R4 Table 1: D, m0* (sphere, k = 1/2) and I11* (eq. 9 at the mode-2 frequency)
    assert_allclose(sys.equivalent_diameter(), 420.0, rtol=0.005)
    assert_allclose(sys.apparent_mass(), 154.0, rtol=0.005)
    assert_allclose(sys.apparent_spin_inertia(sys.modes(1).frequencies[1]), 0.064e6, rtol=0.01)


# --- eqs 6, 9, 11 ------------------------------------------------------------------------


def test_buoyancy_spring_formula(sys):
    expected = sys.V_b * sys.g**2 * sys.rho_a**2 * (2 / 3) / (5 / 3) / sys.P0
    assert_allclose(sys.buoyancy_spring(), expected, rtol=1e-12)
    # R4 Table 1's K(0) = 0.12 lb/ft is met with γ = 1.4 (two printed figures)
    assert_allclose(sys.replace(gamma_h=1.4).buoyancy_spring(), 0.12, rtol=0.05)


def test_spin_damping_eq_11(sys):
    rate = np.array([0.0, 1e-3, 0.01])
    expected = 0.16 * np.sqrt(7.9e-6 * 3.6e-7) * 420.0**4 * np.sqrt(rate)
    assert_allclose(sys.spin_damping(rate), expected, rtol=1e-12)
    assert isinstance(sys.spin_damping(0.01), float)


@pytest.mark.parametrize("rate", [1e-4, 0.01, 0.14, 2.0])
def test_apparent_inertia_two_forms_and_inverse(sys, rate):
    beta_a = np.sqrt(rate / (2 * sys.mu_a / sys.rho_a))
    beta_h = np.sqrt(rate / (2 * sys.mu_h / sys.rho_h))
    form_mu = np.pi * sys.D**4 / (6 * rate) * (sys.mu_a * beta_a + sys.mu_h * beta_h)
    form_rho = np.pi * sys.D**4 / 12 * (sys.rho_a / beta_a + sys.rho_h / beta_h)
    i = sys.apparent_spin_inertia(rate)
    assert_allclose(i, form_mu, rtol=1e-12)
    assert_allclose(i, form_rho, rtol=1e-12)
    assert_allclose(sys.rate_for_apparent_inertia(i), rate, rtol=1e-12)


def test_implied_spin_rate_of_table_1_I33_star(sys):
    # I33* = 2.44e6 slug·ft² corresponds to a very slow average spin (about a day a turn)
    rate = sys.rate_for_apparent_inertia(2.44e6)
    assert 5e-5 < rate < 2e-4


# --- matrices ----------------------------------------------------------------------------


@pytest.mark.parametrize("plane", [1, 2, 3])
def test_matrices_symmetric_and_mass_definite(sys, plane):
    M, C, K, F = sys.matrices(plane)
    for A in (M, C, K):
        assert_allclose(A, A.T, atol=0)
    assert F.shape == (4, 6)
    ev = np.linalg.eigvalsh(M)
    if plane in (1, 2):
        assert ev.min() > 0
    else:
        assert ev.min() >= 0  # the suspension's torsional inertia is zero for LACATE


def test_plane_1_entries(sys):
    M, C, K, F = sys.matrices(1)
    s1, s2, s3 = sys.sigma(1), sys.sigma(2), sys.sigma(3)
    assert_allclose(sys.sigma(0), 103.7 + 4.2 + 4.2 + 11.66)
    assert_allclose(M[0, 0], 154.0 + sys.sigma(0))
    assert_allclose(M[0, 1:], [-222 * s1, -75 * s2, -15 * s3])
    assert_allclose(M[1, 1], 0.064e6 + 1.57e6 + 222**2 * s1)
    assert_allclose([M[1, 2], M[1, 3], M[2, 3]], [222 * 75 * s2, 222 * 15 * s3, 75 * 15 * s3])
    assert_allclose(M[3, 3], 15**2 * s3)
    assert_allclose(np.diag(K), [0, (222 * s1 - 23.7 * sys.sigma(0)) * 31.7, 75 * s2 * 31.7,
                                 15 * s3 * 31.7])
    rhoV = 7.9e-6 * 39e6
    assert_allclose(F[0, 3], rhoV + 154.0)
    assert_allclose(F[1, 3], rhoV * 23.7)  # eq. 13 as printed for plane 1
    assert_allclose(sys.matrices(1, "consistent").F[1, 3], -rhoV * 23.7)


def test_plane_2_mirrors_plane_1(sys):
    M1, _, K1, F1 = sys.matrices(1)
    M2, _, K2, F2 = sys.matrices(2)
    flip = np.diag([1.0, -1.0, -1.0, -1.0])
    assert_allclose(M2, flip @ M1 @ flip)
    assert_allclose(K2, K1)
    assert_allclose(F2[:, 4], flip @ F1[:, 3])


def test_plane_3_entries():
    s = h.lacate(c1=1.0, c2=2.0, c3=3.0, eps1=1.0, eps2=2.0, I33_2=5.0, k3=100.0)
    M, C, K, F = s.matrices(3)
    assert_allclose(np.diag(M), [154.0 + s.sigma(0), 2.44e6 + 2.12e6, 5.0, 6.0])
    assert_allclose(K[1:, 1:], [[250, -250, 0], [-250, 350, -100], [0, -100, 100]])
    assert_allclose(C[1:, 1:], [[3, -2, 0], [-2, 5, -3], [0, -3, 3]])
    assert_allclose(K[0, 0], 0.12)
    rhoV = 7.9e-6 * 39e6
    assert_allclose(F[1, [3, 4]], [-2 * rhoV, rhoV])


def test_matrices_frame(sys):
    df = sys.matrices(1).to_frame("F")
    assert list(df.columns) == list(h.GUST_INPUTS)
    with pytest.raises(ValueError, match="which"):
        sys.matrices(1).to_frame("X")


# --- modal analysis: R4 Table 2 ----------------------------------------------------------

_T2 = published.wide("R4", "2")


@pytest.mark.parametrize("mode", [2, 3, 4])
def test_table_2_periods(sys, mode):
    # R4 Table 2, column period (three figures printed)
    assert_allclose(sys.modal_analysis(1).loc[mode, "period_s"], _T2.loc[str(mode), "period"],
                    rtol=0.01)


@pytest.mark.parametrize("mode", [2, 3, 4])
def test_table_2_frequencies(sys, mode):
    # R4 Table 2, column frequency; mode 2 printed 0.14 = 2π/46.1 rounded to two decimals
    pub = _T2.loc[str(mode), "frequency"] if mode > 2 else 2 * np.pi / 46.1
    assert_allclose(sys.modal_analysis(1).loc[mode, "frequency_rad_s"], pub, rtol=0.01)


@pytest.mark.parametrize("mode", [1, 2, 3, 4])
@pytest.mark.parametrize("col", ["x_u", "x_theta1", "x_theta2", "x_theta3"])
def test_table_2_eigenvectors(sys, mode, col):
    # R4 Table 2, eigenvector column (two figures printed); mode 3/4 x_theta2 are printed 0.35
    # and 5.2, which are not M-orthogonal to the others: tbal's 0.321 and 5.414 are pinned instead
    coord = {"x_u": "x_u1", "x_theta1": "x_theta1_1", "x_theta2": "x_theta1_2",
             "x_theta3": "x_theta1_3"}[col]
    expected = {3: 0.32137, 4: 5.41438}.get(mode) if col == "x_theta2" else None
    rtol = 0.05 if expected is None else 1e-4
    expected = _T2.loc[str(mode), col] if expected is None else expected
    assert_allclose(sys.modal_analysis(1).loc[mode, coord], expected, rtol=rtol, atol=1e-12)


@pytest.mark.parametrize("plane", [1, 2, 3])
def test_modes_orthogonal(sys, plane):
    res = sys.modes(plane)
    M, _, K, _ = sys.matrices(plane)
    phi = res.mass_normalized
    assert_allclose(phi.T @ M @ phi, np.eye(phi.shape[1]), atol=1e-10)
    assert_allclose(phi.T @ K @ phi, np.diag(res.frequencies**2), atol=1e-8)


def _damp(ss):
    # the poles straight from python-control; control.damp would divide their real parts
    # by |pole| and warn for the rigid drift (a double pole at 0 without translational damping)
    poles = ss.poles()
    return np.sort(np.abs(poles)), poles


@pytest.mark.parametrize("plane", [1, 2, 3])
def test_control_poles_agree_with_modal_analysis(sys, plane):
    wn, poles = _damp(sys.state_space(plane))
    assert_allclose(np.abs(poles.real), 0, atol=1e-6)
    expected = np.sort(np.repeat(sys.modes(plane).frequencies, 2))
    assert_allclose(wn, expected, rtol=1e-8, atol=1e-5)


def test_plane_3_spin_frequency(sys):
    # suspension massless: balloon and platform joined by k2 and k3 in series
    k = sys.k2 * sys.k3 / (sys.k2 + sys.k3)
    i_b, i_p = sys.I33_1 + sys.I33_star, sys.I33_3
    om = sys.modes(3).frequencies
    assert_allclose(om[-1], np.sqrt(k * (1 / i_b + 1 / i_p)), rtol=1e-10)
    assert_allclose(om[1], np.sqrt(sys.K0 / (sys.m0_star + sys.sigma(0))), rtol=1e-10)


def test_damped_massless_coordinate_matches_small_inertia():
    damped = h.lacate(c1=50.0, c2=5.0, c3=2.0)
    _, p0 = _damp(damped.state_space(3))
    _, p1 = _damp(damped.replace(I33_2=1e-7).state_space(3))
    slow1 = p1[np.abs(p1) < 100]  # drop the fast pole of the tiny inertia
    for p in p0:  # every pole has a partner within 1e-4 (relative) or 1e-8
        assert np.min(np.abs(slow1 - p)) <= 1e-4 * abs(p) + 1e-8
    assert slow1.size == p0.size
    assert np.all(p0.real <= 1e-12)


def test_modal_analysis_frame_and_periods(sys):
    df = sys.modal_analysis(3)
    assert np.isinf(df.loc[1, "period_s"])
    assert list(df.columns[:2]) == ["frequency_rad_s", "period_s"]


# --- gust pulse --------------------------------------------------------------------------

_P = dict(vorig=0.1, vpeak=1.1, tdelay=2.0, trise=1.0, width=3.0, tfall=2.0, trepeat=10.0)


def test_gust_pulse_values():
    t = np.array([0.0, 2.0, 2.5, 3.0, 5.9, 6.0, 7.0, 8.0, 9.0, 12.5, 22.5])
    expected = [0.1, 0.1, 0.6, 1.1, 1.1, 1.1, 0.6, 0.1, 0.1, 0.6, 0.6]
    assert_allclose(h.gust_pulse(t, **_P), expected, atol=1e-12)
    assert isinstance(h.gust_pulse(2.5, **_P), float)


def test_gust_pulse_rate_is_derivative():
    t = np.linspace(0, 30, 3001)
    w = h.gust_pulse(t, **_P)
    wd = h.gust_pulse_rate(t, **_P)
    integrated = w[0] + np.concatenate([[0], np.cumsum(0.5 * (wd[1:] + wd[:-1]) * np.diff(t))])
    assert_allclose(integrated, w, atol=6e-3)  # trapezoid error at a corner: dt·slope/2
    assert_allclose(h.gust_pulse_rate(np.array([2.5, 4.0, 7.0, 9.5]), **_P), [1.0, 0, -0.5, 0])


def test_gust_case_fig_5():
    g1, g2 = h.gust_case(1), h.gust_case(2)
    assert_allclose(g1.vpeak, 1.52e-3 / FT_M)  # R4 Fig. 5, VPEAK (0.005 ft/s)
    assert (g1.trise, g1.width, g1.tfall, g1.trepeat) == (1.5, 6.0, 1.0, 25.05)
    assert (g2.trise, g2.tfall, g2.trepeat) == (1.0, 1.05, 15.0)
    assert_allclose(g1.breakpoints(30.0), [1.5, 7.5, 8.5, 25.05, 26.55])


@pytest.mark.parametrize("bad", [dict(trise=0.0), dict(tfall=-1.0), dict(width=-1.0),
                                 dict(tdelay=-1.0), dict(trepeat=5.0), dict(vpeak=np.nan)])
def test_gust_pulse_bad_input(bad):
    with pytest.raises(ValueError):
        h.gust_pulse(1.0, **{**_P, **bad})
    with pytest.raises(ValueError):
        h.GustPulse(**{**_P, **bad})


def test_gust_case_bad():
    with pytest.raises(ValueError, match="case"):
        h.gust_case(3)


# --- gust response (R4 Figs 6-9) -------------------------------------------------------


@pytest.mark.parametrize("case", [1, 2])
def test_platform_angle_below_published_bound(responses, case):
    # R4 Results: the maximum platform angle is less than 0.02 deg
    bound = published.value("R4", "text", "platform_angle", "max_bound")
    assert np.degrees(np.abs(responses[case].q[3]).max()) < bound


@pytest.mark.parametrize("case", [1, 2])
def test_modes_3_and_4_dominate(sys, responses, case):
    part = sys.modal_participation(responses[case])
    assert part.loc[[3, 4], "share"].sum() > 0.75
    assert part.loc[[3, 4], "share_rate"].sum() > 0.9
    # the fourth mode weighs less in the angle than in its rate (R4 Results)
    assert part.loc[4, "share"] < part.loc[4, "share_rate"]


def test_modal_decomposition_is_exact(sys, responses):
    r = responses[1]
    res = sys.modes(1)
    M = sys.matrices(1).M
    eta = res.mass_normalized.T @ M @ r.q
    assert_allclose(res.mass_normalized @ eta, r.q, atol=1e-12)


def test_gust_response_linear_and_matches_forced_response(sys):
    g = h.gust_case(2)
    g2 = h.GustPulse(0.0, 2 * g.vpeak, g.tdelay, g.trise, g.width, g.tfall, g.trepeat)
    r1 = sys.gust_response(1, g, 20.0, n_points=2001)
    r2 = sys.gust_response(1, g2, 20.0, n_points=2001)
    assert_allclose(r2.q, 2 * r1.q, rtol=1e-6, atol=1e-12)
    U = np.zeros((6, r1.t.size))
    U[0], U[3] = r1.w, r1.wdot
    fr = control.forced_response(sys.state_space(1), r1.t, U)
    scale = np.abs(r1.q[3]).max()
    assert_allclose(fr.outputs[3], r1.q[3], atol=0.02 * scale)  # input interpolation error


def test_gust_response_consistent_sign_is_larger(sys):
    a = sys.gust_response(1, 2, 40.0, n_points=401)
    b = sys.gust_response(1, 2, 40.0, n_points=401, gust_moment="consistent")
    assert np.abs(b.q[3]).max() > 2 * np.abs(a.q[3]).max()


def test_free_mode_response(sys):
    res = sys.modes(1)
    x3, om = res.shapes[:, 2], res.frequencies[2]
    r = sys.initial_response(1, 1e-3 * x3, 20.0, n_points=201)
    assert_allclose(r.q, 1e-3 * np.outer(x3, np.cos(om * r.t)), atol=1e-10)


def test_spin_free_response_damped():
    s = h.lacate(c1=h.lacate().spin_damping(0.01), c3=5.0)
    r = s.initial_response(3, [0, 0, 0, 0.01], 30.0, n_points=601)
    rel = r.q[3] - r.q[1]
    assert_allclose(rel[0], 0.01, rtol=1e-12)
    assert np.abs(rel[-100:]).max() < 0.5 * np.abs(rel[:100]).max()
    df = r.to_frame()
    assert "theta3_3_dot" in df.columns and df.index.name == "t_s"


def test_vertical_gust_drives_bounce_only(sys):
    r = sys.gust_response(3, 1, 30.0, n_points=301)
    assert np.abs(r.q[0]).max() > 0
    assert_allclose(r.q[1:], 0, atol=1e-15)


# --- sweeps --------------------------------------------------------------------------------


def test_sensitivity_table(sys):
    df = h.sensitivity(sys)
    assert df.shape[0] == 9
    assert_allclose(df.xs(1.0, level="factor")[["change_2", "change_3", "change_4"]], 0)
    om2 = df.loc["eps3", "omega_2"].to_numpy()
    assert om2[0] > om2[1] > om2[2]  # a lower centre of buoyancy softens balloon pendulation
    with pytest.raises(ValueError, match="unknown parameter"):
        h.sensitivity(sys, ("mass",))
    with pytest.raises(ValueError, match="change"):
        h.sensitivity(sys, change=1.5)


def test_added_inertia_iteration_converges(sys):
    df = h.added_inertia_iteration(sys, n_iter=5)
    assert_allclose(df["apparent_inertia"].iloc[-1], df["apparent_inertia"].iloc[-2], rtol=1e-9)
    assert_allclose(df["apparent_inertia"].iloc[-1], 0.064e6, rtol=0.01)
    with pytest.raises(ValueError):
        h.added_inertia_iteration(sys, plane=3)
    with pytest.raises(ValueError):
        h.added_inertia_iteration(sys, mode=1)


def test_chain_positions(sys):
    q = np.array([1.0, 0.01, 0.02, 0.03])
    df = sys.chain_positions(1, q)
    assert_allclose(df.loc["m3", "x_ft"], 1.0 - (222 * 0.01 + 75 * 0.02 + 15 * 0.03))
    assert_allclose(df["z_ft"], [0, -222, -297, -312])
    assert_allclose(sys.chain_positions(2, q).loc["m1", "x_ft"], 1.0 + 2.22)
    with pytest.raises(ValueError):
        sys.chain_positions(3, q)


# --- bad input -----------------------------------------------------------------------------


@pytest.mark.parametrize("field,value", [
    ("m0", 0.0), ("m3", -1.0), ("r1", 0.0), ("I33_3", -1.0), ("g", 0.0), ("rho_a", -1e-6),
    ("gamma_h", 1.0), ("k2", -1.0), ("eps3", np.inf), ("P0", 0.0), ("m1", np.nan),
])
def test_system_validation(field, value):
    with pytest.raises(ValueError, match=field):
        h.lacate(**{field: value})


def test_system_accepts_any_train():
    s = h.lacate(m0=50.0, m1=1.0, m2=2.0, m3=3.0, r1=100.0, r2=30.0, r3=5.0, eps3=0.0)
    assert np.all(np.diff(s.modes(1).frequencies) > 0)


def test_bad_plane_and_moment(sys):
    with pytest.raises(ValueError, match="plane"):
        sys.matrices(4)
    with pytest.raises(ValueError, match="gust_moment"):
        sys.matrices(1, "other")
    with pytest.raises(ValueError, match="sigma|i must"):
        sys.sigma(5)


def test_unstable_buoyancy_offset():
    s = h.lacate(eps3=40.0)  # r1 σ1 / σ0 = 36 ft
    with pytest.raises(ValueError, match="statically unstable"):
        s.modes(1)


def test_unconnected_massless_suspension():
    with pytest.raises(ValueError, match="zero inertia"):
        h.lacate(k2=0.0, k3=0.0).modes(3)


def test_response_bad_input(sys):
    with pytest.raises(ValueError, match="t_end"):
        sys.gust_response(1, 1, -1.0)
    with pytest.raises(ValueError, match="n_points"):
        sys.gust_response(1, 1, 10.0, n_points=1)
    with pytest.raises(ValueError, match="q0"):
        sys.initial_response(1, [0, 0, 0])
    with pytest.raises(ValueError, match="coordinate"):
        sys.modal_participation(sys.initial_response(1, [0, 0, 0, 0], 1.0, n_points=3), 7)


def test_float_pressure_bad():
    with pytest.raises(ValueError, match="rho_a"):
        h.float_pressure(1.0)


def test_eq_9_bad_rate(sys):
    with pytest.raises(ValueError, match="rate"):
        sys.apparent_spin_inertia(0.0)
    with pytest.raises(ValueError, match="spin_rate"):
        sys.spin_damping(-1.0)
    with pytest.raises(ValueError, match="k"):
        sys.apparent_mass(-0.5)


def test_modal_gust_gains_match_post_pulse_swing(sys):
    # one pulse (no repeat within the run): after it, mode n swings with the predicted
    # amplitude, in the platform angle and its rate
    g = h.gust_case(1)
    single = h.GustPulse(g.vorig, g.vpeak, g.tdelay, g.trise, g.width, g.tfall, 500.0)
    r = sys.gust_response(1, single, 120.0, n_points=4801)
    res = sys.modes(1)
    M = sys.matrices(1).M
    after = r.t > single.trise + single.width + single.tfall
    eta = res.mass_normalized.T @ M @ r.q[:, after]
    gains = sys.modal_gust_gains(1, single)
    for n in (2, 3, 4):
        swing = np.abs(res.mass_normalized[3, n - 1] * eta[n - 1]).max()
        assert_allclose(swing, gains.loc[n, "amplitude"], rtol=2e-3)
    assert gains.loc[1, "amplitude"] == 0.0
    with pytest.raises(ValueError, match="coordinate"):
        sys.modal_gust_gains(1, 1, coordinate=5)


def test_spin_free_response_undamped_twist(sys):
    # relative twist lives in the torsional mode only: it swings as cos(Ω t)
    r = sys.initial_response(3, [0, 0, 0, 0.01], 10.0, n_points=501)
    om = sys.modes(3).frequencies[-1]
    assert_allclose(r.q[3] - r.q[1], 0.01 * np.cos(om * r.t), atol=1e-9)
    # the massless suspension follows statically: k2 (θ1 − θ2) = k3 (θ2 − θ3)
    assert_allclose(sys.k2 * (r.q[1] - r.q[2]), sys.k3 * (r.q[2] - r.q[3]), atol=1e-9)


@pytest.mark.parametrize("case", [1, 2])
def test_exact_propagation_matches_solve_ivp(sys, case):
    a = sys.gust_response(1, case, 30.0, n_points=301)
    b = sys.gust_response(1, case, 30.0, n_points=301, method="ivp")
    for x, y in ((a.q, b.q), (a.qdot, b.qdot)):
        assert_allclose(x, y, rtol=0, atol=1e-7 * np.abs(y).max())


def test_exact_propagation_damped_first_order_states():
    s = h.lacate(c1=100.0, c2=1.0, c3=3.0, eps1=5.0)
    g = h.gust_case(1)
    a = s.gust_response(3, g, 20.0, n_points=201)
    b = s.gust_response(3, g, 20.0, n_points=201, method="ivp")
    assert_allclose(a.q, b.q, rtol=0, atol=1e-7 * np.abs(b.q).max())
    with pytest.raises(ValueError, match="method"):
        s.gust_response(3, g, 20.0, method="euler")


# --- free functions behind the model's methods -------------------------------------------

def test_free_functions_match_methods(sys):
    assert_allclose(buoyancy.equivalent_diameter(sys.V_b), sys.equivalent_diameter(), rtol=1e-15)
    assert_allclose(buoyancy.buoyancy_spring(sys.V_b, sys.g, sys.rho_a, sys.P0, sys.gamma_h),
                    sys.buoyancy_spring(), rtol=1e-15)
    rate = 0.1365
    assert_allclose(spin.apparent_spin_inertia(rate, sys.D, sys.rho_a, sys.mu_a, sys.rho_h,
                                               sys.mu_h), sys.apparent_spin_inertia(rate),
                    rtol=1e-15)
    assert_allclose(spin.spin_damping(0.01, sys.alpha, sys.rho_a, sys.mu_a, sys.D),
                    sys.spin_damping(0.01), rtol=1e-15)
    mats = sys.matrices(1)
    assert_allclose(modal.solve_modes(mats).frequencies, sys.modes(1).frequencies, rtol=1e-15)
    r = response.simulate(mats, 10.0, 101, h.gust_case(1))
    assert_allclose(r.q, sys.gust_response(1, 1, 10.0, n_points=101).q, rtol=0, atol=1e-15)


def test_stokes_layer_coefficient_air_only():
    # without helium only the air layer: (π/12) D⁴ ρ_a (2 μ_a/ρ_a)^½
    c = spin.stokes_layer_coefficient(400.0, 8e-6, 3e-7, 0.0, 4e-7)
    assert_allclose(c, np.pi / 12 * 400.0**4 * 8e-6 * np.sqrt(2 * 3e-7 / 8e-6), rtol=1e-14)
    with pytest.raises(ValueError, match="D"):
        spin.stokes_layer_coefficient(-1.0, 8e-6, 3e-7, 0.0, 4e-7)


def test_pendulation_matrices_reject_plane_3():
    with pytest.raises(ValueError, match="planes 1 and 2"):
        matrices.pendulation_matrices(3, m_translation=1.0, r=(1, 1, 1), sigma=(1, 1, 1),
                                      i_balloon=1.0, i_platform=0.0, eps3=0.0, sigma0=2.0,
                                      g=32.2, C0=0.0, rho_V=1.0, m0_star=0.5)


def test_state_matrices_full_rank_plane_1(sys):
    sm = response.state_matrices(sys.matrices(1))
    assert sm.A.shape == (8, 8) and sm.B.shape == (8, 6)
    assert_allclose(sm.C, np.eye(8), atol=0)


# --- physics moved out of the book/r4 notebooks ------------------------------------------

def test_mass_metric_cosines_of_exact_modes_are_identity(sys):
    # modes of a symmetric problem are M-orthogonal (plane 1 with the drift mode)
    res = sys.modes(1)
    assert_allclose(modal.mass_metric_cosines(res.shapes, sys.matrices(1).M), np.eye(4),
                    atol=1e-10)


def test_mass_metric_cosines_simple_case():
    # two vectors 45° apart in a metric that doubles the first axis
    M = np.diag([2.0, 1.0])
    X = np.array([[1.0, 0.0], [0.0, 1.0]]).T
    assert_allclose(modal.mass_metric_cosines(X, M), np.eye(2), atol=1e-15)
    X = np.array([[1.0, 1.0], [1.0, -2.0]]).T  # x1ᵀ M x2 = 2 - 2 = 0
    assert_allclose(modal.mass_metric_cosines(X, M)[0, 1], 0.0, atol=1e-15)
    X = np.array([[1.0, 0.0], [1.0, 1.0]]).T  # cos = 2 / (√2 √3)
    assert_allclose(modal.mass_metric_cosines(X, M)[0, 1], 2 / np.sqrt(6), rtol=1e-14)
    with pytest.raises(ValueError, match="shapes"):
        modal.mass_metric_cosines(np.ones(3), M)
    with pytest.raises(ValueError, match="mass norm"):
        modal.mass_metric_cosines(np.zeros((2, 2)), M)


def test_bounce_period(sys):
    # plane 3's u3 is uncoupled: 2π ((m0* + σ0) / K(0))^½ is its modal period
    expected = 2 * np.pi * np.sqrt((sys.m0_star + sys.sigma(0)) / sys.K0)
    assert_allclose(sys.bounce_period(), expected, rtol=1e-14)
    assert_allclose(sys.bounce_period(), sys.modes(3).periods[1], rtol=1e-10)
    assert_allclose(sys.bounce_period(), 302.3, rtol=5e-4)  # s, Table 1's K(0) = 0.12 lb/ft
    k0 = sys.buoyancy_spring()
    assert_allclose(sys.bounce_period(k0), sys.replace(K0=k0).modes(3).periods[1], rtol=1e-10)
    assert_allclose(buoyancy.bounce_period(2.0, 8.0), 4 * np.pi, rtol=1e-15)
    with pytest.raises(ValueError, match="K0"):
        buoyancy.bounce_period(0.0, 1.0)


def test_helium_density(sys):
    # ideal gases at one p and T: ρ_He/ρ_air = M_He/M_air = 4.0026/28.9644
    assert_allclose(buoyancy.helium_density(sys.rho_a), 7.9e-6 * 4.0026 / 28.9644, rtol=1e-12)
    assert_allclose(buoyancy.helium_density(1.225), 0.1693, rtol=1e-3)  # kg/m³ at sea level
    with pytest.raises(ValueError, match="rho_a"):
        buoyancy.helium_density(-1.0)


def test_rigid_connector_frequency(sys):
    # two inertias on one spring; the torsional mode tends to it as k3 grows
    i_b = sys.I33_1 + sys.I33_star
    assert_allclose(sys.rigid_connector_frequency(),
                    np.sqrt(sys.k2 * (1 / i_b + 1 / sys.I33_3)), rtol=1e-14)
    assert_allclose(sys.rigid_connector_frequency(), 6.455, rtol=1e-3)  # rad/s for LACATE
    stiff = sys.replace(k3=1e9).modes(3).frequencies[-1]
    assert_allclose(stiff, sys.rigid_connector_frequency(), rtol=1e-6)
    assert_allclose(spin.rigid_connector_frequency(2.0, 1.0, 1.0), 2.0, rtol=1e-15)
    with pytest.raises(ValueError, match="i_platform"):
        spin.rigid_connector_frequency(1.0, 1.0, 0.0)


def test_pulse_spectra_match_quadrature():
    g = h.GustPulse(0.0, 0.005, 0.0, 2.0, 6.0, 3.0, 100.0)
    om = np.array([0.0, 0.1365, 0.7383, 3.0395])
    rate, vel = gusts.pulse_spectra(g, om)
    end = g.trise + g.width + g.tfall
    for k, w in enumerate(om):
        for fn, spec in ((g.rate, rate), (g.velocity, vel)):
            re = quad(lambda t: fn(t) * np.cos(w * t), 0, end, points=[2.0, 8.0], limit=200)[0]
            im = quad(lambda t: -fn(t) * np.sin(w * t), 0, end, points=[2.0, 8.0], limit=200)[0]
            assert_allclose(spec[k], re + 1j * im, rtol=1e-8, atol=1e-12)
    assert_allclose(vel[0], 0.005 * (1.0 + 6.0 + 1.5), rtol=1e-14)  # the pulse's area


# --- input domain of the free functions (property-based) ---------------------------------

from hypothesis import example, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from tbal.atmosphere import M_AIR, M_HELIUM  # noqa: E402

# physical magnitudes (|x| in [1e-30, 1e30]) plus zero, the non-finite values and negatives
_ANY = st.one_of(st.floats(-1e30, 1e30).filter(lambda x: x == 0 or abs(x) >= 1e-30),
                 st.sampled_from([np.nan, np.inf, -np.inf]))
_POS = st.floats(1e-6, 1e6)


def _positive(x):
    return bool(np.isfinite(x) and x > 0.0)


def _within(x, lo, hi):
    return bool(np.isfinite(x) and lo <= x <= hi)


@settings(max_examples=60, deadline=None)
@given(k0=_ANY, mass=_ANY)
@example(k0=2.0, mass=8.0)
@example(k0=0.0, mass=1.0)
@example(k0=1.0, mass=-np.inf)
def test_bounce_period_refuses_a_spring_or_mass_that_is_not_positive(k0, mass):
    # K(0) is checked first, then the mass; the refusal names the parameter.  Ranges
    # (tbal.highalt.limits): K(0) in [1e-30, 1e8] lb/ft, the mass in [1e-6, 1e8] slug
    if not _within(k0, 1e-30, 1e8):
        with pytest.raises(ValueError, match=r"^K0 must "):
            buoyancy.bounce_period(k0, mass)
    elif not _within(mass, 1e-6, 1e8):
        with pytest.raises(ValueError, match=r"^mass must "):
            buoyancy.bounce_period(k0, mass)
    else:
        period = buoyancy.bounce_period(k0, mass)
        # a mass on a spring: T = 2π (m / K)^½
        assert np.isfinite(period) and period > 0.0
        assert_allclose((period / (2.0 * np.pi)) ** 2 * k0 / mass, 1.0, rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(rho=_ANY)
@example(rho=1.225)
@example(rho=0.0)
def test_helium_density_refuses_an_air_density_that_is_not_positive(rho):
    if not _positive(rho):
        with pytest.raises(ValueError, match=r"^rho_a must "):
            buoyancy.helium_density(rho)
        return
    rho_he = buoyancy.helium_density(rho)
    # ideal gases at one pressure and temperature: densities in the ratio of molar masses
    assert 0.0 < rho_he < rho
    assert_allclose(rho_he / rho, M_HELIUM / M_AIR, rtol=1e-14)


@settings(max_examples=60, deadline=None)
@given(k2=_ANY, ib=_ANY, ip=_ANY)
@example(k2=2.0, ib=1.0, ip=1.0)
@example(k2=0.0, ib=1.0, ip=1.0)
@example(k2=-1.0, ib=1.0, ip=1.0)
@example(k2=1.0, ib=np.nan, ip=1.0)
@example(k2=1.0, ib=1.0, ip=0.0)
def test_rigid_connector_frequency_refuses_outside_its_domain(k2, ib, ip):
    # k(2) in [0, 1e12] lb·ft/rad (zero: no connector, no torsion), then I_b, then I_p,
    # both in [1e-12, 1e12] slug·ft² (the ranges of tbal.highalt.limits)
    if not _within(k2, 0.0, 1e12):
        match = r"^k2 must "
    elif not _within(ib, 1e-12, 1e12):
        match = r"^i_balloon must "
    elif not _within(ip, 1e-12, 1e12):
        match = r"^i_platform must "
    else:
        omega = spin.rigid_connector_frequency(k2, ib, ip)
        # two inertias on one spring, Ω² = k(2) (1/I_b + 1/I_p): stiffer than the balloon
        # turning against a fixed platform
        assert np.isfinite(omega) and omega >= 0.0
        assert_allclose(omega**2, k2 * (1.0 / ib + 1.0 / ip), rtol=1e-12)
        assert omega >= np.sqrt(k2 / ib) * (1.0 - 1e-15)
        return
    with pytest.raises(ValueError, match=match):
        spin.rigid_connector_frequency(k2, ib, ip)


@settings(max_examples=40, deadline=None)
@given(trise=_POS, width=st.floats(0, 1e3), tfall=_POS, omega=st.floats(0, 1e3))
def test_pulse_spectra_finite_and_bounded(trise, width, tfall, omega):
    g = h.GustPulse(0.0, 1.0, 0.0, trise, width, tfall, trise + width + tfall)
    rate, vel = gusts.pulse_spectra(g, omega)
    assert np.all(np.isfinite(rate)) and np.all(np.isfinite(vel))
    # |ŵ̇| ≤ ∫|ẇ| dt = 2 Δv, and |ŵ| ≤ the pulse's area
    area = trise / 2 + width + tfall / 2
    assert np.abs(rate[0]) <= 2.0 * (1 + 1e-12)
    assert np.abs(vel[0]) <= area * (1 + 1e-12)
    if omega * max(trise, width, tfall) < 1e-6:  # long-wave limit: the area
        assert_allclose(vel[0], area, rtol=1e-5)
