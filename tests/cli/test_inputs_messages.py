"""No input silently dropped, one message style, explicit edge results.

Each case is a command line a user may type: ``--set`` with two fields in one
item, a repeated ``--case``, a flag that does not apply to the deck, a closed
standard output, a terminal without UTF-8, a mass for a force.  The command
either does what was asked or ends with one line ``tbal CMD: error: ...``
naming the flag or field, and never a traceback.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys

import pytest

from tbal import cli


def call(*argv: str) -> tuple[int, str, str]:
    """Run the command line in-process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err):
        try:
            code = cli.main(list(argv), out=out)
        except SystemExit as exc:  # argparse's usage errors
            code = exc.code
    return code, out.getvalue(), err.getvalue()


def shell(argv: list[str], env: dict[str, str] | None = None, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tbal", *argv], capture_output=True, text=True,
                          timeout=120, env={**os.environ, **(env or {})}, **kw)


def refused(code: int, err: str, *words: str) -> None:
    assert code == 2, err
    assert "Traceback" not in err and "internal error" not in err, err
    lines = err.strip().splitlines()
    assert lines[-1].startswith("tbal ") and ": error: " in lines[-1], err
    for w in words:
        assert w in err, (w, err)


# ----------------------------------------------------------------------------- --set


SYSTEM = ("system", "--case", "r1_bj_46k_nolaro", "--no-cable")


@pytest.mark.parametrize("item, words", [
    ("system.payload_lb=1200\nvolume_ft3=1", ["--set", "line break", "exactly one"]),
    ("system.payload_lb=1200\rvolume_ft3=1", ["--set", "line break"]),
    ("system.payload_lb=1200=3", ["--set", "second '='"]),
    ("system.payload_lb=", ["--set", "SECTION.FIELD=VALUE"]),
    ("payload_lb=1200", ["--set", "SECTION.FIELD=VALUE"]),
    ("=1200", ["--set", "SECTION.FIELD=VALUE"]),
])
def test_set_takes_exactly_one_field(item, words):
    refused(*call(*SYSTEM, "--set", item)[::2], *words)


def test_set_of_one_field_twice_is_refused():
    code, _, err = call(*SYSTEM, "--set", "system.payload_lb=1200", "--set",
                        "system.payload_lb=900")
    refused(code, err, "--set system.payload_lb given twice")


def test_set_and_a_flag_for_the_same_field_are_refused():
    code, _, err = call(*SYSTEM, "--set", "system.payload_lb=1200", "--payload-lb", "900")
    refused(code, err, "--payload-lb", "--set system.payload_lb")


def test_two_set_items_both_apply():
    code, out, _ = call(*SYSTEM, "--set", "system.payload_lb=1234", "--set",
                        "system.altitude_ft=4321", "--format", "json")
    row = json.loads(out)[0]
    assert code == 0 and row["payload_lb"] == 1234 and row["altitude_ft"] == 4321


# ----------------------------------------------------------------------------- repeats


@pytest.mark.parametrize("argv, flag", [
    (["modes", "--case", "r3_run3", "--case", "r4_lacate"], "--case"),
    (["modes", "--case", "r4_lacate", "--plane", "1", "--plane", "2"], "--plane"),
    (["atmosphere", "--altitude-ft", "0", "--altitude-ft", "5000"], "--altitude-ft"),
    (["atmosphere", "--alt", "0", "--altitude-ft", "5000"], "--altitude-ft"),  # abbreviated
    (["atmosphere", "--altitude-ft", "0", "--format", "csv", "--format", "json"], "--format"),
    (["system", "--case", "r1_bj_46k_nolaro", "--payload-lb", "1", "--payload-lb", "2"],
     "--payload-lb"),
])
def test_a_repeated_option_is_refused(argv, flag):
    code, _, err = call(*argv)
    refused(code, err, f"{flag} given 2 times")


def test_repeatable_options_still_repeat():
    code, out, _ = call("modes", "--case", "r4_lacate", "--plane", "1", "--set", "system.m3=12",
                        "--set", "system.m2=4", "--format", "json")
    assert code == 0 and {r["plane"] for r in json.loads(out)} == {1}


# ----------------------------------------------------------------------------- inapplicable


@pytest.mark.parametrize("argv, flag, what", [
    (["modes", "--case", "r3_run3", "--plane", "1"], "--plane", "r3_flight_test deck"),
    (["modes", "--case", "r1_bj_46k_nolaro", "--plane", "3"], "--plane", "r1_system deck"),
    (["modes", "--case", "r4_lacate", "--motion", "lateral"], "--motion",
     "r4_linked_balloon deck"),
    (["modes", "--case", "r2_balloon_7p64m", "--provenance", "--shapes"], "--shapes",
     "--provenance"),
    (["atmosphere", "--altitude-ft", "0", "--step-ft", "10"], "--step-ft", "--altitude-ft"),
    (["atmosphere", "--altitude-ft", "0", "--from-ft", "0"], "--from-ft", "--altitude-ft"),
    (["cable", "--case", "r1_bj_46k_nolaro", "--tether", "amgal"], "--tether",
     "--breaking-strength-lb"),
    (["scorecard", "--report", "R4", "--summary-only", "--explanations"], "--explanations",
     "--summary-only"),
    (["scorecard", "--update-baseline", "--report", "R4", "--check"], "--check",
     "--update-baseline"),
    (["system", "--case", "r1_bj_46k_nolaro", "--amgal-shortfall", "0.1"], "--amgal-shortfall",
     "a NOLARO tether"),
    (["size", "--shape", "bj", "--altitude-ft", "5000", "--payload-lb", "1000", "--tether-kind",
      "nolaro", "--amgal-shortfall", "0"], "--amgal-shortfall", "a NOLARO tether"),
    (["rerun", "-o", "somewhere"], "--output-dir", "the list of chapters"),
    (["rerun", "--list"], "--list", "the list of chapters"),
    (["rerun", "r1/s1_introduction", "--list", "-p", "reader_altitude_ft", "1"], "--parameter",
     "--list"),
    (["rerun", "r1/s1_introduction", "--list", "--no-html"], "--no-html", "--list"),
    (["rerun", "r1/s1_introduction", "--list", "--timeout-s", "5"], "--timeout-s", "--list"),
])
def test_an_option_that_does_not_apply_is_refused(argv, flag, what):
    code, _, err = call(*argv)
    refused(code, err, f"{flag} does not apply to", what)


def test_cable_system_flags_without_a_deck_are_used():
    flags = ["--shape", "bj", "--volume-ft3", "60000", "--altitude-ft", "10000",
             "--payload-lb", "1000", "--tether-kind", "nolaro"]
    code, out, err = call("cable", *flags, "--format", "json")
    items = {r["item"]: r["value"] for r in json.loads(out)["cable"]}
    assert code == 0 and items["balloon altitude"] == 10000, err
    code, _, err = call("cable", "--breaking-strength-lb", "3813", "--top-altitude-ft", "5000",
                        "--lift-lb", "1058", "--drag-lb", "352", "--payload-lb", "5")
    refused(code, err, "missing --shape")  # not silently dropped


# ----------------------------------------------------------------------------- messages


@pytest.mark.parametrize("value", ["-1e3", "-1E3", "-.5e3", "-1.5e+2"])
def test_negative_numbers_in_scientific_notation_are_numbers(value):
    code, out, err = call("atmosphere", "--altitude-ft", value, "0", "--format", "json")
    rows = json.loads(out)
    assert code == 0 and rows[0]["altitude_ft"] == float(value), err


def test_negative_infinity_is_a_value_not_an_option():
    code, _, err = call("atmosphere", "--altitude-ft", "-inf")
    refused(code, err, "--altitude-ft must be a finite number")


def test_a_deeply_nested_deck_names_the_deck(tmp_path):
    deck = tmp_path / "deep.toml"
    deck.write_text("[case]\nkind = 'r4_linked_balloon'\n[system]\nm0 = "
                    + "[" * 5000 + "]" * 5000 + "\n", encoding="utf-8")
    code, _, err = call("modes", "--case", str(deck))
    refused(code, err, str(deck), "nested too deeply")


def test_a_deeply_nested_set_value_names_the_field():
    code, _, err = call("modes", "--case", "r4_lacate", "--set",
                        "system.m0=" + "[" * 5000 + "]" * 5000)
    refused(code, err, "system.m0", "nested too deeply")


def test_a_mass_for_a_force_says_so_with_the_conversion():
    code, _, err = call(*SYSTEM, "--set", 'system.payload_lb="50 kg"')
    refused(code, err, "system.payload_lb", "kg is a mass", "a force in lb (lbf)", "110.231 lb")


def test_a_force_for_a_mass_says_so_with_the_conversion():
    code, _, err = call("modes", "--case", "r4_lacate", "--set", 'system.m0="50 lb"')
    refused(code, err, "system.m0", "lb is a force", "a mass in slug", "1.55405 slug")


def test_size_help_describes_the_tether_strength():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    text = sub.choices["size"]._option_string_actions["--tether-strength-lb"].help
    assert "breaking strength" in text and "--tether-kind" in text and "NOLARO" in text


def test_a_closed_standard_output_exits_quietly():
    proc = subprocess.run(f"exec {sys.executable} -m tbal atmosphere --altitude-ft 0 >&-",
                          shell=True, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr


def test_a_reader_that_stops_early_ends_the_command_quietly():
    proc = subprocess.Popen([sys.executable, "-m", "tbal", "atmosphere", "--step-ft", "1",
                             "--to-ft", "15000"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # `| head -0`
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) in (0, 141) and "Traceback" not in err and "error" not in err


def test_an_invalid_mplbackend_is_an_environment_problem():
    proc = shell(["modes", "--case", "r4_lacate", "--plane", "1"], env={"MPLBACKEND": "nonsense"})
    refused(proc.returncode, proc.stderr, "MPLBACKEND", "nonsense")
    assert "r4_lacate" not in proc.stderr  # not blamed on the deck


def test_an_ascii_terminal_gets_ascii_spellings():
    proc = shell(["cases", "r4_lacate"], env={"PYTHONIOENCODING": "ascii"})
    assert proc.returncode == 0 and proc.stdout.isascii(), proc.stderr
    assert "# slug*ft2" in proc.stdout  # 'slug·ft²'


def test_ascii_fallback_spells_or_escapes_every_character():
    import codecs

    from tbal.cli.output import ascii_fallback

    codecs.register_error("tbal_ascii_test", ascii_fallback)
    text = "R1 \u00a7V\u2013\u00a7VI, 46,000 ft\u00b3, \u2014, \u03b6 = 0.1, \u4e00"
    assert text.encode("ascii", "tbal_ascii_test") == \
        b"R1 SV-SVI, 46,000 ft3, -, zeta = 0.1, \\u4e00"


# ----------------------------------------------------------------------------- edge results


def test_calm_air_roots_have_no_time_to_half():
    argv = ("modes", "--case", "r3_run3", "--set", "system.wind_scale=0")
    code, out, err = call(*argv, "--format", "json")
    rows = json.loads(out)
    assert code == 0 and "Warning" not in err and "warning" not in err, err
    assert all(r["time_to_half_s"] is None for r in rows)  # NaN -> null
    code, out, _ = call(*argv)
    assert code == 0 and "\u2014" in out and "-9807" not in out


def test_a_plane_without_a_mode_is_reported():
    code, out, err = call("modes", "--case", "r4_lacate", "--set", "system.I33_3=0",
                          "--plane", "3", "--format", "json")
    assert code == 0 and len(json.loads(out)) == 2
    assert "note: plane 3 has 2 modes for its 4 coordinates" in err and "theta3_3" in err


def test_every_plane_with_all_its_modes_has_no_note():
    code, _, err = call("modes", "--case", "r4_lacate", "--plane", "1", "2")
    assert code == 0 and "note" not in err, err


def test_rerun_prints_the_chapters_extrapolation_notes(monkeypatch, tmp_path):
    """A reader's case beyond a model gets the ``note: extrapolated`` of every command."""
    from pathlib import Path

    import IPython.core.formatters

    from tbal.booktools import rerun

    bundle, meta = IPython.core.formatters.format_display_data(("spin 0.2 rad/s is too fast",))
    meta["scrapbook"] = {"name": "r4gr_extrapolation",
                         "mime_prefix": "application/papermill.record/"}
    nb = {"cells": [{"cell_type": "code", "source": "", "outputs": [
        {"output_type": "display_data", "metadata": meta,
         "data": {"application/papermill.record/" + k: v for k, v in bundle.items()}}]}]}
    executed = tmp_path / "gust_response.ipynb"
    executed.write_text(json.dumps(nb), encoding="utf-8")

    def fake_rerun(chapter, values, output_dir, **kw):
        return rerun.RerunResult(Path(chapter), executed, None, dict(values))

    monkeypatch.setattr(rerun, "rerun", fake_rerun)
    code, out, err = call("rerun", "r4/gust_response", "-p", "spin_rate_rad_s", "0.2",
                          "-o", str(tmp_path / "out"), "--no-html")
    assert code == 0 and str(executed) in out
    assert err.strip().splitlines() == [
        "tbal rerun: note: extrapolated: spin 0.2 rad/s is too fast"]


# ----------------------------------------------------------------------------- properties

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from tbal.cli.flags import NEGATIVE_NUMBER  # noqa: E402
from tbal.cli.options import set_overrides  # noqa: E402

_NAME = st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True)


@settings(max_examples=200, deadline=None)
@given(st.floats(max_value=-1e-300, allow_nan=False, allow_infinity=True))
def test_every_negative_number_reads_as_a_value(x):
    for text in (repr(x), f"{x:e}", f"{x:g}", f"{x:E}"):
        assert NEGATIVE_NUMBER.match(text), text


@settings(max_examples=200, deadline=None)
@given(_NAME, _NAME, st.text(min_size=1, max_size=12).filter(lambda v: v.strip()))
def test_set_keeps_one_field_or_refuses_naming_set(section, field, value):
    item = f"{section}.{field}={value}"
    try:
        out = set_overrides([item])
    except ValueError as exc:
        assert str(exc).startswith("--set ")
        assert "=" in value or len(f"{value}x".splitlines()) > 1 or "\x00" in value
    else:
        assert out == {f"{section}.{field}": value.strip()}
        assert "=" not in value
