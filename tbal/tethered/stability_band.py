"""The band of a stability map over what no report measured, and the damping margin.

Beyond the reports.  :func:`stability_band` repeats :func:`tbal.tethered.stability_map.stability_map`
over the estimated inputs — the rate-damping scale, the confluence point's station and the fins'
effectiveness — one at a time at each edge; :func:`damping_margin` finds by bisection the
rate-damping scale at which a motion changes stability; :func:`damping_sweep` tabulates one
motion's least-damped resolved mode (:mod:`tbal.tethered.resolved_modes`) against the damping
scale and :func:`damping_for_ratio` finds the scale of a given damping ratio (R3's balloon
against its flight test).  The band's damping ratios are those of the maps' reported modes (the
least-damped resolved), its verdicts those of every root.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Callable

import numpy as np
import pandas as pd

from ..validation import check_array, check_positive
from .builder import BalloonDesign, BuiltBalloon, build
from .equilibrium import Equilibrium, equilibrium, equilibrium_from
from .linear import lateral, longitudinal
from .stability_map import (MAX_WINDS, NEUTRAL_1_S, MOTIONS, StabilityMap, motion_verdict,
                            stability_map)
from .system import TetheredBalloon

__all__ = ["BAND_MAPS", "BandSample", "StabilityBand", "stability_band", "damping_margin",
           "damping_sweep", "damping_for_ratio"]

_NAN = float("nan")
#: the maps one band solves: the nominal and both edges of each of its three inputs.
BAND_MAPS: int = 7



@dataclass(frozen=True)
class BandSample:
    """One sample of the band: an estimated input at one of its edges.

    Attributes
    ----------
    input : str
        ``"nominal"``, ``"rate_damping_scale"``, ``"confluence_shift_hull_lengths"`` or
        ``"fin_lift_factor"``.
    value : float
        The input's value (1 for the factors' nominal, 0 for the shift's).
    map : StabilityMap
    """

    input: str
    value: float
    map: StabilityMap


@dataclass(frozen=True)
class StabilityBand:
    """The stability map's verdicts over the estimated inputs.

    Attributes
    ----------
    label : str
    samples : tuple of BandSample
        The nominal first, then each input at its low and high edge.
    ranges : tuple of (str, float, float, str)
        Each input's range and how it was varied.
    """

    label: str
    samples: tuple[BandSample, ...]
    ranges: tuple[tuple[str, float, float, str], ...]

    @property
    def nominal(self) -> StabilityMap:
        """The nominal map."""
        return self.samples[0].map

    def to_frame(self) -> pd.DataFrame:
        """Per wind and motion: the nominal verdict and the band's edges.

        Returns
        -------
        pandas.DataFrame
            Columns ``wind_kt``, ``motion``, ``damping_ratio`` (nominal), ``damping_ratio_min``,
            ``damping_ratio_max``, ``max_real_1_s`` (nominal), ``max_real_min_1_s``,
            ``max_real_max_1_s``, ``stable`` (nominal), ``stable_samples`` and ``samples``
            (how many of the samples solved are stable, of how many), ``verdict``
            (``"stable"``, ``"unstable"`` or ``"either"`` over the band).
        """
        frames = [s.map.to_frame().assign(sample=i) for i, s in enumerate(self.samples)]
        df = pd.concat(frames, ignore_index=True)
        df["stable_f"] = df["stable"].astype(float)
        g = df.groupby(["wind_kt", "motion"], sort=False)
        out = g.agg(damping_ratio_min=("damping_ratio", "min"),
                    damping_ratio_max=("damping_ratio", "max"),
                    max_real_min_1_s=("max_real_1_s", "min"),
                    max_real_max_1_s=("max_real_1_s", "max"),
                    stable_samples=("stable_f", "sum"),
                    samples=("stable_f", "count")).reset_index()
        nom = self.nominal.to_frame()[["wind_kt", "motion", "damping_ratio", "max_real_1_s",
                                       "stable"]]
        out = nom.merge(out, on=["wind_kt", "motion"], how="left")
        out["stable_samples"] = out["stable_samples"].astype(int)
        out["samples"] = out["samples"].astype(int)
        out["verdict"] = np.where(out["samples"] == 0, "no equilibrium",
                                  np.where(out["stable_samples"] == out["samples"], "stable",
                                           np.where(out["stable_samples"] == 0, "unstable",
                                                    "either")))
        return out[["wind_kt", "motion", "damping_ratio", "damping_ratio_min",
                    "damping_ratio_max", "max_real_1_s", "max_real_min_1_s", "max_real_max_1_s",
                    "stable", "stable_samples", "samples", "verdict"]]

    def sensitivity(self, motion: str = "lateral", wind_kt: float | None = None) -> pd.DataFrame:
        """How far each input moves the motion's largest root at one wind.

        Parameters
        ----------
        motion : str
            ``"longitudinal"`` or ``"lateral"``.
        wind_kt : float, optional
            One of the band's winds; the one nearest the reference (operational) wind by
            default.

        Returns
        -------
        pandas.DataFrame
            Index: input; columns ``low``, ``high`` (the input's edges), ``max_real_low_1_s``,
            ``max_real_high_1_s``, ``spread_1_s`` (their difference's magnitude),
            ``flips`` (an edge solved has another verdict than the nominal), sorted most
            sensitive first (NaN spreads last).
        """
        if motion not in MOTIONS:
            raise ValueError(f"motion must be one of {MOTIONS}, got {motion!r}")
        winds = np.array([p.wind_kt for p in self.nominal.points])
        target = self.nominal.reference_wind_kt if wind_kt is None else float(wind_kt)
        k = int(np.argmin(np.abs(winds - target)))

        def at(m: StabilityMap) -> tuple[float, bool | None]:
            v = getattr(m.points[k], motion)
            return (v.max_real_1_s, v.stable) if v is not None else (_NAN, None)

        nom = at(self.nominal)
        rows = {}
        for name, lo, hi, _ in self.ranges:
            edge = {s.value: at(s.map) for s in self.samples if s.input == name}
            (rl, sl), (rh, sh) = edge[lo], edge[hi]
            rows[name] = dict(low=lo, high=hi, max_real_low_1_s=rl, max_real_high_1_s=rh,
                              spread_1_s=abs(rh - rl),
                              flips=bool(nom[1] is not None and any(
                                  e is not None and e != nom[1] for e in (sl, sh))))
        df = pd.DataFrame.from_dict(rows, orient="index")
        df.index.name = "input"
        df.attrs["wind_kt"] = float(winds[k])
        return df.sort_values(["flips", "spread_1_s"], ascending=False, na_position="last")

    def most_sensitive(self, motion: str = "lateral", wind_kt: float | None = None) -> str:
        """The input that flips the verdict, or else moves the largest root the most.

        Parameters
        ----------
        motion : str
        wind_kt : float, optional

        Returns
        -------
        str
        """
        return str(self.sensitivity(motion, wind_kt).index[0])


def _confluence_design(built: BuiltBalloon, shift_hull_lengths: float) -> BalloonDesign:
    length = float(np.asarray(built.body.length_ft))
    x, z = built.confluence_ft
    return replace(built.design, confluence_ft=(x + shift_hull_lengths * length, z),
                   trim_alpha_deg=None, confluence_below_axis_ft=None)


def _fin_design(built: BuiltBalloon, factor: float) -> BalloonDesign:
    a = built.aero_inputs
    return replace(built.design,
                   fin_lift_slopes_per_rad=tuple(factor * s for s in a["fin_lift_slopes"]),
                   fin_load_fractions=tuple(tuple(f) for f in a["fin_load_fractions"]))


@lru_cache(maxsize=64)
def _built(design: BalloonDesign) -> BuiltBalloon:
    return build(design)


def stability_band(built: BuiltBalloon, winds_kt=None, *, damping: tuple[float, float] = (0.5, 2.0),
                   confluence_shift_hull_lengths: float = 0.05,
                   fin_lift_factor: tuple[float, float] = (0.7, 1.3),
                   reference_altitude_ft: float | None = None, n_winds: int = 20,
                   max_winds: int = MAX_WINDS,
                   on_wind: Callable[[], object] | None = None) -> StabilityBand:
    """The stability map over the estimated inputs, one input at a time at each edge.

    * ``rate_damping_scale``: the system's ``aero_damping_scale`` at ``damping``'s edges
      (``dataclasses.replace`` on the built system: nothing is rebuilt);
    * ``confluence_shift_hull_lengths``: C moved aft (+) and forward (−) of its placement
      by this many hull lengths, at its depth (the design rebuilt with ``confluence_ft``);
    * ``fin_lift_factor``: every fin's lift slope times the factor's edges, C placed again
      by the design's rule (the moment balance at its trim angle, or where given).

    Parameters
    ----------
    built : BuiltBalloon
        The nominal build (with its design).
    winds_kt : sequence of float, optional
        As :func:`stability_map`.
    damping : tuple of float
        Edges of the rate-damping scale (≥ 0), relative to the built system's scale.
    confluence_shift_hull_lengths : float
        Half-range of C's station, hull lengths (≥ 0).
    fin_lift_factor : tuple of float
        Edges of the factor on the fin lift slopes (> 0).
    reference_altitude_ft : float, optional
        As :func:`stability_map`; the nominal's C altitude by default (then used for all).
    n_winds, max_winds : int
        As :func:`stability_map`.
    on_wind : callable, optional
        As :func:`stability_map`: called after each wind of each of the seven maps.

    Returns
    -------
    StabilityBand
    """
    if built.design is None:
        raise ValueError("built must carry its design (tbal.tethered.builder.build)")
    d_lo, d_hi = (float(v) for v in check_array(damping, "damping", 0.0, np.inf))
    f_lo, f_hi = (float(v) for v in check_positive(fin_lift_factor, "fin_lift_factor"))
    dx = float(check_array(confluence_shift_hull_lengths, "confluence_shift_hull_lengths", 0.0, 0.5))
    sys0 = built.system
    nominal = stability_map(sys0, winds_kt, reference_altitude_ft=reference_altitude_ft,
                            n_winds=n_winds, max_winds=max_winds, on_wind=on_wind)
    kw = dict(reference_altitude_ft=nominal.reference_altitude_ft, max_winds=max_winds,
              on_wind=on_wind)
    winds = tuple(p.wind_kt for p in nominal.points)
    # the samples' wind labels stay the nominal's: their own profiles are the same
    scale0 = sys0.aero_damping_scale
    samples = [BandSample("nominal", 1.0, nominal)]
    for d in (d_lo, d_hi):
        s = replace(sys0, aero_damping_scale=scale0 * d)
        samples.append(BandSample("rate_damping_scale", d, stability_map(s, winds, **kw)))
    for shift in (-dx, dx):
        s = _built(_confluence_design(built, shift)).system
        samples.append(BandSample("confluence_shift_hull_lengths", shift,
                                  stability_map(s, winds, **kw)))
    for f in (f_lo, f_hi):
        s = _built(_fin_design(built, f)).system
        samples.append(BandSample("fin_lift_factor", f, stability_map(s, winds, **kw)))
    ranges = (("rate_damping_scale", d_lo, d_hi, "factor on every rate derivative"),
              ("confluence_shift_hull_lengths", -dx, dx,
               "C's station moved aft (+) of the moment-balance placement, hull lengths"),
              ("fin_lift_factor", f_lo, f_hi,
               "factor on every fin lift slope, C placed again by the moment balance"))
    return StabilityBand(sys0.label, tuple(samples), ranges)


def _max_real(system: TetheredBalloon, motion: str, start: Equilibrium | None = None) -> float:
    eq = equilibrium_from(system, start) if start is not None else equilibrium(system)
    model = longitudinal(system, eq) if motion == "longitudinal" else lateral(system, eq)
    return float(np.max(model.poles().real))


def damping_margin(system: TetheredBalloon, motion: str = "lateral", *, wind_factor: float = 1.0,
                   scale_range: tuple[float, float] = (0.0, 8.0), tol: float = 1e-3) -> float:
    """The rate-damping scale at which a motion changes stability (bisection).

    The system's ``aero_damping_scale`` is replaced by values in ``scale_range`` and the
    largest real part of the motion's roots bisected to zero.  The equilibrium does not
    depend on the damping, so it is solved once.

    Parameters
    ----------
    system : TetheredBalloon
        The system (its wind profile scaled by ``wind_factor``).
    motion : str
        ``"longitudinal"`` or ``"lateral"``.
    wind_factor : float
        Factor on the wind profile (≥ 0).
    scale_range : tuple of float
        Bracket of the damping scale searched (absolute values of ``aero_damping_scale``).
    tol : float
        Bisection tolerance on the scale.

    Returns
    -------
    float
        The scale; NaN if the motion is stable (or unstable) over the whole bracket.
    """
    if motion not in MOTIONS:
        raise ValueError(f"motion must be one of {MOTIONS}, got {motion!r}")
    check_array(wind_factor, "wind_factor", 0.0, np.inf)
    lo, hi = (float(v) for v in check_array(scale_range, "scale_range", 0.0, np.inf))
    s = system if wind_factor == 1.0 else replace(system, wind=system.wind.scaled(wind_factor))
    eq = equilibrium(s)

    def f(k: float) -> float:
        return _max_real(replace(s, aero_damping_scale=k), motion, eq)

    f_lo, f_hi = f(lo), f(hi)
    if (f_lo > NEUTRAL_1_S) == (f_hi > NEUTRAL_1_S):
        return _NAN
    for _ in range(60):
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        if (f(mid) > NEUTRAL_1_S) == (f_lo > NEUTRAL_1_S):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def damping_sweep(system: TetheredBalloon, scales, motion: str = "lateral") -> pd.DataFrame:
    """One motion's least-damped resolved mode and verdict against the rate-damping scale.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    scales : sequence of float
        Values of ``aero_damping_scale`` (≥ 0).
    motion : str
        ``"longitudinal"`` or ``"lateral"``.

    Returns
    -------
    pandas.DataFrame
        Index ``damping_scale``; the :class:`MotionVerdict` fields.
    """
    if motion not in MOTIONS:
        raise ValueError(f"motion must be one of {MOTIONS}, got {motion!r}")
    k = check_array(scales, "scales", 0.0, np.inf).ravel()
    eq = equilibrium(system)
    rows = []
    for v in k:
        s = replace(system, aero_damping_scale=float(v))
        m = longitudinal(s, eq) if motion == "longitudinal" else lateral(s, eq)
        rows.append(dict(damping_scale=float(v), **motion_verdict(m).__dict__))
    return pd.DataFrame(rows).set_index("damping_scale")


def damping_for_ratio(system: TetheredBalloon, damping_ratio: float, motion: str = "lateral", *,
                      mode: str = "slowest", scale_range: tuple[float, float] = (0.0, 4.0),
                      tol: float = 1e-4) -> float:
    """The rate-damping scale at which one of a motion's modes has a given damping ratio.

    Bisection on the damping ratio of the slowest oscillatory mode (``mode="slowest"``,
    R3's first mode) or of the least-damped resolved one (``"least_damped"``), from
    :func:`damping_sweep`; e.g. the scale at which R3's balloon has the damping its
    flight test measured.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    damping_ratio : float
        Target damping ratio, in (−1, 1).
    motion : str
        ``"longitudinal"`` or ``"lateral"``.
    mode : str
        ``"slowest"`` or ``"least_damped"``.
    scale_range : tuple of float
        Bracket of ``aero_damping_scale`` searched.
    tol : float
        Tolerance on the scale.

    Returns
    -------
    float
        The scale; NaN if the target lies outside the damping ratios of the bracket's ends.
    """
    z = float(check_array(damping_ratio, "damping_ratio", -1.0, 1.0, lo_open=True, hi_open=True))
    if mode not in ("slowest", "least_damped"):
        raise ValueError(f"mode must be 'slowest' or 'least_damped', got {mode!r}")
    col = "lowest_damping_ratio" if mode == "slowest" else "damping_ratio"
    lo, hi = (float(v) for v in check_array(scale_range, "scale_range", 0.0, np.inf))

    def f(k: float) -> float:
        return float(damping_sweep(system, (k,), motion)[col].iloc[0]) - z

    f_lo, f_hi = f(lo), f(hi)
    if (f_lo > 0) == (f_hi > 0):
        return _NAN
    for _ in range(60):
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        if (f(mid) > 0) == (f_lo > 0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
