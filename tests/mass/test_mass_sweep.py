"""Mass characteristics over hull volume (R1 Figs 25-30): tbal.mass.sweep."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tbal import mass, weights
from tbal.mass.sweep import MassSweep, mass_characteristics_sweep

VOLUMES = np.array([50_000.0, 125_000.0, 500_000.0])


@pytest.mark.parametrize("shape", ["vee", "bj", "gac1649_thin", "gac1649_thick"])
def test_sweep_is_weight_analysis_then_mass_analysis(shape):
    s = mass_characteristics_sweep(shape, VOLUMES, 10_000.0, 1_000.0, cg_x_fraction=0.55,
                                   cg_z_fraction=0.05, boundary_layer_allowance=0.0)
    assert isinstance(s, MassSweep)
    w = weights.balloon_weight(shape, VOLUMES, 1_000.0, 10_000.0).total_lb
    assert_allclose(s.balloon_weight_lb, w, rtol=1e-12)
    for i, v in enumerate(VOLUMES):  # each element equals the scalar analysis of that balloon
        one = mass.mass_characteristics(shape, v, 10_000.0, float(w[i]), 0.55 * s.length_ft[i],
                                        0.05 * s.length_ft[i], boundary_layer_allowance=0.0)
        for col in ("mass", "added_vert", "dc_pitch_x", "inertia_pitch", "added_inertia_yaw"):
            assert_allclose(getattr(s, col)[i], float(getattr(one, col)), rtol=1e-10)
    assert_allclose(s.cg_x_ft, 0.55 * s.length_ft, rtol=1e-12)
    assert len(s.to_frame()) == len(VOLUMES)


def test_default_cg_is_surface_centroid():
    s = mass_characteristics_sweep("bj", VOLUMES, 5_000.0, 1_500.0)
    one = mass.mass_characteristics("bj", VOLUMES, 5_000.0, s.balloon_weight_lb)
    assert_allclose(s.cg_x_ft, one.cg_x, rtol=1e-12)
    assert_allclose(s.cg_z_ft, 0.0, atol=1e-12)


def test_geometric_similarity_scaling():
    # masses scale with volume and inertias with volume^(5/3) when only the size changes:
    # the additional masses at fixed altitude are exactly proportional to the volume
    s = mass_characteristics_sweep("bj", VOLUMES, 10_000.0, 1_000.0, boundary_layer_allowance=0.0)
    assert_allclose(s.added_long / VOLUMES, s.added_long[0] / VOLUMES[0], rtol=1e-9)
    assert_allclose(s.added_inertia_pitch / VOLUMES ** (5 / 3),
                    s.added_inertia_pitch[0] / VOLUMES[0] ** (5 / 3), rtol=1e-9)
    assert np.all(np.diff(s.mass) > 0)
    assert np.all(np.diff(s.inertia_pitch) > 0)


@pytest.mark.parametrize("kwargs, match", [
    (dict(volumes_ft3=[-1.0, 2.0]), "volumes_ft3"),
    (dict(volumes_ft3=[]), "volumes_ft3"),
    (dict(volumes_ft3=[[1e5]]), "volumes_ft3"),
    (dict(altitude_ft=70_000.0), "altitude_ft"),
    (dict(payload_lb=-5.0), "payload_lb"),
    (dict(cg_x_fraction=0.5), "together"),
    (dict(cg_x_fraction=1.5, cg_z_fraction=0.0), "cg_x_fraction"),
    (dict(cg_x_fraction=0.5, cg_z_fraction=0.9), "cg_z_fraction"),
])
def test_bad_input(kwargs, match):
    args = dict(shape="bj", volumes_ft3=VOLUMES, altitude_ft=10_000.0, payload_lb=1_000.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        mass_characteristics_sweep(**args)


# property-based: over the documented domain, refused naming the input, else finite
from hypothesis import HealthCheck, example, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=10, deadline=5000, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(v=st.one_of(st.floats(-1e5, 2e6), st.just(float("nan"))), h=st.floats(-1e3, 7e4), pay=st.floats(-10.0, 5e3),
       shape=st.sampled_from(["vee", "bj", "gac1649_thin"]))
@example(v=1e5, h=10_000.0, pay=1_000.0, shape="vee")
@example(v=float("nan"), h=10_000.0, pay=1_000.0, shape="bj")
@example(v=1e5, h=60_001.0, pay=1_000.0, shape="bj")
@example(v=1e5, h=10_000.0, pay=-1.0, shape="gac1649_thin")
def test_sweep_refuses_bad_inputs_by_name_and_is_finite_otherwise(v, h, pay, shape):
    volumes = [v, 2.0 * v if np.isfinite(v) else v]
    # checked in this order: the volumes (1 to 1e9 ft³), the altitude (0 to 60,000 ft), the payload
    if not (np.isfinite(v) and 1.0 <= v <= 0.5e9):
        match = r"^volumes_ft3 must "
    elif not 0.0 <= h <= 60_000.0:
        match = r"^altitude_ft must lie in \[0, 60000\] ft"
    elif pay < 0.0:
        match = r"^payload_lb must lie in "
    else:
        s = mass_characteristics_sweep(shape, volumes, h, pay)
        f = s.to_frame().drop(columns="shape")
        assert np.isfinite(f.to_numpy(float)).all()
        assert np.all(s.mass > 0) and np.all(s.added_inertia_pitch > 0)
        # at one altitude the additional masses are proportional to the volume
        assert_allclose(s.added_lat[1], 2.0 * s.added_lat[0], rtol=1e-9, atol=1e-300)
        return
    with pytest.raises(ValueError, match=match):
        mass_characteristics_sweep(shape, volumes, h, pay)
