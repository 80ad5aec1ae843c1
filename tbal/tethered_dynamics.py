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

Everything is vectorized over a leading batch dimension.
"""

from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING, Callable

import numpy as np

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
    qb, shape = _as_batch(q, system.n_coordinates, "q")
    return _mass(system, _Kin(system, qb)).reshape(shape + (shape[-1],))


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
    qb, shape = _as_batch(q, n, "q")
    qdb, shape_d = _as_batch(qdot, n, "qdot")
    if shape_d != shape:
        raise ValueError(f"qdot must have the shape of q {shape}, got {shape_d}")
    datum = system.ground_altitude_ft if datum_ft is None else float(datum_ft)
    return _forces(system, _Kin(system, qb), qdb, t, gust, confluence_force, datum).reshape(shape)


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
    qb, shape = _as_batch(q, n, "q")
    qdb, shape_d = _as_batch(qdot, n, "qdot")
    if shape_d != shape:
        raise ValueError(f"qdot must have the shape of q {shape}, got {shape_d}")
    k = _Kin(system, qb)
    mm = _mass(system, k)
    qg = _forces(system, k, qdb, t, gust, confluence_force, system.ground_altitude_ft)
    return np.linalg.solve(mm, qg[..., None])[..., 0].reshape(shape)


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
    return np.concatenate([y[n:], generalized_accelerations(system, y[:n], y[n:], t, gust,
                                                             confluence_force)])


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
