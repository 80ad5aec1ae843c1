"""A computation's result kept in a file between processes, keyed by the hash of tbal's source.

With the environment variable ``TBAL_CACHE`` naming a folder (``make`` sets
``_build/cache``), :func:`stored` keeps a result there as ``NAME-HASH.pickle``, where
``HASH`` is :func:`source_hash` of the installed package: every ``.py``, ``.csv`` and
``.toml`` file of ``tbal``.  The next process that asks for it with the same source reads
the file instead of computing it again; any change to tbal's code or data gives another
hash, so the result is computed anew (and the files of older hashes are removed).
Without ``TBAL_CACHE`` nothing is stored.

The key covers the files only: a change made while a process runs (a patched function,
a patched table of published numbers) is not part of it, so what is stored must be
computed from tbal as installed.  :func:`tbal.scorecard.cell_audit` uses it, so that
the notebooks and the tests of one ``make test`` classify the transcribed numbers once.
"""

from __future__ import annotations

import hashlib
import os
import pickle
import re
from functools import lru_cache
from pathlib import Path
from typing import Callable, TypeVar

__all__ = ["ENV", "SUFFIXES", "source_hash", "path", "stored"]

#: the environment variable naming the folder of stored results.
ENV = "TBAL_CACHE"
#: the files of the package that make up the key.
SUFFIXES: tuple[str, ...] = (".py", ".csv", ".toml")
_PACKAGE = Path(__file__).resolve().parents[1]
_NAME = re.compile(r"[A-Za-z0-9_.]+(?:-[A-Za-z0-9_.]+)*")

T = TypeVar("T")


def source_hash(root: str | Path | None = None) -> str:
    """The SHA-256 of a package's code and data files, with their paths.

    Parameters
    ----------
    root : str or Path, optional
        The package folder (default: the installed ``tbal``).

    Returns
    -------
    str
        64 hexadecimal digits; it changes when a file of :data:`SUFFIXES` is added,
        removed, renamed or edited (``__pycache__`` is ignored).

    Raises
    ------
    ValueError
        If ``root`` is not a folder.
    """
    if root is None:
        return _installed_hash()
    return _hash(Path(root))


@lru_cache(maxsize=1)
def _installed_hash() -> str:
    return _hash(_PACKAGE)


def _hash(root: Path) -> str:
    if not root.is_dir():
        raise ValueError(f"root must be a package folder, got {str(root)!r}")
    files = sorted(p for p in root.rglob("*")
                   if p.suffix in SUFFIXES and p.is_file() and "__pycache__" not in p.parts)
    digest = hashlib.sha256()
    for file in files:
        digest.update(file.relative_to(root).as_posix().encode() + b"\0")
        digest.update(hashlib.sha256(file.read_bytes()).digest())
    return digest.hexdigest()


def path(name: str) -> Path | None:
    """Where :func:`stored` keeps ``name`` for the installed source.

    Parameters
    ----------
    name : str
        Letters, digits, ``_`` and ``.``, in words joined by single hyphens.

    Returns
    -------
    Path or None
        ``$TBAL_CACHE/NAME-HASH.pickle``; None when ``TBAL_CACHE`` is unset or empty.

    Raises
    ------
    ValueError
        For a name of other characters.
    """
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise ValueError(f"name must be letters, digits, '_' and '.' in words joined by '-', "
                         f"got {name!r}")
    folder = os.environ.get(ENV, "")
    if not folder:
        return None
    return Path(folder) / f"{name}-{source_hash()}.pickle"


def stored(name: str, compute: Callable[[], T]) -> T:
    """``compute()``, or its result as stored by an earlier process with the same source.

    Parameters
    ----------
    name : str
        What is stored (see :func:`path`).
    compute : callable
        Computes the result (picklable) without arguments.

    Returns
    -------
    object
        The stored result when ``$TBAL_CACHE`` holds it for this source, else the result
        of ``compute()``, then written there (atomically; an unreadable file is computed
        again).  Without ``TBAL_CACHE``, ``compute()``.

    Raises
    ------
    ValueError
        For a bad ``name``.
    """
    target = path(name)
    if target is None:
        return compute()
    try:
        with target.open("rb") as fh:
            return pickle.load(fh)
    except FileNotFoundError:
        pass
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, IndexError,
            TypeError, ValueError):
        pass  # written by a process that stopped, or by classes since renamed: compute it again
    value = compute()
    target.parent.mkdir(parents=True, exist_ok=True)
    part = target.with_name(f".{target.name}.{os.getpid()}.part")
    with part.open("wb") as fh:
        pickle.dump(value, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(part, target)
    for old in target.parent.glob(f"{name}-*.pickle"):
        if old != target and re.fullmatch(rf"{re.escape(name)}-[0-9a-f]{{64}}\.pickle", old.name):
            old.unlink(missing_ok=True)
    return value
