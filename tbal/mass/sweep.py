"""Mass characteristics of one R1 shape over a range of hull volumes (R1 Figs 25-30).

R1 §III draws the physical and additional masses, the centres and dynamic centres
and the moments of inertia of each shape against hull volume at its design
altitude.  Each point of such a curve is a balloon of the weight analysis
(:func:`tbal.weights.balloon_weight`, R1 App. II) whose mass characteristics
follow from :func:`tbal.mass.mass_characteristics`; this module chains the two
over an array of volumes in one vectorized call.

Where the structure's centre of gravity sits is not given by the weight
analysis; it is an input, as a fraction of the hull length (for the Vee, of one
hull's length along the centre line), aft of the bow and below the axis.  By
default the envelope-surface centroid on the axis of :func:`tbal.mass.mass_characteristics`
is used.

The hull volumes are held to :data:`VOLUME_RANGE_FT3`, 1 to 10⁹ ft³.  Below a cubic foot
no R1 shape is a balloon: such a hull is about 2 ft long, lifts a few hundredths of a pound
and its weight analysis still carries tens of pounds of fixed equipment (the curves of
Figs 25-30 start at 25,000 ft³, R1's sizing at 5,000 ft³).  Above 10⁹ ft³ lies no balloon:
that is about 15 times the largest balloons flown (6 × 10⁷ ft³) and 140 times the
Hindenburg.  Far outside, the weight analysis overflows (its terms grow faster than the
volume; from about 10¹⁴⁰ ft³) and the inertias, which scale as V^(5/3), underflow to zero
below about 10⁻¹⁹⁰ ft³.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..balloon import shapes
from .added_mass import BOUNDARY_LAYER_ALLOWANCE
from ..balloon.body import Layout, body_from_shape, default_layout
from .characteristics import MassCharacteristics, mass_characteristics
from ..validation import check_array
from ..weights import OPERATING_TIME_HR, balloon_weight

__all__ = ["MassSweep", "VOLUME_RANGE_FT3", "mass_characteristics_sweep"]

#: hull volumes a sweep accepts, ft³ (the reasons are in the module docstring).
VOLUME_RANGE_FT3: tuple[float, float] = (1.0, 1e9)


@dataclass(frozen=True)
class MassSweep:
    """Weights and mass characteristics of one shape at one altitude over hull volume.

    Attributes
    ----------
    shape : str
        Shape key.
    altitude_ft : float
        Design altitude, ft.
    payload_lb : float
        Payload of the weight analysis, lb (sizes the suspension; not in the masses).
    volume_ft3 : ndarray
        Hull volumes, ft³ (increasing order as given).
    length_ft : ndarray
        Hull length, ft.
    balloon_weight_lb : ndarray
        Balloon and suspension weight (R1 App. II eq. 57), lb.
    cg_x_ft, cg_z_ft : ndarray
        Structure centre of gravity used, ft aft of the bow / below the axis.
    characteristics : MassCharacteristics
        The mass characteristics, one element per volume (arrays).
    """

    shape: str
    altitude_ft: float
    payload_lb: float
    volume_ft3: np.ndarray
    length_ft: np.ndarray
    balloon_weight_lb: np.ndarray
    cg_x_ft: np.ndarray
    cg_z_ft: np.ndarray
    characteristics: MassCharacteristics

    def __getattr__(self, name: str) -> Any:
        # the characteristics' columns are read through the sweep (sweep.mass, sweep.dc_pitch_x)
        if name != "characteristics" and name in {f.name for f in fields(MassCharacteristics)}:
            return np.atleast_1d(getattr(self.characteristics, name))
        raise AttributeError(name)

    def to_frame(self):
        """One row per volume: every :class:`MassCharacteristics` column.

        Returns
        -------
        pandas.DataFrame
        """
        df = self.characteristics.to_frame()
        df.insert(1, "payload_lb", self.payload_lb)
        return df


def mass_characteristics_sweep(
    shape: str | shapes.BalloonShape,
    volumes_ft3: ArrayLike,
    altitude_ft: float,
    payload_lb: float,
    *,
    cg_x_fraction: ArrayLike | None = None,
    cg_z_fraction: ArrayLike | None = None,
    layout: Layout | None = None,
    boundary_layer_allowance: float = BOUNDARY_LAYER_ALLOWANCE,
    operating_time_hr: float = OPERATING_TIME_HR,
) -> MassSweep:
    """Weight and mass characteristics of a shape over hull volumes at one altitude (R1 Figs 25-30).

    Parameters
    ----------
    shape : str or BalloonShape
        R1 shape (see :func:`tbal.balloon.shapes.get`).
    volumes_ft3 : array_like
        Hull volumes, ft³ (both hulls of the Vee), each in [1, 1e9] (:data:`VOLUME_RANGE_FT3`:
        from the smallest hull that is a balloon to 15 times the largest balloon flown);
        one-dimensional.
    altitude_ft : float
        Design altitude, ft, in [0, 60,000] (range of the weight analysis).
    payload_lb : float
        Payload, lb, ≥ 0 (enters the suspension weight through the tether tension).
    cg_x_fraction, cg_z_fraction : float or array_like, optional
        Structure centre of gravity as a fraction of the hull length aft of the
        bow and below the axis (scalar or one per volume); both or neither.  By
        default the envelope-surface centroid on the axis.
    layout : Layout, optional
        Planform and tail rule; :func:`tbal.balloon.body.default_layout` of the shape by default.
    boundary_layer_allowance : float
        Fractional increase of the longitudinal hull coefficient, ≥ 0 (R1 text: 0.5;
        R1 Table VII: 0).
    operating_time_hr : float
        Time at altitude sizing the battery, h, ≥ 0.

    Returns
    -------
    MassSweep

    Raises
    ------
    ValueError
        For an empty volume array or a volume outside [1, 1e9] ft³, an altitude outside
        [0, 60,000] ft, a negative payload, only one of the two CG fractions,
        or a CG fraction outside [0, 1] aft / [-0.5, 0.5] below.
    """
    shp = shapes.get(shape)
    try:
        vol = check_array(volumes_ft3, "volumes_ft3", *VOLUME_RANGE_FT3, unit="ft³")
    except ValueError as exc:
        raise ValueError(f"{exc} (from the smallest hull that is a balloon to 15 times the "
                         "largest balloon flown)") from None
    if vol.ndim != 1 or vol.size == 0:
        raise ValueError(f"volumes_ft3 must be a non-empty one-dimensional array; got shape {vol.shape}")
    h = float(check_array(altitude_ft, "altitude_ft", 0.0, 60_000.0, unit="ft"))
    pay = float(check_array(payload_lb, "payload_lb", 0.0, np.inf, hi_open=True, unit="lb"))
    if (cg_x_fraction is None) != (cg_z_fraction is None):
        raise ValueError("cg_x_fraction and cg_z_fraction must be given together (or neither)")
    lay = layout if layout is not None else default_layout(shp)
    weight = np.atleast_1d(np.asarray(
        balloon_weight(shp, vol, pay, h, operating_time_hr=operating_time_hr).total_lb, float))
    length = np.atleast_1d(np.asarray(body_from_shape(shp, vol, lay).length_ft, float))
    if cg_x_fraction is None:
        cg_x = cg_z = None
    else:
        fx = np.broadcast_to(check_array(cg_x_fraction, "cg_x_fraction", 0.0, 1.0), vol.shape)
        fz = np.broadcast_to(check_array(cg_z_fraction, "cg_z_fraction", -0.5, 0.5), vol.shape)
        cg_x, cg_z = fx * length, fz * length
    mc = mass_characteristics(shp, vol, h, weight, cg_x, cg_z, layout=lay,
                              boundary_layer_allowance=boundary_layer_allowance)
    return MassSweep(
        shape=shp.name, altitude_ft=h, payload_lb=pay, volume_ft3=vol, length_ft=length,
        balloon_weight_lb=weight, cg_x_ft=np.atleast_1d(np.asarray(mc.cg_x, float)),
        cg_z_ft=np.atleast_1d(np.asarray(mc.cg_z, float)), characteristics=mc,
    )
