"""Machine output: every command's ``--format json`` parses, holds numbers as JSON numbers, and
keeps one shape per command (README, "Output formats")."""

from __future__ import annotations

import contextlib
import io
import json
import math
from typing import Any, Iterator

import pytest

from tbal import cli

from test_cli_battery import BASE  # tests/cli is on sys.path (rootdir-relative test modules)

#: more invocations whose output differs in shape or content from the base one.
EXTRA: dict[str, list[str]] = {
    "cable --profile": ["cable", "--case", "r1_bj_46k_nolaro", "--profile"],
    "cable from flags": ["cable", "--breaking-strength-lb", "3813", "--top-altitude-ft", "5000",
                         "--lift-lb", "1058", "--drag-lb", "352"],
    "cases": ["cases"],
    "rerun": ["rerun"],
    "system with cable": ["system", "--case", "r1_bj_46k_nolaro"],
    "modes r3": ["modes", "--case", "r3_run3", "--motion", "longitudinal"],
    "scorecard rows": ["scorecard", "--report", "R4", "--table", "2"],
}

#: fields that hold identifiers, not quantities, even where they look like numbers
#: (a table's number in its report: "2" of R4 Table 2, as "XII" of R1 Table XII).
IDENTIFIERS = {"table"}


def json_of(argv: list[str]) -> Any:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err):
        code = cli.main([*argv, "--format", "json"], out=out)
    assert code == 0, err.getvalue()
    return json.loads(out.getvalue())


def strings_that_are_numbers(x: Any, path: tuple = ()) -> Iterator[tuple[tuple, str]]:
    if isinstance(x, dict):
        for k, v in x.items():
            if k not in IDENTIFIERS:
                yield from strings_that_are_numbers(v, (*path, k))
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from strings_that_are_numbers(v, (*path, i))
    elif isinstance(x, str):
        try:
            float(x.replace(",", ""))
        except ValueError:
            return
        yield path, x


@pytest.mark.parametrize("name", sorted({**BASE, **EXTRA}))
def test_json_numbers_are_numbers(name):
    data = json_of({**BASE, **EXTRA}[name])
    assert isinstance(data, (list, dict))
    bad = list(strings_that_are_numbers(data))
    assert not bad, bad[:5]


def test_cable_json_is_one_object_with_or_without_the_profile():
    plain = json_of(EXTRA["cable from flags"])
    deck = json_of(["cable", "--case", "r1_bj_46k_nolaro"])
    profiled = json_of(EXTRA["cable --profile"])
    assert set(plain) == set(deck) == {"cable"} and set(profiled) == {"cable", "profile"}
    items = {r["item"]: r["value"] for r in deck["cable"]}
    assert items == {r["item"]: r["value"] for r in profiled["cable"]}
    assert isinstance(items["cable length"], float) and items["cable length"] > 0
    assert items["feasible"] is True and items["wind"] == "operational"
    assert isinstance(profiled["profile"][0]["altitude_ft"], float)


def test_cases_name_json_is_the_deck_in_its_units():
    from tbal.decks import loading

    rows = json_of(["cases", "r4_lacate"])
    case = loading.load("r4_lacate")
    head = {r["field"]: r["value"] for r in rows if r["section"] == "case"}
    assert head["kind"] == "r4_linked_balloon" and head["name"] == case.name
    values = {(r["section"], r["field"]): r["value"] for r in rows if r["section"] != "case"}
    assert values == {(s, f): v for s, fields in case.values.items() for f, v in fields.items()}
    units = {r["field"]: r["unit"] for r in rows}
    assert units["I33_3"] == "slug·ft²"


def test_cases_name_json_keeps_integers_and_lists():
    rows = {r["field"]: r["value"] for r in json_of(["cases", "r3_tethered_printed_aero"])}
    lists = [v for v in rows.values() if isinstance(v, list)]
    assert lists and all(isinstance(x, (int, float)) for v in lists for x in v)
    ints = json_of(["cases", "r3_run3"])
    assert {r["field"]: r["value"] for r in ints}["n_links"] == 3
    assert isinstance({r["field"]: r["value"] for r in ints}["n_links"], int)


def test_missing_values_are_null_in_json_and_empty_in_csv():
    data = json_of(["modes", "--case", "r4_lacate", "--plane", "1"])
    assert any(r["period_s"] is None for r in data)  # the zero-frequency mode: infinite period
    out = io.StringIO()
    assert cli.main(["modes", "--case", "r3_run3", "--set", "system.wind_scale=0", "--motion",
                     "lateral", "--format", "csv"], out=out) == 0
    header, first = out.getvalue().splitlines()[:2]
    cells = dict(zip(header.split(","), first.split(",")))
    assert cells["time_to_half_s"] == ""  # no time to half for a neutral root
    assert not math.isnan(float(cells["natural_frequency_rad_s"]))


def test_rerun_list_json_gives_defaults_as_values():
    rows = json_of(["rerun", "r1/s1_introduction", "--list"])
    assert rows and all(not isinstance(r["default"], str) or not r["type"] in ("float", "int")
                        for r in rows)
    assert any(isinstance(r["default"], float) for r in rows)
