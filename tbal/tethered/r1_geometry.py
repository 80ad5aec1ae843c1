"""R1's eight balloon/cable systems (R1 Table XII) built from their geometry.

:func:`r1_system_design` turns one system — its name, or a :class:`tbal.sizing.SystemSummary`
from any ``r1_system`` deck — into a :class:`~tbal.tethered.builder.BalloonDesign` on its sized
tether in R1's operational wind (R1 §I, §V, §VI), :func:`r1_from_geometry` builds it
(:func:`tbal.tethered.builder.build`: R1 §III masses, the component-breakdown aerodynamics of
Jones & DeLaurier 1983, the Vee's two hulls each at its own local flow), and
:func:`r1_geometry_systems` tabulates the equilibrium and the least-damped longitudinal and
lateral modes of all eight.  R1's inputs are read through :func:`tbal.r1_inputs.table_xii_cases`
(the inputs of the bundled ``r1_*`` decks).

Reached through this module (not re-exported by :mod:`tbal.tethered`, so that R3's
reproductions do not import R1's sizing).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import r1_inputs
from .. import wind as r1_wind
from ..sizing import R1_AMGAL_SHORTFALL, SystemSummary
from ..sizing import system as r1_system
from ..wind import TabulatedWind
from .builder import BalloonDesign, BuiltBalloon, build

__all__ = ["R1_MIN_LINKS", "R1_LINK_TURN_DEG", "r1_link_count", "r1_system_names", "r1_system_design", "r1_from_geometry",
           "r1_geometry_systems"]


#: fewest tether links of an R1 system by default.
R1_MIN_LINKS: int = 12
#: most turning of R1's operational cable per link by default, deg.
R1_LINK_TURN_DEG: float = 1.5


def r1_link_count(cable) -> int:
    """Default link count of an R1 system: one link per 1.5° its cable turns, at least 12.

    The tether's turning (the angle between its tangents at the balloon and at the anchor)
    is R1's operational cable's (:func:`tbal.cable.solve`, R1 §V, App. I).  The rule is
    chosen from the link-convergence study of the eight R1 systems
    (:func:`tbal.tethered.link_count.links_needed`: the equilibrium within 1 %, the lowest
    oscillatory mode of each motion within 1 % in natural frequency and 0.01 in damping
    ratio, the lateral divergence within 1 % of a 48-link chain's): at R1's operational wind
    the count needed grows with the turning (8–12 links for 14–27°, 24 for 37°, 32 for 55°), not
    with the tether's length; in calm air the systems need up to 12.  The earlier rule, one
    link per 2,500 ft and at least 3, gave too few for every system.

    Parameters
    ----------
    cable : CableSolution
        The system's operational cable (its ``profile`` column ``phi_deg``, deg).

    Returns
    -------
    int
    """
    phi = cable.profile["phi_deg"].to_numpy(float)
    turn = float(abs(phi[-1] - phi[0]))
    return max(R1_MIN_LINKS, int(np.ceil(turn / R1_LINK_TURN_DEG)))


def r1_system_names() -> tuple[str, ...]:
    """The eight R1 Table XII systems, as their deck names (``r1_<system>``).

    Returns
    -------
    tuple of str
    """
    return tuple(f"r1_{k}" for k in r1_inputs.table_xii_cases().index)


def _r1_summary(case: str | SystemSummary) -> tuple[SystemSummary, str, str]:
    if isinstance(case, SystemSummary):
        return case, "given", f"{case.shape} {case.volume_ft3:,.0f} ft³ system"
    if not isinstance(case, str):
        raise ValueError("case_name_or_system must be an R1 system name or a "
                         f"tbal.sizing.SystemSummary, got {type(case).__name__}")
    cases = r1_inputs.table_xii_cases()
    key = case.removesuffix(".toml")
    key = key[3:] if key.startswith("r1_") else key
    if key not in cases.index:
        raise ValueError(f"case_name_or_system {case!r} is not an R1 system; one of "
                         f"{', '.join(r1_system_names())}")
    r = cases.loc[key]
    summ = r1_system(r["shape"], float(r["volume_ft3"]), float(r["altitude_ft"]),
                     float(r["payload_lb"]), r["tether_kind"], amgal_shortfall=R1_AMGAL_SHORTFALL)
    return summ, "printed", f"R1 Table XII {key}"


def r1_system_design(case_name_or_system: str | SystemSummary, *, n_links: int | None = None,
                     rate_damping_scale: float = 1.0,
                     fin_lift_method: str = "lattice") -> BalloonDesign:
    """One R1 balloon/cable system as a :class:`BalloonDesign` in R1's operational wind.

    The system is R1's (:func:`tbal.sizing.system`, with R1's 5 % Amgal shortfall for a
    named system): the shape at its hull volume with the layout of
    :func:`tbal.balloon.body.default_layout`, the App. II weight W_B as the structure
    (centred on the envelope surface, R1 §III), the payload at the confluence point, the
    sized tether, as long as R1's operational cable from sea level to the design altitude
    (:func:`tbal.cable.solve`), R1's operational wind profile (§I; scaled to the system's
    operational wind at the balloon when it was sized for a site's winds) and 97 % helium.  R1
    gives no bridle: C is placed by the moment balance at R1's operational trim angle
    (R1 Table VI and its trim law, :func:`tbal.aero.trim_angle_deg`), 1.2 maximum
    diameters below the axis.

    Parameters
    ----------
    case_name_or_system : str or SystemSummary
        A system name (``"r1_bj_46k_nolaro"`` or ``"bj_46k_nolaro"``,
        :func:`r1_system_names`), or a designed system (e.g. an ``r1_system`` deck's).
    n_links : int, optional
        Tether links; :func:`r1_link_count` of the operational cable by default (one per
        :data:`R1_LINK_TURN_DEG` of its turning, at least :data:`R1_MIN_LINKS`).
    rate_damping_scale : float
        Factor on every rate derivative.
    fin_lift_method : str
        ``"lattice"`` or ``"helmbold"``.

    Returns
    -------
    BalloonDesign

    Raises
    ------
    ValueError
        For an unknown system name, or a system without a tether or an operational cable
        (the reason is the system's own).
    """
    summ, kind, what = _r1_summary(case_name_or_system)
    if summ.tether is None or summ.cable is None:
        why = "; ".join(summ.issues) or "no operational cable (no positive total lift)"
        raise ValueError(f"case_name_or_system: the {what} has no tethered equilibrium to "
                         f"build from: {why}")
    h = float(summ.altitude_ft)
    length = float(summ.cable.length_ft)
    top = h + max(2000.0, 0.2 * h)
    alts = np.unique(np.concatenate([np.linspace(0.0, min(1000.0, h), 21),
                                     np.linspace(min(1000.0, h), top, 200)]))
    scale = 1.0 if summ.winds is None else summ.winds.profile_scale  # a site's operational wind
    wind = TabulatedWind(tuple(alts),
                         tuple(scale * float(v) for v in r1_wind.operational_wind_fps(alts)))
    links = r1_link_count(summ.cable) if n_links is None else n_links
    est = "estimated"
    sources = (
        ("volume_ft3", kind, f"{what}: hull volume"),
        ("structure_weight_lb", est, "R1 App. II weight analysis W_B (tbal.sizing.system)"),
        ("payload_lb", kind, f"{what}: payload"),
        ("design_altitude_ft", kind, f"{what}: altitude"),
        ("tether_length_ft", est, "R1 §V operational cable from sea level (tbal.cable.solve)"),
        ("tether_weight_lb_per_ft", est, f"R1 §VI sized tether: {summ.tether.name}"),
        ("tether_diameter_ft", est, f"R1 §VI sized tether: {summ.tether.name}"),
        ("wind", "printed", "R1 §I operational wind profile (tbal.wind.operational_wind_fps)")
        if scale == 1.0 else
        ("wind", "given", f"R1 §I operational wind profile scaled by {scale:.4g} to the given "
                          f"{summ.winds.operational_kt:.4g} kt at the balloon"),
    )
    return BalloonDesign(
        shape=summ.shape, volume_ft3=float(summ.volume_ft3),
        structure_weight_lb=float(summ.balloon_weight_lb), payload_lb=float(summ.payload_lb),
        design_altitude_ft=h, trim_alpha_deg=float(np.clip(summ.operational.alpha_deg, -20, 25)),
        tether_length_ft=length, tether_weight_lb_per_ft=float(summ.tether.weight_lb_per_ft),
        tether_diameter_ft=float(summ.tether.diameter_ft), wind=wind, ground_altitude_ft=0.0,
        rate_damping_scale=rate_damping_scale, n_links=links, fin_lift_method=fin_lift_method,
        label=what, input_sources=sources)


def r1_from_geometry(case_name_or_system: str | SystemSummary, **kwargs) -> BuiltBalloon:
    """One R1 system built from its geometry (:func:`r1_system_design`, then :func:`build`).

    Parameters
    ----------
    case_name_or_system : str or SystemSummary
        As :func:`r1_system_design`.
    **kwargs
        Further arguments of :func:`r1_system_design`.

    Returns
    -------
    BuiltBalloon
    """
    return build(r1_system_design(case_name_or_system, **kwargs))


def _least_damped(model) -> dict:
    m = model.first_modes()
    i = int(np.argmin(m["damping_ratio"].to_numpy()))
    r = m.iloc[i]
    return dict(natural_frequency=float(r["natural_frequency"]),
                damping_ratio=float(r["damping_ratio"]), label=str(r["label"]),
                unstable=int((m["real"] > 0).sum()))


def r1_geometry_systems(names: tuple[str, ...] | None = None, **kwargs) -> pd.DataFrame:
    """Equilibrium and least-damped modes of R1's systems built from their geometry.

    Parameters
    ----------
    names : tuple of str, optional
        System names; the eight of :func:`r1_system_names` by default.
    **kwargs
        Further arguments of :func:`r1_system_design`.

    Returns
    -------
    pandas.DataFrame
        Index: system; columns ``altitude_ft`` (C above the anchor), ``downwind_ft`` (of C),
        ``top_tension_lb``, ``bottom_tension_lb``, ``theta_deg`` (trim), ``free_lift_lb``,
        ``n_links``, and per motion (``lon_``, ``lat_``) the least-damped mode's
        ``natural_frequency`` (rad/s), ``damping_ratio``, ``label`` and the number of
        ``unstable`` roots; ``reason`` holds the one-line reason of a system that could not
        be built or solved (its other columns NaN).
    """
    rows = {}
    for name in names if names is not None else r1_system_names():
        try:
            s = r1_from_geometry(name, **kwargs).system
            e = s.equilibrium()
            row = dict(altitude_ft=float(e.node_altitude_ft[-1]),
                       downwind_ft=float(e.node_downwind_ft[-1]),
                       top_tension_lb=float(e.tension_lb[-1]),
                       bottom_tension_lb=float(e.tension_lb[0]), theta_deg=e.theta_deg,
                       free_lift_lb=float(s.free_lift_lb), n_links=s.n_links, reason="")
            for tag, model in (("lon", s.longitudinal()), ("lat", s.lateral())):
                row.update({f"{tag}_{k}": v for k, v in _least_damped(model).items()})
        except ValueError as err:
            row = dict(reason=str(err).splitlines()[0])
        rows[name] = row
    return pd.DataFrame.from_dict(rows, orient="index")
