"""postprocess.repose against heaps of known flank angle."""

import math

import numpy as np
import pytest

from postprocess.repose import heap_angle


def triangular_heap(left_deg, right_deg, height=0.1, radius=0.0025, centre=0.0):
    """Discs on a square lattice filling a triangle with the given flank angles."""
    d = 2 * radius
    tl, tr = math.tan(math.radians(left_deg)), math.tan(math.radians(right_deg))
    xs, ys = [], []
    for x in np.arange(-height / tl, height / tr + 1e-12, d):
        top = height + (tl * x if x < 0 else -tr * x)
        for y in np.arange(radius, top - radius + 1e-12, d):
            xs.append(x + centre)
            ys.append(y)
    return np.array(xs), np.array(ys), np.full(len(xs), radius)


@pytest.mark.parametrize("angle", [15.0, 30.0, 45.0])
def test_flank_angle_of_a_symmetric_heap(angle):
    result = heap_angle(*triangular_heap(angle, angle))
    assert result["left"] == pytest.approx(angle, abs=1.5)
    assert result["right"] == pytest.approx(angle, abs=1.5)
    assert result["mean"] == pytest.approx(angle, abs=1.5)


def test_asymmetric_heap_away_from_the_origin():
    result = heap_angle(*triangular_heap(25.0, 55.0, centre=0.7))
    assert result["left"] == pytest.approx(25.0, abs=1.5)
    assert result["right"] == pytest.approx(55.0, abs=2.5)
    assert result["height"] == pytest.approx(0.1, abs=0.01)  # lattice top within a diameter


def test_too_few_particles_is_refused():
    with pytest.raises(ValueError, match="at least 10 particles, got 3"):
        heap_angle([0, 1, 2], [0, 0, 0], [0.1, 0.1, 0.1])


def test_bad_band_is_refused():
    with pytest.raises(ValueError, match="need 0 <= lo < hi <= 1"):
        heap_angle(*triangular_heap(30, 30), lo=0.8, hi=0.2)
