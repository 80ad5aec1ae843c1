"""1962 U.S. Standard Atmosphere and helium lift.

The model is implemented from its definition (R1 Table I cites it as its
source): hydrostatic equilibrium of a perfect gas in geopotential altitude,
with the 1962 base layers

========================  ==================  ===================
geopotential base (km)    base temperature K  lapse rate (K/km)
========================  ==================  ===================
0                         288.15              -6.5
11                        216.65               0.0 (isothermal)
20                        216.65              +1.0
32                        228.65              +2.8
47                        270.65              (top of the model)
========================  ==================  ===================

Geometric altitude z converts to geopotential altitude H = r0 z / (r0 + z)
with the standard's effective Earth radius r0 = 6,356,766 m.  The model is
valid from -5 km geometric to 47 km geopotential (-16,404 ft to 155,348 ft
geometric),
which covers the tethered systems of R1-R3 and R4's float at 130,000 ft.

All public functions take geometric altitude in feet above mean sea level and
accept scalars (returning ``float``) or arrays (returning ``ndarray``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .units import FT_M, G0_FPS2, G0_MS2, PSF_PA, SLUG_FT3_KG_M3, SLUG_KG
from .validation import check_array, scalar_or_array

__all__ = [
    "R_STAR",
    "M_AIR",
    "M_HELIUM",
    "MIN_ALTITUDE_FT",
    "MAX_ALTITUDE_FT",
    "geopotential_altitude_m",
    "temperature",
    "pressure",
    "density",
    "density_ratio",
    "sea_level_density",
    "helium_unit_lift",
    "gas_density",
    "indicated_airspeed",
    "viscosity",
    "reynolds_number",
]

#: universal gas constant used by the 1962 standard, J/(kmol K).
R_STAR: float = 8314.32
#: molecular mass of sea-level air, kg/kmol.
M_AIR: float = 28.9644
#: molecular mass of helium, kg/kmol.
M_HELIUM: float = 4.0026
#: effective Earth radius of the 1962 standard, m.
_R0_M: float = 6356766.0
_P0_PA: float = 101325.0
_T0_K: float = 288.15
_G0M_PER_RM: float = G0_MS2 * M_AIR / R_STAR  # K/m

# geopotential base altitudes (m) and lapse rates (K/m)
_Z_MIN_M = -5000.0  # geometric
_H_BASE = np.array([_R0_M * _Z_MIN_M / (_R0_M + _Z_MIN_M), 11000.0, 20000.0, 32000.0])
_LAPSE = np.array([-0.0065, 0.0, 0.0010, 0.0028])
_H_TOP_M = 47000.0


def _layer_bases() -> tuple[np.ndarray, np.ndarray]:
    """Base temperature and pressure of each layer, integrated up from sea level."""
    t_base = np.empty(4)
    p_base = np.empty(4)
    # the first layer is referenced to sea level (H = 0)
    t_base[0] = _T0_K + _LAPSE[0] * (_H_BASE[0] - 0.0)
    p_base[0] = _P0_PA * (t_base[0] / _T0_K) ** (-_G0M_PER_RM / _LAPSE[0])
    for i in range(1, 4):
        dh = _H_BASE[i] - _H_BASE[i - 1]
        t_base[i] = t_base[i - 1] + _LAPSE[i - 1] * dh
        if _LAPSE[i - 1] == 0.0:
            p_base[i] = p_base[i - 1] * np.exp(-_G0M_PER_RM * dh / t_base[i - 1])
        else:
            p_base[i] = p_base[i - 1] * (t_base[i] / t_base[i - 1]) ** (
                -_G0M_PER_RM / _LAPSE[i - 1]
            )
    return t_base, p_base


_T_BASE, _P_BASE = _layer_bases()

#: lowest geometric altitude of the model, ft.
MIN_ALTITUDE_FT: float = _R0_M * _H_BASE[0] / (_R0_M - _H_BASE[0]) / FT_M
#: highest geometric altitude of the model, ft.
MAX_ALTITUDE_FT: float = _R0_M * _H_TOP_M / (_R0_M - _H_TOP_M) / FT_M


def _altitude(altitude_ft: ArrayLike) -> np.ndarray:
    return check_array(
        altitude_ft, "altitude_ft", MIN_ALTITUDE_FT, MAX_ALTITUDE_FT, unit="ft"
    )


def geopotential_altitude_m(altitude_ft: ArrayLike) -> float | np.ndarray:
    """Geopotential altitude of a geometric altitude.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Geopotential altitude, m' (geopotential metres).
    """
    z = _altitude(altitude_ft) * FT_M
    return scalar_or_array(_R0_M * z / (_R0_M + z), altitude_ft)


def _state_si(altitude_ft: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Temperature (K) and pressure (Pa) at geometric altitude (ft)."""
    z = _altitude(altitude_ft) * FT_M
    h = _R0_M * z / (_R0_M + z)
    layer = np.clip(np.searchsorted(_H_BASE, h, side="right") - 1, 0, 3)
    lapse = _LAPSE[layer]
    t_b = _T_BASE[layer]
    p_b = _P_BASE[layer]
    dh = h - _H_BASE[layer]
    t = t_b + lapse * dh
    iso = lapse == 0.0
    safe_lapse = np.where(iso, 1.0, lapse)
    p_grad = p_b * (t / t_b) ** (-_G0M_PER_RM / safe_lapse)
    p_iso = p_b * np.exp(-_G0M_PER_RM * dh / t_b)
    p = np.where(iso, p_iso, p_grad)
    return t, p


def temperature(altitude_ft: ArrayLike) -> float | np.ndarray:
    """Air temperature of the 1962 U.S. Standard Atmosphere.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft
        (valid from ``MIN_ALTITUDE_FT`` to ``MAX_ALTITUDE_FT``).

    Returns
    -------
    float or ndarray
        Temperature, K.

    Raises
    ------
    ValueError
        If an altitude is non-numeric, not finite or outside the valid range.
    """
    t, _ = _state_si(altitude_ft)
    return scalar_or_array(t, altitude_ft)


def pressure(altitude_ft: ArrayLike) -> float | np.ndarray:
    """Static pressure of the 1962 U.S. Standard Atmosphere.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Pressure, lb/ft².
    """
    _, p = _state_si(altitude_ft)
    return scalar_or_array(p / PSF_PA, altitude_ft)


def _density_si(altitude_ft: ArrayLike) -> np.ndarray:
    t, p = _state_si(altitude_ft)
    return p * M_AIR / (R_STAR * t)


def density(altitude_ft: ArrayLike) -> float | np.ndarray:
    """Air density of the 1962 U.S. Standard Atmosphere.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Density, slug/ft³.
    """
    return scalar_or_array(_density_si(altitude_ft) / SLUG_FT3_KG_M3, altitude_ft)


def sea_level_density() -> float:
    """Sea-level density of the standard, slug/ft³ (1.225 kg/m³).

    Returns
    -------
    float
        Density at zero altitude, slug/ft³.
    """
    return float(density(0.0))


def density_ratio(altitude_ft: ArrayLike) -> float | np.ndarray:
    """Ratio of the density at altitude to the sea-level density, σ = ρ/ρ0.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Density ratio, dimensionless.
    """
    rho = _density_si(altitude_ft)
    return scalar_or_array(rho / float(_density_si(0.0)), altitude_ft)


def _purity(purity: ArrayLike) -> np.ndarray:
    return check_array(purity, "purity", 0.0, 1.0, lo_open=True)


def gas_density(altitude_ft: ArrayLike, purity: ArrayLike = 1.0) -> float | np.ndarray:
    """Density of the inflation gas (helium with a fraction of air) at ambient p, T.

    The gas is a mixture of helium (mole fraction ``purity``) and air
    (``1 - purity``) at the pressure and temperature of the surrounding air.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.
    purity : float or array_like
        Helium volume (mole) fraction, in (0, 1].

    Returns
    -------
    float or ndarray
        Gas density, slug/ft³.
    """
    p = _purity(purity)
    rho_air = _density_si(altitude_ft) / SLUG_FT3_KG_M3
    molar = p * M_HELIUM + (1.0 - p) * M_AIR
    result = rho_air * molar / M_AIR
    like = np.broadcast_arrays(np.asarray(altitude_ft, dtype=float), p)[0]
    return scalar_or_array(result, like)


def helium_unit_lift(altitude_ft: ArrayLike, purity: ArrayLike = 1.0) -> float | np.ndarray:
    """Unit lift of the inflation gas: weight density of air minus that of the gas.

    The gas is at ambient pressure and temperature (no superheat or
    superpressure), so the unit lift is
    ``ρ g · purity · (1 − M_He / M_air)`` — the constant 0.862 of R1's list
    of symbols is ``1 − 4.0026/28.9644 = 0.8618`` for pure helium.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.
    purity : float or array_like
        Helium volume (mole) fraction, in (0, 1].

    Returns
    -------
    float or ndarray
        Unit lift, lb/ft³.

    Raises
    ------
    ValueError
        If ``purity`` is outside (0, 1] or the altitude outside the model.
    """
    p = _purity(purity)
    rho_air = _density_si(altitude_ft) / SLUG_FT3_KG_M3
    result = rho_air * G0_FPS2 * p * (1.0 - M_HELIUM / M_AIR)
    like = np.broadcast_arrays(np.asarray(altitude_ft, dtype=float), p)[0]
    return scalar_or_array(result, like)


def indicated_airspeed(true_airspeed: ArrayLike, altitude_ft: ArrayLike) -> float | np.ndarray:
    """Sea-level (indicated, equivalent) airspeed of a true airspeed at altitude.

    ``IAS = TAS · √(ρ/ρ0)``: the speed at sea-level density with the same
    dynamic pressure, as in R1 Table VI.

    Parameters
    ----------
    true_airspeed : float or array_like
        True airspeed (≥ 0), any speed unit.
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Indicated airspeed, same unit as ``true_airspeed``.
    """
    v = check_array(true_airspeed, "true_airspeed", 0.0, np.inf)
    sigma = np.asarray(density_ratio(altitude_ft))
    out = v * np.sqrt(sigma)
    like = np.broadcast_arrays(v, sigma)[0]
    return scalar_or_array(out, like if np.ndim(true_airspeed) or np.ndim(altitude_ft) else 0.0)


#: Sutherland constants of the 1962 standard for air: β (kg/(m s K^½)) and S (K).
_SUTHERLAND_BETA: float = 1.458e-6
_SUTHERLAND_S_K: float = 110.4


def viscosity(altitude_ft: ArrayLike) -> float | np.ndarray:
    """Dynamic viscosity of air, Sutherland's law of the 1962 standard.

    ``μ = β T^{3/2} / (T + S)`` with β = 1.458e-6 kg/(m s K^½) and S = 110.4 K.

    Parameters
    ----------
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Dynamic viscosity, slug/(ft s) (= lb s/ft²).
    """
    t, _ = _state_si(altitude_ft)
    mu_si = _SUTHERLAND_BETA * t**1.5 / (t + _SUTHERLAND_S_K)
    return scalar_or_array(mu_si * FT_M / SLUG_KG, altitude_ft)


def reynolds_number(
    speed_fps: ArrayLike, length_ft: ArrayLike, altitude_ft: ArrayLike
) -> float | np.ndarray:
    """Reynolds number ``ρ V l / μ`` in the standard atmosphere.

    Parameters
    ----------
    speed_fps : float or array_like
        Speed (≥ 0), ft/s.
    length_ft : float or array_like
        Reference length (> 0), ft — e.g. a cable diameter or a hull length.
    altitude_ft : float or array_like
        Geometric altitude above mean sea level, ft.

    Returns
    -------
    float or ndarray
        Reynolds number, dimensionless.
    """
    v = check_array(speed_fps, "speed_fps", 0.0, np.inf, unit="ft/s")
    ell = check_array(length_ft, "length_ft", 0.0, np.inf, lo_open=True, unit="ft")
    rho = np.asarray(density(altitude_ft))
    mu = np.asarray(viscosity(altitude_ft))
    out = rho * v * ell / mu
    return scalar_or_array(out, out if out.ndim else 0.0)
