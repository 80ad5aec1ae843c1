"""R1's systems in changing winds: one system per shape through speed and direction changes.

R3 recommends testing tethered balloons in winds that change in magnitude and direction; R1
sized its systems for steady winds only.  For each of R1's four shapes one system is built from
its geometry (:func:`tbal.tethered.r1_geometry.r1_from_geometry`) and flown through four changes
of its whole wind profile (:mod:`tbal.tethered.wind_shifts`): a step and a ramp from R1's
operational to its survival wind, and a turn of the wind's direction at once and over a time.
:func:`wind_shift_responses` integrates them with the nonlinear model
(:func:`tbal.tethered.wind_response.wind_response`); :func:`wind_shift_summary` tabulates the
summary numbers against each tether's rating (breaking strength over R1's factor of safety).

The systems (:data:`WIND_SHIFT_SYSTEMS`): R1 Table XII's first system of each shape — the BJ
46,000 ft³ at 5,000 ft (also the system of R1's typical cable printout, Table XIII), the Vee
80,000 ft³ and the GAC 1649 thin-fin 80,000 ft³, both at 10,000 ft.  R1 has no thick-fin
system (it drops that shape from its dynamic study), so the thick-fin one is designed here by
R1's own rules (:func:`tbal.sizing.system`) with the thin-fin system's volume, altitude, payload
and tether construction: an addition of this book, not one of R1's systems.
"""

from __future__ import annotations

from functools import lru_cache

import pandas as pd

from ... import r1_inputs, sizing
from ... import wind as r1_wind
from ...sizing import R1_AMGAL_SHORTFALL, SystemSummary
from ...tethered.builder import BuiltBalloon
from ...tethered.r1_geometry import r1_from_geometry
from ...tethered.wind_response import WindResponse, wind_response
from ...tethered.wind_shifts import WindDirectionShift, WindSpeedRamp, WindSpeedStep

__all__ = ["WIND_SHIFT_SYSTEMS", "WIND_EVENTS", "EVENT_START_S", "wind_shift_system",
           "survival_factor", "wind_events", "wind_shift_responses", "wind_shift_summary", "shapes_of"]

#: one system per R1 shape: shape label -> (R1 Table XII system, shape it is built with).
WIND_SHIFT_SYSTEMS: dict[str, tuple[str, str]] = {
    "BJ": ("bj_46k_nolaro", "bj"),
    "Vee": ("vee_80k_nolaro", "vee"),
    "GAC 1649 thin fins": ("gac1649_80k_nolaro", "gac1649_thin"),
    "GAC 1649 thick fins": ("gac1649_80k_nolaro", "gac1649_thick"),
}
#: the four wind changes, in the order the chapter shows them.
WIND_EVENTS: tuple[str, ...] = ("speed step", "speed ramp", "direction step", "direction ramp")
#: time each change starts, s (the run starts at the steady equilibrium at t = 0).
EVENT_START_S: float = 2.0


@lru_cache(maxsize=None)
def wind_shift_system(shape_label: str) -> tuple[BuiltBalloon, SystemSummary]:
    """The system of one shape, built from its geometry, and its R1 sizing (tether rating).

    Parameters
    ----------
    shape_label : str
        A key of :data:`WIND_SHIFT_SYSTEMS`.

    Returns
    -------
    tuple
        The :class:`~tbal.tethered.builder.BuiltBalloon` and its
        :class:`~tbal.sizing.SystemSummary` (``tether.breaking_strength_lb``,
        ``safety_factor``).
    """
    if shape_label not in WIND_SHIFT_SYSTEMS:
        raise ValueError(f"shape_label must be one of {tuple(WIND_SHIFT_SYSTEMS)}, got {shape_label!r}")
    key, shape = WIND_SHIFT_SYSTEMS[shape_label]
    r = r1_inputs.table_xii_cases().loc[key]
    summ = sizing.system(shape, float(r["volume_ft3"]), float(r["altitude_ft"]), float(r["payload_lb"]),
                         r["tether_kind"], amgal_shortfall=R1_AMGAL_SHORTFALL)
    built = r1_from_geometry(f"r1_{key}") if shape == r["shape"] else r1_from_geometry(summ)
    return built, summ


def survival_factor(altitude_ft: float) -> float:
    """R1's survival wind over its operational wind at an altitude (§I's two profiles).

    Parameters
    ----------
    altitude_ft : float
        Altitude, ft.

    Returns
    -------
    float
    """
    return float(r1_wind.survival_wind_fps(altitude_ft) / r1_wind.operational_wind_fps(altitude_ft))


def wind_events(altitude_ft: float, turn_deg: float, ramp_s: float) -> dict[str, object]:
    """The four changes of a system's wind, starting at :data:`EVENT_START_S`.

    Parameters
    ----------
    altitude_ft : float
        Design altitude, ft (sets the operational-to-survival factor).
    turn_deg : float
        Turn of the wind's direction, degrees.
    ramp_s : float
        Duration of the ramps, s.

    Returns
    -------
    dict
        :data:`WIND_EVENTS` -> wind change.
    """
    f = survival_factor(altitude_ft)
    return {"speed step": WindSpeedStep(f, EVENT_START_S),
            "speed ramp": WindSpeedRamp(f, ramp_s, EVENT_START_S),
            "direction step": WindDirectionShift(turn_deg, EVENT_START_S),
            "direction ramp": WindDirectionShift(turn_deg, EVENT_START_S, ramp_s)}


@lru_cache(maxsize=None)
def wind_shift_responses(duration_s: float = 300.0, turn_deg: float = 30.0, ramp_s: float = 60.0,
                         yaw_limit_deg: float = 60.0, output_step_s: float = 1.0,
                         direction_output_step_s: float = 0.1
                         ) -> dict[tuple[str, str], WindResponse]:
    """Every system of :data:`WIND_SHIFT_SYSTEMS` through every change of :func:`wind_events`.

    Parameters
    ----------
    duration_s : float
        Simulated time of each run, s.
    turn_deg : float
        Turn of the direction changes, degrees.
    ramp_s : float
        Duration of the ramps, s.
    yaw_limit_deg : float
        Yaw from the wind at which a run stops as diverged, degrees.
    output_step_s : float
        Output spacing of the speed changes, s.
    direction_output_step_s : float
        Output spacing of the direction changes, s (finer: a divergence reaches the yaw
        limit within seconds).

    Returns
    -------
    dict
        ``(shape label, event)`` -> :class:`~tbal.tethered.wind_response.WindResponse`.
    """
    out = {}
    for label in WIND_SHIFT_SYSTEMS:
        built, summ = wind_shift_system(label)
        h = float(built.design.design_altitude_ft)
        for event, change in wind_events(h, turn_deg, ramp_s).items():
            out[(label, event)] = wind_response(
                built.system, change, duration_s, breaking_strength_lb=summ.tether.breaking_strength_lb,
                safety_factor=summ.safety_factor, yaw_limit_deg=yaw_limit_deg,
                output_step_s=direction_output_step_s if event.startswith("direction") else output_step_s,
                label=f"{label}: {event}")
    return out


_COLUMNS = {
    "downwind_max_ft": "downwind excursion (ft)",
    "lateral_max_ft": "lateral excursion (ft)",
    "altitude_loss_ft": "altitude loss (ft)",
    "anchor_tension_initial_lb": "anchor tension, before (lb)",
    "anchor_tension_final_lb": "anchor tension, new equilibrium (lb)",
    "anchor_tension_peak_lb": "anchor tension, peak (lb)",
    "confluence_tension_peak_lb": "tension at C, peak (lb)",
    "allowable_tension_lb": "B.S. / SF (lb)",
    "tension_over_allowable": "peak / (B.S. / SF)",
    "inertia_load_max_lb": "inertia left out, up to (lb)",
    "pitch_change_max_deg": "pitch change (deg)",
    "yaw_from_wind_max_deg": "yaw from the wind (deg)",
    "roll_max_deg": "roll (deg)",
    "time_to_yaw_limit_s": "time to the yaw limit (s)",
}


def wind_shift_summary(responses: dict[tuple[str, str], WindResponse]) -> pd.DataFrame:
    """The summary numbers of every run, one row per system and change.

    Parameters
    ----------
    responses : dict
        As :func:`wind_shift_responses` returns them.

    Returns
    -------
    pandas.DataFrame
        Index (system, wind change); the columns of
        :meth:`~tbal.tethered.wind_response.WindResponse.summary` with report-facing labels
        (largest magnitudes over the run, until the yaw limit where it was reached), and
        ``system`` (R1's system, or the design of this book for the thick fins).
    """
    rows = {}
    for (label, event), r in responses.items():
        s = r.summary()
        row = {"system": _system_name(label)}
        row.update({name: s[key] for key, name in _COLUMNS.items()})
        rows[(label, event)] = row
    df = pd.DataFrame.from_dict(rows, orient="index")
    df.index = pd.MultiIndex.from_tuples(df.index, names=["shape", "wind change"])
    df["time to the yaw limit (s)"] = df["time to the yaw limit (s)"].astype(float)
    return df


def _system_name(label: str) -> str:
    key, shape = WIND_SHIFT_SYSTEMS[label]
    r = r1_inputs.table_xii_cases().loc[key]
    return key if shape == r["shape"] else f"{shape}, sized like {key}"


def shapes_of(names: tuple[str, ...]) -> tuple[str, ...]:
    """R1 shape key of each named Table XII system (``"bj"``, ``"vee"``, ``"gac1649_thin"``).

    Parameters
    ----------
    names : tuple of str
        System names (``"bj_46k_nolaro"``, with or without the ``r1_`` prefix).

    Returns
    -------
    tuple of str
    """
    cases = r1_inputs.table_xii_cases()
    return tuple(str(cases.loc[n.removeprefix("r1_"), "shape"]) for n in names)

