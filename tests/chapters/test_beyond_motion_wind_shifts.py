"""The wind-shift part of "R1's systems in motion": its cases, its prose phrases, and that the
family's prose types no computed number."""

from pathlib import Path

import pytest
from numpy.testing import assert_allclose

import test_prose_numbers as scan
from tbal import wind
from tbal.chapters.beyond_motion import cases, prose


@pytest.fixture(scope="module")
def short_runs():
    return cases.wind_shift_responses(duration_s=10.0)


def test_one_system_per_shape_with_its_tether_rating(short_runs):
    df = cases.wind_shift_summary(short_runs)
    assert list(df.index.get_level_values(0).unique()) == list(cases.WIND_SHIFT_SYSTEMS)
    assert list(df.index.get_level_values(1).unique()) == list(cases.WIND_EVENTS)
    thick = df.loc[("GAC 1649 thick fins", "speed step")]
    assert thick["system"].startswith("gac1649_thick")      # a design of the book, said so
    assert df.loc[("BJ", "speed step"), "system"] == "bj_46k_nolaro"
    _, summ = cases.wind_shift_system("Vee")
    assert_allclose(df.loc[("Vee", "direction step"), "B.S. / SF (lb)"],
                    summ.tether.breaking_strength_lb / summ.safety_factor, rtol=1e-12)
    # a change along the wind keeps the runs symmetric
    assert (df.xs("speed step", level=1)["lateral excursion (ft)"] < 1e-6).all()


def test_the_speed_change_is_r1s_survival_over_operational_wind():
    ev = cases.wind_events(10_000.0, 30.0, 60.0)
    assert_allclose(ev["speed step"].factor,
                    wind.survival_wind_fps(10_000.0) / wind.operational_wind_fps(10_000.0), rtol=1e-12)
    assert ev["direction ramp"].breakpoints == (cases.EVENT_START_S, cases.EVENT_START_S + 60.0)


def test_an_unknown_shape_is_refused():
    with pytest.raises(ValueError, match="shape_label"):
        cases.wind_shift_system("Class C")


def test_phrases_follow_the_result():
    assert prose.systems_phrase(["gac1649_80k_nolaro", "gac1649_133k_amgal"],
                                ["gac1649_thin", "gac1649_thin"]) == "the two GAC 1649 systems"
    assert prose.systems_phrase([], []) == "none of the systems"
    assert prose.systems_phrase(["bj_46k_nolaro"], ["bj"]) == "the BJ system bj_46k_nolaro"
    assert prose.systems_phrase(["a", "b"], ["bj", "vee"]) == "the systems a and b"
    assert prose.rating_phrase(0.97).startswith("stays within")
    assert prose.rating_phrase(1.18).startswith("exceeds")
    assert [prose.runs_phrase(k, 8) for k in (8, 0, 3)] == ["all eight", "none of the eight",
                                                            "three of the eight"]
    with pytest.raises(ValueError, match="k must"):
        prose.runs_phrase(9, 8)
    with pytest.raises(ValueError, match="names and shapes"):
        prose.systems_phrase(["a"], [])
    with pytest.raises(ValueError, match="n must"):
        prose.count_word(-1)


def test_the_family_prose_types_no_computed_number():
    path = Path(prose.__file__)
    # the GAC model number names a shape ("GAC 1649"): a label, not a result
    typed = [(line, tok) for line, tok, before, _ in scan.typed_numbers(path)
             if not (scan._is_label(tok, before) or before.endswith("GAC "))]
    assert not typed, f"numbers typed in {path.name}: {typed}"
