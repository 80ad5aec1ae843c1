"""R4's periodic trapezoidal gust pulse (its Fig. 5): velocity, rate and spectrum.

The pulse is pure physics: its parameters are arguments.  R4's two printed cases are
read from the published tables by :func:`tbal.highalt.gust_cases.gust_case`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..validation import check_array
from .limits import GUST_RAMP_MIN, GUST_SPEED_MAX, GUST_TIME_MAX

__all__ = ["GustPulse", "gust_pulse", "gust_pulse_rate", "pulse_spectra"]


@dataclass(frozen=True)
class GustPulse:
    """Periodic trapezoidal gust-velocity pulse of R4 Fig. 5.

    The gust holds ``vorig`` until ``tdelay``, rises linearly to ``vpeak`` in
    ``trise``, holds it for ``width``, falls back in ``tfall`` and repeats every
    ``trepeat`` (all times in s; velocities in any one unit, ft/s in this module).
    The ranges span every real gust with room to spare (reasons in
    :mod:`tbal.highalt.limits`): velocities within ±1,000 ft/s, times up to 10⁶ s,
    ramps of at least 1 μs.

    Parameters
    ----------
    vorig, vpeak : float
        Base and peak gust velocity, ft/s, in [-1000, 1000].
    tdelay : float
        Delay before the first pulse, s, in [0, 1e6].
    trise, tfall : float
        Rise and fall times, s, in [1e-6, 1e6].
    width : float
        Time at ``vpeak``, s, in [0, 1e6].
    trepeat : float
        Period, s, in [trise + width + tfall, max(1e6, trise + width + tfall)].
    """

    vorig: float
    vpeak: float
    tdelay: float
    trise: float
    width: float
    tfall: float
    trepeat: float

    def __post_init__(self) -> None:
        for name in ("vorig", "vpeak"):
            check_array(getattr(self, name), name, -GUST_SPEED_MAX, GUST_SPEED_MAX, unit="ft/s")
        for name in ("trise", "tfall"):
            check_array(getattr(self, name), name, GUST_RAMP_MIN, GUST_TIME_MAX, unit="s")
        for name in ("tdelay", "width"):
            check_array(getattr(self, name), name, 0.0, GUST_TIME_MAX, unit="s")
        pulse = self.trise + self.width + self.tfall
        try:
            check_array(self.trepeat, "trepeat", pulse, max(GUST_TIME_MAX, pulse), unit="s")
        except ValueError as exc:
            raise ValueError(f"{exc} (a period holds one pulse, trise + width + tfall = "
                             f"{pulse:g} s, and at most {GUST_TIME_MAX:g} s)") from None

    def velocity(self, t: np.ndarray | float) -> np.ndarray | float:
        """Gust velocity; see :func:`gust_pulse`.

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        float or ndarray
            Gust velocity (unit of ``vpeak``).
        """
        return gust_pulse(t, self.vorig, self.vpeak, self.tdelay, self.trise, self.width,
                          self.tfall, self.trepeat)

    def rate(self, t: np.ndarray | float) -> np.ndarray | float:
        """Gust acceleration; see :func:`gust_pulse_rate`.

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        float or ndarray
            Gust acceleration (unit of ``vpeak`` per second).
        """
        return gust_pulse_rate(t, self.vorig, self.vpeak, self.tdelay, self.trise, self.width,
                               self.tfall, self.trepeat)

    def breakpoints(self, t_end: float) -> np.ndarray:
        """Times in (0, t_end) where the pulse has a corner, s.

        Parameters
        ----------
        t_end : float
            End of the interval, s.

        Returns
        -------
        ndarray
            Sorted corner times.
        """
        n = int(np.ceil(max(t_end - self.tdelay, 0.0) / self.trepeat)) + 1
        starts = self.tdelay + self.trepeat * np.arange(n)
        offsets = np.array([0.0, self.trise, self.trise + self.width,
                            self.trise + self.width + self.tfall])
        pts = np.unique((starts[:, None] + offsets[None, :]).ravel())
        return pts[(pts > 0) & (pts < t_end)]


def _pulse_phase(t, vorig, vpeak, tdelay, trise, width, tfall, trepeat):
    pulse = GustPulse(vorig, vpeak, tdelay, trise, width, tfall, trepeat)  # validates
    tt = np.asarray(check_array(t, "t", unit="s"), dtype=float)
    phase = np.mod(tt - pulse.tdelay, pulse.trepeat)
    started = tt >= pulse.tdelay
    return tt, phase, started


def gust_pulse(t, vorig: float, vpeak: float, tdelay: float, trise: float, width: float,
               tfall: float, trepeat: float):
    """Gust velocity of R4's periodic trapezoidal pulse (its Fig. 5).

    Parameters
    ----------
    t : float or array_like
        Time, s.
    vorig, vpeak : float
        Base and peak velocity (any unit, within ±1000; the result has the same unit).
    tdelay : float
        Delay before the first pulse, s.
    trise : float
        Rise time, s.
    width : float
        Time held at ``vpeak``, s.
    tfall : float
        Fall time, s.
    trepeat : float
        Repetition period, s.

    Returns
    -------
    float or ndarray
        Gust velocity at ``t``.
    """
    tt, ph, started = _pulse_phase(t, vorig, vpeak, tdelay, trise, width, tfall, trepeat)
    dv = vpeak - vorig
    shape = np.select(
        [ph < trise, ph < trise + width, ph < trise + width + tfall],
        [ph / trise, np.ones_like(ph), 1.0 - (ph - trise - width) / tfall],
        default=0.0,
    )
    out = vorig + dv * np.where(started, shape, 0.0)
    return float(out) if np.ndim(t) == 0 else out


def gust_pulse_rate(t, vorig: float, vpeak: float, tdelay: float, trise: float, width: float,
                    tfall: float, trepeat: float):
    """Time derivative of :func:`gust_pulse` (piecewise constant, right-continuous).

    Parameters
    ----------
    t : float or array_like
        Time, s.
    vorig, vpeak : float
        Base and peak velocity.
    tdelay, trise, width, tfall, trepeat : float
        Pulse times, s (see :func:`gust_pulse`).

    Returns
    -------
    float or ndarray
        Gust acceleration at ``t`` (velocity unit per second).
    """
    tt, ph, started = _pulse_phase(t, vorig, vpeak, tdelay, trise, width, tfall, trepeat)
    dv = vpeak - vorig
    slope = np.select(
        [ph < trise, ph < trise + width, ph < trise + width + tfall],
        [np.full_like(ph, 1.0 / trise), np.zeros_like(ph), np.full_like(ph, -1.0 / tfall)],
        default=0.0,
    )
    out = dv * np.where(started, slope, 0.0)
    return float(out) if np.ndim(t) == 0 else out


def _ramp_mean(x: np.ndarray) -> np.ndarray:
    """``∫₀¹ e^{-ixs} ds = (1 − e^{-ix}) / (ix)``, accurate down to x = 0."""
    small = np.abs(x) < 1e-3
    xs = np.where(small, 1.0, x)
    series = 1 - 1j * x / 2 - x**2 / 6 + 1j * x**3 / 24
    return np.where(small, series, -np.expm1(-1j * xs) / (1j * xs))


def _ramp_moment(x: np.ndarray) -> np.ndarray:
    """``∫₀¹ s e^{-ixs} ds = (e^{-ix}(1 + ix) − 1) / x²``, accurate down to x = 0."""
    small = np.abs(x) < 1e-2
    xs = np.where(small, 1.0, x)
    series = 0.5 - 1j * x / 3 - x**2 / 8 + 1j * x**3 / 30 + x**4 / 144
    return np.where(small, series, (np.exp(-1j * xs) * (1 + 1j * xs) - 1) / xs**2)


def pulse_spectra(gust: GustPulse, omega) -> tuple[np.ndarray, np.ndarray]:
    """Fourier transforms of one pulse's rate and velocity excess at frequencies ``omega``.

    One pulse (no repetition, ``vorig`` removed, time from the pulse start) has the rate
    ``ẇ(t)`` = Δv/T_rise on the rise and −Δv/T_fall on the fall, so

    .. math:: \\hat{\\dot w}(\\Omega) = \\Delta v\\left[\\frac{1 - e^{-i\\Omega T_r}}{i\\Omega T_r}
              - e^{-i\\Omega (T_r + W)}\\,\\frac{1 - e^{-i\\Omega T_f}}{i\\Omega T_f}\\right]

    and ``ŵ = ŵ̇ / (iΩ)``, evaluated piece by piece (rise, plateau, fall) so that it
    stays accurate as Ω → 0, where ``ŵ̇(0) = 0`` and ``ŵ(0) = Δv (T_r/2 + W + T_f/2)``
    (the pulse's area).

    Parameters
    ----------
    gust : GustPulse
        The pulse (velocities in ft/s, times in s).
    omega : float or array_like
        Angular frequencies, rad/s (≥ 0).

    Returns
    -------
    rate_spectrum : ndarray (complex)
        ``ŵ̇(Ω)``, velocity unit (ft/s).
    velocity_spectrum : ndarray (complex)
        ``ŵ(Ω)``, velocity unit times s (ft).
    """
    om = np.atleast_1d(np.asarray(check_array(omega, "omega", 0.0, unit="rad/s"), dtype=float))
    dv = gust.vpeak - gust.vorig
    tr, wd, tf = gust.trise, gust.width, gust.tfall
    to_fall = np.exp(-1j * om * (tr + wd))
    spec_rate = dv * (_ramp_mean(om * tr) - to_fall * _ramp_mean(om * tf))
    spec_w = dv * (tr * _ramp_moment(om * tr)
                   + np.exp(-1j * om * tr) * wd * _ramp_mean(om * wd)
                   + to_fall * tf * (_ramp_mean(om * tf) - _ramp_moment(om * tf)))
    return spec_rate, spec_w
