"""What a chapter offers a rerun: the chapters, their ``parameters`` cells, value conversion.

Every chapter's first code cell is tagged ``parameters``; each assignment
there is one input a reader may change, read with papermill's own parser
(:func:`papermill.inspect_notebook`, so what is listed is what papermill can
set), and its comment declares the unit in square brackets::

    reader_altitude_ft = 7500.0  # [ft] an altitude of your own
    k2_lb_ft_rad = 250.0  # [lb·ft/rad] suspension connector torsional stiffness
    run = 3  # [-] flight-test run, 1..5

Values given as text are converted to the type of the default
(:func:`coerce`), and names are checked against the cell
(:func:`check_parameters`) before anything runs.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

__all__ = [
    "Parameter",
    "book_dir",
    "chapters",
    "find_chapter",
    "parameters",
    "parameters_frame",
    "declared_unit",
    "default_value",
    "describe",
    "coerce",
    "check_parameters",
]


@dataclass(frozen=True)
class Parameter:
    """One entry of a chapter's ``parameters`` cell.

    Parameters
    ----------
    name : str
        Variable name (the unit's abbreviation in the name, e.g. ``altitude_ft``).
    default : object
        The value the cell assigns (a Python literal), or its source text if
        it is not a literal.
    type_name : str
        Type of the default, e.g. ``"float"``, or the annotation papermill infers.
    help : str
        The comment after the assignment, without its declared unit.
    unit : str or None
        The unit the comment declares (``"lb·ft/rad"``; ``""`` for a pure
        number), or None if it declares none.
    """

    name: str
    default: Any
    type_name: str
    help: str = ""
    unit: str | None = None




def book_dir() -> Path:
    """The ``book/`` folder of the checkout ``tbal`` is installed from.

    Returns
    -------
    pathlib.Path
        ``<checkout>/book`` if it exists, else ``./book``.
    """
    here = Path(__file__).resolve().parents[2] / "book"
    return here if here.is_dir() else Path.cwd() / "book"


def chapters(root: Path | None = None) -> list[str]:
    """Every chapter notebook of the book, as names relative to ``book/``.

    Parameters
    ----------
    root : pathlib.Path, optional
        The book folder; :func:`book_dir` by default.

    Returns
    -------
    list of str
        E.g. ``["r1/s1_introduction", "scorecard"]``, sorted.
    """
    root = book_dir() if root is None else Path(root)
    return sorted(
        p.relative_to(root).with_suffix("").as_posix()
        for p in root.rglob("*.ipynb")
        if ".ipynb_checkpoints" not in p.parts and "_build" not in p.parts
    )


def find_chapter(name: str | Path, root: Path | None = None) -> Path:
    """Resolve a chapter name to its notebook.

    Parameters
    ----------
    name : str or pathlib.Path
        A path to an ``.ipynb`` file, or a chapter name relative to ``book/``
        with or without the extension (``r1/s1_introduction``,
        ``book/r1/s1_introduction``), or a file stem that is unique in the book
        (``s1_introduction``).
    root : pathlib.Path, optional
        The book folder; :func:`book_dir` by default.

    Returns
    -------
    pathlib.Path
        The notebook.

    Raises
    ------
    FileNotFoundError
        If no chapter matches; the message lists the chapters.
    ValueError
        If a stem matches several chapters.
    """
    root = book_dir() if root is None else Path(root)
    text = str(name)
    direct = Path(text)
    candidates = [direct, direct.with_suffix(".ipynb")]
    rel = text[len("book/"):] if text.startswith("book/") else text
    candidates += [root / rel, (root / rel).with_suffix(".ipynb")]
    for c in candidates:
        if c.suffix == ".ipynb" and c.is_file():
            return c
    stem = Path(rel).with_suffix("").name
    matches = [c for c in chapters(root) if Path(c).name == stem]
    if len(matches) == 1:
        return (root / matches[0]).with_suffix(".ipynb")
    if len(matches) > 1:
        raise ValueError(f"chapter {text!r} is ambiguous: {matches}")
    raise FileNotFoundError(
        f"no chapter {text!r} in {root}; chapters: {', '.join(chapters(root)) or '(none)'}"
    )


def parameters(chapter: str | Path) -> dict[str, Parameter]:
    """The parameters a chapter declares in its ``parameters`` cell.

    Parameters
    ----------
    chapter : str or pathlib.Path
        Chapter name or notebook path (see :func:`find_chapter`).

    Returns
    -------
    dict of str to Parameter
        In the cell's order.

    Raises
    ------
    ValueError
        If the notebook has no cell tagged ``parameters``, or that cell
        assigns a name papermill's parser does not find (papermill could not
        set it; the message names the line), or is not valid Python.
    """
    import logging

    import papermill

    path = find_chapter(chapter)
    logger = logging.getLogger("papermill")
    level = logger.level
    logger.setLevel(logging.ERROR)  # its "Unable to parse line" becomes the error below
    try:
        found = papermill.inspect_notebook(str(path))
    finally:
        logger.setLevel(level)
    source = _parameters_source(path)
    if source is None:
        raise ValueError(f"{path} has no code cell tagged 'parameters'")
    _check_all_found(path, source, found)
    out = {}
    for name, info in found.items():
        source = str(info.get("default", ""))
        try:
            default = default_value(source)
            type_name = type(default).__name__
        except ValueError:
            default = source
            type_name = str(info.get("inferred_type_name", "None"))
        unit, text = declared_unit(str(info.get("help", "")))
        out[name] = Parameter(name, default, type_name, text, unit)
    return out


_ARITHMETIC = {ast.Add: float.__add__, ast.Sub: float.__sub__, ast.Mult: float.__mul__,
               ast.Div: float.__truediv__}


def default_value(source: str) -> Any:
    """The value a parameter's assignment gives: a Python literal or plain arithmetic on numbers.

    Parameters
    ----------
    source : str
        The right-hand side of the assignment (``"250.0"``, ``"[1, 2]"``,
        ``"5.0 / 3.0"``).

    Returns
    -------
    object
        The value (``5.0 / 3.0`` gives the float 1.666…).

    Raises
    ------
    ValueError
        If the source is neither a literal nor ``+ - * /`` on number literals.
    """
    try:
        return ast.literal_eval(source)
    except (ValueError, SyntaxError):
        pass

    def value(node: ast.AST) -> float:
        if isinstance(node, ast.Constant) and type(node.value) in (int, float):
            return float(node.value)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = value(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and type(node.op) in _ARITHMETIC:
            return _ARITHMETIC[type(node.op)](value(node.left), value(node.right))
        raise ValueError(f"not a literal or arithmetic on numbers: {source!r}")

    try:
        tree = ast.parse(source.strip(), mode="eval")
        return value(tree.body)
    except (SyntaxError, ZeroDivisionError, RecursionError):
        raise ValueError(f"not a literal or arithmetic on numbers: {source!r}") from None


def _parameters_source(path: Path) -> str | None:
    """The source of the first code cell tagged ``parameters``, or None."""
    import nbformat

    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.get("cell_type") == "code" and "parameters" in cell.get("metadata", {}).get("tags", []):
            return cell.source
    return None


def _check_all_found(path: Path, source: str, found: Mapping[str, Any]) -> None:
    """Every name the cell assigns at its top level must be one papermill found."""
    try:
        tree = ast.parse(source)
    except SyntaxError as exc:
        raise ValueError(f"{path}: the parameters cell is not valid Python "
                         f"(line {exc.lineno}: {exc.msg})") from None
    lines = source.splitlines()
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else (
            [node.target] if isinstance(node, (ast.AnnAssign, ast.AugAssign)) else [])
        names = [n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)]
        missed = [n for n in names if n not in found]
        if missed:
            raise ValueError(
                f"{path}: papermill cannot read line {node.lineno} of the parameters cell "
                f"({lines[node.lineno - 1].strip()!r}), so it could not set "
                f"{', '.join(missed)}; write one 'name = value  # [unit] help' per line, "
                "with no '=' in the comment"
            )


def parameters_frame(chapter: str | Path) -> pd.DataFrame:
    """A chapter's parameters as a table.

    Parameters
    ----------
    chapter : str or pathlib.Path
        Chapter name or notebook path.

    Returns
    -------
    pandas.DataFrame
        Columns ``name, type, default, unit, help``: the unit is the one the
        assignment's comment declares (:func:`declared_unit`; empty for a pure
        number or an undeclared one), the help the rest of that comment or,
        without one, a description made from the name.
    """
    rows = [(p.name, p.type_name, repr(p.default), p.unit or "", p.help or describe(p.name))
            for p in parameters(chapter).values()]
    return pd.DataFrame(rows, columns=["name", "type", "default", "unit", "help"])


#: a unit declared at the start of a parameter's comment: ``# [lb·ft/rad] stiffness``.
_DECLARED = re.compile(r"^\[(?P<unit>[^\]]*)\]\s*(?P<rest>.*)$", re.DOTALL)


def declared_unit(comment: str) -> tuple[str | None, str]:
    """Split a parameter's comment into its declared unit and its description.

    A chapter declares a parameter's unit in square brackets at the start of
    the comment on its assignment line (``k2_lb_ft_rad = 250.0  # [lb·ft/rad]
    connector stiffness``), in the notation of :func:`tbal.units.unit_factor`;
    ``[-]`` declares a pure number.

    Parameters
    ----------
    comment : str
        The comment after the assignment (papermill's ``help``), without ``#``.

    Returns
    -------
    unit : str or None
        The declared unit, ``""`` for ``[-]``, or None if the comment
        declares none.
    description : str
        The rest of the comment.
    """
    text = comment.strip()
    m = _DECLARED.match(text)
    if m is None:
        return None, text
    unit = m.group("unit").strip()
    return ("" if unit == "-" else unit), m.group("rest").strip()


def describe(name: str) -> str:
    """A readable description of a parameter from its name (``reader_altitude_ft`` → ``reader altitude ft``).

    Parameters
    ----------
    name : str
        Parameter name.

    Returns
    -------
    str
        Used as the ``help`` of a parameter without a comment of its own.
    """
    return name.replace("_", " ").strip()


_TRUE = {"true", "yes", "1", "on"}
_FALSE = {"false", "no", "0", "off"}


def coerce(param: Parameter, value: Any) -> Any:
    """Convert a value (often command-line text) to the type of a parameter's default.

    Parameters
    ----------
    param : Parameter
        The chapter's parameter.
    value : object
        The new value; text is parsed, other objects are type-checked.

    Returns
    -------
    object
        The converted value.

    Raises
    ------
    ValueError
        If the value cannot be read as the parameter's type; the message names
        the parameter, its type and its default.
    """
    default = param.default
    expected = type(default)

    def fail() -> ValueError:
        return ValueError(
            f"parameter {param.name!r} expects a {expected.__name__} "
            f"(default {default!r}), got {value!r}"
        )

    if isinstance(default, bool):
        if isinstance(value, bool):
            return value
        text = str(value).strip().lower()
        if text in _TRUE:
            return True
        if text in _FALSE:
            return False
        raise fail()
    if isinstance(default, (int, float)):
        if isinstance(value, bool):
            raise fail()
        try:
            number = float(value) if isinstance(value, str) else value
        except ValueError:
            raise fail() from None
        if not isinstance(number, (int, float)):
            raise fail()
        if isinstance(default, int):
            if float(number) != int(number):
                raise fail()
            return int(number)
        return float(number)
    if isinstance(default, str):
        return str(value)
    if isinstance(default, (list, tuple, dict)):
        parsed = value
        if isinstance(value, str):
            try:
                parsed = ast.literal_eval(value)
            except (ValueError, SyntaxError):
                raise fail() from None
        if isinstance(default, (list, tuple)) and isinstance(parsed, (list, tuple)):
            return expected(parsed)
        if isinstance(default, dict) and isinstance(parsed, dict):
            return parsed
        raise fail()
    # default is None or not a literal: take a Python literal if it is one, else text
    if isinstance(value, str):
        try:
            return ast.literal_eval(value)
        except (ValueError, SyntaxError):
            return value
    return value


def check_parameters(chapter: str | Path, values: Mapping[str, Any]) -> dict[str, Any]:
    """Validate new parameter values against a chapter's ``parameters`` cell.

    Parameters
    ----------
    chapter : str or pathlib.Path
        Chapter name or notebook path.
    values : mapping of str to object
        New values by name.

    Returns
    -------
    dict
        The values converted to the defaults' types.

    Raises
    ------
    ValueError
        If a name is not a parameter of the chapter (the message lists the valid
        names) or a value cannot be converted.
    """
    declared = parameters(chapter)
    unknown = [k for k in values if k not in declared]
    if unknown:
        valid = ", ".join(f"{p.name} (default {p.default!r})" for p in declared.values())
        raise ValueError(
            f"{find_chapter(chapter).name} has no parameter {', '.join(map(repr, unknown))}; "
            f"valid parameters: {valid or '(none)'}"
        )
    return {k: coerce(declared[k], v) for k, v in values.items()}
