"""The chute bed of decks/include/chute_bed.in (study 001, section 3.2) is the intended surface.

Frictionless balls slide from the incline over the
cylindrical transition onto the run-out (tests/plugins/regions/chute_bed_probe.in).
Checked against the geometry computed here, independently of the deck:
* every ball touches the bed with exactly one contact at every sampled step,
  across both tangent points (a bed built from overlapping pieces must not
  give a second contact there);
* each ball's centre stays one radius from the bed, within the overlap a
  contact of that stiffness allows;
* energy is conserved: on the run-out v^2 = v0^2 + 2 g (z0 - z).
"""

import math

import numpy as np
import pytest

from postprocess.io.dump import iter_frames
from workflows.engines.deck_runner import run_deck

G = 9.81
RADIUS = 0.0025
L1, LA = 1.56, 0.37


def bed_distance(x, z, angle_deg):
    """Distance of points (x, z) from the bed surface (positive above it)."""
    theta = math.radians(angle_deg)
    radius = LA / theta
    z1 = radius * (1 - math.cos(theta))
    ztop = z1 + L1 * math.sin(theta)
    x1 = L1 * math.cos(theta)
    x2 = x1 + radius * math.sin(theta)
    incline = (x * math.sin(theta) + (z - ztop) * math.cos(theta))
    # which piece is nearest: by the direction from the cylinder's axis,
    # whose arc spans psi in [-theta, 0] (psi = 0 straight down)
    psi = np.arctan2(x - x2, radius - z)
    arc = radius - np.hypot(x - x2, z - radius)
    return np.where(psi < -theta, incline, np.where(psi <= 0, arc, z)), x1, x2


@pytest.mark.parametrize("angle", [40, 60])
def test_balls_slide_over_the_bed_with_one_contact_at_one_radius(out, angle):
    run_deck("tests/plugins/regions/chute_bed_probe.in", out, {"angle": angle, "s0": 1.2})
    frames = list(iter_frames(out / "dump.probe"))
    assert len(frames) > 1000 and all(f.natoms == 5 for f in frames)
    first, x2 = frames[0], None
    z0 = first["z"]
    crossed = np.zeros(5, dtype=bool)
    for frame in frames:
        contacts = frame["f_bed[1]"]
        assert np.all(contacts == 1), f"step {frame.timestep}: bed contacts {contacts}"
        distance, x1, x2 = bed_distance(frame["x"], frame["z"], angle)
        # a 1e4 N/m contact under at most ~5 g of load overlaps by < 1e-5 m
        assert np.all(np.abs(distance - RADIUS) < 2e-5), (frame.timestep, distance - RADIUS)
        crossed |= frame["x"] > x2 + 0.05
    assert crossed.all(), "every ball must reach the run-out"
    last = frames[-1]
    speed2 = last["vx"] ** 2 + last["vy"] ** 2 + last["vz"] ** 2
    expected = 2 * G * (z0 - last["z"])
    np.testing.assert_allclose(speed2, expected, rtol=2e-3)
