"""The ``tbal`` entry point: the argument parser of every command family, and :func:`main`.

Building the parser imports only :mod:`argparse` and the command modules,
which import numpy, pandas and the physics when a command runs, so
``tbal --help`` is fast.

:func:`main` is the single error path of every command: before a command
runs, every number given on the command line is checked to be finite
(:func:`tbal.cli.options.check_finite_flags`); whatever the command raises
(a ``ValueError`` from a range check or a deck, an ``OSError`` writing
``-o`` or standard output, a numerical failure in numpy or scipy) ends it
with one line ``tbal COMMAND: error: ...`` on standard error (see
:func:`tbal.cli.output.error_text`) and exit status 2, never a traceback.
Set ``TBAL_DEBUG=1`` to see the traceback of an unexpected error.

Before a command runs, :func:`main` also refuses a single-valued option
given twice (:mod:`tbal.cli.flags`) and an invalid ``MPLBACKEND`` (an
environment problem, not the deck's); numbers such as ``-1e3`` are values, not
options.  Output that the terminal's encoding cannot show is written with
ASCII spellings (``ft3``, ``-``) or backslash escapes rather than failing, and
a closed standard output discards the results quietly (the command still
runs, for the files it writes).
"""

from __future__ import annotations

import argparse
import codecs
import os
import sys
import warnings
from typing import IO, Sequence

from . import cable, data, design, dynamics, rerun, stability
from .flags import GIVEN_ATTR, NEGATIVE_NUMBER, check_repeats, record
from .options import check_finite_flags, command_parser, flags_given, numeric_inputs
from .output import ascii_fallback, error_text

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    """The ``tbal`` argument parser with every available command.

    Returns
    -------
    argparse.ArgumentParser
    """
    parser = argparse.ArgumentParser(
        prog="tbal",
        description="Tethered and high-altitude balloon analysis: rerun the reports' "
        "computations with your own inputs.",
        epilog="examples:\n  tbal atmosphere --altitude-ft 0 5000\n  tbal scorecard --summary-only\n"
        "  tbal rerun r1/s1_introduction -p reader_altitude_ft 8000\n"
        "Run 'tbal COMMAND --help' for each command's options.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser._negative_number_matcher = NEGATIVE_NUMBER
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")
    data.add_atmosphere(sub)
    cable.add_commands(sub)
    design.add_commands(sub)
    dynamics.add_commands(sub)
    stability.add_commands(sub)
    data.add_scorecard(sub)
    rerun.add_commands(sub)
    data.add_cases(sub)
    return parser


def _silence_stdout() -> None:
    """Point file descriptor 1 at /dev/null so the interpreter's last flush cannot fail."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # pragma: no cover - no real stdout
        pass


def _check_mplbackend() -> None:
    """Refuse an ``MPLBACKEND`` matplotlib cannot use, before a command imports matplotlib."""
    backend = os.environ.get("MPLBACKEND")
    if not backend or "matplotlib" in sys.modules:
        return
    try:
        import matplotlib  # noqa: F401  (reads MPLBACKEND and validates it)
    except ValueError as exc:
        reason = str(exc).split(";")[-1].strip()
        raise ValueError(f"environment variable MPLBACKEND={backend!r} is not a matplotlib "
                         f"backend ({reason}); unset it or set MPLBACKEND=Agg") from None


def _tolerant_streams() -> None:
    """Let standard output and error fall back to ASCII spellings their encoding lacks."""
    try:
        codecs.lookup_error("tbal_ascii")
    except LookupError:
        codecs.register_error("tbal_ascii", ascii_fallback)
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        encoding = str(getattr(stream, "encoding", "") or "").lower().replace("-", "")
        if reconfigure is not None and encoding not in ("utf8", "utf16", "utf32"):
            try:
                reconfigure(errors="tbal_ascii")
            except (ValueError, OSError):  # pragma: no cover - a detached stream
                pass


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
        tolerance or ``rerun`` found a failing cell, 2 on a usage error or
        invalid input (one line on standard error naming the input), 130 when
        interrupted (a rerun: 128 + the signal's number, 130 for SIGINT and 143
        for SIGTERM).
    """
    _tolerant_streams()
    if out is None:
        # a closed standard output (``tbal ... >&-``): run, and discard the results
        out = sys.stdout if sys.stdout is not None else open(os.devnull, "w", encoding="utf-8")
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv)  # a usage error exits with status 2 and argparse's message
    if not hasattr(args, "handler"):
        parser.print_help(out)
        return 2
    name = f"tbal {args.command_name}"
    sub = command_parser(parser, args.command_name)
    try:
        with warnings.catch_warnings():
            # an overflow is never an answer: it becomes a numerical failure naming the inputs
            warnings.filterwarnings("error", message="overflow encountered", category=RuntimeWarning)
            counts = record(sub, argv[argv.index(args.command_name) + 1:])
            setattr(args, GIVEN_ATTR, counts)
            check_repeats(sub, counts)
            check_finite_flags(sub, args)
            _check_mplbackend()
            status = int(args.handler(args, out))
        out.flush()
        return status
    except BrokenPipeError:  # e.g. piped into `head`: stop quietly
        _silence_stdout()
        return 0
    except KeyboardInterrupt:
        print(f"{name}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # the single error path: one line, no traceback
        if os.environ.get("TBAL_DEBUG"):
            raise
        if isinstance(exc, OSError) and out is sys.stdout and exc.errno is not None \
                and exc.filename is None:
            _silence_stdout()
        given = flags_given(sub, argv)
        text = error_text(exc, given, numeric_inputs(sub, args, given))
        print(f"{name}: error: {text}", file=sys.stderr)
        return 2
