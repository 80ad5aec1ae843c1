"""Exclusive, atomic outputs of a chapter rerun.

A rerun writes ``<folder>/<stem>.ipynb`` (and ``<stem>.html``). Two promises
make those files trustworthy afterwards:

* **exclusive** — :func:`exclusive` holds an advisory lock
  (``fcntl.flock`` on ``<folder>/.<stem>.rerun.lock``, which records the
  holder's process id) while a rerun writes them; a second rerun of the same
  chapter into the same folder is refused with :class:`OutputBusyError`
  instead of overwriting the first one's files. The operating system
  releases the lock when its process ends, however it ends, so a lock file
  left by a killed process is taken over by the next rerun, which says so.
* **atomic** — :func:`staging` executes into a hidden folder
  ``<folder>/.<stem>.rerun-XXXX`` beside the outputs, and :func:`publish`
  renames the finished files onto their final names (``os.replace``, atomic
  within one file system) only once everything succeeded.

A run that fails or is interrupted leaves no notebook under the final name:
:func:`keep_failed` keeps what was executed as ``<stem>.failed.ipynb``,
marked failed in its metadata (``tbal_rerun.status = "failed"``, papermill's
``exception`` flag, the cell that did not finish marked ``failed``, the
cells never reached ``pending``) and in a first markdown cell that says why.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import shutil
import signal
import tempfile
from pathlib import Path
from typing import Iterator, Mapping

__all__ = [
    "OutputBusyError",
    "RerunFailed",
    "RerunInterrupted",
    "Terminated",
    "lock_path",
    "failed_path",
    "exclusive",
    "staging",
    "publish",
    "keep_failed",
    "signals_deferred",
]

#: attempts at taking a lock whose file is replaced meanwhile by a finishing holder.
_LOCK_ATTEMPTS = 20


class OutputBusyError(ValueError):
    """Another rerun holds the lock of the outputs this one would write."""


class RerunFailed(RuntimeError):
    """A rerun that did not complete: nothing was written under the final names.

    Parameters
    ----------
    reason : str
        What failed (the cell and its error, a timeout, a dead kernel).
    notebook : pathlib.Path
        The final notebook path, which was not written.
    kept : pathlib.Path or None
        The partly executed notebook, kept as ``<stem>.failed.ipynb``, or
        None if the run failed before papermill wrote one.
    """

    def __init__(self, reason: str, notebook: Path, kept: Path | None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.notebook = notebook
        self.kept = kept


class RerunInterrupted(KeyboardInterrupt):
    """A rerun stopped by SIGINT or SIGTERM: nothing was written under the final names.

    Parameters
    ----------
    signum : int
        The signal that stopped it.
    notebook : pathlib.Path
        The final notebook path, which was not written.
    kept : pathlib.Path or None
        The partly executed notebook (``<stem>.failed.ipynb``) or None.
    """

    def __init__(self, signum: int, notebook: Path, kept: Path | None) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)
        self.notebook = notebook
        self.kept = kept


class Terminated(KeyboardInterrupt):
    """Raised by a SIGTERM handler so that a rerun cleans up as on SIGINT.

    Parameters
    ----------
    signum : int
        The signal received.
    """

    def __init__(self, signum: int = signal.SIGTERM) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)


def lock_path(out_dir: str | Path, stem: str) -> Path:
    """The lock file of the outputs ``<out_dir>/<stem>.*``.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The output folder.
    stem : str
        The chapter's file stem.

    Returns
    -------
    pathlib.Path
        ``<out_dir>/.<stem>.rerun.lock``.
    """
    return Path(out_dir) / f".{stem}.rerun.lock"


def failed_path(out_dir: str | Path, stem: str) -> Path:
    """Where the notebook of a failed or interrupted rerun is kept.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The output folder.
    stem : str
        The chapter's file stem.

    Returns
    -------
    pathlib.Path
        ``<out_dir>/<stem>.failed.ipynb``.
    """
    return Path(out_dir) / f"{stem}.failed.ipynb"


def _holder(fd: int) -> int | None:
    """The process id recorded in a lock file, or None."""
    try:
        text = os.pread(fd, 64, 0).decode("ascii", "replace").strip()
    except OSError:
        return None
    return int(text) if text.isdigit() else None


def _take(path: Path, target: Path) -> tuple[int, int | None]:
    """Lock ``path`` (guarding ``target``); return its descriptor and the id of a dead holder."""
    for _ in range(_LOCK_ATTEMPTS):
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _holder(fd)
            os.close(fd)
            if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise
            who = f" (process {holder})" if holder else ""
            raise OutputBusyError(
                f"output {target}: another rerun{who} is writing it; wait for it "
                "to finish or give another -o/--output-dir"
            ) from None
        try:
            same = os.fstat(fd).st_ino == os.stat(path).st_ino
        except FileNotFoundError:
            same = False
        if same:  # not a file its finishing holder has just removed
            stale = _holder(fd)
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()}\n".encode("ascii"), 0)
            return fd, stale if stale != os.getpid() else None
        os.close(fd)
    raise OutputBusyError(f"output {target}: other reruns keep taking its lock; try again")


@contextlib.contextmanager
def exclusive(out_dir: str | Path, stem: str) -> Iterator[int | None]:
    """Hold the lock of a rerun's outputs for the duration of the block.

    Leftover staging folders of an earlier rerun that was killed are removed
    once the lock is held (no other rerun can be writing them then).

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The output folder (must exist).
    stem : str
        The chapter's file stem.

    Yields
    ------
    int or None
        The process id of an earlier rerun that ended without releasing
        its lock (its lock file is taken over), else None.

    Raises
    ------
    OutputBusyError
        If another rerun holds the lock; the message names the notebook
        ``<out_dir>/<stem>.ipynb`` it guards.
    """
    path = lock_path(out_dir, stem)
    fd, stale = _take(path, Path(out_dir) / f"{stem}.ipynb")
    try:
        for leftover in Path(out_dir).glob(f".{stem}.rerun-*"):
            shutil.rmtree(leftover, ignore_errors=True)
        yield stale
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)
        os.close(fd)


@contextlib.contextmanager
def staging(out_dir: str | Path, stem: str) -> Iterator[Path]:
    """A hidden folder beside the outputs, removed with whatever is left in it.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The output folder.
    stem : str
        The chapter's file stem.

    Yields
    ------
    pathlib.Path
        ``<out_dir>/.<stem>.rerun-XXXX`` (same file system, so renames are atomic).
    """
    folder = Path(tempfile.mkdtemp(prefix=f".{stem}.rerun-", dir=out_dir))
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def publish(files: Mapping[Path, Path]) -> None:
    """Rename finished files onto their final names.

    Parameters
    ----------
    files : mapping of pathlib.Path to pathlib.Path
        Staged file → final path, in the order to rename (the notebook last).
    """
    for staged, final in files.items():
        os.replace(staged, final)


@contextlib.contextmanager
def signals_deferred() -> Iterator[None]:
    """Hold SIGINT and SIGTERM back for the block (cleanup that must finish).

    Yields
    ------
    None
    """
    held = {signal.SIGINT, signal.SIGTERM}
    try:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    except (OSError, ValueError, AttributeError):  # pragma: no cover - not the main thread
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def keep_failed(partial: Path, out_dir: str | Path, stem: str, reason: str,
                *, unfinished_cell_failed: bool) -> Path | None:
    """Keep a partly executed notebook under a name and metadata that say it failed.

    Parameters
    ----------
    partial : pathlib.Path
        The staged notebook as papermill last saved it.
    out_dir : str or pathlib.Path
        The output folder.
    stem : str
        The chapter's file stem.
    reason : str
        Why the run did not complete, written into the notebook.
    unfinished_cell_failed : bool
        Mark the last cell that started as failed (papermill marks it
        completed when the run is interrupted or times out).

    Returns
    -------
    pathlib.Path or None
        ``<out_dir>/<stem>.failed.ipynb``, or None if papermill had not
        written a readable notebook yet.
    """
    import nbformat

    try:
        nb = nbformat.read(str(partial), as_version=4)
    except (OSError, ValueError):
        return None
    started = []
    for cell in nb.cells:
        meta = cell.get("metadata", {}).get("papermill")
        if meta is None:
            continue
        if meta.get("start_time"):
            started.append(meta)
        elif meta.get("status") == "completed":
            meta["status"] = "pending"  # never ran: papermill's cleanup called it completed
    if unfinished_cell_failed and started and started[-1].get("status") != "failed":
        started[-1]["status"] = "failed"
    nb.metadata.setdefault("papermill", {})["exception"] = True
    nb.metadata["tbal_rerun"] = {"status": "failed", "reason": reason}
    banner = nbformat.v4.new_markdown_cell(
        f"**This rerun did not complete** ({reason}); the cells below hold what ran before "
        "it stopped."
    )
    banner.metadata["tags"] = ["tbal-rerun-failed"]
    nb.cells.insert(0, banner)
    target = failed_path(out_dir, stem)
    staged = partial.with_name(target.name)
    nbformat.write(nb, str(staged))
    os.replace(staged, target)
    return target
