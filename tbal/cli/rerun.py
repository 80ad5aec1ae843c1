"""``tbal rerun``: execute a chapter with new parameter values (see :mod:`tbal.booktools.rerun`).

pandas, papermill and nbconvert are imported only when the command runs. A
rerun's outputs are exclusive and atomic (:mod:`tbal.booktools.rerun_output`):
a second rerun into the same outputs is refused, and a failed or interrupted
one (SIGINT, or SIGTERM, which is turned into the same cleanup) writes nothing
under the final names, exits 1 (a failure) or 128 + the signal's number (130
for SIGINT, 143 for SIGTERM) with one line on standard error.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
from pathlib import Path
from typing import IO, Iterator

from .flags import refuse
from .options import add_command, check_flag
from .output import emit

__all__ = ["add_commands"]


@contextlib.contextmanager
def _sigterm_interrupts() -> Iterator[None]:
    """Turn SIGTERM into an exception while a rerun runs, so that it cleans up as on SIGINT."""
    from ..booktools.rerun_output import Terminated

    def handler(signum: int, frame: object) -> None:
        raise Terminated(signum)

    try:
        old = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # pragma: no cover - not the main thread
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def _left(notebook: Path, kept: Path | None) -> str:
    """What a failed or interrupted rerun left, for its one-line message."""
    where = (f"the partly executed notebook is kept as {kept} (marked failed)" if kept
             else "no notebook was kept")
    return f"{where}; {notebook} was not written"


def _cmd_rerun(args: argparse.Namespace, out: IO[str]) -> int:
    from ..booktools import rerun
    from ..booktools.rerun_output import RerunFailed, RerunInterrupted

    check_flag(args.timeout_s, "--timeout-s", 0.0, rerun.MAX_TIMEOUT_S, lo_open=True, unit="s")
    run_options = ["parameter", "output_dir", "no_html", "timeout_s"]
    if args.chapter is None:
        refuse(args, run_options + ["list"], "the list of chapters (without a chapter "
               "nothing runs)")
        import pandas as pd

        emit(pd.DataFrame({"chapter": rerun.chapters()}), args.format, out)
        return 0
    if args.list:
        refuse(args, run_options, "--list (which lists the chapter's parameters and runs "
               "nothing)")
        frame = rerun.parameters_frame(args.chapter)
        if args.format != "table":  # the values themselves, not their Python spelling
            frame["default"] = [p.default for p in rerun.parameters(args.chapter).values()]
        emit(frame, args.format, out)
        return 0
    values: dict[str, str] = {}
    for name, value in args.parameter or []:
        if name in values:
            raise ValueError(f"parameter {name!r} given twice")
        values[name] = value
    if os.path.exists(args.output_dir) and not os.path.isdir(args.output_dir):
        raise ValueError(f"-o/--output-dir {args.output_dir} exists and is not a folder; "
                         "give a new or existing folder")
    rerun.check_parameters(args.chapter, values)  # before anything is written
    try:
        os.makedirs(args.output_dir, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"-o/--output-dir {args.output_dir}: cannot create the folder "
                         f"({exc.strerror or exc})") from None

    def note(text: str) -> None:
        print(f"tbal rerun: note: {text}", file=sys.stderr)

    try:
        with _sigterm_interrupts():
            result = rerun.rerun(args.chapter, values, args.output_dir, html=not args.no_html,
                                 timeout_s=args.timeout_s, note=note)
    except RerunFailed as exc:
        reason = " ".join(exc.reason.split())
        print(f"tbal rerun: error: {args.chapter}: {reason}; {_left(exc.notebook, exc.kept)}",
              file=sys.stderr)
        return 1
    except RerunInterrupted as exc:
        print(f"tbal rerun: interrupted by {signal.Signals(exc.signum).name}; "
              f"{_left(exc.notebook, exc.kept)}", file=sys.stderr)
        return 128 + exc.signum
    emit(result.to_frame(), args.format, out)
    from ..booktools.glued import extrapolation_notes

    for note in extrapolation_notes(result.notebook):  # the reader's case beyond a model
        print(f"tbal rerun: note: extrapolated: {note}", file=sys.stderr)
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``rerun`` command.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The top-level parser's subparsers.
    """
    p = add_command(
        sub,
        "rerun",
        "execute a chapter with new parameter values; writes the notebook and an HTML page",
        "tbal rerun r1/s1_introduction -p reader_altitude_ft 8000 -o my_run\n"
        "tbal rerun r1/s1_introduction --list     # the chapter's parameters\n"
        "tbal rerun                               # the chapters",
        _cmd_rerun,
    )
    p.add_argument(
        "chapter", nargs="?",
        help="chapter name under book/ (r1/s1_introduction), its stem, or a notebook path; "
        "omit to list the chapters",
    )
    p.add_argument(
        "-p", "--parameter", nargs=2, action="append", metavar=("NAME", "VALUE"),
        help="set a parameter of the chapter's 'parameters' cell (repeatable)",
    )
    p.add_argument("-o", "--output-dir", default="rerun", help="folder for the outputs")
    p.add_argument("--list", action="store_true", help="list the chapter's parameters and exit")
    p.add_argument("--no-html", action="store_true", help="write only the executed notebook")
    p.add_argument("--timeout-s", type=float, default=600.0,
                   help="longest time per cell, s: a number in (0, 1e6] (1.5, 3e2); "
                   "counted in whole seconds, a fraction rounded up")
