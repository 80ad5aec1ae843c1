"""Every command of the parser under a battery of bad arguments.

Whatever is wrong (a non-number, NaN or infinity, a value out of range, an
unknown flag, a missing value, an unknown case, an unwritable ``-o``) the
command ends with exit status 2, a message on standard error that names the
flag, and no Python traceback.  The commands and their numeric options are
read from the parser, so a new command or flag is covered as soon as it has a
quick successful invocation in ``BASE``.
"""

from __future__ import annotations

import argparse
import contextlib
import io

import pytest

from tbal import cli

PARSER = cli.build_parser()
SUBCOMMANDS = next(a for a in PARSER._actions if isinstance(a, argparse._SubParsersAction)).choices

#: a quick, successful invocation of each command; the bad arguments are added to it.
BASE: dict[str, list[str]] = {
    "atmosphere": ["atmosphere", "--altitude-ft", "0", "5000"],
    "cable": ["cable", "--breaking-strength-lb", "3813", "--top-altitude-ft", "5000",
              "--lift-lb", "1058", "--drag-lb", "352"],
    "weight": ["weight", "--case", "r1_bj_46k_nolaro"],
    "system": ["system", "--case", "r1_bj_46k_nolaro", "--no-cable"],
    "size": ["size", "--shape", "bj", "--altitude-ft", "5000", "--payload-lb", "1000",
             "--tether-kind", "nolaro"],
    "modes": ["modes", "--case", "r4_lacate", "--plane", "1"],
    "stability": ["stability", "--case", "r1_bj_46k_nolaro", "--wind-kt", "20"],
    "scorecard": ["scorecard", "--report", "R4", "--table", "2", "--summary-only"],
    "rerun": ["rerun", "r1/s1_introduction", "--list"],
    "cases": ["cases", "r4_lacate"],
}

#: the sweep flags of ``atmosphere`` only act without --altitude-ft.
SWEEP = ["atmosphere", "--from-ft", "0", "--to-ft", "5000", "--step-ft", "1000"]

#: values out of each flag's range (the flag's own documented domain).
OUT_OF_RANGE: dict[tuple[str, str], list[str]] = {
    ("atmosphere", "--altitude-ft"): ["-1e6", "1e9", "1e300"],
    ("atmosphere", "--from-ft"): ["-1e6", "1e9"],
    ("atmosphere", "--to-ft"): ["1e9", "-1e6"],
    ("atmosphere", "--step-ft"): ["0", "-1", "1e-3"],
    ("atmosphere", "--purity"): ["0", "-0.5", "1.5"],
    ("atmosphere", "--max-points"): ["0", "-5"],
    ("size", "--max-points"): ["0", "-5"],
    ("cable", "--max-points"): ["0", "-5"],
    ("stability", "--max-points"): ["0", "-5"],
    ("cable", "--breaking-strength-lb"): ["0", "-1"],
    ("cable", "--top-altitude-ft"): ["-100", "1e9"],
    ("cable", "--lift-lb"): ["-1", "0"],
    ("cable", "--drag-lb"): ["-1"],
    ("cable", "--wind-scale"): ["-1"],
    ("cable", "--step-ft"): ["0", "-1"],
    ("cable", "--cd"): ["-1"],
    ("cable", "--ground-altitude-ft"): ["-1e9", "1e9"],
    ("cable", "--safety-factor"): ["0", "-1"],
    ("cable", "--volume-ft3"): ["0", "-1"],
    ("cable", "--altitude-ft"): ["-1", "1e9"],
    ("cable", "--payload-lb"): ["-1"],
    ("cable", "--operating-time-hr"): ["-1"],
    ("cable", "--amgal-shortfall"): ["-0.1", "0.5"],
    ("weight", "--volume-ft3"): ["0", "-1"],
    ("weight", "--altitude-ft"): ["-1", "1e9"],
    ("weight", "--payload-lb"): ["-1"],
    ("weight", "--operating-time-hr"): ["-1"],
    ("weight", "--amgal-shortfall"): ["-0.1", "0.5"],
    ("weight", "--wind-knots"): ["-1"],
    ("weight", "--alpha-deg"): ["-100", "1e9"],
    ("system", "--volume-ft3"): ["0", "-1"],
    ("system", "--altitude-ft"): ["-1", "1e9"],
    ("system", "--payload-lb"): ["-1"],
    ("system", "--operating-time-hr"): ["-1"],
    ("system", "--amgal-shortfall"): ["-0.1", "0.5"],
    ("size", "--altitude-ft"): ["-1", "1e9"],
    ("size", "--payload-lb"): ["-1"],
    ("size", "--excess-buoyancy"): ["-0.1", "0.6"],
    ("size", "--amgal-shortfall"): ["-0.1", "0.5"],
    ("size", "--tether-strength-lb"): ["0", "-1"],
    ("weight", "--survival-wind-kt"): ["0", "-1"],
    ("weight", "--operational-wind-kt"): ["0", "-1"],
    ("system", "--survival-wind-kt"): ["0", "-1"],
    ("system", "--operational-wind-kt"): ["0", "-1"],
    ("size", "--survival-wind-kt"): ["0", "-1"],
    ("size", "--operational-wind-kt"): ["0", "-1"],
    ("modes", "--plane"): ["0", "4"],
    ("stability", "--wind-kt"): ["-1", "-1e9"],
    ("rerun", "--timeout-s"): ["0", "-1"],
}

#: single cases that fail because of code owned elsewhere (tbal/cli/design.py or the R1
#: physics); strict, so each is noticed when it is fixed.
KNOWN: dict[tuple[str, str, str], str] = {}


def call(argv: list[str]) -> tuple[int, str, str]:
    """Run the command line in-process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            code = cli.main(argv, out=out)
        except SystemExit as exc:  # argparse's usage errors
            code = exc.code
    return code, out.getvalue(), err.getvalue()


def flag_options(command: str) -> list[argparse.Action]:
    """The options of a command that take a value."""
    return [a for a in SUBCOMMANDS[command]._actions
            if a.option_strings and a.nargs != 0 and a.dest != "help"]


def numeric_options(command: str) -> list[tuple[str, str]]:
    return [(command, max(a.option_strings, key=len)) for a in flag_options(command)
            if a.type in (float, int)]


def base_for(command: str, flag: str) -> list[str]:
    """The base invocation without ``flag`` and its values (a repeated option is refused)."""
    start = BASE[command]
    if command == "atmosphere" and flag in ("--from-ft", "--to-ft", "--step-ft"):
        start = SWEEP
    if command == "cable" and flag in ("--volume-ft3", "--altitude-ft", "--payload-lb",
                                        "--operating-time-hr", "--amgal-shortfall"):
        start = ["cable", "--case", "r1_bj_46k_nolaro"]  # these flags change the deck
    if flag == "--amgal-shortfall" and command in ("system", "size"):  # NOLARO refuses it
        start = [{"r1_bj_46k_nolaro": "r1_bj_75k_amgal", "nolaro": "amgal"}.get(t, t)
                 for t in start]
    base, skip = [], False
    for token in start:
        if token.startswith("--"):
            skip = token == flag
        if not skip:
            base.append(token)
    return base


def param(command: str, flag: str, value: str):
    reason = KNOWN.get((command, flag, value))
    marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
    return pytest.param(command, flag, value, marks=marks, id=f"{command} {flag}={value}")


def assert_refused(code: int, err: str, *names: str) -> None:
    assert "Traceback" not in err, err
    assert code == 2, err
    assert any(name in err for name in names), err


# ----------------------------------------------------------------------------- the parser


def test_every_command_has_a_base_invocation():
    assert set(SUBCOMMANDS) == set(BASE)


def test_every_numeric_option_has_out_of_range_values_or_is_unbounded():
    numeric = {key for c in SUBCOMMANDS for key in numeric_options(c)}
    assert set(OUT_OF_RANGE) <= numeric  # the table names real flags
    unbounded = numeric - set(OUT_OF_RANGE)
    assert not unbounded, unbounded


@pytest.mark.parametrize("command", sorted(BASE))
def test_the_base_invocations_succeed(command):
    code, out, err = call(BASE[command])
    assert code == 0 and out and "Traceback" not in err, err


# ----------------------------------------------------------------------------- argparse level


@pytest.mark.parametrize("command", sorted(BASE))
def test_unknown_flag(command):
    code, _, err = call([*BASE[command], "--no-such-flag", "1"])
    assert_refused(code, err, "--no-such-flag")


@pytest.mark.parametrize(
    "command, flag",
    [(c, max(a.option_strings, key=len)) for c in sorted(BASE) for a in flag_options(c)],
)
def test_missing_value(command, flag):
    code, _, err = call([*BASE[command], flag])
    assert_refused(code, err, flag)


@pytest.mark.parametrize(
    "command, flag, value",
    [param(c, f, v) for cmd in sorted(BASE) for c, f in numeric_options(cmd)
     for v in ("abc", "1,5", "")],
)
def test_not_a_number(command, flag, value):
    code, _, err = call([*base_for(command, flag), f"{flag}={value}"])
    assert_refused(code, err, flag)


@pytest.mark.parametrize(
    "command, flag, value",
    [param(c, f, v) for cmd in sorted(BASE) for c, f in numeric_options(cmd)
     for v in ("nan", "inf", "-inf")],
)
def test_not_finite(command, flag, value):
    code, _, err = call([*base_for(command, flag), f"{flag}={value}"])
    assert_refused(code, err, flag)
    if not SUBCOMMANDS[command]._option_string_actions[flag].choices:
        assert "finite" in err or "invalid" in err


# ----------------------------------------------------------------------------- ranges


@pytest.mark.parametrize(
    "command, flag, value",
    [param(c, f, v) for (c, f), values in sorted(OUT_OF_RANGE.items()) for v in values],
)
def test_out_of_range(command, flag, value):
    code, _, err = call([*base_for(command, flag), f"{flag}={value}"])
    assert_refused(code, err, flag)


def test_range_messages_share_one_form():
    forms = []
    for argv in (["atmosphere", "--step-ft", "0"], ["atmosphere", "--purity", "2"],
                 ["rerun", "r1/s1_introduction", "--timeout-s", "0"],
                 ["atmosphere", "--altitude-ft", "1e9"]):
        code, _, err = call(argv)
        assert code == 2
        forms.append(err)
    for err in forms:
        assert " must lie in " in err and "; got " in err, err
    assert "(0, inf) ft; got 0 ft" in forms[0]  # open at 0 and at infinity
    assert "(0, 1]; got 2" in forms[1]


# ----------------------------------------------------------------------------- cases, files


@pytest.mark.parametrize("command", sorted(c for c in BASE if "--case" in SUBCOMMANDS[c]._option_string_actions))
def test_unknown_case_name(command):
    code, _, err = call([command, "--case", "no_such_case"])
    assert_refused(code, err, "--case")
    assert "no bundled case 'no_such_case'" in err


@pytest.mark.parametrize("command", sorted(c for c in BASE if "--case" in SUBCOMMANDS[c]._option_string_actions))
def test_missing_case_file(command, tmp_path):
    code, _, err = call([command, "--case", str(tmp_path / "nothing.toml")])
    assert_refused(code, err, "nothing.toml")


@pytest.mark.parametrize("command", sorted(c for c in BASE if "--set" in SUBCOMMANDS[c]._option_string_actions))
def test_bad_set(command):
    argv = [a for a in BASE[command]]
    if "--case" not in argv:
        argv = [command, "--case", "r1_bj_46k_nolaro"]
    code, _, err = call([*argv, "--set", "no_equals_sign"])
    assert_refused(code, err, "--set")
    code, _, err = call([*argv, "--set", "system.no_such_field=1"])
    assert_refused(code, err, "system.no_such_field")


def test_unknown_bundled_case_to_print():
    code, _, err = call(["cases", "no_such_case"])
    assert_refused(code, err, "no_such_case")


def test_unknown_chapter():
    code, _, err = call(["rerun", "r9/no_such_chapter", "--list"])
    assert_refused(code, err, "r9/no_such_chapter")


@pytest.mark.parametrize("target", ["file", "under_a_file"])
def test_unwritable_output_folder(target, tmp_path):
    existing = tmp_path / "existing.txt"
    existing.write_text("x")
    out = existing if target == "file" else existing / "sub"
    code, _, err = call(["rerun", "r1/s1_introduction", "-o", str(out)])
    assert_refused(code, err, "-o/--output-dir")


@pytest.mark.parametrize(
    "command, flag, value",
    [param(c, f, v) for cmd in sorted(BASE) for c, f in numeric_options(cmd)
     for v in ("1e300", "-1e300", "0")],
)
def test_extreme_values_never_leak(command, flag, value):
    """Huge, hugely negative or zero values: an answer, or a one-line refusal naming the flag."""
    code, _, err = call([*base_for(command, flag), f"{flag}={value}"])
    assert "Traceback" not in err and "internal error" not in err, err
    assert code in (0, 2), err
    if code == 2:
        assert flag in err, err


@pytest.mark.parametrize("argv, field", [
    (["modes", "--case", "r3_run3", "--set", "system.n_links=100000"], "system.n_links"),
    (["modes", "--case", "r3_run3", "--set", "system.wind_scale=-1"], "system.wind_scale"),
    (["modes", "--case", "r4_lacate", "--set", "system.m0=nan"], "m0"),
    (["modes", "--case", "r4_lacate", "--set", "system.r1='3 s'"], "system.r1"),
    (["system", "--case", "r1_bj_46k_nolaro", "--set", "system.altitude_ft=1e9"], "system.altitude_ft"),
    (["weight", "--case", "r1_bj_46k_nolaro", "--set", "system.volume_ft3=0"], "system.volume_ft3"),
    (["system", "--case", "r1_bj_46k_nolaro", "--set", 'system.payload_lb="50 kg"'], "a force in lb"),
    (["modes", "--case", "r4_lacate", "--set", "system.m0=" + "[" * 5000 + "]" * 5000], "system.m0"),
])
def test_out_of_range_deck_fields_name_the_field(argv, field):
    code, _, err = call(argv)
    assert_refused(code, err, field)
