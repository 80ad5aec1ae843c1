"""Every transcribed number is held by a check: scored, cross-checked, shown only, or used.

:func:`tbal.scorecard.cell_audit` runs each reproduction alone, from cold caches, with the
published numbers tracked (:func:`tbal.published.recording`), and classifies every number of
``tbal/data/published`` (:mod:`tbal.audit.cells`).  The tests require that

* no number is none of the classes (a new transcription must be scored, used, tied to
  other numbers by a relation of its report, or declared shown only, with its reason, on
  the coverage page);
* every relation of ``tbal/data/crosschecks.csv`` holds within the printed rounding;
* a 1 % change of a *used* number moves a scorecard row off its baseline, so it fails
  ``make test``: a seeded sample across the four reports, and every number of one small
  table, each changed alone (a scored number fails the baseline's published-value check
  the same way).
"""

from __future__ import annotations

import random
from contextlib import contextmanager

import pytest

from tbal import published, scorecard
from tbal.audit import cells, crosschecks

STEP = 1.01
#: a sample of this many used numbers per report, and every number of one small table.
PER_REPORT = 6
SMALL_TABLE = ("R1", "wind")
SEED = 20240


@pytest.fixture(scope="module")
def classified():
    """The reads and the classes (computed once per source of tbal where ``$TBAL_CACHE`` is
    set: ``make test`` classifies the numbers in the scorecard page under nbval)."""
    return scorecard.cell_audit()


def test_every_number_has_a_class(classified):
    _, frame = classified
    none = frame[frame["class"] == "none"]
    listing = "\n".join(f"{r.report} {r.table} {r.row} {r.column} = {r.value:g}"
                        for r in none.itertuples())
    assert none.empty, (f"{len(none)} transcribed numbers are neither scored, used, "
                        f"cross-checked nor declared shown only "
                        f"(tbal/data/coverage/cells/shown_only.csv):\n{listing}")


def test_declared_shown_only_numbers_are_not_scored(classified):
    _, frame = classified
    scored = set(map(tuple, frame.loc[frame["class"] == "scored",
                                      ["report", "table", "row", "column"]].to_numpy().tolist()))
    declared = set(map(tuple, cells.shown_only()[["report", "table", "row", "column"]]
                       .to_numpy().tolist()))
    assert not scored & declared, f"scored numbers declared shown only: {sorted(scored & declared)}"


def test_every_relation_holds():
    result = crosschecks.check()
    bad = result[~result["holds"]]
    assert bad.empty, "relations that do not hold:\n" + bad.to_string()


@contextmanager
def _changed(cell: tuple, factor: float):
    """The published numbers with one changed by ``factor``, every cache cleared."""
    original = published._load
    frame = original().copy()
    mask = ((frame["report"] == cell[0]) & (frame["table"] == cell[1])
            & (frame["row"] == cell[2]) & (frame["column"] == cell[3]))
    assert mask.sum() == 1
    frame.loc[mask, "value"] = frame.loc[mask, "value"] * factor
    published._load = lambda: frame
    cells.clear_caches()
    try:
        yield
    finally:
        published._load = original
        cells.clear_caches()


def _sample(frame) -> list[tuple]:
    rng = random.Random(SEED)
    keys = ["report", "table", "row", "column"]
    used = frame[(frame["class"] == "used") & (frame["value"] != 0)]
    picked = []
    for report in ("R1", "R2", "R3", "R4"):
        pool = sorted(map(tuple, used.loc[used["report"] == report, keys].to_numpy().tolist()))
        picked += rng.sample(pool, min(PER_REPORT, len(pool)))
    small = frame[(frame["report"] == SMALL_TABLE[0]) & (frame["table"] == SMALL_TABLE[1])
                  & (frame["value"] != 0) & frame["class"].isin(["used", "scored"])]
    return picked + [c for c in map(tuple, small[keys].to_numpy().tolist()) if c not in picked]


def test_a_one_percent_change_of_a_used_number_moves_a_row(classified):
    runs, frame = classified
    readers: dict[tuple, set[tuple[str, str]]] = {}
    cost: dict[tuple[str, str], float] = {}
    for run in runs:
        key = (run.report, run.table)
        cost[key] = cost.get(key, 0.0) + run.seconds
        for cell in run.cells:
            readers.setdefault(cell, set()).add(key)
    small = frame[(frame["report"] == SMALL_TABLE[0]) & (frame["table"] == SMALL_TABLE[1])]
    assert len(small) and set(small["class"]) <= {"used", "scored"}, (
        f"{SMALL_TABLE}: choose a table whose numbers are all scored or used")
    unmoved = []
    for cell in _sample(frame):
        moved = False
        with _changed(cell, STEP):
            for report, table in sorted(readers[cell], key=lambda k: (cost[k], k)):  # cheapest first
                try:
                    bad = scorecard.regressions(scorecard.scorecard(report, table), report, table)
                except (ValueError, KeyError, ZeroDivisionError):
                    moved = True  # the page raises: the check fails as surely
                else:
                    moved = not bad.empty
                if moved:
                    break
        if not moved:
            unmoved.append(cell)
    assert not unmoved, f"a 1 % change of these used numbers moves no row: {unmoved}"
