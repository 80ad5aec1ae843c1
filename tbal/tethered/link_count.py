"""How many tether links a system needs: its roots and equilibrium against the link count.

Beyond the reports.  R3 models the tether as N rigid links (R3 uses 3).  :func:`links_needed`
solves the equilibrium of one system in one wind for a rising sequence of link counts,
linearizes each chain at its equilibrium (:mod:`tbal.tethered.linear`) and returns the
smallest count whose results agree with the finest count's within stated tolerances.

What is compared, per count:

* the equilibrium: C's altitude and downwind distance (relative to the tether length: in
  calm air C stands above the anchor) and the tension at C (relative);
* per motion (longitudinal, lateral), the ``n_modes`` lowest oscillatory modes (the lowest
  by default: the balloon's swing on its tether, R3's "first" mode): natural frequency
  (relative) and damping ratio (absolute); these have a limit as the chain approaches a
  continuous cable (the damping ratios of the higher tether modes approach theirs slowly,
  about as 1/N);
* per motion, the largest real part of its roots when the motion is unstable at the finest
  count (a growing root: the map's verdict and growth rate hinge on it; relative).

A stable motion's least-damped root is not compared, only recorded: it is the chain's highest
link mode, whose frequency rises in proportion to N and whose damping ratio falls toward zero,
so it has no limit.  Recorded beside it is the mode the stability maps report, the least-damped
of the low modes the chain resolves (:mod:`tbal.tethered.resolved_modes`).

The finest count is the reference (no extrapolation); how far it may still be from the
continuous cable is shown by its difference from the count two places below it in the sequence
(:attr:`LinkCount.finest_change`): when that difference exceeds the tolerances the link count
found is only a lower bound (:attr:`LinkCount.resolved` is False).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from ..validation import check_array, check_positive
from .equilibrium import equilibrium
from .linear import lateral, longitudinal
from .resolved_modes import reported_roots
from .system import TetheredBalloon

__all__ = ["DEFAULT_LINK_COUNTS", "MAX_LINK_COUNT", "MAX_MODES", "GROWING_1_S", "LinkCount",
           "links_needed", "clear_link_count_cache"]

#: the link counts compared by default (the last is the reference).
DEFAULT_LINK_COUNTS: tuple[int, ...] = (3, 4, 5, 6, 8, 10, 12, 16, 24, 32)
#: the most links one comparison takes (a chain of N links linearizes in O(N³)).
MAX_LINK_COUNT: int = 64
#: the most lowest oscillatory modes compared per motion.
MAX_MODES: int = 5

#: a motion whose largest real part exceeds this (1/s) at the finest count is unstable
#: (calm air leaves an axisymmetric balloon's yaw neutral to rounding).
GROWING_1_S: float = 1e-4

_MOTIONS = ("longitudinal", "lateral")


@dataclass(frozen=True)
class LinkCount:
    """A system's equilibrium and roots against the number of tether links.

    Arrays run over :attr:`counts` (K counts; M = ``n_modes``).

    Attributes
    ----------
    label : str
        The system's label.
    wind_factor : float
        Factor on the system's wind profile (0 = calm air).
    counts : tuple of int
        The link counts compared, increasing; the last is the reference.
    tether_length_ft : float
        The tether's length, ft.
    altitude_ft, downwind_ft, top_tension_lb : ndarray
        C above and downwind of the anchor, ft, and the tension at C, lb, shape (K,).
    frequency_rad_s : dict of str to ndarray
        Per motion, the natural frequencies of the M lowest oscillatory modes, rad/s,
        shape (K, M); NaN where a chain has fewer.
    damping_ratio : dict of str to ndarray
        Per motion, their damping ratios, shape (K, M).
    max_real_1_s : dict of str to ndarray
        Per motion, the largest real part of any root, 1/s, shape (K,).
    least_damped_frequency_rad_s, least_damped_ratio : dict of str to ndarray
        Per motion, the least-damped root's natural frequency (rad/s) and damping ratio,
        shape (K,): recorded, compared only through ``max_real_1_s`` when unstable.
    reported_frequency_rad_s, reported_ratio : dict of str to ndarray
        Per motion, the natural frequency (rad/s) and damping ratio of the mode a stability
        map reports, the least-damped resolved low mode
        (:func:`tbal.tethered.resolved_modes.reported_roots`), shape (K,): recorded.
    deviation : ndarray
        Per count, the largest difference from the reference in units of its tolerance
        (≤ 1: agrees), shape (K,).
    links_needed : int
        The smallest count from which every count agrees with the reference.
    resolved : bool
        Whether the reference agrees with the count two places below it in :attr:`counts`
        (then the reference itself is converged to the tolerances); if not,
        ``links_needed`` is a lower bound.
    finest_change : float
        That difference of the reference from the count two places below it, in units of
        tolerance.
    frequency_rtol, damping_atol, equilibrium_rtol : float
        The tolerances: relative on natural frequencies and growth rates, absolute on damping
        ratios, relative on the tension and on C's position (as a fraction of the tether
        length).
    """

    label: str
    wind_factor: float
    counts: tuple[int, ...]
    tether_length_ft: float
    altitude_ft: np.ndarray
    downwind_ft: np.ndarray
    top_tension_lb: np.ndarray
    frequency_rad_s: dict
    damping_ratio: dict
    max_real_1_s: dict
    least_damped_frequency_rad_s: dict
    least_damped_ratio: dict
    reported_frequency_rad_s: dict
    reported_ratio: dict
    deviation: np.ndarray
    links_needed: int
    resolved: bool
    finest_change: float
    frequency_rtol: float
    damping_atol: float
    equilibrium_rtol: float

    def to_frame(self) -> pd.DataFrame:
        """One row per link count.

        Returns
        -------
        pandas.DataFrame
            Index ``n_links``; columns ``link_length_ft``, ``altitude_ft``, ``downwind_ft``,
            ``top_tension_lb`` (ft, ft, ft, lb), per motion ``<m> k wn`` (rad/s) and
            ``<m> k zeta`` for the k-th lowest oscillatory mode, ``<m> max real`` (1/s),
            ``<m> least-damped wn`` and ``<m> least-damped zeta``, ``<m> reported wn`` and
            ``<m> reported zeta`` (``m`` = ``lon`` or ``lat``), and ``deviation`` (in units of
            tolerance).
        """
        d: dict[str, np.ndarray] = {"link_length_ft": self.tether_length_ft
                                    / np.asarray(self.counts, float),
                                    "altitude_ft": self.altitude_ft,
                                    "downwind_ft": self.downwind_ft,
                                    "top_tension_lb": self.top_tension_lb}
        for motion in _MOTIONS:
            tag = motion[:3]
            for k in range(self.frequency_rad_s[motion].shape[1]):
                d[f"{tag} {k + 1} wn"] = self.frequency_rad_s[motion][:, k]
                d[f"{tag} {k + 1} zeta"] = self.damping_ratio[motion][:, k]
            d[f"{tag} max real"] = self.max_real_1_s[motion]
            d[f"{tag} least-damped wn"] = self.least_damped_frequency_rad_s[motion]
            d[f"{tag} least-damped zeta"] = self.least_damped_ratio[motion]
            d[f"{tag} reported wn"] = self.reported_frequency_rad_s[motion]
            d[f"{tag} reported zeta"] = self.reported_ratio[motion]
        d["deviation"] = self.deviation
        return pd.DataFrame(d, index=pd.Index(self.counts, name="n_links"))


def _roots(model, n_modes: int) -> tuple[np.ndarray, np.ndarray, float, float, float, float,
                                         float]:
    """The lowest oscillatory modes, largest real part, least-damped root and reported mode.

    From the roots alone, the eigenvalues of the first-order system matrix (python-control's
    poles, which :meth:`~tbal.tethered.linear.LinearModel.modes` uses), without the mode
    shapes and labels, which cost more than the roots on a long chain.
    """
    p = np.linalg.eigvals(model.a_matrix).astype(complex)
    wn = np.abs(p)
    osc = p.imag > 1e-12 * np.maximum(wn, 1e-300)     # one root of each complex pair
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(wn > 0, -p.real / wn, np.nan)  # a neutral (zero) root has none
    order = np.argsort(wn[osc], kind="stable")[:n_modes]
    low_wn = np.full(n_modes, np.nan)
    low_z = np.full(n_modes, np.nan)
    low_wn[:order.size] = wn[osc][order]
    low_z[:order.size] = zeta[osc][order]
    i = int(np.nanargmin(zeta)) if np.any(np.isfinite(zeta)) else int(np.argmax(p.real))
    # one row per real root and complex pair, as the maps' modes tables
    rows = np.flatnonzero(osc | (np.abs(p.imag) <= 1e-12 * np.maximum(wn, 1e-300)))
    mask, _ = reported_roots(wn[rows], osc[rows])
    band = rows[mask]
    j = int(band[np.nanargmin(zeta[band])]) if np.any(np.isfinite(zeta[band])) else int(band[0])
    return (low_wn, low_z, float(p.real.max()), float(wn[i]), float(zeta[i]), float(wn[j]),
            float(zeta[j]))


def _deviation(i: int, j: int, eq: np.ndarray, length_ft: float, wn: dict, zeta: dict,
               top: dict, frtol: float, zatol: float, ertol: float) -> float:
    """Largest difference of count i from count j, in units of tolerance (NaN: inf)."""
    # C's position relative to the tether length (C stands above the anchor in calm air)
    parts = [np.abs(eq[i, :2] - eq[j, :2]) / length_ft / ertol,
             np.atleast_1d(abs(eq[i, 2] / eq[j, 2] - 1.0) / ertol)]
    for motion in _MOTIONS:
        parts.append(np.abs(wn[motion][i] / wn[motion][j] - 1.0) / frtol)
        parts.append(np.abs(zeta[motion][i] - zeta[motion][j]) / zatol)
        if top[motion][j] > GROWING_1_S:               # a growing root at the reference
            parts.append(np.atleast_1d(abs(top[motion][i] / top[motion][j] - 1.0) / frtol))
    d = np.concatenate([np.atleast_1d(p) for p in parts])
    return float(np.inf) if np.any(~np.isfinite(d)) else float(d.max())


@lru_cache(maxsize=128)
def _cached(system: TetheredBalloon, wind_factor: float, counts: tuple[int, ...], n_modes: int,
            frtol: float, zatol: float, ertol: float) -> LinkCount:
    base = system if wind_factor == 1.0 else system.with_(wind=system.wind.scaled(wind_factor))
    k = len(counts)
    eq = np.empty((k, 3))
    wn = {m: np.empty((k, n_modes)) for m in _MOTIONS}
    zeta = {m: np.empty((k, n_modes)) for m in _MOTIONS}
    top = {m: np.empty(k) for m in _MOTIONS}
    ld_wn = {m: np.empty(k) for m in _MOTIONS}
    ld_z = {m: np.empty(k) for m in _MOTIONS}
    rp_wn = {m: np.empty(k) for m in _MOTIONS}
    rp_z = {m: np.empty(k) for m in _MOTIONS}
    for i, n in enumerate(counts):
        s = base.with_(n_links=n)
        try:
            e = equilibrium(s)
        except ValueError as err:
            raise ValueError(f"system: no equilibrium with {n} links at wind_factor "
                             f"{wind_factor:g}: {str(err).splitlines()[0]}") from None
        eq[i] = (e.node_altitude_ft[-1], e.node_downwind_ft[-1], e.tension_lb[-1])
        for motion, linear in zip(_MOTIONS, (longitudinal, lateral)):
            try:
                roots = _roots(linear(s, e), n_modes)
            except np.linalg.LinAlgError:
                raise ValueError(f"system: the {motion} mass matrix with {n} links is singular "
                                 "(a weightless tether has massless links: give "
                                 "tether_weight_lb_per_ft > 0 lb/ft)") from None
            (wn[motion][i], zeta[motion][i], top[motion][i], ld_wn[motion][i],
             ld_z[motion][i], rp_wn[motion][i], rp_z[motion][i]) = roots
    length = float(system.tether_length_ft)
    args = (eq, length, wn, zeta, top, frtol, zatol, ertol)
    dev = np.array([_deviation(i, k - 1, *args) for i in range(k)])
    agree = dev <= 1.0
    first = k - 1
    while first > 0 and agree[first - 1]:
        first -= 1
    change = _deviation(k - 1, k - 3, *args)
    return LinkCount(system.label, wind_factor, counts, length, eq[:, 0].copy(), eq[:, 1].copy(),
                     eq[:, 2].copy(), wn, zeta, top, ld_wn, ld_z, rp_wn, rp_z, dev,
                     int(counts[first]), bool(change <= 1.0), change, frtol, zatol, ertol)


def clear_link_count_cache() -> None:
    """Forget the memoized comparisons (for timing a cold one).

    Returns
    -------
    None
    """
    _cached.cache_clear()


def links_needed(system: TetheredBalloon, wind_factor: float = 1.0,
                 counts: tuple[int, ...] = DEFAULT_LINK_COUNTS, *, n_modes: int = 1,
                 frequency_rtol: float = 0.01, damping_atol: float = 0.01,
                 equilibrium_rtol: float = 0.01) -> LinkCount:
    """The smallest link count whose equilibrium and roots agree with the finest count's.

    For each count the system (its ``n_links`` replaced) is solved for its static
    equilibrium in its wind profile times ``wind_factor`` and linearized there; a count
    agrees when C's altitude and downwind distance are within ``equilibrium_rtol`` times the
    tether length of the finest count's, the tension at C within ``equilibrium_rtol``, the
    natural frequencies of each motion's ``n_modes`` lowest oscillatory modes within
    ``frequency_rtol``, their damping ratios within ``damping_atol``, and, for a motion
    unstable at the finest count, its largest real part within ``frequency_rtol``.  The count returned is the smallest from which every
    count agrees.  Memoized per (frozen) input.

    Parameters
    ----------
    system : TetheredBalloon
        The system (its own ``n_links`` is ignored).
    wind_factor : float
        Factor on the system's wind profile, ≥ 0 (0: calm air, if the free lift is
        positive).
    counts : tuple of int
        Link counts, strictly increasing, at least three, each in
        [1, :data:`MAX_LINK_COUNT`]; the last is the reference.
    n_modes : int
        Lowest oscillatory modes compared per motion, 1 … :data:`MAX_MODES`.
    frequency_rtol : float
        Relative tolerance on natural frequencies and growth rates, in (0, 1).
    damping_atol : float
        Absolute tolerance on damping ratios, in (0, 1).
    equilibrium_rtol : float
        Relative tolerance on altitude, downwind distance and tension, in (0, 1).

    Returns
    -------
    LinkCount

    Raises
    ------
    ValueError
        For a parameter outside its range (naming it), when a count has no equilibrium
        (the equilibrium's reason, e.g. a balloon that cannot fly in calm air), or when a
        linear model's mass matrix is singular (a weightless tether).
    """
    if not isinstance(system, TetheredBalloon):
        raise ValueError("system must be a tbal.tethered.TetheredBalloon, got "
                         f"{type(system).__name__}")
    f = float(check_array(wind_factor, "wind_factor", 0.0, np.inf))
    c = tuple(counts) if isinstance(counts, (tuple, list)) else None
    integers = c is not None and all(isinstance(n, (int, np.integer)) and not isinstance(n, bool)
                                     for n in c)
    if (not integers or len(c) < 3 or not all(1 <= n <= MAX_LINK_COUNT for n in c)
            or np.any(np.diff(c) <= 0)):
        raise ValueError(f"counts must be at least three strictly increasing integers in "
                         f"[1, {MAX_LINK_COUNT}] links, got {counts!r}")
    if not isinstance(n_modes, (int, np.integer)) or isinstance(n_modes, bool) \
            or not 1 <= n_modes <= MAX_MODES:
        raise ValueError(f"n_modes must be an integer in [1, {MAX_MODES}], got {n_modes!r}")
    tols = []
    for name, v in (("frequency_rtol", frequency_rtol), ("damping_atol", damping_atol),
                    ("equilibrium_rtol", equilibrium_rtol)):
        x = float(check_positive(v, name))
        if not x < 1.0:
            raise ValueError(f"{name} must lie in (0, 1), got {v!r}")
        tols.append(x)
    return _cached(system, f, tuple(int(n) for n in c), int(n_modes), *tols)
