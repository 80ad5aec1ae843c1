"""R2's chamber-density method (Figs 12-13): straight-line fits of inertia against density, SI.

Roll or knife-edge inertias measured at several vacuum-chamber densities ρ
are fitted by the straight line I(ρ) = I_vac + (dI/dρ) ρ, whose intercept is
the structure (and frame) and whose slope is the gas and apparent mass, which
both scale with ρ.  :func:`chamber_inertia` is the forward model,
:func:`fit_inertia_vs_density` the weighted fit, :func:`draw_density_tests` one
synthetic set of scattered tests and :func:`monte_carlo_density_fit` many.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd
import scipy.linalg

from ..validation import check_array, check_positive, check_range

__all__ = [
    "chamber_inertia",
    "DensityFit",
    "fit_inertia_vs_density",
    "DensityDraw",
    "draw_density_tests",
    "monte_carlo_density_fit",
]


def _pos(value, name, unit=""):
    return check_positive(value, name, unit)


def _out(x):
    return float(x) if np.ndim(x) == 0 else np.asarray(x)


def chamber_inertia(density_kg_m3: ArrayLike, inertia_vacuum_kg_m2: ArrayLike, increment_kg_m2: ArrayLike,
                    reference_density_kg_m3: ArrayLike) -> float | np.ndarray:
    """Forward model of the chamber-density method: I(ρ) = I_vac + ΔI ρ / ρ_ref.

    The inflation gas (at the chamber's pressure and temperature) and the
    apparent mass of the surrounding air both scale with the chamber density,
    so the measured inertia is a straight line in ρ (R2 Figs 12 and 13).

    Parameters
    ----------
    density_kg_m3 : float or array_like
        Chamber air density ρ, kg/m³ (≥ 0).
    inertia_vacuum_kg_m2 : float or array_like
        Inertia at ρ = 0 (structure, frame, ballast), kg m².
    increment_kg_m2 : float or array_like
        Gas-plus-apparent inertia ΔI at the reference density, kg m² (eqs 12, 18).
    reference_density_kg_m3 : float
        Density at which ``increment_kg_m2`` applies, kg/m³ (> 0).

    Returns
    -------
    float or ndarray
        I(ρ), kg m².
    """
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³")
    ref = float(_pos(reference_density_kg_m3, "reference_density_kg_m3", "kg/m³"))
    return _out(np.asarray(inertia_vacuum_kg_m2, dtype=float) + np.asarray(increment_kg_m2, dtype=float) * rho / ref)


@dataclass(frozen=True)
class DensityFit:
    """Weighted straight-line fit I(ρ) = I_vac + S ρ of chamber-density tests.

    Arrays (one entry per data set) when several data sets were fitted at once.

    Parameters
    ----------
    intercept_kg_m2 : float or ndarray
        I_vac, the inertia extrapolated to vacuum, kg m².
    slope_m5 : float or ndarray
        S = dI/dρ, kg m² per kg/m³ (= m⁵).
    intercept_se_kg_m2 : float or ndarray
        Standard error of the intercept, kg m².
    slope_se_m5 : float or ndarray
        Standard error of the slope, m⁵.
    covariance_intercept_slope : float or ndarray
        Covariance of intercept and slope, kg m² · m⁵.
    dof : int
        Degrees of freedom, number of densities − 2.
    chi2 : float or ndarray
        Weighted sum of squared residuals.
    """

    intercept_kg_m2: float | np.ndarray
    slope_m5: float | np.ndarray
    intercept_se_kg_m2: float | np.ndarray
    slope_se_m5: float | np.ndarray
    covariance_intercept_slope: float | np.ndarray
    dof: int
    chi2: float | np.ndarray

    def at(self, density_kg_m3: float) -> tuple[float | np.ndarray, float | np.ndarray]:
        """The fitted inertia at a chamber density and its standard error.

        Parameters
        ----------
        density_kg_m3 : float
            Chamber density ρ, kg/m³ (0: vacuum; 1.225: standard atmosphere).

        Returns
        -------
        value_kg_m2, se_kg_m2 : float or ndarray
            I_vac + S ρ and √(σ_I² + ρ² σ_S² + 2 ρ cov), kg m².
        """
        rho = float(check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³"))
        var = (np.asarray(self.intercept_se_kg_m2) ** 2 + rho**2 * np.asarray(self.slope_se_m5) ** 2
               + 2.0 * rho * np.asarray(self.covariance_intercept_slope))
        return _out(self.intercept_kg_m2 + self.slope_m5 * rho), _out(np.sqrt(np.maximum(var, 0.0)))

    def increment(self, density_kg_m3: float) -> tuple[float | np.ndarray, float | np.ndarray]:
        """Gas-plus-apparent inertia S ρ at a chamber density and its standard error.

        Parameters
        ----------
        density_kg_m3 : float
            Chamber density ρ, kg/m³.

        Returns
        -------
        value_kg_m2, se_kg_m2 : float or ndarray
            S ρ and ρ σ_S, kg m².
        """
        rho = float(check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³"))
        return _out(self.slope_m5 * rho), _out(self.slope_se_m5 * rho)

    def to_frame(self, reference_density_kg_m3: float = 1.225) -> pd.DataFrame:
        """Vacuum intercept, slope and the values at a reference density.

        Parameters
        ----------
        reference_density_kg_m3 : float
            Density of the "atmosphere" rows, kg/m³.

        Returns
        -------
        pandas.DataFrame
            Index: quantity; columns ``value``, ``se``, ``unit`` (first data set
            if several were fitted).
        """
        first = lambda v: float(np.ravel(v)[0])  # noqa: E731
        at, at_se = self.at(reference_density_kg_m3)
        inc, inc_se = self.increment(reference_density_kg_m3)
        rows = [("I_vac (intercept)", first(self.intercept_kg_m2), first(self.intercept_se_kg_m2), "kg m²"),
                ("dI/dρ (slope)", first(self.slope_m5), first(self.slope_se_m5), "m⁵"),
                (f"I at ρ = {reference_density_kg_m3:g} kg/m³", first(at), first(at_se), "kg m²"),
                (f"ΔI = slope × {reference_density_kg_m3:g} kg/m³", first(inc), first(inc_se), "kg m²")]
        return pd.DataFrame(rows, columns=["quantity", "value", "se", "unit"]).set_index("quantity")


def fit_inertia_vs_density(density_kg_m3: ArrayLike, inertia_kg_m2: ArrayLike,
                           sigma_kg_m2: ArrayLike | None = None) -> DensityFit:
    """Weighted least-squares straight line through chamber-density tests (R2 Figs 12-13).

    Parameters
    ----------
    density_kg_m3 : array_like
        Chamber densities ρ_i, kg/m³ (≥ 0, at least two distinct values).
    inertia_kg_m2 : array_like
        Measured inertias I_i, kg m², shape (n,) or (n, k) for k data sets
        measured at the same densities (fitted in one call).
    sigma_kg_m2 : float or array_like, optional
        1-σ uncertainty of each I_i, kg m² (scalar or shape (n,)).  Given, the
        weights are 1/σ_i² and the standard errors follow from σ alone (valid
        with two densities).  Omitted, the points are weighted equally and the
        standard errors are scaled by the residuals, which needs three or more
        densities.

    Returns
    -------
    DensityFit
        Intercept I_vac, slope dI/dρ, their standard errors and covariance.

    Raises
    ------
    ValueError
        For fewer than two distinct densities, mismatched shapes, σ ≤ 0, or no
        σ with only two densities.
    """
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³").ravel()
    y = np.asarray(inertia_kg_m2, dtype=float)
    if y.shape[0] != rho.size or y.ndim > 2:
        raise ValueError(f"inertia_kg_m2 must have shape (n,) or (n, k) with n = {rho.size} densities, "
                         f"got {y.shape}")
    if not np.all(np.isfinite(y)):
        raise ValueError("inertia_kg_m2 must be finite")
    if np.unique(rho).size < 2:
        raise ValueError("density_kg_m3 must hold at least two distinct densities")
    n = rho.size
    if sigma_kg_m2 is None:
        if n < 3:
            raise ValueError("with two densities the scatter cannot be estimated: give sigma_kg_m2")
        sig = np.ones(n)
    else:
        sig = np.broadcast_to(check_positive(sigma_kg_m2, "sigma_kg_m2", "kg m²"), (n,)).astype(float)
    a = np.column_stack([np.ones(n), rho]) / sig[:, None]
    yw = (y.T / sig).T
    coef, _, rank, _ = scipy.linalg.lstsq(a, yw)
    cov = scipy.linalg.pinvh(a.T @ a)
    resid = yw - a @ coef
    chi2 = np.sum(resid**2, axis=0)
    dof = n - 2
    scale = chi2 / dof if sigma_kg_m2 is None else np.ones_like(chi2)
    return DensityFit(
        intercept_kg_m2=_out(coef[0]), slope_m5=_out(coef[1]),
        intercept_se_kg_m2=_out(np.sqrt(cov[0, 0] * scale)), slope_se_m5=_out(np.sqrt(cov[1, 1] * scale)),
        covariance_intercept_slope=_out(cov[0, 1] * scale), dof=dof, chi2=_out(chi2))


def monte_carlo_density_fit(density_kg_m3: ArrayLike, inertia_vacuum_kg_m2: float, increment_kg_m2: float,
                            reference_density_kg_m3: float, relative_scatter: float = 0.01,
                            n_samples: int = 2000, seed: int = 0) -> pd.DataFrame:
    """Monte Carlo of the chamber-density method with scattered inertia points.

    Each point I(ρ_i) of :func:`chamber_inertia` gets normal relative scatter
    σ_i = ``relative_scatter`` · I(ρ_i); every sample is fitted with
    :func:`fit_inertia_vs_density` using those σ_i as weights.

    Parameters
    ----------
    density_kg_m3 : array_like
        Chamber densities of the tests, kg/m³ (≥ 2 distinct values).
    inertia_vacuum_kg_m2 : float
        True inertia in vacuum, kg m².
    increment_kg_m2 : float
        True gas-plus-apparent inertia at the reference density, kg m².
    reference_density_kg_m3 : float
        Reference (atmospheric) density, kg/m³.
    relative_scatter : float
        1-σ relative scatter of each inertia point (R2: below 0.01), in [0, 0.5].
    n_samples : int
        Number of samples.
    seed : int
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    pandas.DataFrame
        One row per sample: ``vacuum`` (intercept), ``increment`` (slope × ρ_ref)
        and ``reference`` (the line at ρ_ref), kg m², plus ``increment_se``,
        the fit's own standard error of the increment.
    """
    n = int(check_range(n_samples, "n_samples", 1, 10_000_000))
    s = float(check_range(relative_scatter, "relative_scatter", 0.0, 0.5))
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³").ravel()
    ref = float(_pos(reference_density_kg_m3, "reference_density_kg_m3", "kg/m³"))
    true = np.asarray(chamber_inertia(rho, inertia_vacuum_kg_m2, increment_kg_m2, ref), dtype=float).ravel()
    if np.any(true <= 0.0):
        raise ValueError("the modelled inertias must be > 0 at every density")
    rng = np.random.default_rng(seed)
    y = true[:, None] * (1.0 + s * rng.standard_normal((rho.size, n)))
    fit = fit_inertia_vs_density(rho, y, np.maximum(s, 1e-12) * true)
    inc, inc_se = fit.increment(ref)
    at, _ = fit.at(ref)
    return pd.DataFrame({"vacuum": np.atleast_1d(fit.intercept_kg_m2), "increment": np.atleast_1d(inc),
                         "reference": np.atleast_1d(at), "increment_se": np.broadcast_to(inc_se, (n,))})


@dataclass(frozen=True)
class DensityDraw:
    """One synthetic set of chamber-density tests and its fit.

    Parameters
    ----------
    density_kg_m3 : ndarray
        Chamber densities of the tests, kg/m³.
    true_kg_m2 : ndarray
        Noise-free inertias :func:`chamber_inertia`, kg m².
    measured_kg_m2 : ndarray
        The scattered "measurements", kg m².
    sigma_kg_m2 : ndarray
        1-σ uncertainty of each measurement (relative scatter × true), kg m².
    fit : DensityFit
        Weighted straight-line fit of the measurements.
    """

    density_kg_m3: np.ndarray
    true_kg_m2: np.ndarray
    measured_kg_m2: np.ndarray
    sigma_kg_m2: np.ndarray
    fit: DensityFit


def draw_density_tests(density_kg_m3: ArrayLike, inertia_vacuum_kg_m2: float, increment_kg_m2: float,
                       reference_density_kg_m3: float, relative_scatter: float, rng: np.random.Generator
) -> DensityDraw:
    """One draw of chamber-density tests with normal relative scatter, and its weighted fit.

    Parameters
    ----------
    density_kg_m3 : array_like
        Chamber densities of the tests, kg/m³ (≥ 2 distinct values).
    inertia_vacuum_kg_m2 : float
        True inertia in vacuum, kg m².
    increment_kg_m2 : float
        True gas-plus-apparent inertia at the reference density, kg m².
    reference_density_kg_m3 : float
        Reference (atmospheric) density, kg/m³.
    relative_scatter : float
        1-σ relative scatter of each point, in (0, 0.5].
    rng : numpy.random.Generator
        Source of the scatter (one standard normal per test, in order).

    Returns
    -------
    DensityDraw
        Densities, true and measured inertias, their σ and the fit.
    """
    s = float(check_range(relative_scatter, "relative_scatter", 0.0, 0.5))
    if s <= 0.0:
        raise ValueError("relative_scatter must be > 0 (it weights the fit)")
    rho = check_array(density_kg_m3, "density_kg_m3", 0.0, unit="kg/m³").ravel()
    true = np.asarray(chamber_inertia(rho, inertia_vacuum_kg_m2, increment_kg_m2, reference_density_kg_m3),
                      dtype=float).ravel()
    meas = true * (1.0 + s * rng.standard_normal(rho.size))
    sigma = s * true
    return DensityDraw(rho, true, meas, sigma, fit_inertia_vs_density(rho, meas, sigma))
