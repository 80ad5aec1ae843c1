"""R3 tethered balloon: equilibrium and linearized longitudinal / lateral models.

The linear models are the Jacobians of the nonlinear 3-D model
(:mod:`tbal.tethered_dynamics`) at the static equilibrium::

    ALPHA q̈ + BETA q̇ + GAMMA q = Q_ext,
    ALPHA = M(q₀),  BETA = −∂Q/∂q̇,  GAMMA = −∂Q/∂q   (central differences)

split into R3's longitudinal (θ, γ₁..γ_N) and lateral (ψ, φ, σ₁..σ_N) blocks
(at the symmetric equilibrium the cross blocks vanish).  Roots, natural
frequencies and damping ratios come from python-control.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

import control
import numpy as np
import pandas as pd
from scipy import optimize

from .tethered_dynamics import (_FastKin, _Kin, _compiled, _fast_forces, _fast_mass, _forces,
                                coordinate_names, index)
from .units import DEG

if TYPE_CHECKING:  # pragma: no cover
    from .tethered_inputs import TetheredBalloon

__all__ = ["Equilibrium", "LinearModel", "equilibrium", "linearize", "longitudinal", "lateral",
           "label_mode", "nearest_mode", "link_convergence", "lateral_lag_deg",
           "confluence_offset_ne"]

_H = 1e-5  # central-difference step, rad and rad/s


@dataclass(frozen=True)
class Equilibrium:
    """Static equilibrium of the balloon on its tether in the steady wind.

    Attributes
    ----------
    q : ndarray
        Full coordinate vector (2N+3,), rad (σ = ψ = φ = 0).
    theta_rad : float
        Balloon pitch θ₀ (nose up +), rad; equals the angle of attack.
    link_elevation_rad : ndarray
        γ_r from the anchor up, rad (R3's X10(r)).
    node_downwind_ft, node_altitude_ft : ndarray
        Link end points from the anchor (N+1), ft.
    cg_downwind_ft, cg_altitude_ft : float
        Balloon centre of gravity from the anchor, ft (R3 prints −downwind as RANGE).
    tension_lb : ndarray
        Tether tension at the nodes (N+1), anchor first, lb.
    dynamic_pressure_psf : float
        q̄ at the balloon, lb/ft².
    wind_fps : float
        Wind speed at the balloon (G), ft/s.
    lift_lb, drag_lb : float
        Balloon aerodynamic lift (up) and drag (downwind), lb: the wind is horizontal.
    """

    q: np.ndarray
    theta_rad: float
    link_elevation_rad: np.ndarray
    node_downwind_ft: np.ndarray
    node_altitude_ft: np.ndarray
    cg_downwind_ft: float
    cg_altitude_ft: float
    tension_lb: np.ndarray
    dynamic_pressure_psf: float
    wind_fps: float
    lift_lb: float
    drag_lb: float

    @property
    def theta_deg(self) -> float:
        """θ₀, degrees (R3 THEO)."""
        return float(self.theta_rad / DEG)

    @property
    def link_elevation_deg(self) -> np.ndarray:
        """γ_r, degrees (R3 X10)."""
        return self.link_elevation_rad / DEG

    @property
    def r3_range_ft(self) -> float:
        """R3's RANGE: −(downwind distance of G from the anchor), ft."""
        return -self.cg_downwind_ft

    def to_frame(self) -> pd.DataFrame:
        """The equilibrium as a one-column table (R3 printout names).

        Returns
        -------
        pandas.DataFrame
            Index: quantity; column ``value``.
        """
        d = {"THEO (deg)": self.theta_deg}
        for i, g in enumerate(self.link_elevation_deg, 1):
            d[f"X10({i}) (deg)"] = float(g)
        d.update({"RANGE (ft)": self.r3_range_ft, "ALTITUDE (ft AGL)": self.cg_altitude_ft,
                  "DYPRB (lb/ft2)": self.dynamic_pressure_psf, "wind at G (ft/s)": self.wind_fps,
                  "tension at C (lb)": float(self.tension_lb[-1]),
                  "tension at anchor (lb)": float(self.tension_lb[0])})
        return pd.DataFrame({"value": d})


def _q_full(system: "TetheredBalloon", x: np.ndarray) -> np.ndarray:
    n_l = system.n_links
    q = np.zeros(system.n_coordinates)
    q[:n_l] = x[1:]
    q[2 * n_l] = x[0]
    return q


@lru_cache(maxsize=256)
def _equilibrium_cached(system: "TetheredBalloon") -> Equilibrium:
    n_l = system.n_links
    idx = index(n_l)["longitudinal"]
    datum = system.ground_altitude_ft
    n = system.n_coordinates
    c = _compiled(system)
    still = np.zeros((1, n))

    def resid(x: np.ndarray) -> np.ndarray:
        q = _q_full(system, x)[None]
        return _fast_forces(c, _FastKin(c, q), still, 0.0, None, None, datum)[0][0, idx]

    free_lift = (system.gross_lift_lb - system.balloon_weight_lb - system.payload_weight_lb
                 - system.tether_weight_lb)
    if free_lift <= 0:
        raise ValueError(f"no static equilibrium: the free lift must be positive, got "
                         f"{free_lift:.1f} lb (gross lift minus balloon, payload and tether weight)")
    x0 = np.concatenate([[0.0], np.full(n_l, 85.0 * DEG)])
    sol = optimize.root(resid, x0, method="hybr", options={"xtol": 1e-12})
    scale = system.gross_lift_lb * system.tether_length_ft
    if not sol.success or np.max(np.abs(resid(sol.x))) > 1e-7 * scale:
        raise ValueError(f"no static equilibrium found for {system.label or 'the system'}: "
                         f"{sol.message}")
    if np.any(sol.x[1:] <= 0.0) or np.any(sol.x[1:] >= np.pi):
        raise ValueError("no static equilibrium above the ground: a link elevation left "
                         "(0, 180) deg")
    q = _q_full(system, sol.x)
    k = _Kin(system, q[None])
    loads: dict = {}
    _forces(system, k, np.zeros((1, n)), 0.0, None, None, datum, loads)
    top = loads["top_force"][0]
    link = loads["link_force"][0]
    above = top + np.concatenate([np.cumsum(link[::-1], axis=0)[::-1], np.zeros((1, 3))])
    tension = np.linalg.norm(above, axis=1)
    nodes = k.nodes[0]
    g_pos = k.at(system.cg_ft)[0][0]
    f = loads["aero_force"][0]
    return Equilibrium(
        q=q, theta_rad=float(sol.x[0]), link_elevation_rad=sol.x[1:].copy(),
        node_downwind_ft=nodes[:, 0].copy(), node_altitude_ft=nodes[:, 2].copy(),
        cg_downwind_ft=float(g_pos[0]), cg_altitude_ft=float(g_pos[2]),
        tension_lb=tension, dynamic_pressure_psf=float(loads["qbar"][0]),
        wind_fps=float(loads["speed"][0]),
        lift_lb=float(f[2]), drag_lb=float(f[0]),
    )


def equilibrium(system: "TetheredBalloon") -> Equilibrium:
    """Static equilibrium: balloon pitch, link angles, positions and tensions.

    Solves Q(q, 0) = 0 for (θ, γ₁..γ_N) with σ = ψ = φ = 0 (scipy ``root``);
    the moment balance about C gives θ₀, the force balance down the chain the
    link angles.  Results are memoized per (frozen) system.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    Equilibrium

    Raises
    ------
    ValueError
        If the free lift is not positive, the solver does not converge, or a
        link would lie below the horizontal.
    """
    return _equilibrium_cached(system)


@lru_cache(maxsize=64)
def _link_mask(names: tuple[str, ...]) -> tuple[np.ndarray, bool]:
    return (np.array([n.startswith(("gamma", "sigma")) for n in names]),
            any(n.startswith("sigma") for n in names))


def _lateral_lead_deg(shape: np.ndarray, names: tuple[str, ...], scales: np.ndarray) -> float:
    """Phase (deg, (−180, 180]) by which C's lateral displacement leads the yaw.

    C's lateral displacement is Σ l_r σ_r (``scales`` of the link angles); the
    phase is that of its ratio to ψ in the eigenvector of the root with
    positive imaginary part, motion ∝ e^{st}.
    """
    link, _ = _link_mask(tuple(names))
    y_c = np.sum(np.asarray(scales)[link] * np.asarray(shape)[link])
    return float(np.angle(y_c / shape[list(names).index("psi")], deg=True))


def lateral_lag_deg(model: "LinearModel", natural_frequency: float | None = None) -> float:
    """Phase by which the lateral displacement of C lags the balloon yaw in a lateral mode.

    The one definition the book quotes: for the oscillatory root with positive
    imaginary part (motion ∝ e^{st}, Im s > 0) nearest ``natural_frequency``,
    the phase of ψ minus the phase of C's lateral displacement Σ l_r σ_r.
    Positive: the displacement peaks after the yaw.  (R3's printed phases
    belong to the eigenvector of the conjugate root, Im s < 0, whose phases
    have the opposite sign; read literally they say "leads".)

    Parameters
    ----------
    model : LinearModel
        A lateral model.
    natural_frequency : float, optional
        |s| of the wanted mode, rad/s; default the lowest-frequency
        oscillatory mode.

    Returns
    -------
    float
        Lag, degrees in (−180, 180].

    Raises
    ------
    ValueError
        For a longitudinal model or one without an oscillatory mode.
    """
    if model.kind != "lateral":
        raise ValueError(f"model must be lateral, got kind={model.kind!r}")
    m = model.modes()
    osc = m[m["imag"] > 0]
    if osc.empty:
        raise ValueError("the lateral model has no oscillatory mode")
    wn = float(osc["natural_frequency"].min()) if natural_frequency is None else float(natural_frequency)
    row = nearest_mode(m, wn, False, 1)
    shape = np.array([row[f"{c}_magnitude"] * np.exp(1j * np.radians(row[f"{c}_phase_deg"]))
                      for c in model.coordinates])
    return -_lateral_lead_deg(shape, model.coordinates, model.scales)


def confluence_offset_ne(system: "TetheredBalloon") -> tuple[float, float]:
    """Position of the confluence point C on the map, relative to the anchor.

    The N-link model is planar: the tether leans downwind along the wind at
    C's altitude.  The wind profile's ``direction_rad`` is the bearing the
    wind blows *toward*, clockwise from true north (as
    :func:`tbal.tethered_inputs.pilot_reading_wind` stores pilot-balloon
    readings); a profile without directions blows toward north.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    tuple of float
        (north, east) offset of C from the anchor, ft.
    """
    eq = equilibrium(system)
    h = system.ground_altitude_ft + float(eq.node_altitude_ft[-1])
    lo, hi = system.wind.range_ft
    a = float(system.wind.direction_rad(min(max(h, lo), hi)))
    reach = float(eq.node_downwind_ft[-1])
    return reach * float(np.cos(a)), reach * float(np.sin(a))


def label_mode(shape: np.ndarray, names: tuple[str, ...], scales: np.ndarray,
               is_real: bool) -> str:
    """A physical label for one mode from its shape.

    Each coordinate's amplitude is weighted by the displacement it causes
    (link length for a link angle, the reference length for a balloon angle).
    The tether part is described by the number of sign changes along the chain
    (0: pendulum, k: mode k+1), the balloon part by its dominant angle and its
    phase relative to the tether.

    Parameters
    ----------
    shape : ndarray
        Complex mode shape, one entry per coordinate.
    names : tuple of str
        Coordinate names (``theta``, ``psi``, ``phi``, ``gamma_r``, ``sigma_r``).
    scales : ndarray
        Displacement per radian of each coordinate, ft.
    is_real : bool
        Whether the root is real (aperiodic mode).

    Returns
    -------
    str
    """
    amp = np.abs(shape) * scales
    link, lateral = _link_mask(tuple(names))
    a_t = float(np.sqrt(np.sum(amp[link] ** 2)))
    bal_names = [n for n, lk in zip(names, link) if not lk]
    a_b = amp[~link]
    ib = int(np.argmax(a_b))
    word = {"theta": "pitch", "psi": "yaw", "phi": "roll"}
    dom = word[bal_names[ib]]
    others = [word[bal_names[j]] for j in range(len(bal_names))
              if j != ib and a_b[j] > 0.3 * a_b[ib]]
    balloon = "–".join([dom] + others)
    prefix = "aperiodic " if is_real else ""
    # tether description
    tl = shape[link]
    ref = tl[int(np.argmax(np.abs(tl)))]
    aligned = np.real(tl * np.conj(ref) / abs(ref)) if abs(ref) > 0 else np.real(tl)
    sig = aligned[np.abs(aligned) > 0.1 * np.max(np.abs(aligned))]
    changes = int(np.sum(np.diff(np.sign(sig)) != 0))
    ordinal = {1: "2nd", 2: "3rd"}
    if changes == 0:
        tether = "lateral tether pendulum" if lateral else "tether pendulum"
    else:
        tether = f"tether {ordinal.get(changes, f'{changes + 1}th')} mode"
    if a_t < 0.05 * a_b[ib]:
        return f"{prefix}balloon {balloon}"
    if a_b[ib] < 0.05 * a_t:
        return f"{prefix}{tether}"
    lead = float(np.angle(np.sum(tl * np.abs(tl)) / shape[~link][ib], deg=True))
    if lateral and changes == 0 and dom == "yaw":
        lead = _lateral_lead_deg(shape, tuple(names), scales)
        if abs(lead) < 30:
            return f"{prefix}coupled yaw–lateral, in phase"
        if abs(lead) > 150:
            return f"{prefix}coupled yaw–lateral, out of phase"
        rel = "leading" if lead > 0 else "lagging"
        return f"{prefix}coupled yaw–lateral, lateral displacement {rel} yaw by {abs(lead):.0f}°"
    if abs(lead) < 30:
        rel = "in phase"
    elif abs(lead) > 150:
        rel = "out of phase"
    else:
        rel = f"{'lagging' if lead > 0 else 'leading'} by {abs(lead):.0f}°"
    if a_b[ib] >= a_t:
        rel_t = rel.replace("lagging", "@").replace("leading", "lagging").replace("@", "leading")
        return f"{prefix}balloon {balloon}, {tether} {rel_t}"
    return f"{prefix}{tether}, balloon {balloon} {rel}"


@dataclass(frozen=True)
class LinearModel:
    """A linearized model ALPHA q̈ + BETA q̇ + GAMMA q = Q_ext.

    Attributes
    ----------
    kind : str
        ``"longitudinal"`` or ``"lateral"``.
    coordinates : tuple of str
        Coordinate names in matrix order (R3's: θ then γ₁..γ_N; ψ, φ then σ₁..σ_N).
    alpha, beta, gamma : ndarray
        Mass (slug·ft²), damping (slug·ft²/s) and stiffness (ft·lb) matrices.
    scales : ndarray
        Displacement per radian of each coordinate, ft (used to label modes).
    equilibrium : Equilibrium
        The trim the model is linearized about.
    dynamic_pressure_psf : float
        Dynamic pressure at the balloon used in the linearization, lb/ft²
        (differs from the equilibrium's only with a lateral air datum).
    """

    kind: str
    coordinates: tuple[str, ...]
    alpha: np.ndarray
    beta: np.ndarray
    gamma: np.ndarray
    scales: np.ndarray
    equilibrium: Equilibrium
    dynamic_pressure_psf: float = float("nan")
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return len(self.coordinates)

    @property
    def a_matrix(self) -> np.ndarray:
        """First-order system matrix for the state (q, q̇)."""
        if "a" not in self._cache:
            n = self.n
            ai = np.linalg.inv(self.alpha)
            a = np.zeros((2 * n, 2 * n))
            a[:n, n:] = np.eye(n)
            a[n:, :n] = -ai @ self.gamma
            a[n:, n:] = -ai @ self.beta
            self._cache["a"] = a
            self._cache["ai"] = ai
        return self._cache["a"]

    @property
    def state_space(self) -> control.StateSpace:
        """``control.StateSpace``: states (q, q̇), inputs generalized forces, outputs q.

        Returns
        -------
        control.StateSpace
        """
        if "ss" not in self._cache:
            a = self.a_matrix
            n = self.n
            b = np.vstack([np.zeros((n, n)), self._cache["ai"]])
            c = np.hstack([np.eye(n), np.zeros((n, n))])
            names = list(self.coordinates)
            self._cache["ss"] = control.ss(
                a, b, c, np.zeros((n, n)), states=names + [f"{x}_dot" for x in names],
                inputs=[f"Q_{x}" for x in names], outputs=names, name=self.kind)
        return self._cache["ss"]

    def poles(self) -> np.ndarray:
        """Roots of the characteristic equation (python-control ``poles``), 1/s.

        Returns
        -------
        ndarray of complex
        """
        return self.state_space.poles()

    def characteristic_polynomial(self, ascending: bool = True) -> np.ndarray:
        """Coefficients of det(ALPHA s² + BETA s + GAMMA).

        Parameters
        ----------
        ascending : bool
            Ascending powers of s (R3's printout order) if True.

        Returns
        -------
        ndarray
            2n + 1 real coefficients (units of det(ALPHA) times s^k).
        """
        c = np.real(np.poly(self.poles())) * np.linalg.det(self.alpha)
        return c[::-1] if ascending else c

    def modes(self) -> pd.DataFrame:
        """Roots, stability parameters, mode shapes and labels.

        Mode shapes are the coordinate parts of the eigenvectors, normalized
        to the first coordinate (θ or ψ, as R3 prints them).

        Returns
        -------
        pandas.DataFrame
            One row per root (sorted by natural frequency, the root with
            positive imaginary part first): ``real``, ``imag`` (1/s),
            ``natural_frequency``, ``damped_frequency`` (rad/s),
            ``damping_ratio``, ``time_to_half`` (s; negative = time to double),
            ``label``, and ``<coord>_magnitude``, ``<coord>_phase_deg`` per coordinate.
        """
        if "modes" in self._cache:
            return self._cache["modes"].copy()
        ss = self.state_space
        wn, zeta, poles = control.damp(ss, doprint=False)
        vals, vecs = np.linalg.eig(self.a_matrix)
        n = self.n
        # pair each python-control pole with its eigenvector
        order = np.argmin(np.abs(vals[None, :] - poles[:, None]), axis=1)
        if np.unique(order).size != order.size:
            order = np.array([int(np.argmin(np.abs(vals - p))) for p in poles])
        v = vecs[:n, order].T                                            # (2n, n)
        is_real = np.abs(poles.imag) <= 1e-12 * np.maximum(np.abs(poles), 1e-300)
        ref = v[:, :1]
        shape = np.where(np.abs(ref) > 0, v / np.where(np.abs(ref) > 0, ref, 1.0), v)
        sigma = -poles.real
        with np.errstate(divide="ignore"):
            t_half = np.where(sigma != 0, np.log(2.0) / sigma, np.inf)
        imag = np.where(is_real, 0.0, poles.imag)
        cols: dict[str, object] = {
            "real": poles.real, "imag": imag, "natural_frequency": wn,
            "damped_frequency": np.abs(imag), "damping_ratio": zeta, "time_to_half": t_half,
            "label": [label_mode(v[i], self.coordinates, self.scales, bool(is_real[i]))
                      for i in range(poles.size)]}
        for j, name in enumerate(self.coordinates):
            cols[f"{name}_magnitude"] = np.abs(shape[:, j])
            cols[f"{name}_phase_deg"] = np.angle(shape[:, j], deg=True) % 360.0
        srt = np.lexsort((-imag, wn))
        df = pd.DataFrame({k: (np.asarray(c)[srt]) for k, c in cols.items()})
        df.index.name = "root"
        self._cache["modes"] = df
        return df.copy()

    def first_modes(self) -> pd.DataFrame:
        """One row per mode (real roots, and complex pairs once with positive imag).

        Returns
        -------
        pandas.DataFrame
        """
        m = self.modes()
        return m[m["imag"] >= 0].reset_index(drop=True)

    def matrices_frame(self) -> dict[str, pd.DataFrame]:
        """ALPHA, BETA and GAMMA as labelled DataFrames.

        Returns
        -------
        dict
            ``{"ALPHA": ..., "BETA": ..., "GAMMA": ...}``.
        """
        c = list(self.coordinates)
        return {k: pd.DataFrame(m, index=c, columns=c)
                for k, m in (("ALPHA", self.alpha), ("BETA", self.beta), ("GAMMA", self.gamma))}


def linearize(system: "TetheredBalloon", q0: np.ndarray | None = None,
              datum_ft: float | None = None,
              coordinates: np.ndarray | None = None,
              trim: dict | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Linearization M(q₀), −∂Q/∂q̇, −∂Q/∂q of the 3-D model by central differences.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    q0 : ndarray, optional
        Linearization point, rad; default the equilibrium.
    datum_ft : float, optional
        Altitude datum (ft MSL) for wind and density; default the ground altitude.
    coordinates : array of int, optional
        Indices (into ``q``) of the coordinates to keep, in the order wanted;
        default all, in the order of :func:`tbal.tethered_dynamics.coordinate_names`.
    trim : dict, optional
        If given, receives ``qbar``, the dynamic pressure at ``q0`` (lb/ft²).

    Returns
    -------
    alpha, beta, gamma : ndarray
        Square matrices over ``coordinates`` (rows: equations, columns: coordinates).
    """
    n = system.n_coordinates
    q0 = equilibrium(system).q if q0 is None else np.asarray(q0, float)
    idx = np.arange(n) if coordinates is None else np.asarray(coordinates, int)
    m = idx.size
    datum = system.ground_altitude_ft if datum_ft is None else float(datum_ft)
    eye = np.zeros((m, n))
    eye[np.arange(m), idx] = _H
    qs = np.concatenate([q0 + eye, q0 - eye, np.tile(q0, (2 * m + 1, 1))])
    qds = np.concatenate([np.zeros((2 * m, n)), eye, -eye, np.zeros((1, n))])
    c = _compiled(system)
    f, qbar = _fast_forces(c, _FastKin(c, qs), qds, 0.0, None, None, datum)
    f = f[:, idx]
    gamma = -(f[:m] - f[m:2 * m]).T / (2 * _H)
    beta = -(f[2 * m:3 * m] - f[3 * m:4 * m]).T / (2 * _H)
    alpha = _fast_mass(c, _FastKin(c, q0[None]))[0][np.ix_(idx, idx)]
    if trim is not None:
        trim["qbar"] = float(qbar[-1])
    return alpha, beta, gamma


def _model(system: "TetheredBalloon", kind: str, datum_ft: float | None) -> LinearModel:
    eq = equilibrium(system)
    idx = index(system.n_links)[kind]
    trim: dict = {}
    alpha, beta, gamma = linearize(system, eq.q, datum_ft, idx, trim)
    names = coordinate_names(system.n_links)
    lengths = system.link_lengths_ft
    scales = np.empty(system.n_coordinates)
    scales[:system.n_links] = lengths
    scales[system.n_links:2 * system.n_links] = lengths
    scales[2 * system.n_links:] = system.ref_length_ft
    return LinearModel(kind, tuple(names[i] for i in idx), alpha, beta, gamma, scales[idx], eq,
                       trim["qbar"])


def nearest_mode(modes: pd.DataFrame, natural_frequency: float, real: bool,
                 imag_sign: int = 1) -> pd.Series:
    """The root of a :meth:`LinearModel.modes` table nearest a given one.

    Parameters
    ----------
    modes : pandas.DataFrame
        Output of :meth:`LinearModel.modes`.
    natural_frequency : float
        |s| of the wanted root, rad/s.
    real : bool
        Whether the wanted root is real (only roots of the same kind are considered).
    imag_sign : int
        For a complex root, the sign of its imaginary part (+1 or −1).

    Returns
    -------
    pandas.Series
        The matching row.

    Raises
    ------
    ValueError
        If the table has no root of that kind.
    """
    if imag_sign not in (1, -1):
        raise ValueError(f"imag_sign must be +1 or -1, got {imag_sign!r}")
    kind = modes["imag"] == 0 if real else np.sign(modes["imag"]) == imag_sign
    cand = modes[kind]
    if cand.empty:
        raise ValueError(f"no {'real' if real else 'complex'} root in the table")
    err = np.abs(np.log(cand["natural_frequency"].to_numpy() / natural_frequency))
    return cand.iloc[int(np.argmin(err))]


def longitudinal(system: "TetheredBalloon") -> LinearModel:
    """Linear longitudinal model, coordinates (θ, γ₁..γ_N): order 2(N+1).

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    LinearModel
    """
    return _model(system, "longitudinal", None)


def lateral(system: "TetheredBalloon") -> LinearModel:
    """Linear lateral model, coordinates (ψ, φ, σ₁..σ_N): order 2(N+2).

    The longitudinal variables stay at their equilibrium values (R3).  Wind
    and density use ``system.lateral_air_datum_ft`` when it is set.

    Parameters
    ----------
    system : TetheredBalloon
        The system.

    Returns
    -------
    LinearModel
    """
    return _model(system, "lateral", system.lateral_air_datum_ft)


def link_convergence(system: "TetheredBalloon", n_links: tuple[int, ...] = (1, 2, 3, 5, 10, 20),
                     kind: str = "longitudinal", n_modes: int = 2) -> pd.DataFrame:
    """How the lowest modes change with the number of tether links.

    Parameters
    ----------
    system : TetheredBalloon
        The system (its ``n_links`` is replaced by each value in turn).
    n_links : tuple of int
        Link counts to compare (each ≥ 1).
    kind : str
        ``"longitudinal"`` or ``"lateral"``.
    n_modes : int
        Number of lowest oscillatory modes to report.

    Returns
    -------
    pandas.DataFrame
        Index ``n_links``; columns ``mode k wn`` (rad/s) and ``mode k zeta`` for
        the k lowest complex pairs, and ``mode k label``.

    Raises
    ------
    ValueError
        For an unknown ``kind``.
    """
    if kind not in ("longitudinal", "lateral"):
        raise ValueError(f"kind must be 'longitudinal' or 'lateral', got {kind!r}")
    rows = []
    for n in n_links:
        sys_n = system.with_(n_links=int(n))
        model = longitudinal(sys_n) if kind == "longitudinal" else lateral(sys_n)
        m = model.first_modes()
        osc = m[m["imag"] > 0].sort_values("natural_frequency").head(n_modes)
        row: dict[str, object] = {"n_links": int(n)}
        for k, (_, r) in enumerate(osc.iterrows(), 1):
            row[f"mode {k} wn"] = r["natural_frequency"]
            row[f"mode {k} zeta"] = r["damping_ratio"]
            row[f"mode {k} label"] = r["label"]
        rows.append(row)
    return pd.DataFrame(rows).set_index("n_links")
