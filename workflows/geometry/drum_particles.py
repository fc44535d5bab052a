"""Write the particles and the drum wall of study 002 for LAMMPS (decks/drum.in runs this).

    python -m workflows.geometry.drum_particles --shapes round|convex|nonconvex --out DIR
        [--count N] [--drum-radius R] [--disc-radius F] [--spacing F]
        [--round-model disc|clump] [--density RHO] [--wall-sides 40] [--seed S]

Writes into DIR:
* ``particles.data``: a LAMMPS data file (atom_style sphere plus the
  ``Molecules`` section of ``fix property/atom mol d_rot_share d_orbit_share
  d_particle_radius``): type 1 the grains' discs, type 2 the wall's discs,
  molecule 0 the wall; d_particle_radius is the particle's equivalent radius
  on its first disc and 0 elsewhere (the deck dumps one row per particle);
  per-atom masses are the discs' weights
  (workflows.geometry.drum_clumps);
* ``bodies.rigid``: the bodies' exact mass, centre and inertia for
  ``fix rigid/small ... infile`` (clump models only);
* ``particles.in``: LAMMPS variables the deck reads (counts, the mean radius,
  the clump flag, the drum radius, the smallest body mass);
* ``particles.json``: the same facts and the set's area statistics.

Placement: each particle turned with its long axis horizontal (a random half
turn kept), then packed in rows from the bottom of the drum with gaps of
``gap`` mean radii: the drop-and-settle stage of the deck settles them.

The drum (study 002, section 2.2): ``wall_sides`` (40) isosceles trapezoids
whose inner faces form a regular polygon inscribed in the circle of radius
R_drum; each face is a row of frozen discs of twice the grains' disc radius,
their surfaces on the face, no farther apart than the spacing. Bad input stops
with one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from postprocess.io.output import write_atomic
from workflows.geometry.drum_clumps import Clump, bump_height, fill_polygon, outline_points
from workflows.geometry.drum_shapes import (CONVEX_COUNT, MEAN_RADIUS, NONCONVEX_COUNT, SHAPE_SETS,
                                   ParticleSets, particle_sets, polygon_area, polygon_moments)

DENSITY_2D = 5000.0       # kg/m^2, Table 1
DRUM_RADIUS = 0.5         # m: Table 1 says "drum diameter 0.5 m", which 492 grains cannot fit
# wall discs twice the grains' disc radius, at the grains' spacing: a grain's
# disc meeting the wall at speed cannot pass between two of them
WALL_DISC_FACTOR = 2.0


def subset_counts(count: int) -> tuple[int, int]:
    """Convex and non-convex counts of a ``count``-particle subset in the study's 178 : 314 ratio."""
    total = CONVEX_COUNT + NONCONVEX_COUNT
    if not 1 <= count <= total:
        raise ValueError(f"--count must be in 1..{total}, got {count}")
    convex = round(count * CONVEX_COUNT / total)
    return convex, count - convex


def aligned(corners: np.ndarray, flip: bool) -> np.ndarray:
    """The polygon turned so that its long principal axis is horizontal (half turn if ``flip``)."""
    _, _, (sxx, syy, sxy) = polygon_moments(corners)
    angle = 0.5 * math.atan2(2.0 * sxy, syy - sxx)     # direction of largest int x'^2
    c, s = math.cos(-angle), math.sin(-angle)
    turned = corners @ np.array([[c, -s], [s, c]]).T
    return -turned if flip else turned


def pack_rows(polygons: list[np.ndarray], radius: float, gap: float) -> list[np.ndarray]:
    """Translations that pack the polygons in rows from the bottom of a circle of ``radius``."""
    widths = [np.ptp(p[:, 0]) for p in polygons]
    height = max(np.ptp(p[:, 1]) for p in polygons) + gap
    offsets, k, y0 = [], 0, -radius + gap
    while k < len(polygons):
        y1 = y0 + height
        if y1 > radius - gap:
            break
        extreme = max(abs(y0), abs(y1))     # the chord is narrowest there
        half = math.sqrt(max((radius - gap) ** 2 - extreme ** 2, 0.0))
        x = -half
        while k < len(polygons) and x + widths[k] <= half:
            p = polygons[k]
            offsets.append(np.array([x - p[:, 0].min(), y0 - p[:, 1].min()]))
            x += widths[k] + gap
            k += 1
        y0 = y1
    if k < len(polygons):
        solid = sum(polygon_area(p) for p in polygons)
        raise ValueError(f"the fill does not fit in the drum: {len(polygons)} particles "
                         f"(solid area {solid:.4g} m^2) in a drum of radius {radius + gap:g} m; "
                         f"only {k} could be placed")
    return offsets


def wall_discs(drum_radius: float, sides: int, disc_radius: float, spacing: float) -> np.ndarray:
    """Disc centres whose surfaces form the inner faces of the trapezoid ring."""
    # centres on the polygon whose edges lie disc_radius outside the faces
    outer = drum_radius + disc_radius / math.cos(math.pi / sides)
    t = 2.0 * math.pi * np.arange(sides) / sides
    return outline_points(outer * np.column_stack([np.cos(t), np.sin(t)]), spacing)


def build(shapes: str, count: int, drum_radius: float, disc_radius: float, spacing: float,
          round_model: str, density: float, wall_sides: int, seed: int, gap: float = 0.2):
    """Everything the writers need: per-particle polygons, clumps, translations, wall discs."""
    if shapes not in SHAPE_SETS:
        raise ValueError(f"unknown shape set {shapes!r}: choose one of {', '.join(SHAPE_SETS)}")
    if round_model not in ("disc", "clump"):
        raise ValueError(f"--round-model must be disc or clump, got {round_model!r}")
    for name, value in (("drum radius", drum_radius), ("disc radius", disc_radius),
                        ("spacing", spacing), ("density", density)):
        if not value > 0:
            raise ValueError(f"the {name} must be > 0, got {value}")
    if wall_sides < 3:
        raise ValueError(f"the drum needs at least 3 wall sides, got {wall_sides}")
    convex_count, nonconvex_count = subset_counts(count)
    sets: ParticleSets = particle_sets(seed, convex_count, nonconvex_count)
    polygons = sets.polygons(shapes)
    areas = np.array([polygon_area(p) for p in polygons])
    smallest = math.sqrt(areas.min() / math.pi)
    if spacing > smallest:
        raise ValueError(f"the disc spacing {spacing:.4g} m is larger than the smallest particle "
                         f"(equivalent radius {smallest:.4g} m)")
    rng = np.random.default_rng(seed + 7919)
    order = rng.permutation(len(polygons))
    turned = [aligned(polygons[i], bool(rng.integers(2))) for i in order]
    apothem = drum_radius * math.cos(math.pi / wall_sides)
    offsets = pack_rows(turned, apothem, gap * MEAN_RADIUS)
    disc_model = shapes == "round" and round_model == "disc"
    clumps: list[Clump | None] = []
    for p in turned:
        clumps.append(None if disc_model else fill_polygon(p, disc_radius, spacing, density))
    return {"order": order, "polygons": turned, "offsets": offsets, "clumps": clumps,
            "areas": areas[order], "is_cluster": sets.is_cluster[order],
            "wall": wall_discs(drum_radius, wall_sides, WALL_DISC_FACTOR * disc_radius, spacing),
            "disc_model": disc_model}


def _sphere_density(mass: float, radius: float) -> float:
    # the wheel's atom_style sphere sets mass = density 4/3 pi r^3 in 2-D too (measured)
    return mass / (4.0 / 3.0 * math.pi * radius ** 3)


def write(out: Path, built: dict, args) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    atoms, molecules, bodies = [], [], []
    wall_mass = 1.0e6 * DENSITY_2D * math.pi * args.drum_radius ** 2
    atom_id = 0
    for mol, (poly, shift, clump, area) in enumerate(
            zip(built["polygons"], built["offsets"], built["clumps"], built["areas"]), start=1):
        r_eq = math.sqrt(area / math.pi)
        if clump is None:
            atom_id += 1
            mass = args.density * area
            centre = polygon_moments(poly)[1] + shift
            atoms.append((atom_id, 1, 2 * r_eq, _sphere_density(mass, r_eq), *centre))
            molecules.append((atom_id, mol, 0.5 * mass * r_eq ** 2, 0.0, r_eq))
            continue
        for k, (xy, w, q, j) in enumerate(zip(clump.centres + shift, clump.weights,
                                              clump.rot_share, clump.orbit_share)):
            atom_id += 1
            atoms.append((atom_id, 1, 2 * clump.disc_radius, _sphere_density(w, clump.disc_radius), *xy))
            # the first disc leads: its particle radius marks the body's row in the dump
            molecules.append((atom_id, mol, q, j, r_eq if k == 0 else 0.0))
        c = clump.centre + shift
        bodies.append((mol, clump.mass, c[0], c[1], 0.0, *clump.inertia))
    grains = atom_id
    for xy in built["wall"]:
        atom_id += 1
        r_wall = WALL_DISC_FACTOR * args.disc_radius
        atoms.append((atom_id, 2, 2 * r_wall, _sphere_density(wall_mass, r_wall), *xy))
        molecules.append((atom_id, 0, 0.0, 0.0, 0.0))
    half = 1.2 * (args.drum_radius + 2 * WALL_DISC_FACTOR * args.disc_radius)
    lines = [f"study 002 drum: shapes {args.shapes}, count {args.count}, seed {args.seed} "
             f"(workflows/geometry/drum_particles.py)", "",
             f"{atom_id} atoms", "2 atom types", "",
             f"{-half:.10g} {half:.10g} xlo xhi", f"{-half:.10g} {half:.10g} ylo yhi",
             "-0.05 0.05 zlo zhi", "", "Atoms # sphere", ""]
    lines += [f"{i} {t} {d:.10g} {rho:.12g} {x:.12g} {y:.12g} 0" for i, t, d, rho, x, y in atoms]
    lines += ["", "Molecules", ""]
    lines += [f"{i} {m} {q:.12g} {j:.12g} {r:.10g}" for i, m, q, j, r in molecules]
    _atomic_text(out / "particles.data", "\n".join(lines) + "\n")
    if bodies:
        rows = ["# study 002 clumps: mol mass xcm ycm zcm ixx iyy izz ixy ixz iyz "
                "vxcm vycm vzcm lx ly lz ix iy iz (fix rigid/small infile)", str(len(bodies))]
        rows += [" ".join(f"{v:.15g}" for v in b) + " 0 0 0 0 0 0 0 0 0" for b in bodies]
        _atomic_text(out / "bodies.rigid", "\n".join(rows) + "\n")
    areas = built["areas"]
    masses = args.density * areas
    # the smallest mass a contact can meet: a body's own, or I / d^2 for a push at its
    # farthest disc (a thin body turns before it moves: its damping and spring act on that)
    effective = []
    for clump, area in zip(built["clumps"], areas):
        mass = args.density * area
        if clump is None:
            effective.append(0.5 * mass)        # a disc: I / r^2 = m / 2
            continue
        reach = np.hypot(*(clump.centres - clump.centre).T).max() + clump.disc_radius
        effective.append(min(mass, clump.inertia[2] / reach ** 2))
    discs_per = [1 if c is None else len(c.centres) for c in built["clumps"]]
    facts = {
        "shapes": args.shapes, "count": args.count, "seed": args.seed,
        "round_model": args.round_model, "clumps": not built["disc_model"],
        "drum_radius": args.drum_radius, "wall_sides": args.wall_sides,
        "disc_radius": args.disc_radius, "spacing": args.spacing,
        "bump_height": bump_height(args.disc_radius, args.spacing),
        "grain_discs": grains, "wall_discs": len(built["wall"]),
        "discs_per_particle_mean": float(np.mean(discs_per)),
        "thin_particles": sum(1 for c in built["clumps"] if c is not None and c.disc_radius < args.disc_radius),
        "mean_radius": float(np.mean(np.sqrt(areas / math.pi))),
        "median_area": float(np.median(areas)), "mean_area": float(areas.mean()),
        "solid_area": float(areas.sum()),
        "nonconvex_area_share": float(areas[built["is_cluster"]].sum() / areas.sum()),
        "smallest_mass": float(masses.min()), "smallest_effective_mass": float(min(effective)),
        "density": args.density,
    }
    _atomic_text(out / "particles.json", json.dumps(facts, indent=1, sort_keys=True) + "\n")
    variables = [f"variable particle_count equal {args.count}",
                 f"variable grain_discs equal {grains}",
                 f"variable clumps equal {int(facts['clumps'])}",
                 f"variable mean_radius equal {facts['mean_radius']:.12g}",
                 f"variable smallest_mass equal {facts['smallest_mass']:.12g}",
                 f"variable smallest_effective_mass equal {facts['smallest_effective_mass']:.12g}",
                 f"variable mean_particle_mass equal {float(masses.mean()):.12g}",
                 f"variable mean_particle_discs equal {facts['discs_per_particle_mean']:.12g}",
                 f"variable drum_radius_used equal {args.drum_radius:.12g}"]
    _atomic_text(out / "particles.in", "\n".join(variables) + "\n")
    return facts


def _atomic_text(path: Path, text: str) -> None:
    write_atomic(path, text.encode())


def parse_args(argv=None):
    p = argparse.ArgumentParser(prog="python -m workflows.geometry.drum_particles", description=__doc__.split("\n")[0])
    p.add_argument("--shapes", required=True, help="round, convex or nonconvex")
    p.add_argument("--out", required=True, type=Path)
    p.add_argument("--count", type=int, default=CONVEX_COUNT + NONCONVEX_COUNT)
    p.add_argument("--drum-radius", type=float, default=DRUM_RADIUS)
    p.add_argument("--disc-radius", type=float, default=0.25,
                   help="clump disc radius in mean radii R_mean (default 0.25)")
    p.add_argument("--spacing", type=float, default=None,
                   help="largest distance between outline discs in R_mean (default: the disc radius)")
    p.add_argument("--round-model", default="disc")
    p.add_argument("--density", type=float, default=DENSITY_2D)
    p.add_argument("--wall-sides", type=int, default=40)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    if args.spacing is None:
        args.spacing = args.disc_radius
    args.disc_radius *= MEAN_RADIUS
    args.spacing *= MEAN_RADIUS
    return args


def main(argv=None) -> int:
    args = parse_args(argv)
    try:
        built = build(args.shapes, args.count, args.drum_radius, args.disc_radius, args.spacing,
                      args.round_model, args.density, args.wall_sides, args.seed)
        facts = write(args.out, built, args)
    except ValueError as exc:
        print(f"ERROR: drum particles: {exc}", file=sys.stderr)
        return 2
    print(f"{facts['count']} {facts['shapes']} particles, {facts['grain_discs']} grain discs, "
          f"{facts['wall_discs']} wall discs -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
