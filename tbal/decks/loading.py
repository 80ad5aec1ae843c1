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

What each kind of deck holds is :mod:`tbal.decks.schemas`; the unit parser is
:mod:`tbal.units` (:func:`tbal.units.parse_quantity`).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from .schemas import CASE_FIELDS, Field, did_you_mean, kinds, schema

__all__ = [
    "Case",
    "bundled",
    "bundled_path",
    "load",
    "loads",
    "parse",
    "apply_overrides",
]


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
            ``r3_flight_test`` → :class:`tbal.tethered.TetheredBalloon`;
            ``r1_system`` → :class:`tbal.sizing.SystemSummary`;
            ``r2_balloon`` → :class:`tbal.langley.MassComponents` (combine it with
            :func:`tbal.langley.combine`); ``tethered_balloon`` →
            :class:`tbal.tethered.BuiltBalloon`.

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
                    unit = spec.unit if spec.type in ("float", "floats") else ""
                    rows.append((sec, spec.name, self.values[sec][spec.name], unit))
        return pd.DataFrame(rows, columns=["section", "field", "value", "unit"])


def _read_section(data: Any, specs: tuple[Field, ...], section: str, where: str) -> dict[str, Any]:
    if not isinstance(data, Mapping):
        raise ValueError(f"{where}: [{section}] must be a table of fields, got {data!r}")
    names = [s.name for s in specs]
    for key in data:
        if key not in names:
            raise ValueError(
                f"{where}: unknown field {section}.{key}{did_you_mean(key, names)}; "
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
            unit = f" ({spec.unit})" if spec.type in ("float", "floats") and spec.unit else ""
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
    head = _read_section(data["case"], CASE_FIELDS, "case", path)
    try:
        sch = schema(head["kind"])
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    known = ["case"] + [s for s, _ in sch.sections]
    for key in data:
        if key not in known:
            raise ValueError(
                f"{path}: unknown section [{key}]{did_you_mean(key, known)}; "
                f"a {sch.kind} deck has: {', '.join(f'[{k}]' for k in known)}"
            )
    values = {}
    for sec, specs in sch.sections:
        if sec not in data and sec not in sch.optional_sections:
            raise ValueError(f"{path}: missing section [{sec}]")
        values[sec] = _read_section(data.get(sec, {}), specs, sec, path)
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
    return parse(_read_toml(text, path), path)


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
            f"no bundled case {name!r}{did_you_mean(name, list(bundled()))}; "
            f"bundled: {', '.join(bundled())}"
        )
    return Path(str(resources.files("tbal") / "data" / "cases" / f"{name}.toml"))


def _read_toml(text: str, path: str) -> dict[str, Any]:
    """Parse TOML text; invalid or too deeply nested text is a ``ValueError`` naming ``path``."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:
        raise ValueError(f"{path}: not a deck: arrays or tables nested too deeply to read "
                         "(a deck's values are numbers, strings or flat lists)") from None


def _toml_value(text: Any) -> Any:
    if not isinstance(text, str):
        return text
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text
    except RecursionError:
        raise ValueError(f"the value {text[:20]}... is nested too deeply to read (a deck's "
                         "values are numbers, strings or flat lists)") from None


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
        try:
            out[section][name] = _toml_value(value)
        except ValueError as exc:
            raise ValueError(f"{key}: {exc}") from None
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
        If the deck is invalid or not UTF-8 text, or ``source`` is neither a
        file nor a bundled name.
    """
    path = Path(source)
    if path.suffix == ".toml" or path.exists():
        if not path.is_file():
            raise FileNotFoundError(f"no case file {path}")
    else:
        path = bundled_path(str(source))
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(
            f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start}); save the deck as UTF-8"
        ) from None
    if not overrides:
        return loads(text, str(path))
    return parse(apply_overrides(_read_toml(text, str(path)), overrides), str(path))
