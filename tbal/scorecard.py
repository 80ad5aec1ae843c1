"""One registry of "published vs computed" comparisons across all reports.

A *reproduction* is a function registered with :func:`register` for one
(report, table); it returns :class:`Comparison` rows, each pairing a number
from :mod:`tbal.published` with the value a :mod:`tbal` computation gives
for the same case, and the relative tolerance it must meet.  The
reproductions live in :mod:`tbal.reproductions` (one module per chapter) and
are imported on first use.

Status of a row by its relative error: ``exact`` (≤ 0.5 %), ``close`` (≤ 2 %),
``fair`` (≤ 10 %), ``off`` (> 10 %, explained in the chapter).  Where the
published value is zero the absolute difference is used instead.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import asdict

import pandas as pd

from . import comparison
from .comparison import Comparison, register

__all__ = [
    "STATUS_LIMITS",
    "Comparison",
    "register",
    "registered",
    "scorecard",
    "check",
    "status_of",
    "summary",
]

#: upper bound of the relative error for each status, in order.
STATUS_LIMITS: tuple[tuple[str, float], ...] = (
    ("exact", 0.005),
    ("close", 0.02),
    ("fair", 0.10),
    ("off", float("inf")),
)


def _load_reproductions() -> None:
    from . import reproductions

    for mod in pkgutil.iter_modules(reproductions.__path__):
        importlib.import_module(f"{reproductions.__name__}.{mod.name}")


def registered() -> pd.DataFrame:
    """The registered reproductions (without running them).

    Returns
    -------
    pandas.DataFrame
        Columns ``report, table, reproduction``.
    """
    _load_reproductions()
    return pd.DataFrame(
        [(r, t, key) for key, (r, t, _) in sorted(comparison.REGISTRY.items())],
        columns=["report", "table", "reproduction"],
    )


def status_of(rel_error: float) -> str:
    """Status name for a relative error (see :data:`STATUS_LIMITS`).

    Parameters
    ----------
    rel_error : float
        Relative error, dimensionless.

    Returns
    -------
    str
        ``"exact"``, ``"close"``, ``"fair"`` or ``"off"``.
    """
    for name, limit in STATUS_LIMITS:
        if rel_error <= limit:
            return name
    return "off"


def _rows(report: str | None, table: str | None) -> list[Comparison]:
    _load_reproductions()
    rows: list[Comparison] = []
    for r, t, fn in comparison.REGISTRY.values():
        if (report is None or r == report) and (table is None or t == table):
            for row in fn():
                if not isinstance(row, Comparison):
                    raise TypeError(f"{fn.__qualname__} returned {type(row).__name__}")
                rows.append(row)
    return rows


def scorecard(report: str | None = None, table: str | None = None) -> pd.DataFrame:
    """Run the registered reproductions and tabulate them.

    Parameters
    ----------
    report : str, optional
        Only this report.
    table : str, optional
        Only this table.

    Returns
    -------
    pandas.DataFrame
        The :class:`Comparison` fields plus ``rel_error``, ``status`` and
        ``within`` (whether the row meets its tolerance).

    Raises
    ------
    ValueError
        If nothing is registered for the selection.
    """
    rows = _rows(report, table)
    if not rows:
        raise ValueError(f"no reproductions registered for report={report!r} table={table!r}")
    df = pd.DataFrame([asdict(r) for r in rows])
    df["rel_error"] = [r.rel_error for r in rows]
    df["status"] = [status_of(e) for e in df["rel_error"]]
    df["within"] = df["rel_error"] <= df["tolerance"]
    return df


def summary(card: pd.DataFrame) -> pd.DataFrame:
    """Counts of rows per status and report.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`scorecard`.

    Returns
    -------
    pandas.DataFrame
        Index report, one column per status, plus ``total``.
    """
    order = [name for name, _ in STATUS_LIMITS]
    counts = pd.crosstab(card["report"], card["status"]).reindex(columns=order, fill_value=0)
    counts["total"] = counts.sum(axis=1)
    return counts


def check(report: str | None = None, table: str | None = None) -> pd.DataFrame:
    """Raise if any registered row of the selection leaves its tolerance.

    Parameters
    ----------
    report : str, optional
        Only this report.
    table : str, optional
        Only this table.

    Returns
    -------
    pandas.DataFrame
        The scorecard of the selection, when every row is within tolerance.

    Raises
    ------
    AssertionError
        Listing every row outside its tolerance.
    """
    card = scorecard(report, table)
    bad = card[~card["within"]]
    if not bad.empty:
        lines = [
            f"{r.report} {r.table} {r.item}: published {r.published:g}, computed "
            f"{r.computed:g} {r.unit} (error {100 * r.rel_error:.2f} % > {100 * r.tolerance:g} %)"
            for r in bad.itertuples()
        ]
        raise AssertionError(
            f"{len(bad)} of {len(card)} rows outside tolerance:\n" + "\n".join(lines)
        )
    return card
