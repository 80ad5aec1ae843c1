"""Progress bars for long sweeps, shown only to a person watching.

A bar is drawn (on standard error, by :mod:`tqdm`) only when standard error is
a terminal and the ``CI`` environment variable is unset or empty, so logs of
batch runs, notebooks executed by the book build and CI stay free of bar
output.  Anywhere else the returned object is a silent, disabled ``tqdm``
that still iterates and accepts ``update()`` calls, so calling code never
needs two paths::

    from tbal.booktools.progress import progress

    for volume in progress(volumes_ft3, desc="sizing"):
        ...

    with progress(total=n_runs, desc="Monte Carlo") as bar:
        for _ in range(n_runs):
            ...
            bar.update()
"""

from __future__ import annotations

import os
import sys
from typing import IO, Any, Iterable

from tqdm import tqdm

__all__ = ["enabled", "progress"]


def enabled(stream: IO[str] | None = None) -> bool:
    """Whether a progress bar should be drawn.

    Parameters
    ----------
    stream : file-like, optional
        The stream the bar would be written to; standard error by default.

    Returns
    -------
    bool
        True when ``stream`` is a terminal and the ``CI`` environment variable
        is unset or empty.
    """
    stream = sys.stderr if stream is None else stream
    if os.environ.get("CI", ""):
        return False
    isatty = getattr(stream, "isatty", None)
    try:
        return bool(isatty()) if callable(isatty) else False
    except (ValueError, OSError):  # closed or detached stream
        return False


def progress(
    iterable: Iterable[Any] | None = None,
    *,
    total: int | None = None,
    desc: str | None = None,
    unit: str = "it",
    stream: IO[str] | None = None,
) -> tqdm:
    """A ``tqdm`` bar that is drawn only when :func:`enabled` says so.

    Parameters
    ----------
    iterable : iterable, optional
        What to iterate over; omit it and call ``update()`` for a manual bar.
    total : int, optional
        Number of expected iterations (taken from ``len(iterable)`` if possible).
    desc : str, optional
        Label shown before the bar.
    unit : str
        Name of one iteration, e.g. ``"case"``.
    stream : file-like, optional
        Where the bar is written; standard error by default.

    Returns
    -------
    tqdm.tqdm
        An iterable, context-manager bar; disabled (silent) when not
        interactive or under CI.
    """
    stream = sys.stderr if stream is None else stream
    return tqdm(
        iterable,
        total=total,
        desc=desc,
        unit=unit,
        file=stream,
        disable=not enabled(stream),
        leave=False,
        dynamic_ncols=True,
    )
