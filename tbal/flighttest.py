"""Frequency and damping of measured (or simulated) motion.

Tools to compare a dynamic model with a time history such as the flight-test
records of R3 (balloon pitch, cross range): the frequency from zero
crossings, from the peak of the spectrum, and from a least-squares fit of a
damped sinusoid with standard errors; the logarithmic decrement and its
relation to the damping ratio; and the ratio of successive amplitudes.

For a free oscillation ``x = C exp(-ζ ωn t) sin(ωd t + β)`` with
``ωd = ωn sqrt(1 - ζ²)``, two successive maxima (one damped period apart)
are in the ratio ``x1/x2 = exp(δ)`` with the logarithmic decrement
``δ = 2π ζ / sqrt(1 - ζ²)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.optimize import curve_fit
from scipy.signal import find_peaks

from . import published
from .validation import check_array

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
    "flight_test_log",
    "release_tension_ratio",
]

_MIN_SAMPLES = 8


def log_decrement(damping_ratio: ArrayLike) -> float | np.ndarray:
    """Logarithmic decrement of a damped oscillation, ``δ = 2πζ/sqrt(1 − ζ²)``.

    Parameters
    ----------
    damping_ratio : float or array_like
        Damping ratio ζ, in (−1, 1) (negative for a growing oscillation).

    Returns
    -------
    float or ndarray
        Logarithmic decrement δ = ln(x1/x2) between two successive maxima.
    """
    z = check_array(damping_ratio, "damping_ratio", -1.0, 1.0, lo_open=True, hi_open=True)
    d = 2.0 * np.pi * z / np.sqrt(1.0 - z**2)
    return float(d) if d.ndim == 0 else d


def damping_ratio_from_log_decrement(delta: ArrayLike) -> float | np.ndarray:
    """Damping ratio from a logarithmic decrement, ``ζ = δ/sqrt(4π² + δ²)``.

    Parameters
    ----------
    delta : float or array_like
        Logarithmic decrement δ = ln(x1/x2) (any finite value).

    Returns
    -------
    float or ndarray
        Damping ratio ζ, in (−1, 1).
    """
    d = check_array(delta, "delta")
    z = d / np.sqrt(4.0 * np.pi**2 + d**2)
    return float(z) if z.ndim == 0 else z


def amplitude_ratio(damping_ratio: ArrayLike, cycles: float = 1.0) -> float | np.ndarray:
    """Ratio of amplitudes ``cycles`` damped periods apart, ``exp(cycles·δ)``.

    Parameters
    ----------
    damping_ratio : float or array_like
        Damping ratio ζ, in (−1, 1).
    cycles : float
        Number of damped periods between the two amplitudes (> 0); 0.5 gives
        the ratio of a maximum to the next minimum.

    Returns
    -------
    float or ndarray
        Amplitude ratio x1/x2 (dimensionless).
    """
    n = float(check_array(cycles, "cycles", 0.0, np.inf, lo_open=True))
    r = np.exp(n * np.asarray(log_decrement(damping_ratio)))
    return float(r) if r.ndim == 0 else r


def damping_ratio_from_amplitude_ratio(
    ratio: ArrayLike, cycles: float = 1.0
) -> float | np.ndarray:
    """Damping ratio from the ratio of two amplitudes ``cycles`` periods apart.

    Parameters
    ----------
    ratio : float or array_like
        Amplitude ratio x1/x2 (> 0; > 1 for a decaying motion).
    cycles : float
        Number of damped periods between the two amplitudes (> 0).

    Returns
    -------
    float or ndarray
        Damping ratio ζ.
    """
    r = check_array(ratio, "ratio", 0.0, np.inf, lo_open=True)
    n = float(check_array(cycles, "cycles", 0.0, np.inf, lo_open=True))
    return damping_ratio_from_log_decrement(np.log(r) / n)


def period_from_frequency(omega_rad_s: ArrayLike) -> float | np.ndarray:
    """Period ``2π/ω``, s, of a circular frequency ``omega_rad_s`` (> 0), rad/s.

    Parameters
    ----------
    omega_rad_s : float or array_like
        Circular frequency, rad/s.

    Returns
    -------
    float or ndarray
        Period, s.
    """
    w = check_array(omega_rad_s, "omega_rad_s", 0.0, np.inf, lo_open=True, unit="rad/s")
    p = 2.0 * np.pi / w
    return float(p) if p.ndim == 0 else p


def frequency_from_period(period_s: ArrayLike) -> float | np.ndarray:
    """Circular frequency ``2π/T``, rad/s, of a period ``period_s`` (> 0), s.

    Parameters
    ----------
    period_s : float or array_like
        Period, s.

    Returns
    -------
    float or ndarray
        Circular frequency, rad/s.
    """
    p = check_array(period_s, "period_s", 0.0, np.inf, lo_open=True, unit="s")
    w = 2.0 * np.pi / p
    return float(w) if w.ndim == 0 else w


def _series(t: ArrayLike, x: ArrayLike, min_samples: int = _MIN_SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """Validate a time series: finite, 1-D, equal lengths, strictly increasing time."""
    tt = check_array(t, "t", unit="s")
    xx = check_array(x, "x")
    if tt.ndim != 1 or xx.ndim != 1:
        raise ValueError("t and x must be 1-D arrays")
    if tt.size != xx.size:
        raise ValueError(f"t and x must have the same length, got {tt.size} and {xx.size}")
    if tt.size < min_samples:
        raise ValueError(f"the time series needs at least {min_samples} samples, got {tt.size}")
    if np.any(np.diff(tt) <= 0.0):
        raise ValueError("t must be strictly increasing")
    return tt, xx


@dataclass(frozen=True)
class Peaks:
    """Extreme excursions of a time series about a reference level.

    Attributes
    ----------
    times_s : ndarray
        Times of the extremes, s (ascending).
    values : ndarray
        Excursions ``x − reference`` at those times (maxima > 0, minima < 0).
    """

    times_s: np.ndarray
    values: np.ndarray

    def to_frame(self) -> pd.DataFrame:
        """The extremes as a DataFrame with columns ``time_s``, ``excursion``."""
        return pd.DataFrame({"time_s": self.times_s, "excursion": self.values})


def peaks(
    t: ArrayLike,
    x: ArrayLike,
    reference: float | None = None,
    prominence: float | None = None,
) -> Peaks:
    """Maxima and minima of ``x(t)`` about ``reference``, in time order.

    Each extreme is refined by a parabola through the sample and its two
    neighbours.  Maxima below the reference and minima above it are dropped,
    so the excursions alternate in sign for an oscillation about the
    reference.

    Parameters
    ----------
    t : array_like
        Strictly increasing times, s.
    x : array_like
        Signal (any unit).
    reference : float, optional
        Equilibrium level; the mean of ``x`` if omitted.
    prominence : float, optional
        Minimum prominence of an extreme (unit of ``x``); by default 5 % of
        the signal's range, which rejects small noise wiggles.

    Returns
    -------
    Peaks
    """
    tt, xx = _series(t, x)
    ref = float(np.mean(xx)) if reference is None else float(check_array(reference, "reference"))
    y = xx - ref
    prom = 0.05 * float(np.ptp(y)) if prominence is None else float(
        check_array(prominence, "prominence", 0.0, np.inf)
    )
    out_t, out_v = [], []
    for sign in (1.0, -1.0):
        idx, _ = find_peaks(sign * y, prominence=prom if prom > 0 else None)
        for i in idx:
            y0, y1, y2 = y[i - 1], y[i], y[i + 1]
            t0, t1, t2 = tt[i - 1], tt[i], tt[i + 1]
            # vertex of the parabola through the three samples
            den = (t0 - t1) * (t0 - t2) * (t1 - t2)
            a = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / den
            b = (t2**2 * (y0 - y1) + t1**2 * (y2 - y0) + t0**2 * (y1 - y2)) / den
            if a != 0.0 and t0 < -b / (2 * a) < t2:
                tv = -b / (2 * a)
                c = y1 - a * t1**2 - b * t1
                yv = a * tv**2 + b * tv + c
            else:
                tv, yv = t1, y1
            if sign * yv > 0:
                out_t.append(tv)
                out_v.append(yv)
    order = np.argsort(out_t)
    return Peaks(np.asarray(out_t)[order], np.asarray(out_v)[order])


def successive_amplitude_ratios(
    t: ArrayLike,
    x: ArrayLike,
    reference: float | None = None,
    half_cycle: bool = False,
) -> np.ndarray:
    """Ratios of successive amplitudes ``|x_i| / |x_{i+1}|`` of an oscillation.

    Parameters
    ----------
    t : array_like
        Strictly increasing times, s.
    x : array_like
        Signal (any unit).
    reference : float, optional
        Equilibrium level; the mean of ``x`` if omitted.
    half_cycle : bool
        If False (default), ratios of successive extremes on the same side
        (one period apart, ``exp(δ)``); if True, of each extreme to the next
        opposite one (half a period apart, ``exp(δ/2)``).

    Returns
    -------
    ndarray
        The ratios, in time order.

    Raises
    ------
    ValueError
        If the signal has too few extremes for one ratio.
    """
    p = peaks(t, x, reference)
    v = np.abs(p.values)
    if half_cycle:
        ratios = v[:-1] / v[1:]
    else:
        ratios = np.concatenate(
            [
                (v[sel][:-1] / v[sel][1:])
                for sel in (p.values > 0, p.values < 0)
                if np.count_nonzero(sel) >= 2
            ]
            or [np.empty(0)]
        )
        # put maxima and minima ratios back into time order
        times = np.concatenate(
            [p.times_s[sel][:-1] for sel in (p.values > 0, p.values < 0) if np.count_nonzero(sel) >= 2]
            or [np.empty(0)]
        )
        ratios = ratios[np.argsort(times)]
    if ratios.size == 0:
        raise ValueError("x has too few extremes to form an amplitude ratio")
    return ratios


def zero_crossing_frequency(
    t: ArrayLike,
    x: ArrayLike,
    reference: float | None = None,
    hysteresis: float | None = None,
) -> float:
    """Circular frequency from the mean spacing of zero crossings, rad/s.

    A crossing of ``reference`` counts only once the signal has moved beyond
    ``±hysteresis`` on the other side (so noise near the reference does not
    add crossings); it is located by linear interpolation, averaging the raw
    crossings inside the band.  The frequency is π divided by the mean
    interval between successive crossings (slope of a least-squares line
    through the crossing times against their index).

    Parameters
    ----------
    t : array_like
        Strictly increasing times, s.
    x : array_like
        Signal (any unit).
    reference : float, optional
        Level whose crossings are counted; the mean of ``x`` if omitted.
    hysteresis : float, optional
        Half-width of the dead band (unit of ``x``, ≥ 0); 5 % of the
        signal's range by default.

    Returns
    -------
    float
        Damped circular frequency, rad/s.

    Raises
    ------
    ValueError
        If ``x`` crosses the reference fewer than three times.
    """
    tt, xx = _series(t, x)
    ref = float(np.mean(xx)) if reference is None else float(check_array(reference, "reference"))
    y = xx - ref
    band = 0.05 * float(np.ptp(y)) if hysteresis is None else float(
        check_array(hysteresis, "hysteresis", 0.0, np.inf)
    )
    outside = np.flatnonzero(np.abs(y) > band)
    if outside.size < 2:
        raise ValueError("x must cross its reference at least 3 times, found 0")
    sgn = y[outside] > 0
    change = np.flatnonzero(sgn[:-1] != sgn[1:])
    if change.size < 3:
        raise ValueError(f"x must cross its reference at least 3 times, found {change.size}")
    tc = np.empty(change.size)
    for n, j in enumerate(change):
        a, b = outside[j], outside[j + 1]
        seg = y[a : b + 1]
        k = np.flatnonzero(np.signbit(seg[:-1]) != np.signbit(seg[1:])) + a
        tk = tt[k] - y[k] * (tt[k + 1] - tt[k]) / (y[k + 1] - y[k])
        tc[n] = np.mean(tk)
    half_period = np.polyfit(np.arange(tc.size), tc, 1)[0]
    return float(np.pi / half_period)


def fft_peak_frequency(t: ArrayLike, x: ArrayLike, pad_factor: int = 16) -> float:
    """Circular frequency of the largest peak of the amplitude spectrum, rad/s.

    The mean is removed, a Hann window applied and the record zero-padded to
    ``pad_factor`` times its length; the peak bin is refined by a parabola
    through the log-magnitudes of its neighbours.

    Parameters
    ----------
    t : array_like
        Uniformly spaced, strictly increasing times, s.
    x : array_like
        Signal (any unit).
    pad_factor : int
        Zero-padding factor (≥ 1).

    Returns
    -------
    float
        Circular frequency, rad/s.

    Raises
    ------
    ValueError
        If the sampling is not uniform (to 0.1 % of the step).
    """
    tt, xx = _series(t, x)
    if int(pad_factor) != pad_factor or pad_factor < 1:
        raise ValueError(f"pad_factor must be an integer ≥ 1, got {pad_factor!r}")
    dt = np.diff(tt)
    h = float(np.mean(dt))
    if np.max(np.abs(dt - h)) > 1e-3 * h:
        raise ValueError("t must be uniformly spaced (to 0.1 % of the step) for the FFT")
    y = (xx - np.mean(xx)) * np.hanning(xx.size)
    n = int(pad_factor) * xx.size
    spec = np.abs(np.fft.rfft(y, n))
    k = int(np.argmax(spec[1:])) + 1
    shift = 0.0
    if 1 <= k < spec.size - 1 and np.all(spec[k - 1 : k + 2] > 0):
        a, b, c = np.log(spec[k - 1 : k + 2])
        den = a - 2 * b + c
        if den != 0.0:
            shift = 0.5 * (a - c) / den
    f = (k + shift) / (n * h)
    return float(2.0 * np.pi * f)


@dataclass(frozen=True)
class DampedSinusoidFit:
    """Least-squares fit ``x = c + A exp(−ζ ωn τ) cos(ωd τ + φ)``, ``τ = t − t0``.

    Attributes
    ----------
    amplitude : float
        A, unit of the signal (≥ 0).
    damping_ratio : float
        ζ (negative for a growing oscillation).
    natural_frequency_rad_s : float
        ωn, rad/s.
    phase_rad : float
        φ, rad, at ``t0_s``.
    offset : float
        c, unit of the signal.
    t0_s : float
        Time origin of the fit (first sample), s.
    amplitude_se, damping_ratio_se, natural_frequency_se_rad_s, phase_se_rad, offset_se : float
        Standard errors of the parameters (from the covariance of the fit).
    damped_frequency_se_rad_s : float
        Standard error of ωd, rad/s (delta method from the ζ–ωn covariance).
    residual_rms : float
        Root-mean-square residual, unit of the signal.
    n_samples : int
        Number of samples fitted.
    """

    amplitude: float
    damping_ratio: float
    natural_frequency_rad_s: float
    phase_rad: float
    offset: float
    t0_s: float
    amplitude_se: float
    damping_ratio_se: float
    natural_frequency_se_rad_s: float
    phase_se_rad: float
    offset_se: float
    damped_frequency_se_rad_s: float
    residual_rms: float
    n_samples: int

    @property
    def damped_frequency_rad_s(self) -> float:
        """Damped circular frequency ωd = ωn sqrt(1 − ζ²), rad/s."""
        return self.natural_frequency_rad_s * float(np.sqrt(1.0 - self.damping_ratio**2))

    @property
    def period_s(self) -> float:
        """Damped period 2π/ωd, s."""
        return 2.0 * np.pi / self.damped_frequency_rad_s

    @property
    def log_decrement(self) -> float:
        """Logarithmic decrement δ = 2πζ/sqrt(1 − ζ²)."""
        return float(log_decrement(self.damping_ratio))

    def __call__(self, t: ArrayLike) -> np.ndarray:
        """The fitted signal at times ``t`` (s)."""
        tt = check_array(t, "t", unit="s")
        return _damped(
            tt - self.t0_s,
            self.amplitude,
            self.damping_ratio,
            self.natural_frequency_rad_s,
            self.phase_rad,
            self.offset,
        )

    def to_frame(self) -> pd.DataFrame:
        """Parameters with standard errors, one row each (columns value, std_error, unit)."""
        rows = [
            ("amplitude", self.amplitude, self.amplitude_se, "signal"),
            ("damping_ratio", self.damping_ratio, self.damping_ratio_se, ""),
            ("natural_frequency", self.natural_frequency_rad_s, self.natural_frequency_se_rad_s, "rad/s"),
            ("damped_frequency", self.damped_frequency_rad_s, self.damped_frequency_se_rad_s, "rad/s"),
            ("phase", self.phase_rad, self.phase_se_rad, "rad"),
            ("offset", self.offset, self.offset_se, "signal"),
        ]
        return pd.DataFrame(rows, columns=["parameter", "value", "std_error", "unit"]).set_index(
            "parameter"
        )


def _damped(tau, amp, zeta, wn, phase, offset):
    wd = wn * np.sqrt(np.clip(1.0 - zeta**2, 0.0, None))
    return offset + amp * np.exp(-zeta * wn * tau) * np.cos(wd * tau + phase)


def _zero_crossing_or_fft(tt: np.ndarray, xx: np.ndarray) -> float:
    try:
        return zero_crossing_frequency(tt, xx)
    except ValueError:
        tu = np.linspace(tt[0], tt[-1], tt.size)
        return fft_peak_frequency(tu, np.interp(tu, tt, xx))


def _ratio_zeta(tt: np.ndarray, xx: np.ndarray) -> float:
    try:
        r = successive_amplitude_ratios(tt, xx, half_cycle=True)
        z0 = float(damping_ratio_from_amplitude_ratio(np.median(r), 0.5))
    except ValueError:
        z0 = 0.05
    return float(np.clip(z0, -0.5, 0.9))


def _prony_guess(tt: np.ndarray, xx: np.ndarray) -> tuple[float, float] | None:
    """(ωd, ζ) of the dominant mode from a second-order linear prediction (Prony)."""
    tu = np.linspace(tt[0], tt[-1], tt.size)
    xu = np.interp(tu, tt, xx)
    # about 60 samples over the record: well above Nyquist for records of a few
    # periods, and coarse enough that noise does not swamp the prediction
    step = max(1, tt.size // 60)
    xs = xu[::step]
    h0 = tu[1] - tu[0]
    if xs.size < 6:
        return None
    basis = np.column_stack([xs[1:-1], xs[:-2], np.ones(xs.size - 2)])
    (a1, a2, _), *_ = np.linalg.lstsq(basis, xs[2:], rcond=None)
    z = np.roots([1.0, -a1, -a2])
    z = z[np.argmax(z.imag)]
    if not z.imag > 0.0:
        return None
    lam = np.log(z) / (step * h0)
    wn = abs(lam)
    return float(lam.imag), float(np.clip(-lam.real / wn, -0.9, 0.95))


def _fit_from(tau: np.ndarray, xx: np.ndarray, wd0: float, z0: float) -> tuple[np.ndarray, np.ndarray]:
    """curve_fit from a starting (ωd, ζ); amplitude, phase, offset by linear least squares."""
    wn0 = wd0 / np.sqrt(1.0 - z0**2)
    env = np.exp(-z0 * wn0 * tau)
    basis = np.column_stack([env * np.cos(wd0 * tau), -env * np.sin(wd0 * tau), np.ones_like(tau)])
    (ac, as_, c0), *_ = np.linalg.lstsq(basis, xx, rcond=None)
    a0 = float(np.hypot(ac, as_))
    if a0 == 0.0:
        raise ValueError("x has no oscillating part to fit")
    p0 = [a0, z0, wn0, float(np.arctan2(as_, ac)), c0]
    lo = [0.0, -0.99, 0.0, -np.inf, -np.inf]
    hi = [np.inf, 0.99, np.inf, np.inf, np.inf]
    return curve_fit(_damped, tau, xx, p0=p0, bounds=(lo, hi), method="trf", maxfev=20000)


def fit_damped_sinusoid(
    t: ArrayLike,
    x: ArrayLike,
    omega_guess_rad_s: float | None = None,
    zeta_guess: float | None = None,
) -> DampedSinusoidFit:
    """Fit a damped sinusoid plus offset to ``x(t)`` by nonlinear least squares.

    Starting values: the frequency from zero crossings (or the FFT peak) with
    the damping ratio from successive amplitude ratios, and a second-order
    linear prediction (Prony) of the dominant root, which also serves heavily
    damped records with few crossings; amplitude, phase and offset then
    follow by linear least squares.  From each start the five parameters are
    refined with :func:`scipy.optimize.curve_fit` and the fit with the least
    residual is kept; its covariance (scaled by the residual variance) gives
    the standard errors.  Given guesses replace the automatic starts.

    Parameters
    ----------
    t : array_like
        Strictly increasing times, s (at least 8 samples).
    x : array_like
        Signal (any unit).
    omega_guess_rad_s : float, optional
        Starting damped frequency, rad/s (> 0).
    zeta_guess : float, optional
        Starting damping ratio, in (−1, 1).

    Returns
    -------
    DampedSinusoidFit

    Raises
    ------
    ValueError
        For bad input, or if the least-squares fit does not converge.
    """
    tt, xx = _series(t, x)
    tau = tt - tt[0]
    starts: list[tuple[float, float]] = []
    if omega_guess_rad_s is not None or zeta_guess is not None:
        wd0 = (
            _zero_crossing_or_fft(tt, xx)
            if omega_guess_rad_s is None
            else float(check_array(omega_guess_rad_s, "omega_guess_rad_s", 0.0, np.inf, lo_open=True))
        )
        z0 = (
            _ratio_zeta(tt, xx)
            if zeta_guess is None
            else float(check_array(zeta_guess, "zeta_guess", -1.0, 1.0, lo_open=True, hi_open=True))
        )
        starts.append((wd0, z0))
    else:
        starts.append((_zero_crossing_or_fft(tt, xx), _ratio_zeta(tt, xx)))
        prony = _prony_guess(tt, xx)
        if prony is not None:
            starts.append(prony)
    best = None
    for wd0, z0 in starts:
        try:
            popt, pcov = _fit_from(tau, xx, wd0, z0)
        except (RuntimeError, ValueError):
            continue
        cost = float(np.sum((xx - _damped(tau, *popt)) ** 2))
        if np.all(np.isfinite(pcov)) and (best is None or cost < best[0]):
            best = (cost, popt, pcov)
    if best is None:
        if np.ptp(xx) == 0.0:
            raise ValueError("x has no oscillating part to fit")
        raise ValueError("the damped-sinusoid fit did not converge from any starting point")
    _, popt, pcov = best
    amp, zeta, wn, phase, offset = (float(v) for v in popt)
    se = np.sqrt(np.diag(pcov))
    # delta method for ωd = ωn sqrt(1 − ζ²)
    s = np.sqrt(1.0 - zeta**2)
    grad = np.array([-wn * zeta / s, s])
    wd_se = float(np.sqrt(grad @ pcov[1:3, 1:3] @ grad))
    resid = xx - _damped(tau, *popt)
    return DampedSinusoidFit(
        amplitude=amp,
        damping_ratio=zeta,
        natural_frequency_rad_s=wn,
        phase_rad=float(np.angle(np.exp(1j * phase))),
        offset=offset,
        t0_s=float(tt[0]),
        amplitude_se=float(se[0]),
        damping_ratio_se=float(se[1]),
        natural_frequency_se_rad_s=float(se[2]),
        phase_se_rad=float(se[3]),
        offset_se=float(se[4]),
        damped_frequency_se_rad_s=wd_se,
        residual_rms=float(np.sqrt(np.mean(resid**2))),
        n_samples=int(tt.size),
    )


def flight_test_log() -> pd.DataFrame:
    """The five release tests of R3 Table VI, one row per run.

    Returns
    -------
    pandas.DataFrame
        Index ``run`` (1-5); columns ``direction`` (``"lateral"`` or
        ``"longitudinal"``), ``tether_length_ft``, ``displacement_ft``,
        ``release_time`` (hh:mm), ``tension_before_lb``, ``tension_peak_lb``,
        ``tension_min_lb``, ``tension_max_lb`` (NaN where the log prints none).
    """
    wide = published.wide("R3", "VI")
    rows = []
    for run in range(1, 6):
        r = wide.loc[f"run {run}"]
        lateral = not np.isnan(r.get("displacement_right", np.nan))
        hhmm = r.get("release_time", np.nan)
        rows.append(
            {
                "run": run,
                "direction": "lateral" if lateral else "longitudinal",
                "tether_length_ft": r["tether_length"],
                "displacement_ft": r["displacement_right"] if lateral else r["displacement_aft"],
                "release_time": "" if np.isnan(hhmm) else f"{int(hhmm) // 100:02d}:{int(hhmm) % 100:02d}",
                "tension_before_lb": r.get("tension_before_release", np.nan),
                "tension_peak_lb": r.get("tension_peak_after_cut", np.nan),
                "tension_min_lb": r.get("tension_fluctuation_min", np.nan),
                "tension_max_lb": r.get("tension_fluctuation_max", np.nan),
            }
        )
    return pd.DataFrame(rows).set_index("run")


def release_tension_ratio(run: int) -> float:
    """Winch tension before release over the mid-range tension after it (R3 Table VI).

    Parameters
    ----------
    run : int
        Test run with logged tensions (1, 2, 3 or 5).

    Returns
    -------
    float
        Ratio (dimensionless); R3 §IV says the tension was halved before release.

    Raises
    ------
    ValueError
        If the log has no tensions for ``run``.
    """
    log = flight_test_log()
    if run not in log.index or np.isnan(log.loc[run, "tension_before_lb"]):
        have = tuple(int(r) for r in log.index[log["tension_before_lb"].notna()])
        raise ValueError(f"run must be one of {have} (runs with logged tensions), got {run!r}")
    r = log.loc[run]
    return float(r["tension_before_lb"] / (0.5 * (r["tension_min_lb"] + r["tension_max_lb"])))
