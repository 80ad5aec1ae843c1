"""Timings of tbal.weights and tbal.sizing: the Figure 22 sweep and many-design sweeps.

* ``bench_fig22_vectorized`` — R1 Figure 22: balloon weight of the four shapes at
  500 volumes each (2,000 weights) in four vectorized calls; target under 1 s;
* ``bench_fig22_loop`` — the same 2,000 weights one scalar call at a time;
* ``bench_designs_batch_200`` / ``bench_designs_loop_200`` — 200 BJ NOLARO systems
  (weights, loads, tether and operational cable) through ``sizing.systems`` with the
  batch cable solver, against 200 calls of ``sizing.system``;
* ``bench_designs_batch_10000`` — 10,000 designs (100 volumes × 100 payloads) in one
  ``sizing.systems`` call;
* ``bench_volumes_batch_200`` / ``bench_volumes_loop_200`` — the minimum static volumes of
  200 design altitudes (BJ, 1,000 lb, NOLARO) in one ``sizing.minimum_static_volumes`` call,
  against 200 root-finds of ``sizing.minimum_static_volume`` (the ratio is the batch gain);
* ``bench_volumes_batch_10000`` — 10,000 altitudes in one batch (``main`` only: slow).

Run with ``python benchmarks/run.py -k sizing`` or ``python benchmarks/bench_sizing.py``.
"""

from __future__ import annotations

import time

import numpy as np

from tbal.balloon import shapes
from tbal import sizing, weights

BASELINES = {
    "bench_fig22_loop": "bench_fig22_vectorized",
    "bench_designs_loop_200": "bench_designs_batch_200",
    "bench_designs_batch_10000": "bench_designs_batch_200",
    "bench_volumes_loop_200": "bench_volumes_batch_200",
}

_VOLUMES = np.linspace(20_000.0, 300_000.0, 500)
_V200 = np.linspace(50_000.0, 150_000.0, 200)
_V100 = np.linspace(50_000.0, 150_000.0, 100)
_P100 = np.linspace(500.0, 1500.0, 100)
_H200 = np.linspace(0.0, 20_000.0, 200)
_H10000 = np.linspace(0.0, 20_000.0, 10_000)


def bench_fig22_vectorized() -> None:
    """2,000 balloon weights in four vectorized calls."""
    for name in shapes.names():
        weights.balloon_weight(name, _VOLUMES, 1000.0, 10_000.0)


def bench_fig22_loop() -> None:
    """The same 2,000 weights, one scalar call each."""
    for name in shapes.names():
        for v in _VOLUMES:
            weights.balloon_weight(name, float(v), 1000.0, 10_000.0)


def bench_designs_batch_200() -> None:
    """200 complete systems with the batch cable solver."""
    sizing.systems("bj", _V200, 10_000.0, 1000.0, "nolaro")


def bench_designs_loop_200() -> None:
    """200 complete systems, one ``sizing.system`` call each."""
    for v in _V200:
        sizing.system("bj", float(v), 10_000.0, 1000.0, "nolaro")


def bench_designs_batch_10000() -> None:
    """10,000 complete systems (100 volumes x 100 payloads) in one call."""
    vv, pp = np.meshgrid(_V100, _P100)
    sizing.systems("bj", vv, 10_000.0, pp, "nolaro")


def bench_volumes_batch_200() -> None:
    """Minimum static volumes of 200 altitudes in one vectorized solve."""
    sizing.minimum_static_volumes("bj", _H200, 1000.0, "nolaro")


def bench_volumes_loop_200() -> None:
    """The same 200 volumes, one scalar root-find each."""
    for h in _H200:
        sizing.minimum_static_volume("bj", float(h), 1000.0, "nolaro")


def _volumes_batch_10000() -> np.ndarray:
    return sizing.minimum_static_volumes("bj", _H10000, 1000.0, "nolaro").volume_ft3


def _best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    """Print the timings and their ratios."""
    bench_fig22_vectorized()  # warm caches (coefficient fits, tables)
    t_vec = _best(bench_fig22_vectorized, 5)
    t_loop = _best(bench_fig22_loop, 1)
    print("R1 Figure 22 sweep: 4 shapes x 500 volumes")
    print(f"  vectorized balloon_weight   {t_vec * 1e3:9.1f} ms   ratio to the 1 s target = {t_vec:.3f}")
    print(f"  scalar loop                 {t_loop * 1e3:9.1f} ms   ratio loop/vectorized = {t_loop / t_vec:.1f}")
    t_b200 = _best(bench_designs_batch_200, 3)
    t_l200 = _best(bench_designs_loop_200, 1)
    t_b10k = _best(bench_designs_batch_10000, 1)
    print("complete systems (BJ, 10,000 ft, NOLARO, operational cable)")
    print(f"  200 designs, systems (batch)   {t_b200:8.3f} s")
    print(f"  200 designs, system loop       {t_l200:8.3f} s   ratio loop/batch = {t_l200 / t_b200:.1f}")
    print(f"  10,000 designs, systems        {t_b10k:8.3f} s   "
          f"{t_b10k / 1e4 * 1e3:.3f} ms per design; per-design ratio loop/batch = "
          f"{(t_l200 / 200) / (t_b10k / 1e4):.1f}")
    t_vb = _best(bench_volumes_batch_200, 3)
    t_vl = _best(bench_volumes_loop_200, 1)
    t_v10k = _best(_volumes_batch_10000, 1)
    print("minimum static volumes (BJ, 1,000 lb, NOLARO, 0-20,000 ft)")
    print(f"  200 altitudes, batch           {t_vb:8.3f} s")
    print(f"  200 altitudes, loop            {t_vl:8.3f} s   ratio loop/batch = {t_vl / t_vb:.1f}")
    print(f"  10,000 altitudes, batch        {t_v10k:8.3f} s   "
          f"{t_v10k / 1e4 * 1e3:.3f} ms per point; per-point ratio loop/batch = "
          f"{(t_vl / 200) / (t_v10k / 1e4):.1f}")


if __name__ == "__main__":
    main()
