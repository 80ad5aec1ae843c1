"""Whole-book build: clean (every chapter executed), cached, and incremental.

The book is built exactly as ``make book`` does (the chapters executed on both
cores into the execution cache by jupyter-cache's parallel executor, then
``jupyter-book build . -W -n --keep-going``) but into a temporary folder with
its own execution cache, so the benchmark neither uses nor disturbs ``_build/``:

* ``bench_book_clean`` — empty cache: every notebook is executed;
* ``bench_book_clean_serial`` — empty cache, the build executing the chapters
  one after the other (what ``make book`` did before the parallel step);
* ``bench_book_cached`` — notebooks come from the execution cache, every page
  is parsed and written again (what ``make book`` costs after a change to
  the prose only);
* ``bench_book_incremental`` — nothing changed since the last build.

Set ``TBAL_BENCH_TOC`` to a table-of-contents file to time a smaller book.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SLOW = True
REPEAT = 1
BASELINES = {"bench_book_clean_serial": "bench_book_clean", "bench_book_cached": "bench_book_clean",
             "bench_book_incremental": "bench_book_clean"}

_TMP: Path | None = None


def setup_module() -> None:
    """A private output folder and a config whose execution cache lives in it."""
    global _TMP
    _TMP = Path(tempfile.mkdtemp(prefix="tbal-bench-book-"))
    text = (ROOT / "_config.yml").read_text(encoding="utf-8")
    cache = _TMP / ".jupyter_cache"
    text = text.replace("cache: _build/.jupyter_cache", f"cache: {cache}")
    (_TMP / "_config.yml").write_text(text, encoding="utf-8")


def teardown_module() -> None:
    """Remove the output folder."""
    if _TMP is not None:
        shutil.rmtree(_TMP, ignore_errors=True)


def _execute() -> None:
    """Run every chapter into the private execution cache on both cores, as ``make execute``."""
    assert _TMP is not None
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["JUPYTERCACHE"] = str(_TMP / ".jupyter_cache")
    jcache = str(Path(sys.executable).with_name("jcache"))
    notebooks = sorted(str(p) for p in (ROOT / "book").rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts)
    subprocess.run([jcache, "notebook", "add", *notebooks], input="y\n", env=env, cwd=ROOT,
                   capture_output=True, text=True, check=True)
    subprocess.run([jcache, "project", "execute", "--executor", "local-parallel", "--timeout", "600"],
                   env=env, cwd=ROOT, capture_output=True, text=True, check=True)


def _build() -> None:
    assert _TMP is not None
    toc = Path(os.environ.get("TBAL_BENCH_TOC", ROOT / "_toc.yml"))
    exe = Path(sys.executable).with_name("jupyter-book")
    cmd = [str(exe), "build", str(ROOT), "--config", str(_TMP / "_config.yml"), "--toc",
           str(toc), "--path-output", str(_TMP), "-W", "-n", "--keep-going"]
    # no MPLBACKEND: the kernels need matplotlib's inline backend to show figures
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-15:])
        raise RuntimeError(f"book build failed:\n{tail}")


def bench_book_clean() -> None:
    """Build from nothing: every chapter executed (both cores), then rendered."""
    assert _TMP is not None
    shutil.rmtree(_TMP / "_build", ignore_errors=True)
    shutil.rmtree(_TMP / ".jupyter_cache", ignore_errors=True)
    _execute()
    _build()


def bench_book_clean_serial() -> None:
    """Build from nothing, the build executing each chapter in turn."""
    assert _TMP is not None
    shutil.rmtree(_TMP / "_build", ignore_errors=True)
    shutil.rmtree(_TMP / ".jupyter_cache", ignore_errors=True)
    _build()


def bench_book_cached() -> None:
    """Rebuild every page, notebooks from the execution cache."""
    assert _TMP is not None
    shutil.rmtree(_TMP / "_build", ignore_errors=True)
    _build()


def bench_book_incremental() -> None:
    """Rebuild with nothing changed."""
    _build()
