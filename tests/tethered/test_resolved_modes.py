"""Resolved modes of an N-link tether (tbal.tethered.resolved_modes) and the map's reported
mode: it converges as links are added, unlike the least-damped root of all; the verdict still
takes every root."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from tbal.tethered import resolved_modes as rm
from tbal.tethered import stability_map as sm
from tbal.tethered.equilibrium import equilibrium
from tbal.tethered.linear import lateral, longitudinal
from tbal.tethered.r1_geometry import r1_from_geometry, r1_system_names


@pytest.fixture(scope="module")
def bj():
    return r1_from_geometry("r1_bj_46k_nolaro").system


def _operational(system, n_links):
    s = system.with_(n_links=n_links)
    e = equilibrium(s)
    return s, e


def test_reported_longitudinal_mode_converges_with_the_links_unlike_the_least_damped_root(bj):
    n = bj.n_links
    v, raw = {}, {}
    for k in (n, 2 * n):
        s, e = _operational(bj, k)
        model = longitudinal(s, e)
        v[k] = sm.motion_verdict(model)
        raw[k] = float(model.first_modes()["damping_ratio"].min())
    # the reported mode: frequency within 1 %, damping ratio within 0.01
    assert_allclose(v[2 * n].natural_frequency_rad_s, v[n].natural_frequency_rad_s, rtol=0.01)
    assert_allclose(v[2 * n].damping_ratio, v[n].damping_ratio, atol=0.01)
    assert v[n].resolved and v[2 * n].resolved
    # the least-damped root of all is the top link mode: its ζ falls by more than half
    assert raw[2 * n] < 0.5 * raw[n]
    assert raw[n] < 0.1 * v[n].damping_ratio
    # doubling the links adds unresolved roots, not reported ones
    assert v[2 * n].excluded_roots > v[n].excluded_roots > 0


def test_verdict_still_takes_every_root(bj):
    for k in (bj.n_links, 2 * bj.n_links):
        s, e = _operational(bj, k)
        for linear in (longitudinal, lateral):
            model = linear(s, e)
            top = float(np.linalg.eigvals(model.a_matrix).real.max())
            v = sm.motion_verdict(model)
            assert_allclose(v.max_real_1_s, top, rtol=1e-9, atol=1e-12)
            assert v.stable == (top <= sm.NEUTRAL_1_S)
    # R1's BJ system: stable in pitch and surge, laterally divergent at its operational wind
    s, e = _operational(bj, bj.n_links)
    assert sm.motion_verdict(longitudinal(s, e)).stable
    lat = sm.motion_verdict(lateral(s, e))
    assert not lat.stable and lat.damping_ratio == -1.0


class _Model:
    """A linear model reduced to its modes table (what motion_verdict reads)."""

    def __init__(self, roots):
        p = np.asarray(roots, complex)
        wn = np.abs(p)
        self._df = pd.DataFrame({"real": p.real, "imag": p.imag, "natural_frequency": wn,
                                 "damped_frequency": np.abs(p.imag),
                                 "damping_ratio": -p.real / wn,
                                 "time_to_half": np.log(2.0) / -p.real,
                                 "label": [f"root {i}" for i in range(p.size)]})

    def first_modes(self):
        return self._df.copy()


def test_an_unresolved_growing_root_makes_the_motion_unstable_but_is_not_reported():
    roots = [-0.05 + 0.5j, -0.3 + 1.0j, -0.4 + 1.5j, -0.2 + 4.0j, 0.01 + 20.0j]
    v = sm.motion_verdict(_Model(roots))
    assert not v.stable and v.max_real_1_s == pytest.approx(0.01)
    # reported: the least-damped of the three low modes (the 20 rad/s root is unresolved)
    assert v.natural_frequency_rad_s == pytest.approx(abs(roots[0]))
    assert v.excluded_roots == 2 and v.resolved


def test_resolved_is_a_fraction_of_the_highest_root():
    w = np.array([0.1, 1.0, 2.5, 2.6, 10.0])
    assert list(rm.resolved(w)) == [True, True, True, False, False]
    # a uniform chain of N masses: mode k at ω_max sin(kπ/2N), continuous string ω_max kπ/2N
    n = 40
    x = np.arange(1, n + 1) * np.pi / (2 * n)
    ok = rm.resolved(np.sin(x))
    assert np.all(1.0 - np.sin(x[ok]) / x[ok] < 0.011)       # resolved: within 1.1 %
    assert np.all(1.0 - np.sin(x[~ok]) / x[~ok] > 0.010)


def test_low_band_holds_the_lowest_oscillatory_modes_and_real_roots_below_them():
    w = np.array([0.01, 0.1, 0.5, 0.7, 0.9, 2.0, 3.0])
    osc = np.array([False, True, False, True, True, True, True])
    assert list(rm.low_band(w, osc)) == [True, True, True, True, True, False, False]
    assert rm.low_band(w[:4], osc[:4]).all()                  # fewer than LOW_MODES
    mask, ok = rm.reported_roots(w, osc)
    assert ok and list(mask) == [True, True, True, True, False, False, False]


def test_too_few_links_report_the_band_unresolved():
    w = np.array([1.0, 1.1, 1.2, 1.3])
    mask, ok = rm.reported_roots(w, np.ones(4, bool))
    assert not ok and list(mask) == [True, True, True, False]


@pytest.mark.parametrize("call, match", [
    (lambda: rm.resolved([-1.0, 2.0]), "natural_frequency"),
    (lambda: rm.resolved([np.nan]), "natural_frequency"),
    (lambda: rm.resolved([]), "natural_frequency"),
    (lambda: rm.low_band([1.0, 2.0], [True]), "oscillatory"),
])
def test_bad_input_is_refused_by_name(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_link_count_study_records_the_maps_reported_mode(bj):
    from tbal.tethered.link_count import links_needed

    r = links_needed(bj, 1.0, (6, 12, 24))
    s, e = _operational(bj, 12)
    v = sm.motion_verdict(longitudinal(s, e))
    i = r.counts.index(12)
    assert_allclose(r.reported_frequency_rad_s["longitudinal"][i], v.natural_frequency_rad_s,
                    rtol=1e-9)
    assert_allclose(r.reported_ratio["longitudinal"][i], v.damping_ratio, rtol=1e-9)
    # it converges where the least-damped root of all does not
    assert_allclose(r.reported_ratio["longitudinal"][1:], v.damping_ratio, atol=0.01)
    z = r.least_damped_ratio["longitudinal"]
    assert np.all(np.diff(z) < 0) and z[-1] < 0.5 * z[1]
    assert {"lon reported wn", "lat reported zeta"} <= set(r.to_frame())


def test_the_fraction_is_strict_for_r3s_three_links():
    """R3's balloon: its roll mode is left out on three links, counted on six, unchanged."""
    from tbal.chapters.r3_flighttest import runs

    s0 = runs.system(3, program_wind=True)
    roll = {}
    for n in (3, 6):
        s, e = _operational(s0, n)
        fm = lateral(s, e).first_modes()
        i = fm.index[fm["label"].str.startswith("balloon roll")][0]
        mask, _ = rm.reported_roots(fm["natural_frequency"].to_numpy(),
                                    (fm["imag"] > 0).to_numpy())
        roll[n] = (float(fm.loc[i, "natural_frequency"]), float(fm.loc[i, "damping_ratio"]),
                   bool(mask[i]))
    assert not roll[3][2] and roll[6][2]
    assert_allclose(roll[3][:2], roll[6][:2], rtol=0.01)


@pytest.mark.parametrize("name", r1_system_names())
def test_r1_chains_resolve_their_whole_low_band(name):
    system = r1_from_geometry(name).system
    s, e = _operational(system, system.n_links)
    for linear in (longitudinal, lateral):
        fm = linear(s, e).first_modes()
        w, osc = fm["natural_frequency"].to_numpy(), (fm["imag"] > 0).to_numpy()
        mask, ok = rm.reported_roots(w, osc)
        assert ok and np.array_equal(mask, rm.low_band(w, osc))
