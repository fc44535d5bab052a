"""ASCII STL meshes of the study-001 chute for the LIGGGHTS decks (decks/liggghts/).

    python -m workflows.geometry.chute_mesh --angle 40 [--dam-thick 0.05] [--arc-tolerance 1e-6]
                                   [--max-facet 0.05] --out DIR

writes into DIR: ``bed.stl`` (incline, cylindrical transition, run-out),
``sides.stl`` (the walls at y = +-half width), ``back.stl`` (normal to the
incline at its top corner), ``end.stl`` (the run-out's end, 0.5 m tall;
the side and back walls reach 0.19 m above the top corner), ``dam.stl`` (the
dam block, a closed box) and ``meshes.json`` (the parameters, the facet
resolution and the largest distance of the mesh from the analytic bed).

Geometry comes from decks/include/chute_bed.in and chute_dam.in
(``workflows.geometry.chute_geometry``), the same numbers the LAMMPS walls use.

Resolution: the incline and the run-out are planes, cut into facets no longer
than ``max_facet`` along the flow and across it (LIGGGHTS bins each triangle;
metre-long slivers slow its wall search). The transition's arc is cut into
chords whose sagitta R (1 - cos(dphi / 2)) is at most ``arc_tolerance``
(default 1e-6 m, 180 chords at 40 deg); a chord lies above the arc, so a ball
on the mesh rides at most that much higher than on the LAMMPS cylinder. The
default is finer than the geometry needs because each chord vertex is a small
impact for a ball rolling over it (workflows/engines/liggghts_run.py, ARC_TOLERANCE).

Orientation: every facet's normal (right-hand rule on its vertex order, and
the written ``facet normal``) points into the flow domain; the dam's points
out of the block. The side, back and end walls reach 2 cm below the bed, so
the bed's whole outline lies on a wall: the container has no gap for a ball
to leak through.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from postprocess.io.output import write_atomic, write_json
from workflows.geometry.chute_geometry import ChuteGeometry

# The side and back walls reach this far above the top corner [m], just under
# the box top of decks/include/chute_bed.in (z_top + 0.2; LIGGGHTS keeps
# meshes inside the box). The end wall is END_WALL_HEIGHT tall: a splash off
# the dam rises v^2 / 2g = 0.46 m at 3 m/s, and a ball above a mesh wall
# leaves the box, where the LAMMPS planes are unbounded.
WALL_HEADROOM = 0.19
END_WALL_HEIGHT = 0.5
# The side, back and end walls reach WALL_FOOT below the bed, so that no gap
# opens along the bed's edges; the side walls' columns follow the bed on a
# coarse profile (transition chords of SIDE_ARC_TOLERANCE): columns on the
# bed's own fine chords would be slivers a few mm wide and a metre tall, which
# LIGGGHTS 3.8 rejects (it aborts without a message after reading the bed)
WALL_FOOT = 0.02
SIDE_ARC_TOLERANCE = 5e-5


def _split(length: float, max_piece: float) -> np.ndarray:
    """0..length in equal pieces no longer than max_piece."""
    return np.linspace(0.0, length, max(1, math.ceil(length / max_piece - 1e-9)) + 1)


def arc_facets(radius: float, angle: float, tolerance: float) -> int:
    """Chords needed for an arc of ``angle`` rad so that each chord's sagitta is <= tolerance."""
    if tolerance >= radius:
        return 1
    return max(1, math.ceil(angle / (2 * math.acos(1 - tolerance / radius)) - 1e-12))


def bed_profile(geometry: ChuteGeometry, arc_tolerance: float, max_facet: float) -> np.ndarray:
    """Arc lengths of the bed's profile vertices: the incline's and run-out's pieces, the arc's chords."""
    incline = _split(geometry.incline, max_facet)
    n_arc = arc_facets(geometry.radius, geometry.theta, arc_tolerance)
    arc = geometry.incline + np.linspace(0.0, geometry.transition, n_arc + 1)
    runout = geometry.incline + geometry.transition + _split(geometry.runout, max_facet)
    return np.concatenate([incline, arc[1:], runout[1:]])


def grid_triangles(rows: np.ndarray) -> list:
    """Triangles of a structured grid of points rows[i][j] (i along, j across)."""
    triangles = []
    for i in range(rows.shape[0] - 1):
        for j in range(rows.shape[1] - 1):
            a, b, c, d = rows[i, j], rows[i + 1, j], rows[i + 1, j + 1], rows[i, j + 1]
            triangles += [(a, b, c), (a, c, d)]
    return triangles


def oriented_triangles(triangles: list, inward: np.ndarray) -> list:
    """Each triangle ordered so that its normal has a positive component along ``inward``."""
    out = []
    for a, b, c in triangles:
        if np.dot(np.cross(b - a, c - a), inward) < 0:
            b, c = c, b
        out.append((a, b, c))
    return out


def chute_meshes(geometry: ChuteGeometry, dam_thick: float | None, arc_tolerance: float = 1e-6,
                 max_facet: float = 0.05) -> dict[str, list]:
    """Triangles (vertex triples) of each mesh; ``dam`` only when dam_thick is given."""
    if arc_tolerance <= 0 or max_facet <= 0:
        raise ValueError(f"arc_tolerance and max_facet must be > 0, got {arc_tolerance}, {max_facet}")
    if dam_thick is not None and dam_thick <= 0:
        raise ValueError(f"dam_thick must be > 0, got {dam_thick}")
    s = bed_profile(geometry, arc_tolerance, max_facet)
    x, z, _ = geometry.bed_point(s)
    w = geometry.half_width
    y = -w + _split(2 * w, max_facet)
    bed_rows = np.array([[(xi, yj, zi) for yj in y] for xi, zi in zip(x, z)])
    bed = grid_triangles(bed_rows)

    top = geometry.z_top + WALL_HEADROOM
    # side walls: columns on a coarse profile, reaching WALL_FOOT below the bed
    xs, zs_bed, _ = geometry.bed_point(bed_profile(geometry, SIDE_ARC_TOLERANCE, max_facet))
    pieces = math.ceil((top - float(np.min(zs_bed)) + WALL_FOOT) / max_facet)
    sides = []
    for y_wall, inward in ((-w, 1.0), (w, -1.0)):
        rows = np.array([[(xi, y_wall, zi - WALL_FOOT + (top - zi + WALL_FOOT) * k / pieces)
                          for k in range(pieces + 1)] for xi, zi in zip(xs, zs_bed)])
        sides += oriented_triangles(grid_triangles(rows), np.array([0.0, inward, 0.0]))

    th = geometry.theta
    up_the_wall = np.array([math.sin(th), 0.0, math.cos(th)])
    corner = np.array([0.0, 0.0, geometry.z_top])
    t = -WALL_FOOT + _split(WALL_HEADROOM / math.cos(th) + WALL_FOOT, max_facet)
    back_rows = np.array([[corner + tk * up_the_wall + np.array([0.0, yj, 0.0]) for yj in y] for tk in t])
    back = oriented_triangles(grid_triangles(back_rows), np.array([math.cos(th), 0.0, -math.sin(th)]))

    zs = -WALL_FOOT + _split(END_WALL_HEIGHT + WALL_FOOT, max_facet)
    end_rows = np.array([[(geometry.x_end, yj, zk) for yj in y] for zk in zs])
    end = oriented_triangles(grid_triangles(end_rows), np.array([-1.0, 0.0, 0.0]))

    # the bed's normal (sin phi, 0, cos phi) points up everywhere: up is into the flow
    meshes = {"bed": oriented_triangles(bed, np.array([0.0, 0.0, 1.0])), "sides": sides, "back": back, "end": end}
    if dam_thick is not None:
        meshes["dam"] = dam_box(geometry.dam_corners(dam_thick))
    return meshes


def dam_box(corners: np.ndarray) -> list:
    """The 12 triangles of a box from its 8 corners (index bits along, across, up), normals outward."""
    centre = corners.mean(axis=0)
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    triangles = []
    for q in faces:
        a, b, c, d = (corners[k] for k in q)
        for tri in ((a, b, c), (a, c, d)):
            triangles += oriented_triangles([tri], (sum(tri) / 3) - centre)
    return triangles


def facet_normal(a, b, c) -> np.ndarray:
    n = np.cross(b - a, c - a)
    return n / np.linalg.norm(n)


def stl_text(name: str, triangles: list) -> str:
    lines = [f"solid {name}"]
    for a, b, c in triangles:
        n = facet_normal(a, b, c)
        lines.append(f"  facet normal {n[0]:.9e} {n[1]:.9e} {n[2]:.9e}")
        lines.append("    outer loop")
        for v in (a, b, c):
            lines.append(f"      vertex {v[0]:.9e} {v[1]:.9e} {v[2]:.9e}")
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append(f"endsolid {name}")
    return "\n".join(lines) + "\n"


def read_stl(path: Path) -> np.ndarray:
    """Triangles of an ASCII STL file, shape (n, 3, 3)."""
    vertices = [[float(v) for v in line.split()[1:4]]
                for line in Path(path).read_text().splitlines() if line.strip().startswith("vertex")]
    if len(vertices) % 3:
        raise ValueError(f"{path}: {len(vertices)} vertices is not a whole number of triangles")
    return np.array(vertices).reshape(-1, 3, 3)


def largest_bed_deviation(geometry: ChuteGeometry, triangles: list) -> float:
    """Largest distance from the analytic bed of each facet's vertices, edge midpoints and centroid."""
    worst = 0.0
    for a, b, c in triangles:
        points = np.array([a, b, c, (a + b) / 2, (b + c) / 2, (a + c) / 2, (a + b + c) / 3])
        worst = max(worst, float(np.max(np.abs(geometry.bed_distance(points[:, 0], points[:, 2])))))
    return worst


def write_meshes(out: Path, angle: float, dam_thick: float | None, arc_tolerance: float,
                 max_facet: float) -> dict:
    geometry = ChuteGeometry.from_decks(angle)
    meshes = chute_meshes(geometry, dam_thick, arc_tolerance, max_facet)
    out.mkdir(parents=True, exist_ok=True)
    for name, triangles in meshes.items():
        write_atomic(out / f"{name}.stl", stl_text(name, triangles).encode())
    info = {
        "angle_deg": angle, "dam_thick": dam_thick, "arc_tolerance": arc_tolerance,
        "max_facet": max_facet, "arc_facets": arc_facets(geometry.radius, geometry.theta, arc_tolerance),
        "bed_max_deviation": largest_bed_deviation(geometry, meshes["bed"]),
        "facets": {name: len(t) for name, t in meshes.items()},
        "source": ["decks/include/chute_profile.in", "decks/include/chute_dam.in"],
    }
    write_json(out / "meshes.json", info)
    return info


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.geometry.chute_mesh", description=__doc__.splitlines()[0])
    parser.add_argument("--angle", type=float, default=40.0, help="incline angle [deg] (default 40)")
    parser.add_argument("--dam-thick", type=float, default=None,
                        help="write dam.stl, the dam this thick along the flow [m]")
    parser.add_argument("--arc-tolerance", type=float, default=1e-6,
                        help="largest sagitta of the transition's chords [m] (default 1e-6)")
    parser.add_argument("--max-facet", type=float, default=0.05,
                        help="largest facet edge on the planes [m] (default 0.05)")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    try:
        info = write_meshes(args.out, args.angle, args.dam_thick, args.arc_tolerance, args.max_facet)
    except ValueError as error:
        print(f"chute_mesh: {error}", file=sys.stderr)
        return 2
    print(f"chute_mesh: {sum(info['facets'].values())} facets in {args.out} "
          f"(arc in {info['arc_facets']} chords, bed within {info['bed_max_deviation']:.2e} m)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
