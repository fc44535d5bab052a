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


# LAMMPS ``dump custom`` keywords whose values are always numbers: a value in
# these columns that is not a number is a malformed row, never a text column
# (``element``, and ``type`` under ``dump_modify types labels``, are text)
NUMERIC_KEYWORDS = frozenset(
    "id mol proc procp1 mass x y z xs ys zs xu yu zu xsu ysu zsu ix iy iz vx vy vz fx fy fz q mux muy "
    "muz mu radius diameter omegax omegay omegaz angmomx angmomy angmomz tqx tqy tqz".split())


def printable(text, limit: int = 60) -> str:
    """``text`` (bytes or str) as one printable line: other characters escaped, long text cut."""
    if isinstance(text, (bytes, bytearray)):
        text = bytes(text).decode("ascii", errors="backslashreplace")
    out = "".join(c if c.isprintable() and ord(c) < 127 else
                  (" " if c in "\t" else c.encode("unicode_escape").decode("ascii")) for c in text)
    return out if len(out) <= limit else out[:limit] + "..."


class DumpFormatError(ValueError):
    """A dump file that does not follow the LAMMPS layout; names file and line or byte.

    The message is always one printable line, whatever bytes the file held.
    """

    def __init__(self, message: str):
        super().__init__(printable(" ".join(str(message).split()), limit=10_000))


@dataclass
class Frame:
    timestep: int
    box: np.ndarray                     # (3, 2) lo/hi bounds (bounding box if triclinic)
    columns: dict[str, np.ndarray]      # the dump's own columns, in file order
    boundary: str = ""
    tilt: np.ndarray | None = None      # xy, xz, yz of a triclinic box
    time: float | None = None           # simulation time, when the dump stores it
    text: dict[str, np.ndarray] = field(default_factory=dict)   # text columns (str arrays)
    natoms: int = field(init=False)
    _derived: dict = field(init=False, repr=False, default_factory=dict)

    def __post_init__(self):
        first = next(iter(self.columns.values()), next(iter(self.text.values()), np.empty(0)))
        self.natoms = len(first)

    def __getitem__(self, name: str) -> np.ndarray:
        if name in self.columns:
            return self.columns[name]
        if name in self.text:
            return self.text[name]
        if name in self._derived:
            return self._derived[name]
        if name in AXES and coordinate_source(self.columns, name) is not None:
            self._derived[name] = _coordinate(self, name)
            return self._derived[name]
        raise KeyError(f"no column '{name}'; columns are {', '.join(self.names)}")

    def __contains__(self, name: str) -> bool:
        return name in self.columns or name in self.text or \
            (name in AXES and coordinate_source(self.columns, name) is not None)

    @property
    def names(self) -> list[str]:
        """Every column, numeric then text."""
        return list(self.columns) + list(self.text)

    def unwrapped(self, axis: str) -> np.ndarray:
        """Positions along ``axis`` that do not jump where atoms cross a periodic boundary.

        Along an axis that is not periodic, ``frame[axis]``. Along a periodic
        one: the unwrapped column (``xu``, else ``xsu`` through the box), else
        the wrapped position plus its image flag times the box length (and
        the tilts of a triclinic box: LAMMPS's ``dump`` manual). Raises
        :class:`WrappedCoordinatesError` when the dump has none of these.
        """
        if not self.periodic(axis):
            return self[axis]
        if axis + "u" in self.columns:
            return self.columns[axis + "u"]
        if axis + "su" in self.columns:
            return _coordinate(self, axis, axis + "su")
        if "i" + axis in self.columns and axis in self:
            lo, length = box_edges(self)
            k = AXES.index(axis)
            value = self[axis] + self.columns["i" + axis] * length[k]
            if self.tilt is not None:
                xy, xz, yz = self.tilt
                for other, tilt in {"x": (("y", xy), ("z", xz)), "y": (("z", yz),), "z": ()}[axis]:
                    if tilt != 0.0:
                        if "i" + other not in self.columns:
                            raise WrappedCoordinatesError(
                                f"unwrapping {axis} in a triclinic box needs the image flag 'i{other}' too")
                        value = value + self.columns["i" + other] * tilt
            return value
        raise WrappedCoordinatesError(
            f"the box is periodic in {axis} and the dump has neither '{axis}u', '{axis}su' nor the image "
            f"flag 'i{axis}': positions compared between frames would jump where atoms cross the "
            f"boundary (dump {axis}u or i{axis}; --allow-wrapped, allow_wrapped=True, uses '{axis}' as it is)")

    def periodic(self, axis: str) -> bool:
        """Whether the box is periodic along ``axis`` (its boundary code is ``pp``)."""
        words = self.boundary.split()
        k = AXES.index(axis)
        return len(words) == 3 and words[k] == "pp"

    def coordinate_source(self, axis: str) -> str | None:
        """The column that ``frame[axis]`` comes from (``'x'``, ``'xu'``, ``'xs'``, ``'xsu'``)."""
        return coordinate_source(self.columns, axis)


class WrappedCoordinatesError(ValueError):
    """Positions compared between frames along a periodic axis, with nothing to unwrap them by."""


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


def _coordinate(frame: Frame, axis: str, source: str | None = None) -> np.ndarray:
    """``frame[axis]`` from ``source`` (default its coordinate_source), through the box if scaled."""
    source = source or coordinate_source(frame.columns, axis)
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
            scaled = other + "su" if source.endswith("su") and other + "su" in frame.columns \
                else coordinate_source(frame.columns, other)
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
    """The permutation that sorts ``ids``, or None when they are sorted already.

    Raises ValueError naming an id that repeats, or one that is not a whole
    number; no path reads an unset slot.
    """
    if not np.all(np.isfinite(ids) & (ids == np.floor(ids))):
        bad = ids[~(np.isfinite(ids) & (ids == np.floor(ids)))][0]
        raise ValueError(f"id {float(bad)!r} is not a whole number")
    if ids.size < 2 or np.all(ids[1:] > ids[:-1]):
        return None
    lo, n = ids.min(), ids.size
    if ids.max() - lo + 1 == n:    # a permutation of a range: place, do not sort
        order = np.full(n, -1, dtype=np.int64)
        order[(ids - lo).astype(np.int64)] = np.arange(n)
        if order.min() >= 0:       # n ids filled n slots: no id repeats
            return order
    order = np.argsort(ids, kind="stable")
    ranked = ids[order]
    repeated = np.flatnonzero(ranked[1:] == ranked[:-1])
    if repeated.size:
        dup = ranked[repeated[0]]
        raise ValueError(f"id {dup:.0f} appears {int(np.count_nonzero(ids == dup))} times")
    return order


def _columns_by_id(table: np.ndarray, names: list[str], text: dict[int, np.ndarray] | None = None
                   ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Numeric columns (rows of a C-contiguous (ncols, natoms) table) and text columns
    (``text``: column index -> str array), sorted by id if present.

    Raises ValueError when an id repeats within the frame.
    """
    names = unique_names(names)
    text = text or {}
    numeric = [k for k in range(len(names)) if k not in text]
    if "id" in names and names.index("id") in text:
        raise ValueError("column 'id' holds text")
    order = _id_order(table[names.index("id")]) if "id" in names else None
    if order is not None:
        table = np.take(table, order, axis=1)
        text = {k: values[order] for k, values in text.items()}
    return ({names[k]: table[k] for k in numeric}, {names[k]: values for k, values in text.items()})
