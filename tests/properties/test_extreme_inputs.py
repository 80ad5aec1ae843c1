"""Extreme inputs: a finite answer or a ValueError naming the input, never a warning.

Each test changes one input of a working case (R4's LACATE train, R4's gust case 1, an R1
mass sweep) to a value drawn over the whole float range — 10⁻³⁰⁰ to 10³⁰⁰ of either sign,
0, ±inf and NaN — and runs the computations that use it with every warning an error.  The
input is either refused with a ValueError whose message names it, or every result is
finite.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import asdict, fields

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from tbal import highalt
from tbal.highalt import gusts
from tbal.mass.sweep import mass_characteristics_sweep

EXTREME = settings(max_examples=30, deadline=None, derandomize=True,
                   suppress_health_check=[HealthCheck.too_slow])

#: any magnitude from 1e-300 to 1e300 (a mantissa times a power of ten), either sign,
#: and the values that break arithmetic.
MAGNITUDES = st.builds(lambda sign, m, e: sign * m * 10.0**e, st.sampled_from([1.0, -1.0]),
                       st.floats(1.0, 9.999), st.integers(-300, 299))
VALUES = st.one_of(MAGNITUDES, st.sampled_from([0.0, -0.0, math.inf, -math.inf, math.nan]))

R4_FIELDS = tuple(f.name for f in fields(highalt.LinkedBalloonSystem))
GUST_FIELDS = tuple(f.name for f in fields(highalt.GustPulse))


def _all_finite(values) -> bool:
    return all(np.all(np.isfinite(np.asarray(v, dtype=complex))) for v in values)


def _r4_results(system: highalt.LinkedBalloonSystem, gust: highalt.GustPulse) -> list:
    out: list = [system.buoyancy_spring(), system.spin_damping(0.1),
                 system.apparent_spin_inertia(0.1), system.equivalent_diameter(),
                 system.apparent_mass()]
    if system.K0 > 0:
        out.append(system.bounce_period())
    for plane in (1, 2, 3):
        out.append(system.modes(plane).frequencies)
        r = system.gust_response(plane, gust, t_end=20.0, n_points=11)
        out += [r.q, r.qdot]
    return out


@EXTREME
@given(field=st.sampled_from(R4_FIELDS), value=VALUES)
@example(field="m0", value=1e200)
@example(field="r1", value=1e150)
@example(field="I22_1", value=1e300)
@example(field="V_b", value=1e-300)
@example(field="c2", value=1e-300)
@example(field="k2", value=1e150)
@example(field="m0", value=1e3)  # in range, statically unstable: the message names m0
def test_an_r4_field_is_refused_by_name_or_gives_finite_results(field, value):
    base = highalt.lacate()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            system = base.replace(**{field: value})
            results = _r4_results(system, highalt.gust_case(1))
        except ValueError as exc:
            assert field in str(exc), exc
            return
    assert _all_finite(results), (field, value)


@EXTREME
@given(field=st.sampled_from(GUST_FIELDS), value=VALUES)
@example(field="vpeak", value=1e300)
@example(field="trise", value=1e-300)
@example(field="width", value=1e6)  # in range, longer than the period: the message names width
def test_a_gust_pulse_time_or_speed_is_refused_by_name_or_gives_finite_results(field, value):
    base = highalt.gust_case(1)
    system = highalt.lacate()
    t = np.linspace(0.0, 60.0, 13)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            gust = highalt.GustPulse(**{**asdict(base), field: value})
            results = [gust.velocity(t), gust.rate(t), *gusts.pulse_spectra(gust, [0.0, 0.5])]
            r = system.gust_response(1, gust, t_end=20.0, n_points=11)
            results += [r.q, r.qdot]
        except ValueError as exc:
            assert field in str(exc), exc
            return
    assert _all_finite(results), (field, value)


@EXTREME
@given(volume=VALUES, shape=st.sampled_from(["vee", "bj", "gac1649_thin", "gac1649_thick"]))
@example(volume=1e-150, shape="bj")
@example(volume=1e-250, shape="vee")
@example(volume=1e200, shape="bj")
@example(volume=1.0, shape="vee")
@example(volume=1e9, shape="gac1649_thick")
def test_a_mass_sweep_volume_is_refused_by_name_or_gives_positive_finite_masses(volume, shape):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            s = mass_characteristics_sweep(shape, [volume], 5_000.0, 500.0)
        except ValueError as exc:
            assert "volumes_ft3" in str(exc), exc
            return
    frame = s.to_frame().drop(columns="shape")
    assert np.isfinite(frame.to_numpy(float)).all()
    # every mass and inertia of a real hull is positive: no underflow to zero
    for name in ("mass", "added_long", "inertia_pitch", "added_inertia_pitch",
                 "added_inertia_roll"):
        assert np.all(getattr(s, name) > 0.0), name


@pytest.mark.parametrize("field, value, text", [
    ("m0", 1e200, "m0 must lie in [1e-06, 1e+06] slug"),
    ("c2", 1e-300, "c2 must be 0 or lie in [1e-06, 1e+08] lb·ft·s/rad"),
    ("gamma_h", 2.0, "gamma_h must lie in (1, 1.7]"),
])
def test_an_r4_refusal_states_the_range_unit_and_reason(field, value, text):
    with pytest.raises(ValueError) as exc:
        highalt.lacate(**{field: value})
    message = str(exc.value)
    assert message.startswith(text), message
    assert message.endswith(")") and "(" in message[len(text):], message  # the reason
