"""Input decks: the reports' published cases as small TOML files a user copies and edits.

A deck names its kind and holds one TOML table per group of inputs; each
table's keys are the arguments of the ``tbal`` function or dataclass that
group feeds (named in the deck's comments)::

    [case]
    kind = "r4_linked_balloon"          # what the deck describes
    name = "LACATE"
    source = "R4 Table 1"

    [system]                            # tbal.highalt.LinkedBalloonSystem
    m0 = 183.4                          # slug: a bare number is in the field's unit
    r1 = "21.7 m"                       # or "<number> <unit>" in any unit of the same kind

Loading (:func:`load`) validates every field before anything is computed:
an unknown section or key, a missing value, a value of the wrong type, a unit
of the wrong kind (``"3 s"`` for a length) or a value out of range raises a
``ValueError`` that names the file and the field (``system.r1``) and says
what is expected.  Values with units are converted to the unit the field
documents, so a deck may mix units freely.

The bundled decks (``tbal/data/cases/*.toml``, listed by :func:`bundled`) are
the reports' published inputs; copy one (:func:`bundled_path`) and edit it.
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
from dataclasses import dataclass, field, fields
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Mapping

import pandas as pd

from . import units as _u

__all__ = [
    "Field",
    "Schema",
    "Case",
    "unit_factor",
    "convert",
    "parse_quantity",
    "kinds",
    "schema",
    "bundled",
    "bundled_path",
    "load",
    "loads",
    "parse",
    "apply_overrides",
]

# ----------------------------------------------------------------------------- units

# symbol -> (factor to SI, dimension exponents (mass, length, time, temperature, amount))
_M, _L, _T, _K, _N = (1, 0, 0, 0, 0), (0, 1, 0, 0, 0), (0, 0, 1, 0, 0), (0, 0, 0, 1, 0), (0, 0, 0, 0, 1)
_NONE = (0, 0, 0, 0, 0)
_FORCE = (1, 1, -2, 0, 0)
_PRESSURE = (1, -1, -2, 0, 0)
_SPEED = (0, 1, -1, 0, 0)
_SYMBOLS: dict[str, tuple[float, tuple[int, ...]]] = {
    "m": (1.0, _L), "cm": (0.01, _L), "mm": (1e-3, _L), "km": (1e3, _L),
    "ft": (_u.FT_M, _L), "in": (_u.FT_M * _u.IN_FT, _L),
    "kg": (1.0, _M), "g": (1e-3, _M), "slug": (_u.SLUG_KG, _M),
    "s": (1.0, _T), "min": (60.0, _T), "h": (3600.0, _T), "hr": (3600.0, _T),
    "n": (1.0, _FORCE), "lb": (_u.LB_N, _FORCE), "lbf": (_u.LB_N, _FORCE),
    "pa": (1.0, _PRESSURE), "kpa": (1e3, _PRESSURE), "mbar": (100.0, _PRESSURE),
    "psf": (_u.PSF_PA, _PRESSURE),
    "knot": (_u.KNOT_MS, _SPEED), "knots": (_u.KNOT_MS, _SPEED), "kt": (_u.KNOT_MS, _SPEED),
    "fps": (_u.FT_M, _SPEED),
    "rad": (1.0, _NONE), "deg": (_u.DEG, _NONE), "%": (0.01, _NONE),
    "k": (1.0, _K), "mol": (1.0, _N), "kmol": (1e3, _N),
}
_TOKEN = re.compile(r"\s*(?:(?P<sym>[a-z%]+)(?P<exp>-?\d+)?|(?P<one>1)|(?P<op>[*/()]))")


def _normalize(unit: str) -> str:
    text = unit.strip().lower()
    for a, b in (("²", "2"), ("³", "3"), ("⁻¹", "-1"), ("·", "*"), ("×", "*"), ("**", ""),
                 ("^", ""), ("°", "deg"), ("per", "/")):
        text = text.replace(a, b)
    text = re.sub(r"(?<=[a-z%])\s*\.\s*(?=[a-z(])", "*", text)   # lb.ft -> lb*ft
    text = re.sub(r"(?<=[a-z%\d)])\s+(?=[a-z(])", "*", text)     # "lb ft" -> lb*ft
    text = re.sub(r"(?<=[a-z%)])-(?=[a-z(])", "*", text)          # lb-ft -> lb*ft
    return text


def unit_factor(unit: str) -> tuple[float, tuple[int, ...]]:
    """Factor to SI and dimension of a unit expression.

    Parameters
    ----------
    unit : str
        E.g. ``"ft"``, ``"slug·ft²"``, ``"lb·ft·s/rad"``, ``"slug/(ft·s)"``,
        ``"kg/m3"``, ``"knots"``; ``""`` is dimensionless.  Exponents may be
        written ``ft3``, ``ft^3`` or ``ft³``; products with ``·``, ``*``, ``.``,
        ``-`` or a space.

    Returns
    -------
    tuple
        ``(factor, dimension)``: a value in ``unit`` times ``factor`` is in SI;
        ``dimension`` is the exponent of (mass, length, time, temperature, amount).

    Raises
    ------
    ValueError
        If the expression cannot be read or uses an unknown symbol.
    """
    text = _normalize(unit)
    if text in ("", "1", "-"):
        return 1.0, _NONE
    pos = 0
    tokens: list[tuple[str, str]] = []
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read unit {unit!r} at {text[pos:]!r}")
        pos = m.end()
        if m.group("sym"):
            tokens.append(("sym", m.group("sym") + ":" + (m.group("exp") or "1")))
        elif m.group("one"):
            tokens.append(("one", "1"))
        elif m.group("op"):
            tokens.append(("op", m.group("op")))

    def expr(i: int) -> tuple[float, list[int], int]:
        factor, dim, i = term(i)
        while i < len(tokens) and tokens[i][1] in ("*", "/"):
            op = tokens[i][1]
            f2, d2, i = term(i + 1)
            sign = 1 if op == "*" else -1
            factor *= f2 ** sign
            dim = [a + sign * b for a, b in zip(dim, d2)]
        return factor, dim, i

    def term(i: int) -> tuple[float, list[int], int]:
        if i >= len(tokens):
            raise ValueError(f"cannot read unit {unit!r}: it ends early")
        kind, value = tokens[i]
        if kind == "one":
            return 1.0, list(_NONE), i + 1
        if kind == "op" and value == "(":
            f, d, j = expr(i + 1)
            if j >= len(tokens) or tokens[j][1] != ")":
                raise ValueError(f"cannot read unit {unit!r}: unbalanced parentheses")
            return f, d, j + 1
        if kind == "sym":
            sym, exp = value.split(":")
            if sym not in _SYMBOLS:
                raise ValueError(
                    f"unknown unit {sym!r} in {unit!r}; known: {', '.join(sorted(_SYMBOLS))}"
                )
            f, d = _SYMBOLS[sym]
            e = int(exp)
            return f ** e, [e * x for x in d], i + 1
        raise ValueError(f"cannot read unit {unit!r} at {value!r}")

    factor, dim, i = expr(0)
    if i != len(tokens):
        raise ValueError(f"cannot read unit {unit!r}")
    return factor, tuple(dim)


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """Convert a value between two units of the same kind.

    Parameters
    ----------
    value : float
        The value, in ``from_unit``.
    from_unit, to_unit : str
        Unit expressions (see :func:`unit_factor`).

    Returns
    -------
    float
        The value in ``to_unit``.

    Raises
    ------
    ValueError
        If the units are of different kinds (e.g. a time for a length).
    """
    f1, d1 = unit_factor(from_unit)
    f2, d2 = unit_factor(to_unit)
    if d1 != d2:
        raise ValueError(f"{from_unit!r} is not a unit of the same kind as {to_unit!r}")
    return float(value) * f1 / f2


_NUMBER = re.compile(r"^\s*([-+]?(?:\d+(?:_\d+)*\.?\d*(?:_\d+)*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def parse_quantity(value: Any, unit: str, name: str = "value") -> float:
    """Read a number in ``unit``, or a ``"<number> <unit>"`` string in any compatible unit.

    Parameters
    ----------
    value : float, int or str
        A bare number (taken to be in ``unit``) or a string such as ``"21.7 m"``.
    unit : str
        The unit the result is expressed in.
    name : str
        Name used in error messages.

    Returns
    -------
    float
        The value in ``unit``.

    Raises
    ------
    ValueError
        If the value is not a number, its unit cannot be read, or its unit is
        of another kind than ``unit``.
    """
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a number in {unit or 'no unit'}, got {value!r}")
    if isinstance(value, (int, float)):
        out = float(value)
    elif isinstance(value, str):
        m = _NUMBER.match(value)
        if not m:
            raise ValueError(
                f"{name} must be a number or '<number> <unit>' in {unit or 'no unit'}, got {value!r}"
            )
        number, given = float(m.group(1).replace("_", "")), m.group(2)
        if not given:
            out = number
        else:
            try:
                out = convert(number, given, unit)
            except ValueError as exc:
                raise ValueError(
                    f"{name}: wrong unit {given!r}; expected {unit or 'a pure number'} "
                    f"or a unit of the same kind ({exc})"
                ) from None
    else:
        raise ValueError(f"{name} must be a number in {unit or 'no unit'}, got {value!r}")
    if not math.isfinite(out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


# ----------------------------------------------------------------------------- schemas


@dataclass(frozen=True)
class Field:
    """One input of a deck.

    Parameters
    ----------
    name : str
        Key in its section (the argument name of the function it feeds).
    unit : str
        Unit of a numeric field (``""`` for a pure number); ignored otherwise.
    type : {"float", "int", "str", "bool"}
        Value type.
    required : bool
        Whether the deck must give it.
    default : object
        Value used when it is not required and absent (None: not passed on).
    choices : tuple
        Allowed values, if limited.
    lo, hi : float, optional
        Inclusive bounds of a numeric value, in ``unit``.
    help : str
        What the field is.
    """

    name: str
    unit: str = ""
    type: str = "float"
    required: bool = True
    default: Any = None
    choices: tuple = ()
    lo: float | None = None
    hi: float | None = None
    help: str = ""

    def read(self, value: Any, where: str) -> Any:
        """Validate and convert one value of this field.

        Parameters
        ----------
        value : object
            As read from TOML.
        where : str
            The field's full name for messages, e.g. ``"system.r1"``.

        Returns
        -------
        object
            The value, numbers in :attr:`unit`.

        Raises
        ------
        ValueError
            Naming ``where`` and what is expected.
        """
        if self.type == "float":
            out: Any = parse_quantity(value, self.unit, where)
        elif self.type == "int":
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"{where} must be an integer, got {value!r}")
            out = int(value)
        elif self.type == "str":
            if not isinstance(value, str):
                raise ValueError(f"{where} must be a string, got {value!r}")
            out = value
        elif self.type == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{where} must be true or false, got {value!r}")
            out = value
        else:  # pragma: no cover - schema error
            raise TypeError(f"field {where} has unknown type {self.type!r}")
        if self.choices and out not in self.choices:
            raise ValueError(f"{where} must be one of {list(self.choices)}, got {out!r}")
        unit = f" {self.unit}" if self.unit else ""
        if self.lo is not None and out < self.lo:
            raise ValueError(f"{where} must be >= {self.lo:g}{unit}, got {out:g}{unit}")
        if self.hi is not None and out > self.hi:
            raise ValueError(f"{where} must be <= {self.hi:g}{unit}, got {out:g}{unit}")
        return out


@dataclass(frozen=True)
class Schema:
    """What a kind of deck contains and what it builds.

    Parameters
    ----------
    kind : str
        The ``case.kind`` value.
    description : str
        One line.
    sections : tuple of (str, tuple of Field)
        Sections in deck order, each with its fields.
    build : callable
        ``build(values) -> object`` with ``values`` the validated
        ``{section: {field: value}}``.
    """

    kind: str
    description: str
    sections: tuple[tuple[str, tuple[Field, ...]], ...]
    build: Callable[[dict[str, dict[str, Any]]], Any]

    def section(self, name: str) -> tuple[Field, ...]:
        """The fields of one section.

        Parameters
        ----------
        name : str
            Section name.

        Returns
        -------
        tuple of Field

        Raises
        ------
        KeyError
            If the kind has no such section.
        """
        return dict(self.sections)[name]


def _suggest(word: str, options: list[str]) -> str:
    close = difflib.get_close_matches(word, options, n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _r4_schema() -> Schema:
    from . import highalt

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
    from dataclasses import MISSING

    return f.default is MISSING and f.default_factory is MISSING


def _r3_schema() -> Schema:
    from . import tethered_inputs as ti

    runs = tuple(int(r) for r in ti.FLIGHT_TEST_RUNS)
    system = (
        Field("run", type="int", choices=runs, help="White Sands release test"),
        Field("n_links", type="int", required=False, default=3, lo=1, help="tether links"),
        Field("wind_scale", required=False, default=1.0, lo=0.0, help="factor on the wind"),
        Field("tether_length_ft", "ft", required=False, lo=0.0, help="tether length override"),
    )
    return Schema(
        "r3_flight_test",
        "R3 tethered balloon of one White Sands run (tbal.tethered_inputs.flight_test_system)",
        (("system", system),),
        lambda v: ti.flight_test_system(**v["system"]),
    )


def _r1_schema() -> Schema:
    from . import shapes, sizing

    system = (
        Field("shape", type="str", choices=tuple(shapes.names()), help="balloon shape"),
        Field("volume_ft3", "ft³", lo=0.0, help="hull volume"),
        Field("altitude_ft", "ft", lo=0.0, hi=60000.0, help="design (float) altitude"),
        Field("payload_lb", "lb", lo=0.0, help="payload weight"),
        Field("tether_kind", type="str", choices=tuple(sizing.TETHER_KINDS),
              help="tether construction"),
        Field("operating_time_hr", "hr", required=False, lo=0.0,
              help="time at altitude (battery sizing)"),
        Field("amgal_shortfall", required=False, lo=0.0, hi=0.1,
              help="fraction a listed Amgal size may fall short of SF x T"),
    )
    return Schema(
        "r1_system",
        "R1 balloon/cable system: a Table XII row and its cable (tbal.sizing.system)",
        (("system", system),),
        lambda v: sizing.system(**v["system"]),
    )


def _suffix_unit(name: str) -> str:
    for suffix, unit in (("_kg_m2", "kg·m²"), ("_kg", "kg"), ("_m", "m")):
        if name.endswith(suffix):
            return unit
    return ""


def _r2_schema() -> Schema:
    from . import langley

    specs = tuple(
        Field(f.name, _suffix_unit(f.name), lo=0.0)
        for f in fields(langley.MassComponents)
    )
    return Schema(
        "r2_balloon",
        "R2 7.64 m balloon: structure, gas and apparent-mass properties (tbal.langley.MassComponents)",
        (("mass", specs),),
        lambda v: langley.MassComponents(**v["mass"]),
    )


_SCHEMAS: dict[str, Callable[[], Schema]] = {
    "r2_balloon": _r2_schema,
    "r1_system": _r1_schema,
    "r3_flight_test": _r3_schema,
    "r4_linked_balloon": _r4_schema,
}

_CASE_FIELDS = (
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
            f"case.kind: unknown kind {kind!r}{_suggest(kind, list(_SCHEMAS))}; "
            f"known kinds: {', '.join(kinds())}"
        )
    return _SCHEMAS[kind]()


# ----------------------------------------------------------------------------- cases


@dataclass(frozen=True)
class Case:
    """A validated input deck.

    Parameters
    ----------
    kind : str
        Kind of deck (see :func:`kinds`).
    name : str
        Short name.
    source : str
        Where the inputs come from (report and table).
    description : str
        What the case is.
    values : dict
        ``{section: {field: value}}``, numbers in each field's documented unit;
        optional fields the deck leaves out are absent.
    path : str
        The file it was read from (``"<string>"`` if none).
    """

    kind: str
    name: str
    source: str
    description: str
    values: dict = field(default_factory=dict)
    path: str = "<string>"

    def section(self, name: str) -> dict[str, Any]:
        """The values of one section, ready to pass as keyword arguments.

        Parameters
        ----------
        name : str
            Section name.

        Returns
        -------
        dict
        """
        return dict(self.values[name])

    def build(self) -> Any:
        """Construct the ``tbal`` object(s) the deck describes.

        Returns
        -------
        object
            Per kind: ``r4_linked_balloon`` → :class:`tbal.highalt.LinkedBalloonSystem`;
            ``r3_flight_test`` → :class:`tbal.tethered_inputs.TetheredBalloon`;
            ``r1_system`` → :class:`tbal.sizing.SystemSummary`;
            ``r2_balloon`` → :class:`tbal.langley.MassComponents` (combine it with
            :func:`tbal.langley.combine`).

        Raises
        ------
        ValueError
            If the owning module rejects the inputs; the message names the deck.
        """
        try:
            return schema(self.kind).build(self.values)
        except ValueError as exc:
            raise ValueError(f"{self.path}: {exc}") from None

    def to_frame(self) -> pd.DataFrame:
        """Every input with its unit.

        Returns
        -------
        pandas.DataFrame
            Columns ``section, field, value, unit``.
        """
        sch = schema(self.kind)
        rows = []
        for sec, specs in sch.sections:
            for spec in specs:
                if spec.name in self.values.get(sec, {}):
                    unit = spec.unit if spec.type == "float" else ""
                    rows.append((sec, spec.name, self.values[sec][spec.name], unit))
        return pd.DataFrame(rows, columns=["section", "field", "value", "unit"])


def _read_section(data: Any, specs: tuple[Field, ...], section: str, where: str) -> dict[str, Any]:
    if not isinstance(data, Mapping):
        raise ValueError(f"{where}: [{section}] must be a table of fields, got {data!r}")
    names = [s.name for s in specs]
    for key in data:
        if key not in names:
            raise ValueError(
                f"{where}: unknown field {section}.{key}{_suggest(key, names)}; "
                f"[{section}] has: {', '.join(names)}"
            )
    out: dict[str, Any] = {}
    for spec in specs:
        full = f"{section}.{spec.name}"
        if spec.name in data:
            try:
                out[spec.name] = spec.read(data[spec.name], full)
            except ValueError as exc:
                raise ValueError(f"{where}: {exc}") from None
        elif spec.required:
            unit = f" ({spec.unit})" if spec.type == "float" and spec.unit else ""
            raise ValueError(f"{where}: missing field {full}{unit}: {spec.help or spec.type}")
        elif spec.default is not None:
            out[spec.name] = spec.default
    return out


def parse(data: Mapping[str, Any], path: str = "<string>") -> Case:
    """Validate a deck already read from TOML.

    Parameters
    ----------
    data : mapping
        The parsed TOML document.
    path : str
        Where it came from, for messages.

    Returns
    -------
    Case

    Raises
    ------
    ValueError
        For an unknown or missing section or field, a wrong type or unit, or a
        value out of range; the message names the file and the field.
    """
    if "case" not in data:
        raise ValueError(f"{path}: missing section [case] (with kind = one of {list(kinds())})")
    head = _read_section(data["case"], _CASE_FIELDS, "case", path)
    try:
        sch = schema(head["kind"])
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    known = ["case"] + [s for s, _ in sch.sections]
    for key in data:
        if key not in known:
            raise ValueError(
                f"{path}: unknown section [{key}]{_suggest(key, known)}; "
                f"a {sch.kind} deck has: {', '.join(f'[{k}]' for k in known)}"
            )
    values = {}
    for sec, specs in sch.sections:
        if sec not in data:
            raise ValueError(f"{path}: missing section [{sec}]")
        values[sec] = _read_section(data[sec], specs, sec, path)
    return Case(head["kind"], head["name"], head["source"], head["description"], values, path)


def loads(text: str, path: str = "<string>") -> Case:
    """Validate a deck given as TOML text.

    Parameters
    ----------
    text : str
        TOML.
    path : str
        Where it came from, for messages.

    Returns
    -------
    Case

    Raises
    ------
    ValueError
        For invalid TOML or an invalid deck (see :func:`parse`).
    """
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{path}: not valid TOML: {exc}") from None
    return parse(data, path)


def bundled() -> tuple[str, ...]:
    """Names of the decks shipped with ``tbal`` (``tbal/data/cases/*.toml``).

    Returns
    -------
    tuple of str
        File stems, sorted.
    """
    folder = resources.files("tbal") / "data" / "cases"
    return tuple(sorted(e.name[:-5] for e in folder.iterdir() if e.name.endswith(".toml")))


def bundled_path(name: str) -> Path:
    """The file of a bundled deck (copy it to make your own).

    Parameters
    ----------
    name : str
        A name from :func:`bundled`.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ValueError
        If there is no such deck (the message lists them).
    """
    if name not in bundled():
        raise ValueError(
            f"no bundled case {name!r}{_suggest(name, list(bundled()))}; "
            f"bundled: {', '.join(bundled())}"
        )
    return Path(str(resources.files("tbal") / "data" / "cases" / f"{name}.toml"))


def _toml_value(text: Any) -> Any:
    if not isinstance(text, str):
        return text
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def apply_overrides(data: Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of a parsed deck with some fields replaced.

    Parameters
    ----------
    data : mapping
        The parsed TOML document.
    overrides : mapping of str to object
        ``"section.field"`` → new value; text is read as a TOML value when it
        is one (``"3"``, ``"2.5"``, ``"true"``, ``'"21 m"'``), else taken as a
        string (``"21 m"``).

    Returns
    -------
    dict
        The new document (validate it with :func:`parse`).

    Raises
    ------
    ValueError
        If a key is not of the form ``section.field``.
    """
    out = {k: dict(v) if isinstance(v, Mapping) else v for k, v in data.items()}
    for key, value in overrides.items():
        section, dot, name = str(key).partition(".")
        if not dot or not section or not name:
            raise ValueError(f"override {key!r} must be written section.field (e.g. system.m3)")
        out.setdefault(section, {})
        if not isinstance(out[section], dict):
            raise ValueError(f"override {key!r}: [{section}] is not a table")
        out[section][name] = _toml_value(value)
    return out


def load(source: str | Path, overrides: Mapping[str, Any] | None = None) -> Case:
    """Read and validate a deck from a file, or a bundled deck by name.

    Parameters
    ----------
    source : str or pathlib.Path
        A path to a ``.toml`` file, or the name of a bundled deck
        (e.g. ``"r4_lacate"``).
    overrides : mapping of str to object, optional
        Fields to change before validation, ``{"section.field": value}``
        (see :func:`apply_overrides`).

    Returns
    -------
    Case

    Raises
    ------
    FileNotFoundError
        If a path ending in ``.toml`` does not exist.
    ValueError
        If the deck is invalid, or ``source`` is neither a file nor a bundled name.
    """
    path = Path(source)
    if path.suffix == ".toml" or path.exists():
        if not path.is_file():
            raise FileNotFoundError(f"no case file {path}")
    else:
        path = bundled_path(str(source))
    text = path.read_text(encoding="utf-8")
    if not overrides:
        return loads(text, str(path))
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{path}: not valid TOML: {exc}") from None
    return parse(apply_overrides(data, overrides), str(path))
