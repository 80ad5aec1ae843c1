"""Timings of the linear models against the number of tether links (tbal.tethered.link_count).

R1's BJ 46k system built from its geometry, at R1's operational wind:

* ``bench_linearize_3`` — the baseline: the longitudinal and lateral linear models of a
  3-link chain at its (memoized) equilibrium and their roots;
* ``bench_linearize_<N>`` for N = 6, 12, 24, 48 — the same with N links (the models are
  of order 2(N+1) and 2(N+2): the roots cost grows as N³);
* ``bench_equilibrium_12`` — one cold equilibrium solve of the 12-link chain (the rule's
  count for this system);
* ``bench_links_needed`` — the whole study of :func:`tbal.tethered.link_count.links_needed`
  at the default counts (3 … 32), cold.

Run with ``python benchmarks/bench_link_count.py`` (prints times and ratios) or through
``benchmarks/run.py``.
"""

from __future__ import annotations

import time

import numpy as np

from tbal.tethered.equilibrium import clear_equilibrium_cache, equilibrium
from tbal.tethered.linear import lateral, longitudinal
from tbal.tethered.link_count import clear_link_count_cache, links_needed
from tbal.tethered.r1_geometry import r1_from_geometry

_SYSTEM = r1_from_geometry("r1_bj_46k_nolaro").system
_CHAINS = {n: _SYSTEM.with_(n_links=n) for n in (3, 6, 12, 24, 48)}

BASELINES = {f"bench_linearize_{n}": "bench_linearize_3" for n in (6, 12, 24, 48)}
BASELINES.update(bench_equilibrium_12="bench_linearize_3", bench_links_needed="bench_linearize_3")


def _linearize(n: int) -> None:
    s = _CHAINS[n]
    e = equilibrium(s)
    for model in (longitudinal(s, e), lateral(s, e)):
        np.linalg.eigvals(model.a_matrix)


def bench_linearize_3() -> None:
    """3 links: both linear models at the equilibrium and their roots."""
    _linearize(3)


def bench_linearize_6() -> None:
    """6 links."""
    _linearize(6)


def bench_linearize_12() -> None:
    """12 links."""
    _linearize(12)


def bench_linearize_24() -> None:
    """24 links."""
    _linearize(24)


def bench_linearize_48() -> None:
    """48 links."""
    _linearize(48)


def bench_equilibrium_12() -> None:
    """One cold equilibrium solve with 12 links."""
    clear_equilibrium_cache()
    equilibrium(_CHAINS[12])


def bench_links_needed() -> None:
    """The link-count study at the default counts, cold."""
    clear_equilibrium_cache()
    clear_link_count_cache()
    links_needed(_SYSTEM)


def _best(fn, number: int = 3, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


if __name__ == "__main__":
    for n in _CHAINS:        # the equilibria, solved once
        equilibrium(_CHAINS[n])
    base = _best(bench_linearize_3)
    print(f"{'bench_linearize_3':24s}{base * 1e3:9.2f} ms   (baseline)")
    for fn in (bench_linearize_6, bench_linearize_12, bench_linearize_24, bench_linearize_48,
               bench_equilibrium_12, bench_links_needed):
        t = _best(fn, number=1 if fn is bench_links_needed else 3)
        print(f"{fn.__name__:24s}{t * 1e3:9.2f} ms   ratio to baseline {t / base:7.1f}")
