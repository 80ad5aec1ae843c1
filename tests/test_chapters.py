"""The book's chapters follow its rules: they narrate, call tbal and plot.

A chapter opens with a code cell tagged ``parameters`` (the reader's inputs),
imports in the next code cell, defines no function or class (helpers live in
``tbal``), is stored without outputs, keeps its code cells short, and ends with
a scorecard check so that nbval fails when a reproduction drifts.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted(p for p in (ROOT / "book").rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts)
#: the most lines a code cell may hold (a cell should read at a glance).
MAX_CELL_LINES = 30


def _code_cells(path: Path) -> list[dict]:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return [c for c in cells if c["cell_type"] == "code"]


def _source(cell: dict) -> str:
    return "".join(cell["source"])


def _tree(cell: dict) -> ast.Module:
    # IPython magics and shell escapes are not Python: blank them out
    lines = ["" if ln.lstrip().startswith(("%", "!")) else ln for ln in _source(cell).splitlines()]
    return ast.parse("\n".join(lines))


ids = [str(p.relative_to(ROOT / "book")) for p in CHAPTERS]


@pytest.mark.parametrize("path", CHAPTERS, ids=ids)
def test_first_code_cell_holds_the_parameters(path):
    first = _code_cells(path)[0]
    assert "parameters" in first.get("metadata", {}).get("tags", [])
    tree = _tree(first)
    assert all(isinstance(n, (ast.Assign, ast.AnnAssign, ast.Expr)) for n in tree.body), \
        "the parameters cell holds assignments only"


@pytest.mark.parametrize("path", CHAPTERS, ids=ids)
def test_no_function_or_class_in_a_chapter(path):
    for cell in _code_cells(path):
        for node in ast.walk(_tree(cell)):
            assert not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)), (
                f"{path.name} defines {node.name!r}: helpers belong in tbal")


@pytest.mark.parametrize("path", CHAPTERS, ids=ids)
def test_imports_only_in_the_cell_after_the_parameters(path):
    for k, cell in enumerate(_code_cells(path)):
        if k == 1:
            continue
        for node in ast.walk(_tree(cell)):
            assert not isinstance(node, (ast.Import, ast.ImportFrom)), (
                f"{path.name}: code cell {k + 1} imports; imports go in the cell after the parameters")


@pytest.mark.parametrize("path", CHAPTERS, ids=ids)
def test_code_cells_are_short(path):
    for k, cell in enumerate(_code_cells(path)):
        n = len(_source(cell).splitlines())
        assert n <= MAX_CELL_LINES, f"{path.name}: code cell {k + 1} has {n} lines"


@pytest.mark.parametrize("path", CHAPTERS, ids=ids)
def test_stored_without_outputs(path):
    for cell in _code_cells(path):
        assert cell.get("outputs") == [] and cell.get("execution_count") is None


@pytest.mark.parametrize("path", CHAPTERS, ids=ids)
def test_last_cell_is_a_scorecard_check(path):
    assert "check(" in _source(_code_cells(path)[-1])
