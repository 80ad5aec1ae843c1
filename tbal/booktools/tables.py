"""Table helpers shared by the book's chapters: one way to show published next to computed.

Every chapter shows its scorecard rows, the rows that are fair or off grouped by their
explanation, and side-by-side blocks of published and computed values.  These helpers
build those pandas tables (as ``Styler`` objects with a fixed uuid, so the rendered
HTML is reproducible); chapters call them and never define their own.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import pandas as pd

__all__ = ["PAD", "styled", "card_view", "gap_rows", "gap_summary"]

#: cell padding for tables in the rendered book.
PAD: list[dict[str, str]] = [{"selector": "td, th", "props": "padding: 0.15em 0.6em;"}]


def styled(frame: pd.DataFrame, uuid: str, fmt: str | Mapping[str, str] | None = None,
           hide_index: bool = False, na_rep: str = "–") -> "pd.io.formats.style.Styler":
    """A DataFrame styled for the book: padded cells, optional number format, fixed uuid.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table.
    uuid : str
        Fixed HTML id of the table (keeps the rendered page reproducible).
    fmt : str or mapping, optional
        ``Styler.format`` spec for every cell or per column, e.g. ``"{:,.1f}"``.
    hide_index : bool, optional
        Hide the index column.
    na_rep : str, optional
        Shown for missing values.

    Returns
    -------
    pandas.io.formats.style.Styler
    """
    s = frame.style.set_table_styles(PAD).set_uuid(uuid)
    if fmt is not None:
        s = s.format(fmt, na_rep=na_rep)
    if hide_index:
        s = s.hide(axis="index")
    return s


def card_view(card: pd.DataFrame) -> pd.DataFrame:
    """Scorecard rows as a readable table: values to 4 figures, errors and tolerances in %.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard`.

    Returns
    -------
    pandas.DataFrame
        Indexed by item; columns published, computed, unit, error (%), tolerance (%),
        status and the explanation of the gap.
    """
    return pd.DataFrame({
        "item": card["item"],
        "published": card["published"].map(lambda v: f"{v:.4g}"),
        "computed": card["computed"].map(lambda v: f"{v:.4g}"),
        "unit": card["unit"],
        "error (%)": (100 * card["rel_error"]).map(lambda v: f"{v:.2f}"),
        "tolerance (%)": (100 * card["tolerance"]).map(lambda v: f"{v:.1f}"),
        "status": card["status"],
        "why the gap": card["explanation"],
    }).set_index("item")


def gap_rows(card: pd.DataFrame, items: Sequence[str] | None = None) -> pd.DataFrame:
    """The scorecard rows that are ``fair`` or ``off``, optionally only some items.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard` (one or several tables concatenated).
    items : sequence of str, optional
        Keep only these items (default: every row).

    Returns
    -------
    pandas.DataFrame
        The matching rows of ``card``.
    """
    keep = card["status"].isin(["fair", "off"])
    if items is not None:
        keep &= card["item"].isin(list(items))
    return card[keep]


def gap_summary(card: pd.DataFrame, items: Sequence[str] | None = None) -> pd.DataFrame:
    """The fair and off rows grouped by their explanation, one line per likely reason.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard`.
    items : sequence of str, optional
        Only these items (see :func:`gap_rows`).

    Returns
    -------
    pandas.DataFrame
        Columns table, rows (fair / off), gap (%), example row, likely reason.
    """
    gaps = gap_rows(card, items)
    cols = ["table", "rows (fair / off)", "gap (%)", "example row", "likely reason"]
    if gaps.empty:
        return pd.DataFrame(columns=cols)
    g = (
        gaps.assign(gap=100 * gaps["rel_error"])
        .groupby(["report", "table", "explanation"], sort=False)
        .agg(rows=("item", "size"), fair=("status", lambda s: int((s == "fair").sum())),
             off=("status", lambda s: int((s == "off").sum())), lo=("gap", "min"),
             hi=("gap", "max"), example=("item", "first"))
        .reset_index()
    )
    return pd.DataFrame({
        "table": g["report"] + " " + g["table"],
        "rows (fair / off)": [f"{n} ({f} / {o})" for n, f, o in zip(g["rows"], g["fair"], g["off"])],
        "gap (%)": [f"{a:.1f}" if abs(a - b) < 0.05 else f"{a:.1f} – {b:.1f}"
                    for a, b in zip(g["lo"], g["hi"])],
        "example row": g["example"],
        "likely reason": g["explanation"],
    }, columns=cols)
