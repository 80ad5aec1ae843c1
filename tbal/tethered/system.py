"""R3 tethered balloon: the frozen system description.

:class:`TetheredBalloon` holds everything the N-link model needs: balloon mass,
inertia and the body points where each load acts, the aerodynamic tables and
rate derivatives, the tether, the wind profile and the ground altitude.
:class:`CoefficientTable` is the one interpolator of the aerodynamic tables
(linear, extrapolated linearly from the end intervals).  R3's published inputs
are read by :mod:`tbal.tethered.cases`; the equations of motion, equilibrium
and linear models live in the sibling modules (this module imports none of
them: the package attaches the convenience methods ``equilibrium()``,
``longitudinal()``, ``lateral()`` and ``generalized_accelerations()``).

Body points are given as R3's printout gives them: ``(aft, below)`` in ft from
the bridle confluence point C, "aft" along the hull axis and "below" along the
body vertical (negative = above C).  Internally the body frame is x forward
(nose), y right, z down.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from dataclasses import dataclass, replace
from functools import cached_property
from typing import Callable, Sequence, TypeVar

import numpy as np

from ..units import DEG, G0_FPS2
from ..validation import check_array, check_positive
from ..wind import TabulatedWind

__all__ = ["TetheredBalloon", "CoefficientTable", "FAIR_SITE_ALTITUDE_FT", "BODY_POINTS"]

T = TypeVar("T")

#: Fair Site ground altitude, ft MSL (R3 printout wind profile, first non-zero level).
FAIR_SITE_ALTITUDE_FT: float = 4713.0
#: body points that may carry the air data (``airspeed_point`` etc.).
BODY_POINTS: tuple[str, ...] = ("cg", "confluence", "aero_centre", "dynamic_centre")


class CoefficientTable:
    """Three coefficient columns on one grid, linear with linear extrapolation.

    Parameters
    ----------
    grid : sequence of float
        Strictly increasing abscissae (deg), at least two.
    columns : sequence of three sequences of float
        The three coefficients at each grid point.

    Notes
    -----
    Called with a Python float it returns three floats (the fast path of a
    single state); with an array of shape ``(B,)`` it returns an array
    ``(3, B)``.  ``side`` chooses the interval at a grid point (``"left"``:
    the interval below); values are continuous, so only slopes differ.
    """

    __slots__ = ("grid", "values", "slope", "_grid_list", "_value_lists", "_slope_lists")

    def __init__(self, grid: Sequence[float], columns: Sequence[Sequence[float]]):
        g = np.asarray(grid, float)
        v = np.asarray(columns, float)
        if g.ndim != 1 or g.size < 2 or np.any(np.diff(g) <= 0) or v.shape != (3, g.size):
            raise ValueError("grid must be strictly increasing (>= 2 entries) with three "
                             "columns of one value per grid point")
        self.grid = g
        self.values = v
        self.slope = np.diff(v, axis=1) / np.diff(g)
        self._grid_list = g.tolist()
        self._value_lists = v.tolist()
        self._slope_lists = self.slope.tolist()

    def interval(self, x: "float | np.ndarray", side: str = "left") -> "int | np.ndarray":
        """Index of the interval used at ``x`` (clipped to the end intervals).

        Parameters
        ----------
        x : float or ndarray
            Abscissa, deg.
        side : str
            ``"left"`` or ``"right"``: the interval below or above a grid point.

        Returns
        -------
        int or ndarray of int
        """
        k = len(self._grid_list) - 2
        if isinstance(x, float):
            i = (bisect_left if side == "left" else bisect_right)(self._grid_list, x) - 1
            return min(max(i, 0), k)
        return np.clip(np.searchsorted(self.grid, x, side) - 1, 0, k)

    def __call__(self, x: "float | np.ndarray", side: str = "left"):
        """The three coefficients at ``x`` (deg): three floats, or an array (3, ...)."""
        i = self.interval(x, side)
        if isinstance(x, float):
            dx = x - self._grid_list[i]
            (v0, v1, v2), (s0, s1, s2) = self._value_lists, self._slope_lists
            return v0[i] + s0[i] * dx, v1[i] + s1[i] * dx, v2[i] + s2[i] * dx
        return self.values[:, i] + self.slope[:, i] * (x - self.grid[i])

    def slopes(self, x: "float | np.ndarray", side: str = "left") -> np.ndarray:
        """Slopes (per deg) of the three coefficients in the interval used at ``x``.

        Parameters
        ----------
        x : float or ndarray
            Abscissa, deg.
        side : str
            ``"left"`` or ``"right"`` (see :meth:`interval`).

        Returns
        -------
        ndarray
            Shape ``(3,)`` or ``(3, ...)``.
        """
        return self.slope[:, self.interval(x, side)]

    def segment(self, x: float, side: str = "left") -> "CoefficientTable":
        """The interval used at ``x`` as a table of its own, extended linearly both ways.

        Its values agree with this table's throughout that interval; beyond it they follow
        the interval's slopes instead of the next ones, so the coefficients have no kink at
        the neighbouring grid points (for differentiating at ``x``).

        Parameters
        ----------
        x : float
            Abscissa, deg.
        side : str
            ``"left"`` or ``"right"`` (see :meth:`interval`).

        Returns
        -------
        CoefficientTable
            Two grid points.
        """
        i = int(self.interval(float(x), side))
        return CoefficientTable(self.grid[i:i + 2], self.values[:, i:i + 2])


@dataclass(frozen=True)
class TetheredBalloon:
    """A rigid balloon pinned at its bridle confluence point on an N-link tether.

    Units: ft, slug, lb, s, rad.  Body points are ``(aft, below)`` ft from the
    confluence point C (R3's RJ, RK: negative "below" = above C).

    Parameters
    ----------
    mass_slug : float
        Physical balloon mass including gas and ballonet air, without payload (R3 Table II).
    added_mass_axial_slug, added_mass_lateral_slug, added_mass_vertical_slug : float
        Additional (apparent) air mass for acceleration along the body x, y, z axes.
    inertia_pitch_slugft2, inertia_yaw_slugft2, inertia_roll_slugft2 : float
        Apparent-mass moments of inertia about the dynamic centre (R3 IYB, IZB, IXB).
    inertia_xz_slugft2 : float
        Apparent product of inertia ∫xz dm in body axes x forward, z down; R3's
        IXZB is given for x aft, so this is −IXZB.
    dynamic_centre_pitch_ft, dynamic_centre_yaw_ft : tuple of float
        Dynamic centres for x/z and for y accelerations (R3 RJM, RKM of Tables IX, VIII).
    aero_centre_ft : tuple of float
        Aerodynamic reference point, the centre of hull volume (RJA, RKA).
    cg_ft : tuple of float
        Centre of gravity of the balloon weight (RJG, RKG).
    buoyancy_centre_ft : tuple of float
        Centre of buoyancy (RJB, RKB).
    gross_lift_lb : float
        Gross buoyancy (R3 LS), lb.
    balloon_weight_lb : float
        Balloon weight including gas, without payload (R3 WB), lb.
    payload_slug : float
        Payload mass at C (R3 MPL); its weight is ``payload_slug * g``.
    ref_area_ft2, ref_length_ft : float
        Aerodynamic reference area ∀^(2/3) and length ∀^(1/3) (R3 SB, DB).
    alpha_deg, cl, cd, cm : tuple of float
        Longitudinal tables (R3 Table IV), linearly interpolated (and linearly
        extrapolated from the end intervals); moments about ``aero_centre_ft``.
    cl_q, cm_q : float
        Lift and pitching moment due to pitch rate, 1/rad, per unit q·c/V.
    cd_q_factor : float
        C_Dq = ``cd_q_factor`` · C_L(α) · C_Lq (R3 Table IV: 0.9).
    beta_deg, cy, cn, cl_roll : tuple of float
        Lateral tables (R3 Table V) against sideslip, linearly inter/extrapolated.
    cy_r, cn_r, cl_r, cy_p, cn_p, cl_p : float
        Lateral rate derivatives (yaw rate r, roll rate p), 1/rad, per unit r·b/V, p·b/V.
    tether_length_ft : float
        Tether length from the anchor to C, ft.
    tether_weight_lb_per_ft : float
        Tether weight per foot, lb/ft.
    tether_diameter_ft : float
        Tether diameter, ft.
    tether_cd : float
        Tether normal drag coefficient.
    tether_drag_points : int
        Gauss–Legendre points per link for the normal drag (1 = at the link
        midpoint, as R3's link model; 3 integrates the distributed drag).
    wind : TabulatedWind
        Wind speed (ft/s) against altitude (ft MSL); it blows along +X.
        Its directions, if any, are bearings the wind blows *toward*
        (:func:`tbal.tethered.winds.pilot_reading_wind`); the planar model uses them only to
        place the X axis on the map (:func:`tbal.tethered.equilibrium.confluence_offset_ne`).
    ground_altitude_ft : float
        Anchor altitude, ft MSL.
    n_links : int
        Number of rigid links of equal length (≥ 1); R3 uses 3.
    aero_damping_scale : float
        Factor on every aerodynamic rate derivative (1.0 = as estimated).
    lateral_air_datum_ft : float or None
        Altitude datum (ft MSL) used for wind and density in the lateral
        linear model; ``None`` = ``ground_altitude_ft``.  R3's Table VIII
        printout was computed as if the datum were 0 ft MSL.
    lateral_drag_follows_sideslip : bool
        Whether balloon drag acts along the full relative wind, sideslip
        included (the physical choice), or along its projection on the body
        x–z plane (``False``, as R3's lateral equations, whose printed roots
        need it).
    roll_side_force_arm : str
        ``"physical"`` or ``"r3"``: R3's roll equation takes the side force's
        arm about the nose axis as RKA·sin θ instead of RKA.
    airspeed_point, angle_of_attack_point, sideslip_point : str
        Body point whose velocity relative to the air gives the dynamic
        pressure, the angle of attack and the sideslip: ``"cg"``,
        ``"confluence"``, ``"aero_centre"`` or ``"dynamic_centre"``.  The
        defaults (G, C, G) are the choices that reproduce R3's printed
        damping matrices.
    label : str
        Case name.
    """

    mass_slug: float
    added_mass_axial_slug: float
    added_mass_lateral_slug: float
    added_mass_vertical_slug: float
    inertia_pitch_slugft2: float
    inertia_yaw_slugft2: float
    inertia_roll_slugft2: float
    inertia_xz_slugft2: float
    dynamic_centre_pitch_ft: tuple[float, float]
    dynamic_centre_yaw_ft: tuple[float, float]
    aero_centre_ft: tuple[float, float]
    cg_ft: tuple[float, float]
    buoyancy_centre_ft: tuple[float, float]
    gross_lift_lb: float
    balloon_weight_lb: float
    payload_slug: float
    ref_area_ft2: float
    ref_length_ft: float
    alpha_deg: tuple[float, ...]
    cl: tuple[float, ...]
    cd: tuple[float, ...]
    cm: tuple[float, ...]
    cl_q: float
    cm_q: float
    cd_q_factor: float
    beta_deg: tuple[float, ...]
    cy: tuple[float, ...]
    cn: tuple[float, ...]
    cl_roll: tuple[float, ...]
    cy_r: float
    cn_r: float
    cl_r: float
    cy_p: float
    cn_p: float
    cl_p: float
    tether_length_ft: float
    tether_weight_lb_per_ft: float
    tether_diameter_ft: float
    tether_cd: float
    wind: TabulatedWind
    tether_drag_points: int = 1
    ground_altitude_ft: float = FAIR_SITE_ALTITUDE_FT
    n_links: int = 3
    aero_damping_scale: float = 1.0
    lateral_air_datum_ft: float | None = None
    lateral_drag_follows_sideslip: bool = False
    roll_side_force_arm: str = "physical"
    airspeed_point: str = "cg"
    angle_of_attack_point: str = "confluence"
    sideslip_point: str = "cg"
    label: str = ""

    def __post_init__(self) -> None:
        for name in ("mass_slug", "inertia_pitch_slugft2", "inertia_yaw_slugft2",
                     "inertia_roll_slugft2", "gross_lift_lb", "balloon_weight_lb",
                     "ref_area_ft2", "ref_length_ft", "tether_length_ft",
                     "tether_diameter_ft"):
            check_positive(getattr(self, name), name, "")
        for name in ("added_mass_axial_slug", "added_mass_lateral_slug",
                     "added_mass_vertical_slug", "payload_slug", "tether_weight_lb_per_ft",
                     "tether_cd", "aero_damping_scale"):
            check_array(getattr(self, name), name, 0.0, np.inf)
        if not isinstance(self.n_links, (int, np.integer)) or self.n_links < 1:
            raise ValueError(f"n_links must be an integer >= 1, got {self.n_links!r}")
        for name in ("airspeed_point", "angle_of_attack_point", "sideslip_point"):
            if getattr(self, name) not in BODY_POINTS:
                raise ValueError(f"{name} must be one of {BODY_POINTS}, got {getattr(self, name)!r}")
        if self.tether_drag_points not in (1, 2, 3, 4, 5):
            raise ValueError(f"tether_drag_points must be 1..5, got {self.tether_drag_points!r}")
        if self.roll_side_force_arm not in ("physical", "r3"):
            raise ValueError("roll_side_force_arm must be 'physical' or 'r3', "
                             f"got {self.roll_side_force_arm!r}")
        for name in ("dynamic_centre_pitch_ft", "dynamic_centre_yaw_ft", "aero_centre_ft",
                     "cg_ft", "buoyancy_centre_ft"):
            p = check_array(getattr(self, name), name)
            if p.shape != (2,):
                raise ValueError(f"{name} must be an (aft, below) pair of ft, got {p.shape}")
            object.__setattr__(self, name, (float(p[0]), float(p[1])))
        for grid, cols in (("alpha_deg", ("cl", "cd", "cm")),
                           ("beta_deg", ("cy", "cn", "cl_roll"))):
            x = check_array(getattr(self, grid), grid, -90.0, 90.0, unit="deg")
            if x.ndim != 1 or x.size < 2 or np.any(np.diff(x) <= 0):
                raise ValueError(f"{grid} must be strictly increasing with >= 2 entries")
            object.__setattr__(self, grid, tuple(float(v) for v in x))
            for c in cols:
                y = check_array(getattr(self, c), c)
                if y.shape != x.shape:
                    raise ValueError(f"{c} must have one value per {grid} entry ({x.size})")
                object.__setattr__(self, c, tuple(float(v) for v in y))
        if not isinstance(self.wind, TabulatedWind):
            raise ValueError("wind must be a tbal.wind.TabulatedWind")
        lo, hi = self.wind.range_ft
        if not lo <= self.ground_altitude_ft < hi:
            raise ValueError(f"ground_altitude_ft must lie in the wind profile's range "
                             f"[{lo}, {hi}) ft, got {self.ground_altitude_ft}")

    # ---- derived quantities -------------------------------------------------
    @property
    def link_lengths_ft(self) -> np.ndarray:
        """Length of each link, ft (equal links)."""
        return np.full(self.n_links, self.tether_length_ft / self.n_links)

    @property
    def tether_weight_lb(self) -> float:
        """Total tether weight, lb (R3 WTC)."""
        return self.tether_weight_lb_per_ft * self.tether_length_ft

    @property
    def payload_weight_lb(self) -> float:
        """Payload weight, lb."""
        return self.payload_slug * G0_FPS2

    @property
    def free_lift_lb(self) -> float:
        """Gross lift minus balloon, payload and tether weight, lb (positive to fly)."""
        return self.gross_lift_lb - self.balloon_weight_lb - self.payload_weight_lb - self.tether_weight_lb

    @property
    def n_coordinates(self) -> int:
        """Number of generalized coordinates of the 3-D model, 2N + 3."""
        return 2 * self.n_links + 3

    @cached_property
    def longitudinal_table(self) -> CoefficientTable:
        """C_L, C_D, C_m against α (deg), the one interpolator of Table IV data."""
        return CoefficientTable(self.alpha_deg, (self.cl, self.cd, self.cm))

    @cached_property
    def lateral_table(self) -> CoefficientTable:
        """C_Y, C_n, C_l against β (deg), the one interpolator of Table V data."""
        return CoefficientTable(self.beta_deg, (self.cy, self.cn, self.cl_roll))

    def derived(self, key: str, build: Callable[["TetheredBalloon"], T]) -> T:
        """A quantity derived from this (frozen) system, computed once and kept with it.

        Higher modules cache per-system constants here (e.g. the equations of
        motion keep theirs under ``"equations"``); the cache is no field, so
        it takes no part in equality, hashing or :meth:`with_`.

        Parameters
        ----------
        key : str
            Name of the quantity.
        build : callable
            ``build(system)`` → the quantity; called on the first request only.

        Returns
        -------
        object
            ``build(self)``.
        """
        cache = self.__dict__.get("_derived")
        if cache is None:
            cache = {}
            object.__setattr__(self, "_derived", cache)
        try:
            return cache[key]
        except KeyError:
            value = cache[key] = build(self)
            return value

    def with_(self, **changes) -> "TetheredBalloon":
        """A copy with some fields changed (``dataclasses.replace``).

        Parameters
        ----------
        **changes
            Field names and new values.

        Returns
        -------
        TetheredBalloon
        """
        return replace(self, **changes)

    def aero_coefficients(self, alpha_rad: float = 0.0, beta_rad: float = 0.0) -> dict[str, float]:
        """Static coefficients and slopes at one angle of attack and sideslip.

        Parameters
        ----------
        alpha_rad, beta_rad : float
            Angle of attack and sideslip, rad.

        Returns
        -------
        dict
            ``CL, CD, Cm`` and their α-slopes ``CL_alpha, CD_alpha, Cm_alpha``
            (1/rad), ``CD_q`` = cd_q_factor·CL·CL_q (1/rad), and ``CY, Cn, Cl`` with
            β-slopes ``CY_beta, Cn_beta, Cl_beta`` (1/rad) — R3's CLB, CLAB, CDB,
            CDAB, CMB, CMAB, CDTDB, CYVB, CNVB, CLVB.  At a grid point the slope
            is that of the interval above it.
        """
        out: dict[str, float] = {}
        for table, x, names, kind in ((self.longitudinal_table, alpha_rad, ("CL", "CD", "Cm"), "alpha"),
                                      (self.lateral_table, beta_rad, ("CY", "Cn", "Cl"), "beta")):
            xd = float(x) / DEG
            values = table(xd, side="right")
            slopes = table.slopes(xd, side="right")
            for name, v, s in zip(names, values, slopes):
                out[name] = float(v)
                out[f"{name}_{kind}"] = float(s / DEG)
        out["CD_q"] = self.cd_q_factor * out["CL"] * self.cl_q
        return out
