"""decks/drum.in -var model polygon (study 002's own model): the particles, the ring, a turning pile.

* workflows.geometry.drum_polygons: a cluster's parts cover its outline; the
  ring's inner faces are the 40-gon inscribed in R_drum; the particles lie
  where the clump model puts them (same seed, same arrangement);
* (the tiny drum keeping every particle inside on 1 and 2 ranks with the pile
  turning at omega r, and the free fall's exact energies: tests/scenes/test_drum.py,
  for both models);
* bad input stops before any run.
"""

import math

import numpy as np
import pytest
from shapely.geometry import Polygon
from shapely.ops import unary_union

from workflows.geometry import drum_particles, drum_polygons
from workflows.geometry.drum_shapes import particle_sets, polygon_moments

DECK = "decks/drum.in"
TINY_RADIUS = 0.5 * math.sqrt(40 / 492)


def test_each_cluster_is_the_union_of_its_convex_parts():
    sets = particle_sets(1)
    assert sum(len(p) > 1 for p in sets.nonconvex_parts) == 314
    for outline, parts in zip(sets.nonconvex, sets.nonconvex_parts):
        union = unary_union([Polygon(q) for q in parts])
        assert Polygon(outline).symmetric_difference(union).area < 1e-9 * Polygon(outline).area
        assert all(Polygon(q).convex_hull.area == pytest.approx(Polygon(q).area, rel=1e-12) for q in parts)


def test_the_ring_is_forty_trapezoids_on_the_inscribed_polygon():
    walls = drum_polygons.trapezoids(0.5, 40, 0.0245)
    assert len(walls) == 40
    inner = np.array([w[0] for w in walls])
    assert np.hypot(*inner.T) == pytest.approx(0.5, rel=1e-14)
    for w in walls:
        face, outer = w[3] - w[0], w[2] - w[1]
        assert face[0] * outer[1] - face[1] * outer[0] == pytest.approx(0.0, abs=1e-15)    # parallel faces
        assert np.linalg.norm(w[1] - w[0]) == pytest.approx(np.linalg.norm(w[2] - w[3]), rel=1e-12)  # isosceles
        assert Polygon(w).exterior.is_ccw
    ring = unary_union([Polygon(w) for w in walls]).buffer(1e-12)     # closed to round-off
    assert ring.geom_type == "Polygon" and len(ring.interiors) == 1
    assert ring.area == pytest.approx(sum(Polygon(w).area for w in walls), rel=1e-9)    # no overlaps


@pytest.mark.parametrize("shapes", ["round", "convex", "nonconvex"])
def test_the_particles_start_where_the_clump_model_puts_them(shapes):
    built = drum_polygons.build(shapes, 40, TINY_RADIUS, 40, 0.0245, 5000.0, seed=3)
    clumps = drum_particles.build(shapes, 40, TINY_RADIUS, 0.25 * 1.225e-2, 0.25 * 1.225e-2, "disc", 5000.0, 40,
                                  seed=3)
    for parts, outline, shift in zip(built["particles"], clumps["polygons"], clumps["offsets"]):
        union = unary_union([Polygon(q) for q in parts])
        assert union.symmetric_difference(Polygon(outline + shift)).area < 1e-9 * union.area
    assert np.allclose(built["areas"], clumps["areas"], rtol=1e-12)


@pytest.mark.parametrize("variables,message", [
    ({"model": "spheres"}, "drum: -var model must be polygon or clump, got spheres"),
    ({"model": "polygon", "drum_radius": 0.05}, "the fill does not fit in the drum: 40 particles"),
    ({"model": "polygon", "gamma": -1}, "drum: -var gamma must be >= 0, got -1"),
    ({"model": "polygon", "dt_study": 1e-3}, "ERROR: time-step guard: dt = 0.001 exceeds the stable bound"),
    ({"model": "polygon", "kt_ratio": -1}, "drum: -var kt_ratio must be >= 0, got -1"),
    # a tangential spring 12 x the default oscillates 6 x faster than the normal one: the tiny preset's dt is
    # within the normal bound, not within this one
    ({"model": "polygon", "kt_ratio": 4}, "ERROR: time-step guard: dt = "),
])
def test_bad_input_stops_before_any_run(refused, variables, message):
    code, output = refused(DECK, variables)
    assert code in (2, 3) and message in output
    assert "Setting up Verlet run" not in output


def test_polygon_moments_give_the_parts_inertia():
    """The deck's inertia (drum_polygons._body) against shapely's area and a parallel-axis sum."""
    sets = particle_sets(1)
    parts, outline = sets.nonconvex_parts[-1], sets.nonconvex[-1]
    com, mass, inertia, _ = drum_polygons._body(parts, 5000.0)
    union = unary_union([Polygon(q) for q in parts])
    assert mass == pytest.approx(5000.0 * union.area, rel=1e-9)
    assert com == pytest.approx(np.array(union.centroid.coords[0]), abs=1e-12)
    _, c, (ixx, iyy, _) = polygon_moments(outline)    # the cluster's outline, about its centroid
    assert inertia == pytest.approx(5000.0 * (ixx + iyy), rel=1e-9)
