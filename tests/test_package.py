"""The package's shape: lazy flat namespace, module conventions, layers and size."""

from __future__ import annotations

import ast
import importlib
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

import tbal

from flat_namespace import STUB, stub_text

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "tbal"
SOURCES = sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)
MODULES = sorted(
    m.name for m in pkgutil.walk_packages(tbal.__path__, prefix="tbal.")
)
#: the longest a module may be (lines), one concern per module.
MAX_LINES = 600


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def test_stub_lists_the_flat_namespace():
    # run `python tests/flat_namespace.py` after changing a module's __all__
    assert STUB.read_text() == stub_text()


def test_flat_names_resolve():
    for name in tbal.__all__:
        assert getattr(tbal, name) is not None, name


def test_flat_names_are_the_module_objects():
    from tbal import cable, highalt

    assert tbal.solve is cable.solve
    assert tbal.LinkedBalloonSystem is highalt.LinkedBalloonSystem
    assert tbal.simulate.__name__ == "tbal.tethered.simulation"  # the module, not its function
    assert tbal.simulate.simulate is tbal.tethered.simulation.simulate


def test_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError):
        tbal.no_such_name  # noqa: B018


def test_import_is_lazy():
    code = "import sys, tbal; print(sorted(m for m in sys.modules if m.startswith(('tbal.', 'numpy', 'pandas'))))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


@pytest.mark.parametrize("name", MODULES)
def test_every_module_declares_all(name):
    mod = importlib.import_module(name)
    assert hasattr(mod, "__all__"), f"{name} has no __all__"
    for n in mod.__all__:
        assert hasattr(mod, n), f"{name}.__all__ lists missing {n}"


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_module_size(path):
    lines = len(path.read_text(encoding="utf-8").splitlines())
    assert lines <= MAX_LINES, f"{path.relative_to(ROOT)} has {lines} lines (> {MAX_LINES})"


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_private_name_imported_from_another_module(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    here = _module_name(path)
    package = here if path.name == "__init__.py" else here.rpartition(".")[0]
    bad = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.ImportFrom):
            continue
        if node.level:
            base = package.split(".")
            base = base[: len(base) - node.level + 1]
            source = ".".join(base + ([node.module] if node.module else []))
        else:
            source = node.module or ""
        if not source.startswith("tbal"):
            continue
        for alias in node.names:
            private_module = any(p.startswith("_") and not p.startswith("__") for p in source.split("."))
            if alias.name.startswith("_") or private_module:
                bad.append(f"from {source} import {alias.name}")
    assert not bad, f"{here} imports private names: {bad}"


def test_layer_contracts():
    # the layers of pyproject.toml's [tool.importlinter] (see the README's map)
    lint = Path(sys.executable).with_name("lint-imports")
    out = subprocess.run([str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
