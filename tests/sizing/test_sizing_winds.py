"""Design winds of the sizing API: R1's profile by default, a site's own winds when given."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tbal import sizing, wind
from tbal.tethered import r1_geometry
from tbal.units import KNOT_FPS

H_FT, PAYLOAD_LB = 1000.0, 1000.0


@pytest.fixture(scope="module")
def default_and_site():
    base = sizing.size("bj", H_FT, PAYLOAD_LB, "nolaro")
    site = sizing.size("bj", H_FT, PAYLOAD_LB, "nolaro", survival_wind_kt=60.0)
    return base, site


def test_design_winds_default_is_r1_profile():
    w = wind.design_winds(H_FT)
    assert w.source == wind.R1_PROFILE and w.from_r1_profile and w.profile_scale == 1.0
    assert w.survival_kt == wind.survival_wind_knots(H_FT)
    assert w.operational_kt == wind.operational_wind_knots(H_FT)


def test_one_wind_given_gives_the_other_by_r1_ratio():
    s = wind.design_winds(H_FT, survival_wind_kt=52.0)
    assert s.source == "survival given"
    assert_allclose(s.operational_kt, 40.0, rtol=1e-12)
    o = wind.design_winds(H_FT, operational_wind_kt=40.0)
    assert o.source == "operational given"
    assert_allclose(o.survival_kt, 52.0, rtol=1e-12)
    both = wind.design_winds(H_FT, 30.0, 30.0)  # equal winds are allowed
    assert both.source == "given" and "given" in both.describe()
    assert_allclose(o.profile_scale, 40.0 / wind.operational_wind_knots(H_FT), rtol=1e-12)


def test_default_sizing_equals_r1_profile_given_explicitly(default_and_site):
    base, _ = default_and_site
    given = sizing.size("bj", H_FT, PAYLOAD_LB, "nolaro",
                        survival_wind_kt=float(wind.survival_wind_knots(H_FT)),
                        operational_wind_kt=float(wind.operational_wind_knots(H_FT)))
    assert base.winds.source == wind.R1_PROFILE and given.winds.source == "given"
    assert given.volume_ft3 == base.volume_ft3
    a, b = base.system.to_frame().iloc[0], given.system.to_frame().iloc[0]
    for col in a.index:
        if col in ("shape", "wind_source"):
            continue
        assert_allclose(float(b[col]), float(a[col]), rtol=1e-12, err_msg=col)


def test_a_60_kt_site_needs_a_stronger_tether_and_a_bigger_balloon(default_and_site):
    base, site = default_and_site
    assert site.winds.survival_kt == 60.0 and base.winds.survival_kt < 25.0
    assert site.system.tether.breaking_strength_lb > 5.0 * base.system.tether.breaking_strength_lb
    assert site.system.tension_survival_lb > base.system.tension_survival_lb
    assert site.volume_ft3 > base.volume_ft3
    assert site.extrapolated  # 60 kt is beyond R1 Table VI's airspeeds
    # the survival wind loads the tether: SF × T at the sized volume
    assert_allclose(site.system.required_breaking_strength_lb,
                    2.0 * site.system.tension_survival_lb, rtol=1e-12)


def test_system_uses_the_site_winds_for_loads_weights_and_cable():
    base = sizing.system("bj", 46_000.0, 5000.0, 1500.0, "nolaro")
    site = sizing.system("bj", 46_000.0, 5000.0, 1500.0, "nolaro", survival_wind_kt=50.0,
                         operational_wind_kt=38.0)
    assert site.winds.source == "given"
    assert_allclose(float(site.weights.wind_knots), 50.0, rtol=1e-12)
    # q ∝ V²: the loads grow faster than the wind
    assert float(site.survival.drag_lb) > (50.0 / base.winds.survival_kt) * float(base.survival.drag_lb)
    assert site.cable.downwind_ft > base.cable.downwind_ft
    frame = site.to_frame().iloc[0]
    assert frame["survival_wind_kt"] == 50.0 and frame["operational_wind_kt"] == 38.0
    assert frame["wind_source"] == "given"


def test_batch_systems_agree_with_one_system_at_site_winds():
    kw = dict(survival_wind_kt=45.0, operational_wind_kt=33.0)
    one = sizing.system("bj", 60_000.0, 10_000.0, 1000.0, "nolaro", **kw)
    many = sizing.systems("bj", [60_000.0], 10_000.0, [1000.0], "nolaro", **kw).iloc[0]
    assert_allclose(many["tension_survival_lb"], one.tension_survival_lb, rtol=1e-12)
    assert_allclose(many["tether_breaking_strength_lb"], one.tether.breaking_strength_lb, rtol=1e-12)
    assert_allclose(many["cable_length_ft"], one.cable.length_ft, rtol=1e-6)
    assert many["wind_source"] == "given" and many["survival_wind_kt"] == 45.0


def test_static_solution_tension_follows_the_survival_wind():
    v = [50_000.0, 100_000.0]
    base = sizing.static_solution("bj", 5000.0, 1000.0, "nolaro", v)
    site = sizing.static_solution("bj", 5000.0, 1000.0, "nolaro", v, survival_wind_kt=60.0)
    assert np.all(site.tension_survival_lb > base.tension_survival_lb)
    assert site.winds.survival_kt == 60.0 and base.winds.from_r1_profile


def test_built_system_hangs_in_the_site_operational_wind():
    summ = sizing.system("bj", 60_000.0, 10_000.0, 1000.0, "nolaro", operational_wind_kt=50.0)
    design = r1_geometry.r1_system_design(summ)
    # the profile is tabulated and interpolated linearly between its altitudes
    assert_allclose(design.wind(10_000.0), 50.0 * KNOT_FPS, rtol=1e-5)
    assert any(src[0] == "wind" and src[1] == "given" for src in design.input_sources)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf, 501.0, "abc", None])
@pytest.mark.parametrize("name", ["survival_wind_kt", "operational_wind_kt"])
def test_bad_winds_are_refused_naming_the_argument_and_range(name, bad):
    if bad is None:  # None is the default (R1's profile), not a bad value
        assert sizing.size("bj", H_FT, PAYLOAD_LB, "nolaro", **{name: bad}).winds.from_r1_profile
        return
    with pytest.raises(ValueError, match=rf"{name} must be a number of knots in \(0, 500\] kt"):
        sizing.size("bj", H_FT, PAYLOAD_LB, "nolaro", **{name: bad})
    with pytest.raises(ValueError, match=name):
        sizing.system("bj", 46_000.0, 5000.0, 1500.0, "nolaro", **{name: bad})


def test_survival_below_operational_is_refused_with_r1_ratio():
    for fn, args in ((sizing.size, ("bj", H_FT, PAYLOAD_LB, "nolaro")),
                     (sizing.system, ("bj", 46_000.0, 5000.0, 1500.0, "nolaro")),
                     (sizing.minimum_static_volume, ("bj", H_FT, PAYLOAD_LB, "nolaro"))):
        with pytest.raises(ValueError, match=r"survival_wind_kt = 20 kt is below "
                           r"operational_wind_kt = 30 kt.*survival = 1\.3 × operational"):
            fn(*args, survival_wind_kt=20.0, operational_wind_kt=30.0)


def test_no_solution_in_a_site_wind_names_the_wind():
    with pytest.raises(ValueError, match="no static solution.*in a 400 kt survival wind"):
        sizing.minimum_static_volume("bj", 20_000.0, 600.0, "amgal", survival_wind_kt=400.0)


@pytest.mark.parametrize("winds", [dict(survival_wind_kt=60.0), dict(operational_wind_kt=30.0),
                                   dict()])
def test_batch_volumes_use_the_site_winds_as_the_point_solve(winds):
    altitudes = np.array([500.0, 1000.0, 3000.0])
    sweep = sizing.minimum_static_volumes("bj", altitudes, PAYLOAD_LB, "nolaro", **winds)
    loop = [sizing.minimum_static_volume("bj", h, PAYLOAD_LB, "nolaro", **winds)
            for h in altitudes]
    assert sweep.solved.all()
    assert_allclose(sweep.volume_ft3, loop, rtol=0, atol=1.0)


def test_batch_volumes_grow_with_the_site_survival_wind():
    calm_site = sizing.minimum_static_volumes("bj", [1000.0], PAYLOAD_LB, "nolaro")
    windy_site = sizing.minimum_static_volumes("bj", [1000.0], PAYLOAD_LB, "nolaro",
                                               survival_wind_kt=60.0)
    assert windy_site.volume_ft3[0] > calm_site.volume_ft3[0] + 1_000.0
