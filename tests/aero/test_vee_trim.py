"""The Vee's trim beyond R1 Table VI: the moment-balance law with α∞ held at 0° above the table."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tbal import aero, atmosphere, sizing
from tbal.tethered import r1_geometry
from tbal.tethered.stability_map import stability_map

WINDS_KT = np.linspace(0.0, 150.0, 301)


@pytest.mark.parametrize("altitude_ft", [0.0, 5000.0, 10_000.0, 20_000.0])
def test_vee_trim_is_positive_and_bounded_from_calm_to_150_kt(altitude_ft):
    a = np.asarray(aero.trim_angle_deg("vee", altitude_ft, wind_knots=WINDS_KT))
    m = aero.trim_model("vee")
    assert np.all(np.isfinite(a))
    assert np.all(a > 0.0)
    lo, hi = aero.ALPHA_ENVELOPE_DEG
    assert np.all((a >= lo) & (a <= hi))
    assert a.max() <= m.alpha0_deg + 1e-9  # never above its calm-air trim
    # the trim falls with the wind everywhere (R1: the aft bungees stretch)
    assert np.all(np.diff(a) <= 1e-12)


def test_vee_trim_matches_table_vi_inside_and_is_continuous_at_its_edges():
    pts = aero.trim_points("vee")
    for r in pts.itertuples():
        assert_allclose(aero.trim_angle_deg("vee", r.altitude_ft, r.condition), r.alpha_deg,
                        atol=1e-12)
    m = aero.trim_model("vee")
    inside = np.linspace(m.ias_min_knots, m.ias_max_knots, 7)
    # at sea level the indicated airspeed is the wind
    assert_allclose(aero.trim_angle_deg("vee", 0.0, wind_knots=inside),
                    np.interp(inside, pts["ias_knots"], pts["alpha_deg"]), atol=1e-12)
    for edge, value in ((m.ias_min_knots, pts["alpha_deg"].iloc[0]),
                        (m.ias_max_knots, pts["alpha_deg"].iloc[-1])):
        near = aero.trim_angle_deg("vee", 0.0, wind_knots=[edge * (1 - 1e-9), edge * (1 + 1e-9)])
        assert_allclose(near, value, atol=1e-6)


def test_above_the_table_the_vee_follows_the_law_with_zero_high_speed_trim():
    m = aero.trim_model("vee")
    assert m.alpha_inf_bounded and m.alpha_inf_deg < 0.0  # the two trims alone fit α∞ < 0
    last = float(aero.trim_points("vee")["alpha_deg"].iloc[-1])
    v = np.array([50.0, 80.0, 150.0, 1000.0])
    expect = last * (m.ias_max_knots**2 + m.v_c_knots**2) / (v**2 + m.v_c_knots**2)
    assert_allclose(aero.trim_angle_deg("vee", 0.0, wind_knots=v), expect, rtol=1e-12)
    assert float(aero.trim_angle_deg("vee", 0.0, wind_knots=1e4)) < 0.05  # towards 0°, never below


def test_the_bj_trim_beyond_its_table_is_unchanged():
    m = aero.trim_model("bj")
    assert not m.alpha_inf_bounded
    last = float(aero.trim_points("bj")["alpha_deg"].iloc[-1])
    v = np.array([60.0, 100.0, 150.0])
    expect = m.model_deg(v) + last - m.model_deg(m.ias_max_knots)
    assert_allclose(aero.trim_angle_deg("bj", 0.0, wind_knots=v), expect, rtol=1e-12)


def test_results_using_the_vee_law_say_they_are_extrapolated():
    notes = aero.extrapolation_notes("vee", 0.0, wind_knots=80.0)
    assert any("trim angle extrapolated" in n and "held at 0°" in n for n in notes)
    assert not any("held at 0°" in n for n in aero.extrapolation_notes("bj", 0.0, wind_knots=80.0))
    below = aero.extrapolation_notes("vee", 0.0, wind_knots=20.0)
    assert any("trim angle extrapolated" in n for n in below)
    assert not any("held at 0°" in n for n in below)
    site = sizing.size("vee", 5000.0, 1000.0, "nolaro", survival_wind_kt=80.0)
    assert site.extrapolated and float(site.system.survival.alpha_deg) > 0.0


def test_the_rigid_vee_built_from_its_geometry_trims_higher_in_a_stronger_wind():
    # why the built balloon is not used for the Vee's trim (trim.py notes): R1's trims fall
    # with the wind because its aft suspension stretches, which a rigid-body balance lacks
    built = r1_geometry.r1_from_geometry("r1_vee_80k_nolaro")
    pts = stability_map(built.system, winds_kt=[40.0, 55.0]).points
    ias = [float(atmosphere.indicated_airspeed(p.wind_at_balloon_kt, p.altitude_ft)) for p in pts]
    assert ias[0] < aero.trim_model("vee").ias_max_knots < ias[1]  # across the table's top
    assert pts[1].theta_deg > pts[0].theta_deg
    table = aero.trim_angle_deg("vee", 0.0, wind_knots=ias)
    assert table[1] < table[0]
