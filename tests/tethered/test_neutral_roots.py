"""Neutral roots: calm air linearizes to zero drag damping, and a neutral root has no time to half."""

from __future__ import annotations

import warnings

import numpy as np
from numpy.testing import assert_allclose

from tbal.decks import loading
from tbal.tethered import lateral, longitudinal
from tbal.tethered.modes import NEUTRAL_ABS_1_S, NEUTRAL_REL, is_neutral, time_to_half


def test_is_neutral_uses_the_larger_of_the_two_tolerances():
    wn = np.array([0.0, 0.0, 1.0, 1.0, 1.0])
    real = np.array([0.5 * NEUTRAL_ABS_1_S, 2 * NEUTRAL_ABS_1_S, 0.5 * NEUTRAL_REL,
                     -0.5 * NEUTRAL_REL, 2 * NEUTRAL_REL])
    assert is_neutral(real, wn).tolist() == [True, False, True, True, False]


def test_time_to_half_is_nan_only_for_neutral_roots():
    t = time_to_half([-0.1, 0.1, 0.0, -1e-12], [1.0, 1.0, 1.0, 1.0])
    assert_allclose(t[:2], [np.log(2) / 0.1, -np.log(2) / 0.1], rtol=1e-14)
    assert np.isnan(t[2:]).all()


def test_calm_air_roots_are_neutral_without_warnings():
    system = loading.load("r3_run3", {"system.wind_scale": 0}).build()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        frames = [longitudinal(system).modes(), lateral(system).modes()]
    for m in frames:
        # drag quadratic in the relative velocity has no linear damping in calm air
        assert np.all(np.abs(m["real"]) <= 1e-12 * np.maximum(m["natural_frequency"], 1.0))
        assert m["time_to_half"].isna().all()


def test_windy_roots_keep_their_time_to_half():
    m = longitudinal(loading.load("r3_run3").build()).modes()
    assert m["time_to_half"].notna().all()
    assert_allclose(m["time_to_half"], np.log(2) / -m["real"], rtol=1e-12)
