"""The package's flat namespace and module conventions."""

import importlib
import pkgutil

import pytest

import tbal


def test_flat_names_resolve():
    for name in tbal.__all__:
        assert getattr(tbal, name) is not None, name


def test_flat_names_are_the_module_objects():
    from tbal import cable, highalt

    assert tbal.solve is cable.solve
    assert tbal.LinkedBalloonSystem is highalt.LinkedBalloonSystem
    assert tbal.simulate.__name__ == "tbal.simulate"  # the module, not its function


@pytest.mark.parametrize(
    "name", [m.name for m in pkgutil.iter_modules(tbal.__path__) if not m.name.startswith("_")]
)
def test_every_module_declares_all(name):
    mod = importlib.import_module(f"tbal.{name}")
    assert hasattr(mod, "__all__"), f"tbal.{name} has no __all__"
    for n in mod.__all__:
        assert hasattr(mod, n), f"tbal.{name}.__all__ lists missing {n}"
