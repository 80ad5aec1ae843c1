"""The ``tbal`` entry point: the argument parser of every command family, and :func:`main`.

Building the parser imports only :mod:`argparse` and the command modules,
which import numpy, pandas and the physics when a command runs, so
``tbal --help`` is fast.
"""

from __future__ import annotations

import argparse
import sys
from typing import IO, Sequence

from . import data, design, dynamics, rerun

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
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")
    data.add_atmosphere(sub)
    design.add_commands(sub)
    dynamics.add_commands(sub)
    data.add_scorecard(sub)
    rerun.add_commands(sub)
    data.add_cases(sub)
    return parser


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
