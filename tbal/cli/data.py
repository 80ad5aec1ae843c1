"""Reference-data commands: ``atmosphere``, ``scorecard`` and ``cases``.

``atmosphere`` tabulates the 1962 standard atmosphere, ``scorecard`` the
published-versus-computed comparisons, ``cases`` the bundled input decks.
numpy, pandas and the physics modules are imported only when a command runs.
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import IO, TYPE_CHECKING, Sequence

from .caps import add_max_points, check_memory, max_points
from .flags import refuse
from .options import add_command, check_flag, check_points
from .output import emit, emit_sections

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import numpy as np
    import pandas as pd

__all__ = ["ATMOSPHERE_ROW_BYTES", "add_commands", "add_atmosphere", "add_scorecard", "add_cases",
           "atmosphere_table", "deck_frame"]


# ----------------------------------------------------------------------------- cases


def _cmd_cases(args: argparse.Namespace, out: IO[str]) -> int:
    import pandas as pd

    from ..decks import loading as cases

    if args.name:
        if args.format == "table":  # the deck itself, to copy and edit
            out.write(cases.bundled_path(args.name).read_text(encoding="utf-8"))
            return 0
        emit(deck_frame(cases.load(args.name)), args.format, out)
        return 0
    rows = []
    for name in cases.bundled():
        c = cases.load(name)
        rows.append((name, c.kind, c.source, c.description))
    emit(pd.DataFrame(rows, columns=["case", "kind", "source", "description"]), args.format, out)
    return 0


def deck_frame(case) -> pd.DataFrame:
    """A deck as rows: its ``[case]`` fields, then every input in its documented unit.

    Parameters
    ----------
    case : tbal.decks.loading.Case
        A validated deck.

    Returns
    -------
    pandas.DataFrame
        Columns ``section, field, value, unit`` (numbers as numbers, a list of
        numbers as a list).
    """
    import pandas as pd

    head = pd.DataFrame([("case", k, getattr(case, k), "")
                         for k in ("kind", "name", "source", "description")],
                        columns=["section", "field", "value", "unit"])
    body = case.to_frame()
    raw = [*head["value"], *(case.values[sec][name] for sec, name in zip(body["section"],
                                                                       body["field"]))]
    values = [list(v) if isinstance(v, tuple) else v for v in raw]
    out = pd.concat([head, body], ignore_index=True)
    out["value"] = pd.Series(values, dtype=object)  # integers stay integers
    return out


def add_cases(sub: argparse._SubParsersAction) -> None:
    """Add ``cases``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub,
        "cases",
        "list the bundled input decks, or print one to copy and edit",
        "tbal cases\n"
        "tbal cases r4_lacate > my_balloon.toml    # then edit it and use --case my_balloon.toml",
        _cmd_cases,
    )
    p.add_argument("name", nargs="?", help="a bundled deck to print: its TOML (table "
                   "format), or its fields in their units (csv, json)")


# ----------------------------------------------------------------------------- atmosphere


#: memory one row of ``tbal atmosphere`` needs while it is computed and written, bytes, per
#: ``--format``: measured peaks of 200,000-row sweeps (table 750, json 720, csv 150 bytes a row
#: above the interpreter's own) with a margin of about a third.
ATMOSPHERE_ROW_BYTES: dict[str, int] = {"table": 1000, "json": 1000, "csv": 200}


def _altitudes(args: argparse.Namespace) -> np.ndarray:
    """The altitudes a command line asks for, checked (capped, and their memory bounded)
    before any array is made."""
    import numpy as np

    from .. import atmosphere

    lo, hi = atmosphere.MIN_ALTITUDE_FT, atmosphere.MAX_ALTITUDE_FT
    cap = max_points(args)
    row_bytes = ATMOSPHERE_ROW_BYTES[args.format]
    if args.altitude_ft:
        check_points(len(args.altitude_ft), "--altitude-ft", cap, noun="altitudes")
        for h in args.altitude_ft:
            check_flag(h, "--altitude-ft", lo, hi, unit="ft")
        return np.asarray(args.altitude_ft, dtype=float)
    first = check_flag(args.from_ft, "--from-ft", lo, hi, unit="ft")
    last = check_flag(args.to_ft, "--to-ft", lo, hi, unit="ft")
    step = check_flag(args.step_ft, "--step-ft", 0.0, lo_open=True, unit="ft")
    if last < first:
        raise ValueError(f"--to-ft ({last:g} ft) must be >= --from-ft ({first:g} ft)")
    n = math.floor((last - first) / step + 1e-9) + 1  # a Python number: nothing allocated yet
    what = f"--from-ft {first:g} --to-ft {last:g} --step-ft {step:g}"
    check_points(n, what, cap, noun="altitudes")
    check_memory(n, row_bytes, what + f" as {args.format}",
                 "use a coarser --step-ft or a narrower --from-ft/--to-ft range, "
                 "or split the sweep into several commands")
    return first + step * np.arange(n)


def atmosphere_table(altitudes_ft: Sequence[float], purity: float = 1.0) -> pd.DataFrame:
    """The 1962 standard atmosphere and helium lift at the given altitudes.

    Parameters
    ----------
    altitudes_ft : sequence of float
        Geometric altitudes, ft.
    purity : float
        Helium purity, fraction by volume in (0, 1].

    Returns
    -------
    pandas.DataFrame
        Columns ``altitude_ft, temperature_K, pressure_lb_ft2, density_slug_ft3,
        density_ratio, helium_lift_lb_ft3``.

    Raises
    ------
    ValueError
        If an altitude is outside the model's range or the purity outside (0, 1].
    """
    import numpy as np
    import pandas as pd

    from .. import atmosphere

    h = np.asarray(altitudes_ft, dtype=float)
    return pd.DataFrame(
        {
            "altitude_ft": h,
            "temperature_K": atmosphere.temperature(h),
            "pressure_lb_ft2": atmosphere.pressure(h),
            "density_slug_ft3": atmosphere.density(h),
            "density_ratio": atmosphere.density_ratio(h),
            "helium_lift_lb_ft3": atmosphere.helium_unit_lift(h, purity),
        }
    )


def _cmd_atmosphere(args: argparse.Namespace, out: IO[str]) -> int:
    if args.altitude_ft:
        refuse(args, ["from_ft", "to_ft", "step_ft"], "--altitude-ft (which lists the "
               "altitudes; the sweep flags make a sweep instead)")
    check_flag(args.purity, "--purity", 0.0, 1.0, lo_open=True)
    emit(atmosphere_table(_altitudes(args), args.purity), args.format, out)
    return 0


def add_atmosphere(sub: argparse._SubParsersAction) -> None:
    """Add ``atmosphere``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub,
        "atmosphere",
        "1962 U.S. Standard Atmosphere and helium unit lift at chosen altitudes",
        "tbal atmosphere --altitude-ft 0 5000 10000 --purity 0.97\n"
        "tbal atmosphere --from-ft 0 --to-ft 20000 --step-ft 1000 --format csv",
        _cmd_atmosphere,
    )
    p.add_argument(
        "--altitude-ft", type=float, nargs="+", metavar="H",
        help="geometric altitudes, ft (overrides --from-ft/--to-ft/--step-ft)",
    )
    p.add_argument("--from-ft", type=float, default=0.0, help="first altitude of a sweep, ft")
    p.add_argument("--to-ft", type=float, default=20000.0, help="last altitude of a sweep, ft")
    p.add_argument("--step-ft", type=float, default=1000.0, help="altitude step of a sweep, ft")
    p.add_argument(
        "--purity", type=float, default=1.0, help="helium purity, volume fraction in (0, 1]"
    )
    add_max_points(p, "altitudes")


# ----------------------------------------------------------------------------- scorecard


def _cmd_scorecard(args: argparse.Namespace, out: IO[str]) -> int:
    from .. import scorecard

    if args.update_baseline:
        refuse(args, ["outside", "explanations", "summary_only", "check", "format"],
               "--update-baseline (it rewrites the baseline and prints no table)")
        if args.table is not None:
            print("tbal scorecard: --update-baseline rewrites whole reports; drop --table",
                  file=sys.stderr)
            return 2
        for path in scorecard.write_baseline(args.report):
            print(f"tbal scorecard: wrote {path}", file=sys.stderr)
        return 0
    if args.summary_only:
        refuse(args, ["outside", "explanations"], "--summary-only (which prints only the "
               "counts, over every row)")
    card = scorecard.scorecard(args.report, args.table)
    counts = scorecard.summary(card)
    shown = card if not args.outside else scorecard.outside_agreement(card)
    columns = ["report", "table", "item", "published", "computed", "unit",
               "rel_error", "tolerance", "status", "within", "basis"]
    if args.explanations:
        columns += ["explanation", "calibration"]
    rows = shown.loc[:, columns]
    if args.format == "table":
        rows = rows.assign(rel_error=(100 * rows["rel_error"]).round(3),
                           tolerance=100 * rows["tolerance"])
        rows = rows.rename(columns={"rel_error": "error_%", "tolerance": "tolerance_%"})
    by_model = scorecard.headline_by_model(card).round(1).reset_index()
    sections = {"independent and held-out rows (the headline), per report": counts.reset_index(),
                "the headline per model (shares of its predictions, %)": by_model,
                "every row, per basis": scorecard.headline(card).round(1).reset_index()}
    if args.summary_only:
        emit_sections(sections, args.format, out)
    else:
        emit_sections({"scorecard": rows, **sections}, args.format, out)
    if args.check:
        bad = scorecard.regressions(card, args.report, args.table)
        if not bad.empty:
            for r in bad.itertuples():
                print(f"tbal scorecard: {r.report} {r.table} {r.item}: {r.problem}", file=sys.stderr)
            print(f"tbal scorecard: {len(bad)} rows left the committed baseline "
                  "(tbal scorecard --update-baseline records a reviewed change)", file=sys.stderr)
            return 1
    return 0


def add_scorecard(sub: argparse._SubParsersAction) -> None:
    """Add ``scorecard``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub,
        "scorecard",
        "published vs computed numbers of every reproduced table, with status counts per report",
        "tbal scorecard\n"
        "tbal scorecard --report R1 --table I --format csv\n"
        "tbal scorecard --summary-only --check\n"
        "tbal scorecard --update-baseline --report R3",
        _cmd_scorecard,
    )
    p.add_argument("--report", help="only this report, e.g. R1")
    p.add_argument("--table", help="only this table id, e.g. I or XII")
    p.add_argument("--outside", action="store_true",
                   help="list only rows outside the agreement the book asserts for them")
    p.add_argument("--explanations", action="store_true", help="add the explanation column")
    p.add_argument("--summary-only", action="store_true",
                   help="print only the counts (per report, per model, per basis)")
    p.add_argument(
        "--check", action="store_true",
        help="exit with status 1 if any row left the committed baseline (moved, appeared, "
             "vanished or got worse)",
    )
    p.add_argument(
        "--update-baseline", action="store_true",
        help="rewrite the committed baseline from the current computation (whole reports)",
    )


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``atmosphere``, ``scorecard`` and ``cases`` (in that order).

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    add_atmosphere(sub)
    add_scorecard(sub)
    add_cases(sub)
