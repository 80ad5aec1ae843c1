"""R2 (Langley, 1973): aerostatics (Table II), masses and inertias (Table III), Fig. 15 slope."""

from __future__ import annotations

from .. import langley, published
from ..atmosphere import M_AIR
from ..scorecard import Comparison, register
from ..units import G0_MS2

_N_SEGMENTS = 35


def _gas():
    x, r = langley.hull_table()
    return langley.gas_properties(x, r, langley.gas_density(), _N_SEGMENTS)


@register("R2", "II")
def table_ii() -> list[Comparison]:
    """R2 Table II from the Table I geometry and the perfect-gas law at standard conditions."""
    x, _ = langley.hull_table()
    gas = _gas()
    rho_air = langley.gas_density(molar_mass_kg_kmol=M_AIR)
    rho_he = langley.gas_density()
    buoy = (rho_air - rho_he) * G0_MS2 * gas.volume_m3
    v = lambda row: published.value("R2", "II", row, {  # noqa: E731
        "volume": "V_b", "gas_mass": "m_g", "center_of_buoyancy": "b", "buoyancy": "B",
        "reference_length": "c_bar"}[row])
    return [
        Comparison("R2", "II", "V_b from Table I (35 frustums)", v("volume"), gas.volume_m3, "m³", 0.01),
        Comparison("R2", "II", "m_g = ρ_He V_b (Table I volume)", v("gas_mass"), gas.mass_kg, "kg", 0.01),
        Comparison("R2", "II", "b: centroid of the Table I volume", v("center_of_buoyancy"), gas.centroid_m, "m",
                   0.02),
        Comparison("R2", "II", "B = (ρ_air − ρ_He) g V_b at 288.15 K", v("buoyancy"), buoy, "N", 0.05,
                   f"R2 does not give the test temperature; both densities scale as 1/T, so the measured "
                   f"{v('buoyancy'):.0f} N matches the Table I volume at about "
                   f"{langley.STANDARD_TEMPERATURE_K * buoy / v('buoyancy'):.0f} K, and R2 quotes "
                   f"{100 * published.value('R2', 'text', 'aerostatic', 'scatter_B'):.1f} % scatter in B "
                   "from ambient temperature"),
        Comparison("R2", "II", "c̄: last station of Table I", v("reference_length"), float(x[-1]), "m", 0.005),
    ]


_COLUMNS = ("analytical", "experimental", "best_estimate")


def _components(col: str) -> langley.MassComponents:
    def g(row):
        try:
            return published.value("R2", "III", row, col)
        except (KeyError, ValueError):
            # R2 leaves the experimental I_yy,g blank and uses the analytical value (eqs 18-23)
            return published.value("R2", "III", row, "analytical")

    return langley.MassComponents(
        g("m_s"), g("a"), g("I_xx_s"), g("I_yy_s"), g("m_g"), g("b"), g("I_xx_g"), g("I_yy_g"),
        g("m_x_a"), g("m_y_a"), g("c"), g("I_xx_a"), g("I_yy_a"))


@register("R2", "III")
def table_iii() -> list[Comparison]:
    """R2 Table III: analytical gas column from Table I, eq. 8, and the totals by eqs 21-23."""
    gas = _gas()

    def p(row, col="analytical"):
        return published.value("R2", "III", row, col)

    rows = [
        Comparison("R2", "III", "analytical b (gas centroid)", p("b"), gas.centroid_m, "m", 0.03),
        Comparison("R2", "III", "analytical m_g", p("m_g"), gas.mass_kg, "kg", 0.05,
                   "R2's analytical m_g implies 18.2 m³ at standard helium density, 4 % below both its "
                   "measured 19.0 m³ and the 18.9 m³ of Table I's frustums"),
        Comparison("R2", "III", "analytical I_xx,g", p("I_xx_g"), gas.i_xx_kg_m2, "kg m²", 0.05,
                   "follows the 4 % smaller gas mass; the radius of gyration agrees to 0.5 %"),
        Comparison("R2", "III", "analytical I_yy,g", p("I_yy_g"), gas.i_yy_kg_m2, "kg m²", 0.03,
                   "R2's smaller analytical gas mass (see m_g) more than accounts for the 2 %"),
    ]
    rho = langley.gas_density(molar_mass_kg_kmol=M_AIR)
    k1 = published.value("R2", "text", "apparent_mass", "k1")
    vb = published.value("R2", "II", "volume", "V_b")
    rows.append(Comparison("R2", "III", "m_x,a = k1 ρ V_b (eq. 8)", p("m_x_a"),
                           langley.axial_apparent_mass(vb, rho, k1), "kg", 0.01))
    rows += _lateral_apparent_mass(p)
    for col in _COLUMNS:
        tot = langley.combine(_components(col)).to_frame()["value"]
        for row, tol in (("l_x", 0.01), ("m_x_t", 0.01), ("m_y_t", 0.01), ("I_xx", 0.01), ("I_yy", 0.01)):
            rows.append(Comparison("R2", "III", f"{col} {row} (eqs 21-23)", p(row, col), float(tot[row]),
                                   published.table("R2", "III").query("row == @row").unit.iloc[0].replace("m2", "m²"), tol))
    return rows


def _lateral_apparent_mass(p) -> list[Comparison]:
    """Lateral apparent mass by Lamb's spheroid plus a fin strip term, assumed fin geometry."""
    x, r = langley.hull_table()
    rho = langley.gas_density(molar_mass_kg_kmol=M_AIR)
    le, span = langley.ASSUMED_FIN_ROOT_LEADING_EDGE_M, langley.ASSUMED_FIN_TIP_SEMISPAN_M

    def lat_for(s):
        return langley.lateral_apparent_mass(x, r, rho, le, s, n_segments=_N_SEGMENTS)

    lat, lo, hi = lat_for(span), lat_for(span - 0.2), lat_for(span + 0.2)
    vol = langley.gas_properties(x, r, 1.0, _N_SEGMENTS)
    hull_about_c = lat.k_prime * rho * vol.i_yy_kg_m2 + lat.hull_kg * (vol.centroid_m - p("c")) ** 2
    # fins carrying the rest of R2's m_y,a with R2's c: least inertia when concentrated at their centroid
    fin_mass = p("m_y_a") - lat.hull_kg
    fin_station = (p("m_y_a") * p("c") - lat.hull_kg * vol.centroid_m) / fin_mass
    bound = hull_about_c + fin_mass * (fin_station - p("c")) ** 2
    geo = ("estimate, not R2's method: R2 used the two-section procedure of its ref. 14 (not available) and "
           "prints no fin dimensions; here Lamb's k2, k' of the equal-volume spheroid plus a slender-body "
           f"strip term for fins with an assumed root leading edge at {le:g} m and tip semispan {span:g} m")
    return [
        Comparison("R2", "III", "analytical m_y,a (spheroid + fin strips, assumed fins)", p("m_y_a"),
                   lat.m_y_a_kg, "kg", 0.15,
                   geo + f"; ±0.2 m of semispan moves m_y,a by {lo.m_y_a_kg - lat.m_y_a_kg:+.1f}/"
                   f"{hi.m_y_a_kg - lat.m_y_a_kg:+.1f} kg"),
        Comparison("R2", "III", "analytical c (spheroid + fin strips, assumed fins)", p("c"), lat.c_m, "m", 0.10,
                   geo + f"; ±0.2 m of semispan moves c by {lo.c_m - lat.c_m:+.2f}/{hi.c_m - lat.c_m:+.2f} m"),
        Comparison("R2", "III", "analytical I_yy,a (spheroid + fin strips, assumed fins)", p("I_yy_a"),
                   lat.i_yy_a_kg_m2, "kg m²", 1.0,
                   geo + f"; with this hull term (the whole spheroid, {hull_about_c:.0f} kg m² about R2's c) any "
                   f"fins giving R2's m_y,a and c have I_yy,a ≥ {bound:.0f} kg m² (all fin added mass at "
                   f"{fin_station:.2f} m), so the gap is in the hull term, not the fin geometry: R2's sectioned "
                   "hull must contribute much less (sensitivity table in the chapter)"),
    ]


@register("R2", "text")
def fig_15_slope() -> list[Comparison]:
    """Measured C_Lα at α_t = 0 quoted in the text, from R2's fitted C_L polynomial."""
    poly = langley.published_polynomials()
    return [Comparison("R2", "text", "C_Lα at α_t = 0 from the Fig. 15 fit",
                       published.value("R2", "text", "tow_fit", "CL_alpha_at_alpha_0"),
                       float(poly.slopes(0.0)[0]), "1/rad", 0.02,
                       "the printed 0.82 is the polynomial's slope at α₀ = 0.023 rad; at α_t = 0 it is 1 % less")]
