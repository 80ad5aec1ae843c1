"""R3 tethered balloon: reading the modes of a linear model.

:func:`label_mode` names a mode from its shape (tether pendulum, higher tether
modes, balloon pitch/yaw/roll and their phase), :func:`nearest_mode` finds a
root in a modes table and :func:`lateral_lead_deg` gives the phase of C's
lateral displacement relative to the yaw in a mode shape.  :func:`is_neutral` and
:func:`time_to_half` say which roots neither decay nor grow (to a stated tolerance) and
how long the others take to halve (or double) their amplitude.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

__all__ = ["label_mode", "nearest_mode", "lateral_lead_deg", "NEUTRAL_ABS_1_S", "NEUTRAL_REL",
           "is_neutral", "time_to_half"]

#: a root whose real part is at most this in magnitude (1/s) is neutral ...
NEUTRAL_ABS_1_S: float = 1e-9
#: ... or at most this fraction of its natural frequency (|damping ratio| <= 1e-6: the
#: amplitude changes by less than 1 % in 1,600 cycles); numerical noise of the roots is
#: far below both (about 1e-16 of the largest root).
NEUTRAL_REL: float = 1e-6


def is_neutral(real, natural_frequency):
    """Whether roots are neutral: |Re s| <= max(:data:`NEUTRAL_ABS_1_S`, :data:`NEUTRAL_REL` |s|).

    Parameters
    ----------
    real : array_like
        Real parts of the roots, 1/s.
    natural_frequency : array_like
        Their natural frequencies |s|, rad/s.

    Returns
    -------
    ndarray of bool
    """
    real = np.asarray(real, dtype=float)
    wn = np.abs(np.asarray(natural_frequency, dtype=float))
    return np.abs(real) <= np.maximum(NEUTRAL_ABS_1_S, NEUTRAL_REL * wn)


def time_to_half(real, natural_frequency):
    """Time to half amplitude ln 2 / (−Re s) of roots; NaN for a neutral root.

    Parameters
    ----------
    real : array_like
        Real parts of the roots, 1/s.
    natural_frequency : array_like
        Their natural frequencies |s|, rad/s.

    Returns
    -------
    ndarray
        Seconds; negative for a growing root (the time to double), NaN where
        :func:`is_neutral` (the amplitude neither halves nor doubles).
    """
    real = np.asarray(real, dtype=float)
    neutral = is_neutral(real, natural_frequency)
    sigma = np.where(neutral, 1.0, -real)
    return np.where(neutral, np.nan, np.log(2.0) / sigma)


@lru_cache(maxsize=64)
def _link_mask(names: tuple[str, ...]) -> tuple[np.ndarray, bool]:
    return (np.array([n.startswith(("gamma", "sigma")) for n in names]),
            any(n.startswith("sigma") for n in names))


def lateral_lead_deg(shape: np.ndarray, names: tuple[str, ...], scales: np.ndarray) -> float:
    """Phase (deg, (−180, 180]) by which C's lateral displacement leads the yaw.

    C's lateral displacement is Σ l_r σ_r (``scales`` of the link angles); the
    phase is that of its ratio to ψ in the eigenvector of the root with
    positive imaginary part, motion ∝ e^{st}.

    Parameters
    ----------
    shape : ndarray
        Complex mode shape, one entry per coordinate (must include ``psi``).
    names : tuple of str
        Coordinate names.
    scales : ndarray
        Displacement per radian of each coordinate, ft.

    Returns
    -------
    float
        Lead, degrees in (−180, 180].
    """
    link, _ = _link_mask(tuple(names))
    y_c = np.sum(np.asarray(scales)[link] * np.asarray(shape)[link])
    return float(np.angle(y_c / shape[list(names).index("psi")], deg=True))


def label_mode(shape: np.ndarray, names: tuple[str, ...], scales: np.ndarray,
               is_real: bool) -> str:
    """A physical label for one mode from its shape.

    Each coordinate's amplitude is weighted by the displacement it causes
    (link length for a link angle, the reference length for a balloon angle).
    The tether part is described by the number of sign changes along the chain
    (0: pendulum, k: mode k+1), the balloon part by its dominant angle and its
    phase relative to the tether.

    Parameters
    ----------
    shape : ndarray
        Complex mode shape, one entry per coordinate.
    names : tuple of str
        Coordinate names (``theta``, ``psi``, ``phi``, ``gamma_r``, ``sigma_r``).
    scales : ndarray
        Displacement per radian of each coordinate, ft.
    is_real : bool
        Whether the root is real (aperiodic mode).

    Returns
    -------
    str
    """
    amp = np.abs(shape) * scales
    link, lateral = _link_mask(tuple(names))
    a_t = float(np.sqrt(np.sum(amp[link] ** 2)))
    bal_names = [n for n, lk in zip(names, link) if not lk]
    a_b = amp[~link]
    ib = int(np.argmax(a_b))
    word = {"theta": "pitch", "psi": "yaw", "phi": "roll"}
    dom = word[bal_names[ib]]
    others = [word[bal_names[j]] for j in range(len(bal_names))
              if j != ib and a_b[j] > 0.3 * a_b[ib]]
    balloon = "–".join([dom] + others)
    prefix = "aperiodic " if is_real else ""
    # tether description
    tl = shape[link]
    ref = tl[int(np.argmax(np.abs(tl)))]
    aligned = np.real(tl * np.conj(ref) / abs(ref)) if abs(ref) > 0 else np.real(tl)
    sig = aligned[np.abs(aligned) > 0.1 * np.max(np.abs(aligned))]
    changes = int(np.sum(np.diff(np.sign(sig)) != 0))
    ordinal = {1: "2nd", 2: "3rd"}
    if changes == 0:
        tether = "lateral tether pendulum" if lateral else "tether pendulum"
    else:
        tether = f"tether {ordinal.get(changes, f'{changes + 1}th')} mode"
    if a_t < 0.05 * a_b[ib]:
        return f"{prefix}balloon {balloon}"
    if a_b[ib] < 0.05 * a_t:
        return f"{prefix}{tether}"
    lead = float(np.angle(np.sum(tl * np.abs(tl)) / shape[~link][ib], deg=True))
    if lateral and changes == 0 and dom == "yaw":
        lead = lateral_lead_deg(shape, tuple(names), scales)
        if abs(lead) < 30:
            return f"{prefix}coupled yaw–lateral, in phase"
        if abs(lead) > 150:
            return f"{prefix}coupled yaw–lateral, out of phase"
        rel = "leading" if lead > 0 else "lagging"
        return f"{prefix}coupled yaw–lateral, lateral displacement {rel} yaw by {abs(lead):.0f}°"
    if abs(lead) < 30:
        rel = "in phase"
    elif abs(lead) > 150:
        rel = "out of phase"
    else:
        rel = f"{'lagging' if lead > 0 else 'leading'} by {abs(lead):.0f}°"
    if a_b[ib] >= a_t:
        rel_t = rel.replace("lagging", "@").replace("leading", "lagging").replace("@", "leading")
        return f"{prefix}balloon {balloon}, {tether} {rel_t}"
    return f"{prefix}{tether}, balloon {balloon} {rel}"


def nearest_mode(modes: pd.DataFrame, natural_frequency: float, real: bool,
                 imag_sign: int = 1) -> pd.Series:
    """The root of a :meth:`LinearModel.modes` table nearest a given one.

    Parameters
    ----------
    modes : pandas.DataFrame
        Output of :meth:`LinearModel.modes`.
    natural_frequency : float
        |s| of the wanted root, rad/s.
    real : bool
        Whether the wanted root is real (only roots of the same kind are considered).
    imag_sign : int
        For a complex root, the sign of its imaginary part (+1 or −1).

    Returns
    -------
    pandas.Series
        The matching row.

    Raises
    ------
    ValueError
        If the table has no root of that kind.
    """
    if imag_sign not in (1, -1):
        raise ValueError(f"imag_sign must be +1 or -1, got {imag_sign!r}")
    kind = modes["imag"] == 0 if real else np.sign(modes["imag"]) == imag_sign
    cand = modes[kind]
    if cand.empty:
        raise ValueError(f"no {'real' if real else 'complex'} root in the table")
    err = np.abs(np.log(cand["natural_frequency"].to_numpy() / natural_frequency))
    return cand.iloc[int(np.argmin(err))]
