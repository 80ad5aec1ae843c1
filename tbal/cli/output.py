"""Output of every command: a readable table, CSV or JSON (``--format``).

numpy and pandas are imported inside the functions, so building the parser
(``tbal --help``) stays fast.
"""

from __future__ import annotations

import json
from typing import IO, TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

__all__ = ["FORMATS", "emit", "emit_sections"]

#: output formats every command accepts.
FORMATS: tuple[str, ...] = ("table", "csv", "json")


def _float_text(x: float) -> str:
    import numpy as np

    if not np.isfinite(x):
        return str(x)
    return f"{x:.6g}"


def emit(frame: pd.DataFrame, fmt: str, out: IO[str], *, index: bool = False) -> None:
    """Write a table in one of :data:`FORMATS`.

    Parameters
    ----------
    frame : pandas.DataFrame
        What to print.
    fmt : str
        ``"table"`` (aligned text, six significant digits), ``"csv"`` (full
        precision) or ``"json"`` (a list of records, full precision).
    out : file-like
        Where to write.
    index : bool
        Whether the frame's index is part of the output.

    Raises
    ------
    ValueError
        If ``fmt`` is not one of :data:`FORMATS`.
    """
    if fmt == "table":
        out.write(_table_text(frame.reset_index() if index else frame) + "\n")
    elif fmt == "csv":
        frame.to_csv(out, index=index, lineterminator="\n")
    elif fmt == "json":
        data = frame.reset_index() if index else frame
        json.dump(_records(data), out, indent=2)
        out.write("\n")
    else:
        raise ValueError(f"format must be one of {list(FORMATS)}, got {fmt!r}")


def _cell(v: object) -> str:
    import numpy as np

    if isinstance(v, (bool, np.bool_)):
        return str(bool(v))
    if isinstance(v, (float, np.floating)):
        return _float_text(float(v))
    if v is None:
        return ""
    return str(v)


def _table_text(frame: pd.DataFrame) -> str:
    """Aligned text: numbers right-aligned, text left-aligned, two spaces apart."""
    import pandas as pd

    columns = [str(c) for c in frame.columns]
    cells = [[_cell(v) for v in frame[c]] for c in frame.columns]
    numeric = [pd.api.types.is_numeric_dtype(frame[c]) and not pd.api.types.is_bool_dtype(frame[c])
               for c in frame.columns]
    widths = [max([len(h)] + [len(x) for x in col]) for h, col in zip(columns, cells)]

    def line(items: list[str]) -> str:
        return "  ".join(
            x.rjust(w) if num else x.ljust(w) for x, w, num in zip(items, widths, numeric)
        ).rstrip()

    rows = [line(columns), line(["-" * w for w in widths])]
    rows += [line([col[i] for col in cells]) for i in range(len(frame))]
    return "\n".join(rows)


def _records(frame: pd.DataFrame) -> list[dict]:
    return json.loads(frame.to_json(orient="records", double_precision=15))


def emit_sections(
    sections: dict[str, pd.DataFrame], fmt: str, out: IO[str], *, index: bool = False
) -> None:
    """Write several named tables: titled blocks, csv blocks, or one JSON object.

    Parameters
    ----------
    sections : dict of str to pandas.DataFrame
        Title → table, in output order.
    fmt : str
        One of :data:`FORMATS`.  For ``"csv"`` each table is preceded by a
        ``# title`` line; for ``"json"`` the output is ``{title: records}``.
    out : file-like
        Where to write.
    index : bool
        Whether the frames' indexes are part of the output.
    """
    if fmt == "json":
        data = {k: _records(v.reset_index() if index else v) for k, v in sections.items()}
        json.dump(data, out, indent=2)
        out.write("\n")
        return
    for i, (title, frame) in enumerate(sections.items()):
        if i:
            out.write("\n")
        out.write(f"# {title}\n" if fmt == "csv" else f"{title}\n{'-' * len(title)}\n")
        emit(frame, fmt, out, index=index)
