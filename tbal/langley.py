"""R2 (Langley, 1973): stability parameters of a tethered balloon, SI units.

One namespace for the five concerns, each in its own module:

* :mod:`tbal.langley_aerostatics` — buoyancy, volume, gas mass, centres (eqs 1-7);
* :mod:`tbal.langley_inertia` — hull slicing, apparent mass, totals (eqs 8, 21-23);
* :mod:`tbal.langley_pendulum` — pendulum tests and Monte Carlo errors (eqs 9-23, A1-A11);
* :mod:`tbal.langley_towtest` — tow-cable correction, eqs 24-26, coefficient fits;
* :mod:`tbal.langley_derivatives` — Table IV and the lateral estimates.
"""

from __future__ import annotations

from . import langley_aerostatics, langley_derivatives, langley_inertia, langley_pendulum, langley_towtest
from .langley_aerostatics import *  # noqa: F401,F403
from .langley_derivatives import *  # noqa: F401,F403
from .langley_inertia import *  # noqa: F401,F403
from .langley_pendulum import *  # noqa: F401,F403
from .langley_towtest import *  # noqa: F401,F403

__all__ = [
    *langley_aerostatics.__all__,
    *langley_inertia.__all__,
    *langley_pendulum.__all__,
    *langley_towtest.__all__,
    *langley_derivatives.__all__,
    "hull_table",
]


def hull_table():
    """R2 Table I: hull stations and radii of the 7.64 m balloon.

    Returns
    -------
    stations_m, radii_m : ndarray
        Distances from the nose and radii, m (21 stations).
    """
    from . import published

    t = published.wide("R2", "I")
    t = t.loc[sorted(t.index, key=int)]
    return t["distance_from_nose"].to_numpy(float), t["radius"].to_numpy(float)
