"""Beyond R4: parameter sweeps of the LACATE model.

:func:`sensitivity` varies inputs one at a time and reports how the natural
frequencies move; :func:`added_inertia_iteration` makes eq. 9's apparent inertia
consistent with the frequency it is evaluated at.
"""

from __future__ import annotations

from dataclasses import fields

import pandas as pd

from ..validation import check_array
from .matrices import check_plane
from .model import LinkedBalloonSystem

__all__ = ["sensitivity", "added_inertia_iteration"]


def sensitivity(system: LinkedBalloonSystem, parameters: tuple[str, ...] = ("eps3", "r1", "m3"),
                change: float = 0.2, plane: int = 1) -> pd.DataFrame:
    """How the natural frequencies move when parameters change by ± ``change``.

    Parameters
    ----------
    system : LinkedBalloonSystem
        The base system.
    parameters : tuple of str
        Field names to vary, one at a time.
    change : float
        Relative change, e.g. 0.2 for ± 20 % (in (0, 1)).
    plane : int
        Plane whose modes are compared.

    Returns
    -------
    pandas.DataFrame
        Index (parameter, factor); columns ``value`` and ``omega_<n>`` (rad/s) and
        ``change_<n>`` (relative change from the base system) for each mode.
    """
    change = float(check_array(change, "change", 0.0, 1.0, lo_open=True, hi_open=True))
    names = {f.name for f in fields(LinkedBalloonSystem)}
    base = system.modes(plane).frequencies
    rows, index = [], []
    for p in parameters:
        if p not in names:
            raise ValueError(f"unknown parameter {p!r}; choose from {sorted(names)}")
        for factor in (1.0 - change, 1.0, 1.0 + change):
            v = getattr(system, p) * factor
            om = system.replace(**{p: v}).modes(plane).frequencies
            row = {"value": v}
            for n, (o, b) in enumerate(zip(om, base), start=1):
                row[f"omega_{n}"] = o
                row[f"change_{n}"] = (o - b) / b if b > 0 else o - b
            rows.append(row)
            index.append((p, factor))
    return pd.DataFrame(rows, index=pd.MultiIndex.from_tuples(index, names=["parameter",
                                                                             "factor"]))


def added_inertia_iteration(system: LinkedBalloonSystem, plane: int = 1, mode: int = 2,
                            n_iter: int = 8) -> pd.DataFrame:
    """Make the balloon's apparent pendulation inertia consistent with its own frequency.

    Eq. 9 gives the apparent inertia at a rate; the balloon's pendulation mode
    (Table 2, mode 2) sets the rate.  Starting from ``system``, each step
    evaluates :meth:`LinkedBalloonSystem.apparent_spin_inertia` at the current
    frequency of ``mode`` and recomputes the modes.

    Parameters
    ----------
    system : LinkedBalloonSystem
        Starting system.
    plane : int
        1 or 2.
    mode : int
        Mode whose frequency sets the rate (1-based).
    n_iter : int
        Number of steps (≥ 1).

    Returns
    -------
    pandas.DataFrame
        Index ``iteration`` (0 = the starting system); columns ``apparent_inertia``
        (slug·ft²) and ``omega_1`` .. ``omega_4`` (rad/s).
    """
    if check_plane(plane) == 3:
        raise ValueError("added_inertia_iteration is for the pendulation planes 1 and 2")
    if int(n_iter) < 1:
        raise ValueError(f"n_iter must be at least 1; got {n_iter!r}")
    key = "I22_star" if plane == 1 else "I11_star"
    sysk = system
    rows = []
    for k in range(int(n_iter) + 1):
        om = sysk.modes(plane).frequencies
        if not 1 <= mode <= om.size or om[mode - 1] <= 0:
            raise ValueError(f"mode must index a non-zero frequency (2 .. {om.size}); got {mode!r}")
        rows.append({"apparent_inertia": getattr(sysk, key),
                     **{f"omega_{n}": o for n, o in enumerate(om, start=1)}})
        sysk = sysk.replace(**{key: sysk.apparent_spin_inertia(om[mode - 1])})
    return pd.DataFrame(rows, index=pd.RangeIndex(len(rows), name="iteration"))
