"""Rerun a chapter of the book with new inputs.

Every chapter's first code cell is tagged ``parameters`` and holds the inputs
a reader may change, with units in their names (``altitude_ft = 5000.0``).
:func:`rerun` executes a chapter with papermill, overriding some of them, and
writes the executed notebook and a standalone HTML page of it (made by
:func:`tbal.booktools.standalone.to_html`)::

    from tbal.booktools.rerun import rerun
    result = rerun("r1/s1_introduction", {"reader_altitude_ft": 8000.0}, "out/")

The same from a shell:
``python -m tbal rerun r1/s1_introduction -p reader_altitude_ft 8000``, or with
papermill itself:
``papermill book/r1/s1_introduction.ipynb out.ipynb -p reader_altitude_ft 8000``.

Names are checked against the chapter's parameters cell before anything runs
(an unknown name raises a ValueError listing the valid ones), and values
given as text are converted to the type of the chapter's default (a float
default takes ``"8000"``, a list default takes ``"[1, 2]"``).
"""

from __future__ import annotations

import ast
import contextlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from .progress import enabled
from .standalone import to_html

__all__ = [
    "Parameter",
    "RerunResult",
    "book_dir",
    "chapters",
    "find_chapter",
    "parameters",
    "parameters_frame",
    "unit_of",
    "describe",
    "coerce",
    "check_parameters",
    "to_html",
    "rerun",
    "KERNEL_ARGUMENTS",
]


@dataclass(frozen=True)
class Parameter:
    """One entry of a chapter's ``parameters`` cell.

    Parameters
    ----------
    name : str
        Variable name (units in the name, e.g. ``altitude_ft``).
    default : object
        The value the cell assigns (a Python literal), or its source text if
        it is not a literal.
    type_name : str
        Type of the default, e.g. ``"float"``, or the annotation papermill infers.
    help : str
        The comment after the assignment, if any.
    """

    name: str
    default: Any
    type_name: str
    help: str = ""


@dataclass(frozen=True)
class RerunResult:
    """Where a rerun wrote its outputs.

    Parameters
    ----------
    chapter : pathlib.Path
        The source notebook.
    notebook : pathlib.Path
        The executed notebook (with the injected parameters cell).
    html : pathlib.Path or None
        The standalone HTML page, or None if not requested.
    parameters : dict
        The parameter values injected, after conversion.
    """

    chapter: Path
    notebook: Path
    html: Path | None
    parameters: dict = field(default_factory=dict)

    def to_frame(self) -> pd.DataFrame:
        """The outputs and injected parameters as a two-column table.

        Returns
        -------
        pandas.DataFrame
            Columns ``item, value``.
        """
        rows = [("chapter", str(self.chapter)), ("notebook", str(self.notebook))]
        if self.html is not None:
            rows.append(("html", str(self.html)))
        rows += [(f"parameter {k}", repr(v)) for k, v in self.parameters.items()]
        return pd.DataFrame(rows, columns=["item", "value"])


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
        If the notebook has no cell tagged ``parameters``.
    """
    import papermill

    path = find_chapter(chapter)
    found = papermill.inspect_notebook(str(path))
    if not found and not _has_parameters_cell(path):
        raise ValueError(f"{path} has no code cell tagged 'parameters'")
    out = {}
    for name, info in found.items():
        source = str(info.get("default", ""))
        try:
            default = ast.literal_eval(source)
            type_name = type(default).__name__
        except (ValueError, SyntaxError):
            default = source
            type_name = str(info.get("inferred_type_name", "None"))
        out[name] = Parameter(name, default, type_name, str(info.get("help", "")))
    return out


def _has_parameters_cell(path: Path) -> bool:
    import nbformat

    nb = nbformat.read(path, as_version=4)
    return any("parameters" in c.get("metadata", {}).get("tags", []) for c in nb.cells)


def parameters_frame(chapter: str | Path) -> pd.DataFrame:
    """A chapter's parameters as a table.

    Parameters
    ----------
    chapter : str or pathlib.Path
        Chapter name or notebook path.

    Returns
    -------
    pandas.DataFrame
        Columns ``name, type, default, unit, help``: the unit is read from the
        name's suffix, the help is the assignment's comment or, without one, a
        description made from the name.
    """
    rows = [(p.name, p.type_name, repr(p.default), unit_of(p.name), p.help or describe(p.name))
            for p in parameters(chapter).values()]
    return pd.DataFrame(rows, columns=["name", "type", "default", "unit", "help"])


#: the unit suffixes of the chapters' parameter names, longest first.
_UNIT_SUFFIXES = (
    ("_lb_ft3", "lb/ft³"), ("_slug_ft3", "slug/ft³"), ("_ft3", "ft³"), ("_ft2", "ft²"),
    ("_fps", "ft/s"), ("_knots", "knots"), ("_kts", "knots"), ("_deg", "deg"),
    ("_rad_s", "rad/s"), ("_rad", "rad"), ("_hr", "hr"), ("_ft", "ft"), ("_lb", "lb"),
    ("_slug", "slug"), ("_kg", "kg"), ("_m", "m"), ("_s", "s"), ("_hz", "Hz"), ("_pct", "%"),
)


def unit_of(name: str) -> str:
    """The unit a parameter's name ends in (``reader_altitude_ft`` → ``ft``).

    Parameters
    ----------
    name : str
        Parameter name.

    Returns
    -------
    str
        The unit, or ``""`` for a pure number or a name without a unit suffix.
    """
    for suffix, unit in _UNIT_SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return unit
    return ""


def describe(name: str) -> str:
    """A readable description of a parameter from its name (``reader_altitude_ft`` → ``reader altitude, ft``).

    Parameters
    ----------
    name : str
        Parameter name.

    Returns
    -------
    str
        Used as the ``help`` of a parameter without a comment of its own.
    """
    unit = unit_of(name)
    stem = name
    for suffix, u in _UNIT_SUFFIXES:
        if u == unit and unit and name.endswith(suffix):
            stem = name[: -len(suffix)]
            break
    text = stem.replace("_", " ").strip()
    return f"{text}, {unit}" if unit else text


#: arguments of the kernels :func:`rerun` starts: the kernel's own log shows only errors, so
#: its start-up notice that a local kernel talks over TCP without encryption does not reach
#: the user (the cells' outputs and errors are in the notebook as before).
KERNEL_ARGUMENTS: tuple[str, ...] = ("--IPKernelApp.log_level=ERROR",)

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


@contextlib.contextmanager
def _kernel_env():
    """Without ``MPLBACKEND`` (e.g. Agg from a test run) the kernel shows its figures inline."""
    saved = os.environ.pop("MPLBACKEND", None)
    try:
        yield
    finally:
        if saved is not None:
            os.environ["MPLBACKEND"] = saved


def rerun(
    chapter: str | Path,
    values: Mapping[str, Any] | None = None,
    output_dir: str | Path = "rerun",
    *,
    html: bool = True,
    kernel_name: str = "python3",
    timeout_s: float = 600.0,
) -> RerunResult:
    """Execute a chapter with new parameter values.

    Parameters
    ----------
    chapter : str or pathlib.Path
        Chapter name or notebook path (see :func:`find_chapter`).
    values : mapping of str to object, optional
        New parameter values by name (text is converted to the default's type).
    output_dir : str or pathlib.Path
        Folder for the outputs (created if needed).
    html : bool
        Also write a standalone HTML page.
    kernel_name : str
        Jupyter kernel to run the chapter in.
    timeout_s : float
        Longest time one cell may run, s.

    Returns
    -------
    RerunResult
        Paths of the executed notebook ``<output_dir>/<stem>.ipynb`` and page
        ``<output_dir>/<stem>.html``.

    Raises
    ------
    ValueError
        If a parameter name is unknown or a value has the wrong type, the
        timeout is not positive, or ``output_dir`` exists and is not a folder
        (nothing is executed then).
    papermill.PapermillExecutionError
        If a cell of the chapter raises; the executed notebook up to that cell
        is written all the same.
    """
    import papermill

    from ..validation import check_array

    check_array(timeout_s, "timeout_s", 0.0, lo_open=True, unit="s")
    path = find_chapter(chapter)
    converted = check_parameters(path, dict(values or {}))
    out_dir = Path(output_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ValueError(f"output folder {out_dir} exists and is not a folder; give another one")
    out_dir.mkdir(parents=True, exist_ok=True)
    notebook = out_dir / f"{path.stem}.ipynb"
    with _kernel_env():
        papermill.execute_notebook(
            str(path),
            str(notebook),
            parameters=converted,
            kernel_name=kernel_name,
            progress_bar=enabled(),
            cwd=str(path.parent),
            execution_timeout=timeout_s,
            extra_arguments=list(KERNEL_ARGUMENTS),
        )
    page = to_html(notebook, out_dir / f"{path.stem}.html") if html else None
    return RerunResult(path, notebook, page, converted)
