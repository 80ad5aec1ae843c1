"""R3 tethered balloon: the system description and R3's flight-test inputs.

:class:`TetheredBalloon` holds everything the N-link model needs: balloon mass,
inertia and the body points where each load acts, the aerodynamic tables and
rate derivatives, the tether, the wind profile and the ground altitude.
:func:`flight_test_system` builds it for R3's five White Sands runs from the
published tables (``tbal/data/published/r3_table_*.csv``).

Wind directions: pilot-balloon readings (Table VI) give the bearing the wind
comes *from*, degrees true.  :class:`tbal.wind.TabulatedWind` stores the
direction the wind blows *toward*.  :func:`pilot_reading_wind` is the one place
that converts (via :func:`wind_toward_deg`); every :class:`TabulatedWind` made
here holds "toward" bearings, degrees clockwise from true north (x axis north,
y axis east), and :func:`wind_vector_ne` turns them into (north, east) wind
components.  :func:`wind_from_deg` converts back for display.

Body points are given as R3's printout gives them: ``(aft, below)`` in ft from
the bridle confluence point C, "aft" along the hull axis and "below" along the
body vertical (negative = above C).  Internally the body frame is x forward
(nose), y right, z down.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property, lru_cache
from typing import TYPE_CHECKING, Callable

import numpy as np

from . import published
from .units import DEG, G0_FPS2, IN_FT, KNOT_FPS
from .validation import check_array, check_positive
from .wind import TabulatedWind

if TYPE_CHECKING:  # pragma: no cover
    from .tethered_dynamics import CompiledSystem
    from .tethered_linear import Equilibrium, LinearModel

__all__ = [
    "TetheredBalloon",
    "flight_test_system",
    "printout_wind_profile",
    "pilot_balloon_wind",
    "pilot_reading_wind",
    "wind_toward_deg",
    "wind_from_deg",
    "wind_vector_ne",
    "FAIR_SITE_ALTITUDE_FT",
    "FLIGHT_TEST_RUNS",
    "printout_case",
]

#: Fair Site ground altitude, ft MSL (R3 printout wind profile, first non-zero level).
FAIR_SITE_ALTITUDE_FT: float = 4713.0
_POINTS = ("cg", "confluence", "aero_centre", "dynamic_centre")
#: the runs of R3's test log (Table VI).
FLIGHT_TEST_RUNS: tuple[int, ...] = (1, 2, 3, 4, 5)


@lru_cache(maxsize=None)
def _r3_table(table: str) -> dict[tuple[str, str], float]:
    df = published.table("R3", table)
    return {(r, c): float(v) for r, c, v in zip(df["row"], df["column"], df["value"])}


def _pub(table: str, row: str, column: str) -> float:
    """One published R3 number (ValueError if it is not registered)."""
    try:
        return _r3_table(table)[(row, column)]
    except KeyError:
        raise ValueError(f"no published number R3/{table} row={row!r} column={column!r}") from None


def printout_wind_profile() -> TabulatedWind:
    """The wind profile in the header of R3's Table VIII/IX printouts.

    Returns
    -------
    TabulatedWind
        Altitudes ft MSL (0, 4713, 5013, 5313, 5613, 5913, 7000), speeds ft/s
        (6, 6, 8, 12, 16, 17.4, 20).
    """
    df = published.table("R3", "IX")
    prof = df[df["column"] == "wind_profile"]
    h = [float(r) for r in prof["row"].str.replace(" ft", "", regex=False)]
    return TabulatedWind(tuple(h), tuple(prof["value"]))


def wind_toward_deg(from_deg: "np.ndarray | list[float] | float") -> np.ndarray:
    """Bearing the wind blows toward, from the bearing it comes from.

    Parameters
    ----------
    from_deg : float or array_like
        Meteorological wind direction (where the wind comes from), degrees
        true, one value per altitude in profile order.

    Returns
    -------
    ndarray
        Direction the wind blows toward, degrees clockwise from true north,
        unwrapped along the profile (no 360° jumps, so linear interpolation
        between altitudes turns the short way); the first value in [0, 360).
    """
    d = np.atleast_1d(check_array(from_deg, "from_deg")).astype(float)
    toward = np.mod(d + 180.0, 360.0)
    return np.degrees(np.unwrap(np.radians(toward)))


def wind_from_deg(toward_deg: "np.ndarray | list[float] | float") -> np.ndarray:
    """Meteorological direction (coming from) of a "toward" bearing.

    Parameters
    ----------
    toward_deg : float or array_like
        Direction the wind blows toward, degrees clockwise from true north.

    Returns
    -------
    ndarray
        Direction the wind comes from, degrees true in [0, 360).
    """
    d = np.atleast_1d(check_array(toward_deg, "toward_deg")).astype(float)
    return np.mod(d + 180.0, 360.0)


def wind_vector_ne(wind: TabulatedWind, altitude_ft: "np.ndarray | float") -> np.ndarray:
    """Horizontal wind vector (north, east) of a profile with "toward" directions.

    Parameters
    ----------
    wind : TabulatedWind
        Profile whose ``direction_rad`` is the bearing the wind blows toward,
        clockwise from true north (as :func:`pilot_reading_wind` builds it).
    altitude_ft : float or array_like
        Altitude within the profile, ft MSL.

    Returns
    -------
    ndarray
        Shape ``(..., 2)``: wind velocity toward the north and toward the
        east, ft/s.
    """
    speed = np.asarray(wind(altitude_ft), float)
    a = np.asarray(wind.direction_rad(altitude_ft), float)
    return np.stack([speed * np.cos(a), speed * np.sin(a)], axis=-1)


def pilot_reading_wind(altitudes_ft: "np.ndarray | list[float]", speeds_fps: "np.ndarray | list[float]",
                       from_deg: "np.ndarray | list[float]") -> TabulatedWind:
    """A wind profile from pilot-balloon readings (direction the wind comes from).

    Parameters
    ----------
    altitudes_ft : array_like
        Increasing altitudes, ft MSL.
    speeds_fps : array_like
        Wind speed at each altitude, ft/s.
    from_deg : array_like
        Direction the wind comes from at each altitude, degrees true.

    Returns
    -------
    TabulatedWind
        The profile with ``directions_deg`` converted to the bearing the wind
        blows toward (:func:`wind_toward_deg`), as ``TabulatedWind`` defines it.
    """
    return TabulatedWind(tuple(float(h) for h in altitudes_ft), tuple(float(v) for v in speeds_fps),
                         tuple(float(d) for d in wind_toward_deg(from_deg)))


def pilot_balloon_wind(run: int, *, speed_at_ft: float | None = None,
                       speed_fps: float | None = None,
                       ground_altitude_ft: float = FAIR_SITE_ALTITUDE_FT) -> TabulatedWind:
    """Pilot-balloon wind profile of one run (R3 Table VI), optionally ratioed.

    Parameters
    ----------
    run : int
        Run 1, 2, 4 or 5 (the run-3 pilot data are not legible in the report).
    speed_at_ft, speed_fps : float, optional
        Scale the profile so that the speed at ``speed_at_ft`` (ft above
        ground) equals ``speed_fps`` (ft/s), as R3 ratioed the pilot data to
        the onboard anemometer.  Both or neither.
    ground_altitude_ft : float
        Ground altitude, ft MSL.

    Returns
    -------
    TabulatedWind
        Altitudes ft MSL, speeds ft/s, directions as the bearing the wind
        blows *toward* (degrees clockwise from true north, converted from
        the log's "coming from" by :func:`pilot_reading_wind`); extended
        2,000 ft above the top reading at the top speed and direction.

    Raises
    ------
    ValueError
        For a run without legible pilot data, or only one of the ratio inputs.
    """
    if run not in (1, 2, 4, 5):
        raise ValueError(f"run must be one of 1, 2, 4, 5 (pilot data legible), got {run!r}")
    if (speed_at_ft is None) != (speed_fps is None):
        raise ValueError("give both speed_at_ft and speed_fps, or neither")
    df = published.table("R3", "VI")
    prefix = f"run {run} pilot "
    sel = df[df["row"].str.startswith(prefix) & (df["column"] == "wind_speed")]
    h = np.array([float(r[len(prefix):].split()[0]) for r in sel["row"]])
    v = sel["value"].to_numpy(float) * KNOT_FPS
    d = np.array([_pub("VI", r, "wind_direction") for r in sel["row"]])
    if speed_at_ft is not None:
        ref = float(np.interp(speed_at_ft, h, v))
        v = v * (float(check_positive(speed_fps, "speed_fps", "ft/s")) / ref)
    h = np.append(h, h[-1] + 2000.0) + ground_altitude_ft
    return pilot_reading_wind(h, np.append(v, v[-1]), np.append(d, d[-1]))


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
        (:func:`pilot_reading_wind`); the planar model uses them only to
        place the X axis on the map (:func:`tbal.tethered_linear.confluence_offset_ne`).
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
            if getattr(self, name) not in _POINTS:
                raise ValueError(f"{name} must be one of {_POINTS}, got {getattr(self, name)!r}")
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
    def n_coordinates(self) -> int:
        """Number of generalized coordinates of the 3-D model, 2N + 3."""
        return 2 * self.n_links + 3

    @cached_property
    def _compiled(self) -> "CompiledSystem":
        """Constants of the equations of motion, prepared once per (frozen) system."""
        from .tethered_dynamics import compile_system

        return compile_system(self)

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
            CDAB, CMB, CMAB, CDTDB, CYVB, CNVB, CLVB.
        """
        out: dict[str, float] = {}
        for grid, x, names in ((self.alpha_deg, alpha_rad, (("CL", self.cl), ("CD", self.cd),
                                                            ("Cm", self.cm))),
                               (self.beta_deg, beta_rad, (("CY", self.cy), ("Cn", self.cn),
                                                          ("Cl", self.cl_roll)))):
            xd = float(x) / DEG
            g = np.asarray(grid)
            i = int(np.clip(np.searchsorted(g, xd, side="right") - 1, 0, g.size - 2))
            for name, table in names:
                slope = (table[i + 1] - table[i]) / (g[i + 1] - g[i]) / DEG
                out[name] = float(table[i] + slope * DEG * (xd - g[i]))
                out[f"{name}_{'alpha' if grid is self.alpha_deg else 'beta'}"] = float(slope)
        out["CD_q"] = self.cd_q_factor * out["CL"] * self.cl_q
        return out

    # ---- the model ------------------------------------------------------------
    def generalized_accelerations(self, q: np.ndarray, qdot: np.ndarray, t: float = 0.0,
                                  gust: Callable[[float], np.ndarray] | None = None,
                                  confluence_force: Callable[[float], np.ndarray] | None = None
                                  ) -> np.ndarray:
        """q̈ of the nonlinear 3-D model; see :func:`tbal.tethered_dynamics.generalized_accelerations`.

        Parameters
        ----------
        q, qdot : ndarray
            Coordinates (rad) and their rates (rad/s), shape ``(2N+3,)`` or ``(..., 2N+3)``.
        t : float
            Time, s.
        gust : callable, optional
            ``gust(t)`` → air velocity added to the wind, (3,) ft/s in (X downwind, Y right, Z up).
        confluence_force : callable, optional
            ``confluence_force(t)`` → external force at C, (3,) lb in the same axes.

        Returns
        -------
        ndarray
            q̈, rad/s², same shape as ``q``.
        """
        from .tethered_dynamics import generalized_accelerations

        return generalized_accelerations(self, q, qdot, t, gust, confluence_force)

    def equilibrium(self) -> "Equilibrium":
        """Static equilibrium in the steady wind; see :func:`tbal.tethered_linear.equilibrium`.

        Returns
        -------
        Equilibrium
        """
        from .tethered_linear import equilibrium

        return equilibrium(self)

    def longitudinal(self) -> "LinearModel":
        """Linear longitudinal model (θ, γ₁..γ_N); see :func:`tbal.tethered_linear.longitudinal`.

        Returns
        -------
        LinearModel
        """
        from .tethered_linear import longitudinal

        return longitudinal(self)

    def lateral(self) -> "LinearModel":
        """Linear lateral model (ψ, φ, σ₁..σ_N); see :func:`tbal.tethered_linear.lateral`.

        Returns
        -------
        LinearModel
        """
        from .tethered_linear import lateral

        return lateral(self)


def _table_iv() -> dict:
    df = published.wide("R3", "IV")
    grid = [r for r in df.index if r != "dynamic"]
    return dict(
        alpha_deg=tuple(float(a) for a in grid),
        cl=tuple(df.loc[grid, "CL"]), cd=tuple(df.loc[grid, "CD"]), cm=tuple(df.loc[grid, "Cm"]),
        cl_q=_pub("IV", "dynamic", "CL_thetadot"), cm_q=_pub("IV", "dynamic", "Cm_thetadot"),
        cd_q_factor=_pub("IV", "dynamic", "CD_thetadot_over_CL_CLthetadot"),
    )


def _table_v() -> dict:
    df = published.wide("R3", "V")
    grid = [r for r in df.index if r not in ("dynamic", "static")]
    return dict(
        beta_deg=tuple(float(b) for b in grid),
        cy=tuple(df.loc[grid, "CY"]), cn=tuple(df.loc[grid, "Cn"]),
        cl_roll=tuple(df.loc[grid, "Cl"]),
        cy_r=_pub("V", "dynamic", "CY_psidot"), cn_r=_pub("V", "dynamic", "Cn_psidot"),
        cl_r=_pub("V", "dynamic", "Cl_psidot"), cy_p=_pub("V", "dynamic", "CY_phidot"),
        cn_p=_pub("V", "dynamic", "Cn_phidot"), cl_p=_pub("V", "dynamic", "Cl_phidot"),
    )


def _printout(name: str, table: str | None = None) -> float:
    """An input of R3's printouts: Table IX first, Table VIII where IX lost it in OCR."""
    if table is not None:
        return _pub(table, "input", name)
    try:
        return _pub("IX", "input", name)
    except ValueError:
        return _pub("VIII", "input", name)


def flight_test_system(run: int, *, n_links: int = 3, wind_scale: float = 1.0,
                       tether_length_ft: float | None = None,
                       roll_side_force_arm: str = "r3",
                       aero_damping_scale: float = 1.0) -> TetheredBalloon:
    """R3's test balloon on the Fair Site tether for one of the five runs.

    Balloon data are the inputs of R3's stability printouts (Tables VIII/IX,
    which agree with Table II with payload at C) and Tables IV and V.  The
    wind: run 3 uses the printout profile (the program's input); runs 1, 2, 4
    use the run's pilot-balloon data (Table VI); run 5 uses its pilot data
    ratioed to the 17.4 ft/s onboard anemometer reading at the balloon
    (R3 §V.B).  Run 3's tether is the printout's TETH = 1,079 ft with WTC =
    97.7 lb; the others use the log's length at 90 lb/1000 ft.

    Parameters
    ----------
    run : int
        1 to 5.
    n_links : int
        Number of tether links (R3: 3).
    wind_scale : float
        Factor on every wind speed of the profile.
    tether_length_ft : float, optional
        Override the tether length, ft.
    roll_side_force_arm : str
        ``"r3"`` (default: R3's program, which reproduces its printed roll
        terms) or ``"physical"``.
    aero_damping_scale : float
        Factor on all aerodynamic rate derivatives.

    Returns
    -------
    TetheredBalloon

    Raises
    ------
    ValueError
        For a run outside 1..5.
    """
    if run not in FLIGHT_TEST_RUNS:
        raise ValueError(f"run must be one of {FLIGHT_TEST_RUNS}, got {run!r}")
    p = _printout
    w_per_ft = _pub("I", "tether", "weight_per_1000ft") / 1000.0
    if run == 3:
        length = p("TETH")
        w_per_ft = p("WTC") / length
        wind = printout_wind_profile()
    else:
        length = _pub("VI", f"run {run}", "tether_length")
        if run == 5:
            # the anemometer rides at C, about one tether length above the ground
            wind = pilot_balloon_wind(5, speed_at_ft=length,
                                      speed_fps=_pub("VI", "run 5", "anemometer_wind"))
        else:
            wind = pilot_balloon_wind(run)
    if tether_length_ft is not None:
        length = float(check_positive(tether_length_ft, "tether_length_ft", "ft"))
    if wind_scale != 1.0:
        wind = wind.scaled(wind_scale)
    return TetheredBalloon(
        mass_slug=p("WB") / G0_FPS2,
        added_mass_axial_slug=_pub("II", "additional", "mass_longitudinal"),
        added_mass_lateral_slug=p("MAS", "VIII"),
        added_mass_vertical_slug=p("MAV"),
        inertia_pitch_slugft2=p("IYB"),
        inertia_yaw_slugft2=p("IZB", "VIII"),
        inertia_roll_slugft2=p("IXB", "VIII"),
        # R3's body x axis runs aft (RJ), ours forward: the product of inertia changes sign
        inertia_xz_slugft2=-p("IXZB", "VIII"),
        dynamic_centre_pitch_ft=(p("RJM"), p("RKM")),
        dynamic_centre_yaw_ft=(p("RJM", "VIII"), p("RKM", "VIII")),
        aero_centre_ft=(p("RJA", "VIII"), p("RKA", "VIII")),
        cg_ft=(p("RJG"), p("RKG")),
        buoyancy_centre_ft=(p("RJB"), p("RKB")),
        gross_lift_lb=p("LS"),
        balloon_weight_lb=p("WB"),
        payload_slug=p("MPL"),
        ref_area_ft2=p("SB"),
        ref_length_ft=p("DB"),
        **_table_iv(),
        **_table_v(),
        tether_length_ft=length,
        tether_weight_lb_per_ft=w_per_ft,
        tether_diameter_ft=_pub("I", "tether", "diameter_in") * IN_FT,
        tether_cd=p("CDC"),
        wind=wind,
        ground_altitude_ft=FAIR_SITE_ALTITUDE_FT,
        n_links=n_links,
        aero_damping_scale=aero_damping_scale,
        roll_side_force_arm=roll_side_force_arm,
        label=f"run {run}",
    )


def printout_case(table: str, *, n_links: int = 3) -> TetheredBalloon:
    """The system as R3's stability program ran it for a printout.

    Parameters
    ----------
    table : str
        ``"IX"`` (longitudinal, run 3), ``"VIII"`` (lateral, run 3: wind and
        density of the lateral terms evaluated with the datum at 0 ft MSL, as
        the printed DYPRB = 0.041 lb/ft² shows) or ``"VII"`` (longitudinal, run 5).
    n_links : int
        Number of tether links.

    Returns
    -------
    TetheredBalloon

    Raises
    ------
    ValueError
        For another table.
    """
    if table == "IX":
        return flight_test_system(3, n_links=n_links)
    if table == "VIII":
        return flight_test_system(3, n_links=n_links).with_(lateral_air_datum_ft=0.0)
    if table == "VII":
        return flight_test_system(5, n_links=n_links)
    raise ValueError(f"table must be 'VII', 'VIII' or 'IX', got {table!r}")
