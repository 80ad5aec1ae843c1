"""Rerun a chapter of the book with new inputs.

Every chapter's first code cell is tagged ``parameters`` and holds the inputs
a reader may change, each with its unit declared in its comment
(``altitude_ft = 5000.0  # [ft] ...``; see :mod:`tbal.booktools.chapter_inputs`,
whose names this module re-exports).
:func:`rerun` executes a chapter with papermill, overriding some of them, and
writes the executed notebook and a standalone HTML page of it (made by
:func:`tbal.booktools.standalone.to_html`)::

    from tbal.booktools.rerun import rerun
    result = rerun("r1/s1_introduction", {"reader_altitude_ft": 8000.0}, "out/")

The same from a shell:
``python -m tbal rerun r1/s1_introduction -p reader_altitude_ft 8000``, or with
papermill itself:
``papermill book/r1/s1_introduction.ipynb out.ipynb -p reader_altitude_ft 8000``.

Names are checked against the chapter's parameters cell before anything runs
(an unknown name raises a ValueError listing the valid ones), and values
given as text are converted to the type of the chapter's default (a float
default takes ``"8000"``, a list default takes ``"[1, 2]"``).
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from .chapter_inputs import (
    Parameter,
    book_dir,
    chapters,
    check_parameters,
    coerce,
    declared_unit,
    default_value,
    describe,
    find_chapter,
    parameters,
    parameters_frame,
)
from .progress import enabled
from .standalone import to_html

__all__ = [
    "Parameter",
    "RerunResult",
    "book_dir",
    "chapters",
    "find_chapter",
    "parameters",
    "parameters_frame",
    "declared_unit",
    "default_value",
    "describe",
    "coerce",
    "check_parameters",
    "to_html",
    "rerun",
    "KERNEL_ARGUMENTS",
]


@dataclass(frozen=True)
class RerunResult:
    """Where a rerun wrote its outputs.

    Parameters
    ----------
    chapter : pathlib.Path
        The source notebook.
    notebook : pathlib.Path
        The executed notebook (with the injected parameters cell).
    html : pathlib.Path or None
        The standalone HTML page, or None if not requested.
    parameters : dict
        The parameter values injected, after conversion.
    """

    chapter: Path
    notebook: Path
    html: Path | None
    parameters: dict = field(default_factory=dict)

    def to_frame(self) -> pd.DataFrame:
        """The outputs and injected parameters as a two-column table.

        Returns
        -------
        pandas.DataFrame
            Columns ``item, value``.
        """
        rows = [("chapter", str(self.chapter)), ("notebook", str(self.notebook))]
        if self.html is not None:
            rows.append(("html", str(self.html)))
        rows += [(f"parameter {k}", repr(v)) for k, v in self.parameters.items()]
        return pd.DataFrame(rows, columns=["item", "value"])


#: arguments of the kernels :func:`rerun` starts: the kernel's own log shows only errors, so
#: its start-up notice that a local kernel talks over TCP without encryption does not reach
#: the user (the cells' outputs and errors are in the notebook as before).
KERNEL_ARGUMENTS: tuple[str, ...] = ("--IPKernelApp.log_level=ERROR",)

@contextlib.contextmanager
def _kernel_env():
    """Without ``MPLBACKEND`` (e.g. Agg from a test run) the kernel shows its figures inline."""
    saved = os.environ.pop("MPLBACKEND", None)
    try:
        yield
    finally:
        if saved is not None:
            os.environ["MPLBACKEND"] = saved


def rerun(
    chapter: str | Path,
    values: Mapping[str, Any] | None = None,
    output_dir: str | Path = "rerun",
    *,
    html: bool = True,
    kernel_name: str = "python3",
    timeout_s: float = 600.0,
) -> RerunResult:
    """Execute a chapter with new parameter values.

    Parameters
    ----------
    chapter : str or pathlib.Path
        Chapter name or notebook path (see :func:`find_chapter`).
    values : mapping of str to object, optional
        New parameter values by name (text is converted to the default's type).
    output_dir : str or pathlib.Path
        Folder for the outputs (created if needed).
    html : bool
        Also write a standalone HTML page.
    kernel_name : str
        Jupyter kernel to run the chapter in.
    timeout_s : float
        Longest time one cell may run, s.

    Returns
    -------
    RerunResult
        Paths of the executed notebook ``<output_dir>/<stem>.ipynb`` and page
        ``<output_dir>/<stem>.html``.

    Raises
    ------
    ValueError
        If a parameter name is unknown or a value has the wrong type, the
        timeout is not positive, or ``output_dir`` exists and is not a folder
        (nothing is executed then).
    papermill.PapermillExecutionError
        If a cell of the chapter raises; the executed notebook up to that cell
        is written all the same.
    """
    import papermill

    from ..validation import check_array

    check_array(timeout_s, "timeout_s", 0.0, lo_open=True, unit="s")
    path = find_chapter(chapter)
    converted = check_parameters(path, dict(values or {}))
    out_dir = Path(output_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ValueError(f"output folder {out_dir} exists and is not a folder; give another one")
    out_dir.mkdir(parents=True, exist_ok=True)
    notebook = out_dir / f"{path.stem}.ipynb"
    with _kernel_env():
        papermill.execute_notebook(
            str(path),
            str(notebook),
            parameters=converted,
            kernel_name=kernel_name,
            progress_bar=enabled(),
            cwd=str(path.parent),
            execution_timeout=timeout_s,
            extra_arguments=list(KERNEL_ARGUMENTS),
        )
    page = to_html(notebook, out_dir / f"{path.stem}.html") if html else None
    return RerunResult(path, notebook, page, converted)
