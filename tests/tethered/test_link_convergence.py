"""How many tether links a system needs (tbal.tethered.link_count): limits a reader can check —
roots converge as links are added, the calm-air pendulum at every link count, R1's rule,
refusals."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from tbal.tethered import flight_test_system
from tbal.tethered.link_count import MAX_LINK_COUNT, LinkCount, links_needed
from tbal.tethered.r1_geometry import (R1_LINK_TURN_DEG, R1_MIN_LINKS, r1_from_geometry,
                                       r1_link_count)


@pytest.fixture(scope="module")
def bj():
    return r1_from_geometry("r1_bj_46k_nolaro").system


def _error(r: LinkCount, motion: str) -> np.ndarray:
    """|ω_N / ω_finest − 1| of the lowest oscillatory mode."""
    w = r.frequency_rad_s[motion][:, 0]
    return np.abs(w / w[-1] - 1.0)[:-1]


def test_r1_roots_converge_as_links_are_added(bj):
    r = links_needed(bj, 1.0, (3, 6, 12, 24))
    # the difference to the finest chain falls with every doubling of the links
    assert np.all(np.diff(r.deviation) < 0)
    for motion in ("longitudinal", "lateral"):
        assert np.all(np.diff(_error(r, motion)) < 0)
    # the lateral divergence (a growing real root) converges too
    top = r.max_real_1_s["lateral"]
    assert top[-1] > 0
    assert np.all(np.diff(np.abs(top[:-1] / top[-1] - 1.0)) < 0)
    # three links (the R3 count) are not enough for this 5,700 ft tether; the equilibrium is
    assert r.deviation[0] > 1.0
    assert_allclose(r.altitude_ft, r.altitude_ft[-1], rtol=0.01)
    assert_allclose(r.top_tension_lb, r.top_tension_lb[-1], rtol=0.01)
    assert r.links_needed in r.counts[1:]


def test_r3_balloon_roots_converge_as_links_are_added():
    s = flight_test_system(3)
    # the balloon's swing and the first tether mode (R3's third longitudinal mode)
    r = links_needed(s, 1.0, (2, 4, 8, 16), n_modes=3)
    for motion in ("longitudinal", "lateral"):
        w = r.frequency_rad_s[motion][:, 2]
        assert np.all(np.diff(np.abs(w / w[-1] - 1.0)[:-1]) < 0)
    assert np.all(np.diff(r.deviation) < 0)
    # R3's three links resolve the lowest mode of each motion of its 1,079 ft tether
    low = links_needed(s, 1.0, (1, 2, 3, 8, 16))
    assert low.deviation[low.counts.index(3)] <= 1.0 and low.resolved


def test_a_stable_motions_least_damped_root_is_the_highest_link_mode(bj):
    # recorded, not compared: its frequency rises with the links and its damping falls
    r = links_needed(bj, 1.0, (3, 6, 12, 24))
    w = r.least_damped_frequency_rad_s["longitudinal"]
    z = r.least_damped_ratio["longitudinal"]
    assert np.all(np.diff(w) > 0) and np.all(np.diff(z) < 0)
    assert r.max_real_1_s["longitudinal"][-1] < 0


def test_calm_air_lowest_mode_is_the_pendulum_of_net_lift_at_every_link_count(bj):
    """A weightless tether in calm air: ω = √(F / (m L)), F the net lift at C, for any N."""
    s = replace(bj, tether_weight_lb_per_ft=1e-6)
    r = links_needed(s, 0.0, (1, 3, 8, 16))
    m = s.mass_slug + s.payload_slug + s.added_mass_axial_slug
    assert_allclose(r.top_tension_lb, s.free_lift_lb + s.tether_weight_lb, rtol=1e-9)
    pendulum = np.sqrt(r.top_tension_lb / (m * s.tether_length_ft))
    assert_allclose(r.frequency_rad_s["longitudinal"][:, 0], pendulum, rtol=0.01)
    assert_allclose(r.downwind_ft, 0.0, atol=1e-6)          # C stands above the anchor


def test_calm_air_heavy_tether_converges_between_its_end_tension_pendulums(bj):
    r = links_needed(bj, 0.0, (2, 4, 8, 16))
    assert np.all(np.diff(_error(r, "longitudinal")) < 0)
    m = bj.mass_slug + bj.payload_slug + bj.added_mass_axial_slug
    w = r.frequency_rad_s["longitudinal"][:, 0]
    bottom = bj.free_lift_lb                  # calm: the anchor holds the free lift
    top = bottom + bj.tether_weight_lb
    assert_allclose(r.top_tension_lb, top, rtol=1e-6)
    assert np.all((np.sqrt(bottom / (m * bj.tether_length_ft)) < w)
                  & (w < np.sqrt(top / (m * bj.tether_length_ft))))


def test_to_frame_has_one_row_per_count(bj):
    r = links_needed(bj, 1.0, (3, 6, 12), n_modes=2)
    df = r.to_frame()
    assert isinstance(df, pd.DataFrame) and list(df.index) == [3, 6, 12]
    assert {"link_length_ft", "lon 2 wn", "lat 1 zeta", "lat max real", "deviation"} <= set(df)
    assert_allclose(df["link_length_ft"] * df.index, bj.tether_length_ft, rtol=1e-12)
    assert df["deviation"].iloc[-1] == 0.0


def test_r1_rule_is_within_tolerance_where_the_earlier_rule_was_not(bj):
    assert bj.n_links == 12
    r = links_needed(bj, 1.0, (3, 8, 12, 24))
    assert r.deviation[r.counts.index(12)] <= 1.0
    assert r.deviation[r.counts.index(3)] > 1.0           # one link per 2,500 ft, at least 3


@pytest.mark.parametrize("turn_deg, links", [(0.0, R1_MIN_LINKS), (10.0, R1_MIN_LINKS),
                                              (37.0, 25), (54.5, 37)])
def test_r1_link_count_rule(turn_deg, links):
    class Cable:
        profile = pd.DataFrame({"phi_deg": [165.0, 150.0, 165.0 - turn_deg]})

    rule = max(R1_MIN_LINKS, int(np.ceil(turn_deg / R1_LINK_TURN_DEG)))
    assert r1_link_count(Cable()) == links == rule


@pytest.mark.parametrize("kwargs, match", [
    ({"wind_factor": -1.0}, "wind_factor"),
    ({"wind_factor": float("nan")}, "wind_factor"),
    ({"counts": (3, 6)}, "counts"),
    ({"counts": (3, 3, 6)}, "counts"),
    ({"counts": (0, 1, 2)}, "counts"),
    ({"counts": (3, 6, MAX_LINK_COUNT + 1)}, "counts"),
    ({"counts": (3.0, 6, 12)}, "counts"),
    ({"counts": "3,6,12"}, "counts"),
    ({"n_modes": 0}, "n_modes"),
    ({"n_modes": 6}, "n_modes"),
    ({"n_modes": True}, "n_modes"),
    ({"frequency_rtol": 0.0}, "frequency_rtol"),
    ({"damping_atol": 1.5}, "damping_atol"),
    ({"equilibrium_rtol": float("inf")}, "equilibrium_rtol"),
])
def test_bad_input_is_refused_naming_the_parameter(bj, kwargs, match):
    with pytest.raises(ValueError, match=match):
        links_needed(bj, **kwargs)


def test_a_weightless_tether_is_refused_naming_its_weight(bj):
    with pytest.raises(ValueError, match="tether_weight_lb_per_ft > 0"):
        links_needed(replace(bj, tether_weight_lb_per_ft=0.0), 0.0, (1, 2, 3))


def test_a_system_is_required():
    with pytest.raises(ValueError, match="system must be a tbal.tethered.TetheredBalloon"):
        links_needed("r1_bj_46k_nolaro")


def test_no_equilibrium_in_calm_air_is_refused_with_its_reason():
    s = r1_from_geometry("r1_bj_500k_nolaro").system      # negative free lift
    with pytest.raises(ValueError, match=r"no equilibrium with 3 links at wind_factor 0: .*short"):
        links_needed(s, 0.0, (3, 4, 5))
