"""What each kind of input deck contains: its sections, fields, units and what it builds.

A :class:`Schema` lists a kind's sections, each a tuple of :class:`Field`
(name, unit, type, whether required, default, allowed values and bounds), and
the function that builds the ``tbal`` object from the validated values.  One
schema per report:

* ``r1_system`` — an R1 balloon/cable system (:func:`tbal.sizing.system`);
* ``r2_balloon`` — R2's 7.64 m balloon mass components (:class:`tbal.langley.MassComponents`);
* ``r3_flight_test`` — one White Sands run of R3 (:func:`tbal.tethered.flight_test_system`);
* ``r4_linked_balloon`` — R4's three linked bodies (:class:`tbal.highalt.LinkedBalloonSystem`);
* ``tethered_balloon`` — any tethered balloon from its geometry, for R3's equations of motion
  (:func:`tbal.tethered.build`; fields in :mod:`tbal.decks.tethered_balloon`).  An
  ``r1_system`` deck may carry the same dynamics sections (``[fins]``, ``[confluence]``,
  ``[aero]``, ``[tether]``, ``[wind]``, all optional) for ``tbal modes``.

Each schema imports its physics module only when it is asked for, so reading
a deck of one kind does not import the others.  Loading and validating a deck
file is :mod:`tbal.decks.loading`.
"""

from __future__ import annotations

from dataclasses import MISSING, fields
from typing import Any, Callable

from .fields import MAX_R3_LINKS, Field, Schema, did_you_mean

__all__ = ["CASE_FIELDS", "MAX_R3_LINKS", "Field", "Schema", "did_you_mean", "kinds", "schema"]

def _r4_schema() -> Schema:
    from .. import highalt

    units = highalt.lacate().to_frame()["unit"]
    specs = []
    for f in fields(highalt.LinkedBalloonSystem):
        required = _required(f)
        specs.append(Field(f.name, str(units.get(f.name, "")), required=required,
                           default=None if required else f.default))
    return Schema(
        "r4_linked_balloon",
        "R4 balloon, suspension and platform as three linked bodies (tbal.highalt)",
        (("system", tuple(specs)),),
        lambda v: highalt.LinkedBalloonSystem(**v["system"]),
    )


def _required(f: Any) -> bool:
    return f.default is MISSING and f.default_factory is MISSING


def _r3_schema() -> Schema:
    from .. import tethered

    runs = tuple(int(r) for r in tethered.FLIGHT_TEST_RUNS)
    system = (
        Field("run", type="int", choices=runs, help="White Sands release test"),
        Field("n_links", type="int", required=False, default=3, lo=1, hi=MAX_R3_LINKS,
              help="tether links",
              beyond=f"(the cap of {MAX_R3_LINKS} links bounds the work; call "
                     "tbal.tethered.flight_test_system(run, n_links=N) in Python to go past it)"),
        Field("wind_scale", required=False, default=1.0, lo=0.0, help="factor on the wind"),
        Field("tether_length_ft", "ft", required=False, lo=0.0, lo_open=True,
              help="tether length override"),
    )
    return Schema(
        "r3_flight_test",
        "R3 tethered balloon of one White Sands run (tbal.tethered.flight_test_system)",
        (("system", system),),
        lambda v: tethered.flight_test_system(**v["system"]),
    )


def _r1_schema() -> Schema:
    from ..balloon import shapes
    from .. import sizing

    system = (
        Field("shape", type="str", choices=tuple(shapes.names()), help="balloon shape"),
        Field("volume_ft3", "ft³", lo=0.0, lo_open=True, help="hull volume"),
        Field("altitude_ft", "ft", lo=0.0, hi=60000.0, help="design (float) altitude"),
        Field("payload_lb", "lb", lo=0.0, help="payload weight"),
        Field("tether_kind", type="str", choices=tuple(sizing.TETHER_KINDS),
              help="tether construction"),
        Field("operating_time_hr", "hr", required=False, lo=0.0,
              help="time at altitude (battery sizing)"),
        Field("amgal_shortfall", required=False, lo=0.0, hi=0.1,
              help="fraction a listed Amgal size may fall short of SF x T"),
        Field("survival_wind_kt", "kt", required=False, lo=0.0, lo_open=True,
              help="site survival wind at the balloon (default R1's profile at the altitude)"),
        Field("operational_wind_kt", "kt", required=False, lo=0.0, lo_open=True,
              help="site operational wind at the balloon (default R1's profile at the altitude)"),
    )
    from . import tethered_balloon as tb

    dynamics = tb.r1_dynamics_sections()
    return Schema(
        "r1_system",
        "R1 balloon/cable system: a Table XII row and its cable (tbal.sizing.system)",
        (("system", system),) + dynamics,
        lambda v: sizing.system(**v["system"]),
        optional_sections=tuple(name for name, _ in dynamics),
    )


def _suffix_unit(name: str) -> str:
    for suffix, unit in (("_kg_m2", "kg·m²"), ("_kg", "kg"), ("_m", "m")):
        if name.endswith(suffix):
            return unit
    return ""


def _r2_schema() -> Schema:
    from .. import langley

    specs = tuple(
        Field(f.name, _suffix_unit(f.name), lo=0.0)
        for f in fields(langley.MassComponents)
    )
    from . import tethered_balloon as tb

    dynamics = tb.r1_dynamics_sections()
    return Schema(
        "r2_balloon",
        "R2 7.64 m balloon: structure, gas and apparent-mass properties (tbal.langley.MassComponents)",
        (("mass", specs),) + dynamics,
        lambda v: langley.MassComponents(**v["mass"]),
        optional_sections=tuple(name for name, _ in dynamics),
    )


def _tethered_schema() -> Schema:
    from . import tethered_balloon

    return tethered_balloon.schema()


_SCHEMAS: dict[str, Callable[[], Schema]] = {
    "r2_balloon": _r2_schema,
    "r1_system": _r1_schema,
    "r3_flight_test": _r3_schema,
    "r4_linked_balloon": _r4_schema,
    "tethered_balloon": _tethered_schema,
}

#: the ``[case]`` section every deck starts with.
CASE_FIELDS: tuple[Field, ...] = (
    Field("kind", type="str", help="kind of deck"),
    Field("name", type="str", help="short name"),
    Field("source", type="str", required=False, default="", help="where the inputs come from"),
    Field("description", type="str", required=False, default="", help="what the case is"),
)


def kinds() -> tuple[str, ...]:
    """The kinds of deck that can be loaded.

    Returns
    -------
    tuple of str
    """
    return tuple(sorted(_SCHEMAS))


def schema(kind: str) -> Schema:
    """The schema of one kind of deck.

    Parameters
    ----------
    kind : str
        One of :func:`kinds`.

    Returns
    -------
    Schema

    Raises
    ------
    ValueError
        For an unknown kind (the message lists the known ones).
    """
    if kind not in _SCHEMAS:
        raise ValueError(
            f"case.kind: unknown kind {kind!r}{did_you_mean(kind, list(_SCHEMAS))}; "
            f"known kinds: {', '.join(kinds())}"
        )
    return _SCHEMAS[kind]()
