"""The gust in the spinning platform's axes (R4 eq. 14) and the response it drives.

R4 writes its equations of motion in the research platform's body axes, which turn
with the platform's spin angle θ_3(3) (the heading), while a gust is known along the
inertial axes.  Eq. 14 resolves it: a rotation by the heading about the vertical,

.. math:: w_1 = W_1\\cos\\theta_3^{(3)} + W_2\\sin\\theta_3^{(3)},\\qquad
          w_2 = -W_1\\sin\\theta_3^{(3)} + W_2\\cos\\theta_3^{(3)},\\qquad w_3 = W_3 ,

and the same for the gust accelerations (R4 resolves the inertial acceleration Ẇ,
not the rate of the body components).  The scan drops the minus sign of ``w_2``; without
it the map would not be a rotation and would change the gust's magnitude.

:func:`turning_platform_response` drives both pendulation planes with a horizontal gust
from any azimuth while the platform heading turns at a steady rate (the free rigid spin
of R4's plane 3, which an undamped train keeps); with a fixed heading it splits the gust
between the two planes.  US customary units (ft, s, rad).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from ..validation import check_array
from .gust_cases import gust_case
from .gusts import GustPulse
from .model import LinkedBalloonSystem
from .response import MAX_POINTS, Response, check_work, state_matrices

__all__ = ["SLOW_SPIN_FRACTION", "gust_in_platform_axes", "TurningPlatformResponse",
           "turning_platform_response"]

#: largest spin rate, as a fraction of the lowest pendulation frequency, that the model
#: (without gyroscopic terms) treats as slow; faster spin is flagged as an extrapolation.
SLOW_SPIN_FRACTION: float = 0.1


def gust_in_platform_axes(W, W_dot, heading) -> tuple[np.ndarray, np.ndarray]:
    """Gust velocity and acceleration along the platform body axes, R4 eq. 14.

    Parameters
    ----------
    W : array_like, shape (3,) or (3, n)
        Gust velocity along the inertial axes x1, x2, x3, ft/s.
    W_dot : array_like, shape of ``W``
        Gust acceleration along the inertial axes, ft/s².
    heading : float or array_like, shape (n,)
        Platform spin angle θ_3(3) from the inertial x1 axis, rad (positive about x3).

    Returns
    -------
    w : ndarray, shape of ``W``
        Velocity components along the platform axes, ft/s.
    w_dot : ndarray, shape of ``W``
        Acceleration components along the platform axes, ft/s².
    """
    W = check_array(W, "W", unit="ft/s")
    W_dot = check_array(W_dot, "W_dot", unit="ft/s²")
    th = check_array(heading, "heading", unit="rad")
    if W.ndim not in (1, 2) or W.shape[0] != 3:
        raise ValueError(f"W must have shape (3,) or (3, n); got {W.shape}")
    if W_dot.shape != W.shape:
        raise ValueError(f"W_dot must have the shape of W, {W.shape}; got {W_dot.shape}")
    if th.ndim > 1 or (th.ndim == 1 and (W.ndim == 1 or th.size != W.shape[1])):
        raise ValueError(f"heading must be a scalar or have one entry per column of W "
                         f"({W.shape[1:]}); got shape {th.shape}")
    c, s = np.cos(th), np.sin(th)
    return _rotate(W, c, s), _rotate(W_dot, c, s)


@dataclass(frozen=True)
class TurningPlatformResponse:
    """Both pendulation planes of a train whose platform turns under a horizontal gust.

    Parameters
    ----------
    t : ndarray
        Times, s.
    heading : ndarray
        Platform heading θ_3(3) at ``t``, rad.
    azimuth : float
        Direction the gust blows toward, from the inertial x1 axis, rad.
    plane1, plane2 : Response
        The two planes' responses (coordinates along the platform axes; ``w`` and
        ``wdot`` are the eq. 14 body components that drive each plane).
    extrapolation : tuple of str
        Why the result lies outside the model's envelope (a spin rate not well below
        the lowest pendulation frequency); empty inside it.
    """

    t: np.ndarray
    heading: np.ndarray
    azimuth: float
    plane1: Response
    plane2: Response
    extrapolation: tuple[str, ...] = ()

    @property
    def tilt(self) -> np.ndarray:
        """Platform tilt from the vertical, ``(θ_1(3)² + θ_2(3)²)^½``, rad."""
        return np.hypot(self.plane1.q[3], self.plane2.q[3])

    def to_frame(self) -> pd.DataFrame:
        """The heading, both platform angles and the tilt.

        Returns
        -------
        pandas.DataFrame
            Index ``t_s``; columns ``heading``, ``theta1_3``, ``theta2_3``, ``tilt``
            (rad) and ``w1``, ``w2`` (ft/s, along the platform axes).
        """
        return pd.DataFrame({"heading": self.heading, "theta1_3": self.plane1.q[3],
                             "theta2_3": self.plane2.q[3], "tilt": self.tilt,
                             "w1": self.plane1.w, "w2": self.plane2.w},
                            index=pd.Index(self.t, name="t_s"))


def _rotate(v: np.ndarray, c, s) -> np.ndarray:
    return np.stack([c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2] + 0.0 * c])


def _body_inputs(t, speed0: float, slope: float, t0: float, direction: np.ndarray,
                 th0: float, rate: float) -> np.ndarray:
    """The six gust signals along the platform axes for a pulse affine about ``t0``."""
    speed = speed0 + slope * (t - t0)
    th = th0 + rate * t
    c, s = np.cos(th), np.sin(th)
    w = _rotate(np.multiply.outer(direction, speed), c, s)
    w_dot = _rotate(np.multiply.outer(direction, slope + 0.0 * speed), c, s)
    return np.concatenate([w, w_dot])


def _plane_response(mats, gust: GustPulse, t_eval: np.ndarray, corners: np.ndarray,
                    direction: np.ndarray, th0: float, rate: float) -> Response:
    sm = state_matrices(mats)
    A, B = sm.A, sm.B
    edges = [float(t_eval[0]), *corners, float(t_eval[-1])]
    xs = np.zeros((A.shape[0], t_eval.size))
    x = np.zeros(A.shape[0])
    for lo, hi in zip(edges[:-1], edges[1:]):
        # the pulse is affine between corners: its value and rate from the segment's interior
        mid = 0.5 * (lo + hi)
        args = (float(gust.velocity(mid)), float(gust.rate(mid)), mid, direction, th0, rate)
        sel = np.flatnonzero((t_eval > lo) & (t_eval < hi))
        sol = solve_ivp(lambda t, z: A @ z + B @ _body_inputs(t, *args), (lo, hi), x,
                        method="DOP853", t_eval=np.append(t_eval[sel], hi), rtol=1e-10,
                        atol=1e-16)
        if not sol.success:
            raise RuntimeError(f"integration failed on [{lo}, {hi}] s: {sol.message}")
        xs[:, sel] = sol.y[:, :-1]
        x = sol.y[:, -1]
        xs[:, t_eval == hi] = x[:, None]
    U = _body_inputs(t_eval, gust.velocity(t_eval), gust.rate(t_eval), t_eval, direction,
                     th0, rate)
    Y = sm.C @ xs + sm.D @ U
    axis = mats.plane - 1
    return Response(mats.plane, t_eval, Y[:4], Y[4:], U[axis], U[3 + axis], mats.coordinates)


def turning_platform_response(system: LinkedBalloonSystem, case: int | GustPulse,
                              t_end: float = 100.0, *, azimuth: float = 0.0,
                              heading0: float = 0.0, heading_rate: float = 0.0,
                              n_points: int = 2001,
                              gust_moment: Literal["eq13", "consistent"] = "eq13",
                              max_points: int = MAX_POINTS) -> TurningPlatformResponse:
    """Response of both pendulation planes, from rest, to a horizontal gust (R4 eqs. 13–14).

    The gust ``W(t)`` blows toward ``azimuth`` in the inertial frame; the platform
    heading is ``θ_3(3) = heading0 + heading_rate · t``.  Eq. 14 resolves the gust into
    the platform axes at every instant and each plane of eq. 13 is integrated with its
    own component (``solve_ivp``, DOP853, restarted at every pulse corner).  With
    ``azimuth = heading0 = heading_rate = 0`` plane 1 is R4's case and plane 2 stays
    at rest.  Envelope: eq. 13 leaves out the gyroscopic terms of turning axes
    (idealization 5), so a spinning platform is modelled faithfully only while
    ``heading_rate`` stays well below the pendulation frequencies (LACATE's lowest,
    mode 2, is 0.14 rad/s); a fixed heading has no such limit.

    Parameters
    ----------
    system : LinkedBalloonSystem
        The train.
    case : int or GustPulse
        R4's case 1 or 2 (Fig. 5), or any pulse (ft/s): the gust speed ``W(t)``.
    t_end : float
        Duration, s (> 0).
    azimuth : float
        Direction of the gust from the inertial x1 axis, rad.
    heading0 : float
        Platform heading at t = 0, rad.
    heading_rate : float
        Platform spin rate, rad/s (steady).
    n_points : int
        Number of output times (uniform from 0 to ``t_end``, ≥ 2).
    gust_moment : {"eq13", "consistent"}
        Sign of the buoyancy moment (see :data:`tbal.highalt.GUST_MOMENTS`).
    max_points : int
        Cap on output times plus gust corners, checked before allocation.

    Returns
    -------
    TurningPlatformResponse
    """
    gust = case if isinstance(case, GustPulse) else gust_case(case)
    n_points = check_work(t_end, n_points, gust, max_points)
    beta = float(check_array(azimuth, "azimuth", unit="rad"))
    th0 = float(check_array(heading0, "heading0", unit="rad"))
    rate = float(check_array(heading_rate, "heading_rate", unit="rad/s"))
    direction = np.array([np.cos(beta), np.sin(beta), 0.0])
    t_eval = np.linspace(0.0, float(t_end), n_points)
    corners = gust.breakpoints(float(t_end))

    planes = [_plane_response(system.matrices(p, gust_moment), gust, t_eval, corners, direction,
                              th0, rate) for p in (1, 2)]
    notes: tuple[str, ...] = ()
    freqs = [f for p in (1, 2) for f in np.atleast_1d(system.modes(p).frequencies) if f > 0.0]
    lowest = min(freqs) if freqs else np.inf
    if abs(rate) > SLOW_SPIN_FRACTION * lowest:
        notes = (f"heading_rate {rate:g} rad/s is not well below the lowest pendulation "
                 f"frequency {lowest:.3g} rad/s (more than {SLOW_SPIN_FRACTION:g} of it): eq. 13 "
                 "omits the gyroscopic terms of turning axes, so this response is an "
                 "extrapolation",)
    return TurningPlatformResponse(t_eval, th0 + rate * t_eval, beta, *planes, extrapolation=notes)
