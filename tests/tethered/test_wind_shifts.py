"""Wind changes of the whole profile (tbal.tethered.wind_shifts), the model's response to them
(tbal.tethered.wind_response) and their use by the equations of motion and the integrator."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from tbal.tethered import flight_test_system
from tbal.tethered.equations import evaluate, generalized_accelerations, state_derivative
from tbal.tethered.gusts import Gust
from tbal.tethered.integrator import simulate
from tbal.tethered.r1_geometry import r1_from_geometry
from tbal.tethered.wind_response import wind_response
from tbal.tethered.wind_shifts import WindChanges, WindDirectionShift, WindSpeedRamp, WindSpeedStep


@pytest.fixture(scope="module")
def run3():
    return flight_test_system(3)


@pytest.fixture(scope="module")
def bj46():
    return r1_from_geometry("r1_bj_46k_nolaro").system


# --- the wind callables -------------------------------------------------------------------


def test_speed_step_switches_at_its_start():
    f = WindSpeedStep(1.3, start_s=2.0)
    assert_allclose(f(1.999), [1.0, 0.0, 0.0])
    assert_allclose(f(2.0), [1.3, 0.0, 0.0])
    assert f.breakpoints == (2.0,)
    assert_allclose(WindSpeedStep.from_speeds(40.0, 52.0).factor, 1.3, rtol=1e-15)


def test_speed_ramp_is_linear_between_its_ends():
    f = WindSpeedRamp(1.5, ramp_s=10.0, start_s=5.0)
    assert_allclose([f(4.0)[0], f(5.0)[0], f(7.5)[0], f(15.0)[0], f(99.0)[0]],
                    [1.0, 1.0, 1.125, 1.5, 1.5], rtol=1e-15)
    assert f.breakpoints == (5.0, 15.0)
    g = WindSpeedRamp.from_speeds(20.0, 30.0, ramp_s=4.0)
    assert_allclose((g.to_factor, g.ramp_s, g.start_s), (1.5, 4.0, 0.0))


def test_direction_shift_veers_the_wind_toward_minus_y():
    step = WindDirectionShift(30.0, start_s=1.0)
    assert_allclose(step(0.5), [1.0, 0.0, 0.0])
    assert_allclose(step(1.0), [np.cos(np.radians(30)), -0.5, 0.0], rtol=1e-12)
    assert step.breakpoints == (1.0,)
    ramp = WindDirectionShift(-40.0, start_s=0.0, ramp_s=8.0)
    assert_allclose(ramp.turn_rad(4.0), np.radians(-20.0), rtol=1e-12)
    assert_allclose(np.linalg.norm(ramp(4.0)), 1.0, rtol=1e-12)   # a turn keeps the speed
    assert ramp.breakpoints == (0.0, 8.0)


def test_changes_combine_speed_by_product_and_turn_by_sum():
    both = WindChanges((WindSpeedStep(2.0, 1.0), WindDirectionShift(90.0, 3.0),
                        WindSpeedRamp(1.5, ramp_s=2.0, start_s=3.0)))
    assert both.breakpoints == (1.0, 3.0, 5.0)
    assert_allclose(both(2.0), [2.0, 0.0, 0.0])
    assert_allclose(both(6.0), [0.0, -3.0, 0.0], atol=1e-12)


@pytest.mark.parametrize("make, name", [
    (lambda: WindSpeedStep(0.0), "factor"),
    (lambda: WindSpeedStep(-1.0), "factor"),
    (lambda: WindSpeedStep(np.nan), "factor"),
    (lambda: WindSpeedStep(11.0), "factor"),
    (lambda: WindSpeedStep(1.3, start_s=-1.0), "start_s"),
    (lambda: WindSpeedStep.from_speeds(0.0, 10.0), "from_fps"),
    (lambda: WindSpeedStep.from_speeds(10.0, -5.0), "to_fps"),
    (lambda: WindSpeedRamp(1.3, ramp_s=0.0), "ramp_s"),
    (lambda: WindSpeedRamp(1.3, ramp_s=10.0, from_factor=0.0), "from_factor"),
    (lambda: WindSpeedRamp("x", ramp_s=10.0), "to_factor"),
    (lambda: WindDirectionShift(200.0), "turn_deg"),
    (lambda: WindDirectionShift(30.0, ramp_s=-2.0), "ramp_s"),
    (lambda: WindDirectionShift(30.0, start_s=np.inf), "start_s"),
    (lambda: WindChanges(()), "changes"),
    (lambda: WindChanges((Gust(1.0),)), "changes"),
])
def test_bad_wind_changes_are_refused_by_name(make, name):
    with pytest.raises(ValueError, match=name):
        make()


# --- the equations: a change of the whole profile -----------------------------------------


def _moving_state(system, seed=3):
    rng = np.random.default_rng(seed)
    q0 = np.asarray(system.equilibrium().q, float)
    return q0 + rng.normal(0.0, 0.02, q0.size), rng.normal(0.0, 0.01, q0.size)


def test_a_speed_factor_is_the_profile_scaled(run3):
    q, qd = _moving_state(run3)
    scaled = run3.with_(wind=run3.wind.scaled(1.3))
    assert_allclose(generalized_accelerations(run3, q, qd, 2.0, wind_change=WindSpeedStep(1.3)),
                    generalized_accelerations(scaled, q, qd, 2.0), rtol=1e-12, atol=1e-14)
    y = np.concatenate([q, qd])
    assert_allclose(state_derivative(run3, 0.0, y, wind_change=WindSpeedStep(1.0)),
                    state_derivative(run3, 0.0, y), rtol=1e-13, atol=1e-15)


def _rotated(system, q, chi):
    """q of the same configuration turned clockwise (seen from above) by chi about the anchor."""
    n = system.n_links
    g, s = q[:n], q[n:2 * n]
    e = np.stack([np.cos(g) * np.cos(s), np.sin(s), np.sin(g) * np.cos(s)])
    ex = np.cos(chi) * e[0] + np.sin(chi) * e[1]
    ey = -np.sin(chi) * e[0] + np.cos(chi) * e[1]
    out = q.copy()
    out[:n] = np.arctan2(e[2], ex)
    out[n:2 * n] = np.arcsin(ey)
    out[2 * n + 1] += chi
    return out


def test_a_turned_wind_on_a_turned_balloon_gives_the_same_loads(run3):
    # turning the wind and the whole configuration together changes no load: the turn is a
    # rotation of the whole profile, not a uniform side gust (static state: rates zero)
    q, _ = _moving_state(run3)
    still = np.zeros_like(q)
    chi = np.radians(25.0)
    a = evaluate(run3, q, still)
    b = evaluate(run3, _rotated(run3, q, chi), still, wind_change=WindDirectionShift(25.0))
    assert_allclose(b.tension_lb, a.tension_lb, rtol=1e-10)
    assert_allclose([b.alpha_rad, b.beta_rad, b.airspeed_fps],
                    [a.alpha_rad, a.beta_rad, a.airspeed_fps], rtol=1e-10, atol=1e-12)
    assert_allclose(b.aero_moment_ftlb, a.aero_moment_ftlb, rtol=1e-9, atol=1e-6)


# --- short simulations --------------------------------------------------------------------


def test_a_zero_change_keeps_the_equilibrium(run3):
    r = wind_response(run3, WindDirectionShift(0.0, start_s=1.0), 20.0, output_step_s=2.0)
    s = r.summary()
    assert_allclose([s["downwind_max_ft"], s["lateral_max_ft"], s["altitude_loss_ft"],
                     s["yaw_from_wind_max_deg"], s["pitch_change_max_deg"]], 0.0, atol=1e-6)
    assert_allclose(r.anchor_tension_lb, r.initial_anchor_tension_lb, rtol=1e-7)
    assert not r.diverged and np.isnan(r.time_to_yaw_limit_s)


def test_a_step_up_in_wind_blows_the_balloon_downwind_and_raises_the_tension(bj46):
    r = wind_response(bj46, WindSpeedStep(1.3, start_s=1.0), 60.0, breaking_strength_lb=4000.0,
                      safety_factor=2.0, output_step_s=2.0)
    s = r.summary()
    assert s["downwind_max_ft"] > 10.0
    assert s["anchor_tension_peak_lb"] > 1.2 * s["anchor_tension_initial_lb"]
    # the new equilibrium: a stronger wind pulls harder
    assert r.final_anchor_tension_lb > 1.2 * r.initial_anchor_tension_lb
    assert_allclose(s["allowable_tension_lb"], 2000.0)
    assert_allclose(s["tension_over_allowable"], r.peak_tension_lb / 2000.0)
    # a change along the wind keeps the motion symmetric: no yaw, no lateral excursion
    assert s["lateral_max_ft"] < 1e-6 and s["yaw_from_wind_max_deg"] < 1e-6


def test_a_turn_moves_a_stable_balloon_toward_the_new_downwind_side(run3):
    # R3's run 3 balloon is laterally stable: a veer of the wind (toward -Y) carries C to -Y
    # and yaws the nose right, toward the new wind, without reaching the yaw limit
    r = wind_response(run3, WindDirectionShift(10.0, start_s=1.0, ramp_s=5.0), 60.0,
                      output_step_s=2.0, yaw_limit_deg=45.0)
    assert r.lateral_ft[-1] < -5.0
    assert r.simulation.coordinate("psi")[-1] > 0.0
    assert not r.diverged


def test_the_yaw_limit_is_taken_from_the_turned_wind(run3, bj46):
    # a step turn of 30 deg leaves the stable balloon 30 deg off the new wind, beyond a 20 deg
    # limit: only an outward passage stops the run, and this balloon turns toward the wind
    sim = simulate(run3, 20.0, wind_change=WindDirectionShift(30.0, start_s=1.0), max_yaw_deg=20.0,
                   output_step_s=1.0)
    assert sim.stopped_s is None
    # R1's BJ 46k built from its geometry diverges in yaw (its lateral roots are unstable)
    r = wind_response(bj46, WindDirectionShift(30.0, start_s=1.0), 60.0, yaw_limit_deg=60.0,
                      output_step_s=1.0)
    assert r.diverged and 0.0 < r.time_to_yaw_limit_s < 59.0
    assert r.t_s[-1] <= r.simulation.stopped_s


@pytest.mark.parametrize("kwargs, name", [
    (dict(breaking_strength_lb=4000.0), "safety_factor"),
    (dict(safety_factor=2.0), "breaking_strength_lb"),
    (dict(breaking_strength_lb=-1.0, safety_factor=2.0), "breaking_strength_lb"),
    (dict(breaking_strength_lb=4000.0, safety_factor=0.5), "safety_factor"),
    (dict(yaw_limit_deg=0.0), "yaw_limit_deg"),
    (dict(yaw_limit_deg=270.0), "yaw_limit_deg"),
])
def test_bad_response_inputs_are_refused_by_name(run3, kwargs, name):
    with pytest.raises(ValueError, match=name):
        wind_response(run3, WindSpeedStep(1.1), 5.0, **kwargs)


def test_a_wind_change_must_be_callable(run3):
    with pytest.raises(ValueError, match="wind_change"):
        wind_response(run3, 1.3, 5.0)
    with pytest.raises(ValueError, match="wind_change"):
        simulate(run3, 5.0, wind_change=(1.3, 0.0, 0.0))


# --- the input domain ---------------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(factor=st.floats(-5.0, 15.0) | st.just(float("nan")), turn=st.floats(-400.0, 400.0),
       start=st.floats(-10.0, 100.0), ramp=st.floats(-5.0, 50.0), t=st.floats(-10.0, 200.0))
def test_a_change_is_finite_in_range_and_refused_outside_only_by_value_error(factor, turn, start,
                                                                              ramp, t):
    try:
        change = WindChanges((WindSpeedRamp(factor, ramp, start), WindDirectionShift(turn, start, ramp)))
    except ValueError:
        assert not (0.0 < factor <= 10.0 and -180.0 <= turn <= 180.0 and start >= 0.0 and ramp > 0.0)
        return
    f = change(t)
    assert np.isfinite(f).all() and f[2] == 0.0
    s = change.speed_factor(t)
    assert min(1.0, factor) - 1e-12 <= s <= max(1.0, factor) + 1e-12
    assert_allclose(np.hypot(f[0], f[1]), s, rtol=1e-12)
    assert abs(change.turn_rad(t)) <= abs(np.radians(turn)) + 1e-12
