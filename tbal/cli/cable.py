"""R1's cable command, ``tbal cable``: the steady 3-D tether profile (R1 App. I, Tables XIII-XIV).

It reads an ``r1_system`` deck (``--case``) and/or flags for the same fields, or a tether
and top loads given directly; numpy, pandas and the physics modules are imported only when
the command runs.
"""

from __future__ import annotations

import argparse
from typing import IO, TYPE_CHECKING, Any, Sequence

from .caps import add_max_points, max_points
from .design import R1_DECK_KINDS, add_strict, add_system_flags, report_checks, system_flag_names
from .flags import refuse
from .options import add_command, case_from_args, check_points
from .output import emit, emit_sections

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

__all__ = ["add_commands", "cable_inputs"]

def cable_inputs(args: argparse.Namespace) -> dict[str, Any]:
    """Tether, top altitude and top loads for ``tbal cable`` from a deck and flags.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed ``cable`` arguments.

    Returns
    -------
    dict
        ``tether, top_altitude_ft, lift_lb, drag_lb`` (lb, ft); with ``--case``
        (or the system flags, ``--shape`` ... as ``tbal system`` takes them)
        also ``kind`` and ``extrapolation``.  The deck's balloon loads are
        computed at the wind scaled by ``--wind-scale`` (lift and drag at the
        new dynamic pressure and trim).

    Raises
    ------
    ValueError
        If a value is neither in the deck nor given as a flag, or the deck's
        system has no tether strong enough.
    """
    from .. import aero, sizing
    from ..cable import tethers

    found: dict = {}
    if args.case or any(getattr(args, attr, None) is not None for attr in system_flag_names()):
        # the balloon system from a deck, or from the system flags as 'tbal system' takes them
        case = case_from_args(args, R1_DECK_KINDS, system_flag_names(), default_kind="r1_system")
        summary = sizing.system(**case.section("system"), solve_cable=False)
        scale = float(getattr(args, "wind_scale", 1.0))
        dw = summary.winds  # the deck's site winds, or R1's profile
        site = dw.survival_kt if args.wind == "survival" else dw.operational_kt
        v = scale * site
        try:
            loads = aero.loads(summary.shape, summary.volume_ft3, summary.altitude_ft, args.wind,
                               wind_knots=v)
        except ValueError as exc:
            raise ValueError(f"--wind-scale {scale:g} ({float(v):.4g} knots): {exc}") from None
        found = {
            "tether": summary.tether,
            "kind": summary.tether_kind,
            "top_altitude_ft": summary.altitude_ft,
            "lift_lb": summary.net_static_lift_lb + float(loads.lift_lb),
            "drag_lb": float(loads.drag_lb),
            "extrapolation": loads.extrapolation,
            "profile_scale": site / float(aero.design_wind_knots(summary.altitude_ft, args.wind)),
            "winds": dw,
        }
        if summary.tether is None and args.breaking_strength_lb is None:
            raise ValueError(f"{case.name}: {'; '.join(summary.issues)}")
    if args.breaking_strength_lb is not None:
        if args.tether == "amgal":
            found["tether"] = tethers.amgal(args.breaking_strength_lb)
        else:
            found["tether"] = tethers.nolaro(args.breaking_strength_lb, rule="auto")
            if tethers.nolaro_rule_for(args.breaking_strength_lb) != "r1":
                lo, hi = tethers.NOLARO_R1_RANGE_LB
                found["extrapolation"] = tuple(found.get("extrapolation", ())) + (
                    f"--breaking-strength-lb {args.breaking_strength_lb:,.0f} lies outside R1 "
                    f"Table IX ({lo:,.0f}–{hi:,.0f} lb): NOLARO tether from the construction "
                    "relations",)
    for name in ("top_altitude_ft", "lift_lb", "drag_lb"):
        if getattr(args, name) is not None:
            found[name] = getattr(args, name)
    missing = [n for n in ("tether", "top_altitude_ft", "lift_lb", "drag_lb")
               if found.get(n) is None]
    if missing:
        flags = {"tether": "--breaking-strength-lb"}
        raise ValueError(
            "missing " + ", ".join(flags.get(n, "--" + n.replace("_", "-")) for n in missing)
            + " (or give --case)"
        )
    return found


def _cable_summary(rows: Sequence[tuple[str, object, str, str]], fmt: str) -> pd.DataFrame:
    """``item, value, unit`` of ``tbal cable``: numbers as numbers (text in a table, by ``spec``)."""
    import pandas as pd

    if fmt == "table":
        rows = [(item, format(v, spec) if spec else str(v), unit, spec)
                for item, v, unit, spec in rows]
    return pd.DataFrame([r[:3] for r in rows], columns=["item", "value", "unit"])


def _cmd_cable(args: argparse.Namespace, out: IO[str]) -> int:
    from .. import cable, wind
    from ..sizing import rules as sizing_rules

    scale = args.wind_scale
    if not 0.0 <= scale < float("inf"):
        raise ValueError(f"--wind-scale must be in [0, inf); got {scale:g}")
    if scale != 1.0 and (args.lift_lb is not None or args.drag_lb is not None):
        raise ValueError(
            "--wind-scale also scales the balloon's aerodynamic loads, which --lift-lb/--drag-lb "
            "fix: give the loads at the scaled wind, or use --case so they are recomputed")
    if args.breaking_strength_lb is None:
        refuse(args, ["tether"], "the system's sized tether (it is the construction of a "
               "tether given by --breaking-strength-lb)")
    inputs = cable_inputs(args)
    profile = wind.survival_wind_fps if args.wind == "survival" else wind.operational_wind_fps
    kind = args.tether if args.breaking_strength_lb is not None else inputs.get("kind", args.tether)
    sf = (args.safety_factor if args.safety_factor is not None
          else sizing_rules.safety_factor(kind))
    top = float(inputs["top_altitude_ft"])
    scale = scale * float(inputs.get("profile_scale", 1.0))  # a deck's site wind at the balloon
    if args.step_ft is not None and not args.step_ft > 0:
        raise ValueError(f"--step-ft must be > 0 ft; got {args.step_ft:g}")
    cap = max_points(args)
    if args.step_ft is not None:  # the steps over the height, counted before any is solved
        height = top - args.ground_altitude_ft
        check_points(max(height, 0.0) / args.step_ft,
                     f"{height:g} ft of height at --step-ft {args.step_ft:g}", cap,
                     noun="cable steps")
    try:
        sol = cable.solve(
            inputs["tether"], top, float(inputs["lift_lb"]),
            float(inputs["drag_lb"]), wind_fps=lambda h: scale * profile(h), cd=args.cd,
            method=args.method, step_ft=args.step_ft, ground_altitude_ft=args.ground_altitude_ft,
            safety_factor=sf, max_steps=cap,
        )
    except ValueError as exc:
        msg = str(exc)
        for name in ("step_ft", "lift_lb", "drag_lb", "ground_altitude_ft", "top_altitude_ft",
                     "safety_factor", "cd"):
            msg = msg.replace(name, "--" + name.replace("_", "-"))
        msg = msg.replace("max_steps", "--max-points")  # the solver's cap is the flag's
        if args.top_altitude_ft is None and getattr(args, "altitude_ft", None) is not None:
            msg = msg.replace("--top-altitude-ft", "--top-altitude-ft (the deck's altitude, given "
                              "by --altitude-ft)", 1)
        raise ValueError(msg) from None
    t = inputs["tether"]
    notes = tuple(inputs.get("extrapolation", ()))
    summary = _cable_summary([
        ("tether", t.name, "", ""),
        ("tether diameter", 12 * t.diameter_ft, "in", ".4g"),
        ("tether weight", 1000 * t.weight_lb_per_ft, "lb/1000 ft", ".4g"),
        ("breaking strength", t.breaking_strength_lb, "lb", ".6g"),
        ("safety factor", sf, "", "g"),
        ("allowed tension", sol.allowed_tension_lb, "lb", ".6g"),
        ("balloon altitude", top, "ft", ".6g"),
        ("top lift L_N", float(inputs["lift_lb"]), "lb", ".6g"),
        ("top drag D", float(inputs["drag_lb"]), "lb", ".6g"),
        ("wind", args.wind, "", ""),
        ("wind scale", scale, "", "g"),
        ("cable length", sol.length_ft, "ft", ".6g"),
        ("downwind excursion", sol.downwind_ft, "ft", ".6g"),
        ("bottom angle from vertical", sol.bottom_angle_deg, "deg", ".4g"),
        ("top tension", sol.top_tension_lb, "lb", ".6g"),
        ("bottom tension", sol.bottom_tension_lb, "lb", ".6g"),
        ("cable weight", sol.tether_weight_lb, "lb", ".6g"),
        ("reached the ground", bool(sol.reached_ground), "", ""),
        *([("design winds", inputs["winds"].describe(), "", "")] if "winds" in inputs else []),
        *([("turns horizontal at", sol.horizontal_at_ft, "ft", ".6g")]
          if sol.horizontal_at_ft is not None else []),
        ("feasible", bool(sol.feasible), "", ""),
        *[("issue", r, "", "") for r in sol.reasons],
        *[("extrapolation", n, "", "") for n in notes],
    ], args.format)
    if args.format == "json" or args.profile:
        # JSON is always {"cable": [...]} (and "profile" with --profile): one shape
        sections = {"cable": summary}
        if args.profile:
            sections["profile"] = sol.to_frame()
        emit_sections(sections, args.format, out)
    else:
        emit(summary, args.format, out)
    return report_checks("cable", sol.reasons, notes, args.strict)


# ----------------------------------------------------------------------------- registration


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``cable``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub, "cable",
        "steady 3-D tether profile under the R1 wind (R1 App. I, Tables XIII-XIV)",
        "tbal cable --case r1_bj_46k_nolaro                  # the deck's sized tether and loads\n"
        "tbal cable --case r1_bj_46k_nolaro --method ode --profile --format csv\n"
        "tbal cable --breaking-strength-lb 3813 --top-altitude-ft 5000 --lift-lb 1058 --drag-lb 352",
        _cmd_cable,
    )
    add_system_flags(p)
    p.add_argument("--tether", choices=("nolaro", "amgal"), default="nolaro",
                   help="construction of a tether given by --breaking-strength-lb")
    p.add_argument("--breaking-strength-lb", type=float,
                   help="use this tether instead of the deck's sized one, lb")
    p.add_argument("--top-altitude-ft", type=float, help="balloon altitude, ft")
    p.add_argument("--lift-lb", type=float, help="total lift at the cable top L_N, lb")
    p.add_argument("--drag-lb", type=float, help="balloon drag at the cable top D, lb")
    p.add_argument("--wind", choices=("operational", "survival"), default="operational",
                   help="R1 wind profile (with --case also selects the loads)")
    p.add_argument("--wind-scale", type=float, default=1.0,
                   help="factor on the wind speed, on the cable and (with --case) on the "
                   "balloon's lift and drag")
    p.add_argument("--safety-factor", type=float,
                   help="factor of safety of the tension checks (default R1's: NOLARO 2.0, "
                   "Amgal 1.5)")
    p.add_argument("--method", choices=("difference", "ode"), default="difference",
                   help="R1's difference scheme or adaptive ODE integration")
    p.add_argument("--step-ft", type=float, help="cable length per step, ft (default 200)")
    p.add_argument("--ground-altitude-ft", type=float, default=0.0, help="tether site altitude, ft")
    p.add_argument("--cd", type=float, default=1.1, help="cable drag coefficient")
    p.add_argument("--profile", action="store_true", help="also print the profile, step by step")
    add_max_points(p, "cable steps over the height")
    add_strict(p)
