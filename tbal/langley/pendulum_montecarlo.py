"""Monte Carlo error studies of R2's pendulum tests (eqs 9 and 15-23), SI units.

R2 found that 1 % scatter in the measured periods, tensions and node lines
gave errors above 80 % in some yaw-test results.  These functions propagate a
stated :class:`Scatter` through the extractions of :mod:`tbal.langley.pendulum`
and :mod:`tbal.langley.yaw_pendulum`, vectorized over the samples, with a
seeded :func:`numpy.random.default_rng`.
"""

from __future__ import annotations

from typing import Sequence

from dataclasses import dataclass, fields, replace

import numpy as np
import pandas as pd

from ..validation import check_range
from .pendulum import bifilar_axial_period
from .yaw_pendulum import YawSetup, YawTruth, bifilar_yaw_stiffness, synthesize_yaw_tests, yaw_properties

__all__ = [
    "Scatter",
    "monte_carlo_yaw",
    "error_summary",
    "yaw_error_sweep",
    "monte_carlo_axial_apparent_mass",
]

_TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class Scatter:
    """Relative 1-σ scatter of the measured quantities (normal, independent).

    Parameters
    ----------
    period : float
        Periods of all pendulum tests.
    tension : float
        Cable tensions.
    node_line : float
        Node-line position x_n.
    mass : float
        Structural and gas masses m_s, m_g (aerostatic results).
    position : float
        Centre positions a and b.
    """

    period: float = 0.01
    tension: float = 0.01
    node_line: float = 0.01
    mass: float = 0.0
    position: float = 0.0


def _noisy(rng: np.random.Generator, value, sigma: float, n: int):
    return np.asarray(value, dtype=float) * (1.0 + sigma * rng.standard_normal(n))


def monte_carlo_yaw(truth: YawTruth, setup: YawSetup, scatter: Scatter = Scatter(), n_samples: int = 2000,
                    seed: int = 0) -> pd.DataFrame:
    """Monte Carlo error propagation through eqs 15-23 (vectorized over samples).

    Parameters
    ----------
    truth : YawTruth
        Balloon properties.
    setup : YawSetup
        Test set-up.
    scatter : Scatter
        Relative scatter of each measured quantity.
    n_samples : int
        Number of samples.
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    pandas.DataFrame
        One row per sample, the :class:`YawProperties` fields as columns.
    """
    n = int(check_range(n_samples, "n_samples", 1, 10_000_000))
    for f in fields(scatter):
        check_range(getattr(scatter, f.name), f"scatter.{f.name}", 0.0, 0.5)
    cp, bf = synthesize_yaw_tests(truth, setup)
    rng = np.random.default_rng(seed)
    cp_n = replace(cp, period_s=_noisy(rng, cp.period_s, scatter.period, n),
                   period_vacuum_s=_noisy(rng, cp.period_vacuum_s, scatter.period, n))
    bf_n = replace(bf, omega_rad_s=_noisy(rng, bf.omega_rad_s, scatter.period, n),
                   node_line_m=_noisy(rng, bf.node_line_m, scatter.node_line, n),
                   t1_n=_noisy(rng, bf.t1_n, scatter.tension, n), t2_n=_noisy(rng, bf.t2_n, scatter.tension, n))
    ms = _noisy(rng, truth.m_s_kg, scatter.mass, n)
    mg = _noisy(rng, truth.m_g_kg, scatter.mass, n)
    a = _noisy(rng, truth.a_m, scatter.position, n)
    b = _noisy(rng, truth.b_m, scatter.position, n)
    return yaw_properties(cp_n, bf_n, ms, a, mg, b, truth.i_zz_g).to_frame()


def error_summary(samples: pd.DataFrame, truth: dict[str, float]) -> pd.DataFrame:
    """Robust relative-error statistics of Monte Carlo samples.

    Parameters
    ----------
    samples : pandas.DataFrame
        Samples, one column per property.
    truth : dict
        True value of each column to summarize.

    Returns
    -------
    pandas.DataFrame
        Index: property; columns ``true``, ``median``, ``spread`` (half the
        16-84 % range over |true|, the 1-σ relative error for a normal
        distribution) and ``p_over_80`` (fraction with |error| > 80 %).
    """
    rows = {}
    for key, tv in truth.items():
        x = np.asarray(samples[key], dtype=float)
        p16, p50, p84 = np.percentile(x, [16, 50, 84])
        rows[key] = {"true": tv, "median": p50, "spread": 0.5 * (p84 - p16) / abs(tv),
                     "p_over_80": float(np.mean(np.abs(x - tv) > 0.8 * abs(tv)))}
    return pd.DataFrame.from_dict(rows, orient="index")


def yaw_error_sweep(truth: YawTruth, setups: Sequence[YawSetup], scatter: Scatter = Scatter(),
                    n_samples: int = 1000, seed: int = 0) -> pd.DataFrame:
    """1-σ relative errors of the yaw-test results over a family of set-ups.

    Parameters
    ----------
    truth : YawTruth
        Balloon properties.
    setups : sequence of YawSetup
        The set-ups to compare (e.g. a range of frame lengths or knife-edge stations).
    scatter : Scatter
        Relative scatter of the measurements.
    n_samples : int
        Monte Carlo samples per set-up.
    seed : int
        Seed of :func:`numpy.random.default_rng` (the same for every set-up).

    Returns
    -------
    pandas.DataFrame
        One row per set-up: ``frame_length_m``, ``l_q_m``, ``node_line_station_m``
        (l_e + x_n of the excited mode), the ``spread`` of each property of
        :class:`YawProperties` and ``worst`` (their maximum).
    """
    tv = {"i_zz_s": truth.i_zz_s, "i_zz_a": truth.i_zz_a, "m_y_a": truth.m_y_a_kg, "c_m": truth.c_m,
          **truth.totals()}
    rows = []
    for s in setups:
        _, bf = synthesize_yaw_tests(truth, s)
        le = bifilar_yaw_stiffness(bf.t1_n, bf.t2_n, bf.cable_length_m, bf.front_cable_m, bf.cable_spacing_m)[2]
        spread = error_summary(monte_carlo_yaw(truth, s, scatter, n_samples, seed), tv)["spread"]
        rows.append({"frame_length_m": s.frame_length_m, "l_q_m": s.l_q_m, "node_line_station_m": le + bf.node_line_m,
                     **spread.to_dict(), "worst": float(spread.max())})
    return pd.DataFrame(rows)


def monte_carlo_axial_apparent_mass(m_s_kg: float, m_g_kg: float, m_x_a_kg: float, tension_sum_n: float,
                                    cable_length_m: float, scatter: Scatter = Scatter(), n_samples: int = 2000,
                                    n_repeats: int = 1, seed: int = 0) -> np.ndarray:
    """Monte Carlo of eq. 9 with scattered periods, tensions and masses.

    Parameters
    ----------
    m_s_kg, m_g_kg, m_x_a_kg : float
        True structural, gas and axial apparent masses, kg.
    tension_sum_n : float
        True T1 + T2 (split equally), N.
    cable_length_m : float
        l_1, m.
    scatter : Scatter
        Relative scatter (``period``, ``tension``, ``mass`` used).
    n_samples : int
        Number of samples.
    n_repeats : int
        Tests averaged per sample (R2 averaged three).
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    ndarray
        Samples of m_x,a, kg.
    """
    n = int(check_range(n_samples, "n_samples", 1, 10_000_000))
    k = int(check_range(n_repeats, "n_repeats", 1, 1000))
    rng = np.random.default_rng(seed)
    p = bifilar_axial_period(m_s_kg + m_g_kg + m_x_a_kg, tension_sum_n, cable_length_m)
    shape = (k, n)
    per = p * (1.0 + scatter.period * rng.standard_normal(shape))
    t1 = 0.5 * tension_sum_n * (1.0 + scatter.tension * rng.standard_normal(shape))
    t2 = 0.5 * tension_sum_n * (1.0 + scatter.tension * rng.standard_normal(shape))
    ms = m_s_kg * (1.0 + scatter.mass * rng.standard_normal(n))
    mg = m_g_kg * (1.0 + scatter.mass * rng.standard_normal(n))
    mxt = np.mean((t1 + t2) * per**2 / (_TWO_PI**2 * cable_length_m), axis=0)
    return mxt - (ms + mg)
