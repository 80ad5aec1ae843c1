"""Unit conversions: named constants and the unit-expression parser.

This is the only place in :mod:`tbal` where conversion factors live.  Every
constant converts *from* the unit in its name *to* SI, e.g. ``FT_M`` metres
per foot, so ``length_m = length_ft * FT_M``.

The parser reads unit expressions as written in the reports and in input
decks (``"slug·ft²"``, ``"lb·ft·s/rad"``, ``"kg/m3"``, ``"knots"``):
:func:`unit_factor` gives an expression's factor to SI and its dimension,
:func:`convert` converts a value between two units of the same kind, and
:func:`parse_quantity` reads a bare number or a ``"<number> <unit>"`` string.
"""

from __future__ import annotations

import math
import re
from typing import Any

__all__ = [
    "FT_M",
    "IN_FT",
    "LB_N",
    "SLUG_KG",
    "KNOT_FPS",
    "KNOT_MS",
    "PSF_PA",
    "G0_MS2",
    "G0_FPS2",
    "SLUG_FT3_KG_M3",
    "DEG",
    "kelvin_to_rankine",
    "unit_factor",
    "convert",
    "parse_quantity",
]

#: metres per international foot (exact).
FT_M: float = 0.3048
#: feet per inch (exact).
IN_FT: float = 1.0 / 12.0
#: newtons per pound-force (exact, from the avoirdupois pound and g0).
LB_N: float = 4.4482216152605
#: standard gravity, m/s^2 (exact).
G0_MS2: float = 9.80665
#: standard gravity, ft/s^2.
G0_FPS2: float = G0_MS2 / FT_M
#: kilograms per slug (1 lbf s^2 / ft).
SLUG_KG: float = LB_N / FT_M
#: feet per second per knot (1 knot = 1852 m / 3600 s).
KNOT_FPS: float = 1852.0 / 3600.0 / FT_M
#: metres per second per knot.
KNOT_MS: float = 1852.0 / 3600.0
#: pascals per pound-force per square foot.
PSF_PA: float = LB_N / FT_M**2
#: kg/m^3 per slug/ft^3.
SLUG_FT3_KG_M3: float = SLUG_KG / FT_M**3
#: radians per degree.
DEG: float = 3.141592653589793 / 180.0


def kelvin_to_rankine(temperature_k: float) -> float:
    """Convert a temperature from kelvin to degrees Rankine.

    Parameters
    ----------
    temperature_k : float or array_like
        Absolute temperature, K.

    Returns
    -------
    float or ndarray
        Absolute temperature, °R.
    """
    return temperature_k * 1.8


# ----------------------------------------------------------------------------- unit parser

# symbol -> (factor to SI, dimension exponents (mass, length, time, temperature, amount))
_M, _L, _T, _K, _N = (1, 0, 0, 0, 0), (0, 1, 0, 0, 0), (0, 0, 1, 0, 0), (0, 0, 0, 1, 0), (0, 0, 0, 0, 1)
_NONE = (0, 0, 0, 0, 0)
_FORCE = (1, 1, -2, 0, 0)
_PRESSURE = (1, -1, -2, 0, 0)
_SPEED = (0, 1, -1, 0, 0)
_SYMBOLS: dict[str, tuple[float, tuple[int, ...]]] = {
    "m": (1.0, _L), "cm": (0.01, _L), "mm": (1e-3, _L), "km": (1e3, _L),
    "ft": (FT_M, _L), "in": (FT_M * IN_FT, _L),
    "kg": (1.0, _M), "g": (1e-3, _M), "slug": (SLUG_KG, _M),
    "s": (1.0, _T), "min": (60.0, _T), "h": (3600.0, _T), "hr": (3600.0, _T),
    "n": (1.0, _FORCE), "lb": (LB_N, _FORCE), "lbf": (LB_N, _FORCE),
    "pa": (1.0, _PRESSURE), "kpa": (1e3, _PRESSURE), "mbar": (100.0, _PRESSURE),
    "psf": (PSF_PA, _PRESSURE),
    "knot": (KNOT_MS, _SPEED), "knots": (KNOT_MS, _SPEED), "kt": (KNOT_MS, _SPEED),
    "fps": (FT_M, _SPEED),
    "rad": (1.0, _NONE), "deg": (DEG, _NONE), "%": (0.01, _NONE),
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
                raise ValueError(_wrong_unit(name, number, given, unit, exc)) from None
    else:
        raise ValueError(f"{name} must be a number in {unit or 'no unit'}, got {value!r}")
    if not math.isfinite(out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


#: names of the kinds of quantity, for messages: dimension -> "a length".
_KINDS: dict[tuple[int, ...], str] = {
    _L: "a length", _M: "a mass", _T: "a time", _FORCE: "a force", _PRESSURE: "a pressure",
    _SPEED: "a speed", _NONE: "a pure number (or an angle)", _K: "a temperature",
    _N: "an amount of substance", (0, 2, 0, 0, 0): "an area", (0, 3, 0, 0, 0): "a volume",
    (1, -3, 0, 0, 0): "a density", (1, 2, 0, 0, 0): "a moment of inertia",
    (1, 2, -2, 0, 0): "a moment", (0, 1, -2, 0, 0): "an acceleration",
    (0, 0, -1, 0, 0): "a rate", (1, 0, -2, 0, 0): "a stiffness (force per length)",
}


def _kind(unit: str) -> str | None:
    try:
        return _KINDS.get(unit_factor(unit)[1])
    except ValueError:
        return None


def _wrong_unit(name: str, number: float, given: str, unit: str, exc: Exception) -> str:
    """The message of a value whose unit is unreadable or of another kind than the field's."""
    want, got = _kind(unit), _kind(given)
    if got is None or want is None:
        return (f"{name}: wrong unit {given!r}; expected {unit or 'a pure number'} "
                f"or a unit of the same kind ({exc})")
    field = f"{want} in {unit}" + (" (lbf)" if unit.strip().lower() == "lb" else "")
    text = f"{name}: wrong unit {given!r}: {given} is {got}; the field is {field}"
    f_given, d_given = unit_factor(given)
    f_want, d_want = unit_factor(unit)
    if d_given == _M and d_want == _FORCE:
        weight = number * f_given * G0_MS2 / f_want
        text += (f"; a mass of {number:g} {given} weighs {weight:.6g} {unit} at standard "
                 f'gravity: give "{weight:.6g} {unit}"')
    elif d_given == _FORCE and d_want == _M:
        mass = number * f_given / G0_MS2 / f_want
        text += (f"; a weight of {number:g} {given} is a mass of {mass:.6g} {unit} at "
                 f'standard gravity: give "{mass:.6g} {unit}"')
    return text
