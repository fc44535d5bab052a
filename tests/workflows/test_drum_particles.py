"""workflows.geometry.drum_shapes / drum_clumps / drum_particles: study 002's particle sets and their clumps.

Exact values come from an independent route: shapely for the area and the
centroid, and a constrained triangulation with the triangle formulas for the
second moments (Steger's fan is what the generator uses).
"""

import hashlib
import math

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

from workflows.geometry import drum_particles
from workflows.geometry.drum_clumps import bump_height, fill_polygon
from workflows.geometry.drum_shapes import (MEAN_RADIUS, SHAPE_SETS, convex_hull, internal_angles,
                                   particle_sets, polygon_area)

SETS = particle_sets(1)
DENSITY = 5000.0


def triangle_moments(corners):
    """Area, centroid and int x^2, y^2, xy about the centroid from a triangulation."""
    triangles = shapely.constrained_delaunay_triangles(Polygon(corners)).geoms
    area, first = 0.0, np.zeros(2)
    second = np.zeros(3)
    for tri in triangles:
        p = np.asarray(tri.exterior.coords)[:3]
        d1, d2 = p[1] - p[0], p[2] - p[0]
        a = 0.5 * abs(d1[0] * d2[1] - d1[1] * d2[0])
        c = p.mean(axis=0)
        # int over a triangle of x_i x_j = a/12 (sum_k x_ki x_kj + 9 c_i c_j)
        s = lambda i, j: a / 12.0 * (np.dot(p[:, i], p[:, j]) + 9 * c[i] * c[j])
        area += a
        first += a * c
        second += [s(0, 0), s(1, 1), s(0, 1)]
    c = first / area
    return area, c, second - area * np.array([c[0] ** 2, c[1] ** 2, c[0] * c[1]])


@pytest.mark.parametrize("shapes", ["convex", "nonconvex", "round"])
def test_each_clump_carries_its_polygons_exact_mass_centre_and_inertia(shapes):
    for corners in SETS.polygons(shapes)[::7]:
        clump = fill_polygon(corners, 0.25 * MEAN_RADIUS, 0.25 * MEAN_RADIUS, DENSITY)
        area, centroid, (xx, yy, xy) = triangle_moments(corners)
        scale = DENSITY * area * MEAN_RADIUS ** 2
        assert clump.mass == pytest.approx(DENSITY * area, rel=1e-9)
        assert np.allclose(clump.centre, centroid, rtol=0, atol=1e-9 * MEAN_RADIUS)
        # a lamina's tensor: I_xx = rho int y^2, I_yy = rho int x^2, I_xy = -rho int x y
        exact = DENSITY * np.array([yy, xx, xx + yy, -xy, 0, 0])
        assert np.abs(clump.inertia - exact).max() < 1e-9 * scale
        # the per-disc weights carry the same mass and centre, all positive
        assert clump.weights.min() > 0
        assert clump.weights.sum() == pytest.approx(clump.mass, rel=1e-12)
        centre = clump.weights @ clump.centres / clump.weights.sum()
        assert np.allclose(centre, centroid, rtol=0, atol=1e-12)
        # every disc lies inside its polygon
        assert all(Polygon(corners).buffer(1e-12).contains(shapely.Point(*c).buffer(clump.disc_radius * 0.999))
                   for c in clump.centres)


def test_the_three_sets_have_identical_area_lists_and_the_studys_counts():
    areas = {s: SETS.areas(s) for s in SHAPE_SETS}
    assert len(areas["convex"]) == 492 and int(SETS.is_cluster.sum()) == 314
    assert np.allclose(areas["round"], areas["convex"], rtol=1e-12, atol=0)
    assert np.allclose(areas["nonconvex"], areas["convex"], rtol=1e-12, atol=0)
    mixture = areas["nonconvex"]
    assert mixture[SETS.is_cluster].sum() / mixture.sum() == pytest.approx(0.62, abs=1e-12)


def test_clusters_are_non_convex_and_the_convex_set_holds_their_scaled_hulls():
    for k in np.flatnonzero(SETS.is_cluster)[::5]:
        cluster, replaced = SETS.nonconvex[k], SETS.convex[k]
        assert internal_angles(cluster).max() > math.pi + 1e-6
        assert internal_angles(replaced).max() < math.pi + 1e-9
        hull = convex_hull(cluster)
        factor = math.sqrt(polygon_area(cluster) / polygon_area(hull))
        # similar polygons: the replacement is the hull scaled about the centroids
        h = Polygon(hull)
        scaled = shapely.affinity.scale(h, factor, factor, origin=h.centroid)
        moved = shapely.affinity.translate(scaled, -scaled.centroid.x, -scaled.centroid.y)
        assert moved.symmetric_difference(Polygon(replaced)).area < 1e-9 * polygon_area(cluster)
    for k in np.flatnonzero(~SETS.is_cluster)[::9]:
        assert np.array_equal(SETS.nonconvex[k], SETS.convex[k])
        assert internal_angles(SETS.convex[k]).min() >= math.radians(60.0) - 1e-12


def test_round_particles_are_regular_32_gons():
    corners = SETS.round[3]
    assert len(corners) == 32
    assert np.ptp(np.hypot(corners[:, 0], corners[:, 1])) < 1e-15


def test_bump_height_is_the_sagitta_between_outline_discs():
    assert bump_height(1.0, 1.0) == pytest.approx(1 - math.sqrt(0.75))
    assert bump_height(1.0, 2.0) == pytest.approx(1.0)


def test_written_files_hold_the_bodies_and_the_wall(tmp_path):
    assert drum_particles.main(["--shapes", "nonconvex", "--count", "40", "--drum-radius", "0.15",
                                "--out", str(tmp_path)]) == 0
    bodies = np.loadtxt(tmp_path / "bodies.rigid", skiprows=2)
    assert bodies.shape == (40, 20)
    text = (tmp_path / "particles.data").read_text()
    atoms = np.loadtxt(text.split("Atoms # sphere")[1].split("Molecules")[0].strip().splitlines())
    mols = np.loadtxt(text.split("Molecules")[1].strip().splitlines())
    grains = atoms[:, 1] == 1
    mass = atoms[:, 3] * 4 / 3 * math.pi * (atoms[:, 2] / 2) ** 3
    for mol, m, x, y in bodies[:, :4]:
        mine = grains & (mols[:, 1] == mol)
        assert mass[mine].sum() == pytest.approx(m, rel=1e-9)
        assert mass[mine] @ atoms[mine, 4] / m == pytest.approx(x, abs=1e-10)
        assert mass[mine] @ atoms[mine, 5] / m == pytest.approx(y, abs=1e-10)
        assert np.count_nonzero(mols[mine, 4] > 0) == 1           # one leading disc
    # the wall: a closed ring of discs twice the grains' disc radius, surfaces on the 40 faces
    wall = atoms[~grains]
    rw = wall[0, 2] / 2
    assert rw == pytest.approx(2 * 0.25 * MEAN_RADIUS)
    apothem = 0.15 * math.cos(math.pi / 40)
    angle = np.arctan2(wall[:, 5], wall[:, 4])
    face = np.floor(angle / (2 * math.pi / 40) % 40)
    mid = (face + 0.5) * 2 * math.pi / 40
    normal = wall[:, 4] * np.cos(mid) + wall[:, 5] * np.sin(mid)
    assert np.allclose(normal - rw, apothem, atol=1e-12)
    order = np.argsort(angle)
    ring = wall[order][:, 4:6]
    gaps = np.hypot(*(np.roll(ring, -1, axis=0) - ring).T)
    assert gaps.max() <= 0.25 * MEAN_RADIUS * (1 + 1e-9)


@pytest.mark.parametrize("argv,message", [
    (["--shapes", "square"], "unknown shape set 'square': choose one of round, convex, nonconvex"),
    (["--shapes", "round", "--count", "600"], "--count must be in 1..492, got 600"),
    (["--shapes", "convex", "--drum-radius", "0.2"], "the fill does not fit in the drum: 492 particles"),
    (["--shapes", "convex", "--disc-radius", "0.6", "--spacing", "1.0"],
     "the disc spacing 0.01225 m is larger than the smallest particle"),
    (["--shapes", "round", "--round-model", "cube"], "--round-model must be disc or clump, got 'cube'"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, argv, message):
    assert drum_particles.main(argv + ["--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("ERROR: drum particles: ") and message in err and err.count("\n") == 1
    assert not (tmp_path / "particles.data").exists()


def test_seed_3_builds_its_clusters_and_seed_1_draws_what_it_drew():
    """One of seed 3's non-convex clusters takes 1375 tries (the bound was 1000: the deck stopped
    with "could not build a non-convex cluster"); a larger bound leaves every other draw alone."""
    from workflows.geometry.drum_shapes import particle_sets

    three = particle_sets(seed=3)
    assert len(three.nonconvex) == len(three.convex) == len(three.round) == 492
    # every outline of seed 1 (SETS), as drawn under the bound of 1000 (the digest of 3fc398f's)
    digest = hashlib.sha256()
    for group in (SETS.round, SETS.convex, SETS.nonconvex):
        for poly in group:
            digest.update(np.ascontiguousarray(poly, dtype=float).tobytes())
    assert digest.hexdigest() == "3756865d4294fa4588f7165e0d4162919f501acf17b09b5f1304133a5c5bacd6"
