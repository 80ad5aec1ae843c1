"""R2 apparent mass: Lamb's coefficients, axial (eq. 8) and lateral estimates (SI).

Axial: R2 eq. 8, m_x,a = k1 ρ V_b.  Lateral: Lamb's coefficient k2
(translation) and k' (rotation) of the prolate spheroid of the hull's length
and volume, with a slender-body strip term for the tail fins,
ρπ(s − r²/s)² per unit length (the added mass of a circle with two flat fins
of semispan s, less that of the circle alone).  R2 used the two-section
procedure of its ref. 14, which is not available: this is an estimate in the
same spirit, and :func:`apparent_inertia_bound` shows how far any fin geometry
can move its pitch inertia.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..mass import added_mass_coefficients, equivalent_fineness_ratio
from ..validation import check_array, check_positive, check_range
from .inertia import check_hull, gas_properties

__all__ = [
    "lamb_coefficients",
    "axial_apparent_mass",
    "ApparentMass",
    "lateral_apparent_mass",
    "ASSUMED_FIN_ROOT_LEADING_EDGE_M",
    "ASSUMED_FIN_TIP_SEMISPAN_M",
    "ApparentInertiaBound",
    "apparent_inertia_bound",
]

#: Assumed station of the tail fins' root leading edge, m from the nose.  R2
#: prints no fin dimensions; 5.5 m puts the root at 72 % of the length, on
#: the aft cone (Table I station 18, the cone's start, is at 3.25 m).
ASSUMED_FIN_ROOT_LEADING_EDGE_M: float = 5.5
#: Assumed fin semispan (axis to tip) at the trailing edge, m (R2 prints none).
ASSUMED_FIN_TIP_SEMISPAN_M: float = 1.4


def lamb_coefficients(fineness_ratio: float | np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lamb's apparent-mass coefficients of a prolate spheroid.

    A thin wrapper of :func:`tbal.mass.added_mass_coefficients` (the one
    implementation in the package), kept for the R2 namespace.

    Parameters
    ----------
    fineness_ratio : float or array_like
        Length over diameter, > 1.

    Returns
    -------
    k1, k2, k_prime : ndarray or float
        Axial, lateral and rotational coefficients (fractions of the displaced
        mass and of the displaced fluid's moment of inertia).
    """
    f = check_array(fineness_ratio, "fineness_ratio", 1.0, lo_open=True)
    k = added_mass_coefficients(f)
    return k.k1, k.k2, k.k_rot


def axial_apparent_mass(
    volume_m3: float | np.ndarray, air_density_kg_m3: float, k1: float = 0.220
) -> float | np.ndarray:
    """Apparent mass for acceleration along the axis, R2 eq. 8: m_x,a = k1 ρ V_b.

    Parameters
    ----------
    volume_m3 : float or array_like
        Hull volume V_b, m³.
    air_density_kg_m3 : float
        Air density ρ, kg/m³.
    k1 : float
        Apparent-mass coefficient (R2: 0.220).

    Returns
    -------
    float or ndarray
        m_x,a, kg.
    """
    v = check_positive(volume_m3, "volume_m3", "m³")
    rho = float(check_positive(air_density_kg_m3, "air_density_kg_m3", "kg/m³"))
    k = float(check_range(k1, "k1", 0.0, 1.0))
    out = k * rho * v
    return float(out) if np.ndim(out) == 0 else out


@dataclass(frozen=True)
class ApparentMass:
    """Lateral apparent mass of the hull and tail fins.

    Parameters
    ----------
    m_y_a_kg : float
        Total lateral apparent mass m_y,a = m_z,a, kg.
    c_m : float
        Its centroid from the nose, m.
    i_yy_a_kg_m2 : float
        Apparent pitch (= yaw) inertia about that centroid, kg m².
    hull_kg : float
        Hull (spheroid) part of m_y,a, kg.
    tail_kg : float
        Tail-fin part of m_y,a, kg.
    k2 : float
        Lamb's lateral coefficient used for the hull.
    k_prime : float
        Lamb's rotational coefficient used for the hull.
    hull_centroid_m : float
        Centroid of the hull part (the hull volume's centroid) from the nose, m.
    hull_i_yy_kg_m2 : float
        Pitch inertia of the hull part about its own centroid, k' ρ I_yy,vol, kg m².
    """

    m_y_a_kg: float
    c_m: float
    i_yy_a_kg_m2: float
    hull_kg: float
    tail_kg: float
    k2: float
    k_prime: float
    hull_centroid_m: float = float("nan")
    hull_i_yy_kg_m2: float = float("nan")


def lateral_apparent_mass(
    stations_m: np.ndarray,
    radii_m: np.ndarray,
    air_density_kg_m3: float,
    fin_root_leading_edge_m: float,
    fin_tip_semispan_m: float,
    fin_trailing_edge_m: float | None = None,
    n_segments: int = 35,
) -> ApparentMass:
    """Two-section lateral apparent-mass estimate (R2 sketch 2).

    Section 1 (hull): Lamb's k2 and k' of the prolate spheroid with the hull's
    length and volume, applied to the displaced air's mass and moment of
    inertia, at the hull's centroid.  Section 2 (tail fins): strip integral
    of ρπ(s − r²/s)² over the fins, the fin semispan s growing linearly from
    the hull radius at the root leading edge to ``fin_tip_semispan_m`` at the
    trailing edge.

    Parameters
    ----------
    stations_m, radii_m : array_like
        Hull stations from the nose and radii, m.
    air_density_kg_m3 : float
        Air density, kg/m³.
    fin_root_leading_edge_m : float
        Station of the fins' root leading edge, m from the nose.
    fin_tip_semispan_m : float
        Fin semispan (axis to tip) at the trailing edge, m.
    fin_trailing_edge_m : float, optional
        Station of the fins' trailing edge (default: the last station).
    n_segments : int
        Slices for the hull integration.

    Returns
    -------
    ApparentMass
        m_y,a, c and I_yy,a with the hull and tail parts.
    """
    x, r = check_hull(stations_m, radii_m)
    rho = float(check_positive(air_density_kg_m3, "air_density_kg_m3", "kg/m³"))
    x_te = x[-1] if fin_trailing_edge_m is None else float(
        check_range(fin_trailing_edge_m, "fin_trailing_edge_m", x[0], x[-1], "m"))
    x_le = float(check_range(fin_root_leading_edge_m, "fin_root_leading_edge_m", x[0], x_te, "m"))
    if x_le >= x_te:
        raise ValueError("fin_root_leading_edge_m must lie ahead of fin_trailing_edge_m")
    r_le = float(np.interp(x_le, x, r))
    s_tip = float(check_array(fin_tip_semispan_m, "fin_tip_semispan_m", r_le, unit="m"))
    vol = gas_properties(x, r, 1.0, n_segments)
    length = x[-1] - x[0]
    # the spheroid of the hull's length and volume; the ratio is free of units
    fineness = equivalent_fineness_ratio(length, vol.volume_m3)
    _, k2, kp = added_mass_coefficients(fineness)
    m_hull = float(k2) * rho * vol.volume_m3
    i_hull = float(kp) * rho * vol.i_yy_kg_m2
    xq = np.linspace(x_le, x_te, 401)
    s = r_le + (s_tip - r_le) * (xq - x_le) / (x_te - x_le)
    rq = np.interp(xq, x, r)
    dm = rho * np.pi * (s - rq**2 / np.maximum(s, 1e-300)) ** 2
    m_tail = float(np.trapezoid(dm, xq))
    mx_tail = float(np.trapezoid(dm * xq, xq))
    total = m_hull + m_tail
    c = (m_hull * vol.centroid_m + mx_tail) / total
    i_tail = float(np.trapezoid(dm * (xq - c) ** 2, xq))
    i_tot = i_hull + m_hull * (vol.centroid_m - c) ** 2 + i_tail
    return ApparentMass(total, float(c), float(i_tot), m_hull, m_tail, float(k2), float(kp),
                        float(vol.centroid_m), float(i_hull))




@dataclass(frozen=True)
class ApparentInertiaBound:
    """Least lateral apparent pitch inertia of any fins that complete a stated m_y,a and c.

    Parameters
    ----------
    hull_about_c_kg_m2 : float
        The hull part's pitch inertia transferred to the stated centroid c, kg m².
    fin_mass_kg : float
        Apparent mass the fins must carry, m_y,a − hull part, kg.
    fin_station_m : float
        Station from the nose where that fin mass must be centred to give c, m.
    bound_kg_m2 : float
        The least I_yy,a about c (all fin apparent mass concentrated at its centroid), kg m².
    """

    hull_about_c_kg_m2: float
    fin_mass_kg: float
    fin_station_m: float
    bound_kg_m2: float


def apparent_inertia_bound(hull_mass_kg: float, hull_centroid_m: float, hull_i_yy_kg_m2: float,
                           m_y_a_kg: float, c_m: float) -> ApparentInertiaBound:
    """Parallel-axis lower bound on I_yy,a for a given hull term and a target m_y,a, c.

    The fins carry m_f = m_y,a − m_hull centred at x_f = (m_y,a c − m_hull x_hull)/m_f;
    their own inertia is ≥ 0, so I_yy,a ≥ I_hull + m_hull (x_hull − c)² + m_f (x_f − c)².

    Parameters
    ----------
    hull_mass_kg : float
        Hull part of the lateral apparent mass, kg.
    hull_centroid_m : float
        Its centroid from the nose, m.
    hull_i_yy_kg_m2 : float
        Its pitch inertia about its own centroid, kg m².
    m_y_a_kg : float
        Target total lateral apparent mass, kg (> ``hull_mass_kg``).
    c_m : float
        Target centroid of the apparent mass from the nose, m.

    Returns
    -------
    ApparentInertiaBound
        Hull inertia about c, fin mass and station, and the bound.
    """
    mh = float(check_positive(hull_mass_kg, "hull_mass_kg", "kg"))
    ih = float(check_array(hull_i_yy_kg_m2, "hull_i_yy_kg_m2", 0.0, unit="kg m²"))
    mt = float(check_array(m_y_a_kg, "m_y_a_kg", mh, lo_open=True, unit="kg"))
    xh, c = float(hull_centroid_m), float(c_m)
    hull_about_c = ih + mh * (xh - c) ** 2
    fin_m = mt - mh
    fin_x = (mt * c - mh * xh) / fin_m
    return ApparentInertiaBound(hull_about_c, fin_m, fin_x, hull_about_c + fin_m * (fin_x - c) ** 2)
