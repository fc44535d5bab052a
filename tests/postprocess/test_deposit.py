"""postprocess.deposit: the deposit's main body on constructed particle sets."""

import math

import numpy as np
import pytest

from postprocess.deposit import linked_pairs, main_body


def touching_row(n, r=0.5, x0=0.0):
    return np.column_stack([x0 + 2 * r * np.arange(n), np.full(n, r)]), np.full(n, r)


def test_a_touching_row_is_one_body_and_lone_rollers_are_left_out():
    row, r = touching_row(30)
    rollers = np.array([[100.0, 0.5], [140.0, 0.5], [141.0, 0.5]])   # one lone, one touching pair
    points = np.vstack([row, rollers])
    radii = np.r_[r, np.full(3, 0.5)]
    body = main_body(points, radii, link_gap=0.0)
    assert body.tolist() == [True] * 30 + [False] * 3


@pytest.mark.parametrize("gap, linked", [(0.3, False), (0.5, True)])
def test_the_link_gap_is_a_fraction_of_the_smaller_diameter(gap, linked):
    # a small disc (d = 1) 0.4 from a large one's surface (d = 8): linked when 0.4 <= gap * 1
    points = np.array([[0.0, 0.0], [4.0 + 0.5 + 0.4, 0.0]])
    i, j = linked_pairs(points, np.array([4.0, 0.5]), gap)
    assert (len(i) == 1) == linked
    if linked:
        assert (i[0], j[0]) == (0, 1)


def test_the_body_is_the_cluster_of_largest_mass_not_of_most_particles():
    small, rs = touching_row(10, r=0.5)                       # 10 discs, mass 10 pi / 4
    large = np.array([[50.0, 2.0], [54.0, 2.0]])               # 2 discs of r = 2, mass 8 pi
    points = np.vstack([small, large])
    radii = np.r_[rs, 2.0, 2.0]
    body = main_body(points, radii, masses=math.pi * radii**2, link_gap=0.1)
    assert body.tolist() == [False] * 10 + [True] * 2


def test_a_3d_cluster_and_a_negative_gap_is_refused():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [9, 9, 9]], float)
    assert main_body(points, np.full(5, 0.5), link_gap=0.0).tolist() == [True] * 4 + [False]
    with pytest.raises(ValueError, match="link_gap must be >= 0, got -1"):
        main_body(points, np.full(5, 0.5), link_gap=-1)
