"""R1 §III mass characteristics (Table VII, moment-of-inertia table) and the R3 Table II cross-check."""

from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np
import pandas as pd

from .. import atmosphere, mass, published
from ..scorecard import Comparison, register
from ..units import G0_FPS2

#: R1 Table VII applies Lamb's theoretical longitudinal coefficient: the ratio of
#: its longitudinal additional mass to k1 x displaced air is 0.98-1.02 in every
#: BJ and No. 1649 row, so the +50 % of the text is not in the table.
TABLE_VII_ALLOWANCE: float = 0.0
#: tail coefficient used for the R1 and R3 reproductions: the two-dimensional
#: (chord-cylinder) value that R1 §III.2 gives for large aspect ratios; the
#: three-dimensional elliptic-plate value is shown beside it in the chapter.
REPRODUCTION_TAIL_METHOD: str = "strip"
#: R3 §III.C.2: the longitudinal coefficient is raised 50 % (R3 applies it).
R3_ALLOWANCE: float = mass.BOUNDARY_LAYER_ALLOWANCE
#: R3 §III.C.1: densities for 50 °F; balloon ≈ 88 % helium, 12 % air in the ballonet.
R3_TEMPERATURE_F: float = 50.0
R3_HELIUM_FRACTION: float = 0.88

_SHAPE = {"BJ": "bj", "Vee": "vee", "GAC": "gac1649_thin"}

# column -> tolerance (the reasons, quantified per row, come from table_vii_explanation)
_VII_TOL = {
    "mass": 0.01, "mc_x": 0.03, "added_long": 0.03, "added_vert": 0.10, "added_lat": 0.12,
    "ca_pitch_x": 0.08, "ca_yaw_x": 0.10, "dc_pitch_x": 0.07, "dc_yaw_x": 0.09,
    "mc_z": 0.40, "ca_yaw_z": 0.60, "dc_pitch_z": 0.55, "dc_yaw_z": 0.55,
}
_VII_SKIP = {"altitude", "volume", "weight", "cg_x", "cg_z", "length", "ca_pitch_z"}


def table_vii_cases() -> pd.DataFrame:
    """Inputs of the twelve R1 Table VII rows (shape, volume, altitude, weight, CG).

    Returns
    -------
    pandas.DataFrame
        Index: Table VII row; columns ``shape, volume_ft3, altitude_ft, weight_lb, cg_x_ft, cg_z_ft``.
    """
    w = published.wide("R1", "VII")
    return pd.DataFrame({
        "shape": [_SHAPE[r.split()[0]] for r in w.index],
        "volume_ft3": w["volume"], "altitude_ft": w["altitude"], "weight_lb": w["weight"],
        "cg_x_ft": w["cg_x"], "cg_z_ft": w["cg_z"],
    }, index=w.index)


def table_vii_layout(shape: str, tail_method: str = REPRODUCTION_TAIL_METHOD) -> mass.Layout:
    """Layout used for the Table VII reproduction of a shape.

    Parameters
    ----------
    shape : str
        Shape key.
    tail_method : str
        ``"strip"`` or ``"elliptic"``.

    Returns
    -------
    Layout
    """
    return dataclasses.replace(mass.default_layout(shape), tail_method=tail_method)


@lru_cache(maxsize=4)
def table_vii_computed(tail_method: str = REPRODUCTION_TAIL_METHOD,
                       allowance: float = TABLE_VII_ALLOWANCE) -> pd.DataFrame:
    """Mass characteristics of the Table VII cases, one row per case, vectorized per shape.

    Parameters
    ----------
    tail_method : str
        Tail coefficient, ``"strip"`` or ``"elliptic"``.
    allowance : float
        Boundary-layer allowance on the longitudinal coefficient.

    Returns
    -------
    pandas.DataFrame
        Index: Table VII row; the :class:`tbal.mass.MassCharacteristics` columns.
    """
    cases = table_vii_cases()
    frames = []
    for shape, grp in cases.groupby("shape", sort=False):
        mc = mass.mass_characteristics(
            shape, grp.volume_ft3.to_numpy(), grp.altitude_ft.to_numpy(), grp.weight_lb.to_numpy(),
            grp.cg_x_ft.to_numpy(), grp.cg_z_ft.to_numpy(),
            layout=table_vii_layout(shape, tail_method), boundary_layer_allowance=allowance)
        frames.append(mc.to_frame().set_index(grp.index))
    return pd.concat(frames).loc[cases.index]


def vee_longitudinal_at_included_angle() -> float:
    """Vee longitudinal additional mass (75,000 ft³, 10,000 ft) with the hulls at 35° to the axis.

    Returns
    -------
    float
        Slug; R1 Table VII prints 44.04 (the geometric 17.5° gives less than half).
    """
    r = table_vii_cases().loc["Vee 75000 ft3 10000 ft"]
    lay = dataclasses.replace(table_vii_layout("vee"), hull_half_angle_deg=35.0)
    mc = mass.mass_characteristics("vee", r.volume_ft3, r.altitude_ft, r.weight_lb, r.cg_x_ft,
                                   r.cg_z_ft, layout=lay, boundary_layer_allowance=TABLE_VII_ALLOWANCE)
    return float(mc.added_long)


def table_vii_explanation(row: str, column: str) -> str:
    """Row-specific reason for a Table VII gap, quantified from :func:`table_vii_tail_diagnostic`.

    Parameters
    ----------
    row : str
        Table VII row key.
    column : str
        Table VII column key.

    Returns
    -------
    str
        The explanation ("" for a column without a diagnosed cause).
    """
    d = table_vii_tail_diagnostic().loc[row]
    vee = row.startswith("Vee")
    gac = row.startswith("GAC")
    length = d["length_ft"]
    if column in ("added_vert", "ca_pitch_x"):
        if vee:
            tail = (f"the horizontal tail spans between the hulls (two-dimensional, coefficient 1 on "
                    f"its chord cylinder): Table VII implies {d['tail_vert_r1']:.1f} slug of tail added "
                    f"mass beyond Lamb's hull {d['hull_vert']:.1f}, {d['tail_vert_r1'] / d['tail_vert_model']:.2f} "
                    f"times the strip value {d['tail_vert_model']:.1f} on the gap-spanning planform, i.e. a "
                    f"chord {d['tail_vert_r1'] / d['tail_vert_model']:.2f} times longer for the Table XV area")
        else:
            tail = (f"Table VII implies {d['tail_vert_r1']:.1f} slug of horizontal-tail added mass beyond "
                    f"Lamb's hull {d['hull_vert']:.1f}: {d['coef_vert_r1']:.2f} rho A^1.5 per fin, "
                    f"{d['coef_vert_r1'] / d['bound_vert']:.1f} times the potential-flow maximum "
                    f"{d['bound_vert']:.3f} of any flat plate on the hull; the strip (chord-cylinder) rule "
                    f"reaches it only at aspect ratio {d['strip_ar_vert']:.2f} (model: 0.56, "
                    f"{d['coef_vert_model']:.2f} rho A^1.5)")
        if column == "added_vert":
            return tail
        return (f"mass-weighted centre: Table VII's own columns put the tail added mass at "
                f"{d['tail_vert_x_r1']:.1f} ft ({d['tail_vert_x_r1'] / length:.3f} L) against the model's "
                f"{d['tail_vert_x_model']:.1f} ft ({d['tail_vert_x_model'] / length:.3f} L), and {tail}")
    if column in ("added_lat", "ca_yaw_x", "ca_yaw_z"):
        n = "per fin (two fins)" if vee else "for the single fin"
        tail = (f"Table VII implies {d['tail_lat_r1']:.1f} slug of vertical-fin added mass beyond Lamb's "
                f"hull {d['hull_lat']:.1f}: {d['coef_lat_r1']:.2f} rho A^1.5 {n}, "
                f"{d['coef_lat_r1'] / d['bound_lat']:.1f} times the potential-flow maximum "
                f"{d['bound_lat']:.3f} of any flat plate on the hull; the strip rule reaches it only at "
                f"aspect ratio {d['strip_ar_lat']:.2f} (model: {d['coef_lat_model']:.2f} rho A^1.5)")
        if column == "added_lat":
            return tail
        if column == "ca_yaw_x":
            where = (f"{d['tail_lat_x_r1']:.1f} ft ({d['tail_lat_x_r1'] / length:.3f} L)"
                     if np.isfinite(d["tail_lat_x_r1"]) else "(centre illegible in this row)")
            return (f"mass-weighted centre: Table VII's columns put the fin added mass at {where} "
                    f"against the model's {d['tail_lat_x_model']:.1f} ft "
                    f"({d['tail_lat_x_model'] / length:.3f} L), and {tail}")
        return (f"Table VII's centre implies the fin added mass {d['tail_lat_z_r1']:.1f} ft below the "
                f"axis, {d['tail_lat_z_r1'] - d['stern_radius_ft']:.1f} ft outside the model's stern "
                f"radius {d['stern_radius_ft']:.1f} ft (near the fin root); the model puts it at the "
                f"fin's mid-span, {d['tail_lat_z_model']:.1f} ft")
    if column == "mc_z":
        if gac:
            return (f"R1's mass-centre depth is the structure's alone (m_s z_CG / M): its gas and fin "
                    f"air sit {d['rest_z_r1']:.2f} ft below the axis by the mass-centre balance "
                    f"(M z_MC - m_s z_CG)/(M - m_s); the model puts the fin air at the vertical fin's "
                    f"centroid, {d['fin_z_model']:.1f} ft down, giving {d['rest_z_model']:.2f} ft")
        return (f"the mass-centre balance (M z_MC - m_s z_CG)/(M - m_s) puts R1's gas and fin air "
                f"{d['rest_z_r1']:.2f} ft below the axis, the model's {d['rest_z_model']:.2f} ft "
                f"(vertical-fin air at the fin centroid {d['fin_z_model']:.1f} ft down; stern radius "
                f"{d['stern_radius_ft']:.1f} ft)")
    if column == "mc_x":
        return ("gas and fin air placed at the profile's volume centroid and the fin centroids "
                "(R1 Figs 25-28 that locate them are illegible)")
    if column.startswith("dc_"):
        res = table_vii_dynamic_centre_residual().loc[row]
        return (f"R1's dynamic centres are the mass-weighted mean of its mass centre and centre of "
                f"additional mass to within {res.abs().max():.2f} ft in this row, so the gap is that of "
                f"those columns (mass-centre depth, tail added mass and its centre)")
    return ""


@register("R1", "VII")
def table_vii_mass() -> list[Comparison]:
    """R1 Table VII mass columns: total mass, centres, additional masses, dynamic centres."""
    comp = table_vii_computed()
    rows = []
    vee35 = vee_longitudinal_at_included_angle()
    theta = vee_implied_hull_angle_deg()
    for r in published.table("R1", "VII").itertuples():
        if r.column in _VII_SKIP:
            continue
        tol = _VII_TOL[r.column]
        c = float(comp.loc[r.row, r.column])
        err = abs(c - r.value) / abs(r.value)
        why = table_vii_explanation(r.row, r.column) if err > 0.02 else ""
        if r.column == "added_long" and r.row.startswith("Vee"):
            tol = 0.6
            why = (f"Table VII's Vee longitudinal masses put each hull at {theta[r.row]:.1f}° to the "
                   f"flight direction (k1 cos² + k2 sin², no allowance): the full 35° included angle "
                   f"({vee35:.2f} slug at 75,000 ft³ against 44.04), not the geometric 17.5° used here")
        rows.append(Comparison("R1", "VII", f"{r.row} {r.column}", r.value, c, r.unit, tol, why))
    return rows


@register("R1", "inertia")
def inertia_table() -> list[Comparison]:
    """R1 moment-of-inertia table: BJ 50,000 ft³ at 5,000 ft and 500,000 ft³ at 20,000 ft."""
    comp = table_vii_computed()
    rows = []
    for r in published.table("R1", "inertia").itertuples():
        kind, axis = r.column.split("_")
        col = f"inertia_{axis}" if kind == "physical" else f"added_inertia_{axis}"
        c = float(comp.loc[r.row, col])
        err = abs(c - r.value) / r.value
        if kind == "physical":
            why = ("structure taken as a uniform shell on the hull profile, gas as a solid of "
                   "revolution; R1 distributes the component weights of App. II (not printed)")
        else:
            d = table_vii_tail_diagnostic().loc[r.row]
            why = (f"hull: Lamb's rotational coefficient k' on the equivalent spheroid; tails: strip "
                   f"added mass at the fin centroids, about the centre of additional mass (R1 does "
                   f"not state its reference point); Table VII's own columns give this balloon "
                   f"{d['tail_lat_r1'] / d['tail_lat_model']:.2f} times the model's vertical-fin and "
                   f"{d['tail_vert_r1'] / d['tail_vert_model']:.2f} times its horizontal-tail added "
                   f"mass, which dominate the roll and yaw terms")
            if axis in ("pitch", "yaw"):
                chk = inertia_pitch_yaw_check().loc[r.row]
                dpub = chk["yaw_published"] - chk["pitch_published"]
                dr1 = chk["yaw_with_r1_tails"] - chk["pitch_with_r1_tails"]
                why += (f"; with Table VII's tail masses and centres the yaw-pitch difference is "
                        f"{dr1:,.0f} against R1's {dpub:,.0f} slug ft², and pitch and yaw both exceed "
                        f"R1 by {chk['hull_rotation'] - chk['hull_rotation_r1']:,.0f}: R1's hull rotation "
                        f"term is {chk['hull_rotation_r1']:,.0f}, k' = {chk['k_rot_r1']:.3f} against "
                        f"Lamb's {chk['k_rot_model']:.3f} at the equivalent fineness "
                        f"{chk['fineness_model']:.2f} (Lamb's k' has that value at fineness "
                        f"{chk['fineness_for_k_rot_r1']:.2f})")
            if axis == "roll":
                chk = inertia_roll_check().loc[r.row]
                why += (f"; with Table VII's tail masses at the model's arms the roll term is "
                        f"{chk['with_r1_tail_masses']:,.0f} slug ft², "
                        f"{100 * (chk['with_r1_tail_masses'] / r.value - 1):+.1f} % from R1")
        rows.append(Comparison("R1", "inertia", f"{r.row} {r.column}", r.value, c, r.unit, 0.35,
                               why if err > 0.02 else ""))
    return rows


# ---------------------------------------------------------------------------
# R3 Table II


def r3_body(volume_ft3: float | None = None) -> mass.Body:
    """The R3 70,000 ft³ test balloon from R3 Table I (hull on the BJ profile, fineness 2.7).

    Parameters
    ----------
    volume_ft3 : float, optional
        Hull volume, ft³; R3 Table I's capacity by default.

    Returns
    -------
    Body
    """
    def v(row, col):
        return published.value("R3", "I", row, col)

    return mass.kite_balloon_body(
        v("envelope", "capacity") if volume_ft3 is None else volume_ft3,
        v("hull", "fineness_ratio"), v("rudder", "chord_A"), v("rudder", "span_B"),
        v("rudder", "tip_radius_R"), v("horizontal fin", "fraction_of_rudder"),
        k_l=float(published.value("R1", "XV", "K_L", "bj")),
        rudder_volume_ft3=v("lower tail", "max_volume"),
        horizontal_volume_ft3=v("horizontal tail (each)", "max_volume"),
    )


def r3_confluence_point(body: mass.Body) -> tuple[float, float]:
    """Bridle confluence point C, ft aft of the bow and below the axis.

    R3's printouts place the centre of hull volume 9.70 ft aft of C and C 46.5 ft
    below the axis (R3 Tables VIII/IX, RJA and RKA); the hull-volume centre is the
    profile's.

    Parameters
    ----------
    body : Body
        The test balloon.

    Returns
    -------
    tuple of float
        ``(x, z)``, ft.
    """
    x_cv = mass.HullProfile(body.k_l).integrals(1.0)["x_volume"] * float(body.length_ft)
    return (x_cv - published.value("R3", "VIII", "input", "RJA"),
            -published.value("R3", "VIII", "input", "RKA"))


@lru_cache(maxsize=8)
def r3_mass_characteristics(with_payload: bool = False, tail_method: str = REPRODUCTION_TAIL_METHOD,
                            altitude_ft: float | None = None,
                            temperature_f: float = R3_TEMPERATURE_F) -> mass.MassCharacteristics:
    """Mass characteristics of the R3 test balloon from R3 Tables I and III.

    Table III's weights are placed as follows: the hull group (hull, rip panel,
    valves, tubing, cables, hardware) on the hull surface; each tail's weight at
    its centroid; ballonet and blower at the hull's volume centre, half a radius
    below the axis; suspension and handling lines midway between the hull's
    underside and the confluence point; the payload at the confluence point.
    Air at the standard pressure of the run-3 altitude (R3 Table IX) and 50 °F;
    the envelope holds 88 % helium and 12 % air.

    Parameters
    ----------
    with_payload : bool
        Include the 131 lb payload at the confluence point.
    tail_method : str
        ``"strip"`` or ``"elliptic"``.
    altitude_ft : float, optional
        Altitude for the air pressure, ft MSL; R3 Table IX's equilibrium altitude by default.
    temperature_f : float
        Air temperature, °F.

    Returns
    -------
    MassCharacteristics
    """
    body = r3_body()
    h = published.value("R3", "IX", "equilibrium", "ALTITUDE") if altitude_ft is None else altitude_ft
    rho = float(mass.air_density_at_temperature(h, temperature_f))
    rho_gas = rho * (R3_HELIUM_FRACTION * atmosphere.M_HELIUM / atmosphere.M_AIR + 1.0 - R3_HELIUM_FRACTION)

    def wt(item):
        return published.value("R3", "III", item, "weight")

    hull_group = sum(wt(k) for k in ("hull", "rip panel", "gas valves", "pressure tubing",
                                     "electric cables", "miscellaneous hardware"))
    ints = mass.HullProfile(body.k_l).integrals(1.0)
    length = float(body.length_ft)
    x_shell = ints["x_area"] * length
    x_cv = ints["x_volume"] * length
    radius = float(body.radius_ft(ints["x_volume"]))
    rud, hor = body.fins
    xc, zc = r3_confluence_point(body)
    g = G0_FPS2
    pts = [
        (wt("vertical tail") / g, float(rud.x_ft), float(rud.z_ft)),
        (wt("horizontal tail") / g, float(hor.x_ft), 0.0),
        ((wt("ballonet") + wt("ballonet blower")) / g, x_cv, 0.5 * radius),
        ((wt("suspension cables and fittings") + wt("handling lines")) / g, 0.5 * (x_cv + xc),
         0.5 * (radius + zc)),
    ]
    if with_payload:
        pts.append((wt("payload") / g, xc, zc))
    return mass.body_mass_characteristics(
        body, hull_group, rho, rho_gas, x_shell, 0.0, boundary_layer_allowance=R3_ALLOWANCE,
        tail_method=tail_method, point_masses=tuple(pts), shape_name="R3 70,000 ft³", altitude_ft=h)


# R3 Table II (row, column) -> (MassCharacteristics attribute, with payload?)
_R3_MAP = {
    ("with payload", "physical_mass"): ("mass", True),
    ("with payload", "cg_horizontal"): ("mc_x", True),
    ("with payload", "cg_vertical"): ("mc_z", True),
    ("with payload", "inertia_roll"): ("inertia_roll", True),
    ("with payload", "inertia_pitch"): ("inertia_pitch", True),
    ("with payload", "inertia_yaw"): ("inertia_yaw", True),
    ("with payload", "product_of_inertia"): ("product_xz", True),
    ("without payload", "physical_mass"): ("mass", False),
    ("without payload", "cg_horizontal"): ("mc_x", False),
    ("without payload", "cg_vertical"): ("mc_z", False),
    ("without payload", "inertia_roll"): ("inertia_roll", False),
    ("without payload", "inertia_pitch"): ("inertia_pitch", False),
    ("without payload", "inertia_yaw"): ("inertia_yaw", False),
    ("without payload", "product_of_inertia"): ("product_xz", False),
    ("additional", "mass_longitudinal"): ("added_long", False),
    ("additional", "mass_lateral"): ("added_lat", False),
    ("additional", "mass_vertical"): ("added_vert", False),
    ("additional", "centre_pitch_horizontal"): ("ca_pitch_x", False),
    ("additional", "centre_yaw_horizontal"): ("ca_yaw_x", False),
    ("additional", "centre_yaw_vertical"): ("ca_yaw_z", False),
    ("additional", "inertia_roll"): ("added_inertia_roll", False),
    ("additional", "inertia_pitch"): ("added_inertia_pitch", False),
    ("additional", "inertia_yaw"): ("added_inertia_yaw", False),
    ("without payload", "apparent_mass_pitch"): ("apparent_vert", False),
    ("without payload", "apparent_mass_yaw"): ("apparent_lat", False),
    ("without payload", "dynamic_centre_pitch_horizontal"): ("dc_pitch_x", False),
    ("without payload", "dynamic_centre_pitch_vertical"): ("dc_pitch_z", False),
    ("without payload", "dynamic_centre_yaw_horizontal"): ("dc_yaw_x", False),
    ("without payload", "dynamic_centre_yaw_vertical"): ("dc_yaw_z", False),
    ("without payload", "apparent_inertia_roll"): ("apparent_inertia_roll", False),
    ("without payload", "apparent_inertia_pitch"): ("apparent_inertia_pitch", False),
    ("without payload", "apparent_inertia_yaw"): ("apparent_inertia_yaw", False),
    ("with payload", "apparent_mass_pitch"): ("apparent_vert", True),
    ("with payload", "apparent_mass_yaw"): ("apparent_lat", True),
    ("with payload", "dynamic_centre_pitch_horizontal"): ("dc_pitch_x", True),
    ("with payload", "dynamic_centre_pitch_vertical"): ("dc_pitch_z", True),
    ("with payload", "dynamic_centre_yaw_horizontal"): ("dc_yaw_x", True),
    ("with payload", "dynamic_centre_yaw_vertical"): ("dc_yaw_z", True),
    ("with payload", "apparent_inertia_pitch"): ("apparent_inertia_pitch", True),
    ("with payload", "apparent_inertia_yaw"): ("apparent_inertia_yaw", True),
}

_R3_WHY = {
    "mass": ("gas and fin air at 50 °F and the run-3 altitude; R3's 114.04 slug needs an air "
             "density about 17 % higher (or more air in the envelope) than its stated conditions give"),
    "added_long": "Lamb k1 of the spheroid of the BJ-profile hull, +50 % as R3 states",
    "added_lat": "rudder: strip (chord-cylinder) value of the 40 x 22.4 ft rudder",
    "added_vert": "horizontal fins at 80 % of the rudder's dimensions, strip value",
}


def r3_table_ii_rows() -> pd.DataFrame:
    """R3 Table II next to the computed values (both payload cases).

    Returns
    -------
    pandas.DataFrame
        Columns ``row, column, published, computed, unit, rel_error``.
    """
    out = []
    for r in published.table("R3", "II").itertuples():
        key = (r.row, r.column)
        if key not in _R3_MAP:
            continue
        attr, pay = _R3_MAP[key]
        c = float(getattr(r3_mass_characteristics(pay), attr))
        rel = abs(c - r.value) / abs(r.value) if r.value else abs(c - r.value)
        out.append((r.row, r.column, r.value, c, r.unit, rel))
    return pd.DataFrame(out, columns=["row", "column", "published", "computed", "unit", "rel_error"])


def r3_inertia_gap_radius() -> dict[str, float]:
    """Distance from the mass centre at which R3's physical-mass surplus would explain its inertias.

    ``sqrt((I_R3 - I_model) / (M_R3 - M_model))`` without payload, for pitch and
    yaw: if the mass R3 counts beyond this model sat at one distance, that is the
    distance its inertia surplus requires.

    Returns
    -------
    dict
        ``pitch_ft``, ``yaw_ft``, and ``half_length_ft`` (half the hull length) for scale.
    """
    mc = r3_mass_characteristics(False)

    def pub(col):
        return published.value("R3", "II", "without payload", col)

    dm = pub("physical_mass") - float(mc.mass)
    return dict(pitch_ft=float(np.sqrt((pub("inertia_pitch") - float(mc.inertia_pitch)) / dm)),
                yaw_ft=float(np.sqrt((pub("inertia_yaw") - float(mc.inertia_yaw)) / dm)),
                half_length_ft=0.5 * float(r3_body().length_ft))


def r3_explanations() -> dict[str, str]:
    """Quantified reasons for the R3 Table II gaps (densities and inertia radii).

    Returns
    -------
    dict
        Keys ``mass``, ``added_long``, ``inertia``.
    """
    d = r3_density_diagnostic()["ratio"]
    g = r3_inertia_gap_radius()
    mass_r = d["implied by physical mass (no payload)"]
    sl = d["sea-level standard pressure, 50 °F"]
    return {
        "mass": (f"at the stated conditions (run-3 altitude pressure, 50 °F) the 88 % helium hull, "
                 f"helium horizontals and air-filled rudder fall short: R3's 114.04 slug needs "
                 f"{mass_r:.2f} times that air density, more than sea-level pressure at 50 °F gives "
                 f"({sl:.2f}), so R3 counts more envelope contents than its stated fill"),
        "added_long": (f"Lamb k1 of the equivalent spheroid, +50 % as R3 states; R3's 22.00 slug implies "
                       f"{d['implied by longitudinal add. mass, +50 %']:.2f} times the stated density with "
                       f"the allowance, {d['implied by longitudinal add. mass, no allowance']:.2f} without "
                       f"it (its physical mass implies {mass_r:.2f}): as in R1 Table VII the allowance "
                       f"does not appear to be in the number"),
        "inertia": (f"R3's physical pitch and yaw inertias exceed these by as much as its mass surplus "
                    f"would give at {g['pitch_ft']:.0f} / {g['yaw_ft']:.0f} ft from the mass centre, about "
                    f"the hull's half length {g['half_length_ft']:.0f} ft: R3 places more weight at the "
                    f"ends than Table III's breakdown placed here (hull group on the shell, tails at "
                    f"their centroids); vertical offsets depend on the same placement"),
    }


@register("R3", "II")
def r3_table_ii() -> list[Comparison]:
    """R3 Table II: the test balloon's mass characteristics from its Table I geometry."""
    rows = []
    why_q = r3_explanations()
    for r in r3_table_ii_rows().itertuples():
        attr = _R3_MAP[(r.row, r.column)][0]
        if attr.endswith("_z") or "inertia" in attr or "product" in attr:
            # small vertical offsets (1.7-6.6 ft): relative errors are large by construction
            tol = 3.0 if attr.endswith("_z") else 1.0
            why = why_q["inertia"]
        elif attr in ("mass", "apparent_vert", "apparent_lat"):
            tol = 0.20
            why = why_q["mass"]
        elif attr == "added_long":
            tol = 0.25
            why = why_q["added_long"]
        else:
            tol = 0.10
            why = _R3_WHY.get(attr, "centres follow the hull-profile volume centre and the fin centroids")
        item = f"{r.row} {r.column}"
        rows.append(Comparison("R3", "II", item, r.published, r.computed, r.unit, tol,
                               why if r.rel_error > 0.02 else ""))
    return rows


def r3_summary() -> dict[str, float]:
    """A few derived numbers of the R3 test balloon for the chapter's prose.

    Returns
    -------
    dict
        Hull length (ft), centre of hull volume (ft aft of the bow), equivalent fineness.
    """
    body = r3_body()
    ints = mass.HullProfile(body.k_l).integrals(1.0)
    length = float(body.length_ft)
    return dict(length_ft=length, x_volume_ft=ints["x_volume"] * length,
                fineness_equivalent=float(mass.equivalent_fineness_ratio(length, float(body.volume_ft3))),
                confluence_x_ft=r3_confluence_point(body)[0], density=float(
                    mass.air_density_at_temperature(
                        published.value("R3", "IX", "equilibrium", "ALTITUDE"), R3_TEMPERATURE_F)))




def table_xii_systems_inputs() -> pd.DataFrame:
    """The eight selected R1 systems (Table XII): shape, volume, altitude, balloon weight.

    Returns
    -------
    pandas.DataFrame
        Index: system key; columns ``shape, volume_ft3, altitude_ft, weight_lb``.
    """
    t = published.wide("R1", "XII")
    shape = ["gac1649_thin" if k.startswith("gac1649") else k.split("_")[0] for k in t.index]
    return pd.DataFrame({"shape": shape, "volume_ft3": t["hull_volume_ft3"].to_numpy(),
                         "altitude_ft": t["altitude_ft"].to_numpy(),
                         "weight_lb": t["balloon_weight_lb"].to_numpy()}, index=t.index)


# ---------------------------------------------------------------------------
# diagnostics: what Table VII and R3 Table II imply about the tails and densities


def plate_added_mass_bound(walls: int = 1) -> float:
    """Largest potential-flow added mass of a flat plate of given area, over all aspect ratios.

    Over the elliptic plates of :func:`tbal.mass.plate_added_mass` (the circular
    disk, ``(8/3) rho a³``, is the maximum of the free plate: ``0.479 rho A^1.5``);
    a fin on the hull (``walls=1``) is half of the plate of twice its area made
    with its mirror image, ``0.677 rho A^1.5``.

    Parameters
    ----------
    walls : int
        0 (free plate) or 1 (fin on the hull); the two-dimensional case (2) has no bound.

    Returns
    -------
    float
        ``max m / (rho A^1.5)`` (dimensionless).

    Raises
    ------
    ValueError
        For ``walls`` not 0 or 1.
    """
    from scipy.optimize import minimize_scalar

    if walls not in (0, 1):
        raise ValueError(f"walls must be 0 or 1 (the strip case has no bound); got {walls!r}")
    res = minimize_scalar(lambda lg: -float(mass.plate_added_mass(1.0, 10.0**lg, 1.0, walls=walls)),
                          bounds=(-2.0, 2.0), method="bounded", options={"xatol": 1e-8})
    return float(-res.fun)


def _tail_groups(body: mass.Body) -> tuple[list[mass.Fin], list[mass.Fin]]:
    return ([f for f in body.fins if f.normal == "z"], [f for f in body.fins if f.normal == "y"])


@lru_cache(maxsize=1)
def table_vii_tail_diagnostic() -> pd.DataFrame:
    """The tail added masses and centres that R1 Table VII's own columns imply.

    For every row the hull part is Lamb's (``k2`` of the equal-volume, equal-length
    spheroid on the displaced air, resolved at the Vee's hull angle); what the
    vertical (lateral) additional mass holds beyond it is the horizontal
    (vertical) tail's share.  The mass-weighted centres then give the tail's own
    centre: ``x_tail = (M_a x_CA - M_hull x_hull) / M_tail`` and, since the hull's
    additional mass lies on the axis, ``z_tail = M_a z_CA / M_tail``.  Each tail
    mass is also expressed per surface as ``m / (rho A^1.5)`` (``A`` the Table XV
    projected area of one surface) next to the potential-flow maximum of any flat
    plate on the hull, :func:`plate_added_mass_bound` ``(walls=1)``, and as the
    aspect ratio at which the strip (chord-cylinder) rule ``(pi/4) rho c² b`` would
    give it.  The depth below the axis of everything but the structure (gas and
    fin air) follows from the mass centre: ``(M z_MC - m_s z_CG) / (M - m_s)``.

    Returns
    -------
    pandas.DataFrame
        Index: Table VII row.  ``*_r1`` columns are implied by Table VII, ``*_model``
        are this package's (:func:`table_vii_computed`).
    """
    w = published.wide("R1", "VII")
    comp = table_vii_computed()
    cases = table_vii_cases()
    bound = plate_added_mass_bound(1)
    out = {}
    for row in w.index:
        p, c, shp = w.loc[row], comp.loc[row], cases.loc[row, "shape"]
        body = mass.body_from_shape(shp, p["volume"], table_vii_layout(shp))
        rho = float(atmosphere.density(p["altitude"]))
        phi = np.radians(body.half_angle_deg)
        k1, k2, _ = mass.added_mass_coefficients(float(c["fineness_ratio_equivalent"]))
        m_air = rho * p["volume"]
        hull_vert = m_air * k2
        hull_lat = m_air * (k1 * np.sin(phi) ** 2 + k2 * np.cos(phi) ** 2)
        x_hull = mass.HullProfile(body.k_l).integrals(1.0)["x_volume"] * float(body.length_ft) * np.cos(phi)
        hor, ver = _tail_groups(body)
        d = {}
        for tag, pub_m, pub_x, pub_z, hull, fins, mod_m, mod_x, mod_z in (
                ("vert", p["added_vert"], p["ca_pitch_x"], p["ca_pitch_z"], hull_vert, hor,
                 c["added_vert"], c["ca_pitch_x"], c["ca_pitch_z"]),
                ("lat", p["added_lat"], p["ca_yaw_x"], p["ca_yaw_z"], hull_lat, ver,
                 c["added_lat"], c["ca_yaw_x"], c["ca_yaw_z"])):
            n = sum(int(f.count) for f in fins)
            area = float(np.asarray(fins[0].area_ft2))
            walls = int(fins[0].walls)
            for src, m_a, x_a, z_a in (("r1", pub_m, pub_x, pub_z), ("model", mod_m, mod_x, mod_z)):
                m_t = m_a - hull
                d[f"tail_{tag}_{src}"] = m_t
                d[f"tail_{tag}_x_{src}"] = (m_a * x_a - hull * x_hull) / m_t
                d[f"tail_{tag}_z_{src}"] = m_a * z_a / m_t
                coef = m_t / (n * rho * area**1.5)
                d[f"coef_{tag}_{src}"] = coef
            d[f"hull_{tag}"] = hull
            d[f"bound_{tag}"] = bound if walls == 1 else np.nan
            d[f"strip_ar_{tag}"] = (np.pi / 4.0 / d[f"coef_{tag}_r1"]) ** 2 if walls == 1 else np.nan
        ms = p["weight"] / G0_FPS2
        d["rest_z_r1"] = (p["mass"] * p["mc_z"] - ms * p["cg_z"]) / (p["mass"] - ms)
        d["rest_z_model"] = (c["mass"] * c["mc_z"] - float(c["structure_mass"]) * p["cg_z"]) / (
            c["mass"] - float(c["structure_mass"]))
        d["fin_z_model"] = float(np.asarray(ver[0].z_ft))
        d["stern_radius_ft"] = float(body.radius_ft(float(np.asarray(ver[0].x_ft)) / float(body.length_ft)))
        d["length_ft"] = float(body.length_ft)
        out[row] = d
    return pd.DataFrame.from_dict(out, orient="index")


def vee_implied_hull_angle_deg() -> pd.Series:
    """Angle of each Vee hull to the flight direction implied by Table VII's longitudinal masses.

    Solves ``k1 cos²θ + k2 sin²θ = M_long / (rho V)`` with Lamb's coefficients of the
    equivalent spheroid of one hull (no boundary-layer allowance, as in the
    single-hull rows).

    Returns
    -------
    pandas.Series
        θ, deg, per Vee row of Table VII.
    """
    w = published.wide("R1", "VII")
    comp = table_vii_computed()
    out = {}
    for row in [r for r in w.index if r.startswith("Vee")]:
        k1, k2, _ = mass.added_mass_coefficients(float(comp.loc[row, "fineness_ratio_equivalent"]))
        ratio = w.loc[row, "added_long"] / (float(atmosphere.density(w.loc[row, "altitude"])) * w.loc[row, "volume"])
        out[row] = float(np.degrees(np.arcsin(np.sqrt((ratio - k1) / (k2 - k1)))))
    return pd.Series(out, name="theta_deg")


def r3_density_diagnostic() -> pd.DataFrame:
    """Air densities that R3 Table II's masses imply, against the stated conditions.

    With R3's 88 % helium / 12 % air hull and the fin filling of
    :func:`r3_mass_characteristics`, the physical mass without payload fixes the
    density, ``rho = (M - W/g) / sum(fill fraction x volume)``; Lamb's ``k1`` of
    the equivalent spheroid fixes it from the longitudinal additional mass,
    ``rho = M_long / ((1 + a) k1 V)``, for the allowance ``a`` = 0.5 (as R3
    states) and 0.

    Returns
    -------
    pandas.DataFrame
        Index: source; columns ``density`` (slug/ft³) and ``ratio`` to the density
        of the stated conditions (run-3 altitude pressure, 50 °F).
    """
    mc = r3_mass_characteristics(False)
    body = r3_body()
    ms = published.value("R3", "III", "total balloon weight", "weight") / G0_FPS2
    rho = float(mass.air_density_at_temperature(
        published.value("R3", "IX", "equilibrium", "ALTITUDE"), R3_TEMPERATURE_F))
    fill = (float(mc.gas_mass) + float(mc.tail_air_mass)) / rho  # ft³ of air-equivalent
    k1 = float(mass.added_mass_coefficients(float(mc.fineness_ratio_equivalent)).k1)
    vol = float(body.volume_ft3)
    m_long = published.value("R3", "II", "additional", "mass_longitudinal")
    rows = {
        "stated: run-3 altitude pressure, 50 °F": rho,
        "sea-level standard pressure, 50 °F": float(mass.air_density_at_temperature(0.0, R3_TEMPERATURE_F)),
        "implied by physical mass (no payload)": (published.value("R3", "II", "without payload",
                                                                  "physical_mass") - ms) / fill,
        "implied by longitudinal add. mass, +50 %": m_long / (1.5 * k1 * vol),
        "implied by longitudinal add. mass, no allowance": m_long / (k1 * vol),
    }
    df = pd.DataFrame({"density": pd.Series(rows)})
    df["ratio"] = df["density"] / rho
    return df


def table_vii_dynamic_centre_residual() -> pd.DataFrame:
    """Check of R1 Fig. 34's relation on Table VII's own columns.

    ``DC = (M MC + M_a CA) / (M + M_a)`` for each plane and coordinate, with the
    table's printed masses and centres; the residual is the printed dynamic centre
    minus that mean.

    Returns
    -------
    pandas.DataFrame
        Index: Table VII row; columns ``dc_pitch_x, dc_pitch_z, dc_yaw_x, dc_yaw_z`` (ft).
    """
    w = published.wide("R1", "VII")
    out = pd.DataFrame(index=w.index)
    for plane, m_a in (("pitch", "added_vert"), ("yaw", "added_lat")):
        for ax in ("x", "z"):
            mean = (w["mass"] * w[f"mc_{ax}"] + w[m_a] * w[f"ca_{plane}_{ax}"]) / (w["mass"] + w[m_a])
            out[f"dc_{plane}_{ax}"] = w[f"dc_{plane}_{ax}"] - mean
    return out


def inertia_roll_check() -> pd.DataFrame:
    """R1's additional roll inertias against the tail added masses that Table VII implies.

    The hull (a body of revolution) adds no roll inertia, so the additional roll
    inertia is the tails' alone: ``sum m_t (arm² + span²/12)`` with the arm the
    lateral (horizontal tails) or vertical (fin) distance of the centroid from the
    axis.  Replacing each group's added mass by Table VII's
    (:func:`table_vii_tail_diagnostic`) at the model's arms isolates the part of
    the gap due to the tail masses; the remaining ratio measures the arms.

    Returns
    -------
    pandas.DataFrame
        Index: moment-of-inertia row; columns ``published``, ``model``,
        ``with_r1_tail_masses`` (slug ft²), ``arm_r1_ft`` (the single arm that
        gives R1's value with Table VII's tail masses) and ``arm_model_ft``
        (the model's rms arm, span term included).
    """
    diag = table_vii_tail_diagnostic()
    comp = table_vii_computed()
    out = {}
    for row in published.wide("R1", "inertia").index:
        c, d = comp.loc[row], diag.loc[row]
        shp = table_vii_cases().loc[row, "shape"]
        lay = table_vii_layout(shp)
        body = mass.body_from_shape(shp, c["volume_ft3"], lay)
        rho = float(atmosphere.density(c["altitude_ft"]))
        parts = {"z": [0.0, 0.0], "y": [0.0, 0.0]}  # normal -> [mass, inertia]
        for f in body.fins:
            walls = 2 if lay.tail_method == "strip" else int(f.walls)
            chord, span = float(np.asarray(f.chord_ft)), float(np.asarray(f.span_ft))
            ma = int(f.count) * float(mass.plate_added_mass(float(np.asarray(f.area_ft2)), span / chord,
                                                            rho, walls=walls))
            arm = float(np.asarray(f.y_ft)) if f.normal == "z" else float(np.asarray(f.z_ft))
            parts[f.normal][0] += ma
            parts[f.normal][1] += ma * (arm**2 + span**2 / 12.0)
        scaled = (parts["z"][1] * d["tail_vert_r1"] / parts["z"][0]
                  + parts["y"][1] * d["tail_lat_r1"] / parts["y"][0])
        pub = published.value("R1", "inertia", row, "additional_roll")
        m_r1 = d["tail_vert_r1"] + d["tail_lat_r1"]
        out[row] = dict(published=pub, model=float(c["added_inertia_roll"]), with_r1_tail_masses=scaled,
                        arm_r1_ft=float(np.sqrt(pub / m_r1)),
                        arm_model_ft=float(np.sqrt((parts["z"][1] + parts["y"][1])
                                                   / (parts["z"][0] + parts["y"][0]))))
    return pd.DataFrame.from_dict(out, orient="index")


def inertia_pitch_yaw_check() -> pd.DataFrame:
    """R1's additional pitch and yaw inertias rebuilt with Table VII's tail masses and centres.

    The model's hull term (Lamb's ``k'`` on the displaced spheroid's inertia) plus
    the hull's and the tails' additional masses times their squared arms to the
    centre of additional mass, with the tail masses, tail centres and centres of
    additional mass that Table VII's columns imply
    (:func:`table_vii_tail_diagnostic`), the chord term ``c²/32`` of the model's
    planform.  What remains of the gap then belongs to the hull term or the
    reference point.

    Returns
    -------
    pandas.DataFrame
        Index: moment-of-inertia row; columns ``{pitch,yaw}_published``,
        ``{pitch,yaw}_model`` and ``{pitch,yaw}_with_r1_tails`` (slug ft²),
        ``hull_rotation`` (the model's ``k'`` term, slug ft²), ``hull_rotation_r1``
        (that term less the mean excess of pitch and yaw over R1), ``k_rot_model``,
        ``k_rot_r1`` (the ``k'`` that R1's hull term corresponds to),
        ``fineness_for_k_rot_r1`` (where Lamb's ``k'`` takes that value) and
        ``fineness_model`` (the equivalent spheroid's).
    """
    from scipy.optimize import brentq

    diag = table_vii_tail_diagnostic()
    comp = table_vii_computed()
    w = published.wide("R1", "VII")
    out = {}
    for row in published.wide("R1", "inertia").index:
        c, d, p = comp.loc[row], diag.loc[row], w.loc[row]
        shp = table_vii_cases().loc[row, "shape"]
        body = mass.body_from_shape(shp, c["volume_ft3"], table_vii_layout(shp))
        length, f = float(body.length_ft), float(c["fineness_ratio_equivalent"])
        m_air = float(atmosphere.density(c["altitude_ft"])) * c["volume_ft3"]
        k_rot = float(mass.added_mass_coefficients(f).k_rot)
        hull_rot = k_rot * m_air * ((0.5 * length) ** 2 + (0.5 * length / f) ** 2) / 5.0
        x_hull = mass.HullProfile(body.k_l).integrals(1.0)["x_volume"] * length
        hor, ver = _tail_groups(body)
        res = dict(hull_rotation=hull_rot)
        for axis, tag, ca, fins in (("pitch", "vert", p["ca_pitch_x"], hor), ("yaw", "lat", p["ca_yaw_x"], ver)):
            chord2 = float(np.asarray(fins[0].chord_ft)) ** 2
            res[f"{axis}_published"] = published.value("R1", "inertia", row, f"additional_{axis}")
            res[f"{axis}_model"] = float(c[f"added_inertia_{axis}"])
            res[f"{axis}_with_r1_tails"] = (hull_rot + d[f"hull_{tag}"] * (x_hull - ca) ** 2
                                            + d[f"tail_{tag}_r1"] * ((d[f"tail_{tag}_x_r1"] - ca) ** 2
                                                                     + chord2 / 32.0))
        excess = 0.5 * sum(res[f"{a}_with_r1_tails"] - res[f"{a}_published"] for a in ("pitch", "yaw"))
        res["hull_rotation_r1"] = hull_rot - excess
        res["k_rot_model"] = k_rot
        res["k_rot_r1"] = k_rot * res["hull_rotation_r1"] / hull_rot
        res["fineness_for_k_rot_r1"] = float(brentq(
            lambda ff: float(mass.added_mass_coefficients(ff).k_rot) - res["k_rot_r1"], 1.0001, 50.0))
        res["fineness_model"] = f
        out[row] = res
    return pd.DataFrame.from_dict(out, orient="index")
