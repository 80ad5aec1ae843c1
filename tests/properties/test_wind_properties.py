"""Property tests of the design winds and the trim they set: refused naming the argument, or physical."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from tbal import aero, wind

WINDS = st.one_of(st.none(), st.floats(allow_nan=True, allow_infinity=True, width=64))


@settings(max_examples=200, deadline=None)
@given(h=st.floats(0.0, 60_000.0), s=WINDS, o=WINDS)
def test_design_winds_are_refused_naming_the_argument_or_ordered_and_positive(h, s, o):
    def bad(v):
        return v is not None and not (math.isfinite(v) and 0.0 < v <= wind.MAX_DESIGN_WIND_KT)

    if bad(s) or bad(o) or (s is not None and o is not None and s < o):
        try:
            wind.design_winds(h, s, o)
        except ValueError as exc:
            text = str(exc)
            assert ("survival_wind_kt" in text) if bad(s) or not bad(o) else ("operational_wind_kt" in text)
        else:
            raise AssertionError("bad winds accepted")
        return
    w = wind.design_winds(h, s, o)
    assert 0.0 < w.operational_kt <= w.survival_kt < math.inf
    if s is None and o is None:
        assert w.from_r1_profile
        assert_allclose(w.survival_kt / w.operational_kt, wind.SURVIVAL_FACTOR, rtol=1e-12)


@settings(max_examples=100, deadline=None)
@given(shape=st.sampled_from(["vee", "bj", "gac1649_thin", "gac1649_thick"]),
       h=st.floats(0.0, 20_000.0), v=st.floats(0.0, 1e4))
def test_trim_is_positive_and_inside_the_coefficient_envelope_at_any_wind(shape, h, v):
    a = float(aero.trim_angle_deg(shape, h, wind_knots=v))
    lo, hi = aero.ALPHA_ENVELOPE_DEG
    assert np.isfinite(a) and 0.0 < a <= hi and a >= lo
