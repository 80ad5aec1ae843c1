"""Findings of the "Beyond the reports" chapters, each computed once per input (memoized).

* :func:`r1_maps`, :func:`map_summary` — the eight R1 systems' stability maps and verdicts;
* :func:`r1_bands`, :func:`band_summary` — their bands over the estimated inputs, the most
  sensitive input and the damping margins;
* :func:`nlink_vs_xiv` — the N-link equilibrium at R1's operational wind against tbal's
  continuous-cable reproduction of R1 Table XIV and R1's printed values;
* :func:`r1_link_counts`, :func:`link_count_summary`, :func:`link_count_curves` — how many
  tether links each system needs for its roots and equilibrium to converge, against the
  link-count rule the maps use;
* :func:`r3_band` — R3's balloon (its printed inputs) over damping scales, and where the run 3
  flight test falls on it;
* :func:`reader_built` — a reader's design (sized by R1's rules or of a given volume);
* :func:`fin_stabilized` — the systems whose lateral roots the band's strongest fins make stable.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from ... import published, sizing
from ...flighttest.oscillation import damping_ratio_from_amplitude_ratio
from ...tethered.builder import BuiltBalloon, build
from ...tethered.link_count import DEFAULT_LINK_COUNTS, LinkCount, links_needed
from ...tethered.r1_geometry import (R1_LINK_TURN_DEG, R1_MIN_LINKS, r1_from_geometry,
                                     r1_system_design, r1_system_names)
from ...tethered.stability_band import (StabilityBand, damping_for_ratio, damping_margin,
                                        damping_sweep, stability_band)
from ...tethered.stability_map import StabilityMap, stability_map
from ...units import KNOT_FPS

__all__ = ["r1_built", "r1_maps", "map_summary", "band_winds", "r1_bands", "band_summary",
           "nlink_vs_xiv", "REFERENCE_LINKS", "EARLIER_LINK_LENGTH_FT", "earlier_link_rule",
           "r1_link_counts", "link_count_summary", "link_count_curves", "link_count_numbers", "r3_band", "reader_built",
           "fin_stabilized"]


@lru_cache(maxsize=None)
def r1_built() -> dict[str, BuiltBalloon]:
    """The eight R1 systems built from their geometry, by deck name."""
    return {n: r1_from_geometry(n) for n in r1_system_names()}


def _h(built: BuiltBalloon) -> float:
    return float(built.design.design_altitude_ft)


@lru_cache(maxsize=None)
def r1_maps(n_winds: int = 20) -> dict[str, StabilityMap]:
    """Each system's map, ``n_winds`` from 1 kt to its survival wind at its design altitude."""
    return {n: stability_map(b.system, reference_altitude_ft=_h(b), n_winds=n_winds)
            for n, b in r1_built().items()}


def map_summary(maps: dict[str, StabilityMap]) -> pd.DataFrame:
    """Per system: winds, the verdict of each motion, and at the operational wind (the map's
    point nearest it) the longitudinal least-damped resolved mode and the lateral divergence.

    The verdicts take every root; ``lon. ζ at operational (resolved)`` is the map's reported
    mode, the least-damped of the low modes the N-link chain resolves
    (:mod:`tbal.tethered.resolved_modes`), not the chain's top link mode.

    Parameters
    ----------
    maps : dict of str to StabilityMap
        As :func:`r1_maps` returns them.

    Returns
    -------
    pandas.DataFrame
    """
    rows = {}
    for name, m in maps.items():
        winds = np.array([p.wind_kt for p in m.points])
        p = m.points[int(np.argmin(np.abs(winds - m.reference_wind_kt)))]
        solved = [q.wind_kt for q in m.points if q.lateral is not None]
        rows[name.removeprefix("r1_")] = {
            "operational wind (kt)": m.reference_wind_kt, "survival wind (kt)": m.survival_wind_kt,
            "lowest wind with equilibrium (kt)": min(solved) if solved else np.nan,
            "longitudinal": m.verdict("longitudinal"), "lateral": m.verdict("lateral"),
            "lon. ζ at operational (resolved)":
                p.longitudinal.damping_ratio if p.longitudinal else np.nan,
            "lat. time to double at operational (s)":
                -p.lateral.time_to_half_s if p.lateral and not p.lateral.stable else np.nan,
        }
    return pd.DataFrame.from_dict(rows, orient="index")


def band_winds(built: BuiltBalloon, n: int = 4) -> tuple[float, ...]:
    """``n`` winds for a band: from 5 kt to the survival wind at the design altitude.

    Parameters
    ----------
    built : BuiltBalloon
        The system (with its design altitude).
    n : int
        Number of winds.

    Returns
    -------
    tuple of float
    """
    v = float(built.system.wind(_h(built))) / KNOT_FPS
    return tuple(float(w) for w in np.linspace(5.0, 1.3 * v, n))


@lru_cache(maxsize=None)
def r1_bands(damping: tuple[float, float] = (0.5, 2.0), shift: float = 0.05,
             fins: tuple[float, float] = (0.7, 1.3)) -> dict[str, StabilityBand]:
    """Each system's band at :func:`band_winds`."""
    return {n: stability_band(b, band_winds(b), damping=damping, confluence_shift_hull_lengths=shift,
                              fin_lift_factor=fins, reference_altitude_ft=_h(b))
            for n, b in r1_built().items()}


def _band_row(band: StabilityBand, system) -> dict:
    df = band.to_frame()
    lat = df[df["motion"] == "lateral"]
    lon = df[df["motion"] == "longitudinal"]
    sens = band.sensitivity("lateral")
    top = sens.index[0]

    def verdicts(d):
        v = sorted(set(d["verdict"]) - {"no equilibrium"})
        return " / ".join(v) if v else "no equilibrium"

    return {"lateral over the band": verdicts(lat), "longitudinal over the band": verdicts(lon),
            "most sensitive input (lateral)": top,
            "it flips the verdict": bool(sens.loc[top, "flips"]),
            "lateral growth rate, least (1/s)":
                float(np.nanmin(sens[["max_real_low_1_s", "max_real_high_1_s"]].to_numpy())),
            "lateral growth rate, most (1/s)":
                float(np.nanmax(sens[["max_real_low_1_s", "max_real_high_1_s"]].to_numpy())),
            "lateral damping margin": damping_margin(system, "lateral", scale_range=(0.0, 8.0)),
            "longitudinal damping margin": damping_margin(system, "longitudinal",
                                                          scale_range=(0.0, 8.0))}


@lru_cache(maxsize=None)
def band_summary(damping: tuple[float, float] = (0.5, 2.0), shift: float = 0.05,
                 fins: tuple[float, float] = (0.7, 1.3)) -> pd.DataFrame:
    """Per system: the verdicts over the band, the most sensitive input and the damping margins
    (the ``aero_damping_scale`` at which the motion changes stability, NaN if none in 0–8)."""
    bands = r1_bands(damping, shift, fins)
    built = r1_built()
    return pd.DataFrame.from_dict(
        {n.removeprefix("r1_"): _band_row(b, built[n].system) for n, b in bands.items()},
        orient="index")


@lru_cache(maxsize=None)
def nlink_vs_xiv() -> pd.DataFrame:
    """C's downwind distance and the tether's end tensions: R1's print, tbal's continuous
    cable (R1 Table XIV reproduced) and the N-link equilibrium of the built system."""
    from ..r1_cables import cases as cable_cases   # the one reproduction of Table XIV

    xiv = cable_cases.table_xiv_comparison()
    rows = {}
    for name, b in r1_built().items():
        key = name.removeprefix("r1_")
        t = xiv[xiv["system"] == key]
        if t.empty:
            continue
        top, bottom = t.loc[t["altitude_ft"].idxmax()], t.loc[t["altitude_ft"].idxmin()]
        m = stability_map(b.system, (b.system.wind(_h(b)) / KNOT_FPS,), reference_altitude_ft=_h(b))
        p = m.points[0]
        rows[key] = {"downwind, R1 (ft)": bottom["x_ft_published"],
                     "downwind, cable (ft)": bottom["x_ft_computed"],
                     "downwind, N-link (ft)": p.downwind_ft,
                     "top tension, R1 (lb)": top["tension_lb_published"],
                     "top tension, cable (lb)": top["tension_lb_computed"],
                     "top tension, N-link (lb)": p.top_tension_lb,
                     "anchor tension, R1 (lb)": bottom["tension_lb_published"],
                     "anchor tension, cable (lb)": bottom["tension_lb_computed"],
                     "anchor tension, N-link (lb)": p.bottom_tension_lb,
                     "links": b.system.n_links}
    df = pd.DataFrame.from_dict(rows, orient="index")
    df["downwind, N-link vs cable (%)"] = 100 * (df["downwind, N-link (ft)"]
                                                / df["downwind, cable (ft)"] - 1)
    df["anchor tension, N-link vs cable (%)"] = 100 * (df["anchor tension, N-link (lb)"]
                                                      / df["anchor tension, cable (lb)"] - 1)
    return df


#: link counts past the rule's for every R1 system, the finest one the reference.
REFERENCE_LINKS: tuple[int, ...] = (48,)
#: the link length of the rule the maps used before the link-count study, ft.
EARLIER_LINK_LENGTH_FT: float = 2500.0


def earlier_link_rule(tether_length_ft: float) -> int:
    """The link count the maps used before the link-count study: one per 2,500 ft, at least 3.

    Parameters
    ----------
    tether_length_ft : float
        Tether length, ft.

    Returns
    -------
    int
    """
    return max(3, int(np.ceil(tether_length_ft / EARLIER_LINK_LENGTH_FT)))


@lru_cache(maxsize=None)
def r1_link_counts() -> dict[str, dict[str, LinkCount | str]]:
    """Each system's :func:`tbal.tethered.link_count.links_needed` at R1's operational wind
    and in calm air (or the reason calm air has no equilibrium), over the default counts,
    the rule's, the earlier rule's and :data:`REFERENCE_LINKS` (the finest the reference)."""
    out = {}
    for name, b in r1_built().items():
        s = b.system
        counts = tuple(sorted(set(DEFAULT_LINK_COUNTS) | set(REFERENCE_LINKS)
                              | {s.n_links, earlier_link_rule(s.tether_length_ft)}))
        row: dict[str, LinkCount | str] = {"operational": links_needed(s, 1.0, counts)}
        try:
            row["calm"] = links_needed(s, 0.0, counts)
        except ValueError as err:
            row["calm"] = str(err)
        out[name] = row
    return out


def _at(r: LinkCount, n: int) -> int:
    return r.counts.index(n)


@lru_cache(maxsize=None)
def link_count_summary() -> pd.DataFrame:
    """Per system: tether length, the links its roots need at the operational wind and in calm
    air, the rule's count and link length, whether the rule (at both winds) and the earlier rule
    are within tolerance, and at both rules' counts at the operational wind: the least
    longitudinal damping ratio of all roots (the top link mode), the map's reported one (the
    least-damped resolved mode) and the lateral growth rate (:func:`r1_link_counts`).

    Returns
    -------
    pandas.DataFrame
    """
    rows = {}
    for name, r in r1_link_counts().items():
        s = r1_built()[name].system
        op, calm = r["operational"], r["calm"]
        old, new = _at(op, earlier_link_rule(s.tether_length_ft)), _at(op, s.n_links)
        lon, lat = op.least_damped_ratio["longitudinal"], op.max_real_1_s["lateral"]
        rep = op.reported_ratio["longitudinal"]
        rows[name.removeprefix("r1_")] = {
            "tether length (ft)": s.tether_length_ft,
            "links needed, operational wind": op.links_needed,
            "link length needed (ft)": s.tether_length_ft / op.links_needed,
            "links needed, calm": calm.links_needed if isinstance(calm, LinkCount) else np.nan,
            "links, rule": s.n_links, "link length, rule (ft)": s.tether_length_ft / s.n_links,
            "rule within tolerance": bool(op.deviation[new] <= 1.0),
            "rule within tolerance, calm": bool(calm.deviation[_at(calm, s.n_links)] <= 1.0)
            if isinstance(calm, LinkCount) else None,
            "links, earlier rule": op.counts[old],
            "earlier rule within tolerance": bool(op.deviation[old] <= 1.0),
            "least lon. ζ, earlier rule": lon[old], "least lon. ζ, rule": lon[new],
            "reported lon. ζ, earlier rule": rep[old], "reported lon. ζ, rule": rep[new],
            "reported lon. ζ, finest count": rep[-1],
            "lat. growth rate, earlier rule (1/s)": lat[old],
            "lat. growth rate, rule (1/s)": lat[new],
            "finest count": op.counts[-1], "finest count converged": op.resolved}
    return pd.DataFrame.from_dict(rows, orient="index")


@lru_cache(maxsize=None)
def link_count_curves() -> pd.DataFrame:
    """Per system and link count at the operational wind: the change of the lowest mode's
    natural frequency of each motion from the finest count's (%), and the largest
    difference from it in units of tolerance (:func:`r1_link_counts`).

    Returns
    -------
    pandas.DataFrame
        Columns ``system``, ``n_links``, ``lon_change_pct``, ``lat_change_pct``,
        ``deviation``.
    """
    parts = []
    for name, r in r1_link_counts().items():
        op = r["operational"]
        w = {m: op.frequency_rad_s[m][:, 0] for m in ("longitudinal", "lateral")}
        parts.append(pd.DataFrame({
            "system": name.removeprefix("r1_"), "n_links": op.counts,
            "lon_change_pct": 100 * np.abs(w["longitudinal"] / w["longitudinal"][-1] - 1),
            "lat_change_pct": 100 * np.abs(w["lateral"] / w["lateral"][-1] - 1),
            "deviation": op.deviation}))
    return pd.concat(parts, ignore_index=True)


@lru_cache(maxsize=None)
def r3_band(scales: tuple[float, ...] = tuple(np.round(np.linspace(0.5, 2.0, 16), 3)),
            program_wind: bool = True) -> dict:
    """R3's run 3 balloon (printed inputs) over damping scales, and the run 3 flight test.

    ``program_wind``: R3's lateral program's air (the one its printed ζ = 0.264 belongs to,
    :func:`tbal.chapters.r3_flighttest.runs.system`), else the real wind of the run.

    Returns
    -------
    dict
        ``sweep`` (the lateral slowest and least-damped modes per scale), the flight's
        ``measured_frequency`` (rad/s), ``measured_ratio`` and ``measured_zeta``, R3's
        ``predicted_zeta``, the ``zeta_scale`` at which the slowest lateral mode has the
        measured ζ, the ``margin`` (scale at which the lateral roots turn unstable) and the
        R3 chapters' ``r3_chapter_threshold`` (lateral derivatives only scaled).
    """
    from ..r3_flighttest import runs as r3_runs   # R3's run 3 system, as the R3 chapters use it

    s = r3_runs.system(3, program_wind=program_wind)
    c = published.wide("R3", "comparison").loc["run 3 lateral"]
    zeta = float(damping_ratio_from_amplitude_ratio(float(c["measured_amplitude_ratio"])))
    return {"sweep": damping_sweep(s, scales, "lateral"),
            "measured_frequency": float(c["measured_frequency"]),
            "measured_ratio": float(c["measured_amplitude_ratio"]), "measured_zeta": zeta,
            "predicted_zeta": float(c["predicted_damping_ratio"]),
            "zeta_scale": damping_for_ratio(s, zeta, "lateral", scale_range=(0.0, 2.0)),
            "margin": damping_margin(s, "lateral", scale_range=(0.0, 2.0)),
            "r3_chapter_threshold": float(r3_runs.linear_threshold(program_wind))}


@lru_cache(maxsize=None)
def reader_built(shape: str, altitude_ft: float, payload_lb: float, tether_kind: str,
                 volume_ft3: float | None = None, wind_scale: float = 1.0,
                 operational_wind_kt: float | None = None) -> BuiltBalloon:
    """A reader's system: R1's sizing (or the given volume), built from its geometry.

    Parameters
    ----------
    shape, tether_kind : str
        R1 shape and tether construction.
    altitude_ft, payload_lb : float
        Design altitude (ft) and payload (lb).
    volume_ft3 : float, optional
        Hull volume, ft³; by default the minimum static volume of R1's rules.
    wind_scale : float
        Factor on the map's wind profile (> 0; 1: the design profile).
    operational_wind_kt : float, optional
        The site's operational wind at the balloon, knots (survival 1.3 times it); by default
        R1's profile at the altitude (:func:`tbal.wind.design_winds`).  It sizes the hull and
        the tether and scales the wind profile the system flies in.

    Returns
    -------
    BuiltBalloon
        Its confluence point placed by the moment balance in its operational wind
        (:func:`tbal.tethered.r1_geometry.r1_system_design`).
    """
    winds = dict(operational_wind_kt=operational_wind_kt)
    v = (sizing.size(shape, altitude_ft, payload_lb, tether_kind, **winds).volume_ft3
         if volume_ft3 is None else float(volume_ft3))
    summ = sizing.system(shape, float(v), altitude_ft, payload_lb, tether_kind, **winds)
    d = r1_system_design(summ)
    if wind_scale != 1.0:
        from dataclasses import replace
        d = replace(d, wind=d.wind.scaled(wind_scale))
    return build(d)


def fin_stabilized(damping: tuple[float, float] = (0.5, 2.0), shift: float = 0.05,
                   fins: tuple[float, float] = (0.7, 1.3)) -> tuple[str, ...]:
    """The systems laterally unstable as estimated whose lateral roots all turn stable at the
    band's upper fin-lift edge, at the operational wind (:func:`r1_bands`).

    Parameters
    ----------
    damping, shift, fins
        The band's ranges, as :func:`r1_bands`.

    Returns
    -------
    tuple of str
        System names (``"gac1649_80k_nolaro"``, ...), in :func:`r1_system_names` order.
    """
    out = []
    for name, band in r1_bands(damping, shift, fins).items():
        nominal = band.nominal.points
        winds = np.array([p.wind_kt for p in nominal])
        p = nominal[int(np.argmin(np.abs(winds - band.nominal.reference_wind_kt)))]
        row = band.sensitivity("lateral").loc["fin_lift_factor"]
        if p.lateral is not None and not p.lateral.stable and row["max_real_high_1_s"] < 0.0:
            out.append(name.removeprefix("r1_"))
    return tuple(out)


def link_count_numbers() -> dict[str, object]:
    """The numbers the "How many links" section states, computed from the link-count study.

    A system's count is stated only where its finest chain has converged; the systems whose
    finest chain still moves are named with that remaining change (in tolerances), and the
    converged ones' largest remaining change is ``settled_change``.

    Returns
    -------
    dict of str to object
        Name → value (str for counts and names, float otherwise), in the order the section
        uses them.
    """
    links, curves = link_count_summary(), link_count_curves()
    study = next(iter(r1_link_counts().values()))["operational"]  # the tolerances
    converged = links["finest count converged"].astype(bool)
    open_ended = list(links.index[~converged])
    ops = {n.removeprefix("r1_"): r["operational"] for n, r in r1_link_counts().items()}
    need = links["links needed, operational wind"][converged]
    rule_ok = links["rule within tolerance"] & links["rule within tolerance, calm"].ne(False)
    rep = links["reported lon. ζ, rule"]
    lat = links["lat. growth rate, rule (1/s)"] / links["lat. growth rate, earlier rule (1/s)"]
    return {
        "first": str(int(curves["n_links"].min())),
        "ref": str(int(links["finest count"].max())),
        "etol": float(study.equilibrium_rtol),
        "ftol": float(study.frequency_rtol),
        "ztol": float(study.damping_atol),
        "turn": float(R1_LINK_TURN_DEG),
        "min_rule": str(R1_MIN_LINKS),
        "open": ", ".join(open_ended) or "none",
        "open_n": str(len(open_ended)),
        "open_change": max([float(ops[n].finest_change) for n in open_ended], default=0.0),
        "settled_change": max([float(ops[n].finest_change) for n in links.index[converged]],
                              default=0.0),
        "conv_n": str(int(converged.sum())),
        "need_min": str(int(need.min())),
        "need_max": str(int(need.max())),
        "need_worst": ", ".join(need.index[need == need.max()]),
        "short_max": float(links["link length needed (ft)"][converged].min()),
        "calm_fewer": str(int((links["links needed, calm"][converged] < need).sum())),
        "no_calm": ", ".join(links.index[links["links needed, calm"].isna()]) or "none",
        "old_len": float(EARLIER_LINK_LENGTH_FT),
        "old_ok": str(int(links["earlier rule within tolerance"].sum())),
        "rule_ok": str(int((rule_ok & converged).sum())),
        "rule_fails": ", ".join(links.index[~rule_ok & converged]),
        "zold_lo": float(links["least lon. ζ, earlier rule"].min()),
        "zold_hi": float(links["least lon. ζ, earlier rule"].max()),
        "znew_lo": float(links["least lon. ζ, rule"].min()),
        "znew_hi": float(links["least lon. ζ, rule"].max()),
        "zrep_lo": float(rep.min()),
        "zrep_hi": float(rep.max()),
        "zrep_move": float((rep - links["reported lon. ζ, finest count"]).abs().max()),
        "lat_move": float((lat - 1).abs().max()),
    }
