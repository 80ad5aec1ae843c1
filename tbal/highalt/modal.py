"""Modal analysis of one plane (R4 eq. 17, Table 2) and what the modes carry.

``(K − Ω² M) X = 0`` is solved as a symmetric generalized problem; the modes then
split a response exactly (:func:`modal_participation`) and explain which modes a
gust pulse excites (:func:`modal_gust_gains`).  Everything takes the plane's
:class:`~tbal.highalt.matrices.PlaneMatrices` as an argument.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.linalg

from .gusts import GustPulse, pulse_spectra
from .matrices import PlaneMatrices, condense_massless, split_massless

__all__ = ["ModalResult", "solve_modes", "mass_metric_cosines", "modal_participation",
           "modal_gust_gains"]


@dataclass(frozen=True)
class ModalResult:
    """Undamped modes of one plane, ``(K − Ω² M) X = 0`` (R4 eq. 17).

    Parameters
    ----------
    plane : int
        The plane.
    frequencies : ndarray
        Natural frequencies Ω, rad/s, ascending.
    shapes : ndarray, shape (4, n)
        Eigenvectors normalized to their first non-zero component (column per mode).
    mass_normalized : ndarray, shape (4, n)
        The same eigenvectors scaled to ``Xᵀ M X = 1``.
    coordinates : tuple of str
        Names of the rows of ``shapes``.
    static : tuple of str
        Coordinates without inertia, condensed out: they follow the others
        statically and have no mode of their own, so the plane has
        ``len(coordinates) - len(static)`` modes (R4's LACATE: the massless
        connector's spin ``theta3_2``, ``I33_2 = 0``).
    """

    plane: int
    frequencies: np.ndarray
    shapes: np.ndarray
    mass_normalized: np.ndarray
    coordinates: tuple[str, ...]
    static: tuple[str, ...] = ()

    @property
    def periods(self) -> np.ndarray:
        """Periods 2π/Ω, s (infinite for a zero-frequency mode)."""
        with np.errstate(divide="ignore"):
            return np.where(self.frequencies > 0, 2 * np.pi / np.where(
                self.frequencies > 0, self.frequencies, 1.0), np.inf)

    def to_frame(self) -> pd.DataFrame:
        """Frequencies, periods and normalized eigenvectors, one row per mode.

        Returns
        -------
        pandas.DataFrame
            Index ``mode`` (1 ..), columns ``frequency_rad_s``, ``period_s`` and
            ``x_<coordinate>``.
        """
        df = pd.DataFrame({"frequency_rad_s": self.frequencies, "period_s": self.periods})
        for k, name in enumerate(self.coordinates):
            df[f"x_{name}"] = self.shapes[k]
        df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
        return df


def solve_modes(mats: PlaneMatrices, unstable_hint: str = "") -> ModalResult:
    """Undamped natural frequencies and mode shapes of one plane (eq. 17).

    Solves ``K X = Ω² M X`` with :func:`scipy.linalg.eigh`; coordinates with zero
    inertia are condensed out statically (they then follow the others without lag,
    and have no mode of their own: :attr:`ModalResult.static` names them).

    Parameters
    ----------
    mats : PlaneMatrices
        The plane's matrices.
    unstable_hint : str, optional
        Appended to the error message when the plane is statically unstable.

    Returns
    -------
    ModalResult

    Raises
    ------
    ValueError
        If the plane is statically unstable (a negative stiffness eigenvalue),
        or its mass matrix is not positive definite (scipy's message is kept).
    """
    a, b = split_massless(mats)
    Kc, T = condense_massless(mats, a, b)
    try:
        lam, vec = scipy.linalg.eigh(Kc, mats.M[np.ix_(a, a)])
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise ValueError(
            f"plane {mats.plane}: no modal analysis for these inputs: the mass matrix is not "
            f"positive definite or the matrices are not finite (check the masses m0-m3, the "
            f"inertias and the lengths r1-r3; scipy: {exc})") from None
    tol = 1e-9 * max(np.max(np.abs(lam)), 1e-300)
    if np.any(lam < -tol):
        raise ValueError(
            f"plane {mats.plane} is statically unstable (K has a negative mode, Ω² = "
            f"{lam.min():.3g} 1/s²){unstable_hint}")
    lam = np.where(lam < tol, 0.0, lam)
    full = np.zeros((4, a.size))
    full[a] = vec
    full[b] = T @ vec
    shapes = np.empty_like(full)
    for n in range(full.shape[1]):
        col = full[:, n]
        first = np.flatnonzero(np.abs(col) > 1e-9 * np.max(np.abs(col)))[0]
        shapes[:, n] = col / col[first]
        full[:, n] = col * np.sign(col[first])
    return ModalResult(mats.plane, np.sqrt(lam), shapes, full, mats.coordinates,
                       tuple(mats.coordinates[i] for i in b))


def mass_metric_cosines(shapes, M) -> np.ndarray:
    """Cosines between mode shapes in the mass metric, ``X_mᵀ M X_n / (|X_m|_M |X_n|_M)``.

    Modes of a symmetric problem are M-orthogonal, so the off-diagonal entries vanish
    for exact eigenvectors; for printed ones they measure rounding or misprints.

    Parameters
    ----------
    shapes : array_like, shape (n, k)
        Mode shapes, one column per mode (units of the coordinates: ft, rad).
    M : array_like, shape (n, n)
        Mass matrix (slug, slug·ft, slug·ft²), symmetric positive definite.

    Returns
    -------
    ndarray, shape (k, k)
        Cosines (1 on the diagonal).
    """
    X = np.asarray(shapes, dtype=float)
    M = np.asarray(M, dtype=float)
    if X.ndim != 2 or M.shape != (X.shape[0], X.shape[0]):
        raise ValueError(f"shapes must be (n, k) and M (n, n); got {X.shape} and {M.shape}")
    G = X.T @ M @ X
    d = np.sqrt(np.diag(G))
    if np.any(d <= 0):
        raise ValueError("shapes must have a positive mass norm (non-zero columns)")
    return G / np.outer(d, d)


def modal_participation(mats: PlaneMatrices, modes: ModalResult, q, qdot,
                        coordinate: int = 3) -> pd.DataFrame:
    """How much each undamped mode contributes to one coordinate of a response.

    The response is projected on the mass-normalized modes, ``η = Φᵀ M q``, and
    mode ``n`` contributes ``Φ_jn η_n(t)`` to coordinate ``j`` (exact: the sum
    over modes returns the response).

    Parameters
    ----------
    mats : PlaneMatrices
        The plane's matrices.
    modes : ModalResult
        Its modes (:func:`solve_modes`).
    q, qdot : array_like, shape (4, n)
        Coordinate histories (ft, rad) and their rates (ft/s, rad/s).
    coordinate : int
        Row of the coordinate (0 .. 3; 3 is the platform angle).

    Returns
    -------
    pandas.DataFrame
        Index ``mode``; columns ``frequency_rad_s``, ``peak`` and ``peak_rate``
        (largest |contribution| to the coordinate and to its rate), ``share`` and
        ``share_rate`` (fractions of the sum of the peaks).
    """
    if coordinate not in (0, 1, 2, 3):
        raise ValueError(f"coordinate must be 0, 1, 2 or 3; got {coordinate!r}")
    a, _ = split_massless(mats)
    phi = modes.mass_normalized
    proj = phi[a].T @ mats.M[np.ix_(a, a)]
    eta = proj @ np.asarray(q)[a]
    eta_dot = proj @ np.asarray(qdot)[a]
    peak = np.max(np.abs(phi[coordinate][:, None] * eta), axis=1)
    peak_rate = np.max(np.abs(phi[coordinate][:, None] * eta_dot), axis=1)
    df = pd.DataFrame({
        "frequency_rad_s": modes.frequencies,
        "peak": peak,
        "peak_rate": peak_rate,
        "share": peak / peak.sum() if peak.sum() > 0 else peak,
        "share_rate": peak_rate / peak_rate.sum() if peak_rate.sum() > 0 else peak_rate,
    })
    df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
    return df


def modal_gust_gains(mats: PlaneMatrices, modes: ModalResult, gust: GustPulse,
                     coordinate: int = 3) -> pd.DataFrame:
    """Why a gust pulse along the plane's axis excites some modes more than others.

    One pulse drives mode ``n`` (mass-normalized shape Φ_n, frequency Ω_n) through
    the modal force ``Γ_n f(t)``, ``Γ_n = Φ_nᵀ F``; after the pulse the undamped mode
    swings with rate amplitude ``|Φ_jn Γ_n F̂(Ω_n)|`` in coordinate ``j``, where
    ``F̂`` is the Fourier transform of the pulse (:func:`~tbal.highalt.gusts.pulse_spectra`:
    its ẇ part, and its w part through the translational damping).  The angle
    amplitude is that divided by Ω_n.

    Parameters
    ----------
    mats : PlaneMatrices
        The plane's matrices.
    modes : ModalResult
        Its modes.
    gust : GustPulse
        The pulse, ft/s.
    coordinate : int
        Row of the coordinate (3: the platform angle).

    Returns
    -------
    pandas.DataFrame
        Index ``mode``; columns ``frequency_rad_s``, ``modal_force`` (Γ_n for ẇ, in
        slug^½ per unit of ẇ), ``shape`` (Φ_jn, slug^-½), ``pulse_spectrum``
        (|ŵ̇(Ω_n)|, ft/s), ``rate_amplitude`` and ``amplitude`` after one pulse
        (rad/s and rad, or ft/s and ft); a zero-frequency mode with a non-zero
        drive has an infinite (drifting) ``amplitude``.
    """
    if coordinate not in (0, 1, 2, 3):
        raise ValueError(f"coordinate must be 0, 1, 2 or 3; got {coordinate!r}")
    axis = mats.plane - 1
    gamma_wd = modes.mass_normalized.T @ mats.F[:, 3 + axis]
    gamma_w = modes.mass_normalized.T @ mats.F[:, axis]
    om = modes.frequencies
    spec_rate, spec_w = pulse_spectra(gust, om)
    drive = np.abs(gamma_wd * spec_rate + gamma_w * spec_w)
    shape = modes.mass_normalized[coordinate]
    rate_amp = np.abs(shape) * drive
    amp = np.where(om > 0, rate_amp / np.where(om > 0, om, 1.0),
                   np.where(rate_amp > 0, np.inf, 0.0))
    df = pd.DataFrame({"frequency_rad_s": om, "modal_force": gamma_wd, "shape": shape,
                       "pulse_spectrum": np.abs(spec_rate), "rate_amplitude": rate_amp,
                       "amplitude": amp})
    df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
    return df
