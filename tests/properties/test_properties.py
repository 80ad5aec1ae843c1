"""Property-based tests (hypothesis) over the documented input domains.

Over each domain: no NaN or infinity in the results, no exception other than
``ValueError``, bounded time (hypothesis deadlines); and physical invariants:
density and pressure fall with altitude, a deck's answer does not depend on
the units its inputs are written in, a longer R3 tether lowers the pendulum
frequency, R4's frequencies scale as they must with the gravity.  The file is
kept small (few examples each) so it runs in well under half a minute.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from tbal import atmosphere, highalt, tethered
from tbal.decks import loading as cases
from tbal.highalt.limits import SYSTEM_LIMITS
from tbal.units import FT_M

FAST = settings(max_examples=25, deadline=2000, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=8, deadline=5000, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow])

ALTITUDE = st.floats(atmosphere.MIN_ALTITUDE_FT, atmosphere.MAX_ALTITUDE_FT,
                     allow_nan=False, allow_infinity=False)
PURITY = st.floats(1e-3, 1.0, allow_nan=False)
ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True)


# ----------------------------------------------------------------------------- atmosphere


@FAST
@given(h=ALTITUDE, purity=PURITY)
def test_atmosphere_is_finite_and_positive_over_its_domain(h, purity):
    for f in (atmosphere.temperature, atmosphere.pressure, atmosphere.density,
              atmosphere.density_ratio, atmosphere.viscosity):
        value = f(h)
        assert np.isfinite(value) and value > 0
    assert np.isfinite(atmosphere.helium_unit_lift(h, purity))
    assert np.isfinite(atmosphere.gas_density(h, purity)) and atmosphere.gas_density(h, purity) > 0


@FAST
@given(a=ALTITUDE, b=ALTITUDE)
def test_density_and_pressure_fall_with_altitude(a, b):
    lo, hi = min(a, b), max(a, b)
    if hi - lo < 1.0:
        return
    assert atmosphere.pressure(hi) < atmosphere.pressure(lo)
    assert atmosphere.density(hi) < atmosphere.density(lo)


@FAST
@given(h=ANY_FLOAT, purity=ANY_FLOAT)
def test_atmosphere_refuses_outside_its_domain_naming_the_input(h, purity):
    # the purity is checked first, in (0, 1]; then the altitude, inside the 1962 model
    if not (np.isfinite(purity) and 0.0 < purity <= 1.0):
        with pytest.raises(ValueError, match=r"^purity must (lie in|be finite)"):
            atmosphere.helium_unit_lift(h, purity)
    elif not (np.isfinite(h) and atmosphere.MIN_ALTITUDE_FT <= h <= atmosphere.MAX_ALTITUDE_FT):
        with pytest.raises(ValueError, match=r"^altitude_ft must (lie in|be finite)"):
            atmosphere.helium_unit_lift(h, purity)
    else:
        value = atmosphere.helium_unit_lift(h, purity)
        # impure helium lifts less than pure helium, and never pulls down
        assert np.isfinite(value) and 0.0 <= value <= atmosphere.helium_unit_lift(h, 1.0)


# ----------------------------------------------------------------------------- decks and units


def _r4_deck(**fields: object) -> cases.Case:
    text = cases.bundled_path("r4_lacate").read_text(encoding="utf-8")
    return cases.loads(text, "r4_lacate.toml") if not fields else cases.load(
        "r4_lacate", {f"system.{k}": v for k, v in fields.items()})


@FAST
@given(r1_ft=st.floats(50.0, 500.0), r2_ft=st.floats(10.0, 200.0))
def test_a_deck_in_metres_gives_the_answer_in_feet(r1_ft, r2_ft):
    in_ft = _r4_deck(r1=r1_ft, r2=f'"{r2_ft!r} ft"')
    in_m = _r4_deck(r1=f'"{r1_ft * FT_M!r} m"', r2=f'"{r2_ft * FT_M * 100.0!r} cm"')
    assert_allclose(in_m.values["system"]["r1"], r1_ft, rtol=1e-12)
    assert_allclose(in_m.values["system"]["r2"], r2_ft, rtol=1e-12)
    try:
        a = in_ft.build().modal_analysis(1)["frequency_rad_s"].to_numpy()
    except ValueError:  # statically unstable for these lengths: the same in metres
        with pytest.raises(ValueError):
            in_m.build().modal_analysis(1)
        return
    b = in_m.build().modal_analysis(1)["frequency_rad_s"].to_numpy()
    assert_allclose(a, b, rtol=1e-9, atol=1e-12)


@FAST
@given(h_ft=st.floats(0.0, 60000.0), payload_lb=st.floats(0.0, 5000.0))
def test_r1_deck_units_convert_exactly(h_ft, payload_lb):
    text = cases.bundled_path("r1_bj_46k_nolaro").read_text(encoding="utf-8")
    in_ft = cases.load("r1_bj_46k_nolaro", {"system.altitude_ft": h_ft,
                                             "system.payload_lb": payload_lb})
    in_si = cases.load("r1_bj_46k_nolaro", {"system.altitude_ft": f'"{h_ft * FT_M / 1000.0!r} km"',
                                             "system.payload_lb": f'"{payload_lb * 4.4482216152605!r} N"'})
    assert "kind" in text
    assert_allclose(in_si.values["system"]["altitude_ft"], h_ft, rtol=1e-12, atol=1e-9)
    assert_allclose(in_si.values["system"]["payload_lb"], payload_lb, rtol=1e-12, atol=1e-9)


@FAST
@given(value=st.one_of(ANY_FLOAT, st.text(max_size=12), st.integers(-10**6, 10**6)))
def test_deck_fields_refused_naming_the_field(value):
    def load():
        return cases.load("r1_bj_46k_nolaro", {"system.altitude_ft": value})

    if isinstance(value, str):
        # a text is a number (with a unit) or refused naming the field
        try:
            case = load()
        except ValueError as exc:
            assert "system.altitude_ft" in str(exc) or "not valid" in str(exc), exc
            return
        h = case.values["system"]["altitude_ft"]
        assert np.isfinite(h) and 0.0 <= h <= 60000.0
    elif np.isfinite(value) and 0.0 <= value <= 60000.0:  # the field's range, in ft
        assert load().values["system"]["altitude_ft"] == float(value)
    else:
        with pytest.raises(ValueError, match=r"system\.altitude_ft must (be finite|lie in "
                                             r"\[0, 60000\] ft)"):
            load()


# ----------------------------------------------------------------------------- R3


def _pendulum_frequency(length_ft: float) -> float:
    system = tethered.flight_test_system(3, tether_length_ft=length_ft)
    modes = tethered.longitudinal(system).modes()
    return float(modes["natural_frequency"].min())


@SLOW
@given(length_ft=st.floats(400.0, 2500.0), factor=st.floats(1.2, 2.0))
def test_a_longer_r3_tether_lowers_the_pendulum_frequency(length_ft, factor):
    short = _pendulum_frequency(length_ft)
    long = _pendulum_frequency(length_ft * factor)
    assert np.isfinite(short) and np.isfinite(long)
    assert long < short


@SLOW
@given(run=st.sampled_from([int(r) for r in tethered.FLIGHT_TEST_RUNS]),
       wind_scale=st.floats(0.5, 1.5))
def test_r3_roots_are_finite(run, wind_scale):
    # every flight-test run has a tethered equilibrium and roots from half to 1.5 × its wind
    system = tethered.flight_test_system(run, wind_scale=wind_scale)
    modes = tethered.lateral(system).modes()
    assert np.all(np.isfinite(modes[["real", "imag", "natural_frequency"]].to_numpy(float)))


# ----------------------------------------------------------------------------- R4

_SCALABLE = ("m0", "m0_star", "m1", "m2", "m3", "r1", "r2", "r3", "I11_1", "I22_1", "I33_1",
             "I11_star", "I22_star", "I33_star", "I33_3", "eps3", "k2", "k3", "K0")


@FAST
@given(field=st.sampled_from(_SCALABLE), factor=st.floats(0.05, 20.0),
       plane=st.sampled_from([1, 2, 3]))
def test_r4_modal_analysis_refused_only_for_a_statically_unstable_plane(field, factor, plane):
    base = highalt.lacate()
    system = base.replace(**{field: getattr(base, field) * factor})
    # statically unstable: the stiffness matrix has a negative mode (Ω² < 0 in eq. 17)
    lam = np.linalg.eigvalsh(system.matrices(plane).K)
    if lam.min() < -1e-9 * np.abs(lam).max():
        with pytest.raises(ValueError, match=rf"^plane {plane} is statically unstable"):
            system.modal_analysis(plane)
        return
    table = system.modal_analysis(plane)
    freq = table["frequency_rad_s"].to_numpy(float)
    assert np.all(np.isfinite(freq)) and np.all(freq >= 0)
    period = table["period_s"].to_numpy(float)
    assert np.all(np.isfinite(period[freq > 0]))


@FAST
@given(field=st.sampled_from(_SCALABLE), value=ANY_FLOAT)
def test_r4_fields_refused_naming_the_field(field, value):
    base = highalt.lacate()
    # each field's physical range (tbal.highalt.limits); none of these fields is a damper,
    # the only kind that also takes 0 below its range
    lim = SYSTEM_LIMITS[field]
    if not (np.isfinite(value) and lim.lo <= value <= lim.hi):
        with pytest.raises(ValueError, match=rf"^{field} must (lie in|be finite)"):
            base.replace(**{field: value})
        return
    system = base.replace(**{field: value})
    assert getattr(system, field) == value
    try:  # an accepted value may still leave no modal analysis: refused naming the plane
        table = system.modal_analysis(1)
    except ValueError as exc:
        assert str(exc).startswith("plane 1"), exc
        return
    assert np.all(np.isfinite(table["frequency_rad_s"].to_numpy(float)))


@FAST
@given(factor=st.floats(0.25, 4.0))
def test_r4_pendulation_frequencies_scale_with_the_square_root_of_gravity(factor):
    base = highalt.lacate()
    changed = base.replace(g=base.g * factor, K0=base.K0, k2=base.k2 * factor, k3=base.k3 * factor)
    a = base.modal_analysis(1)["frequency_rad_s"].to_numpy()
    b = changed.modal_analysis(1)["frequency_rad_s"].to_numpy()
    assert_allclose(b[1:], np.sqrt(factor) * a[1:], rtol=1e-6)


def test_an_indefinite_mass_matrix_is_a_value_error_naming_the_plane():
    from tbal.highalt import matrices, modal

    M = np.array([[1.0, 2.0, 0, 0], [2.0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])
    mats = matrices.PlaneMatrices(1, M, np.zeros((4, 4)), np.eye(4), np.zeros((4, 6)),
                                  ("a", "b", "c", "d"))
    with pytest.raises(ValueError, match=r"plane 1: no modal analysis .*not positive definite"):
        modal.solve_modes(mats)


# ----------------------------------------------------------------------------- bounded work


def _refusal_cost(fn) -> tuple[float, int, str]:
    """Seconds and peak bytes allocated before ``fn`` refuses, and its message."""
    import time
    import tracemalloc

    tracemalloc.start()
    t0 = time.perf_counter()
    try:
        with pytest.raises(ValueError) as exc:
            fn()
    finally:
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    return time.perf_counter() - t0, peak, str(exc.value)


@pytest.mark.parametrize("argv, cap_text", [
    (["atmosphere", "--from-ft", "0", "--to-ft", "100000", "--step-ft", "0.01"],
     "exceed --max-points 20000"),
    (["atmosphere", "--from-ft", "0", "--to-ft", "150000", "--step-ft", "1e-9"],
     "exceed --max-points 20000"),
    (["atmosphere", "--altitude-ft", *["0"] * 11, "--max-points", "10"], "exceed --max-points 10"),
])
def test_atmosphere_sweeps_are_refused_before_allocation(argv, cap_text):
    import io

    from tbal import cli

    import contextlib

    def run():
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            code = cli.main(argv, out=io.StringIO())
        if code == 2:
            raise ValueError(err.getvalue())

    seconds, peak, text = _refusal_cost(run)
    assert seconds < 2.0 and peak < 20e6
    assert cap_text in text and "--max-points" in text


def test_simulation_caps_are_checked_before_integrating():
    from tbal.tethered import simulation

    system = tethered.flight_test_system(3)
    seconds, peak, text = _refusal_cost(
        lambda: simulation.simulate(system, 1000.0, output_step_s=1e-4))
    assert seconds < 1.0 and peak < 20e6
    assert f"cap is {simulation.MAX_OUTPUT_POINTS:,}" in text and "max_points=" in text
    seconds, _, text = _refusal_cost(lambda: simulation.simulate(system, 1e9))
    assert seconds < 1.0 and f"(0, {simulation.MAX_DURATION_S:g}] s" in text
    assert "max_duration_s=" in text
