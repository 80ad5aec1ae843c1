"""Speed of the nonlinear simulation (target: a 300 s simulation in under 2 s).

Run with ``.venv/bin/python -m pytest benchmarks/bench_simulate.py``.
"""

import numpy as np
import pytest

from tbal.tethered import flight_test_system
from tbal.tethered import simulation as sim

TARGET_S = 2.0


@pytest.fixture(scope="module")
def run5_start():
    s = flight_test_system(5)
    q0 = sim.displaced_coordinates(s, aft_ft=150.0)
    m = sim.artificial_payload_slug(s, 0.5)
    return s, q0, m


def test_run5_release_300s(benchmark, run5_start):
    """R3 Fig. 11: 300 s of the 3-link model after a 150 ft aft release."""
    s, q0, m = run5_start
    r = benchmark.pedantic(
        sim.simulate, args=(s, 300.0), kwargs={"q0": q0, "release_payload_slug": m},
        rounds=3, iterations=1,
    )
    benchmark.extra_info["target_s"] = TARGET_S
    benchmark.extra_info["model_evaluations"] = r.n_rhs
    assert r.t_s[-1] == 300.0


def test_run3_gust_response_237s(benchmark):
    """R3 Fig. 17: the 63 s restart with a 40 s side gust (237 s)."""
    s = flight_test_system(3)
    s.equilibrium()
    r = benchmark.pedantic(sim.r3_gust_response, args=(s,), rounds=3, iterations=1)
    assert np.isclose(r.t_s[-1], 300.0)


def test_release_test_with_payload_solve(benchmark):
    """The whole R3 release set-up: displacement, payload search and 300 s of motion."""
    s = flight_test_system(5)
    r = benchmark.pedantic(sim.r3_run5_release, args=(s, 300.0), rounds=2, iterations=1)
    assert r.release_time_s == 1.0
