"""The caps every sweeping command shares: ``--max-points`` and the memory budget.

A command that sweeps (``atmosphere`` over altitudes, ``size`` over altitudes
× payloads, ``cable`` over its steps, ``stability`` over winds) declares
``--max-points`` with :func:`add_max_points` and, before any work, counts
its design points as the product of its axes and checks them with
:func:`check_sweep` (which uses :func:`tbal.cli.options.check_points`, the one
check and message).  A command whose output grows with its points also
checks the memory the request needs against :func:`memory_budget` with
:func:`check_memory`, whatever ``--max-points`` allows.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Sequence

from .options import MAX_POINTS, check_flag, check_points

__all__ = ["MEMORY_BUDGET_BYTES", "add_max_points", "check_memory", "check_sweep",
           "max_points", "memory_budget", "sweep_points"]

#: the most memory one command's output may need, bytes (2 GiB); less when the machine has
#: less: :func:`memory_budget` takes half of the memory available.
MEMORY_BUDGET_BYTES: int = 2 * 1024**3


def add_max_points(parser: argparse.ArgumentParser, what: str) -> None:
    """Add ``--max-points N`` to a sweeping command.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    what : str
        What a point is for this command, for the help (``"altitudes"``).
    """
    parser.add_argument(
        "--max-points", type=int, default=MAX_POINTS, metavar="N",
        help=f"largest number of {what} the command computes, checked before any work; "
             "raise it deliberately for a larger sweep",
    )


def max_points(args: argparse.Namespace) -> int:
    """The validated ``--max-points`` of a command line.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with ``max_points``.

    Returns
    -------
    int

    Raises
    ------
    ValueError
        ``--max-points must lie in [1, inf); got 0`` for a cap below 1.
    """
    return int(check_flag(args.max_points, "--max-points", 1))


def sweep_points(axes: Sequence[tuple[str, int]]) -> tuple[int, str]:
    """The number of design points of a sweep and the inputs that ask for them.

    Parameters
    ----------
    axes : sequence of (str, int)
        Each axis as (flag, number of values).

    Returns
    -------
    (int, str)
        The product of the counts, and e.g. ``"--altitude-ft 1000 values × --payload-lb
        2 values"``.
    """
    n = math.prod(int(k) for _, k in axes)
    what = " × ".join(f"{flag} {k:,} value{'s' if k != 1 else ''}" for flag, k in axes)
    return n, what


def check_sweep(args: argparse.Namespace, axes: Sequence[tuple[str, int]],
                noun: str = "design points") -> int:
    """Check a sweep's design points (the product of its axes) against ``--max-points``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with ``max_points``.
    axes : sequence of (str, int)
        Each axis as (flag, number of values).
    noun : str
        What a point is, in the message.

    Returns
    -------
    int
        The number of points.

    Raises
    ------
    ValueError
        When they exceed the cap, saying how to go past it (:func:`check_points`).
    """
    n, what = sweep_points(axes)
    return check_points(n, what, max_points(args), noun=noun)


def _available_bytes(meminfo: Path = Path("/proc/meminfo")) -> float:
    try:
        for line in meminfo.read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return float(line.split()[1]) * 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return math.inf


def memory_budget() -> float:
    """The memory one command's output may use, bytes.

    Returns
    -------
    float
        :data:`MEMORY_BUDGET_BYTES`, or half of the memory the system reports
        available (``MemAvailable`` of ``/proc/meminfo``) when that is less.
    """
    return min(float(MEMORY_BUDGET_BYTES), 0.5 * _available_bytes())


def check_memory(n: float, bytes_per_point: float, what: str, advice: str,
                 budget: float | None = None) -> float:
    """Refuse a request whose estimated memory exceeds the budget, before allocating it.

    Parameters
    ----------
    n : float
        Number of points asked for (not allocated).
    bytes_per_point : float
        Memory one point needs, bytes (measured, with a margin).
    what : str
        Which inputs ask for the points, for the message.
    advice : str
        How to ask for less, for the message.
    budget : float, optional
        Bytes allowed; :func:`memory_budget` by default.

    Returns
    -------
    float
        The estimated bytes.

    Raises
    ------
    ValueError
        ``... need about 200 GB of memory, over the 2.1 GB budget; ...``.
    """
    budget = memory_budget() if budget is None else float(budget)
    need = float(n) * float(bytes_per_point)
    if not need <= budget:
        raise ValueError(
            f"{n:,.0f} points ({what}) need about {_gb(need)} of memory "
            f"({bytes_per_point:,.0f} bytes each), over the {_gb(budget)} budget; {advice}")
    return need


def _gb(b: float) -> str:
    if not math.isfinite(b):
        return "unbounded"
    return f"{b / 1e9:,.4g} GB" if b >= 1e9 else f"{b / 1e6:,.4g} MB"
