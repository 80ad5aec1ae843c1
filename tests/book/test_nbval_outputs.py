"""nbval's executions are kept for the book build: passed notebooks only, matched by their code."""

from __future__ import annotations

import subprocess
import sys

import nbformat
import pytest
from jupyter_cache import get_cache

from tbal.booktools import nbval_outputs


def _notebook(path, *sources):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# A page")] + [
        nbformat.v4.new_code_cell(s) for s in sources]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, path)
    return nb


def test_passed_notebooks_are_kept_with_their_outputs_and_match_in_the_cache(tmp_path):
    good = _notebook(tmp_path / "good.ipynb", "x = 6 * 7", "x", "print('hello')",
                     "x + 1;  # shown by nothing, as in IPython")
    _notebook(tmp_path / "bad.ipynb", "1", "raise ValueError('no')")
    out = tmp_path / "executed"
    run = subprocess.run(
        [sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env", "-q",
         "-p", "no:cacheprovider", "-p", "tbal.booktools.nbval_outputs",
         "--nbval-save-executed", str(out), "--rootdir", str(tmp_path),
         str(tmp_path / "good.ipynb"), str(tmp_path / "bad.ipynb")],
        cwd=tmp_path, capture_output=True, text=True, timeout=240)
    assert run.returncode == 1, run.stdout  # the bad notebook fails ...
    assert not (out / "bad.ipynb").exists()  # ... and is not kept
    kept = nbformat.read(out / "good.ipynb", as_version=4)
    code = [c for c in kept.cells if c.cell_type == "code"]
    assert [c.execution_count for c in code] == [1, 2, 3, 4]
    assert code[3].outputs == []  # the semicolon's silence kept
    assert code[1].outputs[0]["data"]["text/plain"] == "42"
    assert "hello" in code[2].outputs[0]["text"]
    cache = tmp_path / "cache"
    assert nbval_outputs.add_to_cache(out, cache) == 1
    record = get_cache(str(cache)).match_cache_notebook(good)
    assert record.data["executed_by"] == "nbval"
    edited = _notebook(tmp_path / "edited.ipynb", "x = 6 * 8", "x", "print('hello')",
                       "x + 1;  # shown by nothing, as in IPython")
    with pytest.raises(KeyError):
        get_cache(str(cache)).match_cache_notebook(edited)


def test_command_line_usage(capsys):
    assert nbval_outputs.main([]) == 2
    assert "usage" in capsys.readouterr().err


@pytest.mark.parametrize("source, quiet", [
    ("x;", True), ("f(x);  # a comment", True), ("x", False), ("x = 1;", True),
    ("for i in y:\n    f(i);\n", True), ("s = ';'", False), ("x  # ends with ;", False),
    ("", False), ("def f(:\n", False),
])
def test_silenced_follows_ipython_semicolon_rule(source, quiet):
    assert nbval_outputs.silenced(source) is quiet
