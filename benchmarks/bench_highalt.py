"""Timings of the tbal.highalt package: modal analysis and a gust response.

Run with ``python benchmarks/bench_highalt.py``.  Each line prints the best of
several repeats, and the ratio to an alternative way of computing the same thing:

* modal analysis: the symmetric generalized solver (``scipy.linalg.eigh``) against the
  general eigenproblem of ``M⁻¹K`` (``scipy.linalg.eig``), and against the poles of the
  state-space model (``control.damp``);
* gust response: ``gust_response`` with its exact propagation (matrix exponential of the
  augmented state equations, the default) against its ``solve_ivp`` integration
  (``method="ivp"``) and against ``control.forced_response`` on the same output grid (which
  interpolates the input linearly between samples, so it blurs the corners of the gust
  rate), with the differences from the exact result.
"""

from __future__ import annotations

import time
import warnings

import control
import numpy as np
import scipy.linalg

from tbal.highalt import lacate


def best_of(fn, repeat: int = 7, number: int = 5) -> float:
    """Best mean time of ``number`` calls over ``repeat`` repeats, s."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


def main() -> None:
    s = lacate()
    M, _, K, _ = s.matrices(1)

    t_modes = best_of(lambda: s.modal_analysis(1))
    t_eigh = best_of(lambda: scipy.linalg.eigh(K, M), number=200)
    t_eig = best_of(lambda: scipy.linalg.eig(np.linalg.solve(M, K)), number=200)

    def damp():
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            control.damp(s.state_space(1), doprint=False)

    t_damp = best_of(damp)
    print("modal analysis (plane 1, 4 DOF)")
    print(f"  modal_analysis (eigh + DataFrame)   {t_modes * 1e3:9.3f} ms")
    print(f"  scipy.linalg.eigh(K, M) alone       {t_eigh * 1e6:9.1f} us")
    print(f"  scipy.linalg.eig(M^-1 K)            {t_eig * 1e6:9.1f} us   "
          f"ratio eig/eigh = {t_eig / t_eigh:.2f}")
    print(f"  state_space + control.damp          {t_damp * 1e3:9.3f} ms   "
          f"ratio damp/modal_analysis = {t_damp / t_modes:.2f}")

    for case in (1, 2):
        n = 2001
        s.gust_response(1, case, 100.0, n_points=n)  # warm the caches
        t_ex = best_of(lambda: s.gust_response(1, case, 100.0, n_points=n), repeat=5, number=1)
        t_ivp = best_of(lambda: s.gust_response(1, case, 100.0, n_points=n, method="ivp"),
                        repeat=3, number=1)
        r = s.gust_response(1, case, 100.0, n_points=n)
        r_ivp = s.gust_response(1, case, 100.0, n_points=n, method="ivp")
        U = np.zeros((6, n))
        U[0], U[3] = r.w, r.wdot
        ss = s.state_space(1)
        t_fr = best_of(lambda: control.forced_response(ss, r.t, U), repeat=3, number=1)
        fr = control.forced_response(ss, r.t, U)
        peak = np.abs(r.q[3]).max()
        d_ivp = np.abs(r_ivp.q[3] - r.q[3]).max() / peak
        d_fr = np.abs(fr.outputs[3] - r.q[3]).max() / peak
        print(f"gust response, case {case}, 100 s, {n} samples")
        print(f"  gust_response, exact (expm)         {t_ex * 1e3:9.1f} ms")
        print(f"  gust_response, solve_ivp            {t_ivp * 1e3:9.1f} ms   "
              f"ratio ivp/exact = {t_ivp / t_ex:.2f}, difference {d_ivp:.1e} of peak")
        print(f"  control.forced_response             {t_fr * 1e3:9.1f} ms   "
              f"ratio forced_response/exact = {t_fr / t_ex:.2f}, difference "
              f"{100 * d_fr:.2f} % of peak")


if __name__ == "__main__":
    main()
