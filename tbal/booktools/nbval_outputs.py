"""Keep what nbval executed, so that the book build need not execute the chapters again.

``make test`` runs every chapter under nbval and then builds the book, which executes
every chapter once more.  Loaded as a pytest plugin (``-p
tbal.booktools.nbval_outputs --nbval-save-executed DIR``), this module writes each
notebook whose cells all passed, with the outputs nbval collected, to ``DIR``;
:func:`add_to_cache` (``python -m tbal.booktools.nbval_outputs DIR CACHE``) then stores
them in the book's jupyter-cache, where the build finds them.  A notebook is matched
by the hash of its code, so one edited after the nbval run is executed again; the
Makefile adds the folder only when it was written by the same tbal (same source hash).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import pytest

__all__ = ["silenced", "pytest_addoption", "pytest_runtest_makereport", "pytest_sessionfinish",
           "executed_notebooks", "add_to_cache", "main"]

_OPTION = "--nbval-save-executed"
#: per notebook file: [the nbval file node, all cells passed, seconds spent]
_RUNS: dict[str, list[Any]] = {}


def pytest_addoption(parser: Any) -> None:
    """Add ``--nbval-save-executed DIR`` to pytest.

    Parameters
    ----------
    parser : pytest.Parser
        pytest's option parser.
    """
    parser.addoption(_OPTION, metavar="DIR", default=None,
                     help="write every notebook whose cells all passed, with its outputs, to DIR")


def _is_nbval_cell(item: Any) -> bool:
    return type(item).__name__ == "IPyNbCell" and hasattr(item, "cell")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: Any, call: Any):
    """Record each nbval cell's outputs and whether it passed.

    Parameters
    ----------
    item : pytest.Item
        The test item (only nbval cells are recorded).
    call : pytest.CallInfo
        The phase being reported.
    """
    outcome = yield
    if not _is_nbval_cell(item) or not item.config.getoption(_OPTION):
        return
    report = outcome.get_result()
    run = _RUNS.setdefault(str(item.parent.path), [item.parent, True, 0.0])
    run[2] += float(report.duration)
    if report.failed or report.skipped:
        run[1] = False
    elif report.when == "call":
        item.cell.outputs = list(item.test_outputs or [])


def silenced(source: str) -> bool:
    """Whether IPython shows no result for a cell: its last statement ends with ``;``.

    nbval runs cells without storing them in IPython's history, which is where IPython looks
    for the semicolon, so under nbval such a cell still returns its value; the book's own
    execution does not show it, and neither do the notebooks kept here.

    Parameters
    ----------
    source : str
        The cell's code.

    Returns
    -------
    bool
    """
    import io
    import tokenize

    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return False
    skip = {tokenize.NEWLINE, tokenize.NL, tokenize.COMMENT, tokenize.ENDMARKER,
            tokenize.INDENT, tokenize.DEDENT}
    last = [t for t in tokens if t.type not in skip]
    return bool(last) and last[-1].string == ";"


def executed_notebooks() -> dict[str, Any]:
    """The notebooks of this session whose cells all passed, with their outputs.

    Returns
    -------
    dict
        Notebook path -> (notebook node, execution seconds); the code cells numbered
        from 1 in order, as a kernel run from the top numbers them.
    """
    out = {}
    for path, (node, passed, seconds) in _RUNS.items():
        if not passed:
            continue
        count = 0
        for cell in node.nb.cells:
            if cell.get("cell_type") == "code":
                count += 1
                cell["execution_count"] = count
                if silenced(cell.get("source", "")):  # as IPython shows it: no result
                    cell["outputs"] = [o for o in cell.get("outputs", [])
                                       if o.get("output_type") != "execute_result"]
                for output in cell.get("outputs", []):
                    if output.get("output_type") == "execute_result":
                        output["execution_count"] = count
        out[path] = (node.nb, seconds)
    return out


def pytest_sessionfinish(session: Any, exitstatus: int) -> None:
    """Write the executed notebooks under the folder given by ``--nbval-save-executed``.

    Parameters
    ----------
    session : pytest.Session
        The session; paths are kept relative to its root folder.
    exitstatus : int
        pytest's exit status (unused: notebooks with a failing cell are left out).
    """
    folder = session.config.getoption(_OPTION)
    if not folder:
        return
    import nbformat

    root = Path(session.config.rootpath)
    for path, (nb, seconds) in executed_notebooks().items():
        target = Path(folder) / Path(path).resolve().relative_to(root.resolve())
        target.parent.mkdir(parents=True, exist_ok=True)
        nb.metadata["tbal_execution_seconds"] = round(seconds, 3)
        nbformat.write(nb, target)


def add_to_cache(folder: str | Path, cache: str | Path) -> int:
    """Store the executed notebooks of ``folder`` in a jupyter-cache.

    Parameters
    ----------
    folder : str or Path
        Folder written by ``--nbval-save-executed``.
    cache : str or Path
        The jupyter-cache folder (created if missing).

    Returns
    -------
    int
        Number of notebooks stored.
    """
    import nbformat
    from jupyter_cache import get_cache

    store = get_cache(str(cache))
    stored = 0
    for path in sorted(Path(folder).rglob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        seconds = nb.metadata.pop("tbal_execution_seconds", None)
        tmp = path.with_suffix(".cache.ipynb")
        nbformat.write(nb, tmp)
        try:
            store.cache_notebook_file(str(tmp), uri=str(path), overwrite=True,
                                      data={"execution_seconds": seconds, "executed_by": "nbval"})
        finally:
            tmp.unlink()
        stored += 1
    return stored


def main(argv: list[str] | None = None) -> int:
    """``python -m tbal.booktools.nbval_outputs DIR CACHE``: :func:`add_to_cache`.

    Parameters
    ----------
    argv : list of str, optional
        The two arguments (default: the command line's).

    Returns
    -------
    int
        Exit status.
    """
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        print("usage: python -m tbal.booktools.nbval_outputs DIR CACHE", file=sys.stderr)
        return 2
    n = add_to_cache(args[0], args[1])
    print(f"stored {n} notebooks executed by nbval in {args[1]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
