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


# --- side-by-side published/computed blocks (added for the R1 chapters) ------------------
__all__ += ["side_by_side"]


def side_by_side(published: pd.DataFrame, computed: pd.DataFrame, uuid: str,
                 fmt: str | Mapping[str, str] | None = None,
                 labels: Mapping[str, str] | None = None, diff: Sequence[str] = (),
                 names: tuple[str, str] = ("R1", "tbal"), index_name: str | None = None,
                 styles: list[dict[str, str]] | None = None,
                 na_rep: str = "–") -> "pd.io.formats.style.Styler":
    """Published and computed values of the same quantities in paired columns.

    For each quantity (column of ``published``) the table gets the columns
    ``(label, names[0])`` and ``(label, names[1])``, and ``(label, "diff. (%)")``
    = 100 (computed / published − 1) for the quantities listed in ``diff``
    (blank where the published value is 0).

    Parameters
    ----------
    published, computed : pandas.DataFrame
        The two sets of values, with the same rows (matched by index label when
        the indexes hold the same labels, else row for row) and the quantities
        as columns.
    uuid : str
        Fixed HTML id of the table.
    fmt : str or mapping, optional
        ``Styler.format`` spec for every value cell, or per quantity label;
        difference columns are shown as ``"{:+.1f}"``.
    labels : mapping, optional
        Quantity (column of ``published``) -> label shown; its keys also select
        and order the quantities (default: every column, labelled by its name).
    diff : sequence of str, optional
        Quantities that also get a difference column, %.
    names : tuple of str, optional
        Level-1 names of the published and computed columns.
    index_name : str, optional
        Name shown over the row labels (default: the index name of ``published``).
    styles : list of dict, optional
        Table styles (default :data:`PAD`).
    na_rep : str, optional
        Shown for missing values.

    Returns
    -------
    pandas.io.formats.style.Styler
    """
    if not computed.index.equals(published.index):
        if set(computed.index) == set(published.index) and computed.index.is_unique:
            computed = computed.reindex(published.index)
        elif len(computed) == len(published):
            computed = computed.set_axis(published.index)
        else:
            raise ValueError("published and computed must have the same rows")
    quantities = list(published.columns) if labels is None else list(labels)
    label = {q: q for q in quantities} if labels is None else dict(labels)
    data = {}
    for q in quantities:
        pub, calc = published[q], computed[q]
        data[(label[q], names[0])] = pub
        data[(label[q], names[1])] = calc
        if q in diff:
            data[(label[q], "diff. (%)")] = (100.0 * (calc / pub - 1.0)).where(pub != 0)
    table = pd.DataFrame(data, index=published.index)
    if index_name is not None:
        table.index.name = index_name
    spec: dict = {}
    for col in table.columns:
        if col[1] == "diff. (%)":
            spec[col] = "{:+.1f}"
        elif isinstance(fmt, str):
            spec[col] = fmt
        elif fmt is not None and col[0] in fmt:
            spec[col] = fmt[col[0]]
    s = table.style.set_table_styles(PAD if styles is None else styles).set_uuid(uuid)
    return s.format(spec, na_rep=na_rep) if spec else s


__all__ += ["per_table_counts", "gap_table"]


def per_table_counts(card: pd.DataFrame) -> pd.DataFrame:
    """Rows per status for every table, with the largest relative error of each.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard`.

    Returns
    -------
    pandas.DataFrame
        Indexed by (report, table); one column per status in
        :data:`tbal.scorecard.STATUS_LIMITS` order (zero where none), then
        ``largest error (%)`` rounded to 0.01 %.
    """
    from ..scorecard import STATUS_LIMITS  # layer 3, below booktools

    counts = card.groupby(["report", "table", "status"]).size().unstack(fill_value=0)
    counts = counts.reindex(columns=[s for s, _ in STATUS_LIMITS], fill_value=0)
    counts["largest error (%)"] = card.groupby(["report", "table"])["rel_error"].max().mul(100).round(2)
    return counts


def gap_table(card: pd.DataFrame) -> pd.DataFrame:
    """The fair and off rows of a scorecard, errors in %, each with its explanation.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard`.

    Returns
    -------
    pandas.DataFrame
        Columns report, table, item, published, computed, unit, error (%)
        (rounded to 0.01 %), status and explanation; a fresh 0..n-1 index.
    """
    worse = gap_rows(card)
    cols = ["report", "table", "item", "published", "computed", "unit", "rel_error", "status",
            "explanation"]
    return (worse[cols].assign(rel_error=lambda d: (100 * d["rel_error"]).round(2))
            .rename(columns={"rel_error": "error (%)"}).reset_index(drop=True))


def format_number(value: object) -> object:
    """A number to four significant figures without exponent (thousands with separators).

    Parameters
    ----------
    value : object
        A float (anything else is returned unchanged, e.g. a unit string).

    Returns
    -------
    object
        ``"12,345"`` for ``|value| >= 1000``, else ``f"{value:.4g}"``; non-floats as given.
    """
    if not isinstance(value, float):
        return value
    if abs(value) >= 1000:
        return f"{value:,.0f}"
    return f"{value:.4g}"


def gap_summary_by(card: pd.DataFrame, key, items: Sequence[str] | None = None,
                   label: str = "column") -> pd.DataFrame:
    """The fair and off rows grouped by a key of their item (not by explanation).

    Like :func:`gap_summary`, with one line per report, table and ``key(item)``;
    the reason shown is the first row's explanation of each group.

    Parameters
    ----------
    card : pandas.DataFrame
        Output of :func:`tbal.scorecard.scorecard`.
    key : callable
        Maps a scorecard item to its group name.
    items : sequence of str, optional
        Only these items (see :func:`gap_rows`).
    label : str, optional
        Heading of the group column.

    Returns
    -------
    pandas.DataFrame
        Columns table, ``label``, rows (fair / off), gap (%), example row, likely reason.
    """
    gaps = gap_rows(card, items)
    cols = ["table", label, "rows (fair / off)", "gap (%)", "example row", "likely reason"]
    if gaps.empty:
        return pd.DataFrame(columns=cols)
    g = (
        gaps.assign(gap=100 * gaps["rel_error"], kind=gaps["item"].map(key))
        .groupby(["report", "table", "kind"], sort=False)
        .agg(rows=("item", "size"), fair=("status", lambda s: int((s == "fair").sum())),
             off=("status", lambda s: int((s == "off").sum())), lo=("gap", "min"), hi=("gap", "max"),
             example=("item", "first"), explanation=("explanation", "first"))
        .reset_index()
    )
    return pd.DataFrame({
        "table": g["report"] + " " + g["table"],
        label: g["kind"],
        "rows (fair / off)": [f"{n} ({f} / {o})" for n, f, o in zip(g["rows"], g["fair"], g["off"])],
        "gap (%)": [f"{a:.1f}" if abs(a - b) < 0.05 else f"{a:.1f} – {b:.1f}"
                    for a, b in zip(g["lo"], g["hi"])],
        "example row": g["example"],
        "likely reason": g["explanation"],
    }, columns=cols)


__all__ += ["format_number", "gap_summary_by"]
