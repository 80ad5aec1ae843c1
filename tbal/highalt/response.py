"""Time response of one plane: the state equations (R4 eq. 15) and their propagation.

:func:`state_matrices` puts eq. 13 in first-order form, eliminating zero-inertia
coordinates exactly (static condensation when undamped, first-order states when
damped).  :func:`simulate` propagates it from an initial state under a gust pulse,
either exactly (:func:`propagate_exact`: the gust is affine between its corners, so
a matrix exponential of the augmented equations advances the state without error)
or with ``solve_ivp`` (:func:`propagate_ivp`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import pandas as pd
import scipy.linalg
from scipy.integrate import solve_ivp

from ..validation import check_array, check_positive
from .gusts import GustPulse
from .matrices import GUST_INPUTS, PlaneMatrices, condense_massless, split_massless

__all__ = ["METHODS", "MAX_POINTS", "Response", "StateMatrices", "state_matrices",
           "check_work", "mechanical_energy", "propagate_exact", "propagate_ivp", "simulate"]

#: time-propagation methods of :meth:`LinkedBalloonSystem.gust_response`.
METHODS: tuple[str, ...] = ("exact", "ivp")
#: default cap on the time points (output times plus gust corners) of one response.
MAX_POINTS: int = 200_000


@dataclass(frozen=True)
class Response:
    """Time histories of one plane's coordinates.

    Parameters
    ----------
    plane : int
        The plane.
    t : ndarray
        Times, s.
    q : ndarray, shape (4, n)
        Coordinates (ft, rad).
    qdot : ndarray, shape (4, n)
        Their rates (ft/s, rad/s).
    w, wdot : ndarray
        Gust velocity (ft/s) and acceleration (ft/s²) along the plane's axis.
    coordinates : tuple of str
        Row names of ``q``.
    """

    plane: int
    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    w: np.ndarray
    wdot: np.ndarray
    coordinates: tuple[str, ...]

    def to_frame(self) -> pd.DataFrame:
        """All histories as columns, indexed by time.

        Returns
        -------
        pandas.DataFrame
            Index ``t_s``; columns the coordinates, ``<coordinate>_dot``, ``w``, ``w_dot``.
        """
        data = {name: self.q[k] for k, name in enumerate(self.coordinates)}
        data.update({f"{name}_dot": self.qdot[k] for k, name in enumerate(self.coordinates)})
        data["w"] = self.w
        data["w_dot"] = self.wdot
        return pd.DataFrame(data, index=pd.Index(self.t, name="t_s"))


@dataclass(frozen=True)
class StateMatrices:
    """First-order form ``ẋ = A x + B u``, ``[q, q̇] = C x + D u`` of one plane.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        State matrix, 1/s and 1/s².
    B : ndarray, shape (n, 6)
        Input matrix on the gust signals :data:`GUST_INPUTS`.
    C : ndarray, shape (8, n)
        Output matrix: the four coordinates then their rates.
    D : ndarray, shape (8, 6)
        Feed-through (non-zero only for damped zero-inertia coordinates).
    S : ndarray, shape (n, 8)
        Selects the state from ``[q, q̇]`` (initial conditions).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    S: np.ndarray


def state_matrices(mats: PlaneMatrices) -> StateMatrices:
    """State-variable form of eq. 13 (R4 eq. 15), zero-inertia coordinates eliminated.

    Parameters
    ----------
    mats : PlaneMatrices
        The plane's matrices.

    Returns
    -------
    StateMatrices
    """
    a, b = split_massless(mats)
    M, C, K, F = mats
    plane = mats.plane
    na, nb = a.size, b.size
    nin = F.shape[1]
    if nb == 0:
        Minv = np.linalg.inv(M)
        A = np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ K, -Minv @ C]])
        B = np.vstack([np.zeros((4, nin)), Minv @ F])
        return StateMatrices(A, B, np.eye(8), np.zeros((8, nin)), np.eye(8))
    Cbb = C[np.ix_(b, b)]
    Cab, Cba = C[np.ix_(a, b)], C[np.ix_(b, a)]
    Maa_inv = np.linalg.inv(M[np.ix_(a, a)])
    Kaa, Kab, Kba, Kbb = (K[np.ix_(a, a)], K[np.ix_(a, b)], K[np.ix_(b, a)],
                          K[np.ix_(b, b)])
    Fa, Fb = F[a], F[b]
    Caa = C[np.ix_(a, a)]
    if not np.any(Cbb) and not np.any(Cab) and not np.any(Cba):
        # static condensation: q_b = T q_a + Kbb⁻¹ Fb u
        if np.any(Fb):
            raise ValueError(f"plane {plane}: gust force acts on a zero-inertia coordinate")
        _, T = condense_massless(mats, a, b)
        Kc = Kaa + Kab @ T
        A = np.block([[np.zeros((na, na)), np.eye(na)],
                      [-Maa_inv @ Kc, -Maa_inv @ Caa]])
        B = np.vstack([np.zeros((na, nin)), Maa_inv @ Fa])
        Cq = np.zeros((4, 2 * na))
        Cv = np.zeros((4, 2 * na))
        Cq[a, :na] = np.eye(na)
        Cq[b, :na] = T
        Cv[a, na:] = np.eye(na)
        Cv[b, na:] = T
        S = np.zeros((2 * na, 8))
        S[:na, a] = np.eye(na)
        S[na:, 4 + a] = np.eye(na)
        return StateMatrices(A, B, np.vstack([Cq, Cv]), np.zeros((8, nin)), S)
    if np.linalg.matrix_rank(Cbb) < nb:
        raise ValueError(
            f"plane {plane}: zero-inertia coordinates must be either all undamped or "
            "each damped (nonsingular damping block)")
    # first-order states q_b: Cbb q̇_b = Fb u − Cba v − Kba q_a − Kbb q_b
    Cbb_inv = np.linalg.inv(Cbb)
    qb_dot = np.hstack([-Cbb_inv @ Kba, -Cbb_inv @ Kbb, -Cbb_inv @ Cba])  # on [q_a, q_b, v]
    qb_dot_u = Cbb_inv @ Fb
    v_dot = -Maa_inv @ (np.hstack([Kaa, Kab, Caa]) + Cab @ qb_dot)
    v_dot_u = Maa_inv @ (Fa - Cab @ qb_dot_u)
    n = 2 * na + nb
    A = np.vstack([np.hstack([np.zeros((na, na + nb)), np.eye(na)]), qb_dot, v_dot])
    B = np.vstack([np.zeros((na, nin)), qb_dot_u, v_dot_u])
    Cout = np.zeros((8, n))
    Dout = np.zeros((8, nin))
    Cout[a, :na] = np.eye(na)
    Cout[b, na:na + nb] = np.eye(nb)
    Cout[4 + a, na + nb:] = np.eye(na)
    Cout[4 + b] = qb_dot
    Dout[4 + b] = qb_dot_u
    S = np.zeros((n, 8))
    S[:na, a] = np.eye(na)
    S[na:na + nb, b] = np.eye(nb)
    S[na + nb:, 4 + a] = np.eye(na)
    return StateMatrices(A, B, Cout, Dout, S)


def mechanical_energy(mats: PlaneMatrices, q, qdot) -> np.ndarray:
    """Kinetic plus potential energy ``½ q̇ᵀ M q̇ + ½ qᵀ K q`` of one plane, ft·lb.

    The energy of R4's eq. 5 and eq. 6 for small motion (the quadratic forms whose
    Lagrange equations are eq. 13): constant in a free undamped response, falling
    at the rate ``q̇ᵀ C q̇`` when the plane is damped.

    Parameters
    ----------
    mats : PlaneMatrices
        The plane's matrices.
    q : array_like, shape (4,) or (4, n)
        Coordinates, ft and rad.
    qdot : array_like, shape of ``q``
        Rates, ft/s and rad/s.

    Returns
    -------
    ndarray, shape (n,) or ()
        Energy, ft·lb.
    """
    q = check_array(q, "q")
    qdot = check_array(qdot, "qdot")
    if q.shape[:1] != (4,) or q.shape != qdot.shape:
        raise ValueError(f"q and qdot must both have shape (4,) or (4, n); got {q.shape} and "
                         f"{qdot.shape}")
    kinetic = 0.5 * np.einsum("i...,ij,j...->...", qdot, mats.M, qdot)
    potential = 0.5 * np.einsum("i...,ij,j...->...", q, mats.K, q)
    return kinetic + potential


def check_work(t_end: float, n_points: int, gust: GustPulse | None,
               max_points: int = MAX_POINTS) -> int:
    """Validate a run's size before anything is allocated; return the number of output times.

    The work of a response grows with its output times and with the gust corners
    (four per pulse) that the propagation steps through.

    Parameters
    ----------
    t_end : float
        Duration, s (> 0).
    n_points : int
        Number of output times (≥ 2).
    gust : GustPulse or None
        The gust (its period sets the number of corners).
    max_points : int
        Cap on output times plus gust corners (default :data:`MAX_POINTS`).

    Returns
    -------
    int
        ``n_points`` as an int.

    Raises
    ------
    ValueError
        For bad input, or a run beyond the cap (the message says how to raise it).
    """
    t_end = float(check_positive(t_end, "t_end", "s"))
    try:
        whole = int(n_points) == n_points and int(n_points) >= 2
    except (TypeError, ValueError):
        whole = False
    if not whole:
        raise ValueError(f"n_points must be an integer of at least 2; got {n_points!r}")
    cap = float(check_positive(max_points, "max_points"))
    corners = 0.0 if gust is None else 4.0 * (np.ceil(max(t_end - gust.tdelay, 0.0)
                                                      / gust.trepeat) + 1.0)
    need = float(n_points) + corners
    if need > cap:
        raise ValueError(
            f"n_points = {int(n_points):,} output times and {corners:,.0f} gust corners over "
            f"t_end = {t_end:g} s make {need:,.0f} time points; the cap is max_points = "
            f"{cap:,.0f} (pass max_points={int(np.ceil(need))} to go past it deliberately)")
    return int(n_points)


def propagate_exact(A: np.ndarray, B: np.ndarray, x0: np.ndarray, t_eval: np.ndarray,
                    corners: np.ndarray, gust: GustPulse | None, axis: int) -> np.ndarray:
    """States at ``t_eval`` for a gust that is affine between ``corners`` (exact).

    The state is augmented with the gust inputs ``u`` and their rates ``s``
    (constant between corners): ``d/dt [x, u, s] = [[A, B, 0], [0, 0, I], [0, 0, 0]]
    [x, u, s]``, whose matrix exponential advances all three exactly.

    Parameters
    ----------
    A, B : ndarray
        State and input matrices (:func:`state_matrices`), inputs :data:`GUST_INPUTS`.
    x0 : ndarray
        Initial state.
    t_eval : ndarray
        Output times, s (increasing, from the initial time).
    corners : ndarray
        Times where the gust rate jumps, s.
    gust : GustPulse or None
        The gust along ``axis`` (None: unforced).
    axis : int
        Gust component 0, 1 or 2 (x1, x2, x3).

    Returns
    -------
    ndarray, shape (n, len(t_eval))
        States at ``t_eval``.
    """
    n, m = B.shape
    aug = np.zeros((n + 2 * m, n + 2 * m))
    aug[:n, :n] = A
    aug[:n, n:n + m] = B
    aug[n:n + m, n + m:] = np.eye(m)
    times = np.union1d(t_eval, corners)
    steps = np.diff(times)
    w = np.zeros((m // 2, times.size))           # gust velocity at the step starts
    w_rate = np.zeros((m // 2, steps.size))      # gust rate over each step (constant)
    if gust is not None:
        w[axis] = gust.velocity(times)
        w_rate[axis] = gust.rate(times[:-1] + 0.5 * steps)
    u_all = np.vstack([w[:, :-1], w_rate])                       # (m, steps)
    s_all = np.vstack([w_rate, np.zeros_like(w_rate)])           # (m, steps)
    keys = np.round(steps, 12)
    transition = np.empty((steps.size, n, n))
    forcing = np.empty((n, steps.size))
    for key in np.unique(keys):
        sel = keys == key
        phi = scipy.linalg.expm(aug * steps[sel][0])
        transition[sel] = phi[:n, :n]
        forcing[:, sel] = phi[:n, n:n + m] @ u_all[:, sel] + phi[:n, n + m:] @ s_all[:, sel]
    xs = np.empty((n, times.size))
    xs[:, 0] = x = x0
    for k in range(steps.size):
        x = transition[k] @ x + forcing[:, k]
        xs[:, k + 1] = x
    return xs[:, np.searchsorted(times, t_eval)]


def propagate_ivp(A: np.ndarray, B: np.ndarray, x0: np.ndarray, t_eval: np.ndarray,
                  corners: np.ndarray, inputs: Callable[[float], np.ndarray]) -> np.ndarray:
    """States at ``t_eval`` by ``solve_ivp`` (DOP853), restarted at every corner.

    Parameters
    ----------
    A, B : ndarray
        State and input matrices (:func:`state_matrices`).
    x0 : ndarray
        Initial state.
    t_eval : ndarray
        Output times, s.
    corners : ndarray
        Times where the gust rate jumps, s.
    inputs : callable
        ``inputs(t)`` returns the six gust signals :data:`GUST_INPUTS` at time ``t``, s.

    Returns
    -------
    ndarray, shape (n, len(t_eval))
        States at ``t_eval``.
    """
    edges = [float(t_eval[0]), *corners, float(t_eval[-1])]
    xs = np.zeros((A.shape[0], t_eval.size))
    xs[:, 0] = x = x0
    for lo, hi in zip(edges[:-1], edges[1:]):
        # on a segment the gust is affine in t (its rate constant): take both from
        # the segment's interior so the corners never blur
        mid = 0.5 * (lo + hi)
        u_mid = inputs(mid)
        slope = np.concatenate([u_mid[3:], np.zeros(3)])
        b0, b1 = B @ u_mid, B @ slope
        sel = np.flatnonzero((t_eval > lo) & (t_eval < hi))
        sol = solve_ivp(lambda t, z: A @ z + b0 + b1 * (t - mid), (lo, hi), x, method="DOP853",
                        t_eval=np.append(t_eval[sel], hi), rtol=1e-10, atol=1e-14)
        if not sol.success:
            raise RuntimeError(f"integration failed on [{lo}, {hi}] s: {sol.message}")
        xs[:, sel] = sol.y[:, :-1]
        x = sol.y[:, -1]
        xs[:, t_eval == hi] = x[:, None]
    return xs


def simulate(mats: PlaneMatrices, t_end: float, n_points: int = 2001,
             gust: GustPulse | None = None, q0=None, qdot0=None,
             method: str = "exact", max_points: int = MAX_POINTS) -> Response:
    """Response of one plane from an initial state to a gust along the plane's axis.

    The pulse acts along x_1 for plane 1, x_2 for plane 2 and x_3 for plane 3.

    Parameters
    ----------
    mats : PlaneMatrices
        The plane's matrices (with the gust-moment convention already chosen).
    t_end : float
        Duration, s (> 0).
    n_points : int
        Number of output times (uniform from 0 to ``t_end``, ≥ 2).
    gust : GustPulse, optional
        The gust, ft/s (None: free response).
    q0, qdot0 : array_like, shape (4,), optional
        Initial coordinates (ft, rad) and rates (ft/s, rad/s); zero by default.
        Entries of condensed zero-inertia coordinates are not used.
    method : {"exact", "ivp"}
        :func:`propagate_exact` or :func:`propagate_ivp`.
    max_points : int
        Cap on output times plus gust corners, checked before anything is allocated
        (default :data:`MAX_POINTS`); raise it to go past the cap deliberately.

    Returns
    -------
    Response
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}; got {method!r}")
    n_points = check_work(t_end, n_points, gust, max_points)
    t_end = float(t_end)
    sm = state_matrices(mats)
    axis = mats.plane - 1

    def inputs(t):
        u = np.zeros(len(GUST_INPUTS))
        if gust is not None:
            u[axis] = gust.velocity(t)
            u[3 + axis] = gust.rate(t)
        return u

    # initial state: the retained coordinates and rates (condensed ones follow)
    y0 = np.concatenate([np.zeros(4) if q0 is None else np.asarray(q0, float),
                         np.zeros(4) if qdot0 is None else np.asarray(qdot0, float)])
    x0 = sm.S @ y0
    t_eval = np.linspace(0.0, t_end, int(n_points))
    corners = gust.breakpoints(t_end) if gust is not None else np.zeros(0)
    if method == "exact":
        xs = propagate_exact(sm.A, sm.B, x0, t_eval, corners, gust, axis)
    else:
        xs = propagate_ivp(sm.A, sm.B, x0, t_eval, corners, inputs)
    U = np.zeros((len(GUST_INPUTS), t_eval.size))
    if gust is not None:
        U[axis] = gust.velocity(t_eval)
        U[3 + axis] = gust.rate(t_eval)
    Y = sm.C @ xs + sm.D @ U
    return Response(mats.plane, t_eval, Y[:4], Y[4:], U[axis], U[3 + axis], mats.coordinates)
