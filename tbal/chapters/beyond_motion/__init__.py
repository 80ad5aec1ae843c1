"""Beyond the reports: R1's systems and a reader's design in motion (no scorecard rows).

====================  ============================================================
part                  what it holds
====================  ============================================================
``findings``          the stability maps of R1's eight systems built from their
                      geometry, their bands over the estimated inputs, the N-link
                      equilibrium against R1 Table XIV's cables, the tether links
                      each system needs against the link-count rule, R3's balloon on
                      its band of damping scales against the run 3 flight test,
                      and a reader's design (sized or given) with its map and band
``cases``             one R1 system per shape through changes of its wind (speed
                      step and ramp from the operational to the survival wind,
                      direction step and ramp): excursion, altitude loss, tension
                      against the tether's rating, attitude
``figures``           the wind-change responses against time
``prose``             phrases whose words depend on a computed result
====================  ============================================================

The physics is :mod:`tbal.tethered.stability_map`, :mod:`tbal.tethered.stability_band` and
:mod:`tbal.tethered.wind_response`;
this family only composes it with the reports' numbers (:mod:`tbal.published`) for the
chapters ``book/beyond/*``.  It registers no rows: the quantities it compares with R1 are
scored once already (R1 Table XIV) and the rest is prediction.
"""

from importlib import import_module

__all__ = ["findings", "cases", "figures", "prose"]


def __getattr__(name: str):
    if name in __all__:
        return import_module(f"{__name__}.{name}")
    raise AttributeError(name)
