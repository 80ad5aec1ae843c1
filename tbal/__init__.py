"""tbal — tethered and high-altitude balloon analysis.

Reproduces four reports: R1 (Goodyear 1971, definition of tethered balloon
systems), R2 (NASA Langley 1973, stability parameters), R3 (Goodyear 1973,
dynamic behaviour and flight test) and R4 (the LACATE generalized model).

Every module is importable on its own (``from tbal.cable import solve``).  The
public names (``__all__``) of the physics modules are also available flat
(``tbal.solve``, ``tbal.LinkedBalloonSystem``), except the few that two modules
define differently (``gas_density``, ``LongitudinalDerivatives``,
``lateral_derivatives``) or that would hide a module: those stay qualified.
The flat namespace is lazy: ``import tbal`` imports no submodule, and each name
loads its module on first use.  ``tbal/__init__.pyi`` lists the names for
static tools and is the single source of the lazy map.
"""

import importlib

import lazy_loader

__version__ = "0.1.0"

#: old module names that now live elsewhere, kept working.
_ALIASES = {"simulate": "tethered.simulation"}

_stub_getattr, __dir__, _stub_all = lazy_loader.attach_stub(__name__, __file__)
__all__ = sorted([*_stub_all, *_ALIASES])


def __getattr__(name: str):
    if name in _ALIASES:
        return importlib.import_module(f"{__name__}.{_ALIASES[name]}")
    return _stub_getattr(name)
