"""A scene of rigid polygon particles as LAMMPS input: a data file and the outlines of fix polygon/shape.

    python -m workflows.geometry.polygon_scene SCENE.json OUT_DIR

SCENE.json:
    {"particles": [{"parts": [[[x, y], ...], ...], "velocity": [vx, vy], "omega": w}, ...],
     "box": [xlo, xhi, ylo, yhi]}     # box optional: the particles' extent with a margin

Each particle is one convex polygon, or a rigid cluster of up to three
(study 002, section 2.2), given as it lies now in the world frame, corners
counter-clockwise. Its atom goes to the area centroid of its parts (the
centre of mass: the density is uniform), and the corners are written
relative to it, at angle 0. IDs are the particles' order, from 1.

Writes OUT_DIR/scene.data (atom style sphere, 2-d: the diameter and
density there are placeholders; fix polygon/shape sets mass and radius from
the outline) and OUT_DIR/shapes.txt (fix polygon/shape's file). A scene
that is not one is refused with a message naming the particle and part.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

MAX_PARTS = 3
MAX_CORNERS = 32


class SceneError(ValueError):
    pass


def part_moments(corners: np.ndarray) -> tuple[float, np.ndarray]:
    """Area and area centroid of a polygon (shoelace)."""
    x, y = corners[:, 0], corners[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    c = x * yn - xn * y
    area = 0.5 * c.sum()
    centroid = np.array([((x + xn) * c).sum(), ((y + yn) * c).sum()]) / (6.0 * area)
    return float(area), centroid


def check_part(corners: np.ndarray, where: str) -> None:
    if corners.ndim != 2 or corners.shape[1] != 2:
        raise SceneError(f"{where}: corners must be [x, y] pairs")
    if not 3 <= len(corners) <= MAX_CORNERS:
        raise SceneError(f"{where}: {len(corners)} corners; a part has 3..{MAX_CORNERS}")
    if not np.all(np.isfinite(corners)):
        raise SceneError(f"{where}: a corner is not a finite number")
    a, b, d = corners, np.roll(corners, -1, axis=0), np.roll(corners, -2, axis=0)
    turn = (b[:, 0] - a[:, 0]) * (d[:, 1] - b[:, 1]) - (b[:, 1] - a[:, 1]) * (d[:, 0] - b[:, 0])
    if np.any(turn <= 0):
        raise SceneError(f"{where}: not convex and counter-clockwise at corner {int(np.argmax(turn <= 0)) + 2}")


def read_scene(path: Path) -> dict:
    try:
        scene = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise SceneError(f"{path}: {error}") from None
    particles = scene.get("particles") if isinstance(scene, dict) else None
    if not isinstance(particles, list) or not particles:
        raise SceneError(f"{path}: expected {{\"particles\": [...]}} with at least one particle")
    out = []
    for k, p in enumerate(particles, start=1):
        where = f"{path}: particle {k}"
        parts = p.get("parts") if isinstance(p, dict) else None
        if not isinstance(parts, list) or not 1 <= len(parts) <= MAX_PARTS:
            raise SceneError(f"{where}: 'parts' must list 1..{MAX_PARTS} convex polygons")
        arrays = []
        for m, part in enumerate(parts, start=1):
            try:
                corners = np.asarray(part, dtype=float)
            except (TypeError, ValueError):
                raise SceneError(f"{where}, part {m}: corners must be [x, y] pairs") from None
            check_part(corners, f"{where}, part {m}")
            arrays.append(corners)
        velocity = np.asarray(p.get("velocity", [0.0, 0.0]), dtype=float)
        omega = float(p.get("omega", 0.0))
        if velocity.shape != (2,) or not np.all(np.isfinite(velocity)) or not np.isfinite(omega):
            raise SceneError(f"{where}: 'velocity' must be [vx, vy] and 'omega' a number")
        out.append({"parts": arrays, "velocity": velocity, "omega": omega})
    return {"particles": out, "box": scene.get("box")}


def write_scene(scene: dict, out: Path) -> None:
    from postprocess.io.output import write_atomic

    rows, shapes, lo, hi = [], [], np.full(2, np.inf), np.full(2, -np.inf)
    for k, p in enumerate(scene["particles"], start=1):
        moments = [part_moments(c) for c in p["parts"]]
        area = sum(a for a, _ in moments)
        com = sum(a * c for a, c in moments) / area
        reach = max(float(np.max(np.hypot(*(c - com).T))) for c in p["parts"])
        words = [str(k), str(len(p["parts"]))]
        for c in p["parts"]:
            words.append(str(len(c)))
            words += [repr(float(v)) for v in (c - com).ravel()]
        shapes.append(" ".join(words))
        lo, hi = np.minimum(lo, com - reach), np.maximum(hi, com + reach)
        rows.append((k, [float(c) for c in com], reach, [float(v) for v in p["velocity"]], p["omega"]))
    box = scene["box"]
    if box is None:
        margin = 0.5 * (hi - lo).max()
        box = [lo[0] - margin, hi[0] + margin, lo[1] - margin, hi[1] + margin]
    if not (isinstance(box, list) and len(box) == 4 and all(isinstance(b, (int, float)) for b in box)
            and box[0] < box[1] and box[2] < box[3]):
        raise SceneError(f"'box' must be [xlo, xhi, ylo, yhi] with xlo < xhi and ylo < yhi, got {box}")
    box = [float(b) for b in box]
    data = ["LAMMPS data file: polygon scene (workflows/geometry/polygon_scene.py)", "",
            f"{len(rows)} atoms", "1 atom types", "",
            f"{box[0]!r} {box[1]!r} xlo xhi", f"{box[2]!r} {box[3]!r} ylo yhi", "-0.5 0.5 zlo zhi", "",
            "Atoms # sphere", ""]
    data += [f"{k} 1 {2 * reach!r} 1.0 {com[0]!r} {com[1]!r} 0.0" for k, com, reach, _, _ in rows]
    data += ["", "Velocities", ""]
    data += [f"{k} {v[0]!r} {v[1]!r} 0.0 0.0 0.0 {w!r}" for k, _, _, v, w in rows]
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "shapes.txt", ("# atom-ID nparts nv x y ... (body frame, about the centre of mass)\n"
                                      + "\n".join(shapes) + "\n").encode())
    write_atomic(out / "scene.data", ("\n".join(data) + "\n").encode())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.geometry.polygon_scene",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("scene", type=Path)
    parser.add_argument("out", type=Path)
    args = parser.parse_args(argv)
    try:
        write_scene(read_scene(args.scene), args.out)
    except SceneError as error:
        print(f"ERROR: polygon_scene: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
