"""Every sweep is capped before any work, memory is bounded before allocation, progress is
shown only to a person watching, and the batch sizing agrees with the point-by-point solve."""

from __future__ import annotations

import contextlib
import io
import json
import tracemalloc

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tbal import cli, sizing
from tbal.booktools import progress as progress_mod
from tbal.cli import caps
from tbal.sizing import batch, static


def call(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err):
        code = cli.main(list(argv), out=out)
    return code, out.getvalue(), err.getvalue()


def _forbid_sizing(monkeypatch):
    def boom(*args, **kwargs):
        raise AssertionError("a sizing ran before the cap was checked")

    for name in ("minimum_static_volumes", "sizing_result", "size", "minimum_static_volume"):
        monkeypatch.setattr(sizing, name, boom)


def test_size_grid_over_the_cap_is_refused_before_any_sizing(monkeypatch):
    _forbid_sizing(monkeypatch)
    values = [str(v) for v in range(1, 1001)]
    code, out, err = call("size", "--shape", "bj", "--tether-kind", "nolaro",
                          "--altitude-ft", *values, "--payload-lb", *values)
    assert code == 2 and out == ""
    line = err.strip()
    assert len(line.splitlines()) == 1
    assert line.startswith("tbal size: error: 1,000,000 design points")
    assert "--altitude-ft 1,000 values × --payload-lb 1,000 values" in line
    assert "exceed --max-points 20000" in line
    assert line.endswith("pass --max-points 1000000 to go past it")


def test_size_cap_is_the_product_of_the_axes(monkeypatch):
    _forbid_sizing(monkeypatch)
    code, _, err = call("size", "--shape", "bj", "--tether-kind", "nolaro",
                        "--altitude-ft", "1000", "2000", "--payload-lb", "500", "900",
                        "--max-points", "3")
    assert code == 2 and "4 design points" in err and "--max-points 3" in err


def test_size_within_a_raised_cap_runs():
    code, out, err = call("size", "--shape", "bj", "--tether-kind", "nolaro",
                          "--altitude-ft", "5000", "10000", "--payload-lb", "1000",
                          "--max-points", "2", "--format", "json")
    assert code == 0, err
    assert len(json.loads(out)) == 2


@pytest.mark.parametrize("value", ["0", "-5"])
def test_a_cap_below_one_is_refused_naming_the_flag(value):
    code, _, err = call("size", "--shape", "bj", "--tether-kind", "nolaro",
                        "--altitude-ft", "5000", "--payload-lb", "1000", "--max-points", value)
    assert code == 2 and "--max-points" in err and "Traceback" not in err


def test_cable_steps_are_capped_before_solving(monkeypatch):
    from tbal import cable

    def boom(*args, **kwargs):
        raise AssertionError("the cable was solved before its steps were capped")

    monkeypatch.setattr(cable, "solve", boom)
    code, _, err = call("cable", "--breaking-strength-lb", "3813", "--top-altitude-ft", "5000",
                        "--lift-lb", "1058", "--drag-lb", "352", "--step-ft", "0.001")
    assert code == 2
    assert "5,000,000 cable steps" in err and "pass --max-points 5000000 to go past it" in err


def test_cable_default_steps_over_a_low_cap_name_the_flag():
    code, _, err = call("cable", "--case", "r1_bj_46k_nolaro", "--max-points", "5")
    assert code == 2 and "above the cap --max-points = 5" in err
    assert "pass a larger --max-points" in err and "max_steps" not in err


def test_atmosphere_huge_request_is_refused_fast_without_allocating():
    tracemalloc.start()
    try:
        code, out, err = call("atmosphere", "--max-points", "1000000000", "--step-ft", "0.0001")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert code == 2 and out == ""
    assert peak < 20e6  # nothing of the 200 million rows was allocated
    assert "200,000,001 points" in err and "of memory" in err and "budget" in err
    assert "--step-ft" in err


def test_memory_check_against_a_stated_budget():
    assert caps.check_memory(1000, 100.0, "x", "ask less", budget=1e6) == 1e5
    with pytest.raises(ValueError, match=r"25,000 points \(x\) need about 2\.5 MB .* "
                                         r"over the 1 MB budget; ask less"):
        caps.check_memory(25_000, 100.0, "x", "ask less", budget=1e6)
    assert 0 < caps.memory_budget() <= caps.MEMORY_BUDGET_BYTES


def test_memory_budget_follows_the_available_memory(tmp_path, monkeypatch):
    meminfo = tmp_path / "meminfo"
    meminfo.write_text("MemTotal: 100 kB\nMemAvailable: 1000 kB\n")
    assert caps._available_bytes(meminfo) == 1000 * 1024
    assert caps._available_bytes(tmp_path / "missing") == float("inf")


def test_atmosphere_within_the_budget_still_runs():
    code, out, _ = call("atmosphere", "--from-ft", "0", "--to-ft", "10", "--step-ft", "1",
                        "--format", "csv")
    assert code == 0 and len(out.splitlines()) == 12


def test_sweep_points_is_the_product_of_the_axes():
    n, what = caps.sweep_points((("--a", 3), ("--b", 1)))
    assert n == 3 and what == "--a 3 values × --b 1 value"


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_is_disabled_when_not_a_tty(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    assert progress_mod.progress(range(3), stream=io.StringIO()).disable
    assert not progress_mod.enabled(io.StringIO())
    assert progress_mod.enabled(_Tty())
    monkeypatch.setenv("CI", "1")
    assert not progress_mod.enabled(_Tty())


def test_size_sweep_writes_no_bar_when_not_a_tty(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    code, _, err = call("size", "--shape", "bj", "--tether-kind", "nolaro",
                        "--altitude-ft", "5000", "10000", "--payload-lb", "1000")
    assert code == 0 and "sizing" not in err and "\r" not in err


def test_stability_winds_are_capped_before_the_system_is_built(monkeypatch):
    from tbal.tethered import builder

    def boom(*args, **kwargs):
        raise AssertionError("the system was built before the winds were capped")

    monkeypatch.setattr(builder, "build", boom)
    winds = [str(w) for w in range(1, 31)]
    code, _, err = call("stability", "--case", "r1_bj_46k_nolaro", "--wind-kt", *winds,
                        "--max-points", "20")
    assert code == 2 and "30 winds (--wind-kt 30 values) exceed --max-points 20" in err
    code, _, err = call("stability", "--case", "r1_bj_46k_nolaro", "--max-points", "5")
    assert code == 2 and "20 winds" in err  # the default map's winds count too


def test_stability_map_reports_each_wind_and_keeps_its_result():
    from tbal import tethered
    from tbal.tethered import stability_map as sm

    system = tethered.flight_test_system(3)
    calls = []
    fresh = sm.stability_map(system, (4.0, 8.0), on_wind=lambda: calls.append(1))
    assert len(calls) == 2
    assert fresh.to_frame().equals(sm.stability_map(system, (4.0, 8.0)).to_frame())
    with pytest.raises(ValueError, match=r"winds_kt must hold 1 to 1 winds \(max_winds\)"):
        sm.stability_map(system, (4.0, 8.0), max_winds=1)


# the bracket of each point is bisected to 0.01 ft³; the scalar root is within its
# 1 ft³ tolerance (brentq, xtol=1): the two agree within that tolerance
_ATOL_FT3 = static.XTOL_FT3
_RTOL = 1e-6


@pytest.mark.parametrize("shape, kind, payloads, kwargs", [
    ("bj", "nolaro", (1000.0,), {}),
    ("vee", "amgal", (200.0, 3000.0), {"excess_buoyancy": 0.1}),
    ("gac1649_thick", "amgal", (800.0,), {"tether_strength_lb": 5000.0}),
    ("bj", "nolaro", (10.0,), {}),  # small payload: the search extends below 5,000 ft³
])
def test_batch_volumes_agree_with_the_point_by_point_solve(shape, kind, payloads, kwargs):
    h = np.array([0.0, 3000.0, 9000.0, 15000.0, 20000.0])
    pay = np.array(payloads)[:, None]
    sweep = batch.minimum_static_volumes(shape, h, pay, kind, **kwargs)
    hh, pp = (a.ravel() for a in np.broadcast_arrays(h, pay))
    loop, why = [], []
    for a, p in zip(hh, pp):
        try:
            loop.append(static.minimum_static_volume(shape, a, p, kind, **kwargs))
            why.append("")
        except ValueError as exc:
            loop.append(np.nan)
            why.append(str(exc))
    assert sweep.reasons == tuple(why)
    assert np.array_equal(np.isnan(sweep.volume_ft3), np.isnan(loop))
    assert np.array_equal(sweep.solved, ~np.isnan(loop))
    assert_allclose(sweep.volume_ft3, loop, rtol=_RTOL, atol=_ATOL_FT3)
    assert_allclose(sweep.altitude_ft, hh, rtol=0) and assert_allclose(sweep.payload_lb, pp, rtol=0)


def test_batch_reports_points_without_a_solution_with_the_scalar_reason():
    sweep = batch.minimum_static_volumes("bj", [5000.0, 20000.0], [1000.0, 1e6], "nolaro")
    assert np.isfinite(sweep.volume_ft3[0]) and np.isnan(sweep.volume_ft3[1])
    assert sweep.reasons[0] == "" and sweep.reasons[1].startswith("no static solution")
    frame = sweep.to_frame()
    assert list(frame.columns) == ["altitude_ft", "payload_lb", "minimum_volume_ft3", "reason"]


@pytest.mark.parametrize("kwargs, name", [
    ({"altitude_ft": [1000.0, 7e4]}, "altitude_ft"),
    ({"payload_lb": [-1.0]}, "payload_lb"),
    ({"excess_buoyancy": 0.7}, "excess_buoyancy"),
    ({"amgal_shortfall": 0.5}, "amgal_shortfall"),
    ({"tether_strength_lb": -1.0}, "tether_strength_lb"),
    ({"volume_range_ft3": (10.0, 1.0)}, "volume_range_ft3"),
])
def test_batch_refuses_bad_input_naming_it(kwargs, name):
    args = {"altitude_ft": [1000.0], "payload_lb": [500.0], **kwargs}
    with pytest.raises(ValueError, match=name):
        batch.minimum_static_volumes("bj", args.pop("altitude_ft"), args.pop("payload_lb"),
                                     "nolaro", **args)


def test_sizing_result_is_the_second_half_of_size():
    whole = sizing.size("bj", 10000.0, 1000.0, "nolaro")
    part = sizing.sizing_result("bj", 10000.0, 1000.0, "nolaro", whole.volume_ft3)
    assert part.volume_ft3 == whole.volume_ft3 and part.reasons == whole.reasons
    assert part.system.to_frame().equals(whole.system.to_frame())


def test_size_command_agrees_with_size():
    code, out, err = call("size", "--shape", "vee", "--tether-kind", "amgal",
                          "--altitude-ft", "3000", "12000", "--payload-lb", "500", "1500",
                          "--format", "json")
    assert code == 0, err
    rows = json.loads(out)
    assert [(r["altitude_ft"], r["payload_lb"]) for r in rows] == [
        (3000.0, 500.0), (3000.0, 1500.0), (12000.0, 500.0), (12000.0, 1500.0)]
    for r in rows:
        ref = sizing.size("vee", r["altitude_ft"], r["payload_lb"], "amgal")
        assert_allclose(float(r["minimum_volume_ft3"]), ref.volume_ft3, rtol=_RTOL,
                        atol=_ATOL_FT3)
        assert r["feasible"] == ref.feasible
