"""Nonlinear 3-D equations of motion of a balloon on an N-link tether (R3).

Generalized coordinates, all in radians (``n = 2N + 3``)::

    q = (γ_1 .. γ_N,  σ_1 .. σ_N,  θ, ψ, φ)

* γ_r — elevation of link r in the X–Z plane (link 1 at the anchor, link N at C);
* σ_r — lateral angle of link r out of the X–Z plane, positive toward +Y (to the
  right of a balloon facing the wind); R3's link "yaw", so that a small σ_r moves
  the link's top l_r σ_r sideways;
* θ, ψ, φ — balloon pitch (nose up), yaw (nose right) and roll (right side down),
  3-2-1 Euler angles of the body frame (x nose, y right, z down) relative to a
  frame whose x points into the wind.

World axes: X downwind, Y right, Z up, origin at the anchor.  Link r points
along ``e_r = (cos γ cos σ, sin σ, sin γ cos σ)``; its top node is
``Σ_{s≤r} l_s e_s``; the confluence point C is node N.

The model (a Lagrangian formulation with generalized forces from virtual work):

* kinetic energy of uniform rigid links (own rotational inertia included), the
  payload as a point mass at C, the balloon's translational mass along body x
  and z (physical + additional mass) at the pitch dynamic centre and along y at
  the yaw dynamic centre, and its apparent rotational inertia about those
  centres (R3's MAS/MAV, IYB, IZB, IXB, IXZB);
* gravity on links, payload and balloon (weight at G), buoyancy at B;
* normal drag on every link, at the link midpoint (R3) or integrated along the
  link with Gauss–Legendre quadrature, wind and density from the profile there;
* balloon aerodynamics from the air velocity relative to body points chosen by
  ``airspeed_point`` (dynamic pressure; R3: G), ``angle_of_attack_point``
  (R3: the confluence point C) and ``sideslip_point`` (R3: G); forces and
  moments at the hull's centre of volume A with Table IV/V coefficients, rate
  derivatives per unit ω·c/V;
* as in R3's simulation, inertia terms with products of velocities are
  neglected: ``M(q) q̈ = Q(q, q̇, t)``.

Everything is vectorized over a leading batch dimension.  The public functions
evaluate a compiled form of the same equations (:class:`CompiledSystem`: the
per-system constants prepared once and cached on the frozen system, the
Jacobians written through constant link masks); the direct term-by-term
evaluation is kept as :func:`_reference_accelerations` and
:func:`_reference_forces`, against which the tests check the fast path.
"""

from __future__ import annotations

import math
from bisect import bisect_left
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Callable

import numpy as np
from scipy.linalg import lapack

from . import atmosphere
from .units import DEG, G0_FPS2
from .validation import check_array

if TYPE_CHECKING:  # pragma: no cover
    from .tethered_inputs import TetheredBalloon

__all__ = [
    "coordinate_names",
    "index",
    "mass_matrix",
    "generalized_forces",
    "generalized_accelerations",
    "state_derivative",
    "point_positions",
]

_GAUSS = {k: (0.5 * (np.polynomial.legendre.leggauss(k)[0] + 1.0),
              0.5 * np.polynomial.legendre.leggauss(k)[1]) for k in range(1, 6)}
_R0 = np.diag([-1.0, 1.0, -1.0])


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


@lru_cache(maxsize=256)
def _body(p: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """(aft, below) ft from C → body coordinates (x forward, y right, z down) and [ρ]×."""
    rho = np.array([-p[0], 0.0, p[1]])
    rho.setflags(write=False)
    cross = _cross_matrix(rho)
    cross.setflags(write=False)
    return rho, cross


def _body_point(p: tuple[float, float]) -> np.ndarray:
    """(aft, below) ft from C → body coordinates (x forward, y right, z down)."""
    return _body(p)[0]


def _cross_matrix(v: np.ndarray) -> np.ndarray:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


@lru_cache(maxsize=64)
def _tables_for(alpha_deg: tuple, cl: tuple, cd: tuple, cm: tuple, beta_deg: tuple, cy: tuple,
                cn: tuple, cr: tuple) -> tuple:
    def prep(x, *ys):
        xa = np.asarray(x)
        ya = np.array(ys)
        slope = np.diff(ya, axis=1) / np.diff(xa)
        return xa, ya, slope
    return prep(alpha_deg, cl, cd, cm), prep(beta_deg, cy, cn, cr)


def _tables(system: "TetheredBalloon") -> tuple:
    """Stacked coefficient tables of a system: (grid, values (3, K), slopes (3, K-1)) twice."""
    return _tables_for(system.alpha_deg, system.cl, system.cd, system.cm, system.beta_deg,
                       system.cy, system.cn, system.cl_roll)


def _interp_tables(x: np.ndarray, xp: np.ndarray, fp: np.ndarray, slope: np.ndarray
                   ) -> np.ndarray:
    """Three tables at once, linear with linear extrapolation: shape (3, B)."""
    i = np.clip(np.searchsorted(xp, x) - 1, 0, xp.size - 2)
    return fp[:, i] + slope[:, i] * (x - xp[i])


def _interp(x: np.ndarray, xp: tuple[float, ...], fp: tuple[float, ...]) -> np.ndarray:
    """Linear interpolation, extrapolated linearly from the end intervals."""
    y = np.interp(x, xp, fp)
    lo = (fp[1] - fp[0]) / (xp[1] - xp[0]) * np.minimum(x - xp[0], 0.0)
    hi = (fp[-1] - fp[-2]) / (xp[-1] - xp[-2]) * np.maximum(x - xp[-1], 0.0)
    return y + lo + hi


class _Kin:
    """Kinematics of a batch of configurations (internal)."""

    def __init__(self, system: "TetheredBalloon", q: np.ndarray):
        n_l = system.n_links
        n = 2 * n_l + 3
        b = q.shape[0]
        lengths = system.link_lengths_ft
        gam = q[:, :n_l]
        sig = q[:, n_l:2 * n_l]
        th, ps, ph = q[:, 2 * n_l], q[:, 2 * n_l + 1], q[:, 2 * n_l + 2]
        cg, sg, cs, ss = np.cos(gam), np.sin(gam), np.cos(sig), np.sin(sig)
        e = np.empty((b, n_l, 3))
        e[..., 0] = cg * cs
        e[..., 1] = ss
        e[..., 2] = sg * cs
        self.e = e                                                            # (B, N, 3)
        nodes = np.zeros((b, n_l + 1, 3))
        np.cumsum(e * lengths[None, :, None], axis=1, out=nodes[:, 1:])
        self.nodes = nodes
        jn = np.zeros((b, n_l + 1, 3, n))
        lg = lengths[None, :]
        for r in range(n_l):
            jn[:, r + 1:, 0, r] = (-sg[:, r] * cs[:, r] * lg[:, r])[:, None]
            jn[:, r + 1:, 2, r] = (cg[:, r] * cs[:, r] * lg[:, r])[:, None]
            jn[:, r + 1:, 0, n_l + r] = (-cg[:, r] * ss[:, r] * lg[:, r])[:, None]
            jn[:, r + 1:, 1, n_l + r] = (cs[:, r] * lg[:, r])[:, None]
            jn[:, r + 1:, 2, n_l + r] = (-sg[:, r] * ss[:, r] * lg[:, r])[:, None]
        self.j_nodes = jn                                                     # (B, N+1, 3, n)
        ct, st, cps, sps, cph, sph = (np.cos(th), np.sin(th), np.cos(ps), np.sin(ps),
                                      np.cos(ph), np.sin(ph))
        # body → world: R0 Rz(ψ) Ry(θ) Rx(φ), written out
        rot = np.empty((b, 3, 3))
        rot[:, 0, 0] = -(cps * ct)
        rot[:, 0, 1] = -(cps * st * sph - sps * cph)
        rot[:, 0, 2] = -(cps * st * cph + sps * sph)
        rot[:, 1, 0] = sps * ct
        rot[:, 1, 1] = sps * st * sph + cps * cph
        rot[:, 1, 2] = sps * st * cph - cps * sph
        rot[:, 2, 0] = st
        rot[:, 2, 1] = -(ct * sph)
        rot[:, 2, 2] = -(ct * cph)
        self.rot = rot
        ew = np.zeros((b, 3, n))                                              # ω_b = E (θ̇, ψ̇, φ̇)
        i0 = 2 * n_l
        ew[:, 0, i0 + 1] = -st
        ew[:, 0, i0 + 2] = 1.0
        ew[:, 1, i0] = cph
        ew[:, 1, i0 + 1] = ct * sph
        ew[:, 2, i0] = -sph
        ew[:, 2, i0 + 1] = ct * cph
        self.e_omega = ew                                                     # (B, 3, n)
        self.n = n
        self.theta = th

    def point(self, rho: np.ndarray, cross: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """World position (B, 3) and Jacobian (B, 3, n) of a body point ρ (body frame)."""
        pos = self.nodes[:, -1] + self.rot @ rho
        i0 = self.n - 3
        jac = self.j_nodes[:, -1].copy()
        cx = _cross_matrix(rho) if cross is None else cross
        jac[:, :, i0:] -= self.rot @ (cx @ self.e_omega[:, :, i0:])
        return pos, jac

    def at(self, p: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`point` for an (aft, below) pair, ft from C."""
        return self.point(*_body(p))


def _as_batch(x: np.ndarray, n: int, name: str) -> tuple[np.ndarray, tuple[int, ...]]:
    a = check_array(x, name)
    if a.shape[-1:] != (n,):
        raise ValueError(f"{name} must have last dimension {n} (2 * n_links + 3), got {a.shape}")
    return a.reshape(-1, n), a.shape


def mass_matrix(system: "TetheredBalloon", q: np.ndarray) -> np.ndarray:
    """Generalized mass matrix M(q) of the 3-D model.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q : ndarray
        Coordinates, rad, shape ``(2N+3,)`` or ``(..., 2N+3)``.

    Returns
    -------
    ndarray
        M, shape ``(..., 2N+3, 2N+3)``; units slug·ft² (angles in rad).
    """
    qb, shape = _as_batch_fast(q, system.n_coordinates, "q")
    c = _compiled(system)
    return _fast_mass(c, _FastKin(c, qb)).reshape(shape + (shape[-1],))


def _mass(system: "TetheredBalloon", k: _Kin) -> np.ndarray:
    n_l = system.n_links
    m_link = system.tether_weight_lb_per_ft * system.link_lengths_ft / G0_FPS2
    jn = k.j_nodes
    mm = np.zeros((jn.shape[0], k.n, k.n))
    ja, jb = jn[:, :-1], jn[:, 1:]
    ata = np.einsum("r,brin,brim->bnm", m_link / 3.0, ja, ja)
    btb = np.einsum("r,brin,brim->bnm", m_link / 3.0, jb, jb)
    atb = np.einsum("r,brin,brim->bnm", m_link / 6.0, ja, jb)
    mm += ata + btb + atb + np.swapaxes(atb, 1, 2)
    jc = jn[:, -1]
    mm += system.payload_slug * np.einsum("bin,bim->bnm", jc, jc)
    _, jp = k.at(system.dynamic_centre_pitch_ft)
    _, jy = k.at(system.dynamic_centre_yaw_ft)
    m = system.mass_slug
    for axis, mass, jac in ((0, m + system.added_mass_axial_slug, jp),
                            (2, m + system.added_mass_vertical_slug, jp),
                            (1, m + system.added_mass_lateral_slug, jy)):
        row = np.einsum("bi,bin->bn", k.rot[:, :, axis], jac)
        mm += mass * row[:, :, None] * row[:, None, :]
    ixz = system.inertia_xz_slugft2
    inertia = np.array([[system.inertia_roll_slugft2, 0.0, -ixz],
                        [0.0, system.inertia_pitch_slugft2, 0.0],
                        [-ixz, 0.0, system.inertia_yaw_slugft2]])
    i0 = k.n - 3
    ea = k.e_omega[:, :, i0:]
    mm[:, i0:, i0:] += np.swapaxes(ea, 1, 2) @ inertia @ ea
    return mm


_DENSITY_H = np.arange(-2000.0, 60001.0, 25.0)
_DENSITY = atmosphere.density(_DENSITY_H)


def _air(system: "TetheredBalloon", z_ft: np.ndarray, datum_ft: float) -> tuple[np.ndarray, np.ndarray]:
    """Wind speed (ft/s) and density (slug/ft³) at height z above the anchor.

    The wind is held at its end values outside the profile; the density is
    interpolated in a 25-ft table of the 1962 standard atmosphere (relative
    error below 1e-7).
    """
    h = datum_ft + z_ft
    w = system.wind
    return np.interp(h, w.altitudes_ft, w.speeds_fps), np.interp(h, _DENSITY_H, _DENSITY)


def _forces(system: "TetheredBalloon", k: _Kin, qd: np.ndarray, t: float,
            gust: Callable[[float], np.ndarray] | None,
            confluence_force: Callable[[float], np.ndarray] | None,
            datum_ft: float, loads: dict | None = None) -> np.ndarray:
    n_l = system.n_links
    b = qd.shape[0]
    lengths = system.link_lengths_ft
    g_vec = np.zeros(3) if gust is None else np.asarray(gust(t), float).reshape(3)
    jn = k.j_nodes
    v_nodes = np.einsum("bkin,bn->bki", jn, qd)
    qgen = np.zeros((b, k.n))
    # tether weight and normal drag
    w_link = system.tether_weight_lb_per_ft * lengths
    kd = 0.5 * system.tether_cd * system.tether_diameter_ft
    link_force = np.zeros((b, n_l, 3))
    link_force[:, :, 2] = -w_link[None, :]
    ja, jb = jn[:, :-1], jn[:, 1:]
    qgen -= np.einsum("r,brn->bn", 0.5 * w_link, ja[:, :, 2] + jb[:, :, 2])
    s_g, w_g = _GAUSS[system.tether_drag_points]
    na, nb = k.nodes[:, :-1, None, :], k.nodes[:, 1:, None, :]
    va, vb = v_nodes[:, :-1, None, :], v_nodes[:, 1:, None, :]
    sg = s_g[None, None, :, None]
    pos = (1 - sg) * na + sg * nb                                     # (B, N, G, 3)
    vel = (1 - sg) * va + sg * vb
    wind, rho = _air(system, pos[..., 2], datum_ft)
    u = g_vec - vel
    u[..., 0] += wind
    e = k.e[:, :, None, :]
    un = u - np.sum(u * e, axis=-1, keepdims=True) * e
    f = (kd * rho * np.linalg.norm(un, axis=-1) * w_g * lengths[:, None])[..., None] * un
    link_force += f.sum(axis=2)
    fa = np.einsum("g,brgi->bri", 1 - s_g, f)
    fb = np.einsum("g,brgi->bri", s_g, f)
    qgen += np.einsum("bri,brin->bn", fa, ja) + np.einsum("bri,brin->bn", fb, jb)
    jc = jn[:, -1]
    qgen += -system.payload_weight_lb * jc[:, 2]
    if confluence_force is not None:
        fc = np.asarray(confluence_force(t), float).reshape(3)
        qgen += np.einsum("i,bin->bn", fc, jc)
    # weight at G, buoyancy at B
    pos_g, jg = k.at(system.cg_ft)
    _, jb_ = k.at(system.buoyancy_centre_ft)
    qgen += -system.balloon_weight_lb * jg[:, 2] + system.gross_lift_lb * jb_[:, 2]
    # aerodynamics: relative air at the chosen points, loads at A
    _, ja_ = k.at(system.aero_centre_ft)
    _pt = {"cg": system.cg_ft, "aero_centre": system.aero_centre_ft,
           "dynamic_centre": system.dynamic_centre_pitch_ft, "confluence": (0.0, 0.0)}
    cache: dict = {}

    def _vrel(name: str) -> tuple[np.ndarray, np.ndarray]:
        """Body-axis velocity of a body point relative to the air, and density there."""
        if name not in cache:
            pos_f, jf = k.at(_pt[name])
            wind, rho_f = _air(system, pos_f[:, 2], datum_ft)
            u_air = g_vec[None] - (jf @ qd[:, :, None])[:, :, 0]
            u_air[:, 0] += wind
            cache[name] = ((np.swapaxes(k.rot, 1, 2) @ -u_air[:, :, None])[:, :, 0], rho_f)
        return cache[name]

    v_rel, rho = _vrel(system.airspeed_point)
    v_a, _ = _vrel(system.angle_of_attack_point)
    v_b, _ = _vrel(system.sideslip_point)
    speed = np.linalg.norm(v_rel, axis=1)
    safe = np.where(speed > 0, speed, 1.0)
    alpha = np.arctan2(v_a[:, 2], v_a[:, 0])
    speed_b = np.linalg.norm(v_b, axis=1)
    beta = np.arcsin(np.clip(v_b[:, 1] / np.where(speed_b > 0, speed_b, 1.0), -1.0, 1.0))
    qbar = 0.5 * rho * speed ** 2
    half_rho_v = 0.5 * rho * speed                                  # q̄/V for rate terms
    omega = (k.e_omega @ qd[:, :, None])[:, :, 0]                   # (p, q, r)
    c = system.ref_length_ft
    sref = system.ref_area_ft2
    scale = system.aero_damping_scale
    tab = _tables(system)
    cl, cd, cm = _interp_tables(alpha / DEG, *tab[0])
    cy, cn, cr = _interp_tables(beta / DEG, *tab[1])
    p_, q_, r_ = omega[:, 0], omega[:, 1], omega[:, 2]
    cdq = system.cd_q_factor * cl * system.cl_q
    qs = qbar * sref
    hs = half_rho_v * (sref * c * scale)
    lift = qs * cl + hs * system.cl_q * q_
    drag = qs * cd + hs * cdq * q_
    side = qs * cy + hs * (system.cy_r * r_ + system.cy_p * p_)
    mom = np.empty((b, 3))
    mom[:, 0] = qs * c * cr + hs * c * (system.cl_r * r_ + system.cl_p * p_)
    mom[:, 1] = qs * c * cm + hs * c * system.cm_q * q_
    mom[:, 2] = qs * c * cn + hs * c * (system.cn_r * r_ + system.cn_p * p_)
    ca, sa = np.cos(alpha), np.sin(alpha)
    f_body = np.empty((b, 3))
    if system.lateral_drag_follows_sideslip:
        d = -v_rel / safe[:, None]
        f_body[:, 0] = lift * sa + drag * d[:, 0]
        f_body[:, 1] = side + drag * d[:, 1]
        f_body[:, 2] = -lift * ca + drag * d[:, 2]
    else:
        f_body[:, 0] = lift * sa - drag * ca
        f_body[:, 1] = side
        f_body[:, 2] = -lift * ca - drag * sa
    if system.roll_side_force_arm == "r3":
        # R3's roll equation (only): side-force arm RKA·sin θ instead of the body arm RKA
        z_a = _body_point(system.aero_centre_ft)[2]
        qgen[:, 2 * n_l + 2] += side * z_a * (1.0 - np.sin(k.theta))
    f_world = (k.rot @ f_body[:, :, None])[:, :, 0]
    qgen += (f_world[:, None, :] @ ja_)[:, 0] + (mom[:, None, :] @ k.e_omega)[:, 0]
    if loads is not None:
        top = f_world.copy()
        top[:, 2] += system.gross_lift_lb - system.balloon_weight_lb - system.payload_weight_lb
        loads.update(link_force=link_force, top_force=top, aero_force=f_world,
                     alpha=alpha, beta=beta, qbar=qbar, speed=speed)
    return qgen



# ---------------------------------------------------------------- compiled fast path
@dataclass(frozen=True, eq=False)
class CompiledSystem:
    """Per-system constants of the equations of motion, prepared once (internal).

    Built by :func:`compile_system` from a :class:`~tbal.tethered_inputs.TetheredBalloon`
    and cached on it (``system._compiled``).  With ``D`` the (3, 2N) derivatives of the
    link directions times the link lengths, every node Jacobian is ``D`` masked by
    a constant 0/1 pattern, so the tether's and payload's mass matrix is
    ``(DᵀD) ∘ W`` with a constant ``W``, the node and quadrature-point velocities
    are ``(D q̇) Tᵀ`` with constant ``T``, and the link-coordinate forces are
    ``Σ_i D_i ∘ F_i``.  The balloon's part of the mass matrix is ``Xᵀ K X`` with X
    the body-axis rows of the dynamic-centre Jacobians and the angular-rate map.

    Attributes
    ----------
    n_links, n : int
        N and 2N + 3.
    lengths : ndarray
        Link lengths (N,), ft.
    w_link : ndarray
        Tether-and-payload mass weights (2N, 2N), slug.
    k_balloon : ndarray
        Balloon translational masses (body x, y, z) and apparent inertia, (6, 6).
    c_mix : ndarray
        Rows of [ρ]× of the pitch (x, z) and yaw (y) dynamic centres, (3, 3), ft.
    grav_link : ndarray
        Vertical load on the link coordinates per unit D_z (2N,), lb.
    c_gb : ndarray
        W_b [ρ_G]× − L [ρ_B]×, (3, 3), ft·lb.
    cross_aero : ndarray
        [ρ_A]×, (3, 3), ft.
    z_aero : float
        Body z of A (down), ft.
    t_gauss : ndarray
        Drag quadrature points' velocity weights (N G, 2N).
    p_gauss : ndarray
        Their height weights on l_r e_z,r (N, N G).
    drag_weight : ndarray
        ½ C_D d w_g l_r per quadrature point (N G,), ft².
    gauss_link : ndarray of int
        Link of each quadrature point (N G,).
    rho_points : ndarray
        Body coordinates (3, P) of the air-velocity points, ft.
    omega_cross : ndarray
        −[ρ_P]× stacked (3P, 3), ft: ω × ρ_P = (omega_cross ω)_P.
    i_air, i_aoa, i_side : int
        Which of the P points gives q̄, α and β.
    wind_h, wind_v : ndarray
        Wind table, ft MSL and ft/s.
    t_gauss_t : ndarray
        ``t_gauss`` transposed (contiguous).
    alpha_grid, alpha_rows, beta_grid, beta_rows : ndarray
        The tables as grids and interval rows (:func:`_table_rows`).
    points, points_aero, c_gb_lists, alpha_lists, beta_lists : tuple
        The same constants as Python floats for the one-state path: body
        coordinates of the air-velocity points and of A, ``c_gb`` and the tables
        (grid, values, slopes).
    ground_altitude_ft, ref_area_ft2, ref_length_ft, aero_damping_scale : float
        Copied from the system (ft, ft², ft, –).
    cl_q, cm_q, cd_q_factor, cy_r, cn_r, cl_r, cy_p, cn_p, cl_p : float
        Rate derivatives, copied from the system (1/rad).
    lateral_drag_follows_sideslip : bool
        Copied from the system.
    r3_roll_arm : bool
        Whether ``roll_side_force_arm`` is ``"r3"``.
    """

    n_links: int
    n: int
    lengths: np.ndarray
    w_link: np.ndarray
    k_balloon: np.ndarray
    c_mix: np.ndarray
    grav_link: np.ndarray
    c_gb: np.ndarray
    cross_aero: np.ndarray
    z_aero: float
    t_gauss: np.ndarray
    p_gauss: np.ndarray
    drag_weight: np.ndarray
    gauss_link: np.ndarray
    rho_points: np.ndarray
    omega_cross: np.ndarray
    i_air: int
    i_aoa: int
    i_side: int
    wind_h: np.ndarray
    wind_v: np.ndarray
    ground_altitude_ft: float
    ref_area_ft2: float
    ref_length_ft: float
    aero_damping_scale: float
    cl_q: float
    cm_q: float
    cd_q_factor: float
    cy_r: float
    cn_r: float
    cl_r: float
    cy_p: float
    cn_p: float
    cl_p: float
    lateral_drag_follows_sideslip: bool
    r3_roll_arm: bool
    t_gauss_t: np.ndarray
    alpha_grid: np.ndarray
    alpha_rows: np.ndarray
    beta_grid: np.ndarray
    beta_rows: np.ndarray
    points: tuple
    points_aero: tuple
    c_gb_lists: tuple
    alpha_lists: tuple
    beta_lists: tuple


def compile_system(system: "TetheredBalloon") -> CompiledSystem:
    """Prepare the per-system constants of the fast equations of motion (internal).

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    CompiledSystem
    """
    n_l = system.n_links
    lengths = system.link_lengths_ft
    link_of = np.concatenate([np.arange(n_l), np.arange(n_l)])          # link of each coord
    t = (np.arange(n_l + 1)[:, None] > link_of[None, :]).astype(float)  # (N+1, 2N)
    ta, tb = t[:-1], t[1:]
    m_link = system.tether_weight_lb_per_ft * lengths / G0_FPS2
    w = (np.einsum("r,rn,rm->nm", m_link / 3.0, ta, ta)
         + np.einsum("r,rn,rm->nm", m_link / 3.0, tb, tb)
         + np.einsum("r,rn,rm->nm", m_link / 6.0, ta, tb)
         + np.einsum("r,rn,rm->nm", m_link / 6.0, tb, ta)
         + system.payload_slug * np.outer(t[-1], t[-1]))
    m = system.mass_slug
    ixz = system.inertia_xz_slugft2
    k = np.zeros((6, 6))
    k[0, 0] = m + system.added_mass_axial_slug
    k[1, 1] = m + system.added_mass_lateral_slug
    k[2, 2] = m + system.added_mass_vertical_slug
    k[3:, 3:] = [[system.inertia_roll_slugft2, 0.0, -ixz], [0.0, system.inertia_pitch_slugft2, 0.0],
                 [-ixz, 0.0, system.inertia_yaw_slugft2]]
    cx_p = _body(system.dynamic_centre_pitch_ft)[1]
    cx_y = _body(system.dynamic_centre_yaw_ft)[1]
    c_mix = np.array([cx_p[0], cx_y[1], cx_p[2]])
    w_link = system.tether_weight_lb_per_ft * lengths
    grav = (system.gross_lift_lb - system.balloon_weight_lb - system.payload_weight_lb
            - np.einsum("r,rn->n", 0.5 * w_link, ta + tb))
    c_gb = system.balloon_weight_lb * _body(system.cg_ft)[1] - system.gross_lift_lb * _body(
        system.buoyancy_centre_ft)[1]
    s_g, w_g = _GAUSS[system.tether_drag_points]
    n_g = s_g.size
    gl = np.repeat(np.arange(n_l), n_g)                                 # link of each point
    sg = np.tile(s_g, n_l)
    t_gauss = (1.0 - sg)[:, None] * ta[gl] + sg[:, None] * tb[gl]      # (NG, 2N)
    r_ = np.arange(n_l)[:, None]
    p_gauss = (r_ < gl[None, :]) + sg[None, :] * (r_ == gl[None, :])   # (N, NG)
    kd = 0.5 * system.tether_cd * system.tether_diameter_ft
    drag_weight = kd * np.tile(w_g, n_l) * lengths[gl]
    pts = {"cg": system.cg_ft, "aero_centre": system.aero_centre_ft,
           "dynamic_centre": system.dynamic_centre_pitch_ft, "confluence": (0.0, 0.0)}
    names = list(dict.fromkeys((system.airspeed_point, system.angle_of_attack_point,
                                system.sideslip_point)))
    rho_points = np.array([_body(pts[nm])[0] for nm in names]).T      # (3, P)
    omega_cross = np.concatenate([-_body(pts[nm])[1] for nm in names])  # (3P, 3)
    tab = _tables(system)
    return CompiledSystem(
        n_links=n_l, n=2 * n_l + 3, lengths=lengths, w_link=w, k_balloon=k, c_mix=c_mix,
        grav_link=grav, c_gb=c_gb, cross_aero=_body(system.aero_centre_ft)[1].copy(),
        z_aero=float(_body(system.aero_centre_ft)[0][2]),
        t_gauss=t_gauss, p_gauss=p_gauss, drag_weight=drag_weight, gauss_link=gl,
        rho_points=rho_points, omega_cross=omega_cross,
        i_air=names.index(system.airspeed_point), i_aoa=names.index(system.angle_of_attack_point),
        i_side=names.index(system.sideslip_point),
        wind_h=np.asarray(system.wind.altitudes_ft, float),
        wind_v=np.asarray(system.wind.speeds_fps, float),
        ground_altitude_ft=float(system.ground_altitude_ft),
        ref_area_ft2=system.ref_area_ft2, ref_length_ft=system.ref_length_ft,
        aero_damping_scale=system.aero_damping_scale, cl_q=system.cl_q, cm_q=system.cm_q,
        cd_q_factor=system.cd_q_factor, cy_r=system.cy_r, cn_r=system.cn_r, cl_r=system.cl_r,
        cy_p=system.cy_p, cn_p=system.cn_p, cl_p=system.cl_p,
        lateral_drag_follows_sideslip=bool(system.lateral_drag_follows_sideslip),
        r3_roll_arm=system.roll_side_force_arm == "r3",
        t_gauss_t=np.ascontiguousarray(t_gauss.T),
        alpha_grid=tab[0][0], alpha_rows=_table_rows(*tab[0]),
        beta_grid=tab[1][0], beta_rows=_table_rows(*tab[1]),
        points=tuple(tuple(p) for p in rho_points.T.tolist()),
        points_aero=tuple(_body(system.aero_centre_ft)[0].tolist()),
        c_gb_lists=tuple(tuple(r) for r in c_gb.tolist()),
        alpha_lists=tuple(a.tolist() for a in tab[0]), beta_lists=tuple(a.tolist() for a in tab[1]))


def _compiled(system: "TetheredBalloon") -> CompiledSystem:
    """The system's compiled constants (cached on the frozen system)."""
    return system._compiled


class _FastKin:
    """Kinematics of a batch of configurations in the compiled layout (internal)."""

    __slots__ = ("d", "e", "rot", "eb", "ez_l")

    def __init__(self, c: CompiledSystem, q: np.ndarray):
        n_l = c.n_links
        b = q.shape[0]
        cq, sq = np.cos(q), np.sin(q)
        cg, sg = cq[:, :n_l], sq[:, :n_l]
        cs, ss = cq[:, n_l:2 * n_l], sq[:, n_l:2 * n_l]
        l = c.lengths
        csl, ssl = cs * l, ss * l
        d = np.empty((b, 3, 2 * n_l))                                  # link-direction derivatives
        d[:, 0, :n_l] = -sg * csl
        d[:, 1, :n_l] = 0.0
        d[:, 2, :n_l] = cg * csl
        d[:, 0, n_l:] = -cg * ssl
        d[:, 1, n_l:] = csl
        d[:, 2, n_l:] = -sg * ssl
        self.d = d
        e = np.empty((b, 3, n_l))                                      # link directions
        e[:, 0] = cg * cs
        e[:, 1] = ss
        e[:, 2] = sg * cs
        self.e = e
        self.ez_l = sg * csl                                           # l_r e_z,r (B, N)
        ct, cps, cph = cq[:, 2 * n_l], cq[:, 2 * n_l + 1], cq[:, 2 * n_l + 2]
        st, sps, sph = sq[:, 2 * n_l], sq[:, 2 * n_l + 1], sq[:, 2 * n_l + 2]
        a, a2, ctp, ctc = cps * st, sps * st, ct * sph, ct * cph
        rot = np.empty((b, 3, 3))                                      # body → world
        rot[:, 0, 0] = -(cps * ct)
        rot[:, 0, 1] = -(a * sph - sps * cph)
        rot[:, 0, 2] = -(a * cph + sps * sph)
        rot[:, 1, 0] = sps * ct
        rot[:, 1, 1] = a2 * sph + cps * cph
        rot[:, 1, 2] = a2 * cph - cps * sph
        rot[:, 2, 0] = st
        rot[:, 2, 1] = -ctp
        rot[:, 2, 2] = -ctc
        self.rot = rot
        eb = np.zeros((b, 3, 3))                                       # ω_b = E (θ̇, ψ̇, φ̇)
        eb[:, 0, 1] = -st
        eb[:, 0, 2] = 1.0
        eb[:, 1, 0] = cph
        eb[:, 1, 1] = ctp
        eb[:, 2, 0] = -sph
        eb[:, 2, 1] = ctc
        self.eb = eb


def _table_rows(xp: np.ndarray, fp: np.ndarray, slope: np.ndarray) -> np.ndarray:
    """Interval rows (K−1, 7) of three tables: values, slopes and the interval start."""
    return np.ascontiguousarray(np.column_stack([fp[:, :-1].T, slope.T, xp[:-1]]))


def _interp_rows(x: np.ndarray, grid: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """:func:`_interp_tables` from :func:`_table_rows` (same values): shape (3, B)."""
    r = rows.take(np.minimum(np.maximum(grid.searchsorted(x) - 1, 0), grid.size - 2), axis=0)
    return (r[:, :3] + r[:, 3:6] * (x - r[:, 6])[:, None]).T


def _fast_mass(c: CompiledSystem, k: _FastKin) -> np.ndarray:
    nl2 = 2 * c.n_links
    d = k.d
    b = d.shape[0]
    x = np.zeros((b, 6, c.n))
    x[:, :3, :nl2] = np.swapaxes(k.rot, 1, 2) @ d
    x[:, :3, nl2:] = -(c.c_mix @ k.eb)
    x[:, 3:, nl2:] = k.eb
    mm = np.swapaxes(x, 1, 2) @ (c.k_balloon @ x)
    mm[:, :nl2, :nl2] += (np.swapaxes(d, 1, 2) @ d) * c.w_link
    return mm


def _fast_forces(c: CompiledSystem, k: _FastKin, qd: np.ndarray, t: float,
                 gust: Callable[[float], np.ndarray] | None,
                 confluence_force: Callable[[float], np.ndarray] | None,
                 datum_ft: float) -> tuple[np.ndarray, np.ndarray]:
    """Generalized forces (B, n) and the dynamic pressure (B,) in the compiled layout."""
    n_l = c.n_links
    nl2 = 2 * n_l
    b = qd.shape[0]
    d, rot, eb = k.d, k.rot, k.eb
    vd = d * qd[:, None, :nl2]                                         # (B, 3, 2N)
    v_c = np.add.reduce(vd, axis=2)                                               # velocity of C
    vel = vd @ c.t_gauss_t                                             # (B, 3, NG)
    z_c = np.add.reduce(k.ez_l, axis=1)
    heights = np.concatenate([k.ez_l @ c.p_gauss, z_c[:, None] + rot[:, 2, :] @ c.rho_points],
                             axis=1) + datum_ft
    wind = np.interp(heights, c.wind_h, c.wind_v)
    rho = np.interp(heights, _DENSITY_H, _DENSITY)
    n_g = c.drag_weight.size
    # tether normal drag at the quadrature points
    e = k.e
    if n_g != n_l:
        e = e.take(c.gauss_link, axis=2)
    u = -vel
    u[:, 0] += wind[:, :n_g]
    if gust is not None:
        g_vec = np.asarray(gust(t), float).reshape(3)
        u += g_vec[None, :, None]
    un = u - np.add.reduce(u * e, axis=1, keepdims=True) * e
    f = (c.drag_weight * rho[:, :n_g] * np.sqrt(np.add.reduce(un * un, axis=1)))[:, None, :] * un
    f_link = f @ c.t_gauss                                             # (B, 3, 2N)
    # balloon air data at the chosen body points
    omega = (eb @ qd[:, nl2:, None])[:, :, 0]                          # (p, q, r)
    v_rel_c = v_c if gust is None else v_c - g_vec
    rt_v = (v_rel_c[:, None, :] @ rot)[:, 0, :]                        # Rᵀ(v_C − gust)
    n_p = c.rho_points.shape[1]
    vb = (rt_v[:, None, :] - wind[:, n_g:, None] * rot[:, None, 0, :]
          + (omega @ c.omega_cross.T).reshape(b, n_p, 3))              # (B, P, 3)
    v_rel = vb[:, c.i_air]
    v_a = vb[:, c.i_aoa]
    v_b = vb[:, c.i_side]
    rho_air = rho[:, n_g + c.i_air]
    speed = np.sqrt(np.add.reduce(v_rel * v_rel, axis=1))
    alpha = np.arctan2(v_a[:, 2], v_a[:, 0])
    speed_b = np.sqrt(np.add.reduce(v_b * v_b, axis=1))
    beta = np.arcsin(np.minimum(np.maximum(v_b[:, 1] / np.where(speed_b > 0, speed_b, 1.0), -1.0),
                                1.0))
    qbar = 0.5 * rho_air * speed ** 2
    cl, cd, cm = _interp_rows(alpha / DEG, c.alpha_grid, c.alpha_rows)
    cy, cn, cr = _interp_rows(beta / DEG, c.beta_grid, c.beta_rows)
    p_, q_, r_ = omega[:, 0], omega[:, 1], omega[:, 2]
    ref_c = c.ref_length_ft
    qs = qbar * c.ref_area_ft2
    hs = (0.5 * rho_air * speed) * (c.ref_area_ft2 * ref_c * c.aero_damping_scale)
    lift = qs * cl + hs * c.cl_q * q_
    drag = qs * cd + hs * (c.cd_q_factor * cl * c.cl_q) * q_
    side = qs * cy + hs * (c.cy_r * r_ + c.cy_p * p_)
    hsc = hs * ref_c
    qsc = qs * ref_c
    mom = np.empty((b, 3))
    mom[:, 0] = qsc * cr + hsc * (c.cl_r * r_ + c.cl_p * p_)
    mom[:, 1] = qsc * cm + hsc * c.cm_q * q_
    mom[:, 2] = qsc * cn + hsc * (c.cn_r * r_ + c.cn_p * p_)
    ca, sa = np.cos(alpha), np.sin(alpha)
    f_body = np.empty((b, 3))
    if c.lateral_drag_follows_sideslip:
        f_body[:] = v_rel * (-drag / np.where(speed > 0, speed, 1.0))[:, None]
        f_body[:, 0] += lift * sa
        f_body[:, 1] += side
        f_body[:, 2] -= lift * ca
    else:
        f_body[:, 0] = lift * sa - drag * ca
        f_body[:, 1] = side
        f_body[:, 2] = -lift * ca - drag * sa
    f_world = (rot @ f_body[:, :, None])[:, :, 0]
    # assemble: link coordinates Σ_i D_i F_i, balloon angles Eᵀ (moment about C)
    top = f_world
    if confluence_force is not None:
        top = top + np.asarray(confluence_force(t), float).reshape(3)
    f_link += top[:, :, None]
    f_link[:, 2] += c.grav_link
    qgen = np.empty((b, c.n))
    qgen[:, :nl2] = np.add.reduce(d * f_link, axis=1)
    moment = mom + f_body @ c.cross_aero.T + rot[:, 2, :] @ c.c_gb
    qgen[:, nl2:] = (moment[:, None, :] @ eb)[:, 0, :]
    if c.r3_roll_arm:
        # R3's roll equation (only): side-force arm RKA·sin θ instead of the body arm RKA
        qgen[:, nl2 + 2] += side * c.z_aero * (1.0 - rot[:, 2, 0])
    return qgen, qbar


def _lookup(x: float, grid: list[float], values: list[list[float]], slopes: list[list[float]]
            ) -> tuple[float, float, float]:
    """Three tables at one abscissa: the scalar form of :func:`_interp_rows`."""
    i = min(max(bisect_left(grid, x) - 1, 0), len(grid) - 2)
    dx = x - grid[i]
    return (values[0][i] + slopes[0][i] * dx, values[1][i] + slopes[1][i] * dx,
            values[2][i] + slopes[2][i] * dx)


def _single_accelerations(c: CompiledSystem, q: np.ndarray, qd: np.ndarray, t: float,
                          gust: Callable[[float], np.ndarray] | None,
                          confluence_force: Callable[[float], np.ndarray] | None) -> np.ndarray:
    """q̈ (n,) of one validated state: :func:`_fast_accelerations` with the balloon in floats."""
    n_l = c.n_links
    nl2 = 2 * n_l
    cq, sq = np.cos(q), np.sin(q)
    cg, sg, cs, ss = cq[:n_l], sq[:n_l], cq[n_l:nl2], sq[n_l:nl2]
    l = c.lengths
    csl, ssl = cs * l, ss * l
    d = np.empty((3, nl2))
    d[0, :n_l] = -sg * csl
    d[1, :n_l] = 0.0
    d[2, :n_l] = cg * csl
    d[0, n_l:] = -cg * ssl
    d[1, n_l:] = csl
    d[2, n_l:] = -sg * ssl
    ez_l = sg * csl
    ct, cps, cph = cq[nl2:].tolist()
    st, sps, sph = sq[nl2:].tolist()
    a, a2, ctp, ctc = cps * st, sps * st, ct * sph, ct * cph
    r00, r01, r02 = -(cps * ct), -(a * sph - sps * cph), -(a * cph + sps * sph)
    r10, r11, r12 = sps * ct, a2 * sph + cps * cph, a2 * cph - cps * sph
    r20, r21, r22 = st, -ctp, -ctc
    thd, psd, phd = qd[nl2:].tolist()
    p_, q_, r_ = phd - st * psd, cph * thd + ctp * psd, ctc * psd - sph * thd
    # tether: velocities, air, normal drag
    vd = d * qd[:nl2]
    vx, vy, vz = np.add.reduce(vd, axis=1).tolist()
    vel = vd @ c.t_gauss_t                                             # (3, NG)
    z_c = float(np.add.reduce(ez_l))
    n_g = c.drag_weight.size
    heights = np.empty(n_g + len(c.points))
    heights[:n_g] = ez_l @ c.p_gauss
    heights[n_g:] = [z_c + r20 * x + r21 * y + r22 * z for x, y, z in c.points]
    heights += c.ground_altitude_ft
    wind = np.interp(heights, c.wind_h, c.wind_v)
    rho = np.interp(heights, _DENSITY_H, _DENSITY)
    e = np.empty((3, n_l))
    e[0] = cg * cs
    e[1] = ss
    e[2] = sg * cs
    if n_g != n_l:
        e = e.take(c.gauss_link, axis=1)
    u = -vel
    u[0] += wind[:n_g]
    if gust is not None:
        gx, gy, gz = np.asarray(gust(t), float).reshape(3).tolist()
        u[0] += gx
        u[1] += gy
        u[2] += gz
        vx, vy, vz = vx - gx, vy - gy, vz - gz
    un = u - np.add.reduce(u * e) * e
    f_link = ((c.drag_weight * rho[:n_g] * np.sqrt(np.add.reduce(un * un))) * un) @ c.t_gauss
    # balloon air data: body-axis velocity of each point relative to the air
    rtx = r00 * vx + r10 * vy + r20 * vz
    rty = r01 * vx + r11 * vy + r21 * vz
    rtz = r02 * vx + r12 * vy + r22 * vz
    w_p = wind[n_g:].tolist()
    vb = [(rtx - w * r00 + q_ * z - r_ * y, rty - w * r01 + r_ * x - p_ * z,
           rtz - w * r02 + p_ * y - q_ * x) for w, (x, y, z) in zip(w_p, c.points)]
    vrx, vry, vrz = vb[c.i_air]
    v_a = vb[c.i_aoa]
    vbx, vby, vbz = vb[c.i_side]
    rho_air = float(rho[n_g + c.i_air])
    speed = math.sqrt(vrx * vrx + vry * vry + vrz * vrz)
    alpha = math.atan2(v_a[2], v_a[0])
    speed_b = math.sqrt(vbx * vbx + vby * vby + vbz * vbz)
    beta = math.asin(min(max(vby / (speed_b if speed_b > 0 else 1.0), -1.0), 1.0))
    cl, cd, cm = _lookup(alpha / DEG, *c.alpha_lists)
    cy, cn, cr = _lookup(beta / DEG, *c.beta_lists)
    ref_c = c.ref_length_ft
    qs = 0.5 * rho_air * speed ** 2 * c.ref_area_ft2
    hs = (0.5 * rho_air * speed) * (c.ref_area_ft2 * ref_c * c.aero_damping_scale)
    lift = qs * cl + hs * c.cl_q * q_
    drag = qs * cd + hs * (c.cd_q_factor * cl * c.cl_q) * q_
    side = qs * cy + hs * (c.cy_r * r_ + c.cy_p * p_)
    hsc, qsc = hs * ref_c, qs * ref_c
    m0 = qsc * cr + hsc * (c.cl_r * r_ + c.cl_p * p_)
    m1 = qsc * cm + hsc * c.cm_q * q_
    m2 = qsc * cn + hsc * (c.cn_r * r_ + c.cn_p * p_)
    ca, sa = math.cos(alpha), math.sin(alpha)
    if c.lateral_drag_follows_sideslip:
        k_d = -drag / (speed if speed > 0 else 1.0)
        fx, fy, fz = lift * sa + k_d * vrx, side + k_d * vry, -lift * ca + k_d * vrz
    else:
        fx, fy, fz = lift * sa - drag * ca, side, -lift * ca - drag * sa
    tx = r00 * fx + r01 * fy + r02 * fz
    ty = r10 * fx + r11 * fy + r12 * fz
    tz = r20 * fx + r21 * fy + r22 * fz
    if confluence_force is not None:
        cx_, cy_, cz_ = np.asarray(confluence_force(t), float).reshape(3).tolist()
        tx, ty, tz = tx + cx_, ty + cy_, tz + cz_
    # generalized forces
    f_link[0] += tx
    f_link[1] += ty
    f_link[2] += c.grav_link + tz
    ax, ay, az = c.points_aero
    (g00, g01, g02), (g10, g11, g12), (g20, g21, g22) = c.c_gb_lists
    mx = m0 + ay * fz - az * fy + r20 * g00 + r21 * g10 + r22 * g20
    my = m1 + az * fx - ax * fz + r20 * g01 + r21 * g11 + r22 * g21
    mz = m2 + ax * fy - ay * fx + r20 * g02 + r21 * g12 + r22 * g22
    qgen = np.empty(c.n)
    qgen[:nl2] = np.add.reduce(d * f_link)
    q_phi = mx
    if c.r3_roll_arm:
        # R3's roll equation (only): side-force arm RKA·sin θ instead of the body arm RKA
        q_phi += side * c.z_aero * (1.0 - st)
    qgen[nl2:] = (my * cph - mz * sph, my * ctp + mz * ctc - mx * st, q_phi)
    # mass matrix
    rot = np.array([[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]])
    eb = np.array([[0.0, -st, 1.0], [cph, ctp, 0.0], [-sph, ctc, 0.0]])
    x = np.zeros((6, c.n))
    x[:3, :nl2] = rot.T @ d
    x[:3, nl2:] = -(c.c_mix @ eb)
    x[3:, nl2:] = eb
    mm = x.T @ (c.k_balloon @ x)
    mm[:nl2, :nl2] += (d.T @ d) * c.w_link
    # LAPACK's LU solve (as numpy.linalg.solve) without the batch wrapper
    _, _, acc, info = lapack.dgesv(mm, qgen)
    return acc if info == 0 else np.linalg.solve(mm, qgen)


def _reference_forces(system: "TetheredBalloon", q: np.ndarray, qdot: np.ndarray, t: float = 0.0,
                      gust: Callable[[float], np.ndarray] | None = None,
                      confluence_force: Callable[[float], np.ndarray] | None = None,
                      datum_ft: float | None = None) -> np.ndarray:
    """Q(q, q̇, t) term by term (the direct evaluation the compiled form must equal)."""
    n = system.n_coordinates
    qb, shape = _as_batch(q, n, "q")
    qdb, _ = _as_batch(qdot, n, "qdot")
    datum = system.ground_altitude_ft if datum_ft is None else float(datum_ft)
    return _forces(system, _Kin(system, qb), qdb, t, gust, confluence_force, datum).reshape(shape)


def _reference_mass_matrix(system: "TetheredBalloon", q: np.ndarray) -> np.ndarray:
    """M(q) term by term (the direct evaluation the compiled form must equal)."""
    qb, shape = _as_batch(q, system.n_coordinates, "q")
    return _mass(system, _Kin(system, qb)).reshape(shape + (shape[-1],))


def _reference_accelerations(system: "TetheredBalloon", q: np.ndarray, qdot: np.ndarray,
                             t: float = 0.0,
                             gust: Callable[[float], np.ndarray] | None = None,
                             confluence_force: Callable[[float], np.ndarray] | None = None
                             ) -> np.ndarray:
    """q̈ = M⁻¹Q term by term (the direct evaluation the compiled form must equal)."""
    n = system.n_coordinates
    qb, shape = _as_batch(q, n, "q")
    qdb, shape_d = _as_batch(qdot, n, "qdot")
    if shape_d != shape:
        raise ValueError(f"qdot must have the shape of q {shape}, got {shape_d}")
    k = _Kin(system, qb)
    mm = _mass(system, k)
    qg = _forces(system, k, qdb, t, gust, confluence_force, system.ground_altitude_ft)
    return np.linalg.solve(mm, qg[..., None])[..., 0].reshape(shape)


def _as_batch_fast(x: np.ndarray, n: int, name: str) -> tuple[np.ndarray, tuple[int, ...]]:
    """:func:`_as_batch` with the finiteness check done in one reduction."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        check_array(x, name)
        raise
    if a.shape[-1:] != (n,):
        raise ValueError(f"{name} must have last dimension {n} (2 * n_links + 3), got {a.shape}")
    if not np.isfinite(a).all():
        check_array(a, name)
    return a.reshape(-1, n), a.shape


def generalized_forces(system: "TetheredBalloon", q: np.ndarray, qdot: np.ndarray, t: float = 0.0,
                       gust: Callable[[float], np.ndarray] | None = None,
                       confluence_force: Callable[[float], np.ndarray] | None = None,
                       datum_ft: float | None = None) -> np.ndarray:
    """Generalized forces Q(q, q̇, t) of the 3-D model.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q, qdot : ndarray
        Coordinates (rad) and rates (rad/s), shape ``(..., 2N+3)``.
    t : float
        Time, s (passed to ``gust`` and ``confluence_force``).
    gust : callable, optional
        ``gust(t)`` → uniform air velocity added to the wind, (3,) ft/s (X, Y, Z).
    confluence_force : callable, optional
        ``confluence_force(t)`` → external force at C, (3,) lb (X, Y, Z).
    datum_ft : float, optional
        Altitude (ft MSL) of the anchor for wind and density; default the
        system's ground altitude.

    Returns
    -------
    ndarray
        Q, ft·lb per rad, same shape as ``q``.
    """
    n = system.n_coordinates
    qb, shape = _as_batch_fast(q, n, "q")
    qdb, shape_d = _as_batch_fast(qdot, n, "qdot")
    if shape_d != shape:
        raise ValueError(f"qdot must have the shape of q {shape}, got {shape_d}")
    datum = system.ground_altitude_ft if datum_ft is None else float(datum_ft)
    c = _compiled(system)
    return _fast_forces(c, _FastKin(c, qb), qdb, t, gust, confluence_force, datum)[0].reshape(shape)


def generalized_accelerations(system: "TetheredBalloon", q: np.ndarray, qdot: np.ndarray,
                              t: float = 0.0,
                              gust: Callable[[float], np.ndarray] | None = None,
                              confluence_force: Callable[[float], np.ndarray] | None = None
                              ) -> np.ndarray:
    """q̈ = M(q)⁻¹ Q(q, q̇, t) of the nonlinear 3-D model.

    State order ``q = (γ_1..γ_N, σ_1..σ_N, θ, ψ, φ)`` (rad), see the module
    docstring; velocity-product inertia terms are neglected, as in R3.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q, qdot : ndarray
        Coordinates (rad) and rates (rad/s), shape ``(2N+3,)`` or ``(..., 2N+3)``.
    t : float
        Time, s.
    gust : callable, optional
        ``gust(t)`` → uniform air velocity added to the wind, (3,) ft/s (X downwind, Y right, Z up).
    confluence_force : callable, optional
        ``confluence_force(t)`` → external force at C, (3,) lb (e.g. a hold-down line).

    Returns
    -------
    ndarray
        q̈, rad/s², same shape as ``q``.
    """
    n = system.n_coordinates
    qb, shape = _as_batch_fast(q, n, "q")
    qdb, shape_d = _as_batch_fast(qdot, n, "qdot")
    if shape_d != shape:
        raise ValueError(f"qdot must have the shape of q {shape}, got {shape_d}")
    c = _compiled(system)
    if qb.shape[0] == 1:
        return _single_accelerations(c, qb[0], qdb[0], t, gust, confluence_force).reshape(shape)
    return _fast_accelerations(c, qb, qdb, t, gust, confluence_force).reshape(shape)


def _fast_accelerations(c: CompiledSystem, qb: np.ndarray, qdb: np.ndarray, t: float,
                        gust: Callable[[float], np.ndarray] | None,
                        confluence_force: Callable[[float], np.ndarray] | None) -> np.ndarray:
    """q̈ (B, n) of validated (B, n) batches."""
    k = _FastKin(c, qb)
    qg = _fast_forces(c, k, qdb, t, gust, confluence_force, c.ground_altitude_ft)[0]
    return np.linalg.solve(_fast_mass(c, k), qg[..., None])[..., 0]


def state_derivative(system: "TetheredBalloon", t: float, y: np.ndarray,
                     gust: Callable[[float], np.ndarray] | None = None,
                     confluence_force: Callable[[float], np.ndarray] | None = None) -> np.ndarray:
    """First-order right-hand side for ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    t : float
        Time, s.
    y : ndarray
        State ``(q, q̇)``, shape ``(2(2N+3),)``: rad then rad/s.
    gust, confluence_force : callable, optional
        As in :func:`generalized_accelerations`.

    Returns
    -------
    ndarray
        ``(q̇, q̈)``.
    """
    n = system.n_coordinates
    y = np.asarray(y, float)
    if y.shape != (2 * n,):
        raise ValueError(f"y must have shape ({2 * n},), got {y.shape}")
    if not np.isfinite(y).all():
        check_array(y, "y")
    out = np.empty(2 * n)
    out[:n] = y[n:]
    out[n:] = _single_accelerations(_compiled(system), y[:n], y[n:], t, gust, confluence_force)
    return out


def point_positions(system: "TetheredBalloon", q: np.ndarray) -> dict[str, np.ndarray]:
    """World positions (ft from the anchor: X downwind, Y right, Z up) of the model's points.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q : ndarray
        Coordinates, rad, shape ``(..., 2N+3)``.

    Returns
    -------
    dict
        ``nodes`` (..., N+1, 3) from the anchor to C; ``confluence``, ``cg``,
        ``buoyancy``, ``aero``, ``dynamic_centre`` (..., 3).
    """
    qb, shape = _as_batch(q, system.n_coordinates, "q")
    k = _Kin(system, qb)
    lead = shape[:-1]
    out = {"nodes": k.nodes.reshape(lead + (system.n_links + 1, 3)),
           "confluence": k.nodes[:, -1].reshape(lead + (3,))}
    for name, p in (("cg", system.cg_ft), ("buoyancy", system.buoyancy_centre_ft),
                    ("aero", system.aero_centre_ft), ("dynamic_centre", system.dynamic_centre_pitch_ft)):
        out[name] = k.at(p)[0].reshape(lead + (3,))
    return out
