"""Tests for tbal.mass (R1 §III, R3 §III.C)."""

import dataclasses

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tbal import mass, published
from tbal.reproductions import r1_mass

# Lamb, Hydrodynamics §373 table: fineness, k1, k2, k'
LAMB_TABLE = [
    (1.0, 0.500, 0.500, 0.000),
    (1.5, 0.305, 0.621, 0.094),
    (2.0, 0.210, 0.704, 0.240),
    (2.99, 0.122, 0.803, 0.465),
    (3.99, 0.082, 0.860, 0.608),
    (4.99, 0.059, 0.895, 0.701),
    (6.97, 0.036, 0.933, 0.805),
    (9.97, 0.021, 0.960, 0.883),
]


@pytest.mark.parametrize("f,k1,k2,kr", LAMB_TABLE, ids=[f"f={r[0]}" for r in LAMB_TABLE])
def test_lamb_table(f, k1, k2, kr):
    c = mass.added_mass_coefficients(f)
    # Lamb prints three decimals
    assert_allclose([c.k1, c.k2, c.k_rot], [k1, k2, kr], atol=2e-3)


def test_sphere_and_slender_limits():
    c = mass.added_mass_coefficients([1.0, 1e7])
    assert_allclose(c.k1, [0.5, 0.0], atol=1e-9)
    assert_allclose(c.k2, [0.5, 1.0], atol=1e-9)
    assert_allclose(c.k_rot, [0.0, 1.0], atol=1e-6)
    assert np.all(np.isfinite(c.k1 + c.k2 + c.k_rot))


def test_series_and_closed_form_agree_at_switch():
    e = np.array([0.2 - 1e-9, 0.2 + 1e-9])
    f = 1.0 / np.sqrt(1.0 - e**2)
    c = mass.added_mass_coefficients(f)
    for k in c:
        assert_allclose(k[0], k[1], rtol=1e-7, atol=1e-12)


def test_vectorized_shape_and_scalar():
    f = np.linspace(1.0, 8.0, 12).reshape(3, 4)
    c = mass.added_mass_coefficients(f)
    assert c.k1.shape == (3, 4)
    assert isinstance(mass.added_mass_coefficients(2.5).k2, float)
    assert_allclose(c.k2[1, 2], mass.added_mass_coefficients(float(f[1, 2])).k2, rtol=1e-14)


@pytest.mark.parametrize("bad", [0.9, -1.0, np.nan, np.inf, "x"])
def test_bad_fineness(bad):
    with pytest.raises(ValueError, match="fineness_ratio"):
        mass.added_mass_coefficients(bad)


def test_equivalent_fineness_round_trip():
    # a spheroid of length L and diameter d has fineness L/d
    length, d = 90.0, 30.0
    vol = np.pi / 6.0 * d * d * length
    assert_allclose(mass.equivalent_fineness_ratio(length, vol), 3.0, rtol=1e-12)
    with pytest.raises(ValueError, match="volume_ft3"):
        mass.equivalent_fineness_ratio(10.0, -1.0)


def test_plate_coefficient_limits():
    assert_allclose(mass.plate_added_mass_coefficient(1.0), 0.6097, atol=1e-4)
    s3 = (2.0 / np.sqrt(np.pi)) ** 3
    assert_allclose(mass.plate_added_mass_coefficient(1e6), 2.0 / 3.0 * s3, rtol=1e-4)
    k = mass.plate_added_mass_coefficient(np.array([0.25, 0.5, 1.0, 2.0, 4.0]))
    assert np.all(np.diff(k) > 0)
    with pytest.raises(ValueError, match="aspect_ratio"):
        mass.plate_added_mass_coefficient(0.0)


def test_plate_equal_area_disk_is_exact():
    # AR = 1: the equal-area ellipse is a circular disk, m = 8/3 rho r^3
    area, rho = 400.0, 0.002
    r = np.sqrt(area / np.pi)
    assert_allclose(mass.plate_added_mass(area, 1.0, rho), 8.0 / 3.0 * rho * r**3, rtol=1e-12)


def test_plate_walls():
    area, ar, rho = 300.0, 0.5, 0.0018
    c = np.sqrt(area / ar)
    b = area / c
    cyl = rho * np.pi / 4 * c * c * b
    assert_allclose(mass.plate_added_mass(area, ar, rho, walls=2), cyl, rtol=1e-12)
    assert_allclose(mass.plate_added_mass(area, ar, rho, walls=1),
                    mass.plate_added_mass_coefficient(2 * ar) * cyl, rtol=1e-12)
    with pytest.raises(ValueError, match="walls"):
        mass.plate_added_mass(area, ar, rho, walls=3)


def test_profile_integrals_analytic():
    k = 0.287
    ints = mass.HullProfile(k).integrals(1.0)
    vol = np.pi / 4 * (2 / 3 * k + 8 / 15 * (1 - k))
    mom = np.pi / 4 * (5 / 12 * k * k + 8 / 15 * k * (1 - k) + (1 - k) ** 2 / 6)
    assert_allclose(ints["volume"], vol, rtol=1e-10)
    assert_allclose(ints["x_volume"], mom / vol, rtol=1e-10)
    with pytest.raises(ValueError, match="k_l"):
        mass.HullProfile(1.2)


# R1 Table VII, columns "Balloon Mass" and "Additional Mass - Long." (published inputs:
# weight and CG of the same rows)
VII_ROWS = [r for r in published.wide("R1", "VII").index]


@pytest.mark.parametrize("row", VII_ROWS)
def test_table_vii_mass_column(row):
    comp = r1_mass.table_vii_computed()
    # R1 Table VII column "Balloon Mass": weight/g + 97 % helium + fin air
    assert_allclose(comp.loc[row, "mass"], published.value("R1", "VII", row, "mass"), rtol=0.005)


@pytest.mark.parametrize("row", [r for r in VII_ROWS if not r.startswith("Vee")])
def test_table_vii_longitudinal_column(row):
    comp = r1_mass.table_vii_computed()
    # R1 Table VII column "Additional Mass Long.": Lamb k1 without the +50 %
    assert_allclose(comp.loc[row, "added_long"], published.value("R1", "VII", row, "added_long"),
                    rtol=0.025)


def test_vee_longitudinal_is_resolved_at_35_deg():
    # R1 Table VII Vee 75,000 ft3 "Long." 44.04 slug
    assert_allclose(r1_mass.vee_longitudinal_at_included_angle(), 44.04, rtol=0.02)


def test_dynamic_centre_relations():
    mc = mass.mass_characteristics("bj", [50_000.0, 200_000.0], 10_000.0, [870.0, 3300.0])
    assert_allclose(mc.dc_pitch_x * (mc.mass + mc.added_vert),
                    mc.mass * mc.mc_x + mc.added_vert * mc.ca_pitch_x, rtol=1e-12)
    assert_allclose(mc.dc_yaw_z * (mc.mass + mc.added_lat),
                    mc.mass * mc.mc_z + mc.added_lat * mc.ca_yaw_z, rtol=1e-12)
    assert_allclose(mass.dynamic_centre([[1.0], [3.0]], [[0.0], [4.0]]), [3.0])
    with pytest.raises(ValueError, match="positive sum"):
        mass.dynamic_centre([0.0, 0.0], [1.0, 2.0])


def test_allowance_scales_longitudinal_only():
    a = mass.mass_characteristics("gac1649_thin", 80_000.0, 10_000.0, 1500.0, boundary_layer_allowance=0.0)
    b = mass.mass_characteristics("gac1649_thin", 80_000.0, 10_000.0, 1500.0)
    assert_allclose(b.added_long, 1.5 * a.added_long, rtol=1e-12)
    assert_allclose(b.added_vert, a.added_vert, rtol=1e-12)


def test_vectorized_matches_scalar():
    vols = np.array([40_000.0, 90_000.0, 300_000.0])
    vec = mass.mass_characteristics("vee", vols, 10_000.0, vols * 0.02)
    one = mass.mass_characteristics("vee", 90_000.0, 10_000.0, 1800.0)
    for f in ("mass", "added_vert", "dc_yaw_x", "apparent_inertia_pitch", "added_inertia_roll"):
        assert_allclose(getattr(vec, f)[1], getattr(one, f), rtol=1e-12)
    df = vec.to_frame()
    assert len(df) == 3 and "dc_pitch_x" in df


def test_added_mass_scales_with_density_and_volume():
    # geometric similarity: additional mass ∝ rho V, centres ∝ V^(1/3)
    a = mass.mass_characteristics("bj", 50_000.0, 10_000.0, 800.0)
    b = mass.mass_characteristics("bj", 400_000.0, 10_000.0, 6400.0)
    assert_allclose(b.added_lat / a.added_lat, 8.0, rtol=1e-10)
    assert_allclose(b.ca_pitch_x / a.ca_pitch_x, 2.0, rtol=1e-10)
    assert_allclose(b.added_inertia_pitch / a.added_inertia_pitch, 8.0 * 4.0, rtol=1e-10)


def test_point_mass_shifts_centre():
    base = mass.mass_characteristics("bj", 60_000.0, 5_000.0, 1000.0)
    pay = mass.mass_characteristics("bj", 60_000.0, 5_000.0, 1000.0, point_masses=((10.0, 30.0, 40.0),))
    assert_allclose(pay.mass, base.mass + 10.0, rtol=1e-12)
    assert_allclose(pay.mc_z * pay.mass, base.mc_z * base.mass + 400.0, rtol=1e-12)


@pytest.mark.parametrize("kwargs,match", [
    (dict(volume_ft3=-1.0), "volume_ft3"),
    (dict(balloon_weight_lb=0.0), "balloon_weight_lb"),
    (dict(altitude_ft=200_000.0), "altitude_ft"),
    (dict(boundary_layer_allowance=-0.1), "boundary_layer_allowance"),
])
def test_bad_inputs(kwargs, match):
    args = dict(shape="bj", volume_ft3=50_000.0, altitude_ft=5_000.0, balloon_weight_lb=700.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        mass.mass_characteristics(**args)


def test_bad_layout_and_fin():
    with pytest.raises(ValueError, match="tail_method"):
        mass.Layout(tail_method="panel")
    with pytest.raises(ValueError, match="purity"):
        mass.Layout(purity=1.5)
    with pytest.raises(ValueError, match="normal"):
        mass.Fin(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, "x")
    with pytest.raises(ValueError, match="n_hulls"):
        mass.Body(100.0, 1000.0, 0.3, n_hulls=3)
    with pytest.raises(ValueError, match="unknown|shape"):
        mass.default_layout("zeppelin")


def test_air_density_at_temperature():
    from tbal import atmosphere
    h = 5000.0
    t_std_f = atmosphere.temperature(h) * 1.8 - 459.67
    assert_allclose(mass.air_density_at_temperature(h, t_std_f), atmosphere.density(h), rtol=1e-12)
    with pytest.raises(ValueError, match="temperature_f"):
        mass.air_density_at_temperature(h, -500.0)


def test_r3_body_hull_volume_centre():
    # R3 Tables VIII/IX printouts: centre of hull volume 41.70 ft aft of the bow
    s = r1_mass.r3_summary()
    assert_allclose(s["x_volume_ft"], 41.70, rtol=0.005)


@pytest.mark.parametrize("fn", [r1_mass.table_vii_mass, r1_mass.inertia_table, r1_mass.r3_table_ii],
                         ids=["R1 VII", "R1 inertia", "R3 II"])
def test_reproductions_hold(fn):
    rows = fn()
    assert rows
    bad = [c.item for c in rows if not c.rel_error <= c.tolerance]
    assert not bad, bad
    # rows worse than "close" carry an explanation
    assert all(c.explanation for c in rows if c.rel_error > 0.02)


# ---- diagnostics: what Table VII / R3 Table II imply -------------------------------------


def test_plate_added_mass_bound_is_the_disk():
    # circular disk (8/3) rho a^3 with A = pi a^2: 8 / (3 pi^1.5); a fin on a wall is half
    # of the disk of twice its area
    disk = 8.0 / (3.0 * np.pi**1.5)
    assert_allclose(r1_mass.plate_added_mass_bound(0), disk, rtol=1e-6)
    assert_allclose(r1_mass.plate_added_mass_bound(1), 0.5 * 2**1.5 * disk, rtol=1e-6)
    with pytest.raises(ValueError, match="walls"):
        r1_mass.plate_added_mass_bound(2)


def test_tail_diagnostic_recovers_model_tails():
    # round trip: backing the model's own Table VII columns out recovers its fin positions
    # and the strip coefficient (pi/4)/sqrt(AR) per unit A^1.5 of its fins
    d = r1_mass.table_vii_tail_diagnostic()
    comp = r1_mass.table_vii_computed()
    for row in d.index:
        shp = r1_mass.table_vii_cases().loc[row, "shape"]
        body = mass.body_from_shape(shp, comp.loc[row, "volume_ft3"], r1_mass.table_vii_layout(shp))
        hor = [f for f in body.fins if f.normal == "z"][0]
        ver = [f for f in body.fins if f.normal == "y"][0]
        assert_allclose(d.loc[row, "tail_vert_x_model"], float(hor.x_ft), rtol=1e-9)
        assert_allclose(d.loc[row, "tail_lat_x_model"], float(np.asarray(ver.x_ft)), rtol=1e-9)
        assert_allclose(d.loc[row, "tail_lat_z_model"], float(np.asarray(ver.z_ft)), rtol=1e-9, atol=1e-12)
    single = [r for r in d.index if not r.startswith("Vee")]
    assert_allclose(d.loc[single, "coef_vert_model"], np.pi / 4 / np.sqrt(0.23 / 0.41), rtol=1e-9)
    assert_allclose(d.loc[single, "coef_lat_model"], np.pi / 4 / np.sqrt(0.23 / 0.41), rtol=1e-9)


def test_table_vii_tails_exceed_potential_flow():
    # R1 Table VII: every single-hull tail carries more added mass than any flat plate on the hull
    d = r1_mass.table_vii_tail_diagnostic()
    assert (d["coef_lat_r1"] > 2.0 * d["bound_lat"]).all()
    single = ~d.index.str.startswith("Vee")
    assert (d.loc[single, "coef_vert_r1"] > 1.5 * d.loc[single, "bound_vert"]).all()
    # the strip rule reaches them only at small aspect ratios (R1 Table VII, all rows)
    assert (d.loc[single, "strip_ar_lat"] < 0.3).all()


def test_table_vii_dynamic_centres_are_mass_weighted():
    # R1 Fig. 34 relation on Table VII's printed columns (0.4 ft: the GAC 75,000 ft³ yaw row)
    res = r1_mass.table_vii_dynamic_centre_residual().to_numpy()
    res = res[np.isfinite(res)]
    assert np.abs(res).max() < 0.4
    assert np.median(np.abs(res)) < 0.01


def test_vee_implied_angle_is_included_angle():
    # R1 Table VII Vee added_long: each hull at the 35° included angle
    assert_allclose(r1_mass.vee_implied_hull_angle_deg().to_numpy(), 35.0, atol=0.3)


def test_r3_density_diagnostic_relations():
    d = r1_mass.r3_density_diagnostic()["density"]
    assert_allclose(d["implied by longitudinal add. mass, no allowance"],
                    1.5 * d["implied by longitudinal add. mass, +50 %"], rtol=1e-12)
    assert d["implied by physical mass (no payload)"] > d["sea-level standard pressure, 50 °F"]
    g = r1_mass.r3_inertia_gap_radius()
    assert 0.0 < g["pitch_ft"] < 2 * g["half_length_ft"]


def test_inertia_roll_follows_table_vii_tail_masses():
    # R1 moment-of-inertia table, additional roll: the hull adds none, so Table VII's tail
    # added masses at the model's arms reproduce it within 3 % (the model's own: 26 % low)
    chk = r1_mass.inertia_roll_check()
    assert_allclose(chk["with_r1_tail_masses"], chk["published"], rtol=0.03)
    assert (chk["model"] < chk["with_r1_tail_masses"]).all()


def test_inertia_pitch_yaw_with_table_vii_tails():
    # R1 moment-of-inertia table vs Table VII: with Table VII's tail masses and centres the
    # yaw - pitch difference (tails only, the hull terms being equal) is R1's within 1 %,
    # and both rows imply the same hull rotational coefficient
    chk = r1_mass.inertia_pitch_yaw_check()
    assert_allclose(chk["yaw_with_r1_tails"] - chk["pitch_with_r1_tails"],
                    chk["yaw_published"] - chk["pitch_published"], rtol=0.01)
    assert_allclose(chk["k_rot_r1"].iloc[0], chk["k_rot_r1"].iloc[1], rtol=0.01)
    assert (chk["k_rot_r1"] < chk["k_rot_model"]).all()
    k = mass.added_mass_coefficients(chk["fineness_for_k_rot_r1"].to_numpy()).k_rot
    assert_allclose(k, chk["k_rot_r1"], rtol=1e-8)
