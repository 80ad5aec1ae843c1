"""Per-system constants of the tethered-balloon equations of motion (R3).

:func:`equation_constants` prepares, once per frozen
:class:`~tbal.tethered.system.TetheredBalloon` (kept with it through
:meth:`~tbal.tethered.system.TetheredBalloon.derived`), the constant masks and
weights that :mod:`tbal.tethered.equations` evaluates the model with.  They are
derived quantities only: the system's own fields are read from the system.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import G0_FPS2
from .coordinates import body_point, cross_matrix
from .system import TetheredBalloon

__all__ = ["EquationConstants", "equation_constants"]

#: Gauss–Legendre points and weights on [0, 1] for 1..5 points per link.
GAUSS = {k: (0.5 * (np.polynomial.legendre.leggauss(k)[0] + 1.0),
             0.5 * np.polynomial.legendre.leggauss(k)[1]) for k in range(1, 6)}


@dataclass(frozen=True, eq=False)
class EquationConstants:
    """Per-system constants of the equations of motion (derived, never copied fields).

    Attributes
    ----------
    system : TetheredBalloon
        The system they belong to (its fields are read from there).
    lengths : ndarray
        Link lengths (N,), ft.
    w_link : ndarray
        Tether-and-payload mass weights on ``DᵀD`` (2N, 2N), slug.
    k_balloon : ndarray
        Balloon translational masses (body x, y, z) and apparent inertia (6, 6).
    c_mix : ndarray
        Rows of [ρ]× of the pitch (x, z) and yaw (y) dynamic centres (3, 3), ft.
    grav_link : ndarray
        Vertical load on the link coordinates per unit D_z (2N,), lb.
    c_gb : tuple
        W_b [ρ_G]× − L [ρ_B]× as nested tuples (3, 3), ft·lb.
    aero_point : tuple of float
        Body coordinates of A, ft.
    t_gauss, t_gauss_t : ndarray
        Velocity weights of the drag quadrature points (NG, 2N) and its transpose.
    p_gauss : ndarray
        Height weights of the quadrature points on l_r e_z,r (N, NG).
    height_links, height_body : ndarray
        Heights of the NG quadrature points and the P air-data points above
        the anchor as ``(l e_z) @ height_links + (row z of the rotation) @ height_body``,
        shapes (N, NG+P) and (3, NG+P).
    drag_weight : ndarray
        ½ C_D d w_g l_r per quadrature point (NG,), ft².
    gauss_link : ndarray of int
        Link of each quadrature point (NG,).
    link_weight : ndarray
        Weight of each link (N,), lb.
    rho_points : ndarray
        Body coordinates (3, P) of the air-data points, ft.
    points : tuple
        The same as P tuples of floats.
    i_air, i_aoa, i_side : int
        Which point gives q̄, α and β.
    wind_h, wind_v : ndarray
        The wind profile as arrays, ft MSL and ft/s.
    damping_area : float
        S_ref · c_ref · ``aero_damping_scale``, ft³.
    r3_roll_arm : bool
        Whether ``roll_side_force_arm`` is ``"r3"``.
    """

    system: TetheredBalloon
    lengths: np.ndarray
    w_link: np.ndarray
    k_balloon: np.ndarray
    c_mix: np.ndarray
    grav_link: np.ndarray
    c_gb: tuple
    aero_point: tuple
    t_gauss: np.ndarray
    t_gauss_t: np.ndarray
    p_gauss: np.ndarray
    height_links: np.ndarray
    height_body: np.ndarray
    drag_weight: np.ndarray
    gauss_link: np.ndarray
    link_weight: np.ndarray
    rho_points: np.ndarray
    points: tuple
    i_air: int
    i_aoa: int
    i_side: int
    wind_h: np.ndarray
    wind_v: np.ndarray
    damping_area: float
    r3_roll_arm: bool


def _build_constants(s: TetheredBalloon) -> EquationConstants:
    n_l = s.n_links
    lengths = s.link_lengths_ft
    link_of = np.concatenate([np.arange(n_l), np.arange(n_l)])          # link of each coord
    t = (np.arange(n_l + 1)[:, None] > link_of[None, :]).astype(float)  # node masks (N+1, 2N)
    ta, tb = t[:-1], t[1:]
    m_link = s.tether_weight_lb_per_ft * lengths / G0_FPS2
    w = (np.einsum("r,rn,rm->nm", m_link / 3.0, ta, ta)
         + np.einsum("r,rn,rm->nm", m_link / 3.0, tb, tb)
         + np.einsum("r,rn,rm->nm", m_link / 6.0, ta, tb)
         + np.einsum("r,rn,rm->nm", m_link / 6.0, tb, ta)
         + s.payload_slug * np.outer(t[-1], t[-1]))
    ixz = s.inertia_xz_slugft2
    k = np.zeros((6, 6))
    k[0, 0] = s.mass_slug + s.added_mass_axial_slug
    k[1, 1] = s.mass_slug + s.added_mass_lateral_slug
    k[2, 2] = s.mass_slug + s.added_mass_vertical_slug
    k[3:, 3:] = [[s.inertia_roll_slugft2, 0.0, -ixz], [0.0, s.inertia_pitch_slugft2, 0.0],
                 [-ixz, 0.0, s.inertia_yaw_slugft2]]
    cx_p, cx_y = cross_matrix(body_point(s.dynamic_centre_pitch_ft)), cross_matrix(body_point(s.dynamic_centre_yaw_ft))
    link_weight = s.tether_weight_lb_per_ft * lengths
    grav = (s.gross_lift_lb - s.balloon_weight_lb - s.payload_weight_lb
            - np.einsum("r,rn->n", 0.5 * link_weight, ta + tb))
    c_gb = (s.balloon_weight_lb * cross_matrix(body_point(s.cg_ft))
            - s.gross_lift_lb * cross_matrix(body_point(s.buoyancy_centre_ft)))
    s_g, w_g = GAUSS[s.tether_drag_points]
    gl = np.repeat(np.arange(n_l), s_g.size)
    sg = np.tile(s_g, n_l)
    t_gauss = (1.0 - sg)[:, None] * ta[gl] + sg[:, None] * tb[gl]
    p_gauss = (np.arange(n_l)[:, None] < gl[None, :]) + sg[None, :] * (np.arange(n_l)[:, None] == gl[None, :])
    pts = {"cg": s.cg_ft, "aero_centre": s.aero_centre_ft,
           "dynamic_centre": s.dynamic_centre_pitch_ft, "confluence": (0.0, 0.0)}
    names = list(dict.fromkeys((s.airspeed_point, s.angle_of_attack_point, s.sideslip_point)))
    rho_points = np.array([body_point(pts[nm]) for nm in names]).T
    n_p = rho_points.shape[1]
    height_links = np.hstack([p_gauss, np.ones((n_l, n_p))])
    height_body = np.hstack([np.zeros((3, p_gauss.shape[1])), rho_points])
    return EquationConstants(
        system=s, lengths=lengths, w_link=w, k_balloon=k,
        c_mix=np.array([cx_p[0], cx_y[1], cx_p[2]]), grav_link=grav,
        c_gb=tuple(tuple(r) for r in c_gb.tolist()),
        aero_point=tuple(body_point(s.aero_centre_ft).tolist()),
        t_gauss=t_gauss, t_gauss_t=np.ascontiguousarray(t_gauss.T), p_gauss=p_gauss,
        height_links=height_links, height_body=height_body,
        drag_weight=0.5 * s.tether_cd * s.tether_diameter_ft * np.tile(w_g, n_l) * lengths[gl],
        gauss_link=gl, link_weight=link_weight, rho_points=rho_points,
        points=tuple(tuple(p) for p in rho_points.T.tolist()),
        i_air=names.index(s.airspeed_point), i_aoa=names.index(s.angle_of_attack_point),
        i_side=names.index(s.sideslip_point),
        wind_h=np.asarray(s.wind.altitudes_ft, float), wind_v=np.asarray(s.wind.speeds_fps, float),
        damping_area=s.ref_area_ft2 * s.ref_length_ft * s.aero_damping_scale,
        r3_roll_arm=s.roll_side_force_arm == "r3")


def equation_constants(system: TetheredBalloon) -> EquationConstants:
    """The system's equation constants, built once and kept on the frozen system.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    EquationConstants
    """
    return system.derived("equations", _build_constants)
