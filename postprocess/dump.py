"""Streaming reader for LAMMPS text dump files (``dump custom``/``atom``, plain or .gz).

One frame is in memory at a time; atom counts may change between frames;
values are float64; rows are sorted by ``id`` when the dump has that column.
"""

from __future__ import annotations

import gzip
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np


class DumpFormatError(ValueError):
    """A dump file that does not follow the LAMMPS text layout; names file and line."""


@dataclass
class Frame:
    timestep: int
    box: np.ndarray                     # (3, 2) lo/hi bounds; tilt factors in ``tilt``
    columns: dict[str, np.ndarray]
    boundary: str = ""
    tilt: np.ndarray | None = None
    natoms: int = field(init=False)

    def __post_init__(self):
        first = next(iter(self.columns.values()), np.empty(0))
        self.natoms = len(first)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]


def _open(path: Path):
    if path.suffix == ".gz":
        return gzip.open(path, "rt")
    return open(path, "rt")


def iter_frames(path: str | Path) -> Iterator[Frame]:
    """Yield the frames of a text dump one at a time."""
    path = Path(path)
    with _open(path) as fh:
        lineno = 0

        def line(expect: str | None = None) -> str:
            nonlocal lineno
            text = fh.readline()
            lineno += 1
            if not text:
                raise DumpFormatError(f"{path}:{lineno}: file ends inside a frame")
            if expect is not None and not text.startswith(expect):
                raise DumpFormatError(f"{path}:{lineno}: expected '{expect}', found '{text.strip()}'")
            return text

        while True:
            head = fh.readline()
            lineno += 1
            if not head:
                return
            if not head.startswith("ITEM: TIMESTEP"):
                raise DumpFormatError(f"{path}:{lineno}: expected 'ITEM: TIMESTEP', found '{head.strip()}'")
            try:
                timestep = int(line().split()[0])
                line("ITEM: NUMBER OF ATOMS")
                natoms = int(line().split()[0])
            except (ValueError, IndexError) as exc:
                raise DumpFormatError(f"{path}:{lineno}: bad number ({exc})") from None
            box_head = line("ITEM: BOX BOUNDS").split()[3:]
            triclinic = box_head[:3] == ["xy", "xz", "yz"]
            bounds = np.array([line().split() for _ in range(3)], dtype=float)
            atoms_head = line("ITEM: ATOMS").split()[2:]
            block = [fh.readline() for _ in range(natoms)]
            lineno += natoms
            values = np.array(" ".join(block).split(), dtype=float)
            if values.size != natoms * len(atoms_head):
                raise DumpFormatError(f"{path}:{lineno}: frame at step {timestep} has "
                                      f"{values.size} values, expected {natoms} x {len(atoms_head)}")
            table = values.reshape(natoms, len(atoms_head))
            if "id" in atoms_head:
                table = table[np.argsort(table[:, atoms_head.index("id")], kind="stable")]
            columns = {name: table[:, k].copy() for k, name in enumerate(atoms_head)}
            yield Frame(timestep=timestep, box=bounds[:, :2], columns=columns,
                        boundary=" ".join(box_head[3:] if triclinic else box_head),
                        tilt=bounds[:, 2] if triclinic else None)


def read_last(path: str | Path) -> Frame:
    """The last frame of a dump (streams through the earlier ones)."""
    last = None
    for last in iter_frames(path):
        pass
    if last is None:
        raise DumpFormatError(f"{path}: no frames")
    return last
