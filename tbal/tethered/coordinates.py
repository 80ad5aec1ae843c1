"""Generalized coordinates and body points of the N-link tethered-balloon model (R3).

``q = (γ_1..γ_N, σ_1..σ_N, θ, ψ, φ)`` in radians (``n = 2N + 3``); see
:mod:`tbal.tethered.equations`.  Body points are ``(aft, below)`` ft from the
confluence point C; :func:`body_point` turns them into body coordinates
(x forward, y right, z down).
"""

from __future__ import annotations

import numpy as np

__all__ = ["coordinate_names", "index", "body_point", "cross_matrix"]


def coordinate_names(n_links: int) -> tuple[str, ...]:
    """Names of the 2N + 3 generalized coordinates, in state order.

    Parameters
    ----------
    n_links : int
        Number of links N.

    Returns
    -------
    tuple of str
        ``gamma_1..gamma_N, sigma_1..sigma_N, theta, psi, phi``.
    """
    return (tuple(f"gamma_{r}" for r in range(1, n_links + 1))
            + tuple(f"sigma_{r}" for r in range(1, n_links + 1)) + ("theta", "psi", "phi"))


def index(n_links: int) -> dict[str, np.ndarray]:
    """Positions of the coordinate groups in ``q``.

    Parameters
    ----------
    n_links : int
        Number of links N.

    Returns
    -------
    dict
        ``gamma``, ``sigma`` (arrays of N indices), ``theta``, ``psi``, ``phi``
        (1-element arrays), ``longitudinal`` (θ, γ_1..γ_N) and ``lateral``
        (ψ, φ, σ_1..σ_N) in R3's printout order.
    """
    n = n_links
    g = np.arange(n)
    s = np.arange(n, 2 * n)
    th, ps, ph = 2 * n, 2 * n + 1, 2 * n + 2
    return {"gamma": g, "sigma": s, "theta": np.array([th]), "psi": np.array([ps]),
            "phi": np.array([ph]), "longitudinal": np.concatenate([[th], g]),
            "lateral": np.concatenate([[ps, ph], s])}


def body_point(point: tuple[float, float]) -> np.ndarray:
    """Body coordinates (x forward, y right, z down) of an (aft, below) point.

    Parameters
    ----------
    point : tuple of float
        ``(aft, below)``, ft from the confluence point C.

    Returns
    -------
    ndarray
        (3,), ft.
    """
    return np.array([-float(point[0]), 0.0, float(point[1])])


def cross_matrix(v: np.ndarray) -> np.ndarray:
    """The matrix [v]× with [v]× w = v × w.

    Parameters
    ----------
    v : ndarray
        (3,) vector.

    Returns
    -------
    ndarray
        (3, 3).
    """
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
