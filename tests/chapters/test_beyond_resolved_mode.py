"""The "Beyond the reports" map summary reports the least-damped resolved longitudinal mode, not
the tether chain's top link mode."""

from __future__ import annotations

import numpy as np
from numpy.testing import assert_allclose

from tbal.chapters.beyond_motion import findings
from tbal.tethered.equilibrium import equilibrium
from tbal.tethered.linear import longitudinal
from tbal.tethered.stability_map import stability_map
from tbal.units import KNOT_FPS


def test_map_summary_reports_the_resolved_mode_not_the_top_link_mode():
    b = findings.r1_built()["r1_bj_46k_nolaro"]
    h = float(b.design.design_altitude_ft)
    v = float(b.system.wind(h)) / KNOT_FPS
    m = stability_map(b.system, (v,), reference_altitude_ft=h)
    row = findings.map_summary({"r1_bj_46k_nolaro": m}).loc["bj_46k_nolaro"]
    z = row["lon. ζ at operational (resolved)"]
    assert_allclose(z, m.points[0].longitudinal.damping_ratio, rtol=1e-12)
    # the least-damped root of all (the top link mode) is an order of magnitude less damped
    raw = longitudinal(b.system, equilibrium(b.system)).first_modes()["damping_ratio"].min()
    assert raw < 0.1 * z
    assert np.isfinite(z) and m.points[0].longitudinal.resolved
    assert row["longitudinal"].startswith("stable")
