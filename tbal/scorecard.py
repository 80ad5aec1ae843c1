"""One registry of "published vs computed" comparisons across all reports.

A *reproduction* is a function registered with :func:`register` for one
(report, table); it returns :class:`Comparison` rows, each pairing a number
from :mod:`tbal.published` with the value a :mod:`tbal` computation gives
for the same case.  The reproductions live in :mod:`tbal.chapters` (the ``rows``
part of each chapter family) and are imported on first use.

Two promises, kept apart
------------------------
*Agreement with the report.*  Each row carries the agreement the book asserts
for it (``tolerance``, from the printed precision of the published value or a
stated model limit), says what it proves (``basis``) and names the model it tests
(``model``, one of :data:`MODELS`; a registered reproduction gives a default,
:func:`register`).  Headlines count ``independent`` and ``held-out`` rows
(:data:`HEADLINE_BASES`), per report (:func:`summary`) and per model
(:func:`headline_by_model`).  Status by relative error: ``exact`` (≤ 0.5 %),
``close`` (≤ 2 %), ``fair`` (≤ 10 %), ``off`` (> 10 %, explained in the chapter).
Rows outside their asserted agreement are listed (:func:`outside_agreement`), never
hidden.

*Protection against drift.*  A committed baseline, one file per report
(``tbal/data/baseline/R1.csv`` ..), holds every row's published and computed
value at full precision.  :func:`check` fails when a computed value leaves its
baseline by more than the row's ``baseline_rtol`` (1e-6 unless the row says why),
when a row appears or disappears, or when a row's status or agreement gets
worse.  :func:`write_baseline` (``tbal scorecard --update-baseline``) rewrites
it, so every changed number is a reviewed diff.

What a row proves
-----------------
A row's basis follows from what its computed value depends on:

* ``arithmetic`` — the computed value is an input read back (a constant of the
  report's own tables, the case's own volume), or a relation the reports state
  applied to numbers they print: a closed-form formula with printed constants (R1's
  Table XV constants times powers of the volume, its wind fit, R2's eq. 8, R1's induced-drag rule),
  a ratio, a sum, an interpolation in a report's own table or column, the frustum
  slicing R2 describes applied to its printed hull.  Only the report's own relation
  stands between the printed numbers and the row; no ``tbal`` model of the physics
  enters.
* ``independent`` — a ``tbal`` model (one of :data:`MODELS`) computes the value from
  printed inputs only; none of them was fitted to, read from or assumed for the
  compared number.
* ``held-out`` — the value also depends on an input ``tbal`` infers from the reports
  (a lost equation, a fitted constant, a chosen program setting; a declared
  :class:`tbal.audit.calibrations.Calibration`), and the fold it was inferred on
  leaves out every row of the predicted quantity's *case*: the same balloon, system,
  tether, planform, structure, run or printout, and every case at the same operating
  point (the same trims, the same air).  Two Table XII balloons of one shape at one
  altitude fly the same trims, so a fit to one is the other's printed load rescaled:
  the fold must leave both out.  Only then is the agreement a prediction.
* ``calibrated`` — the value depends on such an input and no fold leaves its case
  out: the input was fitted to the row's own table at its own case or operating
  point, or it is an assumption the reports do not print (nothing shows it was made
  without the row), or it is an erratum whose evidence is the very rows it then
  reproduces (declared with :func:`tbal.audit.calibrations.from_erratum`).  The row
  names the calibration; its agreement shows consistency, not prediction.

A row that depends on several inputs takes the weakest basis among them and names
the input that sets it.  An explanation states one row's cause; a cause shared by
several rows (a printout's rounding, one fitted curve's scatter) is declared once as
a ``group``, and every row that carries the same explanation names that group.

"""

from __future__ import annotations

import dataclasses
import importlib
import importlib.util
from dataclasses import asdict
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Iterable

import numpy as np
import pandas as pd

from .audit import comparison
from .audit.comparison import BASELINE_RTOL, BASES, HEADLINE_BASES, MODELS, Comparison, register

__all__ = [
    "STATUS_LIMITS",
    "BASES",
    "HEADLINE_BASES",
    "MODELS",
    "BASELINE_RTOL",
    "Comparison",
    "register",
    "registered",
    "scorecard",
    "check",
    "status_of",
    "summary",
    "headline",
    "headline_by_model",
    "outside_agreement",
    "baseline",
    "baseline_path",
    "regressions",
    "write_baseline",
    "calibrations",
    "cells",
    "cell_audit",
]

#: upper bound of the relative error for each status, in order.
STATUS_LIMITS: tuple[tuple[str, float], ...] = (
    ("exact", 0.005),
    ("close", 0.02),
    ("fair", 0.10),
    ("off", float("inf")),
)
_KEY = ["report", "table", "item"]
#: the columns of a scorecard frame that :func:`check` compares with the baseline.
_CARD_COLUMNS = ("report", "table", "item", "published", "computed", "status", "within")
_RANK = {name: k for k, (name, _) in enumerate(STATUS_LIMITS)}


def _load_reproductions() -> None:
    """Import every family's rows (registering them) and its calibrations part, if it has one
    (declaring them, whether or not its rows import it)."""
    from . import chapters

    for family in chapters.FAMILIES:
        importlib.import_module(f"{chapters.__name__}.{family}.rows")
        part = f"{chapters.__name__}.{family}.calibrations"
        if importlib.util.find_spec(part) is not None:
            importlib.import_module(part)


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
    for key, (r, t, fn) in comparison.REGISTRY.items():
        if (report is None or r == report) and (table is None or t == table):
            default = comparison.MODEL_DEFAULTS.get(key, "")
            for row in fn():
                if not isinstance(row, Comparison):
                    raise TypeError(f"{fn.__qualname__} returned {type(row).__name__}")
                if not row.model:
                    if not default:
                        raise ValueError(f"{r} {t} {row.item!r}: the row names no model and "
                                         f"{key} registers none")
                    row = dataclasses.replace(row, model=default)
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
        ``within`` (whether the row meets its asserted agreement).

    Raises
    ------
    ValueError
        If nothing is registered for the selection, or two rows share a
        (report, table, item) key.
    """
    rows = _rows(report, table)
    if not rows:
        raise ValueError(f"no reproductions registered for report={report!r} table={table!r}")
    df = pd.DataFrame([asdict(r) for r in rows])
    dup = df.duplicated(_KEY, keep=False)
    if dup.any():
        raise ValueError(f"scorecard rows share a key: {df.loc[dup, _KEY].iloc[0].tolist()}")
    df["rel_error"] = [r.rel_error for r in rows]
    df["status"] = [status_of(e) for e in df["rel_error"]]
    df["within"] = df["rel_error"] <= df["tolerance"]
    return df


def summary(card: pd.DataFrame, bases: Iterable[str] | None = HEADLINE_BASES) -> pd.DataFrame:
    """Counts of rows per status and report.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`scorecard`.
    bases : iterable of str or None, optional
        Count only rows of these bases (default: the headline's, independent and
        held-out); ``None`` counts every row.

    Returns
    -------
    pandas.DataFrame
        Index report, one column per status, plus ``total``.
    """
    order = [name for name, _ in STATUS_LIMITS]
    if bases is not None:
        card = card[card["basis"].isin(list(bases))]
    counts = pd.crosstab(card["report"], card["status"]).reindex(columns=order, fill_value=0)
    counts["total"] = counts.sum(axis=1)
    return counts


def headline(card: pd.DataFrame) -> pd.DataFrame:
    """Rows per basis and status, with the share within 2 % of each basis.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`scorecard`.

    Returns
    -------
    pandas.DataFrame
        Index basis (in :data:`BASES` order, only those present), one column per
        status, ``total``, ``within 2 %`` (share, %) and ``outside agreement``.
    """
    order = [name for name, _ in STATUS_LIMITS]
    counts = pd.crosstab(card["basis"], card["status"]).reindex(columns=order, fill_value=0)
    counts = counts.reindex([b for b in BASES if b in counts.index])
    counts["total"] = counts.sum(axis=1)
    counts["within 2 %"] = 100 * (counts["exact"] + counts["close"]) / counts["total"]
    counts["outside agreement"] = (~card["within"]).groupby(card["basis"]).sum().reindex(
        counts.index).astype(int)
    return counts


def headline_by_model(card: pd.DataFrame) -> pd.DataFrame:
    """The headline per model: the independent and held-out rows of each model, with their shares.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`scorecard`.

    Returns
    -------
    pandas.DataFrame
        Index ``model`` (the models of :data:`MODELS` that have rows, in that order, then
        ``all models``); columns ``predictions`` (independent and held-out rows),
        ``independent``, ``held-out``, ``within 2 %`` and ``within agreement`` (shares of
        the predictions exact or close, and within their asserted agreement, %; NaN
        without predictions), ``outside agreement`` (predictions outside it) and the
        ``calibrated`` and ``arithmetic`` rows counted apart.
    """
    models = [m for m in MODELS if (card["model"] == m).any()]
    head = card[card["basis"].isin(HEADLINE_BASES)]
    close = head["status"].isin(["exact", "close"])
    within = head["within"].astype(bool)

    def line(sel: pd.Series, hsel: pd.Series) -> dict[str, float]:
        n = int(hsel.sum())
        return {"predictions": n,
                "independent": int((hsel & (head["basis"] == "independent")).sum()),
                "held-out": int((hsel & (head["basis"] == "held-out")).sum()),
                "within 2 %": 100.0 * float(close[hsel].mean()) if n else float("nan"),
                "within agreement": 100.0 * float(within[hsel].mean()) if n else float("nan"),
                "outside agreement": int((~within[hsel]).sum()),
                "calibrated": int((sel & (card["basis"] == "calibrated")).sum()),
                "arithmetic": int((sel & (card["basis"] == "arithmetic")).sum())}

    lines = {m: line(card["model"] == m, head["model"] == m) for m in models}
    lines["all models"] = line(card["model"].notna(), head["model"].notna())
    out = pd.DataFrame.from_dict(lines, orient="index")
    return out.rename_axis(index="model")


def outside_agreement(card: pd.DataFrame) -> pd.DataFrame:
    """The rows whose error exceeds the agreement the book asserts for them.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`scorecard`.

    Returns
    -------
    pandas.DataFrame
        Those rows of ``card``.
    """
    return card[~card["within"]]


def baseline_path(report: str) -> Path:
    """Where the committed baseline of one report lives (``tbal/data/baseline/R1.csv``).

    Parameters
    ----------
    report : str
        Report id.

    Returns
    -------
    pathlib.Path
    """
    return Path(str(resources.files("tbal") / "data" / "baseline")) / f"{report}.csv"


_BASE_COLUMNS = [*_KEY, "published", "computed", "status", "within"]


@lru_cache(maxsize=1)
def _baseline_frame(path: str, mtime: float) -> pd.DataFrame:
    del mtime  # part of the cache key only
    return pd.read_csv(path, dtype={"report": str, "table": str, "item": str, "status": str},
                       keep_default_na=False)


def baseline(report: str | None = None) -> pd.DataFrame:
    """The committed baseline: every row's key, published and computed value, status.

    Parameters
    ----------
    report : str, optional
        Only this report (default: every report with a baseline file).

    Returns
    -------
    pandas.DataFrame
        Columns ``report, table, item, published, computed, status, within``
        (empty where no baseline has been written).
    """
    folder = baseline_path("R1").parent
    paths = [baseline_path(report)] if report is not None else sorted(folder.glob("*.csv"))
    frames = [_baseline_frame(str(p), p.stat().st_mtime) for p in paths if p.exists()]
    if not frames:
        return pd.DataFrame(columns=_BASE_COLUMNS)
    return pd.concat(frames, ignore_index=True)


def write_baseline(report: str | None = None, folder: str | Path | None = None) -> list[Path]:
    """Rewrite the baseline from the scorecard (``tbal scorecard --update-baseline``).

    Parameters
    ----------
    report : str, optional
        Only this report's file (default: every report).
    folder : str or Path, optional
        Where to write (default: the package's ``data/baseline``).

    Returns
    -------
    list of pathlib.Path
        The files written, one per report.
    """
    card = scorecard(report)
    out_dir = Path(folder) if folder is not None else baseline_path("R1").parent
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for rep, part in card.groupby("report", sort=True):
        path = out_dir / f"{rep}.csv"
        part[_BASE_COLUMNS].sort_values(_KEY).to_csv(path, index=False, float_format="%.17g",
                                                    lineterminator="\n")
        written.append(path)
    _baseline_frame.cache_clear()
    return written


def _selected(frame: pd.DataFrame, report: str | None, table: str | None) -> pd.DataFrame:
    keep = np.ones(len(frame), dtype=bool)
    if report is not None:
        keep &= (frame["report"] == report).to_numpy()
    if table is not None:
        keep &= (frame["table"] == table).to_numpy()
    return frame[keep]


def _moved(new: float, old: float, rtol: float) -> bool:
    if np.isnan(new) and np.isnan(old):
        return False
    if not (np.isfinite(new) and np.isfinite(old)):
        return new != old
    return abs(new - old) > rtol * max(abs(old), 1e-300) if old != 0 else abs(new) > rtol


def regressions(card: pd.DataFrame, report: str | None = None, table: str | None = None,
                base: pd.DataFrame | None = None) -> pd.DataFrame:
    """Where a scorecard leaves its committed baseline.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`scorecard` for the selection.
    report, table : str, optional
        The selection ``card`` covers (rows of the baseline outside it are ignored).
    base : pandas.DataFrame, optional
        The baseline (default: :func:`baseline`).

    Returns
    -------
    pandas.DataFrame
        One line per problem: ``report, table, item, problem`` (empty when the
        scorecard matches its baseline).
    """
    base = _selected(baseline(report) if base is None else base, report, table)
    old = {tuple(k): r for k, r in zip(base[_KEY].to_numpy().tolist(), base.itertuples())}
    problems: list[tuple[str, str, str, str]] = []
    seen = set()
    for r in card.itertuples():
        key = (r.report, r.table, r.item)
        seen.add(key)
        b = old.get(key)
        if b is None:
            problems.append((*key, "new row, not in the baseline"))
            continue
        rtol = float(getattr(r, "baseline_rtol", BASELINE_RTOL))
        if _moved(float(r.computed), float(b.computed), rtol):
            problems.append((*key, f"computed {float(r.computed):.10g} left its baseline "
                                   f"{float(b.computed):.10g} (relative tolerance {rtol:g})"))
        if _moved(float(r.published), float(b.published), BASELINE_RTOL):
            problems.append((*key, f"published value changed from {float(b.published):.10g} "
                                   f"to {float(r.published):.10g}"))
        if _RANK[r.status] > _RANK.get(b.status, len(_RANK)):
            problems.append((*key, f"status worsened from {b.status} to {r.status}"))
        if str(b.within) == "True" and not r.within:
            problems.append((*key, "left its asserted agreement"))
    for key in old:
        if key not in seen:
            problems.append((*key, "row vanished (in the baseline, not computed)"))
    return pd.DataFrame(problems, columns=[*_KEY, "problem"])


def check(report: str | None = None, table: str | None = None,
          card: pd.DataFrame | None = None) -> pd.DataFrame:
    """Raise if the selection's scorecard leaves its committed baseline.

    Parameters
    ----------
    report : str, optional
        Only this report.
    table : str, optional
        Only this table.
    card : pandas.DataFrame, optional
        The selection's scorecard as already computed (:func:`scorecard` of the same
        ``report`` and ``table``), checked as it is; by default it is computed here.

    Returns
    -------
    pandas.DataFrame
        The scorecard of the selection, when it matches its baseline.

    Raises
    ------
    AssertionError
        Listing every row that moved, appeared, vanished or got worse.
    ValueError
        If ``card`` is not a scorecard frame.
    """
    if card is None:
        card = scorecard(report, table)
    elif not isinstance(card, pd.DataFrame) or not set(_CARD_COLUMNS) <= set(card.columns):
        raise ValueError(f"card must be a scorecard frame (tbal.scorecard.scorecard) with "
                         f"columns {', '.join(_CARD_COLUMNS)}, got {type(card).__name__}")
    bad = regressions(card, report, table)
    if not bad.empty:
        lines = [f"{r.report} {r.table} {r.item}: {r.problem}" for r in bad.itertuples()]
        raise AssertionError(
            f"{len(bad)} scorecard problems against the baseline "
            f"(`tbal scorecard --update-baseline` records a reviewed change):\n" + "\n".join(lines)
        )
    return card


def calibrations() -> pd.DataFrame:
    """Every input tbal infers from the reports, with the rows that test it.

    Returns
    -------
    pandas.DataFrame
        The :class:`tbal.audit.calibrations.Calibration` fields plus ``rows`` (scorecard rows
        that depend on it), ``held_out_rows`` and ``held_out_max_error_pct`` (largest
        relative error of its held-out rows, NaN where none).
    """
    from .audit.calibrations import declared

    _load_reproductions()
    table = declared()
    card = scorecard()
    dep = card[card["basis"].isin(["held-out", "calibrated"])]
    held = dep[dep["basis"] == "held-out"]
    table["rows"] = [int((dep["calibration"] == n).sum()) for n in table["name"]]
    table["held_out_rows"] = [int((held["calibration"] == n).sum()) for n in table["name"]]
    table["held_out_max_error_pct"] = [
        float(100 * held.loc[held["calibration"] == n, "rel_error"].max()) if (held["calibration"] == n).any()
        else float("nan") for n in table["name"]
    ]
    return table


def cells() -> pd.DataFrame:
    """Every transcribed number with what the book does with it (:mod:`tbal.audit.cells`).

    The classes of :func:`cell_audit`.

    Returns
    -------
    pandas.DataFrame
        :func:`tbal.audit.cells.classify`: one line per published number, with its class
        (``scored``, ``cross-checked``, ``shown-only``, ``used`` or ``none``).
    """
    return _cell_audit()[1].copy()


def cell_audit() -> tuple[list, pd.DataFrame]:
    """What each registered reproduction reads, and the class of every transcribed number.

    Runs each registered reproduction alone, from cold caches, noting the published numbers
    it reads (:func:`tbal.audit.cells.reads`; several seconds, and every cache of tbal is
    cleared), then classifies them (:func:`tbal.audit.cells.classify`).  The result is kept
    until the caches are cleared and, where ``$TBAL_CACHE`` is set, in a file keyed by the
    hash of tbal's source (:mod:`tbal.audit.stored`), which later processes read instead.

    Returns
    -------
    reads : list of tbal.audit.cells.Reads
        One per registered reproduction, in registry order.
    classes : pandas.DataFrame
        As :func:`cells`.
    """
    runs, frame = _cell_audit()
    return list(runs), frame.copy()


def _audit_cells() -> tuple[tuple, pd.DataFrame]:
    from .audit import cells as audit_cells

    runs = tuple(audit_cells.reads())
    return runs, audit_cells.classify(list(runs))


@lru_cache(maxsize=1)
def _cell_audit() -> tuple[tuple, pd.DataFrame]:
    from .audit import stored

    _load_reproductions()
    return stored.stored("cell-audit", _audit_cells)
