"""The linearization at a trim beside a grid point of the aerodynamic tables."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tbal.tethered import cases
from tbal.tethered.equations import evaluate
from tbal.tethered.equilibrium import equilibrium
from tbal.tethered.linear import linearize, longitudinal
from tbal.tethered.system import CoefficientTable

DEG = np.pi / 180.0


@pytest.fixture(scope="module")
def run3():
    s = cases.printout_case("IX")
    return s, equilibrium(s)


def _kinked(s, alpha0_deg: float, offset_deg: float):
    """The system with a grid point ``offset_deg`` above α₀ beyond which C_m's slope is doubled.

    Below the new point the table is unchanged, so the trim (and the model's derivatives
    there) are those of ``s``.
    """
    t = s.longitudinal_table
    x = alpha0_deg + offset_deg
    i = int(t.interval(x))
    at_x = np.array(t(x))
    grid = np.insert(t.grid, i + 1, x)
    values = np.insert(t.values, i + 1, at_x, axis=1)
    slope_cm = (values[2, i + 2] - at_x[2]) / (grid[i + 2] - x)
    values[2, i + 2:] += slope_cm * (grid[i + 2] - x)  # C_m above x rises twice as fast
    return s.with_(alpha_deg=tuple(grid), cl=tuple(values[0]), cd=tuple(values[1]),
                   cm=tuple(values[2]))


def test_segment_is_the_interval_extended_linearly():
    t = CoefficientTable((0.0, 2.0, 4.0), ((0.0, 2.0, 6.0), (1.0, 1.0, 1.0), (0.0, -2.0, 0.0)))
    seg = t.segment(1.5)
    assert_allclose(seg.grid, (0.0, 2.0), rtol=0, atol=0)
    assert_allclose(np.array(seg(3.0)), (3.0, 1.0, -3.0), rtol=1e-15)   # t(3.0) = (4, 1, -1)
    assert_allclose(np.array(t.segment(2.0)(3.0)), (3.0, 1.0, -3.0), rtol=1e-15)  # left at a point
    assert_allclose(np.array(t.segment(2.0, "right")(1.0)), (0.0, 1.0, -3.0), rtol=1e-15)


def test_tables_at_rejects_non_finite_angles(run3):
    s, eq = run3
    with pytest.raises(ValueError, match="tables_at"):
        evaluate(s, eq.q, np.zeros(s.n_coordinates), tables_at=(np.nan, 0.0))


def test_a_grid_point_beside_the_trim_leaves_the_linearization_unchanged(run3):
    s, eq = run3
    alpha0 = float(np.degrees(evaluate(s, eq.q, np.zeros(s.n_coordinates)).alpha_rad))
    k = _kinked(s, alpha0, 1e-4)
    eq_k = equilibrium(k)
    assert_allclose(eq_k.q, eq.q, rtol=0, atol=1e-9)
    a, b, g = linearize(s, eq.q)
    ak, bk, gk = linearize(k, eq.q)
    assert_allclose(bk, b, rtol=0, atol=1e-7 * np.abs(b).max())
    assert_allclose(gk, g, rtol=0, atol=1e-7 * np.abs(g).max())
    # read as it is, across the grid point, the kinked table moves the pitch moment's
    # derivative with respect to the top link's rate (that rate turns the air at C)
    n = s.n_coordinates
    row, col = 2 * s.n_links, s.n_links - 1
    h = 1e-5
    qd = np.zeros((2, n))
    qd[0, col], qd[1, col] = h, -h
    f = evaluate(k, np.tile(eq.q, (2, 1)), qd).generalized_forces
    plain = -(f[0, row] - f[1, row]) / (2 * h)
    assert abs(plain - b[row, col]) > 1e-3 * abs(b[row, col])


def test_the_lowest_mode_ignores_the_grid_point(run3):
    s, eq = run3
    alpha0 = float(np.degrees(evaluate(s, eq.q, np.zeros(s.n_coordinates)).alpha_rad))
    low = longitudinal(s).first_modes()
    low_k = longitudinal(_kinked(s, alpha0, 1e-4), eq).first_modes()
    assert_allclose(low_k["natural_frequency"], low["natural_frequency"], rtol=1e-7)
    assert_allclose(low_k["damping_ratio"], low["damping_ratio"], rtol=0, atol=1e-7)
