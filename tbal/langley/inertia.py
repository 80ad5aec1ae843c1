"""R2 analytical masses and inertias of the hull: slicing, gas and shell properties, totals (SI).

The inflated hull (R2 Table I: stations and radii from the nose) is sliced
normal to its axis into ``n_segments`` segments of equal width; between the
table's stations the radius is interpolated linearly, and each segment is the
frustum (gas) or hollow truncated cone (shell) through its end radii — R2's
procedure.  Segment volume, mass, centroid and inertias are integrated exactly
(Gauss–Legendre, exact for the polynomial integrands of a frustum) and
transferred to the body's centre of mass with the parallel-axis theorem.

The totals follow R2 eqs 21-23: m_y,t = m_s + m_g + m_y,a, the centre of
mass l_x and the yaw inertia I_zz about it.  Axes: x from the nose aft;
I_xx roll about the axis, I_yy = I_zz about a transverse axis through the
body's own centroid.  The apparent mass is in :mod:`tbal.langley.apparent_mass`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..validation import check_array, check_positive, check_range

__all__ = [
    "check_hull",
    "hull_segments",
    "BodyProperties",
    "gas_properties",
    "shell_properties",
    "radius_of_gyration",
    "MassComponents",
    "MassTotals",
    "combine",
]

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)


def check_hull(stations_m: np.ndarray, radii_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Validate a tabulated hull and return it as flat float arrays.

    Parameters
    ----------
    stations_m : array_like
        Distances of the tabulated stations from the nose, m (strictly increasing, ≥ 0).
    radii_m : array_like
        Hull radius at each station, m (≥ 0).

    Returns
    -------
    stations_m, radii_m : ndarray
        The validated stations and radii, m.

    Raises
    ------
    ValueError
        For mismatched lengths, fewer than two stations or stations not increasing.
    """
    x = check_array(stations_m, "stations_m", 0.0, unit="m").ravel()
    r = check_array(radii_m, "radii_m", 0.0, unit="m").ravel()
    if x.size != r.size or x.size < 2:
        raise ValueError(
            f"stations_m and radii_m must have the same length >= 2, got {x.size} and {r.size}"
        )
    if np.any(np.diff(x) <= 0.0):
        raise ValueError("stations_m must increase strictly from the nose")
    return x, r



def hull_segments(
    stations_m: np.ndarray, radii_m: np.ndarray, n_segments: int = 35
) -> tuple[np.ndarray, np.ndarray]:
    """Equal-width slicing of a tabulated hull.

    Parameters
    ----------
    stations_m : array_like
        Distances of the tabulated stations from the nose, m (increasing).
    radii_m : array_like
        Hull radius at each station, m.
    n_segments : int
        Number of slices (R2 uses 35).

    Returns
    -------
    edges_m, radii_m : ndarray
        The ``n_segments + 1`` slice positions from the nose and the radius
        there (linear interpolation of the table), m.
    """
    x, r = check_hull(stations_m, radii_m)
    n = int(check_range(n_segments, "n_segments", 1, 1_000_000))
    edges = np.linspace(x[0], x[-1], n + 1)
    return edges, np.interp(edges, x, r)


def _quadrature(edges: np.ndarray, rad: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Nodes x, radii r, weights dx and slope dr/dx per segment (shape (n, 4))."""
    h = np.diff(edges)
    mid = 0.5 * (edges[:-1] + edges[1:])
    xs = mid[:, None] + 0.5 * h[:, None] * _GAUSS_X
    t = 0.5 * (_GAUSS_X + 1.0)
    rs = rad[:-1, None] + (rad[1:] - rad[:-1])[:, None] * t
    w = 0.5 * h[:, None] * _GAUSS_W
    slope = (np.diff(rad) / h)[:, None]
    return xs, rs, w, slope


@dataclass(frozen=True)
class BodyProperties:
    """Mass properties of a body of revolution (gas, shell or apparent mass).

    Parameters
    ----------
    mass_kg : float
        Mass, kg.
    centroid_m : float
        Centre of mass, distance from the nose, m.
    i_xx_kg_m2 : float
        Roll inertia about the axis of symmetry, kg m².
    i_yy_kg_m2 : float
        Pitch (= yaw) inertia about a transverse axis through the centroid, kg m².
    volume_m3 : float
        Enclosed volume (gas) or 0, m³.
    area_m2 : float
        Surface area (shell) or 0, m².
    segments : pandas.DataFrame
        Per-segment mass, centroid and own inertias (``x0_m, x1_m, mass_kg,
        centroid_m, i_xx_kg_m2, i_yy_kg_m2``).
    """

    mass_kg: float
    centroid_m: float
    i_xx_kg_m2: float
    i_yy_kg_m2: float
    volume_m3: float = 0.0
    area_m2: float = 0.0
    segments: pd.DataFrame = field(default_factory=pd.DataFrame, repr=False, compare=False)

    def to_frame(self) -> pd.DataFrame:
        """The totals as a one-column table.

        Returns
        -------
        pandas.DataFrame
            Index: quantity; columns ``value``, ``unit``.
        """
        rows = [
            ("mass", self.mass_kg, "kg"),
            ("centroid from nose", self.centroid_m, "m"),
            ("I_xx", self.i_xx_kg_m2, "kg m²"),
            ("I_yy = I_zz", self.i_yy_kg_m2, "kg m²"),
            ("volume", self.volume_m3, "m³"),
            ("area", self.area_m2, "m²"),
        ]
        return pd.DataFrame(rows, columns=["quantity", "value", "unit"]).set_index("quantity")


def _assemble(
    edges: np.ndarray, m: np.ndarray, xc: np.ndarray, ixx: np.ndarray, iyy_own: np.ndarray,
    volume: float = 0.0, area: float = 0.0,
) -> BodyProperties:
    mass = float(m.sum())
    if mass <= 0.0:
        raise ValueError("the body has no mass: radii_m are all zero or the density is zero")
    xbar = float(np.sum(m * xc) / mass)
    i_yy = float(np.sum(iyy_own + m * (xc - xbar) ** 2))
    seg = pd.DataFrame(
        {"x0_m": edges[:-1], "x1_m": edges[1:], "mass_kg": m, "centroid_m": xc,
         "i_xx_kg_m2": ixx, "i_yy_kg_m2": iyy_own}
    )
    return BodyProperties(mass, xbar, float(ixx.sum()), i_yy, volume, area, seg)


def gas_properties(
    stations_m: np.ndarray, radii_m: np.ndarray, gas_density_kg_m3: float, n_segments: int = 35
) -> BodyProperties:
    """Mass properties of the inflation gas treated as rigid frustums (R2 sketch 1).

    Parameters
    ----------
    stations_m : array_like
        Hull stations from the nose, m.
    radii_m : array_like
        Hull radii at the stations, m.
    gas_density_kg_m3 : float
        Gas density, kg/m³ (1.0 gives the volume's geometric moments).
    n_segments : int
        Number of equal-width frustums.

    Returns
    -------
    BodyProperties
        Volume, mass, centroid b from the nose, I_xx,g and I_yy,g.
    """
    rho = float(check_positive(gas_density_kg_m3, "gas_density_kg_m3", "kg/m³"))
    edges, rad = hull_segments(stations_m, radii_m, n_segments)
    xs, rs, w, _ = _quadrature(edges, rad)
    area = np.pi * rs**2
    vol = np.sum(area * w, axis=1)
    m = rho * vol
    xc = np.divide(np.sum(area * xs * w, axis=1), vol, out=xs[:, 0].copy(), where=vol > 0)
    ixx = rho * np.sum(0.5 * np.pi * rs**4 * w, axis=1)
    iyy = rho * np.sum(np.pi * (0.25 * rs**4 + rs**2 * (xs - xc[:, None]) ** 2) * w, axis=1)
    return _assemble(edges, m, xc, ixx, iyy, volume=float(vol.sum()))


def shell_properties(
    stations_m: np.ndarray,
    radii_m: np.ndarray,
    areal_density_kg_m2: float,
    n_segments: int = 35,
    seam_mass_per_length_kg_m: float = 0.0,
    n_seams: int = 0,
) -> BodyProperties:
    """Mass properties of a uniform hull shell with meridional seam tapes.

    Each segment is a hollow truncated cone of uniform areal density; the
    seam tapes on it are point masses spread evenly around the segment's
    mean radius at its mid-station.

    Parameters
    ----------
    stations_m : array_like
        Hull stations from the nose, m.
    radii_m : array_like
        Hull radii, m.
    areal_density_kg_m2 : float
        Fabric mass per unit area, kg/m² (≥ 0).
    n_segments : int
        Number of equal-width rings.
    seam_mass_per_length_kg_m : float
        Mass of one seam tape per unit meridian length, kg/m (≥ 0).
    n_seams : int
        Number of meridional seams (≥ 0).

    Returns
    -------
    BodyProperties
        Area, mass, centroid from the nose, I_xx,s and I_yy,s of the hull shell.
    """
    sigma = float(check_array(areal_density_kg_m2, "areal_density_kg_m2", 0.0, unit="kg/m²"))
    lam = float(check_array(seam_mass_per_length_kg_m, "seam_mass_per_length_kg_m", 0.0, unit="kg/m"))
    ns = int(check_range(n_seams, "n_seams", 0, 10_000))
    edges, rad = hull_segments(stations_m, radii_m, n_segments)
    xs, rs, w, slope = _quadrature(edges, rad)
    ds = w * np.sqrt(1.0 + slope**2)
    ring = 2.0 * np.pi * rs * ds
    area = np.sum(ring, axis=1)
    m_fab = sigma * area
    xc_fab = np.divide(np.sum(ring * xs, axis=1), area, out=xs[:, 0].copy(), where=area > 0)
    ixx_fab = sigma * np.sum(ring * rs**2, axis=1)
    iyy_fab = sigma * np.sum(ring * (0.5 * rs**2 + (xs - xc_fab[:, None]) ** 2), axis=1)
    # seam tapes: point masses at the segment mid-station and mean radius
    slant = np.sum(ds, axis=1)
    m_seam = lam * ns * slant
    x_mid = 0.5 * (edges[:-1] + edges[1:])
    r_mid = 0.5 * (rad[:-1] + rad[1:])
    m = m_fab + m_seam
    xc = np.divide(m_fab * xc_fab + m_seam * x_mid, m, out=x_mid.copy(), where=m > 0)
    ixx = ixx_fab + m_seam * r_mid**2
    iyy = (iyy_fab + m_fab * (xc_fab - xc) ** 2
           + m_seam * (0.5 * r_mid**2 + (x_mid - xc) ** 2))
    return _assemble(edges, m, xc, ixx, iyy, area=float(area.sum()))


def radius_of_gyration(mass_kg: float | np.ndarray, inertia_kg_m2: float | np.ndarray) -> float | np.ndarray:
    """Radius of gyration k = √(I / m).

    Parameters
    ----------
    mass_kg : float or array_like
        Mass, kg (> 0).
    inertia_kg_m2 : float or array_like
        Moment of inertia about the axis of interest, kg m² (≥ 0).

    Returns
    -------
    float or ndarray
        k, m.
    """
    m = check_positive(mass_kg, "mass_kg", "kg")
    i = check_array(inertia_kg_m2, "inertia_kg_m2", 0.0, unit="kg m²")
    out = np.sqrt(i / m)
    return float(out) if np.ndim(out) == 0 else out


@dataclass(frozen=True)
class MassComponents:
    """Structure, gas and apparent-mass properties (one column of R2 Table III).

    Parameters
    ----------
    m_s_kg, a_m, i_xx_s_kg_m2, i_yy_s_kg_m2 : float
        Structure: mass, nose to centre of mass (m), roll and yaw inertias.
    m_g_kg, b_m, i_xx_g_kg_m2, i_yy_g_kg_m2 : float
        Inflation gas: mass, nose to centroid (m), roll and yaw inertias.
    m_x_a_kg, m_y_a_kg, c_m, i_xx_a_kg_m2, i_yy_a_kg_m2 : float
        Apparent mass: axial and lateral masses, nose to centroid (m), roll and
        yaw inertias.
    """

    m_s_kg: float
    a_m: float
    i_xx_s_kg_m2: float
    i_yy_s_kg_m2: float
    m_g_kg: float
    b_m: float
    i_xx_g_kg_m2: float
    i_yy_g_kg_m2: float
    m_x_a_kg: float
    m_y_a_kg: float
    c_m: float
    i_xx_a_kg_m2: float
    i_yy_a_kg_m2: float


@dataclass(frozen=True)
class MassTotals:
    """Whole-balloon mass properties (R2 Table III, "Total balloon").

    Parameters
    ----------
    l_x_m : float
        Nose to centre of mass including lateral apparent mass (eq. 23), m.
    m_x_t_kg : float
        Total mass for axial accelerations, kg.
    m_y_t_kg : float
        Total mass for lateral accelerations (eq. 21), kg.
    i_xx_kg_m2 : float
        Total roll inertia, kg m².
    i_yy_kg_m2 : float
        Total yaw (= pitch) inertia about l_x (eq. 22), kg m².
    """

    l_x_m: float
    m_x_t_kg: float
    m_y_t_kg: float
    i_xx_kg_m2: float
    i_yy_kg_m2: float

    def to_frame(self) -> pd.DataFrame:
        """The totals with R2 Table III's row keys.

        Returns
        -------
        pandas.DataFrame
            Index ``l_x, m_x_t, m_y_t, I_xx, I_yy``; columns ``value``, ``unit``.
        """
        rows = [("l_x", self.l_x_m, "m"), ("m_x_t", self.m_x_t_kg, "kg"),
                ("m_y_t", self.m_y_t_kg, "kg"), ("I_xx", self.i_xx_kg_m2, "kg m2"),
                ("I_yy", self.i_yy_kg_m2, "kg m2")]
        return pd.DataFrame(rows, columns=["row", "value", "unit"]).set_index("row")


def combine(c: MassComponents) -> MassTotals:
    """Total balloon mass properties from its components, R2 eqs 21-23.

    Parameters
    ----------
    c : MassComponents
        Structure, gas and apparent-mass properties.

    Returns
    -------
    MassTotals
        l_x, m_x,t, m_y,t, I_xx and I_yy = I_zz.
    """
    for name in ("m_s_kg", "m_g_kg", "m_x_a_kg", "m_y_a_kg"):
        check_array(getattr(c, name), name, 0.0, unit="kg")
    m_yt = c.m_s_kg + c.m_g_kg + c.m_y_a_kg
    if m_yt <= 0.0:
        raise ValueError("m_s_kg + m_g_kg + m_y_a_kg must be > 0")
    l_x = (c.m_s_kg * c.a_m + c.m_g_kg * c.b_m + c.m_y_a_kg * c.c_m) / m_yt
    i_zz = (c.i_yy_s_kg_m2 + c.m_s_kg * (c.a_m - l_x) ** 2
            + c.i_yy_g_kg_m2 + c.m_g_kg * (l_x - c.b_m) ** 2
            + c.i_yy_a_kg_m2 + c.m_y_a_kg * (l_x - c.c_m) ** 2)
    return MassTotals(
        l_x_m=float(l_x),
        m_x_t_kg=float(c.m_s_kg + c.m_g_kg + c.m_x_a_kg),
        m_y_t_kg=float(m_yt),
        i_xx_kg_m2=float(c.i_xx_s_kg_m2 + c.i_xx_g_kg_m2 + c.i_xx_a_kg_m2),
        i_yy_kg_m2=float(i_zz),
    )
