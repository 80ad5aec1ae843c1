"""Planar vortex-lattice lifting surface: steady and quasi-steady derivatives (per unit V, ρ).

A planar half-planform is described by its leading and trailing edges as
functions of the spanwise coordinate η (``x_le(η)``, ``x_te(η)``, x aft, m).
It is covered by ``n_chord`` × ``n_span`` horseshoe vortices (bound vortex at
the panel quarter chord, control point at three quarters, trailing legs
parallel to x), mirrored about η = 0 with the same (symmetric) or opposite
(antisymmetric) circulation.  The boundary condition is that the induced
normal velocity cancels a prescribed upwash ``w(x, η)`` per unit speed (the
local angle of attack): 1 for angle of attack, (x − x_ref) for pitch rate,
η (or any radial distance) for roll rate.

Loads come from Kutta–Joukowski on the bound segments, L = ρ V Γ Δη, and,
for the α̇ derivatives, from the quasi-steady unsteady-Bernoulli term
ρ ∂Δφ/∂t with Δφ the circulation accumulated along each chordwise strip
(no wake lag).  This stands in for R2's oscillatory kernel-function method
(Desmarais, unpublished), which is not available: an estimate by a
different lifting-surface method, not a reproduction of R2's program.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..validation import check_range

__all__ = ["Lattice", "build_lattice", "influence", "solve_upwash", "StripLoads"]

_FAR = 1.0e4  # length of the trailing legs, in planform lengths


@dataclass(frozen=True)
class Lattice:
    """A horseshoe-vortex lattice of one half-planform (η ≥ 0), m.

    Parameters
    ----------
    xa, ya, xb, yb : ndarray
        Bound-vortex end points (inboard a, outboard b), m.
    xc, yc : ndarray
        Control points (three-quarter panel chord, mid-strip), m.
    xm : ndarray
        Panel area centroids along x, m.
    area : ndarray
        Panel areas, m².
    strip : ndarray
        Index of each panel's chordwise strip (panels ordered LE to TE within it).
    """

    xa: np.ndarray
    ya: np.ndarray
    xb: np.ndarray
    yb: np.ndarray
    xc: np.ndarray
    yc: np.ndarray
    xm: np.ndarray
    area: np.ndarray
    strip: np.ndarray

    @property
    def dy(self) -> np.ndarray:
        """Spanwise extent of each bound vortex, m."""
        return self.yb - self.ya


def _spanwise_edges(breaks: np.ndarray, n_span: int) -> np.ndarray:
    """Cosine-spaced strip edges, refined within each interval between breaks."""
    span = breaks[-1] - breaks[0]
    out = [breaks[:1]]
    for lo, hi in zip(breaks[:-1], breaks[1:]):
        n = max(2, int(round(n_span * (hi - lo) / span)))
        t = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, n + 1)))
        out.append(lo + (hi - lo) * t[1:])
    return np.concatenate(out)


def build_lattice(x_le: Callable[[np.ndarray], np.ndarray], x_te: Callable[[np.ndarray], np.ndarray],
                  semispan_m: float, n_chord: int = 8, n_span: int = 16,
                  breaks_m: tuple[float, ...] = ()) -> Lattice:
    """Cover a half-planform with horseshoe vortices.

    Parameters
    ----------
    x_le, x_te : callable
        Leading- and trailing-edge x (m) as functions of η (m), vectorized; x_te ≥ x_le.
    semispan_m : float
        Extent of the half-planform in η, m (> 0).
    n_chord, n_span : int
        Chordwise panels per strip (1..60) and spanwise strips (2..200).
    breaks_m : tuple of float
        Interior η where an edge has a kink (strip edges are placed there), m.

    Returns
    -------
    Lattice
        The half lattice.
    """
    s = check_range(semispan_m, "semispan_m", 1e-9, np.inf, "m")
    nc = int(check_range(n_chord, "n_chord", 1, 60))
    ns = int(check_range(n_span, "n_span", 2, 200))
    brk = np.unique(np.concatenate([[0.0], [b for b in breaks_m if 0.0 < b < s], [s]]))
    edges = _spanwise_edges(brk, ns)
    ya, yb = edges[:-1], edges[1:]
    ym = 0.5 * (ya + yb)
    le_a, le_b, le_m = (np.asarray(x_le(v), float) for v in (ya, yb, ym))
    te_a, te_b, te_m = (np.asarray(x_te(v), float) for v in (ya, yb, ym))
    tol = 1e-9 * (1.0 + np.max(np.abs(np.concatenate([le_a, te_a, le_b, te_b]))))
    if np.any(te_m < le_m - tol) or np.any(te_a < le_a - tol) or np.any(te_b < le_b - tol):
        raise ValueError("x_te must not lie ahead of x_le anywhere on the planform")
    te_a, te_b, te_m = np.maximum(te_a, le_a), np.maximum(te_b, le_b), np.maximum(te_m, le_m)
    f = np.arange(nc)[:, None]  # chordwise panel index
    frac_q, frac_c, frac_m = (f + 0.25) / nc, (f + 0.75) / nc, (f + 0.5) / nc
    xa = le_a + frac_q * (te_a - le_a)
    xb = le_b + frac_q * (te_b - le_b)
    xc = le_m + frac_c * (te_m - le_m)
    xm = le_m + frac_m * (te_m - le_m)
    area = np.broadcast_to(0.5 * ((te_a - le_a) + (te_b - le_b)) * (yb - ya) / nc, xa.shape)
    strip = np.broadcast_to(np.arange(len(ya)), xa.shape)

    def flat(a):
        return np.ascontiguousarray(np.broadcast_to(a, xa.shape).T).ravel()

    return Lattice(flat(xa), flat(ya), flat(xb), flat(yb), flat(xc), flat(ym), flat(xm), flat(area),
                   flat(strip))


def _segment_w(px, py, x1, y1, x2, y2):
    """Normal (z) velocity at in-plane points P from unit vortex segments 1 → 2 (Biot–Savart)."""
    r1x, r1y = px - x1, py - y1
    r2x, r2y = px - x2, py - y2
    cross = r1x * r2y - r1y * r2x
    n1, n2 = np.hypot(r1x, r1y), np.hypot(r2x, r2y)
    r0x, r0y = x2 - x1, y2 - y1
    dot = r0x * (r1x / n1 - r2x / n2) + r0y * (r1y / n1 - r2y / n2)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.where(np.abs(cross) > 1e-12, dot / (4.0 * np.pi * cross), 0.0)
    return w


def _horseshoe_w(px, py, xa, ya, xb, yb, far):
    """Normal velocity at P from unit horseshoes: ∞ → a, a → b (bound), b → ∞."""
    return (_segment_w(px, py, xa + far, ya, xa, ya) + _segment_w(px, py, xa, ya, xb, yb)
            + _segment_w(px, py, xb, yb, xb + far, yb))


def influence(lat: Lattice, symmetry: int) -> np.ndarray:
    """Normal velocity at each control point from unit circulation on each horseshoe and its mirror.

    Parameters
    ----------
    lat : Lattice
        Half lattice.
    symmetry : {1, -1}
        Mirror circulation sign (1 symmetric, −1 antisymmetric).

    Returns
    -------
    ndarray
        (n, n) influence matrix, 1/m.
    """
    px, py = lat.xc[:, None], lat.yc[:, None]
    far = _FAR * (np.ptp(np.concatenate([lat.xa, lat.xb])) + np.max(lat.yb))
    w = _horseshoe_w(px, py, lat.xa[None], lat.ya[None], lat.xb[None], lat.yb[None], far)
    # mirror: bound vortex from (x_b, −y_b) to (x_a, −y_a), still along +y
    w += symmetry * _horseshoe_w(px, py, lat.xb[None], -lat.yb[None], lat.xa[None], -lat.ya[None], far)
    return w


@dataclass(frozen=True)
class StripLoads:
    """Loads of one half-planform for a prescribed upwash (ρ = 1, V = 1).

    Parameters
    ----------
    gamma : ndarray
        Horseshoe circulations per unit upwash, m.
    lift : ndarray
        Kutta–Joukowski lift of each bound segment, Γ Δη, m².
    phi_jump : ndarray
        Potential jump Δφ across each panel (circulation accumulated along its strip), m.
    """

    gamma: np.ndarray
    lift: np.ndarray
    phi_jump: np.ndarray


def solve_upwash(lat: Lattice, upwash: np.ndarray, symmetry: int = 1) -> StripLoads:
    """Circulations and loads for a prescribed upwash at the control points (ρ = V = 1).

    Parameters
    ----------
    lat : Lattice
        Half lattice.
    upwash : ndarray
        Local upwash over speed at each control point (the local angle of attack), rad.
    symmetry : {1, -1}
        Symmetric (1) or antisymmetric (−1) about η = 0.

    Returns
    -------
    StripLoads
        Circulation, segment lift and potential jump of the half planform.
    """
    if symmetry not in (1, -1):
        raise ValueError(f"symmetry must be 1 or -1, got {symmetry!r}")
    a = influence(lat, symmetry)
    gamma = np.linalg.solve(a, -np.asarray(upwash, float))
    lift = gamma * lat.dy
    # Δφ over a panel: the circulation of the panels ahead of it plus 3/4 of its own
    phi = np.empty_like(gamma)
    for k in np.unique(lat.strip):
        idx = np.flatnonzero(lat.strip == k)  # LE to TE
        g = gamma[idx]
        phi[idx] = np.cumsum(g) - 0.25 * g
    return StripLoads(gamma, lift, phi)
