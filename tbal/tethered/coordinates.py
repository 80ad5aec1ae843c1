"""Generalized coordinates and body points of the N-link tethered-balloon model (R3).

``q = (γ_1..γ_N, σ_1..σ_N, θ, ψ, φ)`` in radians (``n = 2N + 3``); see
:mod:`tbal.tethered.equations`.  Body points are ``(aft, below)`` ft from the
confluence point C; :func:`body_point` turns them into body coordinates
(x forward, y right, z down).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..validation import check_array

__all__ = ["coordinate_names", "index", "body_point", "cross_matrix", "HullFrame"]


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


@dataclass(frozen=True)
class HullFrame:
    """Where the confluence point C sits in the hull's own axes.

    R3's Table II gives points in feet aft of the theoretical bow and feet below
    the hull centreline; its stability printouts give the same points as
    ``(aft, below)`` feet from C (RJ, RK).  The two differ by the position of C,
    so one point known in both frames fixes it (:meth:`from_point`), and any
    printout point then converts (:meth:`to_hull`, :meth:`to_printout`).

    Attributes
    ----------
    confluence_aft_ft : float
        C, ft aft of the bow.
    confluence_below_ft : float
        C, ft below the hull centreline (positive: below).
    """

    confluence_aft_ft: float
    confluence_below_ft: float

    def __post_init__(self) -> None:
        check_array(self.confluence_aft_ft, "confluence_aft_ft", unit="ft")
        check_array(self.confluence_below_ft, "confluence_below_ft", unit="ft")

    @classmethod
    def from_point(cls, hull_ft: tuple[float, float], printout_ft: tuple[float, float]) -> "HullFrame":
        """The frame from one point given in both: ``hull - printout``.

        Parameters
        ----------
        hull_ft : tuple of float
            ``(aft of the bow, below the centreline)``, ft.
        printout_ft : tuple of float
            The same point as ``(aft of C, below C)``, ft.

        Returns
        -------
        HullFrame
        """
        h = check_array(hull_ft, "hull_ft", unit="ft").reshape(-1)
        p = check_array(printout_ft, "printout_ft", unit="ft").reshape(-1)
        if h.size != 2 or p.size != 2:
            raise ValueError("hull_ft and printout_ft must be (aft, below) pairs, ft")
        return cls(float(h[0] - p[0]), float(h[1] - p[1]))

    def to_hull(self, printout_ft: tuple[float, float]) -> tuple[float, float]:
        """A printout point ``(aft of C, below C)`` in hull axes (aft of the bow, below the centreline), ft.

        Parameters
        ----------
        printout_ft : tuple of float
            ``(aft, below)`` ft from C.

        Returns
        -------
        tuple of float
            ``(aft of the bow, below the centreline)``, ft.
        """
        p = check_array(printout_ft, "printout_ft", unit="ft").reshape(-1)
        if p.size != 2:
            raise ValueError("printout_ft must be an (aft, below) pair, ft")
        return (float(p[0] + self.confluence_aft_ft), float(p[1] + self.confluence_below_ft))

    def to_printout(self, hull_ft: tuple[float, float]) -> tuple[float, float]:
        """A hull-axes point (aft of the bow, below the centreline) as ``(aft of C, below C)``, ft.

        Parameters
        ----------
        hull_ft : tuple of float
            ``(aft of the bow, below the centreline)``, ft.

        Returns
        -------
        tuple of float
            ``(aft, below)`` ft from C.
        """
        h = check_array(hull_ft, "hull_ft", unit="ft").reshape(-1)
        if h.size != 2:
            raise ValueError("hull_ft must be an (aft, below) pair, ft")
        return (float(h[0] - self.confluence_aft_ft), float(h[1] - self.confluence_below_ft))
