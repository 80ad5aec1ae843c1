"""What the book does with each transcribed number: scored, used, cross-checked or shown only.

Every number of ``tbal/data/published`` (a *cell*, named by its provenance ``(report, table,
row, column)``) is counted under the first of these that holds it against a change:

``scored``
    the ``published`` value of a scorecard row (the baseline holds it);
``cross-checked``
    tied to other printed numbers by a relation inside the report (US against SI units, a
    sum, a repeated value, a text against a table; :mod:`.crosschecks`), which a 1 % change
    of it breaks;
``shown-only``
    quoted by the book but not computed with, or read without any row depending on it:
    declared, with the coverage item that shows it and the reason, in
    ``tbal/data/coverage/cells/shown_only.csv``;
``used``
    read while a scorecard row is computed (an input of a reproduction; the baseline holds
    the rows it moves);
``none``
    none of these (the tests require there are none).

The reads are recorded by :func:`tbal.published.recording`, each reproduction run alone
with every cache of tbal cleared first, so a number a cached case builder read for another
reproduction still counts for this one.  :func:`tbal.scorecard.cells` runs it on the
registered reproductions.
"""

from __future__ import annotations

import re
import sys
import time
from dataclasses import dataclass
from importlib import resources

import numpy as np
import pandas as pd

from .. import published
from . import comparison, coverage, crosschecks

__all__ = ["CLASSES", "SHOWN_ONLY_COLUMNS", "Reads", "clear_caches", "reads", "scored_cells",
           "shown_only", "classify", "counts"]

#: the classes of a cell, by precedence.
CLASSES: tuple[str, ...] = ("scored", "cross-checked", "shown-only", "used", "none")
#: the columns of ``tbal/data/coverage/cells/shown_only.csv``.
SHOWN_ONLY_COLUMNS: tuple[str, ...] = ("report", "table", "row", "column", "item", "reason")
_KEY = ["report", "table", "row", "column"]
#: the modules whose caches :func:`reads` keeps between reproductions (the files, as parsed).
_PARSED = ("tbal.published",)


@dataclass(frozen=True)
class Reads:
    """What one reproduction read and what it returned.

    Parameters
    ----------
    reproduction : str
        Its registry key (``module.function``).
    report, table : str
        The scorecard table it registers.
    cells : frozenset of tuple
        The cells it read.
    rows : tuple of Comparison
        The rows it returned.
    lazy : bool
        Whether its reads were tracked lazily (:func:`tbal.published.recording`).
    seconds : float
        How long it ran, from cold caches.
    """

    reproduction: str
    report: str
    table: str
    cells: frozenset
    rows: tuple
    lazy: bool = True
    seconds: float = 0.0


def clear_caches(keep: tuple[str, ...] = ()) -> None:
    """Clear every ``functools`` cache of the imported tbal modules (and of their classes).

    Parameters
    ----------
    keep : tuple of str, optional
        Modules whose caches are kept (by their full names).
    """
    for name, mod in list(sys.modules.items()):
        if not (name == "tbal" or name.startswith("tbal.")) or name in keep:
            continue
        for value in list(vars(mod).values()):
            targets = [value] + (list(vars(value).values()) if isinstance(value, type) else [])
            for target in targets:
                clear = getattr(target, "cache_clear", None)
                if callable(clear):
                    clear()


def reads(selection: list[str] | None = None) -> list[Reads]:
    """Run each registered reproduction alone, from cold caches, noting the cells it reads.

    Parameters
    ----------
    selection : list of str, optional
        Only these registry keys (default: every registered reproduction).

    Returns
    -------
    list of Reads
        In registry order.  The caches are cleared again at the end.

    Notes
    -----
    Each reproduction runs with its numbers tracked lazily (noted when computed with);
    one that fails so (code gathering the numbers into arrays of Python objects before a
    NumPy function) runs again with each number noted as it leaves its table.
    """
    out = []
    try:
        for key, (report, table, fn) in sorted(comparison.REGISTRY.items()):
            if selection is not None and key not in selection:
                continue
            out.append(_read(key, report, table, fn))
    finally:
        clear_caches()
    return out


def _read(key: str, report: str, table: str, fn) -> Reads:
    # lazily tracked numbers first (a number counts when computed with); code that gathers
    # them into arrays of Python objects before a NumPy function gets them as plain floats,
    # each noted as it leaves its table.  The parsed tables of tbal.published are kept: they
    # hold no tracked number (each is tracked as it is handed out) and no result of a model.
    for lazy in (True, False):
        clear_caches(keep=_PARSED)
        start = time.perf_counter()
        try:
            with published.recording(lazy=lazy) as seen:
                rows = tuple(fn())
                for row in rows:  # the scorecard reads both values of every row
                    float(row.published), float(row.computed)
            return Reads(key, report, table, frozenset(seen), rows, lazy,
                         time.perf_counter() - start)
        except TypeError:
            if not lazy:
                raise
    raise AssertionError("unreachable")


def _values() -> dict[tuple, float]:
    df = published.all_numbers()
    return {tuple(k): float(v) for k, v in zip(df[_KEY].to_numpy().tolist(), df["value"])}


def _words(text: str) -> set[str]:
    return set(re.findall(r"[a-z0-9]+", text.lower()))


def _names(cell: tuple, item: str) -> int:
    """How many words of a cell's row and column labels a row's item names."""
    return len(_words(f"{cell[2]} {cell[3]}") & _words(item))


def scored_cells(runs: list[Reads]) -> pd.DataFrame:
    """The cell each scorecard row scores: among the cells its reproduction read, the one
    whose value is the row's ``published`` (of the row's report, then of its table, then
    the one whose row and column labels the row's item names, where several are).

    Parameters
    ----------
    runs : list of Reads
        Output of :func:`reads`.

    Returns
    -------
    pandas.DataFrame
        Columns ``report, table, item`` (the row) and ``cell`` (a tuple, or None where no
        cell read holds the published value: a bound or a derived value).
    """
    values = _values()
    out = []
    for run in runs:
        for row in run.rows:
            target = float(row.published)
            hits = [c for c in run.cells
                    if np.isclose(values[c], target, rtol=1e-12, atol=0.0)]
            for narrow in (lambda c: c[0] == row.report, lambda c: c[1] == row.table):
                if len(hits) > 1 and any(narrow(c) for c in hits):
                    hits = [c for c in hits if narrow(c)]
            if len(hits) > 1:  # equal values in one table: the cell the item names
                named = [_names(c, row.item) for c in hits]
                hits = [c for c, n in zip(hits, named) if n == max(named)]
            out.append((row.report, row.table, row.item,
                        tuple(sorted(hits))[0] if len(hits) == 1 else None, len(hits)))
    return pd.DataFrame(out, columns=["report", "table", "item", "cell", "candidates"])


def shown_only() -> pd.DataFrame:
    """The cells declared shown only, each with the coverage item that shows it.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`SHOWN_ONLY_COLUMNS`.

    Raises
    ------
    ValueError
        For a cell that is not published or listed twice, an item that is not a coverage
        item of the same report, or a line without a reason.
    """
    path = resources.files("tbal") / "data" / "coverage" / "cells" / "shown_only.csv"
    with path.open("r", encoding="utf-8") as fh:
        frame = pd.read_csv(fh, dtype=str, keep_default_na=False)
    if tuple(frame.columns) != SHOWN_ONLY_COLUMNS:
        raise ValueError(f"shown_only.csv: columns must be {', '.join(SHOWN_ONLY_COLUMNS)}")
    known = set(published.cells())
    items = coverage.items()
    listed = set(zip(items["report"], items["item"]))
    dup = frame.duplicated(_KEY, keep=False)
    if dup.any():
        raise ValueError(f"shown_only.csv: {frame.loc[dup, _KEY].iloc[0].tolist()} is listed twice")
    for r in frame.itertuples():
        if (r.report, r.table, r.row, r.column) not in known:
            raise ValueError(f"shown_only.csv: no published number {r.report}/{r.table} "
                             f"row={r.row!r} column={r.column!r}")
        if (r.report, r.item) not in listed:
            raise ValueError(f"shown_only.csv: {r.report} {r.item!r} is not an item of the "
                             "coverage files")
        if not r.reason.strip():
            raise ValueError(f"shown_only.csv: {r.report}/{r.table} {r.row} {r.column} "
                             "has no reason")
    return frame


def classify(runs: list[Reads]) -> pd.DataFrame:
    """Every published cell with its class (:data:`CLASSES`).

    Parameters
    ----------
    runs : list of Reads
        Output of :func:`reads` for every registered reproduction.

    Returns
    -------
    pandas.DataFrame
        Columns ``report, table, row, column, value, class``, ``by`` (the scorecard rows
        it is the published value of, the relations that a 1 % change of it breaks, the
        coverage item that shows it, or the scorecard tables whose reproductions read it)
        and ``read`` (whether a reproduction reads it), in file order.
    """
    by: dict[str, dict[tuple, set[str]]] = {c: {} for c in CLASSES[:-1]}
    for r in scored_cells(runs).itertuples():
        if r.cell is not None:
            by["scored"].setdefault(r.cell, set()).add(f"{r.report} {r.table} {r.item}")
    for run in runs:
        for cell in run.cells:
            by["used"].setdefault(cell, set()).add(f"{run.report} {run.table}")
    for r in crosschecks.sensitivity().itertuples():
        if r.breaks:
            by["cross-checked"].setdefault((r.report, r.table, r.row, r.column),
                                           set()).add(r.relation)
    for r in shown_only().itertuples():
        by["shown-only"].setdefault((r.report, r.table, r.row, r.column), set()).add(r.item)
    df = published.all_numbers()
    out = df[_KEY + ["value"]].copy()
    classes, why = [], []
    for cell in map(tuple, df[_KEY].to_numpy().tolist()):
        name = next((c for c in CLASSES[:-1] if cell in by[c]), "none")
        classes.append(name)
        why.append("; ".join(sorted(by[name][cell])) if name != "none" else "")
    out["class"] = classes
    out["by"] = why
    out["read"] = [cell in by["used"] for cell in map(tuple, df[_KEY].to_numpy().tolist())]
    return out.reset_index(drop=True)


def counts(frame: pd.DataFrame) -> pd.DataFrame:
    """Cells per report and class, with totals.

    Parameters
    ----------
    frame : pandas.DataFrame
        Output of :func:`classify`.

    Returns
    -------
    pandas.DataFrame
        Index: the reports and ``"all"``; columns ``cells`` then one per class.
    """
    table = (frame.groupby(["report", "class"]).size().unstack(fill_value=0)
             .reindex(index=list(coverage.REPORTS), columns=list(CLASSES), fill_value=0))
    table.loc["all"] = table.sum()
    table.insert(0, "cells", table.sum(axis=1))
    table.index.name = "report"
    return table
