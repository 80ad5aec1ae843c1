"""Start-up cost: ``import tbal`` and ``tbal --help`` against a bare interpreter.

Each benchmark starts a fresh interpreter (``python -c ...``), so what is timed
is exactly what a chapter kernel or a command-line call pays before it does
any work.  The baseline is ``python -c pass``.
"""

from __future__ import annotations

import subprocess
import sys

BASELINES = {
    "bench_import_tbal": "bench_python",
    "bench_import_physics": "bench_python",
    "bench_cli_help": "bench_python",
}


def _run(*args: str) -> None:
    subprocess.run([sys.executable, *args], check=True, capture_output=True)


def bench_python() -> None:
    """A bare interpreter: ``python -c pass``."""
    _run("-c", "pass")


def bench_import_tbal() -> None:
    """``import tbal`` (the lazy flat namespace: no submodule imported)."""
    _run("-c", "import tbal")


def bench_import_physics() -> None:
    """``import tbal`` and first use of a flat name (``tbal.solve``: numpy, scipy, the cable modules)."""
    _run("-c", "import tbal; tbal.solve")


def bench_cli_help() -> None:
    """``python -m tbal --help``."""
    _run("-m", "tbal", "--help")
