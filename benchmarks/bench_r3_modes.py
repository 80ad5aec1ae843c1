"""Timings of tbal.tethered: linear lateral model (target < 5 ms) and nonlinear q̈ (R3).

* ``bench_lateral_modes`` — build the lateral model at the (memoized) equilibrium by
  central differences of the nonlinear 3-D forces, then its roots, damping (python-control)
  and labelled mode shapes: the baseline of the linear benchmarks;
* ``bench_lateral_roots`` — the same model, roots only;
* ``bench_lateral_modes_cold`` — with the equilibrium solved again first;
* ``bench_longitudinal_modes`` — the longitudinal model, roots and modes;
* ``bench_accelerations`` — one evaluation of the nonlinear q̈ of run 3 near its
  equilibrium (what a time-domain integration calls thousands of times), compared with
  ``bench_accelerations_reference``, the same q̈ evaluated term by term
  (``reference_accelerations`` of ``tests/oracles/tethered_reference.py``);
* ``bench_accelerations_batch`` — q̈ for 18 states at once (a finite-difference Jacobian
  of an implicit integrator), against ``bench_accelerations_batch_reference``;
* ``bench_simulation_300s`` — 300 s of run 3 with ``scipy.integrate.solve_ivp`` (RK45,
  rtol 1e-6, atol 1e-8; about 8,000 q̈ calls) after a 150 ft lateral displacement in a
  3 ft/s side gust (target < 2 s), against ``bench_simulation_300s_reference``, the same
  integration with the term-by-term q̈.

Run with ``python benchmarks/bench_r3_modes.py`` (prints times and ratios) or through
``benchmarks/run.py``.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.integrate import solve_ivp

import sys
from pathlib import Path

from tbal.tethered import flight_test_system, printout_case, state_derivative
from tbal.tethered.equilibrium import clear_equilibrium_cache

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from oracles import tethered_reference  # noqa: E402  (the term-by-term test oracle)

BASELINES = {"bench_lateral_roots": "bench_lateral_modes",
             "bench_lateral_modes_cold": "bench_lateral_modes",
             "bench_longitudinal_modes": "bench_lateral_modes",
             "bench_accelerations": "bench_accelerations_reference",
             "bench_accelerations_reference": "bench_accelerations_reference",
             "bench_accelerations_batch": "bench_accelerations_batch_reference",
             "bench_accelerations_batch_reference": "bench_accelerations_batch_reference",
             "bench_simulation_300s": "bench_simulation_300s_reference",
             "bench_simulation_300s_reference": "bench_simulation_300s_reference"}

_CASE = printout_case("VIII")
_EQ = _CASE.equilibrium()
_RUN3 = flight_test_system(3)
_N = _RUN3.n_coordinates
_RNG = np.random.default_rng(0)
_Q = _RUN3.equilibrium().q + _RNG.normal(0.0, 0.01, _N)
_QD = _RNG.normal(0.0, 0.01, _N)
_QB = _RUN3.equilibrium().q + _RNG.normal(0.0, 0.01, (18, _N))
_QDB = _RNG.normal(0.0, 0.01, (18, _N))
_Y0 = np.zeros(2 * _N)
_Y0[:_N] = _RUN3.equilibrium().q
_Y0[_RUN3.n_links:2 * _RUN3.n_links] = 150.0 / _RUN3.tether_length_ft   # 150 ft to the right
_SIDE_GUST = np.array([0.0, 3.0, 0.0])
_SIM = {"t_span": (0.0, 300.0), "y0": _Y0, "method": "RK45", "rtol": 1e-6, "atol": 1e-8}


def _gust(t: float) -> np.ndarray:
    return _SIDE_GUST


def _rhs(t: float, y: np.ndarray) -> np.ndarray:
    return state_derivative(_RUN3, t, y, _gust)


def _rhs_reference(t: float, y: np.ndarray) -> np.ndarray:
    return np.concatenate([y[_N:], tethered_reference.reference_accelerations(
        _RUN3, y[:_N], y[_N:], t, _gust)])


def bench_lateral_modes() -> None:
    """Lateral model of run 3 (Table VIII case): build, roots and modes."""
    _CASE.lateral().modes()


def bench_lateral_roots() -> None:
    """Lateral model: build and roots only."""
    _CASE.lateral().poles()


def bench_lateral_modes_cold() -> None:
    """Equilibrium solved again, then the lateral model and its modes."""
    clear_equilibrium_cache()
    _CASE.lateral().modes()


def bench_longitudinal_modes() -> None:
    """Longitudinal model of run 3: build, roots and modes."""
    _CASE.longitudinal().modes()


def bench_accelerations() -> None:
    """One evaluation of the nonlinear generalized accelerations."""
    _RUN3.generalized_accelerations(_Q, _QD)


def bench_accelerations_reference() -> None:
    """The same q̈, evaluated term by term."""
    tethered_reference.reference_accelerations(_RUN3, _Q, _QD)


def bench_accelerations_batch() -> None:
    """q̈ of 18 states in one call."""
    _RUN3.generalized_accelerations(_QB, _QDB)


def bench_accelerations_batch_reference() -> None:
    """The same 18 states, term by term."""
    tethered_reference.reference_accelerations(_RUN3, _QB, _QDB)


def bench_simulation_300s() -> None:
    """300 s of run 3 after a lateral displacement in a side gust (solve_ivp RK45)."""
    solve_ivp(_rhs, **_SIM)


def bench_simulation_300s_reference() -> None:
    """The same integration with the term-by-term q̈."""
    solve_ivp(_rhs_reference, **_SIM)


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
    for fn in (bench_lateral_roots, bench_lateral_modes_cold, bench_longitudinal_modes):
        t = _best(fn)
        print(f"{fn.__name__:32s}{t * 1e3:8.3f} ms   ratio to baseline {t / base:6.3f}")
    for fast, ref in ((bench_accelerations, bench_accelerations_reference),
                      (bench_accelerations_batch, bench_accelerations_batch_reference)):
        tf, tr = _best(fast, 200), _best(ref, 50)
        print(f"{fast.__name__:32s}{tf * 1e3:8.3f} ms   term by term {tr * 1e3:8.3f} ms   "
              f"speed-up {tr / tf:5.1f}x")
    calls = solve_ivp(_rhs, **_SIM).nfev
    tf, tr = _best(bench_simulation_300s, 1, 3), _best(bench_simulation_300s_reference, 1, 1)
    print(f"{'bench_simulation_300s':32s}{tf:8.3f} s    term by term {tr:8.3f} s    "
          f"speed-up {tr / tf:5.1f}x   ({calls} q̈ calls; target < 2 s)")
