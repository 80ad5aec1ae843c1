"""Explanations attached to the R2 scorecard rows (:mod:`tbal.reproductions.r2_langley`).

Plain strings, or ``str.format`` templates filled with computed numbers by the
row-building code.
"""

from __future__ import annotations

__all__ = [
    "BUOYANCY_TEMPERATURE",
    "ANALYTICAL_GAS_MASS",
    "ANALYTICAL_ROLL_INERTIA",
    "ANALYTICAL_PITCH_INERTIA",
    "LATERAL_GEOMETRY",
    "LATERAL_MASS",
    "LATERAL_CENTROID",
    "LATERAL_INERTIA",
    "FIG_15_SLOPE",
]

#: Table II buoyancy: fields ``measured_n``, ``matching_k``, ``scatter_pct``.
BUOYANCY_TEMPERATURE = (
    "R2 does not give the test temperature; both densities scale as 1/T, so the measured "
    "{measured_n:.0f} N matches the Table I volume at about {matching_k:.0f} K, and R2 quotes "
    "{scatter_pct:.1f} % scatter in B from ambient temperature")
ANALYTICAL_GAS_MASS = (
    "R2's analytical m_g implies 18.2 m³ at standard helium density, 4 % below both its "
    "measured 19.0 m³ and the 18.9 m³ of Table I's frustums")
ANALYTICAL_ROLL_INERTIA = "follows the 4 % smaller gas mass; the radius of gyration agrees to 0.5 %"
ANALYTICAL_PITCH_INERTIA = "R2's smaller analytical gas mass (see m_g) more than accounts for the 2 %"
#: the assumed fin geometry: fields ``le`` (root leading edge, m), ``span`` (tip semispan, m).
LATERAL_GEOMETRY = (
    "estimate, not R2's method: R2 used the two-section procedure of its ref. 14 (not available) and "
    "prints no fin dimensions; here Lamb's k2, k' of the equal-volume spheroid plus a slender-body "
    "strip term for fins with an assumed root leading edge at {le:g} m and tip semispan {span:g} m")
#: appended to LATERAL_GEOMETRY: fields ``lo``, ``hi`` (kg).
LATERAL_MASS = "; ±0.2 m of semispan moves m_y,a by {lo:+.1f}/{hi:+.1f} kg"
#: appended to LATERAL_GEOMETRY: fields ``lo``, ``hi`` (m).
LATERAL_CENTROID = "; ±0.2 m of semispan moves c by {lo:+.2f}/{hi:+.2f} m"
#: appended to LATERAL_GEOMETRY: fields ``hull_about_c``, ``bound`` (kg m²), ``fin_station`` (m).
LATERAL_INERTIA = (
    "; with this hull term (the whole spheroid, {hull_about_c:.0f} kg m² about R2's c) any "
    "fins giving R2's m_y,a and c have I_yy,a ≥ {bound:.0f} kg m² (all fin added mass at "
    "{fin_station:.2f} m), so the gap is in the hull term, not the fin geometry: R2's sectioned "
    "hull must contribute much less (sensitivity table in the chapter)")
FIG_15_SLOPE = "the printed 0.82 is the polynomial's slope at α₀ = 0.023 rad; at α_t = 0 it is 1 % less"
