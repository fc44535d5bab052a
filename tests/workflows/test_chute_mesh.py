"""The chute's STL meshes (workflows/geometry/chute_mesh.py): distance from the analytic bed,
orientation, closure, the files LIGGGHTS reads, and bad input."""

import math
import subprocess
import sys
from collections import Counter

import numpy as np
import pytest

from workflows.geometry.chute_geometry import ChuteGeometry
from workflows.geometry.chute_mesh import (arc_facets, chute_meshes, facet_normal, largest_bed_deviation, read_stl,
                                  write_meshes)


@pytest.fixture(scope="module")
def geometry():
    return ChuteGeometry.from_decks(40.0)


@pytest.fixture(scope="module")
def meshes(geometry):
    return chute_meshes(geometry, dam_thick=0.05)


def _key(p):
    return tuple(np.round(p, 9))


def _edges(triangles):
    """Directed edges of a triangle list, vertices rounded to 1e-9 m."""
    return [(_key(a), _key(b)) for t in triangles for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))]


@pytest.mark.parametrize("tolerance", [1e-4, 5e-5, 1e-5, 1e-6])
def test_bed_lies_within_its_arc_tolerance_of_the_analytic_bed(geometry, tolerance):
    bed = chute_meshes(geometry, None, arc_tolerance=tolerance)["bed"]
    worst = largest_bed_deviation(geometry, bed)
    assert worst <= tolerance * (1 + 1e-9)
    # the chords are no finer than needed: the worst sagitta is within a facet's step of the bound
    n = arc_facets(geometry.radius, geometry.theta, tolerance)
    assert worst > geometry.radius * (1 - math.cos(geometry.theta / (2 * (n + 1))))


def test_bed_vertices_lie_on_the_bed_and_the_planes_are_exact(geometry, meshes):
    vertices = np.array(meshes["bed"]).reshape(-1, 3)
    assert np.max(np.abs(geometry.bed_distance(vertices[:, 0], vertices[:, 2]))) < 1e-12
    flat = [t for t in meshes["bed"] if abs(facet_normal(*t)[0]) < 1e-12 or
            abs(facet_normal(*t)[0] - math.sin(geometry.theta)) < 1e-12]
    assert largest_bed_deviation(geometry, flat) < 1e-12


def test_default_bed_is_within_the_issue_tolerance(geometry, meshes):
    assert largest_bed_deviation(geometry, meshes["bed"]) < 1e-4


def test_normals_face_the_flow(geometry, meshes):
    for tri in meshes["bed"]:
        centroid = sum(tri) / 3
        # the bed's upward normal at the centroid's arc position: the normal of a chord of the arc
        # lies between its ends' normals, so it is within half a chord's angle of the local one
        n = facet_normal(*tri)
        phi = math.atan2(n[0], n[2])
        assert n[1] == pytest.approx(0, abs=1e-12) and n[2] > 0
        assert -1e-9 <= phi <= geometry.theta + 1e-9
        assert geometry.bed_distance(centroid[0] + 1e-3 * n[0], centroid[2] + 1e-3 * n[2]) > 0
    for tri in meshes["sides"]:
        n, centroid = facet_normal(*tri), sum(tri) / 3
        assert n @ np.array([0, -np.sign(centroid[1]), 0]) == pytest.approx(1)
    th = geometry.theta
    assert all(facet_normal(*t) @ np.array([math.cos(th), 0, -math.sin(th)]) == pytest.approx(1)
               for t in meshes["back"])
    assert all(facet_normal(*t) @ np.array([-1, 0, 0]) == pytest.approx(1) for t in meshes["end"])
    centre = np.array(meshes["dam"]).reshape(-1, 3).mean(axis=0)
    assert all(facet_normal(*t) @ (sum(t) / 3 - centre) > 0 for t in meshes["dam"])


def test_dam_is_a_closed_consistently_oriented_box(meshes):
    edges = _edges(meshes["dam"])
    assert len(meshes["dam"]) == 12
    # every edge once in each direction: watertight and consistently oriented
    assert Counter(edges) == Counter((b, a) for a, b in edges)
    assert all(count == 1 for count in Counter(edges).values())


def test_dam_stands_normal_to_the_bed_at_the_transition(geometry, meshes):
    corners = np.unique(np.array(meshes["dam"]).reshape(-1, 3).round(12), axis=0)
    assert len(corners) == 8
    x0, z0, phi = geometry.bed_point(geometry.incline)
    up = np.array([math.sin(phi), 0, math.cos(phi)])
    heights = sorted({round(float((c - [x0, 0, z0]) @ up), 9) for c in corners})
    assert heights == [-geometry.dam_depth, geometry.dam_height]
    assert sorted({round(float(c[1]), 9) for c in corners}) == [-geometry.dam_width / 2, geometry.dam_width / 2]


def _on_a_facet(point, triangles, tol=1e-9):
    """Whether point lies on one of the triangles (shape (n, 3, 3)): within tol of its
    plane and inside its three edges."""
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1)[:, None]
    on_plane = np.abs(np.einsum("ij,ij->i", point - a, n)) <= tol
    inside = np.ones(len(triangles), dtype=bool)
    for p, q in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", np.cross(q - p, point - p), n) >= -tol
    return bool(np.any(on_plane & inside))


def test_container_has_no_gap_between_bed_and_walls(geometry, meshes):
    bed_edges = Counter(frozenset(e) for e in _edges(meshes["bed"]))
    boundary = {v for e, n in bed_edges.items() if n == 1 for v in e}
    walls = np.array([t for name in ("sides", "back", "end") for t in meshes[name]])
    # the bed's whole outline (its sides, top and last rows) lies on the walls, which reach below it
    assert boundary and all(_on_a_facet(np.array(v), walls) for v in boundary)
    # and every wall reaches below the bed where they meet
    for name in ("sides", "back", "end"):
        vertices = np.array(meshes[name]).reshape(-1, 3)
        assert np.min(geometry.bed_distance(vertices[:, 0], vertices[:, 2])) < -0.01, name


def test_files_round_trip_and_report_the_resolution(tmp_path, geometry):
    info = write_meshes(tmp_path, 40.0, 0.05, 5e-5, 0.05)
    for name in ("bed", "sides", "back", "end", "dam"):
        triangles = read_stl(tmp_path / f"{name}.stl")
        assert len(triangles) == info["facets"][name]
        header = [line.split()[2:] for line in (tmp_path / f"{name}.stl").read_text().splitlines()
                  if line.strip().startswith("facet normal")]
        written = np.array(header, dtype=float)
        assert np.allclose(written, [facet_normal(*t) for t in triangles], atol=1e-8)
    assert info["bed_max_deviation"] <= 5e-5 and info["arc_facets"] == arc_facets(geometry.radius,
                                                                                   geometry.theta, 5e-5)
    assert not (tmp_path.parent / "dam.stl").exists()


def test_without_dam_there_is_no_dam_mesh(geometry):
    assert "dam" not in chute_meshes(geometry, None)


@pytest.mark.parametrize("args,message", [
    (["--angle", "-5"], "chute_mesh: angle must be between 0 and 90 degrees, got -5.0"),
    (["--angle", "90"], "chute_mesh: angle must be between 0 and 90 degrees, got 90.0"),
    (["--arc-tolerance", "0"], "chute_mesh: arc_tolerance and max_facet must be > 0, got 0.0, 0.05"),
    (["--max-facet", "-1"], "chute_mesh: arc_tolerance and max_facet must be > 0, got 1e-06, -1.0"),
    (["--dam-thick", "0"], "chute_mesh: dam_thick must be > 0, got 0.0"),
])
def test_bad_input_stops_with_a_message_and_writes_nothing(tmp_path, args, message):
    proc = subprocess.run([sys.executable, "-m", "workflows.geometry.chute_mesh", *args, "--out", str(tmp_path / "m")],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and message in proc.stderr
    assert not (tmp_path / "m").exists()
