"""Which roots of an N-link tether model are resolved: the low modes a chain of links converges on.

Beyond the reports.  A chain of N rigid links (or lumped masses) stands in for a continuous
cable; it resolves only the cable's lowest string modes.  For a uniform chain of N masses the
k-th mode's frequency is ω_max sin(x) against the continuous string's ω_max x, with
x = kπ / (2N) and ω_max the chain's highest mode: the relative error 1 − sin(x)/x grows from
x²/6 for the low modes to 1 − 2/π (36 %) for the highest, which is an artefact of the link
length, not a mode of the cable (the standard discretization argument for lumped-mass cable
models, e.g. the lumped-mass tether of Lambert & Nahon 2003, J. Aircraft 40(4)).  So
a root counts as **resolved** when its natural frequency is at most :data:`RESOLVED_FRACTION`
of the chain's highest root (``sin x = 0.25``: a frequency error of about 1 % on a uniform
chain).

Resolved is not enough for a number with a limit as N grows.  The string modes' damping
ratios fall as their order rises (drag damping is about proportional to the velocity, so
ζ_k ∝ 1/ω_k), so the continuous cable has no least-damped mode, and the least-damped
resolved root of a finer chain would be a higher string mode.  The modes compared are
therefore a fixed band, :data:`LOW_MODES` lowest oscillatory modes of the motion and the real
roots below the highest of them — the balloon's swing on its tether, its pitch (longitudinal)
or yaw and roll (lateral), and the tether's first string mode — each of which has a limit as
the chain approaches the cable (:mod:`tbal.tethered.link_count`).

The fraction is an argument about string modes, and it is strict for a chain of very few
links: on R3's three-link tether it leaves out the balloon's lateral roll mode, which lies just
above it although its frequency and damping hardly change with the link count; with six links
or more it is counted.  At R1's operational wind the R1 systems' chains (12 links or more)
resolve their whole low band.

:func:`reported_roots` marks the roots that are in the band and resolved.  Stability is a
separate question: an unstable root anywhere makes the motion unstable, resolved or not.
"""

from __future__ import annotations

import numpy as np

from ..validation import check_array

__all__ = ["LOW_MODES", "RESOLVED_FRACTION", "resolved", "low_band", "reported_roots"]

#: the number of lowest oscillatory modes a motion's reported mode is chosen from.
LOW_MODES: int = 3
#: a root is resolved when its natural frequency is at most this fraction of the chain's
#: highest root's.
RESOLVED_FRACTION: float = 0.25


def resolved(natural_frequency) -> np.ndarray:
    """Whether roots are resolved: ω ≤ :data:`RESOLVED_FRACTION` × the highest ω among them.

    Parameters
    ----------
    natural_frequency : array_like
        Natural frequencies |s| of all the roots of one linear model, rad/s (≥ 0, finite).

    Returns
    -------
    ndarray of bool
    """
    wn = check_array(natural_frequency, "natural_frequency", 0.0, np.inf, unit="rad/s").ravel()
    if wn.size == 0:
        raise ValueError("natural_frequency must hold at least one root, got none")
    return wn <= RESOLVED_FRACTION * wn.max()


def low_band(natural_frequency, oscillatory) -> np.ndarray:
    """Whether roots lie in the low band: at most the :data:`LOW_MODES`-th oscillatory mode's ω.

    Parameters
    ----------
    natural_frequency : array_like
        Natural frequencies of the roots, rad/s (one row per real root or complex pair).
    oscillatory : array_like of bool
        Whether each root is one of a complex pair.

    Returns
    -------
    ndarray of bool
        All True when the motion has at most :data:`LOW_MODES` oscillatory modes.
    """
    wn = check_array(natural_frequency, "natural_frequency", 0.0, np.inf, unit="rad/s").ravel()
    osc = np.asarray(oscillatory, dtype=bool).ravel()
    if osc.shape != wn.shape:
        raise ValueError(f"oscillatory must have one entry per root ({wn.size}), got {osc.size}")
    w_osc = np.sort(wn[osc])
    if w_osc.size <= LOW_MODES:
        return np.ones(wn.shape, dtype=bool)
    return wn <= w_osc[LOW_MODES - 1]


def reported_roots(natural_frequency, oscillatory) -> tuple[np.ndarray, bool]:
    """The roots a motion's reported (least-damped) mode is chosen from.

    Parameters
    ----------
    natural_frequency : array_like
        Natural frequencies of all the roots of one linear model, rad/s (one row per real
        root or complex pair).
    oscillatory : array_like of bool
        Whether each root is one of a complex pair.

    Returns
    -------
    mask : ndarray of bool
        Roots in the low band (:func:`low_band`) and resolved (:func:`resolved`); if none of
        the band is resolved (a chain of very few links), the band itself.
    all_resolved : bool
        Whether the roots marked are resolved.
    """
    band = low_band(natural_frequency, oscillatory)
    both = band & resolved(natural_frequency)
    if both.any():
        return both, True
    return band, False
