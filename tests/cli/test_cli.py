"""The command line: every command, its formats, its help and its errors."""

from __future__ import annotations

import argparse
import io
import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from tbal import atmosphere, cli
from tbal import scorecard as sc
from tbal.booktools import progress

COMMANDS = ["atmosphere", "cable", "weight", "system", "size", "modes", "stability", "scorecard", "rerun", "cases"]


def run(*argv: str) -> tuple[int, str]:
    out = io.StringIO()
    code = cli.main(list(argv), out=out)
    return code, out.getvalue()


def test_every_command_is_available():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(COMMANDS) <= set(sub.choices)


@pytest.mark.parametrize("command", COMMANDS)
def test_help_has_an_example(command, capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main([command, "--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    assert "example:" in text and f"tbal {command}" in text
    assert "--format" in text


def test_no_command_prints_help():
    code, text = run()
    assert code == 2 and "commands" in text


def test_module_entry_point_runs():
    proc = subprocess.run([sys.executable, "-m", "tbal", "atmosphere", "--altitude-ft", "0"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "288.15" in proc.stdout


def test_help_imports_no_numerics():
    # `tbal --help` stays fast: the cli package imports numpy, pandas and the
    # physics only inside the commands that need them
    code = ("import sys, tbal.cli; tbal.cli.build_parser(); "
            "print(sorted(m for m in ('numpy', 'pandas', 'scipy', 'tqdm', 'tbal.decks.loading', "
            "'tbal.atmosphere', 'tbal.sizing') if m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


# ----------------------------------------------------------------------------- atmosphere


def test_atmosphere_csv_matches_the_model():
    code, text = run("atmosphere", "--altitude-ft", "0", "5000", "36089", "--purity", "0.97",
                     "--format", "csv")
    assert code == 0
    df = pd.read_csv(io.StringIO(text))
    h = np.array([0.0, 5000.0, 36089.0])
    assert_allclose(df["altitude_ft"], h)
    assert_allclose(df["density_slug_ft3"], atmosphere.density(h), rtol=1e-12)
    assert_allclose(df["helium_lift_lb_ft3"], atmosphere.helium_unit_lift(h, 0.97), rtol=1e-12)


def test_atmosphere_sweep_json():
    code, text = run("atmosphere", "--from-ft", "0", "--to-ft", "2000", "--step-ft", "500",
                     "--format", "json")
    assert code == 0
    records = json.loads(text)
    assert [r["altitude_ft"] for r in records] == [0, 500, 1000, 1500, 2000]
    assert records[0]["temperature_K"] == pytest.approx(288.15)


def test_atmosphere_table_is_readable():
    code, text = run("atmosphere", "--altitude-ft", "0")
    lines = text.splitlines()
    assert code == 0 and lines[0].split()[0] == "altitude_ft" and set(lines[1]) <= {"-", " "}


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--altitude-ft", "1e6"], "--altitude-ft"),
        (["--purity", "1.5"], "--purity"),
        (["--step-ft", "0"], "--step-ft"),
        (["--from-ft", "10", "--to-ft", "0"], "--to-ft"),
    ],
)
def test_atmosphere_bad_input(argv, message, capsys):
    code, _ = run("atmosphere", *argv)
    assert code == 2
    assert message in capsys.readouterr().err


def test_atmosphere_sweep_is_capped_before_allocation(capsys):
    import time

    t0 = time.perf_counter()
    code, _ = run("atmosphere", "--from-ft", "0", "--to-ft", "100000", "--step-ft", "0.01")
    err = capsys.readouterr().err
    assert code == 2 and time.perf_counter() - t0 < 2.0
    assert "10,000,001 altitudes" in err and "exceed --max-points 20000" in err
    assert "pass --max-points 10000001 to go past it" in err
    code, _ = run("atmosphere", "--from-ft", "0", "--to-ft", "1e9", "--step-ft", "1")
    assert code == 2 and "--to-ft must lie in" in capsys.readouterr().err
    code, text = run("atmosphere", "--from-ft", "0", "--to-ft", "10", "--step-ft", "1",
                     "--max-points", "5")
    assert code == 2 and "--max-points 11" in capsys.readouterr().err
    code, text = run("atmosphere", "--from-ft", "0", "--to-ft", "10", "--step-ft", "1",
                     "--max-points", "11", "--format", "csv")
    assert code == 0 and len(text.splitlines()) == 12


def test_unknown_format_is_a_usage_error():
    with pytest.raises(SystemExit) as exc:
        cli.main(["atmosphere", "--format", "xml"])
    assert exc.value.code == 2


# ----------------------------------------------------------------------------- scorecard


HEADLINE = "independent and held-out rows (the headline), per report"
BY_MODEL = "the headline per model (shares of its predictions, %)"


def test_scorecard_prints_rows_and_counts():
    code, text = run("scorecard", "--report", "R1", "--table", "I")
    assert code == 0
    assert HEADLINE in text and "every row, per basis" in text and "exact" in text


def test_scorecard_json_has_rows_and_summary():
    code, text = run("scorecard", "--report", "R1", "--table", "I", "--format", "json")
    data = json.loads(text)
    assert code == 0
    assert len(data["scorecard"]) == len(sc.scorecard("R1", "I"))
    counts = data[HEADLINE][0]
    predictions = [r for r in data["scorecard"] if r["basis"] in sc.HEADLINE_BASES]
    assert counts["report"] == "R1" and counts["total"] == len(predictions)
    models = {r["model"]: r for r in data[BY_MODEL]}
    assert models["atmosphere"]["predictions"] == len(predictions)
    assert models["all models"]["outside agreement"] == sum(not r["within"] for r in predictions)


def test_scorecard_summary_only_json():
    code, text = run("scorecard", "--report", "R1", "--summary-only", "--format", "json")
    data = json.loads(text)
    assert code == 0 and set(data) == {HEADLINE, BY_MODEL, "every row, per basis"}
    assert list(data[HEADLINE][0])[:2] == ["report", "exact"]
    assert list(data[BY_MODEL][0])[:3] == ["model", "predictions", "independent"]
    assert "within 2 %" in data[BY_MODEL][0] and "within agreement" in data[BY_MODEL][0]


def test_scorecard_check_fails_on_drift(monkeypatch, capsys):
    moved = sc.scorecard("R4", "1").assign(computed=lambda d: d["computed"] * 1.01)
    monkeypatch.setattr(sc, "scorecard", lambda report=None, table=None: moved)
    code, _ = run("scorecard", "--report", "R4", "--table", "1", "--check")
    err = capsys.readouterr().err
    assert code == 1 and "left its baseline" in err and "--update-baseline" in err


def test_scorecard_check_passes_on_the_baseline():
    code, _ = run("scorecard", "--report", "R4", "--check", "--summary-only")
    assert code == 0


def test_update_baseline_rewrites_whole_reports(monkeypatch, tmp_path, capsys):
    calls = []
    monkeypatch.setattr(sc, "write_baseline", lambda report=None: calls.append(report) or [tmp_path / "R4.csv"])
    assert run("scorecard", "--update-baseline", "--report", "R4")[0] == 0
    assert calls == ["R4"] and "wrote" in capsys.readouterr().err
    assert run("scorecard", "--update-baseline", "--table", "1")[0] == 2


def test_scorecard_unknown_report(capsys):
    code, _ = run("scorecard", "--report", "R9")
    assert code == 2 and "no reproductions" in capsys.readouterr().err


# ----------------------------------------------------------------------------- R1 commands


def test_system_from_a_deck_matches_sizing():
    from tbal import sizing

    code, text = run("system", "--case", "r1_bj_46k_nolaro", "--no-cable", "--format", "json")
    assert code == 0
    row = json.loads(text)[0]
    ref = sizing.system("bj", 46000.0, 5000.0, 1500.0, "nolaro", amgal_shortfall=0.05,
                        solve_cable=False)
    assert_allclose(row["net_static_lift_lb"], ref.net_static_lift_lb, rtol=1e-12)


def test_system_flags_override_the_deck():
    code, text = run("system", "--case", "r1_bj_46k_nolaro", "--payload-lb", "1400",
                     "--no-cable", "--format", "json")
    assert code == 0 and json.loads(text)[0]["payload_lb"] == 1400


def test_system_from_flags_only():
    code, text = run("system", "--shape", "bj", "--volume-ft3", "60000", "--altitude-ft", "10000",
                     "--payload-lb", "1000", "--tether-kind", "nolaro", "--no-cable")
    assert code == 0 and "net_static_lift_lb" in text


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--case", "r1_bj_46k_nolaro", "--set", "system.volume_ft3=3 s"], "system.volume_ft3"),
        (["--case", "r1_bj_46k_nolaro", "--set", "system.colour=red"], "system.colour"),
        (["--case", "r1_bj_46k_nolaro", "--set", "volume"], "SECTION.FIELD=VALUE"),
        (["--case", "no_such_case"], "no bundled case"),
        (["--case", "r4_lacate"], "r4_linked_balloon deck"),
        (["--shape", "bj"], "missing --volume-ft3"),
    ],
)
def test_system_bad_input(argv, message, capsys):
    code, _ = run("system", *argv)
    assert code == 2
    assert message in capsys.readouterr().err


def test_weight_table_lists_components():
    code, text = run("weight", "--case", "r1_bj_46k_nolaro", "--format", "csv")
    df = pd.read_csv(io.StringIO(text))
    assert code == 0 and {"symbol", "value", "unit"} <= set(df.columns)
    assert "WHF" in set(df["symbol"])


def test_weight_from_flags_only():
    from tbal import weights

    code, text = run("weight", "--shape", "bj", "--volume-ft3", "60000", "--payload-lb", "1000",
                     "--altitude-ft", "10000", "--format", "json")
    rows = {r["symbol"]: r["value"] for r in json.loads(text)}
    ref = weights.balloon_weight("bj", 60000.0, 1000.0, 10000.0).to_frame()["value"]
    assert code == 0
    assert_allclose(rows["WHF"], ref["WHF"], rtol=1e-12)


def test_size_sweep_over_altitudes():
    code, text = run("size", "--shape", "bj", "--altitude-ft", "5000", "10000",
                     "--payload-lb", "1000", "--tether-kind", "nolaro", "--format", "json")
    rows = json.loads(text)
    assert code == 0 and len(rows) == 2
    assert rows[0]["minimum_volume_ft3"] < rows[1]["minimum_volume_ft3"]


def test_size_needs_its_inputs(capsys):
    code, _ = run("size", "--shape", "bj")
    assert code == 2 and "--tether-kind" in capsys.readouterr().err


def test_cable_from_flags_matches_solve():
    from tbal import cable
    from tbal.cable import tethers

    code, text = run("cable", "--breaking-strength-lb", "3813", "--top-altitude-ft", "5000",
                     "--lift-lb", "1058", "--drag-lb", "352", "--format", "json")
    assert code == 0
    items = {r["item"]: r["value"] for r in json.loads(text)["cable"]}
    ref = cable.solve(tethers.nolaro(3813.0), 5000.0, 1058.0, 352.0)
    assert_allclose(items["cable length"], ref.length_ft, rtol=1e-12)


def test_cable_profile_section():
    code, text = run("cable", "--case", "r1_bj_46k_nolaro", "--profile", "--format", "json")
    data = json.loads(text)
    assert code == 0 and set(data) == {"cable", "profile"} and len(data["profile"]) > 5


def test_cable_needs_loads(capsys):
    code, _ = run("cable", "--breaking-strength-lb", "3813")
    assert code == 2 and "--lift-lb" in capsys.readouterr().err


# ----------------------------------------------------------------------------- modes


def test_modes_r4_plane_frequencies():
    from tbal import highalt

    code, text = run("modes", "--case", "r4_lacate", "--plane", "1", "--format", "csv")
    df = pd.read_csv(io.StringIO(text))
    ref = highalt.lacate().modal_analysis(1)
    assert code == 0
    assert_allclose(df["frequency_rad_s"], ref["frequency_rad_s"], rtol=1e-9)


def test_modes_r4_with_a_changed_field():
    code, text = run("modes", "--case", "r4_lacate", "--plane", "1", "--set", "system.m3=20",
                     "--format", "json")
    base = json.loads(run("modes", "--case", "r4_lacate", "--plane", "1", "--format", "json")[1])
    assert code == 0
    assert json.loads(text)[2]["frequency_rad_s"] != pytest.approx(base[2]["frequency_rad_s"])


def test_modes_r3_longitudinal():
    code, text = run("modes", "--case", "r3_run3", "--motion", "longitudinal", "--format", "json")
    rows = json.loads(text)
    assert code == 0 and len(rows) == 8 and all(r["real_1_s"] < 0 for r in rows)


def test_modes_r3_columns_carry_units():
    code, text = run("modes", "--case", "r3_run3", "--motion", "lateral", "--format", "csv")
    columns = text.splitlines()[0].split(",")
    assert code == 0
    for name in ("real_1_s", "imag_rad_s", "natural_frequency_rad_s", "damped_frequency_rad_s",
                 "time_to_half_s", "damping_ratio"):
        assert name in columns
    assert not {"real", "imag", "time_to_half"} & set(columns)


def test_modes_warns_about_fields_the_modal_analysis_does_not_use(capsys):
    code, _ = run("modes", "--case", "r4_lacate", "--plane", "1", "--set", "system.V_b=1")
    err = capsys.readouterr().err
    assert code == 0 and "warning" in err and "system.V_b" in err and "modal analysis" in err
    code, _ = run("modes", "--case", "r4_lacate", "--plane", "1", "--set", "system.m3=12")
    assert code == 0 and "warning" not in capsys.readouterr().err


def test_modes_warns_about_an_edited_unused_field_in_a_deck_file(tmp_path, capsys):
    from tbal.decks import loading as cases

    text = cases.bundled_path("r4_lacate").read_text(encoding="utf-8")
    deck = tmp_path / "mine.toml"
    deck.write_text(text, encoding="utf-8")
    assert run("modes", "--case", str(deck), "--plane", "1")[0] == 0
    assert "warning" not in capsys.readouterr().err  # an unedited copy: nothing to say
    lines = [("V_b = 1.0" if line.startswith("V_b ") else line) for line in text.splitlines()]
    deck.write_text("\n".join(lines) + "\n", encoding="utf-8")
    assert run("modes", "--case", str(deck), "--plane", "1")[0] == 0
    assert "system.V_b does not enter the modal analysis" in capsys.readouterr().err


def test_the_declared_unused_r4_fields_are_exactly_those_without_effect():
    import dataclasses

    from tbal import highalt
    from tbal.cli.dynamics import R4_MODAL_UNUSED
    from tbal.highalt.limits import SYSTEM_LIMITS

    base_sys = highalt.lacate()
    base = {p: base_sys.modal_analysis(p).to_numpy(dtype=float, na_value=np.nan) for p in (1, 2, 3)}
    no_effect = []
    for f in dataclasses.fields(base_sys):
        v = getattr(base_sys, f.name)
        try:
            new = 1.37 * v if v else 0.5
            if new > SYSTEM_LIMITS[f.name].hi:  # gamma_h: stay below the largest ratio of a gas
                new = v / 1.37
            other = base_sys.replace(**{f.name: new})
            same = all(
                np.array_equal(other.modal_analysis(p).to_numpy(dtype=float, na_value=np.nan),
                               base[p], equal_nan=True)
                for p in (1, 2, 3))
        except ValueError:
            same = False
        if same:
            no_effect.append(f.name)
    assert sorted(no_effect) == sorted(R4_MODAL_UNUSED)


def test_weight_warns_about_deck_fields_it_does_not_use(capsys):
    code, _ = run("weight", "--case", "r1_bj_46k_nolaro", "--set", "system.amgal_shortfall=0.02")
    assert "system.amgal_shortfall does not enter the balloon weight" in capsys.readouterr().err


def test_modes_needs_a_case(capsys):
    code, _ = run("modes")
    assert code == 2 and "--case" in capsys.readouterr().err


# ----------------------------------------------------------------------------- cases, rerun


def test_cases_lists_and_prints_decks():
    code, text = run("cases", "--format", "csv")
    df = pd.read_csv(io.StringIO(text))
    assert code == 0 and "r4_lacate" in set(df["case"])
    code, text = run("cases", "r4_lacate")
    assert code == 0 and 'kind = "r4_linked_balloon"' in text


def test_rerun_lists_chapters_and_parameters():
    code, text = run("rerun", "--format", "csv")
    assert code == 0 and "r1/s1_introduction" in text
    code, text = run("rerun", "r1/s1_introduction", "--list", "--format", "json")
    rows = json.loads(text)
    assert code == 0 and rows
    assert all(r["help"] for r in rows)  # a description even without a comment
    by_name = {r["name"]: r for r in rows}
    assert by_name["reader_altitude_ft"]["unit"] == "ft"


def test_rerun_refuses_an_output_folder_that_is_a_file(tmp_path, capsys):
    target = tmp_path / "existing.txt"
    target.write_text("x")
    code, _ = run("rerun", "r1/s1_introduction", "-o", str(target))
    err = capsys.readouterr().err
    assert code == 2 and "-o/--output-dir" in err and "Traceback" not in err


def _shell(argv: list[str], stdout=subprocess.PIPE) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tbal", *argv], stdout=stdout,
                          stderr=subprocess.PIPE, text=True, timeout=120)


@pytest.mark.skipif(not __import__("os").path.exists("/dev/full"), reason="needs /dev/full")
def test_a_full_standard_output_is_one_line_error():
    with open("/dev/full", "w") as full:
        proc = _shell(["cases", "r4_lacate"], stdout=full)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        "tbal cases: error: cannot write the output: No space left on device"]


def test_a_non_utf8_deck_names_the_file(tmp_path):
    deck = tmp_path / "latin1.toml"
    deck.write_bytes("[case]\nname = 'caf\xe9'\n".encode("latin-1"))
    proc = _shell(["modes", "--case", str(deck)])
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert str(deck) in proc.stderr and "UTF-8" in proc.stderr


def test_numerical_failures_are_one_line_errors():
    from tbal.cli.output import error_text

    text = error_text(np.linalg.LinAlgError("leading minor of order 2 of B is not positive definite"))
    assert text.startswith("numerical failure for these inputs") and "\n" not in text
    assert "internal error" in error_text(KeyError("x"))
    assert error_text(ValueError("step_ft must lie in (0, inf) ft; got 0 ft"),
                      {"step_ft": "--step-ft"}).startswith("--step-ft must lie in")
    assert error_text(ValueError("system.step_ft bad"), {"step_ft": "--step-ft"}) == "system.step_ft bad"


def test_rerun_unknown_parameter_lists_valid_ones(capsys):
    code, _ = run("rerun", "r1/s1_introduction", "-p", "no_such_parameter", "1")
    err = capsys.readouterr().err
    assert code == 2 and "no_such_parameter" in err and "valid parameters" in err


def test_rerun_unknown_chapter(capsys):
    code, _ = run("rerun", "r9/nothing")
    assert code == 2 and "chapters:" in capsys.readouterr().err


# ----------------------------------------------------------------------------- progress


class _Stream(io.StringIO):
    def __init__(self, tty: bool):
        super().__init__()
        self._tty = tty

    def isatty(self) -> bool:
        return self._tty


@pytest.mark.parametrize("tty, ci, shown", [(True, "", True), (True, "true", False),
                                            (False, "", False)])
def test_progress_only_for_a_terminal_outside_ci(monkeypatch, tty, ci, shown):
    monkeypatch.setenv("CI", ci)
    stream = _Stream(tty)
    assert progress.enabled(stream) is shown
    items = list(progress.progress(range(5), desc="sweep", stream=stream))
    assert items == [0, 1, 2, 3, 4]
    assert (stream.getvalue() != "") is shown


def test_progress_manual_bar_is_silent_when_disabled(monkeypatch):
    monkeypatch.setenv("CI", "1")
    stream = _Stream(True)
    with progress.progress(total=3, stream=stream) as bar:
        for _ in range(3):
            bar.update()
    assert stream.getvalue() == ""


def test_progress_closed_stream_is_not_a_terminal():
    stream = io.StringIO()
    stream.close()
    assert progress.enabled(stream) is False


# ----------------------------------------------------------------------------- modes of built balloons

_BUILT_DECKS = [n for n in __import__("tbal.decks.loading", fromlist=["bundled"]).bundled()
                if n.startswith("r1_") or n == "r2_balloon_7p64m"]


@pytest.mark.parametrize("name", _BUILT_DECKS)
def test_modes_of_every_r1_deck_and_r2(name, capsys):
    code, text = run("modes", "--case", name, "--format", "csv")
    assert code == 0
    df = pd.read_csv(io.StringIO(text))
    assert set(df["motion"]) == {"longitudinal", "lateral"}
    assert {"damping_ratio", "time_to_half_s", "natural_frequency_rad_s"} <= set(df.columns)
    assert "note: estimated inputs:" in capsys.readouterr().err


def test_modes_provenance_table():
    code, text = run("modes", "--case", "r3_tethered_printed_aero", "--provenance", "--format", "csv")
    df = pd.read_csv(io.StringIO(text)).set_index("field")
    assert code == 0 and df.loc["cm_q", "source"] == "printed"
    assert df.loc["mass_slug", "source"] == "estimated"


def test_modes_provenance_refused_for_printed_inputs(capsys):
    code, _ = run("modes", "--case", "r3_run3", "--provenance")
    assert code != 0 and "--provenance" in capsys.readouterr().err


def test_rate_damping_scale_damps_the_lateral_motion():
    # doubling every rate derivative moves the least-damped lateral root to the left
    def least(*extra):
        _, text = run("modes", "--case", "r1_bj_46k_nolaro", "--motion", "lateral",
                      "--format", "csv", *extra)
        return pd.read_csv(io.StringIO(text))["real_1_s"].max()

    assert least("--set", "aero.rate_damping_scale=2") < least()


def test_modes_bad_dynamics_field_names_it(capsys):
    code, _ = run("modes", "--case", "r1_bj_46k_nolaro", "--set", "tether.length_ft=-5")
    err = capsys.readouterr().err
    assert code != 0 and "tether.length_ft" in err and "r1_bj_46k_nolaro" in err
    assert "Traceback" not in err
