"""Frame type, error type and the column handling shared by the dump readers.

Coordinates: analyses read ``x``, ``y``, ``z``. A dump that has no ``x``
column but has unwrapped (``xu``), scaled (``xs``, LAMMPS's default
``dump atom``) or scaled unwrapped (``xsu``) ones gives ``x`` from those, in
that order of preference, computed when first read. Scaled coordinates go
through the box (triclinic included: LAMMPS's ``dump`` manual, "Triclinic
simulation boxes"; the dump holds the bounding box, from which the box's
own lo/hi are recovered by removing the tilt extents).

Duplicate column names (LIGGGHTS's tutorial decks write ``id type type x y z``)
are kept: the k-th repeat of ``name`` is named ``name#k`` (``type#2``). A
``#`` starts a comment in a LAMMPS input line, so no column that LAMMPS
writes can carry that name already.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

AXES = ("x", "y", "z")


class DumpFormatError(ValueError):
    """A dump file that does not follow the LAMMPS layout; names file and line or byte."""


@dataclass
class Frame:
    timestep: int
    box: np.ndarray                     # (3, 2) lo/hi bounds (bounding box if triclinic)
    columns: dict[str, np.ndarray]      # the dump's own columns, in file order
    boundary: str = ""
    tilt: np.ndarray | None = None      # xy, xz, yz of a triclinic box
    time: float | None = None           # simulation time, when the dump stores it
    natoms: int = field(init=False)
    _derived: dict = field(init=False, repr=False, default_factory=dict)

    def __post_init__(self):
        first = next(iter(self.columns.values()), np.empty(0))
        self.natoms = len(first)

    def __getitem__(self, name: str) -> np.ndarray:
        if name in self.columns:
            return self.columns[name]
        if name in self._derived:
            return self._derived[name]
        if name in AXES and coordinate_source(self.columns, name) is not None:
            self._derived[name] = _coordinate(self, name)
            return self._derived[name]
        raise KeyError(f"no column '{name}'; columns are {', '.join(self.columns)}")

    def __contains__(self, name: str) -> bool:
        return name in self.columns or (name in AXES and coordinate_source(self.columns, name) is not None)

    def coordinate_source(self, axis: str) -> str | None:
        """The column that ``frame[axis]`` comes from (``'x'``, ``'xu'``, ``'xs'``, ``'xsu'``)."""
        return coordinate_source(self.columns, axis)


def coordinate_source(columns, axis: str) -> str | None:
    for suffix in ("", "u", "s", "su"):
        if axis + suffix in columns:
            return axis + suffix
    return None


def box_edges(frame: Frame) -> tuple[np.ndarray, np.ndarray]:
    """The box's own lo corner and its edge lengths, from the dump's (bounding) box."""
    lo, hi = frame.box[:, 0].copy(), frame.box[:, 1].copy()
    if frame.tilt is not None:
        xy, xz, yz = frame.tilt
        lo[0] -= min(0.0, xy, xz, xy + xz)
        hi[0] -= max(0.0, xy, xz, xy + xz)
        lo[1] -= min(0.0, yz)
        hi[1] -= max(0.0, yz)
    return lo, hi - lo


def _coordinate(frame: Frame, axis: str) -> np.ndarray:
    source = coordinate_source(frame.columns, axis)
    if not source.startswith(axis + "s"):    # x or xu
        return frame.columns[source]
    k = AXES.index(axis)
    lo, length = box_edges(frame)
    value = lo[k] + frame.columns[source] * length[k]
    if frame.tilt is not None:
        xy, xz, yz = frame.tilt
        # x = xlo + xs lx + ys xy + zs xz,  y = ylo + ys ly + zs yz,  z = zlo + zs lz
        terms = {"x": (("y", xy), ("z", xz)), "y": (("z", yz),), "z": ()}[axis]
        for other, tilt in terms:
            if tilt == 0.0:
                continue
            scaled = coordinate_source(frame.columns, other)
            if scaled is None or not scaled.startswith(other + "s"):
                raise KeyError(f"scaled '{source}' in a triclinic box needs the scaled '{other}s' "
                               f"column too; columns are {', '.join(frame.columns)}")
            value = value + frame.columns[scaled] * tilt
    return value


def unique_names(names: list[str]) -> list[str]:
    """Column names with the k-th repeat of a name renamed ``name#k``."""
    seen: dict[str, int] = {}
    out = []
    for name in names:
        seen[name] = seen.get(name, 0) + 1
        out.append(name if seen[name] == 1 else f"{name}#{seen[name]}")
    return out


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
    names = unique_names(names)
    if "id" in names:
        order = _id_order(table[names.index("id")])
        if order is not None:
            table = np.take(table, order, axis=1)
    return {name: table[k] for k, name in enumerate(names)}
