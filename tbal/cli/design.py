"""R1 design commands: ``system``, ``weight`` and ``size`` (``cable``: :mod:`tbal.cli.cable`).

Each reads an ``r1_system`` deck (``--case``, e.g. ``r1_bj_46k_nolaro``) and/or
flags for the same fields; flags win over the deck.  numpy, pandas and the
physics modules are imported only when a command runs.
"""

from __future__ import annotations

import argparse
import sys
from typing import IO, TYPE_CHECKING, Sequence

from .caps import add_max_points, check_sweep
from .flags import refuse
from .options import add_case_options, add_command, case_from_args
from .output import emit

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

    from ..sizing import SystemSummary

__all__ = ["R1_DECK_KINDS", "SIZE_BATCH", "add_commands", "add_strict", "add_system_flags",
           "report_checks", "system_flag_names", "system_frame"]

R1_DECK_KINDS = ("r1_system",)
_SYSTEM_FLAGS = {
    "shape": "system.shape",
    "volume_ft3": "system.volume_ft3",
    "altitude_ft": "system.altitude_ft",
    "payload_lb": "system.payload_lb",
    "tether_kind": "system.tether_kind",
    "operating_time_hr": "system.operating_time_hr",
    "amgal_shortfall": "system.amgal_shortfall",
    "survival_wind_kt": "system.survival_wind_kt",
    "operational_wind_kt": "system.operational_wind_kt",
}
#: the design-wind fields of an ``r1_system`` deck (the flags of the same names set them).
_WIND_FIELDS = ("survival_wind_kt", "operational_wind_kt")


def add_system_flags(p: argparse.ArgumentParser, volume: bool = True) -> None:
    """Add the ``r1_system`` deck options and the flags of its fields.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    volume : bool
        Whether to add ``--volume-ft3``.
    """
    add_case_options(p, R1_DECK_KINDS)
    p.add_argument("--shape", help="balloon shape: vee, bj, gac1649_thin, gac1649_thick")
    if volume:
        p.add_argument("--volume-ft3", type=float, help="hull volume, ft³")
    p.add_argument("--altitude-ft", type=float, help="design altitude, ft")
    p.add_argument("--payload-lb", type=float, help="payload, lb")
    p.add_argument("--tether-kind", choices=("nolaro", "amgal"), help="tether construction")
    p.add_argument("--operating-time-hr", type=float, help="time at altitude, hr")
    p.add_argument("--amgal-shortfall", type=float,
                   help="fraction a listed Amgal size may fall short of SF × T (R1: 0.05)")


def _add_wind_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--survival-wind-kt", type=float,
                   help="site survival wind at the balloon, knots, > 0 (sizes the tether and "
                   "the weights; default R1's profile at the design altitude, or 1.3 × "
                   "--operational-wind-kt)")
    p.add_argument("--operational-wind-kt", type=float,
                   help="site operational wind at the balloon, knots, > 0 and at most the "
                   "survival wind (sets the cable; default R1's profile at the design altitude, "
                   "or --survival-wind-kt / 1.3)")


def _design_winds(args: argparse.Namespace, base: dict, altitude_ft: float):
    """The design winds of a command: its flags, else its deck's fields, else R1's profile."""
    from .. import wind

    given, names = {}, {}
    for name in _WIND_FIELDS:
        flag = getattr(args, name, None)
        given[name] = flag if flag is not None else base.get(name)
        names[name] = ("--" + name.replace("_", "-") if flag is not None
                       else f"system.{name}")
    try:
        return wind.design_winds(altitude_ft, **given)
    except ValueError as exc:
        text = str(exc)
        for name in _WIND_FIELDS:
            text = text.replace(name, names[name])
        raise ValueError(text) from None


def report_checks(command: str, reasons: Sequence[str], notes: Sequence[str],
                  strict: bool) -> int:
    """Print failed checks and extrapolation notes on stderr; the exit status they give.

    Parameters
    ----------
    command : str
        Command name, for the message prefix.
    reasons : sequence of str
        Engineering checks the design fails.
    notes : sequence of str
        Models used beyond the reports' data.
    strict : bool
        Whether a failed check makes the command fail (``--strict``).

    Returns
    -------
    int
        1 when ``strict`` and a check failed, else 0.
    """
    for n in dict.fromkeys(notes):
        print(f"tbal {command}: note: extrapolated: {n}", file=sys.stderr)
    for r in dict.fromkeys(reasons):
        print(f"tbal {command}: WARNING: design check failed: {r}", file=sys.stderr)
    return 1 if (strict and reasons) else 0


def _refuse_shortfall(args: argparse.Namespace, tether_kind: str | None) -> None:
    """``--amgal-shortfall`` sizes an Amgal tether only: refused for a NOLARO one."""
    if tether_kind == "nolaro":
        refuse(args, ["amgal_shortfall"], "a NOLARO tether (it is the shortfall allowed to a "
               "listed Amgal size)")


def add_strict(p: argparse.ArgumentParser) -> None:
    """Add ``--strict`` (exit 1 when a design check fails).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--strict", action="store_true",
                   help="exit with status 1 when a design check fails (they are always "
                   "printed on stderr)")


def system_flag_names(volume: bool = True) -> dict[str, str]:
    """Deck field → flag of the R1 system fields (for messages naming the flag).

    Parameters
    ----------
    volume : bool
        Whether the command takes ``--volume-ft3``.

    Returns
    -------
    dict of str to str
    """
    return {k: v for k, v in _SYSTEM_FLAGS.items() if volume or k != "volume_ft3"}


# ----------------------------------------------------------------------------- system


def system_frame(summary: SystemSummary) -> pd.DataFrame:
    """A :class:`tbal.sizing.SystemSummary` as an item/value table.

    Parameters
    ----------
    summary : tbal.sizing.SystemSummary
        The designed system.

    Returns
    -------
    pandas.DataFrame
        Columns ``item, value``: the Table XII and XIV quantities (the cable
        rows only when a cable was solved), ``feasible``, ``extrapolated``, then
        each failed check (``issue``) and extrapolation note.
    """
    import pandas as pd

    row = summary.to_frame().iloc[0]
    if summary.cable is None:
        row = row[[k for k in row.index if not str(k).startswith("cable_")]]
    out = pd.DataFrame({"item": row.index, "value": [_text(v) for v in row.values]})
    items = [("feasible", str(summary.feasible)), ("extrapolated", str(summary.extrapolated))]
    items += [("issue", i) for i in summary.issues]
    items += [("extrapolation", n) for n in summary.extrapolation]
    extra = pd.DataFrame(items, columns=["item", "value"])
    return pd.concat([out, extra], ignore_index=True)


def _text(v: object) -> str:
    import numpy as np

    if isinstance(v, (float, np.floating)):
        return f"{float(v):.6g}"
    return str(v)


def _cmd_system(args: argparse.Namespace, out: IO[str]) -> int:
    from .. import sizing

    case = case_from_args(args, R1_DECK_KINDS, system_flag_names(), default_kind="r1_system")
    values = case.section("system")
    _refuse_shortfall(args, values.get("tether_kind"))
    _design_winds(args, values, values["altitude_ft"])  # the flag or field named on bad winds
    summary = sizing.system(**values, solve_cable=not args.no_cable)
    if args.format == "table":
        emit(system_frame(summary), "table", out)
    else:
        frame = summary.to_frame()
        if summary.cable is None:
            frame = frame[[c for c in frame.columns if not c.startswith("cable_")]]
        frame = frame.assign(feasible=summary.feasible, extrapolated=summary.extrapolated,
                             issues="; ".join(summary.issues),
                             extrapolation="; ".join(summary.extrapolation))
        emit(frame, args.format, out)
    return report_checks("system", summary.issues, summary.extrapolation, args.strict)


# ----------------------------------------------------------------------------- weight


def _cmd_weight(args: argparse.Namespace, out: IO[str]) -> int:
    from .. import weights

    if not args.case and args.tether_kind is None:
        args.tether_kind = "nolaro"  # a system deck needs one; the balloon weight does not use it
    case = case_from_args(args, R1_DECK_KINDS, system_flag_names(), default_kind="r1_system")
    sys_values = case.section("system")
    keep = ("shape", "volume_ft3", "payload_lb", "altitude_ft", "operating_time_hr")
    kwargs = {k: sys_values[k] for k in keep if k in sys_values}
    if args.wind_knots is not None and args.survival_wind_kt is not None:
        raise ValueError("--wind-knots and --survival-wind-kt both set the design wind: give one")
    winds = _design_winds(args, sys_values, sys_values["altitude_ft"])
    kwargs["wind_knots"] = winds.survival_kt
    if args.wind_knots is not None:
        kwargs["wind_knots"] = args.wind_knots
    if args.alpha_deg is not None:
        kwargs["alpha_deg"] = args.alpha_deg
    try:
        wb = weights.balloon_weight(**kwargs)
    except ValueError as exc:
        flag = ("--alpha-deg" if args.alpha_deg is not None else
                "--wind-knots" if args.wind_knots is not None else "")
        if flag and str(exc).startswith("angle of attack"):
            raise ValueError(f"{flag}: {exc}") from None
        raise
    frame = wb.to_frame().reset_index()
    if args.wind_knots is None:
        frame = _weight_wind_rows(frame, winds)
    emit(frame, args.format, out)
    from .. import atmosphere
    from ..balloon import shapes

    shape = shapes.get(kwargs["shape"])
    h = float(wb.altitude_ft)
    gross = float(shape.helium_volume_ft3(shape.geometry(float(wb.volume_ft3), h))) * float(
        atmosphere.helium_unit_lift(h, weights.HELIUM_PURITY))
    reasons = []
    if gross <= float(wb.total_lb) + float(wb.payload_lb):
        reasons.append(
            f"no net static lift: gross lift {gross:,.0f} lb does not exceed the "
            f"{float(wb.total_lb):,.0f} lb balloon weight plus the {float(wb.payload_lb):,.0f} "
            f"lb payload")
    return report_checks("weight", reasons, wb.extrapolation, args.strict)


def _weight_wind_rows(frame: pd.DataFrame, winds) -> pd.DataFrame:
    """The weight table with the operational wind and the winds' source after VELOCITY."""
    import pandas as pd

    cols = list(frame.columns)
    extra = pd.DataFrame([
        dict(zip(cols, ("OPWIND", "operational wind (not used by App. II)", "knots",
                        winds.operational_kt))),
        dict(zip(cols, ("WINDSRC", "source of the design winds", "", winds.source))),
    ])
    at = int(frame.index[frame[cols[0]] == "VELOCITY"][0]) + 1 if "VELOCITY" in set(
        frame[cols[0]]) else len(frame)
    return pd.concat([frame.iloc[:at], extra, frame.iloc[at:]], ignore_index=True)


# ----------------------------------------------------------------------------- size


def _cmd_size(args: argparse.Namespace, out: IO[str]) -> int:
    import numpy as np
    import pandas as pd

    from .. import sizing
    from ..booktools.progress import progress

    if args.set and not args.case:
        raise ValueError("--set changes a deck: give --case too")
    case = case_from_args(args, R1_DECK_KINDS) if args.case else None
    base = case.section("system") if case else {}
    shape = args.shape or base.get("shape")
    tether_kind = args.tether_kind or base.get("tether_kind")
    altitudes = args.altitude_ft or ([base["altitude_ft"]] if "altitude_ft" in base else None)
    payloads = args.payload_lb or ([base["payload_lb"]] if "payload_lb" in base else None)
    missing = [n for n, v in (("--shape", shape), ("--tether-kind", tether_kind),
                              ("--altitude-ft", altitudes), ("--payload-lb", payloads)) if not v]
    if missing:
        raise ValueError(f"missing {', '.join(missing)} (or give --case)")
    n = check_sweep(args, (("--altitude-ft", len(altitudes)), ("--payload-lb", len(payloads))))
    _refuse_shortfall(args, tether_kind)
    shortfall = args.amgal_shortfall if args.amgal_shortfall is not None else base.get(
        "amgal_shortfall", 0.0)
    for h in altitudes:  # bad winds refused before any sizing, naming the flag or field
        _design_winds(args, base, float(h))
    winds = {f: getattr(args, f) if getattr(args, f) is not None else base.get(f)
             for f in _WIND_FIELDS}
    rows = []
    grid = [(float(h), float(p)) for h in altitudes for p in payloads]
    estimated: list[str] = []
    reasons: list[str] = []
    notes: list[str] = []
    options = dict(excess_buoyancy=args.excess_buoyancy, amgal_shortfall=shortfall,
                   tether_strength_lb=args.tether_strength_lb, **winds)
    with progress(total=n, desc="sizing", unit="point") as bar:
        for start in range(0, n, SIZE_BATCH):  # root-finds of a batch at once, then its checks
            part = grid[start:start + SIZE_BATCH]
            sweep = sizing.minimum_static_volumes(
                shape, np.array([h for h, _ in part]), np.array([p for _, p in part]),
                tether_kind, **options)
            for (h, p), v, why in zip(part, sweep.volume_ft3, sweep.reasons):
                try:
                    if why:
                        raise ValueError(why)
                    r = sizing.sizing_result(shape, h, p, tether_kind, float(v), **options)
                    v, note, feas, extra = r.volume_ft3, "; ".join(r.reasons), r.feasible, \
                        r.extrapolated
                    where = f"{h:g} ft, {p:g} lb: "
                    reasons += [where + x for x in r.reasons]
                    notes += [where + x for x in r.extrapolation]
                except ValueError as exc:
                    if n == 1:
                        raise
                    v, note, feas, extra = float("nan"), str(exc), False, False
                row = dict(zip(_SIZE_COLUMNS, (shape, tether_kind, h, p, args.excess_buoyancy,
                                               v, feas, extra, note)))
                dw = _design_winds(args, base, h)
                row.update(survival_wind_kt=dw.survival_kt, operational_wind_kt=dw.operational_kt,
                           wind_source=dw.source)
                if args.dynamics:
                    dyn = _size_dynamics(shape, h, p, tether_kind, v, shortfall, estimated, winds)
                    # the design winds keep their names; the map's winds at C get a prefix
                    row.update({("dynamics_" + k if k in row else k): x for k, x in dyn.items()})
                rows.append(row)
                bar.update()
    frame = pd.DataFrame(rows)
    if not frame["note"].any():
        frame = frame.drop(columns="note")
    emit(frame, args.format, out)
    for n in dict.fromkeys(estimated):
        print(f"tbal size: note: estimated inputs: {n}", file=sys.stderr)
    return report_checks("size", reasons, notes, args.strict)


#: design points ``tbal size`` root-finds together (:func:`tbal.sizing.minimum_static_volumes`);
#: the progress bar advances as each batch's systems are checked.
SIZE_BATCH: int = 500

_SIZE_COLUMNS = ("shape", "tether_kind", "altitude_ft", "payload_lb", "excess_buoyancy",
                 "minimum_volume_ft3", "feasible", "extrapolated", "note")


def _size_dynamics(shape: str, h: float, p: float, tether_kind: str, volume: float,
                   shortfall: float, estimated: list[str], winds: dict) -> dict:
    """``--dynamics``: the sized system's verdicts at its operational and survival winds."""
    import math

    from .. import sizing
    from .stability import dynamics_columns, estimated_note

    if not math.isfinite(volume):
        return {"dynamics_note": "no sized volume"}
    summ = sizing.system(shape, volume, h, p, tether_kind, amgal_shortfall=shortfall, **winds)
    cols = dynamics_columns(summ)
    built = cols.pop("_built")
    if built is not None:
        estimated.append(estimated_note(built))
    return cols


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``weight``, ``system`` and ``size`` (``cable``: :mod:`tbal.cli.cable`).

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub, "weight",
        "balloon weight breakdown by R1 App. II (Tables IV-V)",
        "tbal weight --case r1_bj_46k_nolaro\n"
        "tbal weight --shape bj --volume-ft3 60000 --payload-lb 1000 --altitude-ft 10000 --format json",
        _cmd_weight,
    )
    add_system_flags(p)
    _add_wind_flags(p)
    p.add_argument("--wind-knots", type=float,
                   help="wind of the weight analysis alone, knots, ≥ 0 (in place of the "
                   "survival wind; default: the survival wind)")
    p.add_argument("--alpha-deg", type=float, help="angle of attack, deg (default: trim)")
    add_strict(p)

    p = add_command(
        sub, "system",
        "one balloon/cable system: its R1 Table XII row and Table XIV cable",
        "tbal system --case r1_vee_80k_nolaro\n"
        "tbal system --case r1_bj_46k_nolaro --set system.payload_lb=2000\n"
        "tbal system --shape bj --volume-ft3 60000 --altitude-ft 10000 --payload-lb 1000 "
        "--tether-kind nolaro",
        _cmd_system,
    )
    add_system_flags(p)
    _add_wind_flags(p)
    p.add_argument("--no-cable", action="store_true", help="skip the cable profile")
    add_strict(p)

    p = add_command(
        sub, "size",
        "minimum static volume: the smallest balloon that floats its tether (R1 Figs 37-41)",
        "tbal size --shape bj --altitude-ft 5000 10000 20000 --payload-lb 1000 --tether-kind nolaro\n"
        "tbal size --case r1_bj_46k_nolaro --excess-buoyancy 0.1\n"
        "tbal size --shape bj --altitude-ft 1000 --payload-lb 1000 --tether-kind nolaro "
        "--survival-wind-kt 60   # a site's own wind",
        _cmd_size,
    )
    add_case_options(p, R1_DECK_KINDS)
    p.add_argument("--shape", help="balloon shape: vee, bj, gac1649_thin, gac1649_thick")
    p.add_argument("--altitude-ft", type=float, nargs="+", help="design altitude(s), ft")
    p.add_argument("--payload-lb", type=float, nargs="+", help="payload(s), lb")
    p.add_argument("--tether-kind", choices=("nolaro", "amgal"), help="tether construction")
    p.add_argument("--excess-buoyancy", type=float, default=0.0,
                   help="required free lift over the weight lifted, in [0, 0.5)")
    p.add_argument("--amgal-shortfall", type=float, help="as for 'tbal system'")
    p.add_argument("--tether-strength-lb", type=float,
                   help="hold the tether at this breaking strength instead of sizing it from "
                   "the survival tension, lb: a tether of --tether-kind (NOLARO from R1 Table "
                   "IX or, outside it, its construction relations; or the Amgal size of this "
                   "strength)")
    _add_wind_flags(p)
    p.add_argument("--dynamics", action="store_true",
                   help="add the sized system's stability verdicts at its operational and "
                   "survival winds (built from its geometry: estimated inputs)")
    add_max_points(p, "design points (altitudes × payloads)")
    add_strict(p)
