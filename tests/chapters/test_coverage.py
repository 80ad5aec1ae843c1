"""The coverage lists: one per chapter, every status backed by what it claims.

A ``scored`` item must have rows on the scorecard, a ``recomputed`` one must name tbal
functions that exist, a ``quoted`` one must name a published table, and every chapter with
items it does not recompute must show them in its "not reproduced" box.
"""

from __future__ import annotations

import importlib
import json
from pathlib import Path

import pandas as pd
import pytest

from tbal.audit import coverage
from tbal.booktools import coverage as coverage_views

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted(p for p in (ROOT / "book").glob("r[1-4]/*.ipynb"))
KEYS = {f"{p.parent.name}_{p.stem}": p for p in CHAPTERS}


@pytest.fixture(scope="module")
def all_items() -> pd.DataFrame:
    return coverage.items()


def test_every_chapter_has_a_coverage_file_and_no_file_is_orphaned(all_items):
    files = {p.stem for p in (ROOT / "tbal" / "data" / "coverage").glob("*.csv")}
    assert files == set(KEYS), (sorted(set(KEYS) - files), sorted(files - set(KEYS)))


def test_a_chapter_covers_its_own_report(all_items):
    for key, frame in all_items.groupby("chapter"):
        assert set(frame["report"]) == {key[:2].upper()}, key


def test_scored_items_have_scorecard_rows(all_items):
    from tbal import scorecard

    # the committed baseline's rows: the scorecard's own, since any row that vanishes or
    # appears fails scorecard.check (run on every report by the scorecard page under nbval)
    card = scorecard.baseline()
    registered = set(zip(scorecard.registered()["report"], scorecard.registered()["table"]))
    tables = set(zip(card["report"], card["table"].astype(str))) & registered
    for row in all_items[all_items["status"] == "scored"].itertuples():
        for table in row.where.split(";"):
            assert (row.report, table.strip()) in tables, (row.chapter, row.item, table)


def test_recomputed_items_name_tbal_functions_that_exist(all_items):
    for row in all_items[all_items["status"] == "recomputed"].itertuples():
        for name in row.where.split(";"):
            name = name.strip()
            assert name.startswith("tbal."), (row.item, name)
            module, _, attr = name.rpartition(".")
            try:
                obj = importlib.import_module(name)
            except ImportError:
                obj = getattr(importlib.import_module(module), attr, None)
            assert obj is not None, (row.chapter, row.item, name)


def test_quoted_items_name_a_published_table_or_the_text(all_items):
    stems = {p.stem for p in (ROOT / "tbal" / "data" / "published").glob("*.csv")}
    for row in all_items[all_items["status"] == "quoted"].itertuples():
        assert row.where in stems | {"text"}, (row.chapter, row.item, row.where)


@pytest.mark.parametrize("key", sorted(KEYS))
def test_chapter_shows_its_box_when_it_has_gaps(key, all_items):
    frame = all_items[all_items["chapter"] == key]
    gaps = frame["status"].isin(("quoted", "not reproducible")).any()
    nb = json.loads(KEYS[key].read_text(encoding="utf-8"))
    code = "".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    chapter = f"{KEYS[key].parent.name}/{KEYS[key].stem}"
    box = coverage_views.not_reproduced_box(chapter)
    if gaps:
        assert f'not_reproduced_box("{chapter}")' in code, key
        text = box.data
        for item in frame.loc[frame["status"].isin(("quoted", "not reproducible")), "item"]:
            assert item in text
    else:
        assert box is None


def test_summary_counts_every_item(all_items):
    table = coverage.summary()
    assert int(table.loc["all", "items"]) == len(all_items)
    for status in coverage.STATUSES:
        assert int(table.loc["all", status]) == int((all_items["status"] == status).sum())
    assert set(coverage_views.gaps_view()["status"]) <= {"quoted", "not reproducible"}


@pytest.mark.parametrize("text, message", [
    ("report,item,kind,status,where\nR1,Table I,table,scored,I\n", "columns"),
    ("report,item,kind,status,where,reason\nR9,Table I,table,scored,I,\n", "report must be"),
    ("report,item,kind,status,where,reason\nR1,Table I,chart,scored,I,\n", "kind must be"),
    ("report,item,kind,status,where,reason\nR1,Table I,table,done,I,\n", "status must be"),
    ("report,item,kind,status,where,reason\nR1,Figure 9,figure,not reproducible,,\n",
     "without a reason"),
    ("report,item,kind,status,where,reason\nR1,Table I,table,scored,,\n", "without 'where'"),
])
def test_malformed_coverage_files_are_refused(tmp_path, text, message):
    path = tmp_path / "r1_bad.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ValueError, match=message):
        coverage.read_file(path)


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="report must be"):
        coverage.items(report="R7")
    with pytest.raises(ValueError, match="no coverage file"):
        coverage.items(chapter="r9/nowhere")
    with pytest.raises(ValueError, match="chapter must be"):
        coverage.chapter_key("")
