"""Which options a command line gives: no input given twice, none that does not apply.

:func:`tbal.cli.entry.main` parses a command line twice: once with argparse as
usual, and once more through :func:`record` to learn which options the user
actually typed (abbreviations included) and how often.  :func:`check_repeats`
then refuses a single-valued option given twice (``--case a --case b`` would
silently keep ``b``), and a command refuses an option that does not apply to
what it computes with :func:`refuse` (``--plane`` for an R3 deck).

:data:`NEGATIVE_NUMBER` makes argparse read ``-1e3``, ``-.5`` and ``-inf`` as
values rather than options (its own pattern knows only ``-1`` and ``-1.5``).
"""

from __future__ import annotations

import argparse
import copy
import re
from typing import Iterable, Mapping, Sequence

__all__ = ["GIVEN_ATTR", "NEGATIVE_NUMBER", "check_repeats", "given", "record", "refuse"]

#: a negative number as a value: ``-1``, ``-1.5``, ``-.5``, ``-1e3``, ``-1.5E-3``, ``-inf``, ``-nan``.
NEGATIVE_NUMBER: re.Pattern = re.compile(
    r"^-(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf|infinity|nan)$", re.IGNORECASE)

#: the attribute of the parsed arguments that holds :func:`record`'s counts.
GIVEN_ATTR: str = "given_options"


class _Recorder(argparse.Namespace):
    """A namespace that counts the assignments argparse makes while parsing."""

    def __init__(self, **defaults: object) -> None:
        object.__setattr__(self, "_counts", None)  # None: not counting the defaults
        super().__init__(**defaults)
        object.__setattr__(self, "_counts", {})

    def __setattr__(self, name: str, value: object) -> None:
        if self._counts is not None and getattr(self, name, _Recorder) is not value:
            self._counts[name] = self._counts.get(name, 0) + 1
        super().__setattr__(name, value)


def record(parser: argparse.ArgumentParser, argv: Sequence[str]) -> dict[str, int]:
    """How many times each option of a command was given on its command line.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    argv : sequence of str
        The command's arguments (after the command name); they must already
        have parsed without error.

    Returns
    -------
    dict of str to int
        Argument attribute → number of occurrences (absent: not given).
    """
    defaults: dict[str, object] = {}
    for action in parser._actions:
        if action.dest is not argparse.SUPPRESS and action.default is not argparse.SUPPRESS:
            defaults[action.dest] = copy.copy(action.default)
    defaults.update(parser._defaults)
    rec = _Recorder(**defaults)
    parser.parse_known_args(list(argv), namespace=rec)
    option_dests = {a.dest for a in parser._actions if a.option_strings}
    return {k: n for k, n in rec._counts.items() if k in option_dests}


def _flag(parser: argparse.ArgumentParser | None, attr: str) -> str:
    if parser is not None:
        for action in parser._actions:
            if action.dest == attr and action.option_strings:
                return max(action.option_strings, key=len)
    return "--" + attr.replace("_", "-")


def check_repeats(parser: argparse.ArgumentParser, counts: Mapping[str, int]) -> None:
    """Refuse a single-valued option given more than once.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    counts : mapping of str to int
        :func:`record`'s result.

    Raises
    ------
    ValueError
        ``--case given 2 times; give it once (a repeated option would replace the first)``.
    """
    for action in parser._actions:
        n = counts.get(action.dest, 0)
        if n > 1 and isinstance(action, argparse._StoreAction) and action.option_strings:
            flag = max(action.option_strings, key=len)
            how = (f"give all its values after one {flag}" if action.nargs in ("+", "*")
                   else "give it once")
            raise ValueError(f"{flag} given {n} times; {how} (a repeated option would "
                             "silently replace the first)")


def given(args: argparse.Namespace, attr: str) -> bool:
    """Whether the user gave an option.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments; with :data:`GIVEN_ATTR` (set by :func:`tbal.cli.entry.main`)
        an option counts as given when it was typed, even at its default value;
        without it, when its value is neither None, False nor empty.
    attr : str
        Argument attribute.

    Returns
    -------
    bool
    """
    counts = getattr(args, GIVEN_ATTR, None)
    if counts is not None:
        return counts.get(attr, 0) > 0
    value = getattr(args, attr, None)
    return value is not None and value is not False and value != []


def refuse(args: argparse.Namespace, attrs: Iterable[str], why: str,
           parser: argparse.ArgumentParser | None = None) -> None:
    """Refuse options that do not apply, naming the first one given.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.
    attrs : iterable of str
        Argument attributes of the options that do not apply.
    why : str
        What they do not apply to, completing "``--plane`` does not apply to ...",
        e.g. ``"an r3_flight_test deck (it selects R4 planes)"``.
    parser : argparse.ArgumentParser, optional
        The command's parser, to name the option as declared.

    Raises
    ------
    ValueError
        ``--plane does not apply to ...; drop it``.
    """
    for attr in attrs:
        if given(args, attr):
            raise ValueError(f"{_flag(parser, attr)} does not apply to {why}; drop it")
