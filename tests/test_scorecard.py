"""Tests of the scorecard mechanics and the published-number registry."""

import numpy as np
import pytest

from tbal import comparison, published, scorecard
from tbal.scorecard import Comparison


def test_status_limits():
    assert scorecard.status_of(0.0) == "exact"
    assert scorecard.status_of(0.005) == "exact"
    assert scorecard.status_of(0.0051) == "close"
    assert scorecard.status_of(0.05) == "fair"
    assert scorecard.status_of(0.5) == "off"


def test_rel_error_zero_published_and_nan():
    assert Comparison("R9", "t", "i", 0.0, 0.25, "", 0.1).rel_error == 0.25
    assert Comparison("R9", "t", "i", 2.0, np.nan, "", 0.1).rel_error == np.inf


def test_wrong_row_is_reported_off(monkeypatch):
    scorecard.registered()  # load the real reproductions before isolating the registry
    monkeypatch.setattr(comparison, "REGISTRY", dict(comparison.REGISTRY))

    @scorecard.register("R9", "T1")
    def _wrong():
        return [
            Comparison("R9", "T1", "good", 100.0, 100.2, "lb", 0.01),
            Comparison("R9", "T1", "wrong", 100.0, 150.0, "lb", 0.01),
        ]

    card = scorecard.scorecard("R9")
    assert list(card["status"]) == ["exact", "off"]
    assert list(card["within"]) == [True, False]
    with pytest.raises(AssertionError, match=r"1 of 2 rows outside tolerance:\nR9 T1 wrong"):
        scorecard.check(report="R9", table="T1")
    counts = scorecard.summary(card)
    assert counts.loc["R9", "off"] == 1 and counts.loc["R9", "total"] == 2


def test_empty_selection_raises():
    with pytest.raises(ValueError, match="no reproductions registered"):
        scorecard.scorecard(report="R9", table="nothing")


def test_foundation_rows_pass():
    card = scorecard.check(report="R1", table="I")
    assert len(card) == 105
    assert set(card["status"]) <= {"exact", "close"}


def test_registered_lists_reproductions():
    reg = scorecard.registered()
    assert {"I", "VI", "wind"} <= set(reg.loc[reg.report == "R1", "table"])


def test_published_api():
    assert published.value("R1", "I", "5000", "density") == pytest.approx(0.0020482)
    wide = published.wide("R1", "I")
    assert wide.shape == (21, 5) and wide.index[0] == "0"
    with pytest.raises(ValueError, match="no published table R1/nope"):
        published.table("R1", "nope")
    with pytest.raises(ValueError, match="no published number"):
        published.value("R1", "I", "123", "density")


def test_errata_lists_every_correction():
    err = published.errata()
    assert {"report", "printed", "corrected", "evidence"} <= set(err.columns)
    assert (err["evidence"].str.len() > 0).all()
    row = err[(err.table == "VI") & (err.column == "alpha_operational_bj")].iloc[0]
    assert row.printed == "0.6" and row.corrected == 9.0
