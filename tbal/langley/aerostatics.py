"""R2 aerostatic properties from two restrained-balloon tests (eqs 1-7), SI units.

Test 1 (R2 Fig. 3): the balloon is inflated with helium and held down by a
cable at the nose (tension ``F1``) and one at the tail (``F2``).  Test 2
(Fig. 4): inflated with air at a small over-pressure and held up by cables at
the nose (``F3``) and tail (``F4``).  From the two tests and the structural
weight ``W_s`` (the deflated balloon on a scale) follow the buoyancy ``B``, the
hull volume ``V_b`` and gas mass ``m_g`` (perfect-gas law), the negative
buoyancy ``F_B`` of the inflation air, and the distances from the nose of the
structural centre of mass ``a`` and of the centre of buoyancy ``b``.

``B`` is the *net* lift of the gas (displaced air minus gas weight), as R2's
eq. 2 defines it.  Gas and ambient air are at the same temperature.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..atmosphere import M_AIR, M_HELIUM, R_STAR
from ..units import G0_MS2
from ..validation import check_array, check_positive, check_range, scalar_or_array

__all__ = [
    "STANDARD_PRESSURE_PA",
    "STANDARD_TEMPERATURE_K",
    "gas_constant",
    "gas_density",
    "buoyancy_from_tensions",
    "hull_volume",
    "gas_mass",
    "air_negative_buoyancy",
    "centers_of_mass_and_buoyancy",
    "AerostaticTests",
    "AerostaticProperties",
    "aerostatic_properties",
    "synthesize_aerostatic_tests",
    "net_buoyancy",
    "matching_temperature",
    "reference_area",
    "volume_of_gas_mass",
]

#: sea-level pressure of the standard atmosphere, Pa.
STANDARD_PRESSURE_PA: float = 101325.0
#: sea-level temperature of the standard atmosphere, K.
STANDARD_TEMPERATURE_K: float = 288.15


def gas_constant(molar_mass_kg_kmol: float = M_AIR) -> float:
    """Engineering gas constant R̄ = R*/M̄.

    Parameters
    ----------
    molar_mass_kg_kmol : float
        Mean molecular weight of the gas, kg/kmol.

    Returns
    -------
    float
        Gas constant, J/(K kg).
    """
    m = float(check_positive(molar_mass_kg_kmol, "molar_mass_kg_kmol", "kg/kmol"))
    return R_STAR / m


def gas_density(
    pressure_pa: float | np.ndarray = STANDARD_PRESSURE_PA,
    temperature_k: float | np.ndarray = STANDARD_TEMPERATURE_K,
    molar_mass_kg_kmol: float = M_HELIUM,
) -> float | np.ndarray:
    """Perfect-gas density p / (R̄ T).

    Parameters
    ----------
    pressure_pa : float or array_like
        Absolute pressure, Pa.
    temperature_k : float or array_like
        Absolute temperature, K.
    molar_mass_kg_kmol : float
        Mean molecular weight, kg/kmol (default helium).

    Returns
    -------
    float or ndarray
        Density, kg/m³.
    """
    p = check_positive(pressure_pa, "pressure_pa", "Pa")
    t = check_positive(temperature_k, "temperature_k", "K")
    return scalar_or_array(p / (gas_constant(molar_mass_kg_kmol) * t), p * t)


def buoyancy_from_tensions(
    f1_n: float | np.ndarray, f2_n: float | np.ndarray, structural_weight_n: float | np.ndarray
) -> float | np.ndarray:
    """Net buoyancy of the helium-filled balloon, R2 eq. 1: B = F1 + F2 + W_s.

    Parameters
    ----------
    f1_n, f2_n : float or array_like
        Tensions in the nose and tail restraining cables, test 1, N.
    structural_weight_n : float or array_like
        Structural weight W_s, N.

    Returns
    -------
    float or ndarray
        Buoyancy B, N.
    """
    f1 = check_array(f1_n, "f1_n", 0.0, unit="N")
    f2 = check_array(f2_n, "f2_n", 0.0, unit="N")
    w = check_positive(structural_weight_n, "structural_weight_n", "N")
    return scalar_or_array(f1 + f2 + w, f1 + f2 + w)


def hull_volume(
    buoyancy_n: float | np.ndarray,
    ambient_pressure_pa: float = STANDARD_PRESSURE_PA,
    gas_pressure_pa: float | None = None,
    temperature_k: float = STANDARD_TEMPERATURE_K,
    gas_molar_mass_kg_kmol: float = M_HELIUM,
    g_ms2: float = G0_MS2,
) -> float | np.ndarray:
    """Hull volume from the net buoyancy, R2 eq. 2 (perfect-gas law).

    V_b = B / [(1 − (p_g / p_e)(R̄_e / R̄_g)) g p_e / (R̄_e T)].

    Parameters
    ----------
    buoyancy_n : float or array_like
        Net buoyancy B, N.
    ambient_pressure_pa : float
        Ambient pressure p_e, Pa.
    gas_pressure_pa : float, optional
        Absolute gas pressure p_g, Pa (default: equal to ``ambient_pressure_pa``).
    temperature_k : float
        Temperature of gas and air, K.
    gas_molar_mass_kg_kmol : float
        Molecular weight of the inflation gas, kg/kmol.
    g_ms2 : float
        Acceleration of gravity, m/s².

    Returns
    -------
    float or ndarray
        Volume V_b, m³.

    Raises
    ------
    ValueError
        If the gas is not lighter than the displaced air.
    """
    b = check_positive(buoyancy_n, "buoyancy_n", "N")
    pe = float(check_positive(ambient_pressure_pa, "ambient_pressure_pa", "Pa"))
    pg = pe if gas_pressure_pa is None else float(check_positive(gas_pressure_pa, "gas_pressure_pa", "Pa"))
    t = float(check_positive(temperature_k, "temperature_k", "K"))
    g = float(check_positive(g_ms2, "g_ms2", "m/s²"))
    re, rg = gas_constant(M_AIR), gas_constant(gas_molar_mass_kg_kmol)
    factor = (1.0 - pg / pe * re / rg) * g * pe / (re * t)
    if factor <= 0.0:
        raise ValueError(
            "gas_pressure_pa and gas_molar_mass_kg_kmol give a gas no lighter than air; "
            "need (p_g/p_e)(M_g/M_air) < 1"
        )
    return scalar_or_array(b / factor, b)


def gas_mass(volume_m3: float | np.ndarray, gas_density_kg_m3: float) -> float | np.ndarray:
    """Mass of the inflation gas, R2 eq. 3: m_g = ρ_g V_b.

    Parameters
    ----------
    volume_m3 : float or array_like
        Hull volume, m³.
    gas_density_kg_m3 : float
        Gas density at standard conditions, kg/m³ (see :func:`gas_density`).

    Returns
    -------
    float or ndarray
        Gas mass, kg.
    """
    v = check_positive(volume_m3, "volume_m3", "m³")
    rho = float(check_positive(gas_density_kg_m3, "gas_density_kg_m3", "kg/m³"))
    return scalar_or_array(rho * v, v)


def air_negative_buoyancy(
    volume_m3: float | np.ndarray,
    overpressure_pa: float,
    temperature_k: float = STANDARD_TEMPERATURE_K,
    g_ms2: float = G0_MS2,
) -> float | np.ndarray:
    """Negative buoyancy of over-pressured inflation air, F_B = g V_b (p_g − p_e)/(R̄_e T).

    Parameters
    ----------
    volume_m3 : float or array_like
        Hull volume, m³.
    overpressure_pa : float
        Gas pressure above ambient p_g − p_e, Pa (≥ 0).
    temperature_k : float
        Temperature of the air inside and outside, K.
    g_ms2 : float
        Acceleration of gravity, m/s².

    Returns
    -------
    float or ndarray
        F_B, N (downward).
    """
    v = check_positive(volume_m3, "volume_m3", "m³")
    dp = float(check_array(overpressure_pa, "overpressure_pa", 0.0, unit="Pa"))
    t = float(check_positive(temperature_k, "temperature_k", "K"))
    g = float(check_positive(g_ms2, "g_ms2", "m/s²"))
    return scalar_or_array(g * v * dp / (gas_constant(M_AIR) * t), v)


def centers_of_mass_and_buoyancy(
    f2_n: float | np.ndarray,
    f4_n: float | np.ndarray,
    buoyancy_n: float | np.ndarray,
    negative_buoyancy_n: float | np.ndarray,
    structural_weight_n: float | np.ndarray,
    length_m: float,
) -> tuple[float | np.ndarray, float | np.ndarray]:
    """Structural centre of mass a and centre of buoyancy b, R2 eqs 6 and 7.

    Parameters
    ----------
    f2_n : float or array_like
        Tail-cable tension of the helium test (pulling down), N.
    f4_n : float or array_like
        Tail-cable tension of the air test (holding up), N.
    buoyancy_n : float or array_like
        Net buoyancy B of the helium test, N.
    negative_buoyancy_n : float or array_like
        Negative buoyancy F_B of the inflation air, N.
    structural_weight_n : float or array_like
        Structural weight W_s, N.
    length_m : float
        Distance c̄ from the nose to the tail cables (balloon length), m.

    Returns
    -------
    a_m, b_m : float or ndarray
        Distances from the nose of the structural centre of mass and of the
        centre of buoyancy, m.
    """
    f2 = check_array(f2_n, "f2_n", 0.0, unit="N")
    f4 = check_array(f4_n, "f4_n", 0.0, unit="N")
    b = check_positive(buoyancy_n, "buoyancy_n", "N")
    fb = check_array(negative_buoyancy_n, "negative_buoyancy_n", 0.0, unit="N")
    w = check_positive(structural_weight_n, "structural_weight_n", "N")
    c = float(check_positive(length_m, "length_m", "m"))
    a_m = c * (b * f4 - fb * f2) / (w * (b + fb))
    b_m = c * (f2 + f4) / (b + fb)
    like = f2 + f4 + b + fb + w
    return scalar_or_array(a_m, like), scalar_or_array(b_m, like)


@dataclass(frozen=True)
class AerostaticTests:
    """Measurements of R2's two aerostatic tests (SI).

    Parameters
    ----------
    structural_weight_n : float
        Weight of the deflated balloon W_s, N.
    f1_n, f2_n : float
        Nose and tail cable tensions, helium test, N.
    f3_n, f4_n : float
        Nose and tail cable tensions, air test, N.
    length_m : float
        Balloon length c̄ (nose to tail cable), m.
    temperature_k : float
        Test temperature of gas and air, K.
    ambient_pressure_pa : float
        Ambient pressure, Pa.
    helium_overpressure_pa : float
        Helium pressure above ambient in the helium test, Pa.
    air_overpressure_pa : float
        Air pressure above ambient in the air test, Pa.
    """

    structural_weight_n: float
    f1_n: float
    f2_n: float
    f3_n: float
    f4_n: float
    length_m: float
    temperature_k: float = STANDARD_TEMPERATURE_K
    ambient_pressure_pa: float = STANDARD_PRESSURE_PA
    helium_overpressure_pa: float = 0.0
    air_overpressure_pa: float = 0.0


@dataclass(frozen=True)
class AerostaticProperties:
    """R2 Table II quantities (SI).

    Parameters
    ----------
    buoyancy_n : float
        Net buoyancy B, N.
    volume_m3 : float
        Hull volume V_b, m³.
    gas_mass_kg : float
        Helium mass m_g at standard conditions, kg.
    negative_buoyancy_n : float
        Negative buoyancy F_B of the inflation air, N.
    structural_weight_n : float
        W_s, N.
    a_m : float
        Nose to structural centre of mass, m.
    b_m : float
        Nose to centre of buoyancy, m.
    length_m : float
        c̄, m.
    """

    buoyancy_n: float
    volume_m3: float
    gas_mass_kg: float
    negative_buoyancy_n: float
    structural_weight_n: float
    a_m: float
    b_m: float
    length_m: float

    def to_frame(self) -> pd.DataFrame:
        """The properties as a one-column table in R2 Table II's units.

        Returns
        -------
        pandas.DataFrame
            Index: quantity; columns ``value``, ``unit``.
        """
        rows = [
            ("buoyancy B", self.buoyancy_n, "N"),
            ("center of buoyancy b", self.b_m, "m"),
            ("mass of inflation gas m_g", self.gas_mass_kg, "kg"),
            ("reference length c̄", self.length_m, "m"),
            ("structural center of mass a", self.a_m, "m"),
            ("structural weight W_s", self.structural_weight_n, "N"),
            ("volume V_b", self.volume_m3, "m³"),
            ("negative buoyancy of air F_B", self.negative_buoyancy_n, "N"),
        ]
        return pd.DataFrame(rows, columns=["quantity", "value", "unit"]).set_index("quantity")


def aerostatic_properties(
    tests: AerostaticTests, standard_gas_density_kg_m3: float | None = None
) -> AerostaticProperties:
    """Evaluate R2 eqs 1-7 on the two tests' measurements.

    Parameters
    ----------
    tests : AerostaticTests
        Measured tensions, weight and test conditions.
    standard_gas_density_kg_m3 : float, optional
        ρ_g of eq. 3, kg/m³ (default: helium at 101,325 Pa and 288.15 K).

    Returns
    -------
    AerostaticProperties
        B, V_b, m_g, F_B, a, b.
    """
    rho_g = (
        float(gas_density()) if standard_gas_density_kg_m3 is None else standard_gas_density_kg_m3
    )
    b = float(buoyancy_from_tensions(tests.f1_n, tests.f2_n, tests.structural_weight_n))
    pe = tests.ambient_pressure_pa
    v = float(hull_volume(b, pe, pe + tests.helium_overpressure_pa, tests.temperature_k))
    fb = float(air_negative_buoyancy(v, tests.air_overpressure_pa, tests.temperature_k))
    a_m, b_m = centers_of_mass_and_buoyancy(
        tests.f2_n, tests.f4_n, b, fb, tests.structural_weight_n, tests.length_m
    )
    return AerostaticProperties(
        buoyancy_n=b,
        volume_m3=v,
        gas_mass_kg=float(gas_mass(v, rho_g)),
        negative_buoyancy_n=fb,
        structural_weight_n=float(tests.structural_weight_n),
        a_m=float(a_m),
        b_m=float(b_m),
        length_m=float(tests.length_m),
    )


def synthesize_aerostatic_tests(
    volume_m3: float,
    structural_weight_n: float,
    a_m: float,
    b_m: float,
    length_m: float,
    temperature_k: float = STANDARD_TEMPERATURE_K,
    ambient_pressure_pa: float = STANDARD_PRESSURE_PA,
    helium_overpressure_pa: float = 0.0,
    air_overpressure_pa: float = 0.0,
) -> AerostaticTests:
    """Forward model: the cable tensions the two tests would measure.

    Parameters
    ----------
    volume_m3 : float
        Hull volume, m³.
    structural_weight_n : float
        W_s, N.
    a_m, b_m : float
        Nose to structural centre of mass and to centre of buoyancy, m.
    length_m : float
        c̄ (nose to tail cable), m.
    temperature_k : float
        Test temperature, K.
    ambient_pressure_pa : float
        Ambient pressure, Pa.
    helium_overpressure_pa, air_overpressure_pa : float
        Gas pressures above ambient in the two tests, Pa.

    Returns
    -------
    AerostaticTests
        Tensions F1-F4 consistent with the properties.

    Raises
    ------
    ValueError
        If a restraining cable would have to push (negative tension).
    """
    v = float(check_positive(volume_m3, "volume_m3", "m³"))
    w = float(check_positive(structural_weight_n, "structural_weight_n", "N"))
    c = float(check_positive(length_m, "length_m", "m"))
    a = float(check_range(a_m, "a_m", 0.0, c, "m"))
    bb = float(check_range(b_m, "b_m", 0.0, c, "m"))
    pe, t, g = ambient_pressure_pa, temperature_k, G0_MS2
    buoy = float(net_buoyancy(v, pe, t, helium_overpressure_pa, g_ms2=g))
    fb = float(air_negative_buoyancy(v, air_overpressure_pa, t))
    f2 = (bb * buoy - a * w) / c
    f1 = buoy - w - f2
    f4 = (a * w + bb * fb) / c
    f3 = w + fb - f4
    for name, f in (("f1", f1), ("f2", f2), ("f3", f3), ("f4", f4)):
        if f < 0.0:
            raise ValueError(
                f"cable {name} would need negative tension ({f:.3g} N): a_m and b_m must lie "
                "between the cables with the buoyancy able to lift the structure"
            )
    return AerostaticTests(w, f1, f2, f3, f4, c, t, pe, helium_overpressure_pa, air_overpressure_pa)



def net_buoyancy(
    volume_m3: float | np.ndarray,
    ambient_pressure_pa: float | np.ndarray = STANDARD_PRESSURE_PA,
    temperature_k: float | np.ndarray = STANDARD_TEMPERATURE_K,
    gas_overpressure_pa: float = 0.0,
    gas_molar_mass_kg_kmol: float = M_HELIUM,
    g_ms2: float = G0_MS2,
) -> float | np.ndarray:
    """Net buoyancy of a gas-filled hull, B = (ρ_air − ρ_gas) g V_b (perfect-gas law, R2 eq. 2).

    Parameters
    ----------
    volume_m3 : float or array_like
        Hull volume V_b, m³.
    ambient_pressure_pa : float or array_like
        Ambient pressure p_e, Pa.
    temperature_k : float or array_like
        Temperature of gas and air, K.
    gas_overpressure_pa : float
        Gas pressure above ambient p_g − p_e, Pa (≥ 0).
    gas_molar_mass_kg_kmol : float
        Molecular weight of the inflation gas, kg/kmol (default helium).
    g_ms2 : float
        Acceleration of gravity, m/s².

    Returns
    -------
    float or ndarray
        B, N (broadcast over the array inputs).
    """
    v = check_positive(volume_m3, "volume_m3", "m³")
    pe = check_positive(ambient_pressure_pa, "ambient_pressure_pa", "Pa")
    t = check_positive(temperature_k, "temperature_k", "K")
    dp = float(check_array(gas_overpressure_pa, "gas_overpressure_pa", 0.0, unit="Pa"))
    g = float(check_positive(g_ms2, "g_ms2", "m/s²"))
    rho_air = gas_density(pe, t, M_AIR)
    rho_gas = gas_density(pe + dp, t, gas_molar_mass_kg_kmol)
    out = (rho_air - rho_gas) * g * v
    return scalar_or_array(np.asarray(out), v * pe * t)


def matching_temperature(
    volume_m3: float,
    buoyancy_n: float,
    ambient_pressure_pa: float = STANDARD_PRESSURE_PA,
    gas_overpressure_pa: float = 0.0,
    gas_molar_mass_kg_kmol: float = M_HELIUM,
    g_ms2: float = G0_MS2,
) -> float:
    """Test temperature at which a hull volume gives a stated net buoyancy.

    Both gas densities scale as 1/T at fixed pressures, so B(T) = B(1 K)/T and
    T = B(1 K)/B (R2 does not state its test temperature).

    Parameters
    ----------
    volume_m3 : float
        Hull volume V_b, m³.
    buoyancy_n : float
        Net buoyancy B, N (> 0).
    ambient_pressure_pa : float
        Ambient pressure, Pa.
    gas_overpressure_pa : float
        Gas pressure above ambient, Pa.
    gas_molar_mass_kg_kmol : float
        Molecular weight of the inflation gas, kg/kmol.
    g_ms2 : float
        Acceleration of gravity, m/s².

    Returns
    -------
    float
        Temperature, K.
    """
    b = float(check_positive(buoyancy_n, "buoyancy_n", "N"))
    b1 = float(net_buoyancy(volume_m3, ambient_pressure_pa, 1.0, gas_overpressure_pa, gas_molar_mass_kg_kmol, g_ms2))
    if b1 <= 0.0:
        raise ValueError("the gas is not lighter than air at these pressures: no temperature gives buoyancy_n")
    return b1 / b


def reference_area(volume_m3: float | np.ndarray) -> float | np.ndarray:
    """R2's reference area for the aerodynamic coefficients, S = V_b^(2/3).

    Parameters
    ----------
    volume_m3 : float or array_like
        Hull volume V_b, m³.

    Returns
    -------
    float or ndarray
        S, m².
    """
    v = check_positive(volume_m3, "volume_m3", "m³")
    return scalar_or_array(v ** (2.0 / 3.0), v)


def volume_of_gas_mass(gas_mass_kg: float | np.ndarray, gas_density_kg_m3: float) -> float | np.ndarray:
    """Hull volume a stated gas mass fills at a stated density, V = m_g / ρ_g (eq. 3 inverted).

    Parameters
    ----------
    gas_mass_kg : float or array_like
        Gas mass m_g, kg (≥ 0).
    gas_density_kg_m3 : float
        Gas density ρ_g, kg/m³ (> 0).

    Returns
    -------
    float or ndarray
        Volume, m³.
    """
    m = check_array(gas_mass_kg, "gas_mass_kg", 0.0, unit="kg")
    rho = float(check_positive(gas_density_kg_m3, "gas_density_kg_m3", "kg/m³"))
    out = m / rho
    return float(out) if np.ndim(out) == 0 else out
