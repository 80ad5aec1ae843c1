"""tbal — tethered and high-altitude balloon analysis.

Reproduces four reports: R1 (Goodyear 1971, definition of tethered balloon
systems), R2 (NASA Langley 1973, stability parameters), R3 (Goodyear 1973,
dynamic behaviour and flight test) and R4 (the LACATE generalized model).

Every module is importable on its own (``from tbal.cable import solve``).  The
public names (``__all__``) of the physics modules are also re-exported here,
flat (``tbal.solve``, ``tbal.LinkedBalloonSystem``), except the few that two
modules share (``gas_density``, ``LongitudinalDerivatives``,
``lateral_derivatives``) or that would hide a module (``simulate``): those stay
qualified by their module.
"""

from . import (
    aero,
    atmosphere,
    cable,
    cases,
    derivatives,
    flighttest,
    highalt,
    langley,
    mass,
    published,
    scorecard,
    shapes,
    simulate,
    sizing,
    tethered,
    tethers,
    units,
    validation,
    weights,
    wind,
)

__version__ = "0.1.0"

#: modules whose public names are re-exported flat, in this order.
_FLAT = (
    units, atmosphere, wind, tethers, cable, shapes, weights, aero, sizing,
    mass, derivatives, langley, tethered, simulate, flighttest, highalt,
)
_MODULES = (
    "aero", "atmosphere", "cable", "cases", "derivatives", "flighttest", "highalt",
    "langley", "mass", "published", "scorecard", "shapes", "simulate", "sizing",
    "tethered", "tethers", "units", "validation", "weights", "wind",
)


def _flat_names() -> list[str]:
    """Public names of the :data:`_FLAT` modules that are unique and hide no module."""
    owners: dict[str, int] = {}
    for mod in _FLAT:
        for name in mod.__all__:
            owners[name] = owners.get(name, 0) + 1
    return [
        name
        for mod in _FLAT
        for name in mod.__all__
        if owners[name] == 1 and name not in _MODULES
    ]


_EXPORTED = _flat_names()
globals().update(
    {name: getattr(mod, name) for mod in _FLAT for name in mod.__all__ if name in _EXPORTED}
)

__all__ = [*_MODULES, *_EXPORTED]
