"""postprocess.packing: radical tessellation against closed-form cells, eq. 4.1."""

import math

import numpy as np
import pytest

from postprocess.io.dump import Frame
from postprocess.packing import Packing, compactness, power_cells, cell_measure


def hexagonal(n=12, r=1.0):
    pts = [(2 * r * (i + 0.5 * (j % 2)), math.sqrt(3) * r * j) for j in range(n) for i in range(n)]
    return np.array(pts), np.full(len(pts), r)


def test_hexagonal_disc_packing_has_compactness_pi_over_2_sqrt3():
    points, radii = hexagonal()
    c = compactness(points, radii)
    interior = np.isfinite(c)
    assert interior.sum() > 50
    # interior cells are regular hexagons; the outer ring borders the empty outside
    inner = interior & (points[:, 0] > 3) & (points[:, 0] < 20) & (points[:, 1] > 3) & (points[:, 1] < 17)
    np.testing.assert_allclose(c[inner], math.pi / (2 * math.sqrt(3)), rtol=0, atol=1e-6)


def test_two_size_checkerboard_gives_the_radical_cell_areas():
    # square lattice spacing a, radii alternating r1 > r2: the radical line between
    # neighbours sits at d_i = (a^2 + r_i^2 - r_j^2) / (2a) from centre i; small cells
    # are squares of side 2 d_2, large cells fill the rest: 2 a^2 - 4 d_2^2
    a, r1, r2 = 1.0, 0.48, 0.3
    n = 10
    pts, rad = [], []
    for i in range(n):
        for j in range(n):
            pts.append((i * a, j * a))
            rad.append(r1 if (i + j) % 2 == 0 else r2)
    pts, rad = np.array(pts), np.array(rad)
    cells = power_cells(pts, rad)
    d2 = (a**2 + r2**2 - r1**2) / (2 * a)
    interior = (pts[:, 0] > 1.5) & (pts[:, 0] < n - 2.5) & (pts[:, 1] > 1.5) & (pts[:, 1] < n - 2.5)
    for k in np.nonzero(interior)[0]:
        area = cell_measure(cells[k])
        expected = 4 * d2**2 if rad[k] == r2 else 2 * a**2 - 4 * d2**2
        assert area == pytest.approx(expected, abs=1e-9)


def test_simple_cubic_spheres_3d():
    g = np.arange(5.0)
    pts = np.array([(x, y, z) for x in g for y in g for z in g])
    c = compactness(pts, np.full(len(pts), 0.5))
    centre = np.all((pts > 0.5) & (pts < 3.5), axis=1)
    np.testing.assert_allclose(c[centre], math.pi / 6, atol=1e-9)


def frame(**cols):
    return Frame(timestep=0, box=np.zeros((3, 2)), columns={k: np.asarray(v, float) for k, v in cols.items()})


def test_basal_layer_thickness_eq_4_1():
    # one row of 40 small discs (d = 1) on the base, large discs above: with C = 0.78
    # and L = 39 (the centres' span, 1st-99th percentile of a uniform row is ~ that)
    xs = np.arange(40.0)
    small_y = np.full(40, 0.5)
    lx = np.arange(1.0, 39.0, 4.0)
    ly = np.full(len(lx), 3.0)
    f = frame(x=np.r_[xs, lx], y=np.r_[small_y, ly], z=np.zeros(40 + len(lx)),
              radius=np.r_[np.full(40, 0.5), np.full(len(lx), 2.0)],
              omegaz=np.r_[np.full(40, 3.0), np.zeros(len(lx))])
    res = Packing(front_percentile=100, rear_percentile=0).run([f]).results
    assert res.basal_count == 40
    assert res.deposit_length == pytest.approx(39.0)
    assert res.h_layer == pytest.approx(math.pi * 40 / (4 * 0.78 * 39.0))
    assert res.h_layer_over_ds == pytest.approx(res.h_layer / 1.0)
    assert res.basal_omega == pytest.approx(3.0)


def test_packing_refuses_bad_parameters():
    with pytest.raises(ValueError, match="basal_compactness must be in \\(0, 1\\] or 'measured'"):
        Packing(basal_compactness=1.5)


def test_discs_that_rolled_away_count_neither_in_L_nor_in_the_layer():
    # the eq. 4.1 deposit plus two small discs rolled far downstream
    xs = np.r_[np.arange(40.0), 300.0, 500.0]
    lx = np.arange(1.0, 39.0, 4.0)
    f = frame(x=np.r_[xs, lx], y=np.r_[np.full(42, 0.5), np.full(len(lx), 3.0)],
              z=np.zeros(42 + len(lx)), radius=np.r_[np.full(42, 0.5), np.full(len(lx), 2.0)])
    res = Packing(front_percentile=100, rear_percentile=0).run([f]).results
    assert (res.basal_count, res.runaway_count) == (40, 2)
    assert res.deposit_length == pytest.approx(39.0)
    every = Packing(front_percentile=100, rear_percentile=0, body_gap=None).run([f]).results
    assert every.deposit_length == pytest.approx(500.0) and every.basal_count == 42


def test_the_basal_layer_is_what_lies_beneath_the_contour_under_the_lowest_large_beads():
    # two large discs (r = 2) 20 apart, bottoms at y = 1; between them a basal row of
    # small discs at y = 0.5 (beneath the contour y = 1) and a second row at y = 1.5
    # (above it: not basal, although no large disc lies below them)
    from postprocess.packing import basal_small, lower_contour

    lx, ly = np.array([0.0, 20.0]), np.array([3.0, 3.0])
    sx = np.r_[np.arange(3.0, 18.0), np.arange(3.0, 18.0)]
    sy = np.r_[np.full(15, 0.5), np.full(15, 1.5)]
    flow, height = np.r_[lx, sx], np.r_[ly, sy]
    radius = np.r_[2.0, 2.0, np.full(30, 0.5)]
    small = radius < 1
    at, level = lower_contour(flow, height, radius, ~small)
    np.testing.assert_allclose(at, [0.0, 20.0])
    np.testing.assert_allclose(level, [1.0, 1.0])
    basal = basal_small(flow, height, radius, small)
    assert basal.tolist() == [False, False] + [True] * 15 + [False] * 15
    # a lower large disc pulls the contour down: linear between the nodes
    height[1] = 2.0                                   # bottom at 0 at x = 20
    at, level = lower_contour(flow, height, radius, ~small)
    assert np.interp(10.0, at, level) == pytest.approx(0.5)
    assert basal_small(flow, height, radius, small)[2:17].tolist() == [True] * 7 + [False] * 8
