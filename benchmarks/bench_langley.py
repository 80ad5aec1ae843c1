"""Benchmarks for tbal.langley: Monte Carlo of the yaw tests, vectorized against a loop.

The Monte Carlo is :func:`tbal.langley.pendulum_montecarlo.monte_carlo_yaw`; the loop solves
:func:`tbal.langley.yaw_pendulum.yaw_properties` one sample at a time.

Run directly (``python benchmarks/bench_langley.py``) for timings and the ratio, or
with pytest-benchmark (``pytest benchmarks/bench_langley.py``).
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from tbal.langley import pendulum_montecarlo as mc
from tbal.langley import yaw_pendulum as yaw

TRUTH = yaw.YawTruth()
SETUP = yaw.YawSetup(frame_length_m=6.24)
N = 20_000


def vectorized(n: int = N) -> None:
    """One vectorized Monte Carlo call over ``n`` samples."""
    mc.monte_carlo_yaw(TRUTH, SETUP, n_samples=n, seed=0)


def loop(n: int = N) -> None:
    """The same samples solved one at a time."""
    cp, bf = yaw.synthesize_yaw_tests(TRUTH, SETUP)
    rng = np.random.default_rng(0)
    for _ in range(n):
        e = 1.0 + 0.01 * rng.standard_normal(6)
        yaw.yaw_properties(
            replace(cp, period_s=cp.period_s * e[0], period_vacuum_s=cp.period_vacuum_s * e[1]),
            replace(bf, omega_rad_s=bf.omega_rad_s * e[2], node_line_m=bf.node_line_m * e[3],
                    t1_n=bf.t1_n * e[4], t2_n=bf.t2_n * e[5]),
            TRUTH.m_s_kg, TRUTH.a_m, TRUTH.m_g_kg, TRUTH.b_m, TRUTH.i_zz_g)


def test_monte_carlo_vectorized(benchmark):
    benchmark(vectorized)


def test_monte_carlo_loop(benchmark):
    benchmark.pedantic(loop, args=(2000,), rounds=1, iterations=1)


def main() -> None:
    t0 = time.perf_counter()
    vectorized()
    tv = time.perf_counter() - t0
    n_loop = 2000
    t0 = time.perf_counter()
    loop(n_loop)
    tl = (time.perf_counter() - t0) * N / n_loop
    print(f"Monte Carlo yaw tests, {N} samples: vectorized {tv * 1e3:.1f} ms, "
          f"loop {tl * 1e3:.0f} ms (extrapolated from {n_loop}), ratio {tl / tv:.0f}x")


if __name__ == "__main__":
    main()
