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
import signal
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

import pandas as pd

from . import rerun_output as output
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
    "MAX_TIMEOUT_S",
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

#: the longest per-cell timeout :func:`rerun` takes, s (about 11.6 days).
MAX_TIMEOUT_S = 1e6

@contextlib.contextmanager
def _kernel_env():
    """Without ``MPLBACKEND`` (e.g. Agg from a test run) the kernel shows its figures inline."""
    saved = os.environ.pop("MPLBACKEND", None)
    try:
        yield
    finally:
        if saved is not None:
            os.environ["MPLBACKEND"] = saved


def _quiet_kernel_manager() -> type:
    """A kernel manager whose kernels write their standard error nowhere.

    The kernel's own log (e.g. the zmq error it logs when the rerun stops
    under it) would otherwise reach the user's terminal; the cells' outputs
    and errors travel over zmq into the notebook, unaffected.
    """
    import subprocess

    from jupyter_client import AsyncKernelManager

    class QuietKernelManager(AsyncKernelManager):
        async def start_kernel(self, **kw: Any) -> None:
            kw.setdefault("stderr", subprocess.DEVNULL)
            await super().start_kernel(**kw)

    return QuietKernelManager


def _whole_seconds(timeout_s: float) -> int:
    """A timeout as nbclient counts it: whole seconds, rounded up."""
    import math

    return int(math.ceil(timeout_s))


@contextlib.contextmanager
def _papermill_log_quiet():
    """Keep papermill's and nbclient's log (e.g. a timeout's notice) off standard error.

    What it reports is raised as the run's error instead; without a handler of
    its own the ``papermill`` logger would print through Python's last-resort handler.
    """
    import logging

    logger = logging.getLogger("papermill")
    handler = logging.NullHandler()
    logger.addHandler(handler)
    saved = logger.propagate
    logger.propagate = False
    try:
        yield
    finally:
        logger.propagate = saved
        logger.removeHandler(handler)


def _failure_reason(exc: BaseException, timeout_s: float) -> str:
    """What a failed execution raised, in one line."""
    import papermill
    from nbclient.exceptions import CellTimeoutError, DeadKernelError

    if isinstance(exc, papermill.PapermillExecutionError):
        return f"cell {exc.exec_count} raised {exc.ename}: {exc.evalue}"
    if isinstance(exc, CellTimeoutError):
        whole = _whole_seconds(timeout_s)
        rounded = "" if whole == timeout_s else f" ({timeout_s:g} s rounded up to whole seconds)"
        return f"a cell ran longer than the timeout of {whole} s{rounded}"
    if isinstance(exc, DeadKernelError):
        return "the kernel died"
    return f"{type(exc).__name__}: {exc}"


def rerun(
    chapter: str | Path,
    values: Mapping[str, Any] | None = None,
    output_dir: str | Path = "rerun",
    *,
    html: bool = True,
    kernel_name: str = "python3",
    timeout_s: float = 600.0,
    note: Callable[[str], None] | None = None,
) -> RerunResult:
    """Execute a chapter with new parameter values.

    The outputs are exclusive and atomic (:mod:`tbal.booktools.rerun_output`):
    the run holds a lock on ``<output_dir>/<stem>.*`` (a second rerun of the
    chapter into the same folder is refused), executes into a hidden staging
    folder and renames the notebook and page onto their final names only
    when both are complete. A run that fails or is interrupted writes nothing
    under the final names: what was executed is kept as
    ``<stem>.failed.ipynb``, marked failed; a successful run removes such a
    file of an earlier attempt.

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
        Longest time one cell may run, s, in (0, 1e6]; counted in whole
        seconds (a fraction is rounded up).
    note : callable, optional
        Called with a one-line notice (a lock of an earlier, killed rerun
        taken over); ignored by default.

    Returns
    -------
    RerunResult
        Paths of the executed notebook ``<output_dir>/<stem>.ipynb`` and page
        ``<output_dir>/<stem>.html``.

    Raises
    ------
    ValueError
        If a parameter name is unknown or a value has the wrong type, the
        timeout is out of range, or ``output_dir`` exists and is not a folder
        or is the chapter's own folder (nothing is executed then).
    tbal.booktools.rerun_output.OutputBusyError
        If another rerun is writing the same outputs (a ValueError).
    tbal.booktools.rerun_output.RerunFailed
        If a cell raises, a cell runs out of time or the kernel dies; its
        ``kept`` names the partly executed notebook.
    tbal.booktools.rerun_output.RerunInterrupted
        On SIGINT (a KeyboardInterrupt) or a :class:`~tbal.booktools.rerun_output.Terminated`
        raised by a SIGTERM handler; its ``kept`` as above.
    """
    import papermill

    from ..validation import check_array

    check_array(timeout_s, "timeout_s", 0.0, MAX_TIMEOUT_S, lo_open=True, unit="s")
    path = find_chapter(chapter)
    converted = check_parameters(path, dict(values or {}))
    out_dir = Path(output_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ValueError(f"output folder {out_dir} exists and is not a folder; give another one")
    stem = path.stem
    notebook = out_dir / f"{stem}.ipynb"
    if notebook.resolve() == path.resolve():
        raise ValueError(f"output folder {out_dir} holds the chapter itself, which the rerun "
                         "would overwrite; give another folder")
    out_dir.mkdir(parents=True, exist_ok=True)
    page = out_dir / f"{stem}.html" if html else None
    with output.exclusive(out_dir, stem) as stale, output.staging(out_dir, stem) as stage:
        if stale is not None and note is not None:
            note(f"took over the lock on {out_dir} left by rerun process {stale}, "
                 "which ended without releasing it")
        staged = stage / notebook.name
        executed = False  # every cell ran; what fails after that is the page or a rename
        try:
            with _kernel_env(), _papermill_log_quiet():
                papermill.execute_notebook(
                    str(path),
                    str(staged),
                    parameters=converted,
                    kernel_name=kernel_name,
                    progress_bar=enabled(),
                    cwd=str(path.parent),
                    execution_timeout=_whole_seconds(timeout_s),
                    extra_arguments=list(KERNEL_ARGUMENTS),
                    kernel_manager_class=_quiet_kernel_manager(),
                )
            executed = True
            _record_output_path(staged, notebook)
            files = {}
            if page is not None:
                files[to_html(staged, stage / page.name)] = page
            files[staged] = notebook
        except KeyboardInterrupt as exc:
            with output.signals_deferred():
                signum = getattr(exc, "signum", signal.SIGINT)
                kept = output.keep_failed(staged, out_dir, stem,
                                          f"interrupted by {signal.Signals(signum).name}",
                                          unfinished_cell_failed=not executed)
            raise output.RerunInterrupted(signum, notebook, kept) from None
        except Exception as exc:
            with output.signals_deferred():
                reason = _failure_reason(exc, timeout_s)
                kept = output.keep_failed(
                    staged, out_dir, stem, reason,
                    unfinished_cell_failed=not (executed or isinstance(
                        exc, papermill.PapermillExecutionError)))
            raise output.RerunFailed(reason, notebook, kept) from exc
        with output.signals_deferred():
            output.publish(files)
            with contextlib.suppress(FileNotFoundError):
                output.failed_path(out_dir, stem).unlink()
    return RerunResult(path, notebook, page, converted)


def _record_output_path(staged: Path, final: Path) -> None:
    """Name the final path, not the staging one, in papermill's metadata."""
    import nbformat

    nb = nbformat.read(str(staged), as_version=4)
    nb.metadata.setdefault("papermill", {})["output_path"] = str(final)
    nbformat.write(nb, str(staged))
