"""Sensitivity of the tethered balloon's lateral motion to its aerodynamic damping (R3 Fig. 18).

:func:`scale_lateral_damping` scales R3's six lateral rate derivatives;
:func:`linear_damping_threshold` finds the scale at which the linear lateral
roots cross into the right half-plane, :func:`nonlinear_damping_threshold`
brackets the scale below which a simulation diverges (:func:`diverges`).
"""

from __future__ import annotations

from typing import Callable

import numpy as np
from scipy.optimize import brentq

from ..validation import check_array
from .integrator import Simulation
from .linear import lateral
from .system import TetheredBalloon

__all__ = ["LATERAL_DAMPING_DERIVATIVES", "scale_lateral_damping", "diverges",
           "linear_damping_threshold", "nonlinear_damping_threshold"]

#: the six lateral rate derivatives R3 scales in its Figure 18.
LATERAL_DAMPING_DERIVATIVES: tuple[str, ...] = ("cy_r", "cn_r", "cl_r", "cy_p", "cn_p", "cl_p")


def scale_lateral_damping(system: TetheredBalloon, factor: float) -> TetheredBalloon:
    """The system with R3's six lateral aerodynamic damping derivatives scaled.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    factor : float
        Scale on C_Yr, C_nr, C_lr, C_Yp, C_np, C_lp (≥ 0; 1 = as estimated).

    Returns
    -------
    TetheredBalloon
    """
    f = float(check_array(factor, "factor", 0.0, np.inf))
    return system.with_(**{k: f * getattr(system, k) for k in LATERAL_DAMPING_DERIVATIVES})


def diverges(
    simulate_case: Callable[[float], Simulation],
    scale: float,
    max_yaw_deg: float = 90.0,
) -> bool:
    """Whether a lateral simulation at one damping scale departs without bound.

    A run counts as divergent if the integration breaks down (the motion
    leaves the range where the model holds) or the balloon yaw exceeds
    ``max_yaw_deg`` (the balloon turns away from the wind).  The case is
    simulated with ``max_yaw_deg`` as a stop condition.

    Parameters
    ----------
    simulate_case : callable
        ``simulate_case(scale, max_yaw_deg=...)`` → :class:`Simulation`.
    scale : float
        Lateral damping scale passed to ``simulate_case``.
    max_yaw_deg : float
        Yaw beyond which the motion counts as divergent, degrees.

    Returns
    -------
    bool
    """
    try:
        r = simulate_case(scale, max_yaw_deg=max_yaw_deg)
    except (ValueError, np.linalg.LinAlgError):
        return True
    return r.stopped_s is not None


def linear_damping_threshold(
    system: TetheredBalloon, lo: float = 0.0, hi: float = 1.0, xtol: float = 1e-4
) -> float:
    """Lateral damping scale below which the linear lateral model is unstable.

    Parameters
    ----------
    system : TetheredBalloon
        The system (its lateral damping derivatives are scaled).
    lo, hi : float
        Bracket of scales: unstable at ``lo``, stable at ``hi``.
    xtol : float
        Tolerance on the scale.

    Returns
    -------
    float
        The scale at which the largest real part of the lateral roots is zero.

    Raises
    ------
    ValueError
        If the bracket does not straddle the boundary.
    """
    def growth(f: float) -> float:
        return float(np.max(lateral(scale_lateral_damping(system, f)).poles().real))

    g_lo, g_hi = growth(lo), growth(hi)
    if not (g_lo > 0.0 > g_hi):
        raise ValueError(
            f"the lateral roots must be unstable at lo={lo} and stable at hi={hi} "
            f"(largest real parts {g_lo:.3g}, {g_hi:.3g} 1/s)"
        )
    return float(brentq(growth, lo, hi, xtol=xtol))


def nonlinear_damping_threshold(
    simulate_case: Callable[[float], Simulation],
    lo: float,
    hi: float,
    xtol: float = 0.02,
) -> tuple[float, float]:
    """Bracket of the lateral damping scale below which a simulation diverges.

    Bisection on :func:`diverges`.

    Parameters
    ----------
    simulate_case : callable
        ``simulate_case(scale, max_yaw_deg=...)`` → :class:`Simulation`.
    lo, hi : float
        Scales at which the simulation diverges (``lo``) and does not (``hi``).
    xtol : float
        Width of the returned bracket.

    Returns
    -------
    tuple of float
        ``(divergent, bounded)`` scales less than ``xtol`` apart.

    Raises
    ------
    ValueError
        If ``lo`` does not diverge or ``hi`` does.
    """
    if not lo < hi:
        raise ValueError(f"lo must be less than hi, got {lo}, {hi}")
    if not diverges(simulate_case, lo):
        raise ValueError(f"the simulation must diverge at lo={lo}")
    if diverges(simulate_case, hi):
        raise ValueError(f"the simulation must stay bounded at hi={hi}")
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        if diverges(simulate_case, mid):
            lo = mid
        else:
            hi = mid
    return lo, hi
