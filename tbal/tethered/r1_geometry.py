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

__all__ = ["R1_LINK_LENGTH_FT", "r1_system_names", "r1_system_design", "r1_from_geometry",
           "r1_geometry_systems"]


#: longest tether link of the R1 systems by default, ft (a 27,500 ft tether needs 8 or more
#: links for its lateral modes; three links at least).
R1_LINK_LENGTH_FT: float = 2500.0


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
        Tether links; one per :data:`R1_LINK_LENGTH_FT` of tether (at least 3) by default.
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
    links = max(3, int(np.ceil(length / R1_LINK_LENGTH_FT))) if n_links is None else n_links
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
