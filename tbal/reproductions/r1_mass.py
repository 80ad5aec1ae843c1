"""R1 §III mass characteristics (Table VII, moment-of-inertia table) and the R3 Table II cross-check."""

from __future__ import annotations

import dataclasses
from functools import lru_cache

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

# column -> (tolerance, explanation when worse than 2 %)
_VII_TOL = {
    "mass": (0.01, ""),
    "mc_x": (0.03, "gas and fin air placed at the profile's volume centroid and the fin centroids "
                   "(R1 Figs 25-28 that locate them are illegible)"),
    "added_long": (0.03, ""),
    "added_vert": (0.10, "hull: Lamb k2 of the equal-volume, equal-length spheroid; horizontal tails: "
                         "chord-cylinder (strip) value on the Table XV plan areas with aspect ratio "
                         "0.56 (R3's BJ proportions); R1's Fig. 33 tail values are larger"),
    "added_lat": (0.12, "the vertical fins carry in R1 about 1.5 times the added mass per unit area "
                        "of its horizontal fins, more than strip theory gives for the Table XV areas"),
    "ca_pitch_x": (0.08, "follows the smaller tail added mass (tail aft of the hull centre)"),
    "ca_yaw_x": (0.10, "follows the smaller vertical-fin added mass"),
    "dc_pitch_x": (0.07, "weighted mean of mass centre and centre of additional mass: carries both"),
    "dc_yaw_x": (0.09, "weighted mean of mass centre and centre of additional mass: carries both"),
    "mc_z": (0.40, "small offsets (3-9 ft) set by where the fin air sits below the axis: here at the "
                   "fin centroid on the stern profile, lower than R1's (not printed)"),
    "ca_yaw_z": (0.60, "fin centroid depth below the axis from the assumed planform and stern profile"),
    "dc_pitch_z": (0.55, "carries the mass-centre depth (small offset, 1-4 ft)"),
    "dc_yaw_z": (0.55, "carries the mass-centre and fin depths (small offsets)"),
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


@register("R1", "VII")
def table_vii_mass() -> list[Comparison]:
    """R1 Table VII mass columns: total mass, centres, additional masses, dynamic centres."""
    comp = table_vii_computed()
    rows = []
    vee35 = vee_longitudinal_at_included_angle()
    for r in published.table("R1", "VII").itertuples():
        if r.column in _VII_SKIP:
            continue
        tol, why = _VII_TOL[r.column]
        c = float(comp.loc[r.row, r.column])
        if r.column == "added_long" and r.row.startswith("Vee"):
            tol = 0.6
            why = (f"R1's Vee value equals the hull coefficients resolved at the full 35° included "
                   f"angle ({vee35:.2f} slug at 75,000 ft³ against 44.04): the geometric 17.5° of "
                   f"each hull to the centre line is used here")
        err = abs(c - r.value) / abs(r.value)
        rows.append(Comparison("R1", "VII", f"{r.row} {r.column}", r.value, c, r.unit, tol,
                               why if err > 0.02 else ""))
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
            why = ("hull: Lamb's rotational coefficient k' on the equivalent spheroid; tails: strip "
                   "added mass at the fin centroids, about the centre of additional mass (R1 does "
                   "not state its reference point)")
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


@register("R3", "II")
def r3_table_ii() -> list[Comparison]:
    """R3 Table II: the test balloon's mass characteristics from its Table I geometry."""
    rows = []
    for r in r3_table_ii_rows().itertuples():
        attr = _R3_MAP[(r.row, r.column)][0]
        if attr.endswith("_z") or "inertia" in attr or "product" in attr:
            # small vertical offsets (1.7-6.6 ft): relative errors are large by construction
            tol = 3.0 if attr.endswith("_z") else 1.0
            why = ("vertical offsets and inertias depend on where Table III's weights and the tails "
                   "sit, which R3 does not give (placement assumed, see the chapter)")
        elif attr in ("mass", "apparent_vert", "apparent_lat"):
            tol = 0.20
            why = _R3_WHY["mass"]
        elif attr == "added_long":
            tol = 0.25
            why = _R3_WHY["added_long"]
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
