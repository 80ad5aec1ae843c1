"""The matrices of R4's eq. 13 and the kinematics of the linked train.

For small motion about float equilibrium R4's Lagrange equations split into
uncoupled problems ``M q̈ + C q̇ + K q = F [w, ẇ]`` (its eq. 13):

* planes 1 and 2: translation and pendulation, ``q = (u_i, θ_i(1), θ_i(2), θ_i(3))``
  (ft, rad), horizontal displacement of the mass ``m_k`` being
  ``u_i + (-1)^i Σ_{j≤k} r_j θ_i(j)`` (:func:`chain_positions`);
* plane 3: bounce and spin, ``q = (u_3, θ_3(1), θ_3(2), θ_3(3))``.

The builders take the physical inputs as arguments (US customary units);
:meth:`tbal.highalt.LinkedBalloonSystem.matrices` calls them with its fields.
Coordinates with zero inertia are found by :func:`split_massless` and condensed
statically by :func:`condense_massless`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

import numpy as np
import pandas as pd

from ..validation import check_array

__all__ = [
    "PLANES",
    "COORDINATES",
    "GUST_INPUTS",
    "GUST_MOMENTS",
    "PlaneMatrices",
    "check_plane",
    "check_gust_moment",
    "pendulation_matrices",
    "spin_bounce_matrices",
    "split_massless",
    "condense_massless",
    "chain_positions",
]

#: the three uncoupled problems of eq. 13 (1, 2: pendulation planes; 3: bounce and spin).
PLANES: tuple[int, ...] = (1, 2, 3)

#: generalized coordinates of each plane (ft for ``u``, rad for the link angles).
COORDINATES: dict[int, tuple[str, ...]] = {
    i: (f"u{i}", f"theta{i}_1", f"theta{i}_2", f"theta{i}_3") for i in PLANES
}

#: gust inputs of :meth:`LinkedBalloonSystem.matrices` and ``state_space``:
#: velocity components (ft/s) then their rates (ft/s²) along the platform body axes.
GUST_INPUTS: tuple[str, ...] = ("w1", "w2", "w3", "w1_dot", "w2_dot", "w3_dot")

#: sign conventions for the moment of the dynamic buoyancy force about the balloon's
#: centre of mass: ``"eq13"`` as R4's eq. 13 prints it, ``"consistent"`` with the
#: centre of buoyancy lying ``eps3`` below the centre of mass as R4's potential (eq. 6) puts it.
GUST_MOMENTS: tuple[str, ...] = ("eq13", "consistent")


@dataclass(frozen=True)
class PlaneMatrices:
    """The matrices of one uncoupled problem of R4's eq. 13.

    Unpacks as ``M, C, K, F = system.matrices(plane)``.

    Parameters
    ----------
    plane : int
        1, 2 (pendulation) or 3 (bounce and spin).
    M : ndarray, shape (4, 4)
        Mass matrix (slug, slug·ft, slug·ft²).
    C : ndarray, shape (4, 4)
        Damping matrix (lb·s/ft, lb·ft·s/rad).
    K : ndarray, shape (4, 4)
        Stiffness matrix (lb/ft, lb·ft/rad).
    F : ndarray, shape (4, 6)
        Gust-force matrix: the generalized force is ``F @ [w1, w2, w3, ẇ1, ẇ2, ẇ3]``.
    coordinates : tuple of str
        Names of the generalized coordinates.
    """

    plane: int
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    F: np.ndarray
    coordinates: tuple[str, ...]

    def __iter__(self) -> Iterator[np.ndarray]:
        return iter((self.M, self.C, self.K, self.F))

    def to_frame(self, which: str = "M") -> pd.DataFrame:
        """One matrix as a labelled DataFrame.

        Parameters
        ----------
        which : {"M", "C", "K", "F"}
            The matrix.

        Returns
        -------
        pandas.DataFrame
        """
        if which not in ("M", "C", "K", "F"):
            raise ValueError(f"which must be one of 'M', 'C', 'K', 'F'; got {which!r}")
        cols = GUST_INPUTS if which == "F" else self.coordinates
        return pd.DataFrame(getattr(self, which), index=list(self.coordinates), columns=list(cols))


def check_plane(plane: int) -> int:
    """Validate a plane number.

    Parameters
    ----------
    plane : int
        1, 2 or 3.

    Returns
    -------
    int
        The plane.
    """
    if plane not in PLANES:
        raise ValueError(f"plane must be 1, 2 or 3; got {plane!r}")
    return int(plane)


def check_gust_moment(gust_moment: str) -> str:
    """Validate a gust-moment sign convention (see :data:`GUST_MOMENTS`).

    Parameters
    ----------
    gust_moment : str
        ``"eq13"`` or ``"consistent"``.

    Returns
    -------
    str
        The convention.
    """
    if gust_moment not in GUST_MOMENTS:
        raise ValueError(f"gust_moment must be one of {GUST_MOMENTS}; got {gust_moment!r}")
    return gust_moment


def pendulation_matrices(plane: int, *, m_translation: float, r, sigma, i_balloon: float,
                         i_platform: float, eps3: float, sigma0: float, g: float,
                         C0: float, rho_V: float, m0_star: float,
                         gust_moment: str = "eq13") -> PlaneMatrices:
    """M, C, K and F of a pendulation plane (R4 eq. 13, i = 1 or 2).

    Parameters
    ----------
    plane : int
        1 or 2.
    m_translation : float
        ``m0* + σ0``, the mass translating with the balloon, slug.
    r : array_like, shape (3,)
        Link lengths r1, r2, r3, ft.
    sigma : array_like, shape (3,)
        σ1, σ2, σ3: the mass at and below ``m_k``, slug.
    i_balloon : float
        Balloon pendulation inertia, real plus apparent, slug·ft².
    i_platform : float
        Platform pendulation inertia, slug·ft².
    eps3 : float
        Centre of buoyancy below the balloon centre of mass, ft.
    sigma0 : float
        σ0, the whole train's mass, slug.
    g : float
        Gravity, ft/s².
    C0 : float
        Translational damping of the balloon along the plane's axis, lb·s/ft.
    rho_V : float
        ``ρ_a V_b``, the displaced air mass, slug.
    m0_star : float
        Apparent mass of the balloon, slug.
    gust_moment : {"eq13", "consistent"}
        Sign of the dynamic-buoyancy moment (see :data:`GUST_MOMENTS`).

    Returns
    -------
    PlaneMatrices
    """
    if check_plane(plane) == 3:
        raise ValueError("pendulation_matrices is for planes 1 and 2; got 3")
    check_gust_moment(gust_moment)
    s = (-1.0) ** plane
    r = np.asarray(r, dtype=float)
    sig = np.asarray(sigma, dtype=float)
    M = np.empty((4, 4))
    M[0, 0] = m_translation
    M[0, 1:] = M[1:, 0] = s * r * sig
    # kinetic energy of the chain: m_k moves with Σ_{j≤k} r_j θ_j, so the (j, l) entry
    # is r_j r_l σ_max(j, l)
    jj, ll = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    M[1:, 1:] = np.outer(r, r) * sig[np.maximum(jj, ll)]
    M[1, 1] += i_balloon
    M[3, 3] += i_platform
    K = np.diag([0.0, (r[0] * sig[0] - eps3 * sigma0) * g, r[1] * sig[1] * g,
                 r[2] * sig[2] * g])
    C = np.diag([C0, 0.0, 0.0, 0.0])
    F = np.zeros((4, len(GUST_INPUTS)))
    w, wd = plane - 1, 3 + plane - 1
    F[0, w] = C0
    F[0, wd] = rho_V + m0_star
    moment_sign = -s if gust_moment == "eq13" else s
    F[1, wd] = moment_sign * rho_V * eps3
    return PlaneMatrices(plane, M, C, K, F, COORDINATES[plane])


def spin_bounce_matrices(*, m_translation: float, i_balloon: float, I33_2: float,
                         I33_3: float, k2: float, k3: float, c1: float, c2: float, c3: float,
                         K0: float, C3_0: float, rho_V: float, m0_star: float, eps1: float,
                         eps2: float) -> PlaneMatrices:
    """M, C, K and F of the bounce-and-spin problem (R4 eq. 13, i = 3).

    Parameters
    ----------
    m_translation : float
        ``m0* + σ0``, slug.
    i_balloon : float
        Balloon spin inertia, real plus apparent (I33(1) + I33*), slug·ft².
    I33_2, I33_3 : float
        Torsional inertia of the suspension link and of the platform, slug·ft².
    k2, k3 : float
        Torsional stiffness of the suspension and platform connectors, lb·ft/rad.
    c1, c2, c3 : float
        Torsional damping of the balloon and of the two connectors, lb·ft·s/rad.
    K0 : float
        Buoyancy spring, lb/ft.
    C3_0 : float
        Vertical translational damping of the balloon, lb·s/ft.
    rho_V : float
        ``ρ_a V_b``, slug.
    m0_star : float
        Apparent mass of the balloon, slug.
    eps1, eps2 : float
        Horizontal offsets of the centre of buoyancy, ft.

    Returns
    -------
    PlaneMatrices
    """
    M = np.diag([m_translation, i_balloon, I33_2, I33_3]).astype(float)
    K = np.array([[K0, 0, 0, 0], [0, k2, -k2, 0], [0, -k2, k2 + k3, -k3],
                  [0, 0, -k3, k3]], dtype=float)
    C = np.array([[C3_0, 0, 0, 0], [0, c1 + c2, -c2, 0], [0, -c2, c2 + c3, -c3],
                  [0, 0, -c3, c3]], dtype=float)
    F = np.zeros((4, len(GUST_INPUTS)))
    F[0, 2] = C3_0
    F[0, 5] = rho_V + m0_star
    F[1, 4] = rho_V * eps1
    F[1, 3] = -rho_V * eps2
    return PlaneMatrices(3, M, C, K, F, COORDINATES[3])


def split_massless(mats: PlaneMatrices) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the coordinates with and without inertia.

    Parameters
    ----------
    mats : PlaneMatrices
        The plane.

    Returns
    -------
    a : ndarray of int
        Coordinates with inertia.
    b : ndarray of int
        Coordinates with zero inertia (must not be inertially coupled to the others).
    """
    diag = np.diag(mats.M)
    scale = np.max(np.abs(mats.M))
    massless = np.isclose(diag, 0.0, rtol=0.0, atol=1e-14 * scale)
    if massless.any():
        off = mats.M[np.ix_(massless, ~massless)]
        if np.any(off != 0.0):
            raise ValueError(f"plane {mats.plane}: a zero-inertia coordinate is inertially "
                             "coupled")
    return np.flatnonzero(~massless), np.flatnonzero(massless)


def condense_massless(mats: PlaneMatrices, a: np.ndarray, b: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Static condensation of the zero-inertia coordinates ``b`` onto ``a``.

    Parameters
    ----------
    mats : PlaneMatrices
        The plane.
    a, b : ndarray of int
        Coordinates with and without inertia (:func:`split_massless`).

    Returns
    -------
    K_condensed : ndarray, shape (len(a), len(a))
        Stiffness on the retained coordinates (symmetric).
    T : ndarray, shape (len(b), len(a))
        ``q_b = T q_a``.
    """
    K = mats.K
    if b.size == 0:
        return K, np.zeros((0, a.size))
    Kbb = K[np.ix_(b, b)]
    if np.linalg.matrix_rank(Kbb) < b.size:
        names = [mats.coordinates[k] for k in b]
        raise ValueError(
            f"plane {mats.plane}: coordinates {names} have zero inertia and no stiffness; "
            "give them inertia or connect them with k2 + k3 > 0")
    T = -np.linalg.solve(Kbb, K[np.ix_(b, a)])
    Kc = K[np.ix_(a, a)] + K[np.ix_(a, b)] @ T
    return 0.5 * (Kc + Kc.T), T


def chain_positions(plane: int, q, r) -> pd.DataFrame:
    """Positions of the balloon centre, the joints and the platform for coordinates ``q``.

    Parameters
    ----------
    plane : int
        1 or 2.
    q : array_like, shape (4,)
        Coordinates (ft, rad), e.g. a mode shape times a scale.
    r : array_like, shape (3,)
        Link lengths r1, r2, r3, ft.

    Returns
    -------
    pandas.DataFrame
        Index ``m0, m1, m2, m3``; columns ``x_ft`` (horizontal, along the plane's
        axis) and ``z_ft`` (height above the balloon centre in equilibrium).
    """
    if check_plane(plane) == 3:
        raise ValueError("chain_positions is for the pendulation planes 1 and 2; got 3")
    q = check_array(q, "q")
    if q.shape != (4,):
        raise ValueError(f"q must have 4 components; got shape {q.shape}")
    r = np.asarray(r, dtype=float)
    s = (-1.0) ** plane
    x = q[0] + s * np.concatenate([[0.0], np.cumsum(r * q[1:])])
    z = -np.concatenate([[0.0], np.cumsum(r)])
    return pd.DataFrame({"x_ft": x, "z_ft": z}, index=["m0", "m1", "m2", "m3"])
