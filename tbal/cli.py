"""Command line: ``python -m tbal COMMAND ...`` (also installed as ``tbal``).

Every command prints a readable table by default and takes
``--format csv`` or ``--format json`` for scripts.  ``tbal COMMAND --help``
shows each command's options with an example.  Bad input (an altitude outside
the atmosphere model, a case file with a wrong field, an unknown chapter
parameter) ends the command with exit status 2 and a one-line message naming
what is wrong.

The commands are grouped in modules (``tbal.cli_*``); this module holds the
entry point, the shared output formatting and the commands that need only the
foundation (``atmosphere``, ``scorecard``).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import IO, Callable, Sequence

import numpy as np
import pandas as pd

__all__ = [
    "FORMATS",
    "add_command",
    "add_case_options",
    "atmosphere_table",
    "build_parser",
    "case_from_args",
    "emit",
    "emit_sections",
    "main",
]

#: output formats every command accepts.
FORMATS: tuple[str, ...] = ("table", "csv", "json")

_Handler = Callable[[argparse.Namespace, IO[str]], int]


class _HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """Keeps the examples' line breaks and shows defaults."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if action.default not in (None, argparse.SUPPRESS, False, []) and "%(default)" not in text:
            if action.option_strings:
                text += " (default: %(default)s)"
        return text


def add_command(
    subparsers: argparse._SubParsersAction,
    name: str,
    summary: str,
    example: str,
    handler: _Handler,
) -> argparse.ArgumentParser:
    """Add one subcommand with its summary, example and ``--format`` option.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subparsers.
    name : str
        Command name.
    summary : str
        One line shown in ``tbal --help`` and at the top of the command's help.
    example : str
        Example invocation(s), shown at the end of the command's help.
    handler : callable
        ``handler(args, out) -> int`` run when the command is chosen.

    Returns
    -------
    argparse.ArgumentParser
        The command's parser, to add its own arguments to.
    """
    parser = subparsers.add_parser(
        name,
        help=summary,
        description=summary,
        epilog="example:\n" + "\n".join("  " + line for line in example.strip().splitlines()),
        formatter_class=_HelpFormatter,
    )
    parser.add_argument(
        "--format",
        choices=FORMATS,
        default="table",
        help="output: a readable table, or csv / json for scripts",
    )
    parser.set_defaults(handler=handler, command_name=name)
    return parser


def _float_text(x: float) -> str:
    if not np.isfinite(x):
        return str(x)
    return f"{x:.6g}"


def emit(frame: pd.DataFrame, fmt: str, out: IO[str], *, index: bool = False) -> None:
    """Write a table in one of :data:`FORMATS`.

    Parameters
    ----------
    frame : pandas.DataFrame
        What to print.
    fmt : str
        ``"table"`` (aligned text, six significant digits), ``"csv"`` (full
        precision) or ``"json"`` (a list of records, full precision).
    out : file-like
        Where to write.
    index : bool
        Whether the frame's index is part of the output.

    Raises
    ------
    ValueError
        If ``fmt`` is not one of :data:`FORMATS`.
    """
    if fmt == "table":
        out.write(_table_text(frame.reset_index() if index else frame) + "\n")
    elif fmt == "csv":
        frame.to_csv(out, index=index, lineterminator="\n")
    elif fmt == "json":
        data = frame.reset_index() if index else frame
        json.dump(_records(data), out, indent=2)
        out.write("\n")
    else:
        raise ValueError(f"format must be one of {list(FORMATS)}, got {fmt!r}")


def _cell(v: object) -> str:
    if isinstance(v, (bool, np.bool_)):
        return str(bool(v))
    if isinstance(v, (float, np.floating)):
        return _float_text(float(v))
    if v is None:
        return ""
    return str(v)


def _table_text(frame: pd.DataFrame) -> str:
    """Aligned text: numbers right-aligned, text left-aligned, two spaces apart."""
    columns = [str(c) for c in frame.columns]
    cells = [[_cell(v) for v in frame[c]] for c in frame.columns]
    numeric = [pd.api.types.is_numeric_dtype(frame[c]) and not pd.api.types.is_bool_dtype(frame[c])
               for c in frame.columns]
    widths = [max([len(h)] + [len(x) for x in col]) for h, col in zip(columns, cells)]
    def line(items: list[str]) -> str:
        return "  ".join(
            x.rjust(w) if num else x.ljust(w) for x, w, num in zip(items, widths, numeric)
        ).rstrip()
    rows = [line(columns), line(["-" * w for w in widths])]
    rows += [line([col[i] for col in cells]) for i in range(len(frame))]
    return "\n".join(rows)


def _records(frame: pd.DataFrame) -> list[dict]:
    return json.loads(frame.to_json(orient="records", double_precision=15))


def emit_sections(
    sections: dict[str, pd.DataFrame], fmt: str, out: IO[str], *, index: bool = False
) -> None:
    """Write several named tables: titled blocks, csv blocks, or one JSON object.

    Parameters
    ----------
    sections : dict of str to pandas.DataFrame
        Title → table, in output order.
    fmt : str
        One of :data:`FORMATS`.  For ``"csv"`` each table is preceded by a
        ``# title`` line; for ``"json"`` the output is ``{title: records}``.
    out : file-like
        Where to write.
    index : bool
        Whether the frames' indexes are part of the output.
    """
    if fmt == "json":
        data = {k: _records(v.reset_index() if index else v) for k, v in sections.items()}
        json.dump(data, out, indent=2)
        out.write("\n")
        return
    for i, (title, frame) in enumerate(sections.items()):
        if i:
            out.write("\n")
        out.write(f"# {title}\n" if fmt == "csv" else f"{title}\n{'-' * len(title)}\n")
        emit(frame, fmt, out, index=index)


# ----------------------------------------------------------------------------- input decks


def add_case_options(parser: argparse.ArgumentParser, kinds: Sequence[str]) -> None:
    """Add ``--case`` and ``--set`` to a command that reads an input deck.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    kinds : sequence of str
        The deck kinds the command accepts (shown in the help).
    """
    parser.add_argument(
        "--case", metavar="FILE|NAME",
        help=f"input deck: a TOML file, or a bundled deck name (kind {' or '.join(kinds)}); "
        "'tbal cases' lists them",
    )
    parser.add_argument(
        "--set", action="append", default=[], metavar="SECTION.FIELD=VALUE",
        help="change one field of the deck, e.g. --set system.payload_lb=1200 (repeatable)",
    )


def case_from_args(
    args: argparse.Namespace,
    kinds: Sequence[str],
    flags: dict[str, str] | None = None,
    default_kind: str | None = None,
):
    """The validated deck of a command: ``--case``, then ``--set``, then the command's flags.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments (with ``case`` and ``set``).
    kinds : sequence of str
        Deck kinds the command accepts.
    flags : dict of str to str, optional
        Argument attribute → ``"section.field"`` for flags that set deck fields;
        flags left at None are ignored.
    default_kind : str, optional
        Kind of the deck built from flags alone when no ``--case`` is given;
        without it ``--case`` is required.

    Returns
    -------
    tbal.cases.Case

    Raises
    ------
    ValueError
        If the deck is of another kind, a field is invalid or missing, or
        neither ``--case`` nor ``default_kind`` is given.
    """
    from . import cases

    overrides: dict[str, object] = {}
    for item in args.set:
        key, eq, value = item.partition("=")
        if not eq:
            raise ValueError(f"--set {item!r} must be SECTION.FIELD=VALUE")
        overrides[key.strip()] = value.strip()
    for attr, key in (flags or {}).items():
        value = getattr(args, attr, None)
        if value is not None:
            overrides[key] = value
    if args.case:
        case = cases.load(args.case, overrides)
    elif default_kind is not None:
        data = cases.apply_overrides(
            {"case": {"kind": default_kind, "name": "command line"}}, overrides
        )
        for section, _ in cases.schema(default_kind).sections:
            data.setdefault(section, {})
        case = cases.parse(data, "command line")
    else:
        raise ValueError(f"give --case (a deck of kind {' or '.join(kinds)}); 'tbal cases' lists them")
    if case.kind not in kinds:
        raise ValueError(f"{case.path} is a {case.kind} deck; this command takes {' or '.join(kinds)}")
    return case


def _cmd_cases(args: argparse.Namespace, out: IO[str]) -> int:
    from . import cases

    if args.name:
        out.write(cases.bundled_path(args.name).read_text(encoding="utf-8"))
        return 0
    rows = []
    for name in cases.bundled():
        c = cases.load(name)
        rows.append((name, c.kind, c.source, c.description))
    emit(pd.DataFrame(rows, columns=["case", "kind", "source", "description"]), args.format, out)
    return 0


def _add_cases(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub,
        "cases",
        "list the bundled input decks, or print one to copy and edit",
        "tbal cases\n"
        "tbal cases r4_lacate > my_balloon.toml    # then edit it and use --case my_balloon.toml",
        _cmd_cases,
    )
    p.add_argument("name", nargs="?", help="a bundled deck to print")


# ----------------------------------------------------------------------------- atmosphere


def _altitudes(args: argparse.Namespace) -> np.ndarray:
    if args.altitude_ft:
        return np.asarray(args.altitude_ft, dtype=float)
    if args.step_ft <= 0:
        raise ValueError(f"--step-ft must be > 0 ft, got {args.step_ft:g}")
    if args.to_ft < args.from_ft:
        raise ValueError(f"--to-ft ({args.to_ft:g}) must be >= --from-ft ({args.from_ft:g})")
    n = int(np.floor((args.to_ft - args.from_ft) / args.step_ft + 1e-9)) + 1
    return args.from_ft + args.step_ft * np.arange(n)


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
    from . import atmosphere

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
    emit(atmosphere_table(_altitudes(args), args.purity), args.format, out)
    return 0


def _add_atmosphere(sub: argparse._SubParsersAction) -> None:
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


# ----------------------------------------------------------------------------- scorecard


def _cmd_scorecard(args: argparse.Namespace, out: IO[str]) -> int:
    from . import scorecard

    card = scorecard.scorecard(args.report, args.table)
    counts = scorecard.summary(card)
    shown = card if not args.outside else card[~card["within"]]
    columns = ["report", "table", "item", "published", "computed", "unit",
               "rel_error", "tolerance", "status", "within"]
    if args.explanations:
        columns.append("explanation")
    rows = shown.loc[:, columns]
    if args.format == "table":
        rows = rows.assign(rel_error=(100 * rows["rel_error"]).round(3),
                           tolerance=100 * rows["tolerance"])
        rows = rows.rename(columns={"rel_error": "error_%", "tolerance": "tolerance_%"})
    if args.summary_only:
        emit(counts, args.format, out, index=True)
    else:
        emit_sections(
            {"scorecard": rows, "status counts per report": counts.reset_index()},
            args.format,
            out,
        )
    outside = int((~card["within"]).sum())
    if args.check and outside:
        print(f"tbal scorecard: {outside} of {len(card)} rows outside tolerance", file=sys.stderr)
        return 1
    return 0


def _add_scorecard(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub,
        "scorecard",
        "published vs computed numbers of every reproduced table, with status counts per report",
        "tbal scorecard\n"
        "tbal scorecard --report R1 --table I --format csv\n"
        "tbal scorecard --summary-only --check",
        _cmd_scorecard,
    )
    p.add_argument("--report", help="only this report, e.g. R1")
    p.add_argument("--table", help="only this table id, e.g. I or XII")
    p.add_argument("--outside", action="store_true", help="list only rows outside tolerance")
    p.add_argument("--explanations", action="store_true", help="add the explanation column")
    p.add_argument("--summary-only", action="store_true", help="print only the status counts")
    p.add_argument(
        "--check", action="store_true", help="exit with status 1 if any row is outside tolerance"
    )


# ----------------------------------------------------------------------------- entry point


def build_parser() -> argparse.ArgumentParser:
    """The ``tbal`` argument parser with every available command.

    Returns
    -------
    argparse.ArgumentParser
    """
    from . import cli_rerun

    parser = argparse.ArgumentParser(
        prog="tbal",
        description="Tethered and high-altitude balloon analysis: rerun the reports' "
        "computations with your own inputs.",
        epilog="examples:\n  tbal atmosphere --altitude-ft 0 5000\n  tbal scorecard --summary-only\n"
        "  tbal rerun r1/s1_introduction -p reader_altitude_ft 8000\n"
        "Run 'tbal COMMAND --help' for each command's options.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")
    _add_atmosphere(sub)
    for module in _command_modules():
        module.add_commands(sub)
    _add_scorecard(sub)
    cli_rerun.add_commands(sub)
    _add_cases(sub)
    return parser


def _command_modules() -> list:
    """The command groups that wrap the physics modules."""
    from . import cli_dynamics, cli_r1

    return [cli_r1, cli_dynamics]


def main(argv: Sequence[str] | None = None, out: IO[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments without the program name; ``sys.argv[1:]`` by default.
    out : file-like, optional
        Where results are written; standard output by default.

    Returns
    -------
    int
        Exit status: 0 on success, 1 if ``scorecard --check`` found rows outside
        tolerance, 2 on a usage error or invalid input.
    """
    out = sys.stdout if out is None else out
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "handler"):
        parser.print_help(out)
        return 2
    try:
        return int(args.handler(args, out))
    except BrokenPipeError:  # e.g. piped into `head`: stop quietly
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (ValueError, FileNotFoundError) as exc:
        print(f"tbal {args.command_name}: error: {exc}", file=sys.stderr)
        return 2
