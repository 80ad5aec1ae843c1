"""What every command shares: registering a command, the input-deck options, and checks of flags.

:func:`add_command` adds a subcommand with its summary, example and
``--format`` option; :func:`add_case_options` and :func:`case_from_args` give
a command ``--case FILE|NAME`` and ``--set SECTION.FIELD=VALUE`` and turn them
(and the command's own flags) into a validated :class:`tbal.decks.loading.Case`,
warning about fields the user set that the command does not use
(:data:`UNUSED_FIELDS`).

The checks every command shares, so that all report bad input the same way
(``--step-ft must lie in (0, inf) ft; got 0 ft``): :func:`check_finite_flags`
(run by :func:`tbal.cli.entry.main` before any command), :func:`check_flag`
(a range, in the form of :func:`tbal.validation.check_array`) and
:func:`check_points` (the cap on the size of a sweep, checked before anything
is allocated; :data:`MAX_POINTS`).
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from typing import IO, TYPE_CHECKING, Any, Callable, Mapping, Sequence

from .flags import NEGATIVE_NUMBER
from .output import FORMATS

if TYPE_CHECKING:  # pragma: no cover - annotations only
    from ..decks.loading import Case

__all__ = [
    "Handler",
    "MAX_POINTS",
    "UNUSED_FIELDS",
    "add_command",
    "add_case_options",
    "case_from_args",
    "check_finite_flags",
    "check_flag",
    "check_points",
    "command_parser",
    "flag_name",
    "flags_given",
    "numeric_inputs",
    "set_overrides",
    "warn_unused",
]

#: default cap on the number of design points (rows, steps, winds) a command computes, the
#: product of its sweep axes: 20,000 keeps the slowest sweep (``tbal size``, a few ms a point
#: in batch) under a minute and any table readable; a command's ``--max-points`` goes past it.
MAX_POINTS: int = 20_000

#: deck fields a design command reads but does not use:
#: command -> (``section.field`` names, what the command computes).
UNUSED_FIELDS: dict[str, tuple[tuple[str, ...], str]] = {
    "weight": (("system.tether_kind", "system.amgal_shortfall"), "the balloon weight"),
    "size": (("system.volume_ft3", "system.operating_time_hr"), "the minimum static volume"),
}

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
    parser._negative_number_matcher = NEGATIVE_NUMBER  # -1e3 is a value, not an option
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
        help="change one field of the deck, e.g. --set system.payload_lb=1200 (repeat --set "
        "for more fields; each field once)",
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
    tbal.decks.loading.Case

    Raises
    ------
    ValueError
        If the deck is of another kind, a field is invalid or missing, or
        neither ``--case`` nor ``default_kind`` is given.
    """
    from ..decks import loading as cases  # pandas and the deck schemas: only when a command runs

    overrides = set_overrides(args.set)
    set_keys = set(overrides)
    flag_of: dict[str, str] = {}
    for attr, key in (flags or {}).items():
        value = getattr(args, attr, None)
        if value is not None:
            if key in overrides:
                raise ValueError(f"{flag_name(attr)} and --set {key}=... both set {key}; "
                                 "give one of them")
            overrides[key] = value
            flag_of[key] = flag_name(attr)
            set_keys.add(key)
    try:
        if args.case:
            try:
                case = cases.load(args.case, overrides)
            except ValueError as exc:
                text = str(exc)
                named = text.startswith(str(args.case)) or re.match(r"\S+\.toml: ", text)
                raise ValueError(text if named else f"--case {args.case}: {text}") from None
        elif default_kind is not None:
            data = cases.apply_overrides(
                {"case": {"kind": default_kind, "name": "command line"}}, overrides
            )
            for section, _ in cases.schema(default_kind).sections:
                data.setdefault(section, {})
            case = cases.parse(data, "command line")
        else:
            raise ValueError(f"give --case (a deck of kind {' or '.join(kinds)}); 'tbal cases' lists them")
    except ValueError as exc:
        text = str(exc).removeprefix("command line: ")
        if not args.case:  # a deck from flags alone: name the flag of a missing field too
            flag_of = {**{key: flag_name(attr) for attr, key in (flags or {}).items()}, **flag_of}
            text = text.replace("missing field ", "missing ")
        for key, flag in flag_of.items():
            text = text.replace(key, flag)
        raise ValueError(text) from None
    if case.kind not in kinds:
        raise ValueError(f"--case {case.path} is a {case.kind} deck; this command takes "
                         f"{' or '.join(kinds)}")
    entry = UNUSED_FIELDS.get(getattr(args, "command_name", ""))
    if entry is not None:
        warn_unused(args, case, entry[0], entry[1], set_keys, flag_of)
    return case


#: characters that break a line (:meth:`str.splitlines`), and NUL: never inside one --set.
_LINE_BREAKS = "\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029\x00"


def set_overrides(items: Sequence[str]) -> dict[str, str]:
    """The fields ``--set`` changes: each item exactly one ``SECTION.FIELD=VALUE``.

    Parameters
    ----------
    items : sequence of str
        The values of the repeated ``--set``.

    Returns
    -------
    dict of str to str
        ``"section.field"`` → the value's text.

    Raises
    ------
    ValueError
        Naming ``--set`` and the item, if an item has no ``=``, a second ``=``,
        a line break, no ``SECTION.`` or no value, or sets a field already set.
    """
    out: dict[str, str] = {}
    for item in items:
        key, eq, value = item.partition("=")
        key, value = key.strip(), value.strip()
        form = "; each --set takes exactly one SECTION.FIELD=VALUE (repeat --set for more fields)"
        if any(c in item for c in _LINE_BREAKS):
            raise ValueError(f"--set {item!r} holds a line break{form}")
        if not eq:
            raise ValueError(f"--set {item!r} must be SECTION.FIELD=VALUE")
        if "=" in value:
            raise ValueError(f"--set {item!r} has a second '='{form}")
        section, dot, name = key.partition(".")
        if not (section and dot and name) or not value:
            raise ValueError(f"--set {item!r} must be SECTION.FIELD=VALUE with a section, a "
                             "field and a value (e.g. --set system.payload_lb=1200)")
        if key in out:
            raise ValueError(f"--set {key} given twice ({out[key]!r} and {value!r}); give it once")
        out[key] = value
    return out


def _bundled_values(kind: str) -> list[dict]:
    from ..decks import loading as cases

    out = []
    for name in cases.bundled():
        try:
            deck = cases.load(name)
        except ValueError:  # pragma: no cover - a broken bundled deck is tested elsewhere
            continue
        if deck.kind == kind:
            out.append(deck.values)
    return out


def warn_unused(
    args: argparse.Namespace,
    case: Case,
    unused: Sequence[str],
    what: str,
    set_keys: Sequence[str] = (),
    flag_of: Mapping[str, str] | None = None,
    err: IO[str] | None = None,
) -> list[str]:
    """Warn (on standard error) about deck fields the user set that a command does not use.

    A field counts as set by the user when it is given with ``--set`` or a
    flag, or when the deck is the user's own file and the field's value
    differs from its value in every bundled deck of the same kind (the user
    edited it).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments (``command_name`` names the command in the warning).
    case : tbal.decks.loading.Case
        The validated deck.
    unused : sequence of str
        ``section.field`` names the command does not use.
    what : str
        What the command computes, for the warning ("the modal analysis").
    set_keys : sequence of str
        ``section.field`` names given by ``--set`` or flags.
    flag_of : mapping of str to str, optional
        ``section.field`` → the flag that set it, to name it in the warning.
    err : file-like, optional
        Where to warn; standard error by default.

    Returns
    -------
    list of str
        The fields warned about (as named in the warning).
    """
    flag_of = dict(flag_of or {})
    keys = set(set_keys)
    from ..decks import loading as cases

    own_file = bool(getattr(args, "case", None)) and str(args.case) not in cases.bundled()
    if own_file:
        references = _bundled_values(case.kind)
        for key in unused:
            section, _, name = key.partition(".")
            if name not in case.values.get(section, {}):
                continue
            value = case.values[section][name]
            if references and all(ref.get(section, {}).get(name) != value for ref in references):
                keys.add(key)
    found = [flag_of.get(k, k) for k in unused if k in keys]
    if found:
        verb = "does" if len(found) == 1 else "do"
        print(f"tbal {getattr(args, 'command_name', '')}: warning: {', '.join(found)} {verb} not "
              f"enter {what}; ignored", file=sys.stderr if err is None else err)
    return found


def command_parser(parser: argparse.ArgumentParser, name: str) -> argparse.ArgumentParser:
    """The parser of one subcommand.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The top-level parser (:func:`tbal.cli.entry.build_parser`).
    name : str
        Command name.

    Returns
    -------
    argparse.ArgumentParser

    Raises
    ------
    KeyError
        If there is no such command.
    """
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[name]
    raise KeyError(name)


def flag_name(attr: str) -> str:
    """The flag of an argument attribute: ``"altitude_ft"`` → ``"--altitude-ft"``.

    Parameters
    ----------
    attr : str
        Attribute name in the parsed arguments.

    Returns
    -------
    str
    """
    return "--" + attr.replace("_", "-")


def flags_given(parser: argparse.ArgumentParser, argv: Sequence[str]) -> dict[str, str]:
    """The options of a command that appear on its command line.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    argv : sequence of str
        The command line (without the program name).

    Returns
    -------
    dict of str to str
        Argument attribute → the option string used (``{"step_ft": "--step-ft"}``).
    """
    found: dict[str, str] = {}
    for action in parser._actions:
        for opt in action.option_strings:
            if any(tok == opt or tok.startswith(opt + "=") for tok in argv):
                found[action.dest] = max(action.option_strings, key=len)
    return found


def numeric_inputs(parser: argparse.ArgumentParser, args: argparse.Namespace,
                   given: Mapping[str, str]) -> str:
    """The numeric flags given on a command line with their values, for error messages.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    args : argparse.Namespace
        Its parsed arguments.
    given : mapping of str to str
        Attribute → flag of the options on the command line (:func:`flags_given`).

    Returns
    -------
    str
        E.g. ``"--volume-ft3=1e+300, --payload-lb=1000"`` (``""`` if none).
    """
    parts = []
    for action in parser._actions:
        if action.dest in given and action.type in (float, int):
            values = _values(getattr(args, action.dest, None))
            parts.append(f"{given[action.dest]}={' '.join(f'{v:g}' for v in values)}")
    return ", ".join(parts)


def _values(value: Any) -> list[Any]:
    if isinstance(value, (list, tuple)):
        return [x for v in value for x in _values(v)]
    return [value]


def check_finite_flags(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Refuse NaN and infinite values of a command's numeric flags.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    args : argparse.Namespace
        Its parsed arguments.

    Raises
    ------
    ValueError
        Naming the flag, e.g. ``--payload-lb must be a finite number; got nan``.
    """
    for action in parser._actions:
        if action.type not in (float, int) or not action.option_strings:
            continue
        for v in _values(getattr(args, action.dest, None)):
            if isinstance(v, float) and not math.isfinite(v):
                flag = max(action.option_strings, key=len)
                raise ValueError(f"{flag} must be a finite number; got {v}")


def check_flag(
    value: float,
    flag: str,
    lo: float = -math.inf,
    hi: float = math.inf,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    unit: str = "",
) -> float:
    """Check a flag's value against a range, in the message form every command uses.

    Parameters
    ----------
    value : float
        The value given.
    flag : str
        The flag, e.g. ``"--step-ft"``.
    lo, hi : float
        Bounds of the valid interval.
    lo_open, hi_open : bool
        Whether the respective bound is excluded.
    unit : str
        Unit of the value, shown in the message.

    Returns
    -------
    float
        The value.

    Raises
    ------
    ValueError
        ``"--step-ft must lie in (0, inf) ft; got 0 ft"``.
    """
    from ..validation import check_array

    return float(check_array(value, flag, lo, hi, lo_open=lo_open, hi_open=hi_open, unit=unit))


def check_points(n: float, what: str, cap: int, flag: str = "--max-points",
                 noun: str = "design points") -> int:
    """Check the size of a sweep against its cap before anything is allocated.

    Every command that sweeps checks its point count here, so all refuse the
    same way: ``1,000,000 design points (--altitude-ft 1000 values × --payload-lb
    1000 values) exceed --max-points 20000; pass --max-points 1000000 to go past it``.

    Parameters
    ----------
    n : float
        Number of points the inputs ask for (may be huge; not allocated): the
        product of the counts of the sweep's axes.
    what : str
        Which inputs ask for them, e.g. ``"--from-ft 0 --to-ft 1e+09 --step-ft 1"``.
    cap : int
        The largest number allowed.
    flag : str
        The flag that raises the cap.
    noun : str
        What a point is, in the message (``"altitudes"``, ``"cable steps"``).

    Returns
    -------
    int
        ``n`` as an int.

    Raises
    ------
    ValueError
        Saying the cap and how to go past it deliberately.
    """
    if not n <= cap:
        need = f"{math.ceil(n):d}" if math.isfinite(n) else "N"
        count = f"{n:,.0f}" if math.isfinite(n) else "infinitely many"
        raise ValueError(
            f"{count} {noun} ({what}) exceed {flag} {cap}; pass {flag} {need} to go past it"
        )
    return int(n)
