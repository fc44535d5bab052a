"""Frame type, error type and the id ordering shared by the dump readers."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


class DumpFormatError(ValueError):
    """A dump file that does not follow the LAMMPS layout; names file and line or byte."""


@dataclass
class Frame:
    timestep: int
    box: np.ndarray                     # (3, 2) lo/hi bounds (bounding box if triclinic)
    columns: dict[str, np.ndarray]
    boundary: str = ""
    tilt: np.ndarray | None = None      # xy, xz, yz of a triclinic box
    time: float | None = None           # simulation time, when the dump stores it
    natoms: int = field(init=False)

    def __post_init__(self):
        first = next(iter(self.columns.values()), np.empty(0))
        self.natoms = len(first)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"no column '{name}' in frame at step {self.timestep}; "
                           f"columns are {', '.join(self.columns)}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.columns


def _id_order(ids: np.ndarray) -> np.ndarray | None:
    """The permutation that sorts ``ids``, or None when they are sorted already."""
    if ids.size < 2 or np.all(ids[1:] > ids[:-1]):
        return None
    lo, n = ids.min(), ids.size
    if ids.max() - lo + 1 == n:    # a permutation of a range: place, do not sort
        order = np.empty(n, dtype=np.int64)
        slots = (ids - lo).astype(np.int64)
        order[slots] = np.arange(n)
        if np.array_equal(ids[order], np.arange(lo, lo + n, dtype=ids.dtype)):
            return order
    return np.argsort(ids, kind="stable")


def _columns_by_id(table: np.ndarray, names: list[str]) -> dict[str, np.ndarray]:
    """Columns (rows of a C-contiguous (ncols, natoms) table), sorted by id if present."""
    if "id" in names:
        order = _id_order(table[names.index("id")])
        if order is not None:
            table = np.take(table, order, axis=1)
    return {name: table[k] for k, name in enumerate(names)}
