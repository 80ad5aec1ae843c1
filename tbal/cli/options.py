"""What every command shares: registering a command, and the input-deck options.

:func:`add_command` adds a subcommand with its summary, example and
``--format`` option; :func:`add_case_options` and :func:`case_from_args` give
a command ``--case FILE|NAME`` and ``--set SECTION.FIELD=VALUE`` and turn them
(and the command's own flags) into a validated :class:`tbal.cases.Case`.
"""

from __future__ import annotations

import argparse
from typing import IO, TYPE_CHECKING, Callable, Sequence

from .output import FORMATS

if TYPE_CHECKING:  # pragma: no cover - annotations only
    from ..cases import Case

__all__ = ["Handler", "add_command", "add_case_options", "case_from_args"]

#: a command's function: ``handler(args, out) -> exit status``.
Handler = Callable[[argparse.Namespace, IO[str]], int]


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
    handler: Handler,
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
) -> Case:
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
    from .. import cases  # pandas and the deck schemas: only when a command runs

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
