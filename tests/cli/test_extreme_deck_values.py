"""An R4 deck with an extreme value: one line on stderr naming the field and its range, exit 2."""

from __future__ import annotations

import io
import warnings

import pytest

from tbal import cli


@pytest.mark.parametrize("setting, text", [
    ("system.m0=1e200", "m0 must lie in [1e-06, 1e+06] slug; got 1e+200 slug"),
    ("system.r1=1e150", "r1 must lie in [0.001, 100000] ft; got 1e+150 ft"),
    ("system.I22_1=1e300", "I22_1 must lie in [0, 1e+12] slug·ft²; got 1e+300 slug·ft²"),
    ("system.k3=1e-300", None),  # inside [0, 1e12]: the modes are computed
    ("system.c2=1e-300", "c2 must be 0 or lie in [1e-06, 1e+08] lb·ft·s/rad"),
])
def test_an_r4_deck_value_outside_its_range_is_one_line_naming_the_field(setting, text, capsys):
    out = io.StringIO()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        code = cli.main(["modes", "--case", "r4_lacate", "--plane", "1", "--set", setting],
                        out=out)
    err = capsys.readouterr().err
    errors = [line for line in err.splitlines() if "error" in line]
    if text is None:
        assert code == 0 and not errors, err
        assert "frequency_rad_s" in out.getvalue()
        return
    assert code == 2
    assert len(errors) == 1 and errors[0].startswith("tbal modes: error: "), err
    assert text in errors[0], errors[0]
    assert "r4_lacate.toml" in errors[0] and "Traceback" not in err


def test_a_calm_wind_stability_map_warns_nothing(capsys):
    # in a calm the lateral motion has a neutral root (a pole at 0): its damping ratio is
    # undefined and printed empty, without a division warning
    out = io.StringIO()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        code = cli.main(["stability", "--case", "r1_bj_46k_nolaro", "--wind-kt", "0",
                         "--format", "csv"], out=out)
    err = capsys.readouterr().err
    assert code == 0 and "Warning" not in err, err
    lateral = [line for line in out.getvalue().splitlines() if ",lateral," in line]
    assert len(lateral) == 1 and lateral[0].split(",")[2:4] == ["0.0", ""], lateral
