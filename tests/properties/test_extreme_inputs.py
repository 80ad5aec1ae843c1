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
from tbal.highalt import buoyancy, drag, gusts, spin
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


def _free_functions() -> dict:
    s = highalt.lacate()
    air = dict(rho_a=s.rho_a, mu_a=s.mu_a)
    layers = dict(D=s.D, **air, rho_h=s.rho_h, mu_h=s.mu_h)
    return {
        drag.translational_damping: dict(drag_coefficient=0.5, rho_a=s.rho_a, area=1.4e5,
                                         relative_speed=0.005),
        drag.reynolds_number: dict(speed=0.005, D=s.D, **air),
        drag.sphere_drag_coefficient: dict(reynolds=46.0),
        drag.sphere_projected_area: dict(D=s.D),
        drag.drift_time_constant: dict(mass=278.0, damping=2.0),
        buoyancy.equivalent_diameter: dict(V_b=s.V_b),
        buoyancy.apparent_mass: dict(rho_a=s.rho_a, V_b=s.V_b, k=0.5),
        buoyancy.buoyancy_spring: dict(V_b=s.V_b, g=s.g, rho_a=s.rho_a, P0=s.P0,
                                       gamma_h=s.gamma_h),
        buoyancy.bounce_period: dict(K0=s.K0, mass=278.0),
        buoyancy.helium_density: dict(rho_a=s.rho_a),
        spin.stokes_layer_coefficient: layers,
        spin.apparent_spin_inertia: dict(rate=0.1, **layers),
        spin.rate_for_apparent_inertia: dict(inertia=6.4e4, **layers),
        spin.spin_damping: dict(spin_rate=0.01, alpha=s.alpha, **air, D=s.D),
        spin.rigid_connector_frequency: dict(k2=s.k2, i_balloon=4.56e6, i_platform=s.I33_3),
    }


FREE = _free_functions()
FREE_ARGUMENTS = [(fn, name) for fn, kwargs in FREE.items() for name in kwargs]


@EXTREME
@given(call=st.sampled_from(FREE_ARGUMENTS), value=VALUES)
@example(call=(spin.stokes_layer_coefficient, "D"), value=1e150)
@example(call=(spin.rate_for_apparent_inertia, "inertia"), value=1e-150)
@example(call=(drag.reynolds_number, "rho_a"), value=1e300)
@example(call=(buoyancy.buoyancy_spring, "rho_a"), value=1e150)
def test_an_r4_function_argument_is_refused_by_name_or_gives_a_finite_result(call, value):
    fn, name = call
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            result = fn(**{**FREE[fn], name: value})
        except ValueError as exc:
            assert name in str(exc), exc
            return
    assert _all_finite([result]), (fn.__name__, name, value)
    if np.isfinite(value) and value != 0.0:  # a non-zero input gives no underflowed zero
        assert np.all(np.asarray(result) != 0.0) or FREE[fn].get(name) == 0.0, (fn, name)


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
