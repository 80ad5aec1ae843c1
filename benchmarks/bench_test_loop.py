"""The development loop: ``make test`` and each of its parts, with the venv in place.

Each benchmark runs one Makefile target in the repository, as a developer does:

* ``bench_make_test`` — the whole ``make test`` (the baseline of the others);
* ``bench_notebooks`` — ``make notebooks``: every chapter executed by nbval on both cores,
  its executions kept for the book;
* ``bench_book_from_nbval`` — ``make book`` right after: the chapters come from nbval's
  executions, so the build only renders;
* ``bench_unit`` — ``make unit``: the unit tests on both cores;
* ``bench_browser`` — ``make browser``: the headless-Chromium check of every page.

``make test`` runs the unit and browser tests side by side, so its time is less than the
sum of the parts.  These runs write ``_build/`` as ``make test`` does.  ``make test`` and
``make notebooks`` start without the results kept in ``_build/cache`` (``$TBAL_CACHE``,
:mod:`tbal.audit.stored`), as after a change to tbal: the scorecard page then classifies
the transcribed numbers again, and the unit tests timed after it read that result, as they
do in ``make test``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SLOW = True
REPEAT = 1
BASELINES = {name: "bench_make_test" for name in
             ("bench_notebooks", "bench_book_from_nbval", "bench_unit", "bench_browser")}


def _make(target: str, fresh: bool = False) -> None:
    if fresh:  # as after a change to tbal: nothing kept from an earlier run
        shutil.rmtree(ROOT / "_build" / "cache", ignore_errors=True)
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    proc = subprocess.run(["make", target], cwd=ROOT, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-15:])
        raise RuntimeError(f"make {target} failed:\n{tail}")


def bench_make_test() -> None:
    """The whole ``make test``."""
    _make("test", fresh=True)


def bench_notebooks() -> None:
    """Every chapter through nbval (``make notebooks``)."""
    _make("notebooks", fresh=True)


def bench_book_from_nbval() -> None:
    """The book rendered from nbval's executions (``make book`` after ``make notebooks``)."""
    _make("book")


def bench_unit() -> None:
    """The unit tests (``make unit``)."""
    _make("unit")


def bench_browser() -> None:
    """The browser test of every page (``make browser``)."""
    _make("browser")
