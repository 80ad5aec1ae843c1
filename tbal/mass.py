"""Mass characteristics of tethered balloons: physical mass, additional (added) mass,
dynamic centres and moments of inertia (R1 §III; R3 §III.C).

Additional mass of the hull
    The hull is replaced by the prolate spheroid of the same volume and length
    (fineness ratio ``f = sqrt(pi L^3 / (6 V))``) and Lamb's potential-flow
    coefficients of that spheroid multiply the mass of displaced air
    (:func:`added_mass_coefficients`).  R1 and R3 state that the longitudinal
    coefficient is raised by 50 % for the boundary layer carried along
    (:data:`BOUNDARY_LAYER_ALLOWANCE`); the allowance is a parameter because
    R1 Table VII does not apply it (see the chapter).

Additional mass of the tail surfaces
    R1 Fig. 33 (coefficient vs aspect ratio of rectangular plates, applied to
    the air in a cylinder of chord diameter and span length) is illegible in the
    text.  Here a rectangular plate is given the added mass of the *elliptic*
    plate of the same area and aspect ratio, whose exact potential-flow value is
    ``m = (4/3) pi rho a b^2 / E(e)`` (semi-axes ``a >= b``, ``E`` the complete
    elliptic integral of the second kind of modulus ``e = sqrt(1 - b^2/a^2)``;
    Lamb, *Hydrodynamics*, 6th ed., §373, and Kochin, Kibel' & Roze,
    *Theoretical Hydromechanics*): the coefficient on the chord cylinder is
    :func:`plate_added_mass_coefficient`.  It gives 0.610 for a square plate
    (the numerical value for the square plate is 0.61) and tends to 0.958 for
    an infinitely long one (strip theory: 1).  A fin whose root lies on the hull
    is treated with its mirror image in the hull surface (a plate of twice the
    span, half of whose added mass belongs to the fin); a surface spanning
    between the two hulls of the Vee is bounded by walls at both ends and takes
    the two-dimensional (strip) value 1.

Layout
    Positions need a hull profile and tail planform that R1 does not print
    (its Figs 25-30 are illegible).  :class:`Layout` collects these choices per
    shape: an elliptic nose to the maximum diameter at ``K_L L`` (R1 Table XV)
    and a parabolic tail cone, fins of a given aspect ratio with their trailing
    edge at the stern.  For the BJ the fin proportions are those R3 §III.B
    quotes from the BJ drawings (rudder chord 0.41 L, span 0.23 L).

Coordinates: ``x`` ft aft of the theoretical bow along the hull axis (for the
Vee, along the centre line from the nose intersection), ``z`` ft below the hull
centre line, ``y`` to starboard.  Masses slug, inertias slug ft².
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from . import atmosphere, shapes
from .units import G0_FPS2
from .validation import check_array, check_positive, scalar_or_array

__all__ = [
    "BOUNDARY_LAYER_ALLOWANCE",
    "LambCoefficients",
    "added_mass_coefficients",
    "equivalent_fineness_ratio",
    "plate_added_mass_coefficient",
    "plate_added_mass",
    "HullProfile",
    "Layout",
    "LAYOUTS",
    "default_layout",
    "Fin",
    "Body",
    "body_from_shape",
    "MassCharacteristics",
    "mass_characteristics",
    "body_mass_characteristics",
    "kite_balloon_body",
    "dynamic_centre",
    "air_density_at_temperature",
]

#: boundary-layer allowance on the theoretical longitudinal coefficient (R1 §III.2).
BOUNDARY_LAYER_ALLOWANCE: float = 0.5

_SERIES_E = 0.2  # below this eccentricity the series forms are used
_N_SERIES = 40


class LambCoefficients(NamedTuple):
    """Lamb's added-mass coefficients of a prolate spheroid.

    Attributes
    ----------
    k1 : float or ndarray
        Longitudinal (along the axis) coefficient on the displaced mass.
    k2 : float or ndarray
        Lateral (normal to the axis) coefficient on the displaced mass.
    k_rot : float or ndarray
        Rotational coefficient on the displaced fluid's moment of inertia about
        a transverse axis through the centre.
    """

    k1: Any
    k2: Any
    k_rot: Any


def _alpha_beta_series(e2: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """alpha0, beta0 and (beta0 - alpha0)/e² as power series in e² (small e)."""
    m = np.arange(_N_SERIES, dtype=float)
    powers = e2[..., None] ** m
    # beta0 = sum_m 2 / ((2m+1)(2m+3)) e^(2m)
    beta = np.sum(2.0 / ((2 * m + 1) * (2 * m + 3)) * powers, axis=-1)
    # alpha0 = 2/3 - sum_{m>=1} 4 / ((2m+1)(2m+3)) e^(2m)
    c_alpha = np.where(m == 0, 2.0 / 3.0, -4.0 / ((2 * m + 1) * (2 * m + 3)))
    alpha = np.sum(c_alpha * powers, axis=-1)
    # (beta0 - alpha0) / e² = sum_{m>=1} 6 / ((2m+1)(2m+3)) e^(2m-2)
    mm = m + 1.0
    diff_e2 = np.sum(6.0 / ((2 * mm + 1) * (2 * mm + 3)) * powers, axis=-1)
    return alpha, beta, diff_e2


def added_mass_coefficients(fineness_ratio: ArrayLike) -> LambCoefficients:
    """Lamb's added-mass coefficients of a prolate spheroid of given fineness ratio.

    With eccentricity ``e = sqrt(1 - 1/f²)`` and Lamb's integrals
    ``alpha0 = 2 (1-e²)/e³ (atanh e - e)``, ``beta0 = 1/e² - (1-e²)/e³ atanh e``:
    ``k1 = alpha0/(2 - alpha0)``, ``k2 = beta0/(2 - beta0)`` and
    ``k' = e⁴ (beta0-alpha0) / ((2-e²)(2e² - (2-e²)(beta0-alpha0)))``
    (Lamb, *Hydrodynamics*, §§114-115, 373).  Near the sphere (``e < 0.2``)
    power series in ``e²`` replace the closed forms, so ``f = 1`` gives the
    sphere's ``k1 = k2 = 0.5``, ``k' = 0`` without a division by zero; for a
    slender body ``1 - e² = 1/f²`` is used directly, so ``k1 → 0``, ``k2 → 1``,
    ``k' → 1``.

    Parameters
    ----------
    fineness_ratio : float or array_like
        Length over diameter of the spheroid, ≥ 1 (oblate spheroids are not
        supported).

    Returns
    -------
    LambCoefficients
        ``(k1, k2, k_rot)``, each with the shape of the input.

    Raises
    ------
    ValueError
        If a fineness ratio is below 1 or not finite.
    """
    f = check_array(fineness_ratio, "fineness_ratio", 1.0, np.inf, hi_open=True)
    one_m_e2 = 1.0 / (f * f)
    e2 = 1.0 - one_m_e2
    e = np.sqrt(e2)
    small = e < _SERIES_E
    alpha0 = np.empty_like(f)
    beta0 = np.empty_like(f)
    diff_e2 = np.empty_like(f)  # (beta0 - alpha0) / e²
    big = ~small
    if np.any(big):
        eb, ob = e[big], one_m_e2[big]
        # atanh(e) = 0.5 ln((1+e)^2 / (1-e^2)), stable as e -> 1
        at = 0.5 * np.log((1.0 + eb) ** 2 / ob)
        e3 = eb**3
        a_c = 2.0 * ob / e3 * (at - eb)
        b_c = 1.0 / eb**2 - ob / e3 * at
        alpha0[big], beta0[big], diff_e2[big] = a_c, b_c, (b_c - a_c) / eb**2
    if np.any(small):
        alpha0[small], beta0[small], diff_e2[small] = _alpha_beta_series(e2[small])
    k1 = alpha0 / (2.0 - alpha0)
    k2 = beta0 / (2.0 - beta0)
    # k' = e⁴ D / ((2-e²)(2e² - (2-e²) D)), D = e² d: divide through by e²
    k_rot = e2 * e2 * diff_e2 / ((2.0 - e2) * (2.0 - (2.0 - e2) * diff_e2))
    return LambCoefficients(
        scalar_or_array(k1, f), scalar_or_array(k2, f), scalar_or_array(k_rot, f)
    )


def equivalent_fineness_ratio(length_ft: ArrayLike, volume_ft3: ArrayLike) -> Any:
    """Fineness ratio of the spheroid of the same length and volume as a hull (R1 §III.2).

    ``V = (pi/6) d² L`` gives ``d = sqrt(6 V / (pi L))`` and ``f = L/d = sqrt(pi L³ / (6 V))``.

    Parameters
    ----------
    length_ft : float or array_like
        Hull length, ft, > 0.
    volume_ft3 : float or array_like
        Hull volume, ft³, > 0.

    Returns
    -------
    float or ndarray
        Fineness ratio of the equivalent spheroid.
    """
    length = check_positive(length_ft, "length_ft", "ft")
    vol = check_positive(volume_ft3, "volume_ft3", "ft³")
    return scalar_or_array(np.sqrt(np.pi * length**3 / (6.0 * vol)), length * vol)


def plate_added_mass_coefficient(aspect_ratio: ArrayLike) -> Any:
    """Added-mass coefficient of a flat rectangular plate accelerated normal to itself.

    The coefficient multiplies the mass of air in a cylinder of diameter equal to
    the chord ``c`` and length equal to the span ``b`` (R1 Fig. 33 convention):
    ``m = K rho (pi/4) c² b`` with aspect ratio ``AR = b/c``.  ``K`` is that of the
    elliptic plate of the same area and aspect ratio (exact potential flow):
    with ``s = 2/sqrt(pi)`` (equal area) ``K = (2/3) s³ min(AR, 1) / E(1 - min(AR,1/AR)²)``.

    Parameters
    ----------
    aspect_ratio : float or array_like
        Span over chord, > 0.

    Returns
    -------
    float or ndarray
        Coefficient ``K`` (0.610 at ``AR = 1``, → 0.958 as ``AR → ∞``).
    """
    ar = check_positive(aspect_ratio, "aspect_ratio")
    ratio = np.minimum(ar, 1.0 / ar)
    s3 = (2.0 / np.sqrt(np.pi)) ** 3
    k = (2.0 / 3.0) * s3 * np.minimum(ar, 1.0) / special.ellipe(1.0 - ratio**2)
    return scalar_or_array(k, ar)


def plate_added_mass(area_ft2: ArrayLike, aspect_ratio: ArrayLike, density_slug_ft3: ArrayLike,
                     walls: int = 0) -> Any:
    """Added mass of a flat rectangular tail surface accelerated normal to itself.

    Parameters
    ----------
    area_ft2 : float or array_like
        Plan area of the surface, ft², > 0.
    aspect_ratio : float or array_like
        Span / chord of the surface itself, > 0.
    density_slug_ft3 : float or array_like
        Air density, slug/ft³, > 0.
    walls : int
        0 for a free plate, 1 for a fin whose root lies on the hull (mirror image:
        the plate of twice the span, half its added mass), 2 for a surface
        bounded by walls at both ends (two-dimensional flow, coefficient 1).

    Returns
    -------
    float or ndarray
        Added mass, slug.

    Raises
    ------
    ValueError
        For non-positive inputs or ``walls`` not in {0, 1, 2}.
    """
    area = check_positive(area_ft2, "area_ft2", "ft²")
    ar = check_positive(aspect_ratio, "aspect_ratio")
    rho = check_positive(density_slug_ft3, "density_slug_ft3", "slug/ft³")
    if walls not in (0, 1, 2):
        raise ValueError(f"walls must be 0, 1 or 2; got {walls!r}")
    chord = np.sqrt(area / ar)
    span = area / chord
    if walls == 2:
        k = np.ones_like(ar)
    else:
        k = plate_added_mass_coefficient(ar * (2.0 if walls == 1 else 1.0))
    m = k * rho * np.pi / 4.0 * chord**2 * span
    return scalar_or_array(m, area * ar * rho)


def air_density_at_temperature(altitude_ft: ArrayLike, temperature_f: ArrayLike) -> Any:
    """Air density at the standard-atmosphere pressure of an altitude and a given temperature.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude, ft.
    temperature_f : float or array_like
        Air temperature, °F (above −459.67).

    Returns
    -------
    float or ndarray
        Density, slug/ft³ (``rho = rho_std T_std / T`` at the standard pressure).
    """
    t_f = check_array(temperature_f, "temperature_f", -459.67, np.inf, lo_open=True, hi_open=True,
                      unit="°F")
    t_k = (t_f + 459.67) / 1.8
    rho_std = np.asarray(atmosphere.density(altitude_ft), dtype=float)
    t_std = np.asarray(atmosphere.temperature(altitude_ft), dtype=float)
    return scalar_or_array(rho_std * t_std / t_k, rho_std * t_k)


# ---------------------------------------------------------------------------
# hull profile


@dataclass(frozen=True)
class HullProfile:
    """Body-of-revolution profile: elliptic nose to the maximum diameter, parabolic tail.

    ``r(x) = R sqrt(1 - (1 - x/x_m)²)`` for ``x <= x_m`` and
    ``r(x) = R (1 - ((x - x_m)/(L - x_m))²)`` aft of it, with ``x_m = K_L L``
    (R1 Table XV eq. 9).  Integrals are normalised to ``L = 1``; the radius is
    scaled so that the profile encloses the actual hull volume.

    Parameters
    ----------
    k_l : float
        Location of the maximum diameter as a fraction of the length, in (0, 1).
    n : int
        Gauss-Legendre points on each of the two parts.
    """

    k_l: float
    n: int = 48

    def __post_init__(self) -> None:
        check_array(self.k_l, "k_l", 0.0, 1.0, lo_open=True, hi_open=True)

    def radius(self, x: ArrayLike) -> np.ndarray:
        """Radius over maximum radius at stations ``x`` (fractions of the length).

        Parameters
        ----------
        x : array_like
            Stations in [0, 1].

        Returns
        -------
        ndarray
            ``r/R``.
        """
        x = check_array(x, "x", 0.0, 1.0)
        u = np.clip(1.0 - x / self.k_l, 0.0, 1.0)
        t = np.clip((x - self.k_l) / (1.0 - self.k_l), 0.0, 1.0)
        return np.where(x <= self.k_l, np.sqrt(1.0 - u * u), 1.0 - t * t)

    def _nodes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        g, w = np.polynomial.legendre.leggauss(self.n)
        xs, ws, r2, dr2 = [], [], [], []
        for a, b in ((0.0, self.k_l), (self.k_l, 1.0)):
            x = 0.5 * (b - a) * (g + 1.0) + a
            xs.append(x)
            ws.append(0.5 * (b - a) * w)
        x = np.concatenate(xs)
        w = np.concatenate(ws)
        nose = x <= self.k_l
        u = 1.0 - x / self.k_l
        t = (x - self.k_l) / (1.0 - self.k_l)
        rr = np.where(nose, 1.0 - u * u, (1.0 - t * t) ** 2)
        # d(r²)/dx
        d = np.where(nose, 2.0 * u / self.k_l, -4.0 * t * (1.0 - t * t) / (1.0 - self.k_l))
        r2.append(rr)
        dr2.append(d)
        return x, w, r2[0], dr2[0]

    def integrals(self, fineness_ratio: float) -> dict[str, float]:
        """Normalised volume, surface and inertia integrals (``L = 1``, ``D = 1/f``).

        Parameters
        ----------
        fineness_ratio : float
            Length over maximum diameter of the hull, > 0.

        Returns
        -------
        dict
            ``volume`` (∫π r² dx), ``x_volume`` (centroid), ``jxx`` (∫π r⁴/2 dx,
            roll of a unit-density solid), ``jx2`` (∫π r² x² dx), ``jr2`` (∫π r⁴/4 dx),
            ``area`` (surface), ``x_area``, ``s_r2`` (∫ r² dA), ``s_x2`` (∫ x² dA).
        """
        f = float(check_positive(fineness_ratio, "fineness_ratio"))
        return dict(_profile_integrals(float(self.k_l), int(self.n), f))

    def _integrals(self, f: float) -> dict[str, float]:
        x, w, rr, d = self._nodes()
        big_r2 = (0.5 / f) ** 2
        r2 = big_r2 * rr
        dr2 = big_r2 * d
        vol = np.sum(w * np.pi * r2)
        xv = np.sum(w * np.pi * r2 * x) / vol
        dA = 2.0 * np.pi * np.sqrt(r2 + 0.25 * dr2**2)  # 2π r ds/dx, finite at the nose
        area = np.sum(w * dA)
        return dict(
            volume=float(vol),
            x_volume=float(xv),
            jxx=float(np.sum(w * np.pi * r2**2 / 2.0)),
            jr2=float(np.sum(w * np.pi * r2**2 / 4.0)),
            jx2=float(np.sum(w * np.pi * r2 * x * x)),
            area=float(area),
            x_area=float(np.sum(w * dA * x) / area),
            s_r2=float(np.sum(w * dA * r2)),
            s_x2=float(np.sum(w * dA * x * x)),
        )


@lru_cache(maxsize=64)
def _profile_integrals(k_l: float, n: int, fineness_ratio: float) -> tuple[tuple[str, float], ...]:
    return tuple(HullProfile(k_l, n)._integrals(fineness_ratio).items())


# ---------------------------------------------------------------------------
# layout


@dataclass(frozen=True)
class Layout:
    """Positions and planform choices for one shape (not printed in R1; see module notes).

    Parameters
    ----------
    fin_aspect_ratio : float
        Span / chord of each fin (for the Vee: of each vertical fin), > 0.
        The BJ value 0.23/0.41 is R3 §III.B's rudder proportion.
    vertical_fin_below : bool
        Whether the vertical fin(s) hang below the hull axis.
    hull_half_angle_deg : float
        Angle of each hull to the centre line (Vee: half the 35° included angle), deg.
    tail_between_hulls : bool
        Whether the horizontal tail spans between two hulls (Vee): it is then a
        two-dimensional surface (walls at both ends).
    purity : float
        Helium purity of the lifting gas (R1: 97 %, consistent with R1 Table I).
    fins_air_filled : bool
        Whether the fins hold air (BJ, No. 1649) rather than helium (Vee).
    tail_method : str
        ``"elliptic"``: three-dimensional elliptic-plate coefficient
        (:func:`plate_added_mass_coefficient`, with the hull-wall image for fins);
        ``"strip"``: the two-dimensional coefficient 1 (air in the chord cylinder,
        R1's large-aspect-ratio limit), an upper bound for every aspect ratio.
    """

    fin_aspect_ratio: float = 0.23 / 0.41
    vertical_fin_below: bool = True
    hull_half_angle_deg: float = 0.0
    tail_between_hulls: bool = False
    purity: float = 0.97
    fins_air_filled: bool = True
    tail_method: str = "elliptic"

    def __post_init__(self) -> None:
        if self.tail_method not in ("elliptic", "strip"):
            raise ValueError(f"tail_method must be 'elliptic' or 'strip'; got {self.tail_method!r}")
        check_positive(self.fin_aspect_ratio, "fin_aspect_ratio")
        check_array(self.hull_half_angle_deg, "hull_half_angle_deg", 0.0, 90.0, hi_open=True,
                    unit="deg")
        check_array(self.purity, "purity", 0.0, 1.0, lo_open=True)


#: default layouts of the four R1 shapes.
LAYOUTS: dict[str, Layout] = {
    "bj": Layout(),
    "gac1649_thin": Layout(),
    "gac1649_thick": Layout(),
    "vee": Layout(hull_half_angle_deg=17.5, tail_between_hulls=True, fins_air_filled=False),
}


def default_layout(name: str | shapes.BalloonShape) -> Layout:
    """Default :class:`Layout` of an R1 shape.

    Parameters
    ----------
    name : str or BalloonShape
        Shape key (``"vee"``, ``"bj"``, ``"gac1649_thin"``, ``"gac1649_thick"``).

    Returns
    -------
    Layout

    Raises
    ------
    ValueError
        For an unknown shape.
    """
    return LAYOUTS[shapes.get(name).name]


# ---------------------------------------------------------------------------
# results


def dynamic_centre(masses: ArrayLike, positions_ft: ArrayLike) -> Any:
    """Mass-weighted centre of several masses (R1 Fig. 34).

    Parameters
    ----------
    masses : array_like
        Masses along the first axis, slug (sum > 0).
    positions_ft : array_like
        Their positions, ft, same shape as ``masses``.

    Returns
    -------
    float or ndarray
        ``sum(m x) / sum(m)`` over the first axis.
    """
    m = check_array(masses, "masses", 0.0, np.inf, hi_open=True)
    x = check_array(positions_ft, "positions_ft")
    tot = np.sum(m, axis=0)
    if np.any(tot <= 0):
        raise ValueError("masses must have a positive sum")
    return scalar_or_array(np.sum(m * x, axis=0) / tot, tot)


@dataclass(frozen=True)
class MassCharacteristics:
    """Physical and additional mass characteristics of a balloon (R1 Table VII layout).

    Positions ft (``x`` aft of the bow, ``z`` below the hull axis), masses slug,
    inertias slug ft².  Physical inertias are about the mass centre, additional
    inertias about the centre of additional mass of the same plane (roll about
    the hull axis), apparent inertias about the dynamic centre of that plane.
    Products of inertia are ``sum m dx dz``.  Each numeric field is a float or an
    array over the input volumes.

    Attributes
    ----------
    shape : str
        Shape label.
    volume_ft3, altitude_ft, length_ft : float or ndarray
        Hull volume (ft³), altitude (ft) and hull length (ft).
    fineness_ratio_equivalent : float or ndarray
        Fineness ratio of the equal-volume, equal-length spheroid (per hull).
    balloon_weight_lb : float or ndarray
        Structure weight, lb.
    structure_mass, gas_mass, tail_air_mass : float or ndarray
        Structure, lifting gas and fin air masses, slug.
    cg_x, cg_z : float or ndarray
        Structure centre of gravity, ft.
    mass, mc_x, mc_z : float or ndarray
        Total physical mass (slug, with gas and air, point masses included) and its centre, ft.
    added_long, added_vert, added_lat : float or ndarray
        Additional masses along the axis, vertical and lateral, slug.
    ca_pitch_x, ca_pitch_z, ca_yaw_x, ca_yaw_z : float or ndarray
        Centres of additional mass for vertical (pitch) and lateral (yaw) accelerations, ft.
    dc_pitch_x, dc_pitch_z, dc_yaw_x, dc_yaw_z : float or ndarray
        Dynamic centres in pitch and yaw, ft.
    apparent_long, apparent_vert, apparent_lat : float or ndarray
        Physical plus additional mass along each axis, slug.
    inertia_roll, inertia_pitch, inertia_yaw, product_xz : float or ndarray
        Physical moments and product of inertia about the mass centre, slug ft².
    added_inertia_roll, added_inertia_pitch, added_inertia_yaw, added_product_xz : float or ndarray
        Additional moments and product of inertia, slug ft².
    apparent_inertia_roll, apparent_inertia_pitch, apparent_inertia_yaw, apparent_product_xz : float or ndarray
        Physical plus additional about the dynamic centres, slug ft².
    """

    shape: str
    volume_ft3: Any
    altitude_ft: Any
    length_ft: Any
    fineness_ratio_equivalent: Any
    balloon_weight_lb: Any
    structure_mass: Any
    gas_mass: Any
    tail_air_mass: Any
    cg_x: Any
    cg_z: Any
    mass: Any
    mc_x: Any
    mc_z: Any
    added_long: Any
    added_vert: Any
    added_lat: Any
    ca_pitch_x: Any
    ca_pitch_z: Any
    ca_yaw_x: Any
    ca_yaw_z: Any
    dc_pitch_x: Any
    dc_pitch_z: Any
    dc_yaw_x: Any
    dc_yaw_z: Any
    apparent_long: Any
    apparent_vert: Any
    apparent_lat: Any
    inertia_roll: Any
    inertia_pitch: Any
    inertia_yaw: Any
    product_xz: Any
    added_inertia_roll: Any
    added_inertia_pitch: Any
    added_inertia_yaw: Any
    added_product_xz: Any
    apparent_inertia_roll: Any
    apparent_inertia_pitch: Any
    apparent_inertia_yaw: Any
    apparent_product_xz: Any

    def to_frame(self):
        """All characteristics as a pandas DataFrame, one row per volume.

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        cols = {f.name: np.atleast_1d(getattr(self, f.name)) for f in fields(self) if f.name != "shape"}
        n = max(len(v) for v in cols.values())
        cols = {k: np.broadcast_to(v, (n,)) for k, v in cols.items()}
        df = pd.DataFrame(cols)
        df.insert(0, "shape", self.shape)
        return df


@dataclass(frozen=True)
class Fin:
    """One tail surface, or a mirrored pair of them (fields may be arrays over volume).

    Parameters
    ----------
    area_ft2 : float or ndarray
        Plan area of one surface, ft².
    chord_ft, span_ft : float or ndarray
        Chord and span of the equivalent rectangle (``area = chord x span``), ft.
    x_ft : float or ndarray
        Centroid, ft aft of the bow.
    y_ft : float or ndarray
        Lateral distance of the centroid from the centre plane, ft (a pair sits at ±y).
    z_ft : float or ndarray
        Centroid, ft below the hull axis.
    normal : str
        ``"z"`` for a horizontal surface (vertical added mass), ``"y"`` for a vertical one.
    count : int
        Number of such surfaces (2 for a mirrored pair).
    walls : int
        Walls bounding the span: 1 for a fin on the hull, 2 for a surface between hulls.
    volume_ft3 : float or ndarray
        Inflated volume of one surface, ft³.
    air_filled : bool
        Whether the surface holds air (else lifting gas).
    """

    area_ft2: Any
    chord_ft: Any
    span_ft: Any
    x_ft: Any
    y_ft: Any
    z_ft: Any
    normal: str
    count: int = 1
    walls: int = 1
    volume_ft3: Any = 0.0
    air_filled: bool = True

    def __post_init__(self) -> None:
        if self.normal not in ("y", "z"):
            raise ValueError(f"normal must be 'y' or 'z'; got {self.normal!r}")
        if self.walls not in (0, 1, 2):
            raise ValueError(f"walls must be 0, 1 or 2; got {self.walls!r}")
        if int(self.count) < 1:
            raise ValueError(f"count must be >= 1; got {self.count!r}")
        check_positive(self.area_ft2, "area_ft2", "ft²")
        check_positive(self.chord_ft, "chord_ft", "ft")
        check_positive(self.span_ft, "span_ft", "ft")
        check_array(self.volume_ft3, "volume_ft3", 0.0, unit="ft³")


@dataclass(frozen=True)
class Body:
    """Hull(s) and tail surfaces of a balloon for the mass analysis.

    Parameters
    ----------
    length_ft : float or ndarray
        Length of each hull along its axis, ft.
    volume_ft3 : float or ndarray
        Total hull volume (both hulls of a Vee), ft³.
    k_l : float
        Maximum-diameter station as a fraction of the length (profile, :class:`HullProfile`).
    n_hulls : int
        1, or 2 for the Vee.
    half_angle_deg : float
        Angle of each hull axis to the centre line, deg (0 for one hull).
    fins : tuple of Fin
        Tail surfaces.
    """

    length_ft: Any
    volume_ft3: Any
    k_l: float
    n_hulls: int = 1
    half_angle_deg: float = 0.0
    fins: tuple[Fin, ...] = ()

    def __post_init__(self) -> None:
        check_positive(self.length_ft, "length_ft", "ft")
        check_positive(self.volume_ft3, "volume_ft3", "ft³")
        if self.n_hulls not in (1, 2):
            raise ValueError(f"n_hulls must be 1 or 2; got {self.n_hulls!r}")
        check_array(self.half_angle_deg, "half_angle_deg", 0.0, 90.0, hi_open=True, unit="deg")

    @property
    def hull_volume_ft3(self) -> Any:
        """Volume of one hull, ft³."""
        return np.asarray(self.volume_ft3, float) / self.n_hulls

    @property
    def profile_fineness(self) -> Any:
        """Length over maximum diameter of the profile holding the hull volume."""
        ints = HullProfile(self.k_l).integrals(1.0)  # volume ∝ 1/f² at unit length
        length = np.asarray(self.length_ft, float)
        return np.sqrt(ints["volume"] * length**3 / self.hull_volume_ft3)

    def radius_ft(self, x_frac: ArrayLike) -> Any:
        """Hull radius at a station along the hull axis.

        Parameters
        ----------
        x_frac : array_like
            Station as a fraction of the length.

        Returns
        -------
        float or ndarray
            Radius, ft.
        """
        length = np.asarray(self.length_ft, float)
        return 0.5 * length / self.profile_fineness * HullProfile(self.k_l).radius(x_frac)


def _fin_on_hull(body_len, r_of, area, aspect_ratio, normal, count, below, volume, air):
    chord = np.sqrt(area / aspect_ratio)
    span = area / chord
    xc = np.clip(1.0 - 0.5 * chord / body_len, 0.0, 1.0)
    r_root = r_of(xc)
    if normal == "z":
        return Fin(area, chord, span, xc * body_len, r_root + 0.5 * span, np.zeros_like(span), "z",
                   count, 1, volume, air)
    z = (r_root + 0.5 * span) * (1.0 if below else -1.0)
    return Fin(area, chord, span, xc * body_len, np.zeros_like(span), z, "y", count, 1, volume, air)


def body_from_shape(shape: str | shapes.BalloonShape, volume_ft3: ArrayLike,
                    layout: Layout | None = None) -> Body:
    """The :class:`Body` of an R1 shape at given volume(s) (R1 Tables II and XV).

    Fins take the Table XV projected areas, the layout's aspect ratio, and sit
    with their trailing edge at the stern; the Vee's horizontal tail spans the gap
    between its hulls.

    Parameters
    ----------
    shape : str or BalloonShape
        R1 shape.
    volume_ft3 : float or array_like
        Hull volume, ft³, > 0.
    layout : Layout, optional
        Layout; :func:`default_layout` of the shape by default.

    Returns
    -------
    Body
    """
    shp = shapes.get(shape)
    lay = layout if layout is not None else default_layout(shp)
    geo = shp.geometry(volume_ft3)
    vol = np.asarray(geo.volume_ft3, float)
    length = np.asarray(geo.hull_length_ft, float)
    nh = 2 if lay.hull_half_angle_deg > 0 else 1
    bare = Body(length, vol, shp.k_l, nh, lay.hull_half_angle_deg)
    phi = np.radians(lay.hull_half_angle_deg)
    a_h = np.asarray(geo.horizontal_tail_projected_area_ft2, float)
    a_v = np.asarray(geo.vertical_tail_projected_area_ft2, float)
    v_h = np.asarray(geo.horizontal_tail_volume_ft3, float)
    v_v = np.asarray(geo.vertical_tail_volume_ft3, float)
    air = lay.fins_air_filled
    vfin = _fin_on_hull(length, bare.radius_ft, a_v, lay.fin_aspect_ratio, "y", shp.n_vt,
                        lay.vertical_fin_below, v_v, air)
    if nh == 2:
        # each hull carries one vertical fin; the pair sits at ±y on the hull axes
        xa = vfin.x_ft
        vfin = replace(vfin, x_ft=xa * np.cos(phi), y_ft=xa * np.sin(phi))
    fins = [vfin]
    if lay.tail_between_hulls:
        chord = np.sqrt(a_h / 2.0)
        for _ in range(40):
            xc = np.clip(1.0 - 0.5 * chord / length, 0.0, 1.0)
            gap = 2.0 * xc * length * np.sin(phi) - 2.0 * bare.radius_ft(xc) * np.cos(phi)
            gap = np.maximum(gap, 1e-3 * length)
            chord = a_h / gap
        fins.append(Fin(a_h, chord, gap, xc * length * np.cos(phi), np.zeros_like(gap),
                        np.zeros_like(gap), "z", shp.n_ht, 2, v_h, air))
    else:
        fins.append(_fin_on_hull(length, bare.radius_ft, a_h, lay.fin_aspect_ratio, "z", shp.n_ht,
                                 True, v_h, air))
    return replace(bare, fins=tuple(fins))


def mass_characteristics(
    shape: str | shapes.BalloonShape,
    volume_ft3: ArrayLike,
    altitude_ft: ArrayLike,
    balloon_weight_lb: ArrayLike,
    cg_x_ft: ArrayLike | None = None,
    cg_z_ft: ArrayLike | None = None,
    *,
    layout: Layout | None = None,
    boundary_layer_allowance: float = BOUNDARY_LAYER_ALLOWANCE,
    point_masses: tuple[tuple[float, float, float], ...] = (),
    g_fps2: float = G0_FPS2,
) -> MassCharacteristics:
    """Mass characteristics of a balloon of an R1 shape (R1 §III, Table VII).

    Air density from the 1962 standard atmosphere at ``altitude_ft``; lifting gas
    helium of the layout's purity (97 %) at ambient pressure and temperature.

    Parameters
    ----------
    shape : str or BalloonShape
        Balloon shape (see :func:`tbal.shapes.get`).
    volume_ft3 : float or array_like
        Hull volume, ft³ (both hulls of the Vee), > 0.
    altitude_ft : float or array_like
        Altitude, ft (−16,404 to 155,348).
    balloon_weight_lb : float or array_like
        Balloon and suspension weight without gas, payload or tether, lb, > 0.
    cg_x_ft, cg_z_ft : float or array_like, optional
        Centre of gravity of that weight, ft aft of the bow / below the axis (the
        weight analysis gives it; R1 Table VII prints it).  By default the centroid
        of the envelope surface (hull, and fins by twice their plan area).
    layout : Layout, optional
        Positions and planform; :func:`default_layout` of the shape by default.
    boundary_layer_allowance : float
        Fractional increase of the longitudinal hull coefficient (R1 text: 0.5), ≥ 0.
    point_masses : tuple of (mass_slug, x_ft, z_ft)
        Further masses (payload) included in the physical mass.
    g_fps2 : float
        Acceleration of gravity converting weight to mass, ft/s².

    Returns
    -------
    MassCharacteristics

    Raises
    ------
    ValueError
        For non-positive volume or weight, an altitude outside the atmosphere, a
        negative allowance.
    """
    shp = shapes.get(shape)
    lay = layout if layout is not None else default_layout(shp)
    h = check_array(altitude_ft, "altitude_ft", -16_404.0, 155_348.0, unit="ft")
    body = body_from_shape(shp, volume_ft3, lay)
    return body_mass_characteristics(
        body, balloon_weight_lb, atmosphere.density(h), atmosphere.gas_density(h, lay.purity),
        cg_x_ft, cg_z_ft, boundary_layer_allowance=boundary_layer_allowance,
        tail_method=lay.tail_method, point_masses=point_masses, g_fps2=g_fps2,
        shape_name=shp.name, altitude_ft=h,
    )


def body_mass_characteristics(
    body: Body,
    balloon_weight_lb: ArrayLike,
    air_density_slug_ft3: ArrayLike,
    gas_density_slug_ft3: ArrayLike,
    cg_x_ft: ArrayLike | None = None,
    cg_z_ft: ArrayLike | None = None,
    *,
    boundary_layer_allowance: float = BOUNDARY_LAYER_ALLOWANCE,
    tail_method: str = "elliptic",
    point_masses: tuple[tuple[float, float, float], ...] = (),
    g_fps2: float = G0_FPS2,
    shape_name: str = "",
    altitude_ft: ArrayLike = np.nan,
) -> MassCharacteristics:
    """Mass characteristics of a :class:`Body` (any hull and tail set, e.g. R3's balloon).

    Parameters
    ----------
    body : Body
        Hulls and tail surfaces.
    balloon_weight_lb : float or array_like
        Structure weight (no gas, payload or tether), lb, > 0.
    air_density_slug_ft3, gas_density_slug_ft3 : float or array_like
        Densities of the surrounding air and of the lifting gas, slug/ft³, > 0.
    cg_x_ft, cg_z_ft : float or array_like, optional
        Structure centre of gravity, ft aft of the bow / below the axis; the
        envelope-surface centroid on the axis by default.
    boundary_layer_allowance : float
        Fractional increase of the longitudinal hull coefficient, ≥ 0.
    tail_method : str
        ``"elliptic"`` or ``"strip"`` (see :class:`Layout`).
    point_masses : tuple of (mass_slug, x_ft, z_ft)
        Further physical masses (payload).
    g_fps2 : float
        Gravity, ft/s², > 0.
    shape_name : str
        Label stored in the result.
    altitude_ft : float or array_like
        Altitude stored in the result, ft.

    Returns
    -------
    MassCharacteristics
    """
    if tail_method not in ("elliptic", "strip"):
        raise ValueError(f"tail_method must be 'elliptic' or 'strip'; got {tail_method!r}")
    w = check_positive(balloon_weight_lb, "balloon_weight_lb", "lb")
    rho = check_positive(air_density_slug_ft3, "air_density_slug_ft3", "slug/ft³")
    rho_gas = check_positive(gas_density_slug_ft3, "gas_density_slug_ft3", "slug/ft³")
    check_array(boundary_layer_allowance, "boundary_layer_allowance", 0.0, np.inf, hi_open=True)
    check_positive(g_fps2, "g_fps2", "ft/s²")
    vol, length, w, rho, rho_gas = np.broadcast_arrays(
        np.asarray(body.volume_ft3, float), np.asarray(body.length_ft, float), w, rho, rho_gas)
    zero = np.zeros_like(vol)
    prof = HullProfile(body.k_l)
    ints = prof.integrals(1.0)
    nh = body.n_hulls
    v_hull = vol / nh
    f_prof = np.sqrt(ints["volume"] * length**3 / v_hull)
    r_scale = 1.0 / f_prof  # radius scale relative to f = 1 integrals
    phi = np.radians(body.half_angle_deg)
    c, s = np.cos(phi), np.sin(phi)
    hx = ints["x_volume"] * length * c
    hy = ints["x_volume"] * length * s
    fins = [
        dict(fin=fn, n=int(fn.count), x=np.broadcast_to(np.asarray(fn.x_ft, float), vol.shape),
             y=np.broadcast_to(np.asarray(fn.y_ft, float), vol.shape),
             z=np.broadcast_to(np.asarray(fn.z_ft, float), vol.shape),
             chord=np.broadcast_to(np.asarray(fn.chord_ft, float), vol.shape),
             span=np.broadcast_to(np.asarray(fn.span_ft, float), vol.shape),
             area=np.broadcast_to(np.asarray(fn.area_ft2, float), vol.shape),
             vol=np.broadcast_to(np.asarray(fn.volume_ft3, float), vol.shape))
        for fn in body.fins
    ]

    # ---- physical mass ------------------------------------------------------
    m_s = w / g_fps2
    m_gas_hull = rho_gas * vol
    m_gas, m_tail_air = m_gas_hull.copy(), zero.copy()
    for d in fins:
        d["m"] = d["n"] * (rho if d["fin"].air_filled else rho_gas) * d["vol"]
        if d["fin"].air_filled:
            m_tail_air = m_tail_air + d["m"]
        else:
            m_gas = m_gas + d["m"]
    x_shell = ints["x_area"] * length * c
    a_hull = nh * ints["area"] * r_scale * length**2
    if cg_x_ft is None:
        num = a_hull * x_shell + sum(2.0 * d["n"] * d["area"] * d["x"] for d in fins)
        den = a_hull + sum(2.0 * d["n"] * d["area"] for d in fins)
        cg_x = num / den
    else:
        cg_x = np.broadcast_to(check_array(cg_x_ft, "cg_x_ft", unit="ft"), vol.shape)
    cg_z = zero if cg_z_ft is None else np.broadcast_to(check_array(cg_z_ft, "cg_z_ft", unit="ft"), vol.shape)
    pts = [(np.broadcast_to(check_array(m, "point mass", 0.0, unit="slug"), vol.shape),
            float(x), float(z)) for m, x, z in point_masses]
    m_tot = m_s + m_gas_hull + sum(d["m"] for d in fins) + sum(p[0] for p in pts)
    mc_x = (m_s * cg_x + m_gas_hull * hx + sum(d["m"] * d["x"] for d in fins)
            + sum(p[0] * p[1] for p in pts)) / m_tot
    mc_z = (m_s * cg_z + sum(d["m"] * d["z"] for d in fins) + sum(p[0] * p[2] for p in pts)) / m_tot

    # ---- additional mass ----------------------------------------------------
    f_eq = np.sqrt(np.pi * length**3 / (6.0 * v_hull))
    k1, k2, kr = (np.asarray(k) for k in added_mass_coefficients(f_eq))
    k1 = k1 * (1.0 + boundary_layer_allowance)
    m_air_hull = rho * v_hull
    hull_long = nh * m_air_hull * (k1 * c * c + k2 * s * s)
    hull_lat = nh * m_air_hull * (k1 * s * s + k2 * c * c)
    hull_vert = nh * m_air_hull * k2
    for d in fins:
        fn = d["fin"]
        walls = 2 if tail_method == "strip" else fn.walls
        d["ma"] = d["n"] * plate_added_mass(d["area"], d["span"] / d["chord"], rho, walls=walls)
    hor = [d for d in fins if d["fin"].normal == "z"]
    ver = [d for d in fins if d["fin"].normal == "y"]
    added_long = hull_long
    added_vert = hull_vert + sum(d["ma"] for d in hor)
    added_lat = hull_lat + sum(d["ma"] for d in ver)
    ca_pitch_x = (hull_vert * hx + sum(d["ma"] * d["x"] for d in hor)) / added_vert
    ca_pitch_z = sum((d["ma"] * d["z"] for d in hor), zero) / added_vert
    ca_yaw_x = (hull_lat * hx + sum(d["ma"] * d["x"] for d in ver)) / added_lat
    ca_yaw_z = sum((d["ma"] * d["z"] for d in ver), zero) / added_lat
    dc_pitch_x = (m_tot * mc_x + added_vert * ca_pitch_x) / (m_tot + added_vert)
    dc_pitch_z = (m_tot * mc_z + added_vert * ca_pitch_z) / (m_tot + added_vert)
    dc_yaw_x = (m_tot * mc_x + added_lat * ca_yaw_x) / (m_tot + added_lat)
    dc_yaw_z = (m_tot * mc_z + added_lat * ca_yaw_z) / (m_tot + added_lat)

    # ---- physical moments of inertia about the mass centre --------------------
    rs2 = r_scale**2 * length**2
    k_roll_s = ints["s_r2"] / ints["area"] * rs2  # thin shell on the profile
    k_tr_s = (ints["s_x2"] / ints["area"] - ints["x_area"] ** 2) * length**2 + 0.5 * k_roll_s
    j_roll_g = ints["jxx"] / ints["volume"] * rs2  # solid of revolution
    j_tr_g = (ints["jx2"] / ints["volume"] - ints["x_volume"] ** 2) * length**2 + ints["jr2"] / ints["volume"] * rs2
    # each hull axis lies in the x-y plane at ±phi: its own roll inertia projects on
    # the x (roll) and y (pitch) axes; z (yaw) is always transverse to it
    dxs, dzs = cg_x - mc_x, cg_z - mc_z
    dxg = hx - mc_x
    i_roll = m_s * (k_roll_s + dzs**2) + m_gas_hull * (j_roll_g * c * c + j_tr_g * s * s + hy**2 + mc_z**2)
    i_pitch = m_s * (k_tr_s + dxs**2 + dzs**2) + m_gas_hull * (j_tr_g * c * c + j_roll_g * s * s + dxg**2 + mc_z**2)
    i_yaw = m_s * (k_tr_s + dxs**2) + m_gas_hull * (j_tr_g + dxg**2 + hy**2)
    p_xz = m_s * dxs * dzs + m_gas_hull * dxg * (0.0 - mc_z)
    for d in fins:
        dx, dz = d["x"] - mc_x, d["z"] - mc_z
        own_c = d["chord"] ** 2 / 12.0
        own_b = d["span"] ** 2 / 12.0
        if d["fin"].normal == "z":
            i_roll = i_roll + d["m"] * (d["y"] ** 2 + dz**2 + own_b)
            i_yaw = i_yaw + d["m"] * (dx**2 + d["y"] ** 2 + own_c + own_b)
            i_pitch = i_pitch + d["m"] * (dx**2 + dz**2 + own_c)
        else:
            i_roll = i_roll + d["m"] * (d["y"] ** 2 + dz**2 + own_b)
            i_pitch = i_pitch + d["m"] * (dx**2 + dz**2 + own_c + own_b)
            i_yaw = i_yaw + d["m"] * (dx**2 + d["y"] ** 2 + own_c)
        p_xz = p_xz + d["m"] * dx * dz
    for m, x, z in pts:
        i_roll = i_roll + m * (z - mc_z) ** 2
        i_pitch = i_pitch + m * ((x - mc_x) ** 2 + (z - mc_z) ** 2)
        i_yaw = i_yaw + m * (x - mc_x) ** 2
        p_xz = p_xz + m * (x - mc_x) * (z - mc_z)

    # ---- additional moments of inertia ----------------------------------------
    i_fluid = m_air_hull * ((0.5 * length) ** 2 + (0.5 * length / f_eq) ** 2) / 5.0
    hull_rot = kr * i_fluid  # per hull, about a transverse axis
    add_pitch = nh * hull_rot * c * c + hull_vert * (hx - ca_pitch_x) ** 2
    add_yaw = nh * hull_rot + hull_lat * (hx - ca_yaw_x) ** 2 + hull_long * hy**2
    add_roll = hull_vert * hy**2
    add_pxz = hull_lat * (hx - ca_yaw_x) * (0.0 - ca_yaw_z)
    for d in hor:
        add_pitch = add_pitch + d["ma"] * ((d["x"] - ca_pitch_x) ** 2 + d["chord"] ** 2 / 32.0)
        add_roll = add_roll + d["ma"] * (d["y"] ** 2 + d["span"] ** 2 / 12.0)
    for d in ver:
        dxv, dzv = d["x"] - ca_yaw_x, d["z"] - ca_yaw_z
        add_yaw = add_yaw + d["ma"] * (dxv**2 + d["chord"] ** 2 / 32.0)
        add_roll = add_roll + d["ma"] * (d["z"] ** 2 + d["span"] ** 2 / 12.0)
        add_pxz = add_pxz + d["ma"] * dxv * dzv

    # ---- apparent (physical + additional) about the dynamic centres -------------
    app_pitch = (i_pitch + m_tot * ((mc_x - dc_pitch_x) ** 2 + (mc_z - dc_pitch_z) ** 2)
                 + add_pitch + added_vert * ((ca_pitch_x - dc_pitch_x) ** 2 + (ca_pitch_z - dc_pitch_z) ** 2))
    app_yaw = i_yaw + m_tot * (mc_x - dc_yaw_x) ** 2 + add_yaw + added_lat * (ca_yaw_x - dc_yaw_x) ** 2
    app_roll = i_roll + m_tot * (mc_z - dc_yaw_z) ** 2 + add_roll + added_lat * (ca_yaw_z - dc_yaw_z) ** 2
    app_pxz = (p_xz + m_tot * (mc_x - dc_yaw_x) * (mc_z - dc_yaw_z) + add_pxz
               + added_lat * (ca_yaw_x - dc_yaw_x) * (ca_yaw_z - dc_yaw_z))

    vals = dict(
        volume_ft3=vol, altitude_ft=np.broadcast_to(np.asarray(altitude_ft, float), vol.shape),
        length_ft=length, fineness_ratio_equivalent=f_eq,
        balloon_weight_lb=w, structure_mass=m_s, gas_mass=m_gas, tail_air_mass=m_tail_air,
        cg_x=cg_x, cg_z=cg_z, mass=m_tot, mc_x=mc_x, mc_z=mc_z,
        added_long=added_long, added_vert=added_vert, added_lat=added_lat,
        ca_pitch_x=ca_pitch_x, ca_pitch_z=ca_pitch_z, ca_yaw_x=ca_yaw_x, ca_yaw_z=ca_yaw_z,
        dc_pitch_x=dc_pitch_x, dc_pitch_z=dc_pitch_z, dc_yaw_x=dc_yaw_x, dc_yaw_z=dc_yaw_z,
        apparent_long=m_tot + added_long, apparent_vert=m_tot + added_vert,
        apparent_lat=m_tot + added_lat,
        inertia_roll=i_roll, inertia_pitch=i_pitch, inertia_yaw=i_yaw, product_xz=p_xz,
        added_inertia_roll=add_roll, added_inertia_pitch=add_pitch, added_inertia_yaw=add_yaw,
        added_product_xz=add_pxz,
        apparent_inertia_roll=app_roll, apparent_inertia_pitch=app_pitch,
        apparent_inertia_yaw=app_yaw, apparent_product_xz=app_pxz,
    )
    vals = {k: scalar_or_array(np.broadcast_to(np.asarray(v, float), vol.shape).copy(), vol)
            for k, v in vals.items()}
    return MassCharacteristics(shape=shape_name, **vals)


def kite_balloon_body(
    volume_ft3: float,
    fineness_ratio: float,
    rudder_chord_ft: float,
    rudder_span_ft: float,
    rudder_tip_radius_ft: float = 0.0,
    horizontal_scale: float = 0.8,
    k_l: float = 0.287,
    rudder_volume_ft3: float = 0.0,
    horizontal_volume_ft3: float = 0.0,
    horizontal_air_filled: bool = False,
) -> Body:
    """Body of a single-hull kite balloon with a lower rudder and two horizontal fins (R3 §III.B).

    The hull follows :class:`HullProfile` with the maximum diameter at ``k_l``
    (default: the BJ's 0.287 of R1 Table XV) and the given length/diameter ratio,
    so its length is ``L = (V f² / v₁)^(1/3)`` with ``v₁`` the profile volume at
    unit length and diameter.  The rudder's plan area is its chord × span less
    the corner rounded to the tip radius, ``(1 − pi/4) R²``; its equivalent
    rectangle keeps the span.  Horizontal fins are ``horizontal_scale`` of the
    rudder in every dimension.

    Parameters
    ----------
    volume_ft3 : float
        Hull volume, ft³, > 0.
    fineness_ratio : float
        Hull length over maximum diameter, > 0.
    rudder_chord_ft, rudder_span_ft : float
        Rudder chord A and span B, ft, > 0.
    rudder_tip_radius_ft : float
        Rudder tip radius R, ft, ≥ 0.
    horizontal_scale : float
        Horizontal-fin dimensions over rudder dimensions, > 0.
    k_l : float
        Station of the maximum diameter, fraction of the length.
    rudder_volume_ft3, horizontal_volume_ft3 : float
        Inflated volume of the rudder (air) and of each horizontal fin, ft³.
    horizontal_air_filled : bool
        Whether the horizontal fins hold air (else lifting gas).

    Returns
    -------
    Body
    """
    vol = float(check_positive(volume_ft3, "volume_ft3", "ft³"))
    f = float(check_positive(fineness_ratio, "fineness_ratio"))
    a = float(check_positive(rudder_chord_ft, "rudder_chord_ft", "ft"))
    b = float(check_positive(rudder_span_ft, "rudder_span_ft", "ft"))
    r = float(check_array(rudder_tip_radius_ft, "rudder_tip_radius_ft", 0.0, min(a, b), unit="ft"))
    hs = float(check_positive(horizontal_scale, "horizontal_scale"))
    v1 = HullProfile(k_l).integrals(1.0)["volume"]
    length = (vol * f * f / v1) ** (1.0 / 3.0)
    bare = Body(length, vol, k_l)
    area = a * b - (1.0 - np.pi / 4.0) * r * r
    rud = _fin_on_hull(length, bare.radius_ft, area, b * b / area, "y", 1, True, rudder_volume_ft3, True)
    hor = _fin_on_hull(length, bare.radius_ft, area * hs * hs, b * b / area, "z", 2, True,
                       horizontal_volume_ft3, horizontal_air_filled)
    return replace(bare, fins=(rud, hor))
