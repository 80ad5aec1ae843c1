"""``--survival-wind-kt`` and ``--operational-wind-kt`` of ``size``, ``system`` and ``weight``."""

from __future__ import annotations

import contextlib
import io
import json

import pytest
from numpy.testing import assert_allclose

from tbal import cli, wind

SIZE = ["size", "--shape", "bj", "--altitude-ft", "1000", "--payload-lb", "1000",
        "--tether-kind", "nolaro"]
SYSTEM = ["system", "--case", "r1_bj_46k_nolaro", "--no-cable"]
WEIGHT = ["weight", "--case", "r1_bj_46k_nolaro"]


def call(*argv: str) -> tuple[int, str, str]:
    """Run the command line in-process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            code = cli.main(list(argv), out=out)
        except SystemExit as exc:  # argparse's usage errors
            code = exc.code
    return code, out.getvalue(), err.getvalue()


def rows(*argv: str) -> list[dict]:
    code, out, err = call(*argv, "--format", "json")
    assert code == 0, err
    return json.loads(out)


def item(frame: list[dict], name: str):
    return next(r["value"] for r in frame if r.get("symbol", r.get("item")) == name)


def test_size_default_equals_r1_profile_given_exactly():
    base = rows(*SIZE)[0]
    s, o = (repr(float(f(1000.0))) for f in (wind.survival_wind_knots, wind.operational_wind_knots))
    given = rows(*SIZE, "--survival-wind-kt", s, "--operational-wind-kt", o)[0]
    assert base["wind_source"] == wind.R1_PROFILE and given["wind_source"] == "given"
    assert given["minimum_volume_ft3"] == base["minimum_volume_ft3"]
    assert base["survival_wind_kt"] == float(s) and base["operational_wind_kt"] == float(o)


def test_a_60_kt_site_sizes_a_stronger_tether_and_a_bigger_balloon():
    base = rows(*SIZE)[0]
    site = rows(*SIZE, "--survival-wind-kt", "60")[0]
    assert site["minimum_volume_ft3"] > base["minimum_volume_ft3"]
    assert site["survival_wind_kt"] == 60.0 and site["wind_source"] == "survival given"
    assert_allclose(site["operational_wind_kt"], 60.0 / wind.SURVIVAL_FACTOR, rtol=1e-12)
    sys_base = rows(*SYSTEM)[0]
    sys_site = rows(*SYSTEM, "--survival-wind-kt", "60")[0]
    assert sys_site["tether_breaking_strength_lb"] > 2.0 * sys_base["tether_breaking_strength_lb"]
    assert sys_site["tension_survival_lb"] > sys_base["tension_survival_lb"]


def test_the_deck_fields_set_the_same_winds_as_the_flags():
    by_flag = rows(*SYSTEM, "--survival-wind-kt", "50", "--operational-wind-kt", "35")[0]
    by_deck = rows(*SYSTEM, "--set", "system.survival_wind_kt=50",
                   "--set", "system.operational_wind_kt=35 kt")[0]
    assert by_flag == by_deck
    assert by_deck["wind_source"] == "given" and by_deck["operational_wind_kt"] == 35.0


@pytest.mark.parametrize("argv", [SIZE, SYSTEM], ids=["size", "system"])
def test_the_table_names_the_winds(argv):
    code, out, err = call(*argv, "--operational-wind-kt", "30")
    assert code == 0, err
    for word in ("survival_wind_kt", "operational_wind_kt", "wind_source", "operational given"):
        assert word in out


def test_weight_reports_the_winds_and_weighs_in_the_survival_wind():
    base = rows(*WEIGHT)
    site = rows(*WEIGHT, "--survival-wind-kt", "60")
    assert item(base, "WINDSRC") == wind.R1_PROFILE
    assert item(site, "WINDSRC") == "survival given" and item(site, "VELOCITY") == 60.0
    assert_allclose(item(site, "OPWIND"), 60.0 / wind.SURVIVAL_FACTOR, rtol=1e-12)
    assert_allclose(item(base, "VELOCITY"), wind.survival_wind_knots(5000.0), rtol=1e-12)
    assert item(site, "WSUS") > item(base, "WSUS")  # suspension sized on the survival tension
    code, out, err = call(*WEIGHT, "--survival-wind-kt", "60", "--format", "table")
    assert code == 0 and "OPWIND" in out and "survival given" in out


@pytest.mark.parametrize("value", ["0", "-1", "-0.5", "nan", "inf", "abc"])
@pytest.mark.parametrize("flag", ["--survival-wind-kt", "--operational-wind-kt"])
@pytest.mark.parametrize("argv", [SIZE, SYSTEM, WEIGHT], ids=["size", "system", "weight"])
def test_bad_winds_are_refused_naming_the_flag(argv, flag, value):
    code, out, err = call(*argv, flag, value)
    assert code == 2
    assert "Traceback" not in err
    last = err.strip().splitlines()[-1]  # argparse's own refusals print the usage first
    assert last.startswith(f"tbal {argv[0]}: error: ") and flag in last


@pytest.mark.parametrize("argv", [SIZE, SYSTEM, WEIGHT], ids=["size", "system", "weight"])
def test_survival_below_operational_is_refused_with_r1_ratio(argv):
    code, _, err = call(*argv, "--survival-wind-kt", "20", "--operational-wind-kt", "30")
    assert code == 2
    assert "--survival-wind-kt = 20 kt is below --operational-wind-kt = 30 kt" in err
    assert "survival = 1.3 × operational" in err


def test_bad_deck_winds_name_the_field():
    code, _, err = call(*SYSTEM, "--set", "system.survival_wind_kt=0")
    assert code == 2 and "system.survival_wind_kt" in err and "kt" in err
    code, _, err = call(*SYSTEM, "--set", "system.survival_wind_kt=10",
                        "--set", "system.operational_wind_kt=20")
    assert code == 2 and "system.survival_wind_kt = 10 kt is below system.operational_wind_kt" in err
    code, _, err = call(*SYSTEM, "--set", "system.operational_wind_kt=20 ft")
    assert code == 2 and "system.operational_wind_kt" in err


def test_weight_refuses_two_flags_for_the_same_wind():
    code, _, err = call(*WEIGHT, "--wind-knots", "40", "--survival-wind-kt", "50")
    assert code == 2 and "--wind-knots" in err and "--survival-wind-kt" in err


def test_cable_of_a_deck_with_site_winds_hangs_in_them():
    code, base, err = call("cable", "--case", "r1_bj_46k_nolaro")
    assert code == 0, err
    code, site, err = call("cable", "--case", "r1_bj_46k_nolaro", "--set",
                           "system.operational_wind_kt=40")
    assert code == 0, err
    assert "operational 40 kt (operational given" in site and "R1 §I design profile" in base

    def downwind(text: str) -> float:
        line = next(x for x in text.splitlines() if x.startswith("downwind excursion"))
        return float(line.split()[2])

    assert downwind(site) > downwind(base)


def test_size_dynamics_keeps_the_design_winds_beside_the_maps_winds():
    code, out, err = call(*SIZE, "--survival-wind-kt", "40", "--dynamics", "--format", "json")
    assert code == 0, err
    row = json.loads(out)[0]
    assert row["survival_wind_kt"] == 40.0 and row["wind_source"] == "survival given"
    # the stability map's winds at the built balloon's C, from the scaled profile
    assert_allclose(row["dynamics_survival_wind_kt"], 40.0, rtol=1e-3)
    assert row["lateral_survival"] in {"stable", "unstable", "no equilibrium"}
