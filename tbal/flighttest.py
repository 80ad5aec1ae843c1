"""Frequency and damping of measured (or simulated) motion.

Tools to compare a dynamic model with a time history such as the flight-test
records of R3 (balloon pitch, cross range):

* :mod:`tbal.oscillation` — the logarithmic decrement and its relation to the
  damping ratio, the ratio of successive amplitudes, peaks, and the frequency
  from zero crossings or from the peak of the spectrum;
* :mod:`tbal.sinusoid_fit` — a least-squares fit of a damped sinusoid with
  standard errors, and the period of a cycle.

R3's flight-test log (Table VI) is read by :func:`flight_test_log` and
:func:`release_tension_ratio`, which live with R3's other published inputs in
:mod:`tbal.tethered.cases`.  All of these are importable from here.
"""

from __future__ import annotations

from .oscillation import (Peaks, amplitude_ratio, damping_ratio_from_amplitude_ratio,
                          damping_ratio_from_log_decrement, fft_peak_frequency, frequency_from_period,
                          log_decrement, peaks, period_from_frequency, successive_amplitude_ratios,
                          zero_crossing_frequency)
from .sinusoid_fit import DampedSinusoidFit, cycle_period, fit_damped_sinusoid
from .tethered.cases import flight_test_log, release_tension_ratio

__all__ = [
    "log_decrement",
    "damping_ratio_from_log_decrement",
    "amplitude_ratio",
    "damping_ratio_from_amplitude_ratio",
    "period_from_frequency",
    "frequency_from_period",
    "Peaks",
    "peaks",
    "successive_amplitude_ratios",
    "zero_crossing_frequency",
    "fft_peak_frequency",
    "DampedSinusoidFit",
    "fit_damped_sinusoid",
    "cycle_period",
    "flight_test_log",
    "release_tension_ratio",
]
