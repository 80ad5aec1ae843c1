"""Every chapter parameter is settable: papermill's own parser finds each assignment of every
chapter's ``parameters`` cell, and ``tbal rerun --list`` lists each with its declared unit."""

from __future__ import annotations

import ast
import io
import json
import logging

import nbformat
import pytest
from papermill.translators import papermill_translators

from tbal import cli
from tbal.booktools import rerun
from tbal.units import unit_factor

CHAPTERS = rerun.chapters()


def _parameters_cell(chapter: str):
    nb = nbformat.read(rerun.find_chapter(chapter), as_version=4)
    cells = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(cells) == 1, f"{chapter}: one cell tagged 'parameters' expected"
    return nb, cells[0]


def _assignments(source: str) -> dict[str, object]:
    """Every top-level assignment of the cell, read by Python's own parser."""
    found = {}
    for node in ast.parse(source).body:
        assert isinstance(node, ast.Assign) and len(node.targets) == 1, \
            f"only plain assignments belong in a parameters cell: {ast.get_source_segment(source, node)}"
        target = node.targets[0]
        assert isinstance(target, ast.Name)
        found[target.id] = rerun.default_value(ast.get_source_segment(source, node.value))
    return found


def test_every_chapter_is_checked():
    assert len(CHAPTERS) >= 20 and "r4/gust_response" in CHAPTERS


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_papermill_parses_every_assignment(chapter, caplog):
    nb, cell = _parameters_cell(chapter)
    expected = _assignments(cell.source)
    assert expected, f"{chapter} offers no parameter"
    translator = papermill_translators.find_translator(
        nb.metadata.kernelspec.name, nb.metadata.kernelspec.language)
    with caplog.at_level(logging.DEBUG, logger="papermill"):
        inspected = translator.inspect(cell)
    assert [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING] == []
    assert [p.name for p in inspected] == list(expected)  # none missed, none unparsed
    for p in inspected:
        value = expected[p.name]
        assert rerun.default_value(p.default) == value, p.name
    declared = rerun.parameters(chapter)
    for name, value in expected.items():
        assert declared[name].type_name == type(value).__name__, name
        assert declared[name].default == value, name
    # each is settable: its own default, as text, passes the checks a rerun makes
    texts = {name: (value if isinstance(value, str) else repr(value))
             for name, value in expected.items()}
    assert rerun.check_parameters(chapter, texts) == expected


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_rerun_list_shows_every_parameter_with_its_declared_unit(chapter):
    _, cell = _parameters_cell(chapter)
    expected = _assignments(cell.source)
    out = io.StringIO()
    assert cli.main(["rerun", chapter, "--list", "--format", "json"], out=out) == 0
    rows = json.loads(out.getvalue())
    rows = rows if isinstance(rows, list) else rows["rows"]
    assert [r["name"] for r in rows] == list(expected)
    params = rerun.parameters(chapter)
    for row in rows:
        p = params[row["name"]]
        if not isinstance(p.default, (str, bool)):  # numbers, sequences, None
            assert p.unit is not None, f"{chapter}: {p.name} declares no unit ('# [unit] ...')"
        assert row["unit"] == (p.unit or "")
        if p.unit:
            unit_factor(p.unit)  # a unit tbal reads (raises ValueError otherwise)
        assert row["help"] and "[" not in row["help"][:1]


@pytest.mark.parametrize("name, unit", [
    ("k2_lb_ft_rad", "lb·ft/rad"), ("I33_3_slug_ft2", "slug·ft²"),
    ("c3_lb_ft_s_rad", "lb·ft·s/rad"), ("platform_heading_deg", "deg"),
])
def test_compound_units_are_shown_whole(name, unit):
    chapter = "r4/spin_model" if name != "platform_heading_deg" else "r4/gust_response"
    frame = rerun.parameters_frame(chapter).set_index("name")
    assert frame.loc[name, "unit"] == unit
