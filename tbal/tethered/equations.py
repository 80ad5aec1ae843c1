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
* the air: the wind profile U(h) along +X, or U(h)·f(t) (``wind_change``), and a uniform gust;
* balloon aerodynamics from the air velocity relative to body points chosen by
  ``airspeed_point`` (dynamic pressure; R3: G), ``angle_of_attack_point``
  (R3: the confluence point C) and ``sideslip_point`` (R3: G); forces and
  moments at the hull's centre of volume A with Table IV/V coefficients, rate
  derivatives per unit ω·c/V;
* as in R3's simulation, inertia terms with products of velocities are
  neglected: ``M(q) q̈ = Q(q, q̇, t)``.

One implementation serves a single state and a batch: the link part is written
with numpy over a leading batch axis, the balloon part per component, so that
the same lines run on Python floats (one state: what an integrator calls
thousands of times) and on arrays ``(B,)`` (a finite-difference Jacobian).
With ``D`` the (3, 2N) derivatives of the link directions times the link
lengths, every node Jacobian is ``D`` masked by a constant 0/1 pattern, so the
tether's mass matrix is ``(DᵀD) ∘ W`` with a constant ``W`` and the link
forces are ``Σ_i D_i ∘ F_i``; these per-system constants
(:class:`EquationConstants`) are prepared once and kept on the frozen system.

Public contract: :func:`evaluate` returns :class:`MotionLoads` (generalized
forces, optionally accelerations, link loads and tensions, the balloon's
aerodynamic force and moment, dynamic pressure, airspeed, α, β); the other
functions are thin views of the same evaluation.  A term-by-term evaluation of
the same equations lives in ``tests/oracles/tethered_reference.py``.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
from scipy.linalg import lapack

from .. import atmosphere
from ..units import DEG
from ..validation import check_array
from .constants import EquationConstants, equation_constants
from .coordinates import body_point, coordinate_names, index
from .motion_loads import MotionLoads
from .system import TetheredBalloon

__all__ = [
    "coordinate_names",
    "index",
    "MotionLoads",
    "evaluate",
    "mass_matrix",
    "generalized_forces",
    "generalized_accelerations",
    "state_derivative",
    "point_positions",
]

Forcing = Callable[[float], np.ndarray]

_DENSITY_H = np.arange(-2000.0, 60001.0, 25.0)
_DENSITY = atmosphere.density(_DENSITY_H)


class _One:
    """Elementary operations on Python floats (the balloon part of one state)."""

    sqrt = staticmethod(math.sqrt)
    atan2 = staticmethod(math.atan2)
    cos = staticmethod(math.cos)
    sin = staticmethod(math.sin)

    @staticmethod
    def positive(x: float) -> float:
        return x if x > 0 else 1.0

    @staticmethod
    def asin_clip(x: float) -> float:
        return math.asin(min(max(x, -1.0), 1.0))

    @staticmethod
    def parts(a: np.ndarray) -> list:
        return a.tolist()

    @staticmethod
    def column(x: float) -> float:
        return x


class _Many:
    """The same operations on arrays (B,) (the balloon part of a batch)."""

    sqrt = staticmethod(np.sqrt)
    atan2 = staticmethod(np.arctan2)
    cos = staticmethod(np.cos)
    sin = staticmethod(np.sin)

    @staticmethod
    def positive(x: np.ndarray) -> np.ndarray:
        return np.where(x > 0, x, 1.0)

    @staticmethod
    def asin_clip(x: np.ndarray) -> np.ndarray:
        return np.arcsin(np.clip(x, -1.0, 1.0))

    @staticmethod
    def parts(a: np.ndarray) -> tuple:
        return tuple(np.ascontiguousarray(a.T))

    @staticmethod
    def column(x: np.ndarray) -> np.ndarray:
        return x[:, None]


class _Kinematics:
    """Link-direction derivatives D, directions e and the balloon attitude terms."""

    __slots__ = ("d", "e", "ez_l", "st", "ct", "sph", "cph", "ctp", "ctc", "rot")

    def __init__(self, c: EquationConstants, q: np.ndarray, ops):
        n_l = c.lengths.size
        nl2 = 2 * n_l
        cq, sq = np.cos(q), np.sin(q)
        cg, sg = cq[..., :n_l], sq[..., :n_l]
        cs, ss = cq[..., n_l:nl2], sq[..., n_l:nl2]
        csl, ssl = cs * c.lengths, ss * c.lengths
        d = np.empty(q.shape[:-1] + (3, nl2))
        d[..., 0, :n_l] = -sg * csl
        d[..., 1, :n_l] = 0.0
        d[..., 2, :n_l] = cg * csl
        d[..., 0, n_l:] = -cg * ssl
        d[..., 1, n_l:] = csl
        d[..., 2, n_l:] = -sg * ssl
        e = np.empty(q.shape[:-1] + (3, n_l))
        e[..., 0, :] = cg * cs
        e[..., 1, :] = ss
        e[..., 2, :] = sg * cs
        self.d, self.e, self.ez_l = d, e, sg * csl
        ct, cps, cph = ops.parts(cq[..., nl2:])
        st, sps, sph = ops.parts(sq[..., nl2:])
        a, a2, ctp, ctc = cps * st, sps * st, ct * sph, ct * cph
        # body → world: diag(−1, 1, −1) Rz(ψ) Ry(θ) Rx(φ), row by row
        self.rot = ((-(cps * ct), -(a * sph - sps * cph), -(a * cph + sps * sph)),
                    (sps * ct, a2 * sph + cps * cph, a2 * cph - cps * sph),
                    (st, -ctp, -ctc))
        self.st, self.ct, self.sph, self.cph, self.ctp, self.ctc = st, ct, sph, cph, ctp, ctc

    def matrices(self, lead: tuple) -> tuple[np.ndarray, np.ndarray]:
        """Rotation body → world and the rate map ω_b = E (θ̇, ψ̇, φ̇), each (…, 3, 3)."""
        if not lead:                                   # floats: one call each
            return np.array(self.rot), np.array(((0.0, -self.st, 1.0), (self.cph, self.ctp, 0.0),
                                                 (-self.sph, self.ctc, 0.0)))
        rot = np.moveaxis(np.array(self.rot), -1, 0)
        eb = np.zeros(lead + (3, 3))
        eb[..., 0, 1] = -self.st
        eb[..., 0, 2] = 1.0
        eb[..., 1, 0] = self.cph
        eb[..., 1, 1] = self.ctp
        eb[..., 2, 0] = -self.sph
        eb[..., 2, 1] = self.ctc
        return rot, eb


def _mass(c: EquationConstants, k: _Kinematics) -> np.ndarray:
    nl2 = k.d.shape[-1]
    lead = k.d.shape[:-2]
    rot, eb = k.matrices(lead)
    x = np.zeros(lead + (6, nl2 + 3))
    x[..., :3, :nl2] = rot.swapaxes(-1, -2) @ k.d
    x[..., :3, nl2:] = -(c.c_mix @ eb)
    x[..., 3:, nl2:] = eb
    mm = x.swapaxes(-1, -2) @ (c.k_balloon @ x)
    mm[..., :nl2, :nl2] += (k.d.swapaxes(-1, -2) @ k.d) * c.w_link
    return mm


def _forces(c: EquationConstants, k: _Kinematics, qd: np.ndarray, t: float, gust: Forcing | None,
            confluence_force: Forcing | None, datum_ft: float, ops, detail: bool,
            wind_change: Forcing | None = None, tables: tuple | None = None):
    """Q (…, n) and, with ``detail``, the loads of :class:`MotionLoads`."""
    s = c.system
    lon_table, lat_table = (s.longitudinal_table, s.lateral_table) if tables is None else tables
    nl2 = k.d.shape[-1]
    lead = qd.shape[:-1]
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = k.rot
    st, sph, cph, ctp, ctc = k.st, k.sph, k.cph, k.ctp, k.ctc
    # tether: node velocities, heights, air, normal drag at the quadrature points
    vd = k.d * qd[..., None, :nl2]
    vx, vy, vz = ops.parts(np.add.reduce(vd, axis=-1))                 # velocity of C
    vel = vd @ c.t_gauss_t
    n_g = c.drag_weight.size
    heights = (k.ez_l @ c.height_links + np.array((r20, r21, r22)).T @ c.height_body) + datum_ft
    wind = np.interp(heights, c.wind_h, c.wind_v)
    rho = np.interp(heights, _DENSITY_H, _DENSITY)
    e = k.e if n_g == c.lengths.size else k.e.take(c.gauss_link, axis=-1)
    u = -vel
    if wind_change is None:              # the steady wind along +X at every height
        u[..., 0, :] += wind[..., :n_g]
        w0, w1, w2 = r00, r01, r02       # body components of the unit wind direction
    else:                                # the wind at height h is U(h)·f(t)
        mx, my, mz = (float(v) for v in np.asarray(wind_change(t), float).reshape(3))
        u += np.array((mx, my, mz))[:, None] * wind[..., None, :n_g]
        w0 = r00 * mx + r10 * my + r20 * mz
        w1 = r01 * mx + r11 * my + r21 * mz
        w2 = r02 * mx + r12 * my + r22 * mz
    if gust is not None:
        g_vec = np.asarray(gust(t), float).reshape(3)
        u += g_vec[:, None]
        gx, gy, gz = g_vec.tolist()
        vx, vy, vz = vx - gx, vy - gy, vz - gz
    un = u - np.add.reduce(u * e, axis=-2, keepdims=True) * e
    f = (c.drag_weight * rho[..., :n_g] * np.sqrt(np.add.reduce(un * un, axis=-2)))[..., None, :] * un
    f_link = f @ c.t_gauss                                            # (…, 3, 2N)
    # balloon air data: body-axis velocity of each air-data point relative to the air
    thd, psd, phd = ops.parts(qd[..., nl2:])
    p_, q_, r_ = phd - st * psd, cph * thd + ctp * psd, ctc * psd - sph * thd
    rtx = r00 * vx + r10 * vy + r20 * vz
    rty = r01 * vx + r11 * vy + r21 * vz
    rtz = r02 * vx + r12 * vy + r22 * vz
    w_p = ops.parts(wind[..., n_g:])
    # the air-data points lie in the plane of symmetry (body y = 0): ω × ρ has no y terms
    vb = [(rtx - w * w0 + q_ * z, rty - w * w1 + r_ * x - p_ * z, rtz - w * w2 - q_ * x)
          for w, (x, _, z) in zip(w_p, c.points)]
    vrx, vry, vrz = vb[c.i_air]
    v_a = vb[c.i_aoa]
    vbx, vby, vbz = vb[c.i_side]
    rho_air = ops.parts(rho[..., n_g:])[c.i_air]
    speed = ops.sqrt(vrx * vrx + vry * vry + vrz * vrz)
    alpha = ops.atan2(v_a[2], v_a[0])
    beta = ops.asin_clip(vby / ops.positive(ops.sqrt(vbx * vbx + vby * vby + vbz * vbz)))
    cl, cd, cm = lon_table(alpha / DEG)
    cy, cn, cr = lat_table(beta / DEG)
    ref_c = s.ref_length_ft
    qbar = 0.5 * rho_air * speed * speed
    qs = qbar * s.ref_area_ft2
    hs = (0.5 * rho_air * speed) * c.damping_area
    lift = qs * cl + hs * s.cl_q * q_
    drag = qs * cd + hs * (s.cd_q_factor * cl * s.cl_q) * q_
    side = qs * cy + hs * (s.cy_r * r_ + s.cy_p * p_)
    hsc, qsc = hs * ref_c, qs * ref_c
    m0 = qsc * cr + hsc * (s.cl_r * r_ + s.cl_p * p_)
    m1 = qsc * cm + hsc * s.cm_q * q_
    m2 = qsc * cn + hsc * (s.cn_r * r_ + s.cn_p * p_)
    ca, sa = ops.cos(alpha), ops.sin(alpha)
    if s.lateral_drag_follows_sideslip:
        k_d = -drag / ops.positive(speed)
        fx, fy, fz = lift * sa + k_d * vrx, side + k_d * vry, -lift * ca + k_d * vrz
    else:
        fx, fy, fz = lift * sa - drag * ca, side, -lift * ca - drag * sa
    top = np.array((r00 * fx + r01 * fy + r02 * fz, r10 * fx + r11 * fy + r12 * fz,
                    r20 * fx + r21 * fy + r22 * fz)).T                 # aero force, world axes
    aero_world = top
    if confluence_force is not None:
        top = top + np.asarray(confluence_force(t), float).reshape(3)
    # generalized forces: links Σ_i D_i F_i, balloon angles Eᵀ (moment about C)
    f_link += top[..., :, None]
    f_link[..., 2, :] += c.grav_link
    ax, _, az = c.aero_point                                          # A at body y = 0
    (g00, g01, g02), (g10, g11, g12), (g20, g21, g22) = c.c_gb
    mx = m0 - az * fy + r20 * g00 + r21 * g10 + r22 * g20
    my = m1 + az * fx - ax * fz + r20 * g01 + r21 * g11 + r22 * g21
    mz = m2 + ax * fy + r20 * g02 + r21 * g12 + r22 * g22
    qgen = np.empty(lead + (nl2 + 3,))
    qgen[..., :nl2] = np.add.reduce(k.d * f_link, axis=-2)
    # R3's roll equation (only): side-force arm RKA·sin θ instead of the body arm RKA
    q_phi = mx + side * az * (1.0 - st) if c.r3_roll_arm else mx
    qgen[..., nl2:] = np.array((my * cph - mz * sph, my * ctp + mz * ctc - mx * st, q_phi)).T
    if not detail:
        return qgen, None
    link = np.swapaxes(f.reshape(f.shape[:-1] + (c.lengths.size, -1)).sum(axis=-1), -1, -2)
    link[..., 2] -= c.link_weight
    net = aero_world.copy()
    net[..., 2] += s.gross_lift_lb - s.balloon_weight_lb - s.payload_weight_lb
    above = np.concatenate([np.cumsum(link[..., ::-1, :], axis=-2)[..., ::-1, :],
                            np.zeros(lead + (1, 3))], axis=-2) + net[..., None, :]
    moment = np.array((m0, m1, m2)).T
    extra = dict(link_force_lb=link, top_force_lb=net, tension_lb=np.linalg.norm(above, axis=-1),
                 aero_force_lb=aero_world, aero_moment_ftlb=moment,
                 dynamic_pressure_psf=np.asarray(qbar, float), airspeed_fps=np.asarray(speed, float),
                 alpha_rad=np.asarray(alpha, float), beta_rad=np.asarray(beta, float))
    return qgen, extra


def _solve(mm: np.ndarray, qgen: np.ndarray) -> np.ndarray:
    if qgen.ndim == 1:                     # LAPACK's LU solve without numpy's batch wrapper
        _, _, acc, info = lapack.dgesv(mm, qgen)
        return acc if info == 0 else np.linalg.solve(mm, qgen)
    return np.linalg.solve(mm, qgen[..., None])[..., 0]


def _state(x: np.ndarray, n: int, name: str, squeeze: bool = True) -> np.ndarray:
    """``x`` as a float array (n,) or (B, n), finiteness checked in one reduction.

    A batch of one state is returned as that state (``squeeze``), so that it
    takes the float path (``solve_ivp``'s vectorized methods pass (n, 1) columns).
    """
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        check_array(x, name)
        raise
    if a.shape[-1:] != (n,):
        raise ValueError(f"{name} must have last dimension {n} (2 * n_links + 3), got {a.shape}")
    if not np.isfinite(a).all():
        check_array(a, name)
    if a.ndim == 1:
        return a
    a = a.reshape(-1, n)
    return a[0] if squeeze and a.shape[0] == 1 else a


def _pair(system: TetheredBalloon, q, qdot, squeeze: bool = True
          ) -> tuple[np.ndarray, np.ndarray, tuple]:
    n = system.n_coordinates
    shape = np.shape(q)
    qb, qdb = _state(q, n, "q", squeeze), _state(qdot, n, "qdot", squeeze)
    if np.shape(qdot) != shape:
        raise ValueError(f"qdot must have the shape of q {shape}, got {np.shape(qdot)}")
    return qb, qdb, shape


def evaluate(system: TetheredBalloon, q: np.ndarray, qdot: np.ndarray, t: float = 0.0,
             gust: Forcing | None = None, confluence_force: Forcing | None = None,
             datum_ft: float | None = None, accelerations: bool = False,
             wind_change: Forcing | None = None,
             tables_at: tuple[float, float] | None = None) -> MotionLoads:
    """The equations of motion at one state or a batch: forces, loads, air data.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q, qdot : ndarray
        Coordinates (rad) and rates (rad/s), shape ``(2N+3,)`` or ``(B, 2N+3)``.
    t : float
        Time, s (passed to ``gust`` and ``confluence_force``).
    gust : callable, optional
        ``gust(t)`` → uniform air velocity added to the wind, (3,) ft/s (X, Y, Z).
    confluence_force : callable, optional
        ``confluence_force(t)`` → external force at C, (3,) lb (X, Y, Z).
    datum_ft : float, optional
        Altitude (ft MSL) of the anchor for wind and density; default the
        system's ground altitude.
    accelerations : bool
        Also solve M(q) q̈ = Q for q̈.
    wind_change : callable, optional
        ``wind_change(t)`` → dimensionless (3,) f: the wind at every height h becomes
        U(h)·f (X, Y, Z) instead of U(h) along +X (:mod:`tbal.tethered.wind_shifts`).
    tables_at : tuple of float, optional
        (α, β), rad: every state reads the aerodynamic tables in the intervals that hold
        these angles, extended linearly beyond them
        (:meth:`tbal.tethered.system.CoefficientTable.segment`), so that the loads have no
        kink at a grid point near them (for differentiating there); default the tables as
        they are.

    Returns
    -------
    MotionLoads
    """
    qb, qdb, _ = _pair(system, q, qdot, squeeze=False)
    c = equation_constants(system)
    ops = _One if qb.ndim == 1 else _Many
    k = _Kinematics(c, qb, ops)
    datum = system.ground_altitude_ft if datum_ft is None else float(datum_ft)
    tables = None
    if tables_at is not None:
        a0, b0 = (float(x) for x in tables_at)
        if not (np.isfinite(a0) and np.isfinite(b0)):
            raise ValueError(f"tables_at must be two finite angles (rad), got {tables_at!r}")
        tables = (system.longitudinal_table.segment(a0 / DEG),
                  system.lateral_table.segment(b0 / DEG))
    qgen, extra = _forces(c, k, qdb, t, gust, confluence_force, datum, ops, True, wind_change,
                          tables)
    acc = _solve(_mass(c, k), qgen) if accelerations else None
    return MotionLoads(generalized_forces=qgen, accelerations=acc, **extra)


def mass_matrix(system: TetheredBalloon, q: np.ndarray) -> np.ndarray:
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
    n = system.n_coordinates
    shape = np.shape(q)
    qb = _state(q, n, "q")
    mm = _mass(equation_constants(system), _Kinematics(equation_constants(system), qb,
                                                        _One if qb.ndim == 1 else _Many))
    return mm.reshape(shape + (n,))


def generalized_forces(system: TetheredBalloon, q: np.ndarray, qdot: np.ndarray, t: float = 0.0,
                       gust: Forcing | None = None, confluence_force: Forcing | None = None,
                       datum_ft: float | None = None, wind_change: Forcing | None = None) -> np.ndarray:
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
    wind_change : callable, optional
        Change of the whole wind profile, as in :func:`evaluate`.

    Returns
    -------
    ndarray
        Q, ft·lb per rad, same shape as ``q``.
    """
    qb, qdb, shape = _pair(system, q, qdot)
    c = equation_constants(system)
    ops = _One if qb.ndim == 1 else _Many
    datum = system.ground_altitude_ft if datum_ft is None else float(datum_ft)
    qgen, _ = _forces(c, _Kinematics(c, qb, ops), qdb, t, gust, confluence_force, datum, ops, False,
                      wind_change)
    return qgen.reshape(shape)


def generalized_accelerations(system: TetheredBalloon, q: np.ndarray, qdot: np.ndarray,
                              t: float = 0.0, gust: Forcing | None = None,
                              confluence_force: Forcing | None = None,
                              wind_change: Forcing | None = None) -> np.ndarray:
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
    wind_change : callable, optional
        Change of the whole wind profile, as in :func:`evaluate`.

    Returns
    -------
    ndarray
        q̈, rad/s², same shape as ``q``.
    """
    qb, qdb, shape = _pair(system, q, qdot)
    return _accelerations(equation_constants(system), qb, qdb, t, gust,
                          confluence_force, wind_change).reshape(shape)


def _accelerations(c: EquationConstants, qb: np.ndarray, qdb: np.ndarray, t: float,
                   gust: Forcing | None, confluence_force: Forcing | None,
                   wind_change: Forcing | None = None) -> np.ndarray:
    ops = _One if qb.ndim == 1 else _Many
    k = _Kinematics(c, qb, ops)
    qgen, _ = _forces(c, k, qdb, t, gust, confluence_force, c.system.ground_altitude_ft, ops, False,
                      wind_change)
    return _solve(_mass(c, k), qgen)


def state_derivative(system: TetheredBalloon, t: float, y: np.ndarray,
                     gust: Forcing | None = None,
                     confluence_force: Forcing | None = None,
                     wind_change: Forcing | None = None) -> np.ndarray:
    """First-order right-hand side for ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    t : float
        Time, s.
    y : ndarray
        State ``(q, q̇)``, shape ``(2(2N+3),)``: rad then rad/s.
    gust, confluence_force, wind_change : callable, optional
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
    out[n:] = _accelerations(equation_constants(system), y[:n], y[n:], t, gust, confluence_force,
                             wind_change)
    return out


def point_positions(system: TetheredBalloon, q: np.ndarray) -> dict[str, np.ndarray]:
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
    n = system.n_coordinates
    shape = np.shape(q)
    qb = np.atleast_2d(_state(q, n, "q", squeeze=False))
    c = equation_constants(system)
    k = _Kinematics(c, qb, _Many)
    lead = shape[:-1]
    nodes = np.zeros((qb.shape[0], system.n_links + 1, 3))
    np.cumsum(k.e.swapaxes(-1, -2) * c.lengths[:, None], axis=1, out=nodes[:, 1:])
    rot, _ = k.matrices((qb.shape[0],))
    out = {"nodes": nodes.reshape(lead + (system.n_links + 1, 3)),
           "confluence": nodes[:, -1].reshape(lead + (3,))}
    for name, p in (("cg", system.cg_ft), ("buoyancy", system.buoyancy_centre_ft),
                    ("aero", system.aero_centre_ft), ("dynamic_centre", system.dynamic_centre_pitch_ft)):
        out[name] = (nodes[:, -1] + rot @ body_point(p)).reshape(lead + (3,))
    return out
