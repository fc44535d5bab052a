"""Streaming reader for LAMMPS dump files: text (plain, .gz, .zst) and binary.

* One frame is in memory at a time; atom counts may change between frames.
* Values are float64, rows are sorted by ``id`` when the dump has that column.
* Text is read in chunks and its numbers go through a native
  ``std::from_chars`` parser (``_native/fastparse.cpp``) straight into a
  column-major table; binary frames are mapped and transposed by numpy.
* Each column is a contiguous row of one (ncols, natoms) float64 table.
* Malformed input raises :class:`DumpFormatError`, naming the file and the
  line (text) or byte offset (binary).

The binary layout is the one ``dump custom ... binary`` writes and the
wheel's ``binary2txt`` reads: a ``-len("DUMPCUSTOM")`` marker, the magic
string, endian and revision words, then per frame timestep, atom count,
triclinic flag, boundary codes, box, column count, unit style, time,
column names and chunks of doubles. The older layout without the magic
string is read too (columns are then named ``c1``..``cN``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import numpy as np

from postprocess.dump_binary import _binary_frames
from postprocess.dump_frame import DumpFormatError, Frame
from postprocess.dump_text import _text_frames

__all__ = ["DumpFormatError", "Frame", "is_binary", "iter_frames", "read_last", "to_universe"]


def is_binary(path: str | Path) -> bool:
    return Path(path).suffix == ".bin"


def iter_frames(path: str | Path) -> Iterator[Frame]:
    """Yield the frames of a dump one at a time (binary for ``.bin``, text otherwise)."""
    path = Path(path)
    if not path.is_file():
        raise DumpFormatError(f"{path}: no such file")
    return _binary_frames(path) if is_binary(path) else _text_frames(path)


def read_last(path: str | Path) -> Frame:
    """The last frame of a dump (streams through the earlier ones)."""
    last = None
    for last in iter_frames(path):
        pass
    if last is None:
        raise DumpFormatError(f"{path}: no frames")
    return last


def to_universe(path: str | Path):
    """An MDAnalysis ``Universe`` holding every frame's x, y, z (constant atom count only)."""
    import MDAnalysis as mda
    from MDAnalysis.coordinates.memory import MemoryReader

    frames = list(iter_frames(path))
    if not frames:
        raise DumpFormatError(f"{path}: no frames")
    counts = {f.natoms for f in frames}
    if len(counts) != 1:
        raise DumpFormatError(f"{path}: atom count changes between frames ({sorted(counts)}); "
                              f"MDAnalysis needs a constant count")
    coords = np.stack([np.column_stack([f["x"], f["y"], f["z"]]) for f in frames])
    universe = mda.Universe.empty(frames[0].natoms, trajectory=False)
    universe.load_new(coords, format=MemoryReader, order="fac")
    return universe
