"""R3 tethered balloon: linearized longitudinal and lateral models.

The linear models are the Jacobians of the nonlinear 3-D model
(:mod:`tbal.tethered.equations`) at the static equilibrium
(:mod:`tbal.tethered.equilibrium`)::

    ALPHA q̈ + BETA q̇ + GAMMA q = Q_ext,
    ALPHA = M(q₀),  BETA = −∂Q/∂q̇,  GAMMA = −∂Q/∂q   (central differences)

BETA is extrapolated from steps h and h/2 (2 D(h/2) − D(h)): a drag quadratic in the
relative velocity, |v| v, has a zero derivative at v = 0 (calm air), where a plain central
difference returns h times its coefficient, a spurious damping (and, through its asymmetric
coupling, growth of about 1e-4 of the natural frequency); the extrapolation cancels that term
exactly and keeps second-order accuracy where the loads are smooth.

The aerodynamic tables are linear between their grid points (Table IV/V), so the loads have a
kink wherever α or β crosses one; a trim near a grid point (R1's BJ 500k trims at
α = 8.9989°, 0.0011° below the 9° point) puts the perturbed states of a difference on both
sides of it and the quotient mixes the two intervals' slopes, by an amount that depends on the
step.  Every perturbed state therefore reads the tables in the intervals that hold the trim's
α and β, extended linearly (``tables_at`` of :func:`tbal.tethered.equations.evaluate`): the
matrices are the derivatives of the model's loads at the trim, in the interval the model itself
uses there (the one below a grid point the trim sits exactly on).  With this, BETA and GAMMA
change by at most 1.1e-8 (relative to their largest entry) between steps 1e-5 and 5e-6 for
R3's printouts and R1's systems.

split into R3's longitudinal (θ, γ₁..γ_N) and lateral (ψ, φ, σ₁..σ_N) blocks
(at the symmetric equilibrium the cross blocks vanish).  Roots, natural
frequencies and damping ratios come from python-control; modes are labelled
by :mod:`tbal.tethered.modes`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import control
import numpy as np
import pandas as pd

from .equations import coordinate_names, evaluate, index, mass_matrix
from .equilibrium import Equilibrium, equilibrium
from .modes import label_mode, lateral_lead_deg, nearest_mode, time_to_half
from .system import TetheredBalloon

__all__ = ["LinearModel", "linearize", "longitudinal", "lateral", "lateral_lag_deg",
           "link_convergence", "with_munk_stiffness"]

_H = 1e-5  # central-difference step, rad and rad/s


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
            ``damping_ratio`` (NaN for a root at zero), ``time_to_half`` (s; negative =
            time to double; NaN for a neutral root, :func:`tbal.tethered.modes.is_neutral`),
            ``label``, and ``<coord>_magnitude``, ``<coord>_phase_deg`` per coordinate.
        """
        if "modes" in self._cache:
            return self._cache["modes"].copy()
        # python-control's poles; its damp() would divide a zero pole's real part by its
        # zero modulus and warn, so ζ = -Re(p)/|p| is formed here, undefined (NaN) at p = 0
        poles = self.state_space.poles()
        wn = np.abs(poles)
        zeta = np.full(poles.shape, np.nan)
        np.divide(-poles.real, wn, out=zeta, where=wn > 0)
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
        t_half = time_to_half(poles.real, wn)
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


def linearize(system: TetheredBalloon, q0: np.ndarray | None = None,
              datum_ft: float | None = None,
              coordinates: np.ndarray | None = None,
              trim: dict | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Linearization M(q₀), −∂Q/∂q̇, −∂Q/∂q of the 3-D model by central differences.

    The velocity derivatives are extrapolated from two steps, so calm air linearizes to zero
    drag damping, and every state reads the aerodynamic tables in the trim's intervals, so a
    trim beside a table grid point gets the derivative there, not a step-dependent mix of
    the slopes either side (module docstring).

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
        default all, in the order of :func:`tbal.tethered.equations.coordinate_names`.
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
    zeros = np.zeros((2 * m, n))
    qs = np.concatenate([q0 + eye, q0 - eye, np.tile(q0, (4 * m + 1, 1))])
    qds = np.concatenate([zeros, eye, -eye, eye / 2, -eye / 2, np.zeros((1, n))])
    trim_loads = evaluate(system, q0, np.zeros(n), datum_ft=datum)
    at = (float(trim_loads.alpha_rad), float(trim_loads.beta_rad))
    loads = evaluate(system, qs, qds, datum_ft=datum, tables_at=at)
    f = loads.generalized_forces[:, idx]
    gamma = -(f[:m] - f[m:2 * m]).T / (2 * _H)
    beta_h = -(f[2 * m:3 * m] - f[3 * m:4 * m]).T / (2 * _H)
    beta_h2 = -(f[4 * m:5 * m] - f[5 * m:6 * m]).T / _H
    beta = 2 * beta_h2 - beta_h  # cancels the O(h) term of |v| v at v = 0 (module docstring)
    alpha = mass_matrix(system, q0)[np.ix_(idx, idx)]
    if trim is not None:
        trim["qbar"] = float(trim_loads.dynamic_pressure_psf)
    return alpha, beta, gamma


def _model(system: TetheredBalloon, kind: str, datum_ft: float | None,
           at: Equilibrium | None = None) -> LinearModel:
    eq = equilibrium(system) if at is None else at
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
    return -lateral_lead_deg(shape, model.coordinates, model.scales)


def with_munk_stiffness(model: "LinearModel", system: TetheredBalloon) -> "LinearModel":
    """A longitudinal model with the Munk moment's stiffness added to GAMMA(θ, θ).

    R3 leaves out the Munk moment of a hull in a steady stream,
    M = ½ V² (m_z − m_x) sin 2α; its pitch stiffness at the trim is
    −V² (m_z − m_x) cos 2θ₀ (ft·lb/rad), with V the wind at the balloon and
    m_x, m_z the axial and vertical additional masses.

    Parameters
    ----------
    model : LinearModel
        A longitudinal model of ``system``.
    system : TetheredBalloon
        The system (its additional masses).

    Returns
    -------
    LinearModel
        The same model with GAMMA(θ, θ) changed.

    Raises
    ------
    ValueError
        For a lateral model.
    """
    if model.kind != "longitudinal":
        raise ValueError(f"model must be longitudinal, got kind={model.kind!r}")
    eq = model.equilibrium
    i = model.coordinates.index("theta")
    gamma = model.gamma.copy()
    gamma[i, i] -= (eq.wind_fps ** 2 * (system.added_mass_vertical_slug - system.added_mass_axial_slug)
                    * np.cos(2.0 * eq.theta_rad))
    return replace(model, gamma=gamma, _cache={})


def longitudinal(system: TetheredBalloon, at: Equilibrium | None = None) -> LinearModel:
    """Linear longitudinal model, coordinates (θ, γ₁..γ_N): order 2(N+1).

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    at : Equilibrium, optional
        The equilibrium to linearize about (e.g. from
        :func:`tbal.tethered.equilibrium.equilibrium_from`); the system's by default.

    Returns
    -------
    LinearModel
    """
    return _model(system, "longitudinal", None, at)


def lateral(system: TetheredBalloon, at: Equilibrium | None = None) -> LinearModel:
    """Linear lateral model, coordinates (ψ, φ, σ₁..σ_N): order 2(N+2).

    The longitudinal variables stay at their equilibrium values (R3).  Wind
    and density use ``system.lateral_air_datum_ft`` when it is set.

    Parameters
    ----------
    system : TetheredBalloon
        The system.
    at : Equilibrium, optional
        The equilibrium to linearize about; the system's by default.

    Returns
    -------
    LinearModel
    """
    return _model(system, "lateral", system.lateral_air_datum_ft, at)


def link_convergence(system: TetheredBalloon, n_links: tuple[int, ...] = (1, 2, 3, 5, 10, 20),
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
