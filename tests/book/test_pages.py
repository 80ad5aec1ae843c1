"""The landing, scorecard, calibrations and errata pages say what the scorecard computes.

The pages' code cells are executed here in-process (as Jupyter would: the last
expression of a cell is its output), with ``myst_nb.glue`` recorded, so that the
numbers the prose quotes can be compared with :func:`tbal.scorecard.summary` of the
headline rows.  A synthetic scorecard holding every basis shows that the pages
compute their counts for any mix of bases; the real scorecard is run once.
"""

from __future__ import annotations

import ast
import json
import re
from dataclasses import asdict
from pathlib import Path

import myst_nb
import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from tbal.audit import calibrations
from tbal import published, scorecard
from tbal.booktools import tables
from tbal.audit.comparison import BASES, HEADLINE_BASES, Comparison

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "book"
PAGES = ("intro", "scorecard", "calibrations", "errata")
GLUE_ROLE = re.compile(r"\{glue:text\}`([A-Za-z0-9_]+)")


def _cells(page: str, kind: str) -> list[str]:
    nb = json.loads((BOOK / f"{page}.ipynb").read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == kind]


def _run(page: str, monkeypatch, **params) -> tuple[dict, list, dict]:
    """Execute a page's code cells; return what it glued, each cell's output, its namespace."""
    glued: dict[str, object] = {}
    monkeypatch.setattr(myst_nb, "glue", lambda name, value, display=True: glued.__setitem__(name, value))
    ns: dict[str, object] = {}
    outputs: list[object] = []
    for k, src in enumerate(_cells(page, "code")):
        tree = ast.parse(src)
        last = tree.body[-1] if tree.body and isinstance(tree.body[-1], ast.Expr) else None
        body = tree.body[:-1] if last is not None else tree.body
        exec(compile(ast.Module(body=body, type_ignores=[]), f"{page}[{k}]", "exec"), ns)
        if k == 0:
            ns.update(params)  # papermill-style: parameters after the parameters cell
        if last is not None:
            outputs.append(eval(compile(ast.Expression(last.value), f"{page}[{k}]", "eval"), ns))
    return glued, outputs, ns


def _frame(rows: list[Comparison]) -> pd.DataFrame:
    """A scorecard frame built the way :func:`tbal.scorecard.scorecard` builds it."""
    df = pd.DataFrame([asdict(r) for r in rows])
    df["rel_error"] = [r.rel_error for r in rows]
    df["status"] = [scorecard.status_of(e) for e in df["rel_error"]]
    df["within"] = df["rel_error"] <= df["tolerance"]
    return df


def _synthetic() -> pd.DataFrame:
    c = Comparison
    return _frame([
        c("R1", "I", "a", 1.0, 1.001, "ft", 0.005),
        c("R1", "I", "b", 2.0, 2.2, "ft", 0.005, explanation="why b"),
        c("R1", "XII", "c", 3.0, 3.0, "lb", 0.005, basis="calibrated", calibration="fit B"),
        c("R1", "XII", "d", 4.0, 4.01, "lb", 0.005, basis="held-out", calibration="fit A"),
        c("R1", "XII", "e", 5.0, 5.5, "lb", 0.005, basis="held-out", calibration="fit A",
          explanation="why e"),
        c("R2", "III", "f", 0.0, 0.001, "", 0.01, basis="arithmetic", calibration="137/62"),
        c("R2", "III", "g", 6.0, 6.05, "kg", 0.005, explanation="why g", baseline_rtol=1e-4,
          baseline_note="seeded",
          also_published="Table IV prints 6.1"),
        c("R2", "III", "h", 7.0, 9.0, "kg", 0.5, explanation="why h"),
    ])


_FITS = {
    "fit A": calibrations.Calibration("fit A", "R1", "2 h", "Table XII rows c", "Table XII",
                                      "d and e held out", "tbal.x.A"),
    "fit B": calibrations.Calibration("fit B", "R1", "3 lb", "Table XII row c", "Table XII row c",
                                      "none can be held out", "tbal.x.B"),
}


@pytest.fixture
def synthetic(monkeypatch):
    """Pages see the synthetic scorecard and its two calibrations; checks pass."""
    scorecard.registered()  # import every reproduction first, so none declares into the fake registry
    card = _synthetic()

    def fake_scorecard(report=None, table=None):
        keep = np.ones(len(card), dtype=bool)
        if report is not None:
            keep &= (card["report"] == report).to_numpy()
        if table is not None:
            keep &= (card["table"] == table).to_numpy()
        return card[keep].reset_index(drop=True)

    monkeypatch.setattr(scorecard, "scorecard", fake_scorecard)
    monkeypatch.setattr(scorecard, "check", lambda report=None, table=None, card=None: fake_scorecard(report, table))
    monkeypatch.setattr(calibrations, "CALIBRATIONS", dict(_FITS))
    return card


@pytest.fixture(scope="module")
def real_card():
    """The real scorecard, run once for this module."""
    return scorecard.scorecard()


@pytest.fixture
def real(monkeypatch, real_card):
    """Pages see the real scorecard (computed once); the checks are left to nbval."""
    def cached(report=None, table=None):
        keep = np.ones(len(real_card), dtype=bool)
        if report is not None:
            keep &= (real_card["report"] == report).to_numpy()
        if table is not None:
            keep &= (real_card["table"] == table).to_numpy()
        return real_card[keep].reset_index(drop=True)

    monkeypatch.setattr(scorecard, "scorecard", cached)
    monkeypatch.setattr(scorecard, "check", lambda report=None, table=None, card=None: cached(report, table))
    return real_card


def _assert_headline(glued: dict, prefix: str, card: pd.DataFrame) -> None:
    counts = scorecard.summary(card)  # independent + held-out rows by default
    head = card[card["basis"].isin(HEADLINE_BASES)]
    assert glued[f"{prefix}_headline"] == float(counts["total"].sum()) == float(len(head))
    for status in ("exact", "close", "fair", "off"):
        assert glued[f"{prefix}_headline_{status}"] == float(counts[status].sum())
    share = 100 * (counts["exact"].sum() + counts["close"].sum()) / counts["total"].sum()
    assert_allclose(glued[f"{prefix}_headline_within_2pct"], share, rtol=1e-12)
    for basis in BASES:
        assert glued[f"{prefix}_{basis.replace('-', '_')}"] == float((card["basis"] == basis).sum())
    assert glued[f"{prefix}_outside"] == float(len(scorecard.outside_agreement(card)))
    assert all(isinstance(v, float) for v in glued.values()), "glue plain floats"


@pytest.mark.parametrize("page,prefix", [("intro", "intro"), ("scorecard", "scorecard")])
@pytest.mark.parametrize("report", [None, "R1", "R2"])
def test_headline_counts_independent_and_held_out_rows_of_any_mix(synthetic, monkeypatch, page,
                                                                  prefix, report):
    glued, _, _ = _run(page, monkeypatch, report=report)
    selection = synthetic if report is None else synthetic[synthetic["report"] == report]
    _assert_headline(glued, prefix, selection)


def test_synthetic_headline_leaves_out_calibrated_and_arithmetic_rows(synthetic, monkeypatch):
    glued, _, _ = _run("intro", monkeypatch)
    assert glued["intro_rows"] == 8.0 and glued["intro_headline"] == 6.0
    assert glued["intro_calibrated"] == 1.0 and glued["intro_arithmetic"] == 1.0
    assert glued["intro_looser_baseline"] == 1.0 and glued["intro_baseline_rtol"] == 1e-6


def test_intro_headline_equals_the_real_summary(real, monkeypatch):
    glued, outputs, _ = _run("intro", monkeypatch)
    _assert_headline(glued, "intro", real)
    assert glued["intro_errata"] == float(len(published.errata()))
    pd.testing.assert_frame_equal(outputs[0], scorecard.summary(real), check_names=False)


@pytest.mark.parametrize("page", PAGES)
def test_every_glue_name_in_the_prose_is_glued(synthetic, monkeypatch, page):
    glued, _, _ = _run(page, monkeypatch)
    used = {m for text in _cells(page, "markdown") for m in GLUE_ROLE.findall(text)}
    assert used, f"{page} quotes no computed number"
    assert used <= set(glued), f"{page}: not glued: {sorted(used - set(glued))}"


def test_scorecard_page_lists_every_row_outside_its_asserted_agreement(synthetic, monkeypatch):
    glued, outputs, _ = _run("scorecard", monkeypatch)
    outside = next(o for o in outputs if isinstance(o, pd.DataFrame) and "asserted agreement" in o)
    assert sorted(outside["item"]) == ["b", "e", "g"] == sorted(scorecard.outside_agreement(synthetic)["item"])
    assert set(outside["explanation"]) == {"why b", "why e", "why g"}
    assert glued["scorecard_outside"] == 3.0 and glued["scorecard_headline_outside"] == 2.0 + 1.0
    per_table = next(o for o in outputs if isinstance(o, pd.DataFrame) and o.index.nlevels == 2)
    assert per_table.loc[("R1", "XII"), "held-out"] == 2 and per_table.loc[("R2", "III"), "arithmetic"] == 1
    fitted = next(o for o in outputs if isinstance(o, pd.DataFrame) and "calibration or relation" in o)
    assert set(fitted["calibration or relation"]) == {"fit A", "fit B", "137/62"}


def test_calibrations_page_lists_every_declared_calibration_with_its_held_out_errors(synthetic,
                                                                                     monkeypatch):
    glued, outputs, _ = _run("calibrations", monkeypatch)
    view = next(o for o in outputs if isinstance(o, pd.DataFrame) and "held-out evidence" in o)
    assert sorted(view.index) == sorted(calibrations.declared()["name"]) == ["fit A", "fit B"]
    assert view.loc["fit A", "held-out rows"] == 2 and view.loc["fit B", "rows"] == 1
    assert_allclose(view.loc["fit A", "largest held-out error (%)"], 10.0, rtol=1e-9)
    held = next(o for o in outputs if isinstance(o, pd.DataFrame) and "within asserted agreement" in o)
    assert list(held["item"]) == ["d", "e"] and list(held["error"]) == ["0.25 %", "10 %"]
    assert glued["cal_count"] == 2.0 and glued["cal_with_held_out"] == 1.0
    assert glued["cal_held_out_rows"] == 2.0 and glued["cal_undeclared"] == 0.0


def test_calibrations_page_runs_with_no_calibration_declared(monkeypatch):
    scorecard.registered()
    card = _frame([Comparison("R1", "I", "a", 1.0, 1.0, "ft", 0.005)])
    monkeypatch.setattr(scorecard, "scorecard", lambda report=None, table=None: card)
    monkeypatch.setattr(scorecard, "check", lambda report=None, table=None, **_: card)
    monkeypatch.setattr(calibrations, "CALIBRATIONS", {})
    glued, outputs, _ = _run("calibrations", monkeypatch)
    assert glued["cal_count"] == 0.0 and glued["cal_held_out_rows"] == 0.0
    assert all(len(o) == 0 for o in outputs[1:-1] if isinstance(o, pd.DataFrame))


def test_calibrations_page_flags_a_row_naming_an_undeclared_calibration(synthetic, monkeypatch):
    monkeypatch.setattr(calibrations, "CALIBRATIONS", {"fit A": _FITS["fit A"]})
    glued, _, ns = _run("calibrations", monkeypatch)
    assert glued["cal_undeclared"] == 1.0 and list(ns["undeclared"]["item"]) == ["c"]


def test_calibrations_page_lists_every_real_declared_calibration(real, monkeypatch):
    _, outputs, _ = _run("calibrations", monkeypatch)
    view = next(o for o in outputs if isinstance(o, pd.DataFrame) and "held-out evidence" in o)
    assert sorted(view.index) == sorted(calibrations.declared()["name"])


def test_every_held_out_or_calibrated_row_names_a_declared_calibration(real_card):
    scorecard.registered()
    dependent = real_card[real_card["basis"].isin(["held-out", "calibrated"])]
    assert not dependent.empty, "no row is held-out or calibrated yet"
    missing = tables.undeclared_calibrations(real_card, calibrations.declared())
    assert missing.empty, f"rows naming no declared calibration:\n{missing.to_string()}"


def test_errata_page_lists_only_entries_that_change_a_printed_value(monkeypatch):
    monkeypatch.setattr(scorecard, "check", lambda report=None, table=None, card=None: None)
    _, outputs, ns = _run("errata", monkeypatch)
    raw = pd.concat([pd.read_csv(p, dtype=str, keep_default_na=False)
                     for p in sorted((ROOT / "tbal" / "data" / "published").glob("*.csv"))])
    assert len(outputs[1]) == int((raw["printed"].str.len() > 0).sum()) == len(ns["err"])
    assert (outputs[1]["evidence"].str.strip() != "").all()


def test_pages_make_no_promise_the_checks_do_not_keep():
    texts = {p: "\n".join(_cells(p, "markdown")) for p in PAGES}
    texts["README"] = (ROOT / "README.md").read_text(encoding="utf-8")
    for name, text in texts.items():
        flat = " ".join(text.split())
        assert "cannot pass the tests" not in flat, name
        assert "computed by `tbal` from the report's own inputs" not in flat, name
        assert "leaves its tolerance" not in flat, name
    assert "calibrated" in texts["intro"] and "held-out" in texts["intro"]


def test_calibrations_page_follows_the_scorecard_in_the_toc():
    toc = (ROOT / "_toc.yml").read_text(encoding="utf-8").splitlines()
    files = [ln.split("file:")[1].strip() for ln in toc if "file:" in ln]
    assert files.index("book/calibrations") == files.index("book/scorecard") + 1
