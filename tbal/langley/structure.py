"""R2 structure: hull shell plus tail-fin assembly (the structure column of Table III).

R2 builds the structure from a uniform fabric shell on the inflated hull shape
(35 hollow frustums, seam tapes as point masses) and a tail-fin assembly of four
balsa-and-Mylar fins.  It prints neither the fabric's areal density, the seam
tapes nor the fins' mass.  Here the shell is :func:`tbal.langley.inertia.shell_properties`
(seams folded into a uniform areal density) and each fin is a uniform thin
triangular plate in a plane through the axis, with the delta-fin geometry of
:class:`tbal.langley.tail_planforms.FinGeometry`.  :func:`split_structure_mass`
solves for the shell and fin masses that give a stated total and centre of mass;
the inertias then follow from the geometry alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..validation import check_array, check_positive, check_range
from .inertia import check_hull, shell_properties
from .tail_planforms import FinGeometry

__all__ = ["FinAssembly", "fin_assembly", "StructureSplit", "split_structure_mass", "StructureProperties",
           "structure_properties"]


@dataclass(frozen=True)
class FinAssembly:
    """Mass properties of four uniform triangular fins on the axis (kg, m).

    Parameters
    ----------
    mass_kg : float
        Mass of the four fins.
    centroid_m : float
        Centre of mass from the nose.
    i_xx_kg_m2 : float
        Roll inertia about the axis.
    var_x_m2 : float
        Mean squared x-distance from the fins' own centroid, m².
    mean_r2_m2 : float
        Mean squared distance from the axis, m².
    """

    mass_kg: float
    centroid_m: float
    i_xx_kg_m2: float
    var_x_m2: float
    mean_r2_m2: float

    def i_yy_about(self, station_m: float) -> float:
        """Pitch inertia about a transverse axis at a hull station (two fins lie in the pitch plane).

        Parameters
        ----------
        station_m : float
            Station of the axis from the nose, m.

        Returns
        -------
        float
            Pitch inertia, kg m².
        """
        d = self.centroid_m - float(station_m)
        return float(self.mass_kg * (self.var_x_m2 + d * d) + 0.5 * self.mass_kg * self.mean_r2_m2)


def fin_assembly(stations_m: np.ndarray, radii_m: np.ndarray, fin: FinGeometry, mass_kg: float) -> FinAssembly:
    """Four uniform triangular fins: root leading edge, root trailing edge at the stern, tip at the stern.

    Parameters
    ----------
    stations_m, radii_m : array_like
        Hull stations and radii, m.
    fin : FinGeometry
        Root leading-edge station and tip semispan, m (the reference point is unused).
    mass_kg : float
        Mass of the four fins, kg (≥ 0).

    Returns
    -------
    FinAssembly
        Their mass properties.
    """
    x, r = check_hull(stations_m, radii_m)
    m = float(check_array(mass_kg, "mass_kg", 0.0, unit="kg"))
    x_le = float(check_range(fin.root_leading_edge_m, "fin.root_leading_edge_m", x[0], x[-1], "m"))
    r_le = float(np.interp(x_le, x, r))
    s_t = float(check_range(fin.tip_semispan_m, "fin.tip_semispan_m", r_le, np.inf, "m"))
    v = np.array([[x_le, r_le], [x[-1], r[-1]], [x[-1], s_t]])
    c = v.mean(axis=0)
    # second moments of a uniform triangle about its centroid: (1/12) Σ (v_i − c)(v_i − c)ᵀ · (A / A)
    d = v - c
    cov = d.T @ d / 12.0
    return FinAssembly(m, float(c[0]), float(m * (cov[1, 1] + c[1] ** 2)), float(cov[0, 0]),
                       float(cov[1, 1] + c[1] ** 2))


@dataclass(frozen=True)
class StructureSplit:
    """Shell and fin masses giving a stated structural mass and centre of mass.

    Parameters
    ----------
    shell_mass_kg, fin_mass_kg : float
        Masses of the hull shell and of the four fins, kg.
    areal_density_kg_m2 : float
        The shell's uniform areal density (fabric and seams), kg/m².
    """

    shell_mass_kg: float
    fin_mass_kg: float
    areal_density_kg_m2: float


def split_structure_mass(stations_m: np.ndarray, radii_m: np.ndarray, fin: FinGeometry, mass_kg: float,
                         centroid_m: float, n_segments: int = 35) -> StructureSplit:
    """Solve m_shell + m_fin = m_s and m_shell x_shell + m_fin x_fin = m_s a.

    Parameters
    ----------
    stations_m, radii_m : array_like
        Hull stations and radii, m.
    fin : FinGeometry
        Fin geometry, m.
    mass_kg : float
        Structural mass m_s, kg (> 0).
    centroid_m : float
        Structural centre of mass a from the nose, m (between the shell's and the fins' centroids).
    n_segments : int
        Shell rings.

    Returns
    -------
    StructureSplit
        The two masses and the shell's areal density.
    """
    m = float(check_positive(mass_kg, "mass_kg", "kg"))
    unit = shell_properties(stations_m, radii_m, 1.0, n_segments)
    fins = fin_assembly(stations_m, radii_m, fin, 1.0)
    a = float(check_range(centroid_m, "centroid_m", unit.centroid_m, fins.centroid_m, "m"))
    m_fin = m * (a - unit.centroid_m) / (fins.centroid_m - unit.centroid_m)
    m_shell = m - m_fin
    return StructureSplit(float(m_shell), float(m_fin), float(m_shell / unit.area_m2))


@dataclass(frozen=True)
class StructureProperties:
    """Mass properties of shell plus fins (Table III's structure rows).

    Parameters
    ----------
    mass_kg, centroid_m, i_xx_kg_m2, i_yy_kg_m2 : float
        m_s (kg), a (m from the nose), I_xx,s and I_yy,s about the structure's centre of mass (kg m²).
    """

    mass_kg: float
    centroid_m: float
    i_xx_kg_m2: float
    i_yy_kg_m2: float


def structure_properties(stations_m: np.ndarray, radii_m: np.ndarray, fin: FinGeometry,
                         split: StructureSplit, n_segments: int = 35) -> StructureProperties:
    """Combine the hull shell and the fins about their common centre of mass.

    Parameters
    ----------
    stations_m, radii_m : array_like
        Hull stations and radii, m.
    fin : FinGeometry
        Fin geometry, m.
    split : StructureSplit
        Shell areal density and fin mass.
    n_segments : int
        Shell rings.

    Returns
    -------
    StructureProperties
        m_s, a, I_xx,s, I_yy,s.
    """
    shell = shell_properties(stations_m, radii_m, split.areal_density_kg_m2, n_segments)
    fins = fin_assembly(stations_m, radii_m, fin, split.fin_mass_kg)
    m = shell.mass_kg + fins.mass_kg
    a = (shell.mass_kg * shell.centroid_m + fins.mass_kg * fins.centroid_m) / m
    i_yy = shell.i_yy_kg_m2 + shell.mass_kg * (shell.centroid_m - a) ** 2 + fins.i_yy_about(a)
    return StructureProperties(float(m), float(a), float(shell.i_xx_kg_m2 + fins.i_xx_kg_m2), float(i_yy))
