"""STL meshes of the wall-force check decks/liggghts/validation/plate_heap.liggghts.

    python -m workflows.geometry.heap_meshes --out DIR [--nx 6 --ny 6 --nz 4 --radius 0.005]

The geometry of decks/validation/plate_heap.in, closed by walls where the
LAMMPS deck is periodic: a heap of nx x ny x nz spheres (simple cubic,
spacing 1.02 d) on a base (z = 0) against a plate across its lower end (x in
[0, 0.1 d], the dam's closed box of workflows/geometry/chute_mesh.py), a back wall at
x = -lx, lx = 1.1 (nx + 4) d, and side walls at y = 0 and y = 1.02 ny d.
Writes base.stl, sides.stl, back.stl and plate.stl, normals into the heap.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from postprocess.io.output import write_atomic
from workflows.geometry.chute_mesh import grid_triangles, oriented_triangles, dam_box, stl_text


def heap_meshes(nx: int, ny: int, nz: int, radius: float) -> dict[str, list]:
    if min(nx, ny, nz) < 1 or radius <= 0:
        raise ValueError(f"nx, ny, nz must be >= 1 and radius > 0, got {nx}, {ny}, {nz}, {radius}")
    d = 2 * radius
    lx, ly, top = 1.1 * (nx + 4) * d, 1.02 * ny * d, (nz + 6) * d
    x_hi = 0.2 * d

    def rect(p0, u, v):
        return np.array([[p0, p0 + v], [p0 + u, p0 + u + v]])

    base = oriented_triangles(grid_triangles(rect(np.array([-lx, 0, 0.0]), np.array([lx + x_hi, 0, 0]),
                                np.array([0, ly, 0.0]))), np.array([0, 0, 1.0]))
    sides = []
    for y, inward in ((0.0, 1.0), (ly, -1.0)):
        sides += oriented_triangles(grid_triangles(rect(np.array([-lx, y, 0.0]), np.array([lx + x_hi, 0, 0]),
                                      np.array([0, 0, top]))), np.array([0, inward, 0]))
    back = oriented_triangles(grid_triangles(rect(np.array([-lx, 0, 0.0]), np.array([0, ly, 0]), np.array([0, 0, top]))),
                     np.array([1.0, 0, 0]))
    corners = np.array([[x, y, z] for x in (0.0, 0.1 * d) for y in (0.0, ly) for z in (-0.1 * d, top)])
    return {"base": base, "sides": sides, "back": back, "plate": dam_box(corners)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.geometry.heap_meshes", description=__doc__.splitlines()[0])
    parser.add_argument("--nx", type=int, default=6)
    parser.add_argument("--ny", type=int, default=6)
    parser.add_argument("--nz", type=int, default=4)
    parser.add_argument("--radius", type=float, default=0.005)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    try:
        meshes = heap_meshes(args.nx, args.ny, args.nz, args.radius)
    except ValueError as error:
        print(f"heap_meshes: {error}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    for name, triangles in meshes.items():
        write_atomic(args.out / f"{name}.stl", stl_text(name, triangles).encode())
    return 0


if __name__ == "__main__":
    sys.exit(main())
