"""Timings of tbal.tethered: the linear lateral model of R3 Table VIII (target < 5 ms).

* ``bench_lateral_modes`` — build the lateral model at the (memoized) equilibrium by
  central differences of the nonlinear 3-D forces, then its roots, damping (python-control)
  and labelled mode shapes: the baseline;
* ``bench_lateral_roots`` — the same model, roots only;
* ``bench_lateral_modes_cold`` — with the equilibrium solved again first;
* ``bench_longitudinal_modes`` — the longitudinal model, roots and modes;
* ``bench_accelerations`` — one evaluation of the nonlinear q̈ (what a time-domain
  integration calls thousands of times).

Run with ``python benchmarks/bench_r3_modes.py`` or through ``benchmarks/run.py``.
"""

from __future__ import annotations

import time

import numpy as np

from tbal import tethered_linear
from tbal.tethered import printout_case

BASELINES = {"bench_lateral_roots": "bench_lateral_modes",
             "bench_lateral_modes_cold": "bench_lateral_modes",
             "bench_longitudinal_modes": "bench_lateral_modes",
             "bench_accelerations": "bench_lateral_modes"}

_CASE = printout_case("VIII")
_EQ = _CASE.equilibrium()
_Q = _EQ.q.copy()
_QD = np.zeros_like(_Q)


def bench_lateral_modes() -> None:
    """Lateral model of run 3 (Table VIII case): build, roots and modes."""
    _CASE.lateral().modes()


def bench_lateral_roots() -> None:
    """Lateral model: build and roots only."""
    _CASE.lateral().poles()


def bench_lateral_modes_cold() -> None:
    """Equilibrium solved again, then the lateral model and its modes."""
    tethered_linear._equilibrium_cached.cache_clear()
    _CASE.lateral().modes()


def bench_longitudinal_modes() -> None:
    """Longitudinal model of run 3: build, roots and modes."""
    _CASE.longitudinal().modes()


def bench_accelerations() -> None:
    """One evaluation of the nonlinear generalized accelerations."""
    _CASE.generalized_accelerations(_Q, _QD)


def _best(fn, number: int = 20, repeat: int = 7) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


if __name__ == "__main__":
    base = _best(bench_lateral_modes)
    print(f"lateral model + roots + modes   {base * 1e3:8.3f} ms   (target < 5 ms)")
    for fn in (bench_lateral_roots, bench_lateral_modes_cold, bench_longitudinal_modes,
               bench_accelerations):
        t = _best(fn)
        print(f"{fn.__name__:32s}{t * 1e3:8.3f} ms   ratio to baseline {t / base:6.3f}")
