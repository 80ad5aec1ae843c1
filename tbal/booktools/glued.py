"""What an executed chapter glued: its values by name, and its extrapolation notes.

A chapter that computes a reader's case beyond a model's envelope glues the
model's notes as ``<prefix>_extrapolation`` (a tuple of strings, ``display=False``):
``tbal rerun`` prints each as ``note: extrapolated: ...``, as every other command
does for its own results.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path
from typing import Any, Mapping

__all__ = ["EXTRAPOLATION_SUFFIX", "glued_text", "extrapolation_notes"]

#: the glue names that hold extrapolation notes end with this.
EXTRAPOLATION_SUFFIX: str = "_extrapolation"


def _notebook(nb: str | Path | Mapping[str, Any]) -> Mapping[str, Any]:
    if isinstance(nb, Mapping):
        return nb
    return json.loads(Path(nb).read_text(encoding="utf-8"))


def glued_text(nb: str | Path | Mapping[str, Any]) -> dict[str, str]:
    """The plain-text form of every value a notebook glued (myst-nb ``glue``).

    Parameters
    ----------
    nb : str, pathlib.Path or mapping
        An executed notebook (path, or its parsed JSON).

    Returns
    -------
    dict of str to str
        Glue name → its ``text/plain`` representation (the last one if glued twice).
    """
    out: dict[str, str] = {}
    for cell in _notebook(nb).get("cells", []):
        for output in cell.get("outputs", []) if cell.get("cell_type") == "code" else []:
            name = (output.get("metadata") or {}).get("scrapbook", {}).get("name")
            if name is None:
                continue
            for mime, value in (output.get("data") or {}).items():
                if mime.endswith("text/plain"):
                    out[name] = "".join(value) if isinstance(value, list) else str(value)
    return out


def extrapolation_notes(nb: str | Path | Mapping[str, Any]) -> list[str]:
    """The extrapolation notes an executed chapter glued (``*_extrapolation``), in order.

    Parameters
    ----------
    nb : str, pathlib.Path or mapping
        An executed notebook (path, or its parsed JSON).

    Returns
    -------
    list of str
        Each note once.

    Raises
    ------
    ValueError
        If a ``*_extrapolation`` glue is not a string or a sequence of strings.
    """
    notes: list[str] = []
    for name, text in glued_text(nb).items():
        if not name.endswith(EXTRAPOLATION_SUFFIX):
            continue
        try:
            value = ast.literal_eval(text)
        except (ValueError, SyntaxError):
            raise ValueError(f"glued {name} is not a tuple of strings: {text[:60]!r}") from None
        items = [value] if isinstance(value, str) else list(value)
        if not all(isinstance(v, str) for v in items):
            raise ValueError(f"glued {name} is not a tuple of strings: {text[:60]!r}")
        notes += [n for n in items if n not in notes]
    return notes
