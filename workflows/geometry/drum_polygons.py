"""Study 002's drum as rigid polygons for pair_style polygon/area (decks/drum.in -var model polygon runs this).

    python -m workflows.geometry.drum_polygons --shapes round|convex|nonconvex --out DIR
        [--count N] [--drum-radius R] [--wall-sides 40] [--wall-thickness T] [--density RHO] [--seed S]

The particles are the study's sets (section 2.2; workflows/geometry/drum_shapes.py):
a convex particle is one polygon, a non-convex one the rigid cluster of the
two or three convex monomers it was built from, a round one a regular
32-gon. They are turned and packed in rows from the bottom of the drum as
the clump model packs them (workflows/geometry/drum_particles.py: the same
seed gives the same arrangement), and settle in the deck.

The drum (section 2.2): `wall_sides` (40) isosceles trapezoids, their inner
faces the regular polygon inscribed in the circle of radius R_drum, their
outer faces `wall_thickness` farther out (ours: the study gives none; a wall
only needs to be thicker than any overlap). Each trapezoid is a wall atom of
fix polygon/shape whose outline is given in the frame of its polar angle
(`theta` = that angle), so fix polygon/orbit can turn it with the ring.

Writes into DIR:
* ``particles.data``: atom style sphere, 2-d; type 1 the particles, type 2 the
  trapezoids (diameter and density there are placeholders: fix polygon/shape
  sets mass, radius and inertia from the outlines);
* ``shapes.txt``: fix polygon/shape's outlines, particles then trapezoids;
* ``particles.in``: LAMMPS variables the deck reads;
* ``particles.json``: the same facts and the set's area statistics.
Bad input stops with one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from postprocess.io.output import write_atomic
from workflows.geometry.drum_particles import DENSITY_2D, DRUM_RADIUS, pack_rows, subset_counts
from workflows.geometry.drum_shapes import MEAN_RADIUS, SHAPE_SETS, particle_sets, polygon_area, polygon_moments

WALL_THICKNESS = 2 * MEAN_RADIUS     # m, ours


def alignment(outline: np.ndarray, flip: bool) -> np.ndarray:
    """The turn (2 x 2) that lays the outline's long principal axis horizontal, a half turn more if ``flip``
    (drum_particles.aligned's, as a matrix, so that a cluster's parts turn with its outline)."""
    _, _, (sxx, syy, sxy) = polygon_moments(outline)
    angle = 0.5 * math.atan2(2.0 * sxy, syy - sxx)
    c, s = math.cos(-angle), math.sin(-angle)
    turn = np.array([[c, -s], [s, c]])
    return -turn if flip else turn


def trapezoids(drum_radius: float, sides: int, thickness: float) -> list[np.ndarray]:
    """The ring's trapezoids, counter-clockwise: inner face on the inscribed polygon, outer one `thickness` out."""
    apothem = drum_radius * math.cos(math.pi / sides)
    grow = (apothem + thickness) / apothem
    t = 2.0 * math.pi * np.arange(sides + 1) / sides
    corners = drum_radius * np.column_stack([np.cos(t), np.sin(t)])
    return [np.array([corners[k], grow * corners[k], grow * corners[k + 1], corners[k + 1]]) for k in range(sides)]


def build(shapes: str, count: int, drum_radius: float, wall_sides: int, thickness: float, density: float,
          seed: int, gap: float = 0.2) -> dict:
    if shapes not in SHAPE_SETS:
        raise ValueError(f"unknown shape set {shapes!r}: choose one of {', '.join(SHAPE_SETS)}")
    for name, value in (("drum radius", drum_radius), ("wall thickness", thickness), ("density", density)):
        if not value > 0:
            raise ValueError(f"the {name} must be > 0, got {value}")
    if wall_sides < 3:
        raise ValueError(f"the drum needs at least 3 wall sides, got {wall_sides}")
    convex_count, nonconvex_count = subset_counts(count)
    sets = particle_sets(seed, convex_count, nonconvex_count)
    outlines, parts = sets.polygons(shapes), sets.parts(shapes)
    # the clump model's draws, in its order: the same arrangement from the same seed
    rng = np.random.default_rng(seed + 7919)
    order = rng.permutation(len(outlines))
    turns = [alignment(outlines[i], bool(rng.integers(2))) for i in order]
    turned = [outlines[i] @ m.T for i, m in zip(order, turns)]
    offsets = pack_rows(turned, drum_radius * math.cos(math.pi / wall_sides), gap * MEAN_RADIUS)
    placed = [[q @ m.T + shift for q in parts[i]] for i, m, shift in zip(order, turns, offsets)]
    areas = np.array([polygon_area(outlines[i]) for i in order])
    return {"particles": placed, "areas": areas, "is_cluster": sets.is_cluster[order],
            "walls": trapezoids(drum_radius, wall_sides, thickness)}


def _body(parts: list[np.ndarray], density: float):
    """Centre of mass, mass, moment of inertia about it, and the farthest corner's distance."""
    moments = [polygon_moments(q) for q in parts]
    area = sum(a for a, _, _ in moments)
    com = sum(a * c for a, c, _ in moments) / area
    # each part's polar moment about its centroid, moved to the body's centre (parallel axes)
    polar = sum(m[0] + m[1] + a * float(np.sum((c - com) ** 2)) for a, c, m in moments)
    reach = max(float(np.hypot(*(q - com).T).max()) for q in parts)
    return com, density * area, density * polar, reach


def _shape_line(atom_id: int, parts: list[np.ndarray], com: np.ndarray, theta: float = 0.0) -> str:
    c, s = math.cos(-theta), math.sin(-theta)
    words = [str(atom_id), str(len(parts))]
    for q in parts:
        local = (q - com) @ np.array([[c, -s], [s, c]]).T
        words.append(str(len(q)))
        words += [repr(float(v)) for v in local.ravel()]
    if theta:
        words += ["theta", repr(float(theta))]
    return " ".join(words)


def write(out: Path, built: dict, args) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    atoms, shapes, effective, masses = [], [], [], []
    for k, parts in enumerate(built["particles"], start=1):
        com, mass, inertia, reach = _body(parts, args.density)
        atoms.append((k, 1, 2 * reach, *com))
        shapes.append(_shape_line(k, parts, com))
        masses.append(mass)
        # the least mass a push can meet: at the farthest corner, 1/m + reach^2/I
        effective.append(1.0 / (1.0 / mass + reach ** 2 / inertia))
    grains = len(atoms)
    for w in built["walls"]:
        com, _, _, reach = _body([w], args.density)
        k = len(atoms) + 1
        atoms.append((k, 2, 2 * reach, *com))
        shapes.append(_shape_line(k, [w], com, math.atan2(com[1], com[0])))
    half = 1.2 * (args.drum_radius + 2 * args.wall_thickness)
    lines = [f"study 002 drum, polygon model: shapes {args.shapes}, count {args.count}, seed {args.seed} "
             f"(workflows/geometry/drum_polygons.py)", "", f"{len(atoms)} atoms", "2 atom types", "",
             f"{-half!r} {half!r} xlo xhi", f"{-half!r} {half!r} ylo yhi", "-0.05 0.05 zlo zhi", "",
             "Atoms # sphere", ""]
    lines += [f"{i} {t} {d!r} 1.0 {float(x)!r} {float(y)!r} 0.0" for i, t, d, x, y in atoms]
    write_atomic(out / "particles.data", ("\n".join(lines) + "\n").encode())
    write_atomic(out / "shapes.txt", ("# atom-ID nparts nv x y ... [theta T] (workflows/geometry/drum_polygons.py)\n"
                                      + "\n".join(shapes) + "\n").encode())
    areas, masses = built["areas"], np.array(masses)
    reach_all = max(a[2] for a in atoms) / 2
    facts = {"model": "polygon", "shapes": args.shapes, "count": args.count, "seed": args.seed,
             "drum_radius": args.drum_radius, "wall_sides": args.wall_sides, "wall_thickness": args.wall_thickness,
             "parts": sum(len(p) for p in built["particles"]),
             "mean_radius": float(np.mean(np.sqrt(areas / math.pi))),
             "median_area": float(np.median(areas)), "mean_area": float(areas.mean()),
             "solid_area": float(areas.sum()),
             "nonconvex_area_share": float(areas[built["is_cluster"]].sum() / areas.sum()),
             "smallest_mass": float(masses.min()), "smallest_effective_mass": float(min(effective)),
             "largest_reach": reach_all, "density": args.density}
    write_atomic(out / "particles.json", (json.dumps(facts, indent=1, sort_keys=True) + "\n").encode())
    variables = [f"variable particle_count equal {args.count}",
                 f"variable grain_atoms equal {grains}",
                 f"variable mean_radius equal {facts['mean_radius']!r}",
                 f"variable smallest_mass equal {facts['smallest_mass']!r}",
                 f"variable smallest_effective_mass equal {facts['smallest_effective_mass']!r}",
                 f"variable mean_particle_mass equal {float(masses.mean())!r}",
                 "variable mean_particle_discs equal 1",
                 f"variable largest_reach equal {reach_all!r}",
                 f"variable drum_radius_used equal {args.drum_radius!r}"]
    write_atomic(out / "particles.in", ("\n".join(variables) + "\n").encode())
    return facts


def parse_args(argv=None):
    parser = argparse.ArgumentParser(prog="python -m workflows.geometry.drum_polygons",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--shapes", required=True, choices=SHAPE_SETS)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--count", type=int, default=492)
    parser.add_argument("--drum-radius", type=float, default=DRUM_RADIUS)
    parser.add_argument("--wall-sides", type=int, default=40)
    parser.add_argument("--wall-thickness", type=float, default=WALL_THICKNESS)
    parser.add_argument("--density", type=float, default=DENSITY_2D)
    parser.add_argument("--seed", type=int, default=1)
    return parser.parse_args(argv)


def main(argv=None) -> int:
    args = parse_args(argv)
    try:
        built = build(args.shapes, args.count, args.drum_radius, args.wall_sides, args.wall_thickness,
                      args.density, args.seed)
        write(args.out, built, args)
    except (ValueError, RuntimeError) as error:
        print(f"ERROR: drum_polygons: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
