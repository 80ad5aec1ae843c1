"""Output of every command: a readable table, CSV or JSON (``--format``), and error lines.

numpy and pandas are imported inside the functions, so building the parser
(``tbal --help``) stays fast.  :func:`error_text` turns whatever a command
raised into the one line :func:`tbal.cli.entry.main` prints.
"""

from __future__ import annotations

import json
import math
import re
from typing import IO, TYPE_CHECKING, Mapping

if TYPE_CHECKING:  # pragma: no cover - annotations only
    import pandas as pd

__all__ = ["ASCII_SPELLINGS", "FORMATS", "MISSING", "ascii_fallback", "emit", "emit_sections",
           "error_text"]

#: output formats every command accepts.
FORMATS: tuple[str, ...] = ("table", "csv", "json")

#: how a table shows a value that does not exist (NaN: e.g. the time to half of a neutral
#: root); CSV leaves the cell empty and JSON writes null.
MISSING: str = "\u2014"

#: ASCII spellings of the non-ASCII characters tbal prints, for a terminal without them.
ASCII_SPELLINGS: dict[str, str] = {
    "\u2013": "-", "\u2014": "-", "\u2212": "-", "\u00b2": "2", "\u00b3": "3", "\u00b0": " deg",
    "\u00b7": "*", "\u00d7": "x", "\u00b1": "+-", "\u00a7": "S", "\u2026": "...",
    "\u2264": "<=", "\u2265": ">=", "\u2248": "~", "\u2192": "->", "\u221a": "sqrt",
    "\u00bd": "1/2", "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"',
    "\u00b5": "u", "\u03bc": "u", "\u03c0": "pi", "\u03b1": "alpha", "\u03b2": "beta",
    "\u03b3": "gamma", "\u03b4": "delta", "\u03b5": "eps", "\u03b6": "zeta", "\u03b7": "eta",
    "\u03b8": "theta", "\u03bb": "lambda", "\u03c1": "rho", "\u03c3": "sigma", "\u03c4": "tau",
    "\u03c6": "phi", "\u03c8": "psi", "\u03c9": "omega", "\u03a9": "Omega", "\u0394": "Delta",
    "\u2080": "0", "\u2081": "1", "\u2082": "2", "\u2083": "3", "\u207b": "-", "\u00b9": "1",
}


def ascii_fallback(exc: UnicodeError) -> tuple[str, int]:
    """Codec error handler: ASCII spellings (:data:`ASCII_SPELLINGS`), else ``\\uXXXX``.

    Registered by :func:`tbal.cli.entry.main` as ``"tbal_ascii"`` for standard output and
    error when their encoding is not UTF, so a result always prints.

    Parameters
    ----------
    exc : UnicodeEncodeError
        The characters the encoding lacks.

    Returns
    -------
    tuple of (str, int)
        The replacement and where encoding resumes.
    """
    if not isinstance(exc, UnicodeEncodeError):
        raise exc
    text = exc.object[exc.start:exc.end]
    out = []
    for ch in text:
        spelt = ASCII_SPELLINGS.get(ch)
        out.append(spelt if spelt is not None else
                   (f"\\u{ord(ch):04x}" if ord(ch) <= 0xFFFF else f"\\U{ord(ch):08x}"))
    return "".join(out), exc.end


def _float_text(x: float) -> str:
    import numpy as np

    if np.isnan(x):
        return MISSING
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
        ``"table"`` (aligned text, six significant digits, a missing value as
        :data:`MISSING`), ``"csv"`` (full precision, a missing value empty) or
        ``"json"`` (a list of records, full precision, numbers as JSON numbers, a
        missing value as null).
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


def _json_value(v: object) -> object:
    """A cell as JSON: numbers as numbers (every digit), NaN and infinities as null."""
    import numpy as np

    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return [_json_value(x) for x in v]
    if isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    try:
        import pandas as pd

        if pd.isna(v):
            return None
    except (TypeError, ValueError):
        pass
    return str(v)


def _records(frame: pd.DataFrame) -> list[dict]:
    return [{str(k): _json_value(v) for k, v in row.items()}
            for row in frame.to_dict(orient="records")]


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


def _numerical(exc: BaseException) -> bool:
    try:
        import numpy as np
    except ImportError:  # pragma: no cover - numpy is a dependency
        return False
    return isinstance(exc, (ArithmeticError, np.linalg.LinAlgError, RuntimeWarning))


def error_text(exc: BaseException, flags: Mapping[str, str] | None = None,
               given: str = "") -> str:
    """The one-line message of an error a command raised.

    Parameters
    ----------
    exc : BaseException
        What the command raised.
    flags : mapping of str to str, optional
        Argument attribute → flag for the options on the command line: a
        Python parameter name in the message (``step_ft``) is replaced by the
        flag the user typed (``--step-ft``).
    given : str
        The numeric inputs of the command line (``"--volume-ft3=1e+300"``),
        named in the message of a numerical failure, which numpy and scipy
        report without saying which input caused it.

    Returns
    -------
    str
        One line: a ``ValueError``'s message; for an ``OSError`` the file and
        the system's reason (``cannot write the output`` when it is standard
        output); for a numerical failure in numpy or scipy, what failed and
        that the inputs are the cause; for anything else, an internal error
        with its type.
    """
    text = str(exc).strip()
    if isinstance(exc, UnicodeDecodeError):
        text = f"input is not UTF-8 text ({exc.reason} at byte {exc.start})"
    elif isinstance(exc, OSError):
        reason = exc.strerror or text
        if exc.filename is not None:
            target = f"{exc.filename} -> {exc.filename2}" if exc.filename2 else str(exc.filename)
            text = f"{target}: {reason}"
        elif exc.errno is not None:
            text = f"cannot write the output: {reason}"
    elif _numerical(exc):
        inputs = f" ({given})" if given else ""
        text = (f"numerical failure for these inputs{inputs}: {type(exc).__name__}: {text}; "
                "check that they describe a physical system")
    elif isinstance(exc, MemoryError):
        text = "out of memory for these inputs; ask for fewer points"
    elif not isinstance(exc, ValueError):
        text = (f"internal error ({type(exc).__name__}: {text}); "
                "set TBAL_DEBUG=1 to see where")
    for dest, flag in (flags or {}).items():
        if "_" in dest:
            text = re.sub(rf"(?<![\w.\-]){re.escape(dest)}(?![\w])", flag, text)
    return " ".join(text.split("\n")).strip() or type(exc).__name__
