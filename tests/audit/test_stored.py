"""Results kept between processes (tbal.audit.stored) and the scorecard's uses of them."""

from __future__ import annotations

import pickle
import shutil

import pandas as pd
import pytest

from tbal import scorecard
from tbal.audit import stored


class _Counter:
    def __init__(self, value):
        self.value, self.calls = value, 0

    def __call__(self):
        self.calls += 1
        return self.value


def test_without_the_variable_nothing_is_stored(monkeypatch, tmp_path):
    monkeypatch.delenv(stored.ENV, raising=False)
    compute = _Counter({"a": 1})
    assert stored.path("x") is None
    assert stored.stored("x", compute) == {"a": 1} and stored.stored("x", compute) == {"a": 1}
    assert compute.calls == 2


def test_a_result_is_computed_once_per_source(monkeypatch, tmp_path):
    monkeypatch.setenv(stored.ENV, str(tmp_path / "cache"))
    compute = _Counter([1.5, "b"])
    assert stored.stored("x", compute) == [1.5, "b"]
    assert stored.stored("x", compute) == [1.5, "b"]
    assert compute.calls == 1
    target = stored.path("x")
    assert target == tmp_path / "cache" / f"x-{stored.source_hash()}.pickle" and target.is_file()
    assert sorted(p.name for p in target.parent.iterdir()) == [target.name]  # no part file left


def test_an_older_source_is_computed_again_and_its_file_removed(monkeypatch, tmp_path):
    monkeypatch.setenv(stored.ENV, str(tmp_path))
    old = tmp_path / f"x-{'0' * 64}.pickle"
    old.write_bytes(pickle.dumps("from an older tbal"))
    other = tmp_path / f"x.y-{'0' * 64}.pickle"  # another name, kept
    other.write_bytes(pickle.dumps("another result"))
    compute = _Counter("new")
    assert stored.stored("x", compute) == "new" and compute.calls == 1
    assert not old.exists() and other.exists()


def test_an_unreadable_file_is_computed_again(monkeypatch, tmp_path):
    monkeypatch.setenv(stored.ENV, str(tmp_path))
    stored.path("x").write_bytes(b"\x80\x05 truncated")
    compute = _Counter(3)
    assert stored.stored("x", compute) == 3 and compute.calls == 1
    assert pickle.loads(stored.path("x").read_bytes()) == 3


@pytest.mark.parametrize("name", ["", "a b", "../x", "a--b", "-a", 3, None])
def test_bad_names_are_refused(monkeypatch, tmp_path, name):
    monkeypatch.setenv(stored.ENV, str(tmp_path))
    with pytest.raises(ValueError, match="name must be"):
        stored.stored(name, lambda: 1)
    assert list(tmp_path.iterdir()) == []


def test_the_hash_follows_every_code_and_data_file(tmp_path):
    root = tmp_path / "pkg"
    (root / "data").mkdir(parents=True)
    (root / "a.py").write_text("x = 1\n")
    (root / "data" / "t.csv").write_text("a,b\n1,2\n")
    first = stored.source_hash(root)
    assert len(first) == 64 and stored.source_hash(root) == first
    (root / "notes.txt").write_text("not code")  # neither code nor data
    (root / "__pycache__").mkdir()
    (root / "__pycache__" / "a.py").write_text("compiled")
    assert stored.source_hash(root) == first
    hashes = {first}
    for change in (lambda: (root / "a.py").write_text("x = 2\n"),
                   lambda: (root / "data" / "t.csv").write_text("a,b\n1,3\n"),
                   lambda: (root / "b.toml").write_text("[x]\n"),
                   lambda: (root / "a.py").rename(root / "c.py"),
                   lambda: shutil.rmtree(root / "data")):
        change()
        hashes.add(stored.source_hash(root))
    assert len(hashes) == 6


def test_the_hash_of_a_missing_folder_is_refused(tmp_path):
    with pytest.raises(ValueError, match="root must be a package folder"):
        stored.source_hash(tmp_path / "none")


def test_the_cell_audit_is_read_back_as_computed(monkeypatch, tmp_path):
    monkeypatch.setenv(stored.ENV, str(tmp_path))
    runs = [scorecard.cell_audit.__module__]  # any picklable stand-in for the reads
    frame = pd.DataFrame({"report": ["R1"], "class": ["used"]})
    stored.path("cell-audit").write_bytes(pickle.dumps((tuple(runs), frame)))
    scorecard._cell_audit.cache_clear()
    try:
        got_runs, got_frame = scorecard.cell_audit()
        assert got_runs == runs
        pd.testing.assert_frame_equal(got_frame, frame)
        pd.testing.assert_frame_equal(scorecard.cells(), frame)
        got_frame.loc[0, "class"] = "none"  # callers get copies
        assert scorecard.cells().loc[0, "class"] == "used"
    finally:
        scorecard._cell_audit.cache_clear()


def test_check_checks_the_card_it_is_given():
    card = scorecard.scorecard("R1", "I")
    assert scorecard.check("R1", "I", card=card) is card
    moved = card.copy()
    moved.loc[0, "computed"] = moved.loc[0, "computed"] * 1.01
    with pytest.raises(AssertionError, match="left its baseline"):
        scorecard.check("R1", "I", card=moved)
    with pytest.raises(AssertionError, match="row vanished"):
        scorecard.check("R1", "I", card=card.iloc[1:])


@pytest.mark.parametrize("card", [[1, 2], pd.DataFrame({"report": ["R1"]})])
def test_check_refuses_a_card_that_is_not_a_scorecard(card):
    with pytest.raises(ValueError, match="card must be a scorecard frame"):
        scorecard.check("R1", "I", card=card)
