"""Streaming reader for LAMMPS dump files: text (plain, gzip, bzip2, xz, zstd) and binary.

* One frame is in memory at a time; atom counts may change between frames.
* Values are float64, rows are sorted by ``id`` when the dump has that column.
* Text is read in chunks and its numbers go through a native
  ``std::from_chars`` parser (``_native/fastparse.cpp``) straight into a
  column-major table, every row checked for the header's number of values;
  binary frames are mapped and transposed by numpy.
* Text columns (``element``) are kept as str arrays in ``Frame.text``.
* An id that repeats within a frame is an error naming it.
* Each column is a contiguous row of one (ncols, natoms) float64 table.
* Malformed input raises :class:`DumpFormatError`, naming the file and the
  line (text) or byte offset (binary).

The binary layout is the one ``dump custom ... binary`` writes and the
wheel's ``binary2txt`` reads: a ``-len("DUMPCUSTOM")`` marker, the magic
string, endian and revision words, then per frame timestep, atom count,
triclinic flag, boundary codes, box, column count, unit style, time,
column names and chunks of doubles. The older layout without the magic
string is read too (columns are then named ``c1``..``cN``).

Several files (LAMMPS's ``dump ... dump*.txt`` writes one per frame) are
read in time order by :class:`Trajectory`, whatever order they are given
in: a shell glob sorts ``dump10000`` before ``dump2500``. Files are ordered
by the TIMESTEP of their first frame, as OVITO orders wildcard files; two
frames with the same timestep, or files whose frames overlap in time, are
an error naming both files, with one exception: a run continued from a
restart writes its restart step again, so a frame that repeats the step
before it with the same content (atoms matched by id, positions up to the
periodic images a restart remaps: postprocess/io/restart_join.py) is read
once, with a :class:`RepeatedFrameWarning`; with other content it is an
error naming the file or files.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Iterator

import numpy as np

from postprocess.io.dump_binary import _binary_frames, has_magic
from postprocess.io.dump_binary import first_timestep as _binary_first_timestep
from postprocess.io.dump_frame import DumpFormatError, Frame
from postprocess.io.dump_text import _text_frames
from postprocess.io.dump_text import first_timestep as _text_first_timestep
from postprocess.io.restart_join import same_frame

__all__ = ["DumpFormatError", "Frame", "RepeatedFrameWarning", "Trajectory", "first_timestep", "is_binary",
           "iter_frames", "read_last", "same_frame", "to_universe"]


class RepeatedFrameWarning(UserWarning):
    """A frame that repeats the one before it (a restarted run's first step) was read once."""


def is_binary(path: str | Path) -> bool:
    """A binary dump: named ``.bin``, or starting with the DUMPCUSTOM header."""
    path = Path(path)
    return path.suffix == ".bin" or has_magic(path)


def iter_frames(path: str | Path, threads: int | None = None) -> Iterator[Frame]:
    """Yield the frames of a dump one at a time (binary or text, from its name and first bytes).

    ``threads`` is the text parser's thread count (default
    ``postprocess.io.fastparse.THREADS``); the frames do not depend on it.
    """
    path = Path(path)
    if not path.is_file():
        raise DumpFormatError(f"{path}: no such file")
    return _binary_frames(path) if is_binary(path) else _text_frames(path, threads)


def first_timestep(path: str | Path) -> int:
    """The timestep of a dump's first frame, from its first lines or bytes only."""
    path = Path(path)
    if not path.is_file():
        raise DumpFormatError(f"{path}: no such file")
    return _binary_first_timestep(path) if is_binary(path) else _text_first_timestep(path)


class Trajectory:
    """The frames of one or more dumps, in time order.

    ``paths`` holds the files in the order they are read: by the timestep of
    their first frame, or as given with ``sort=False`` (a sweep spec's list
    of names; out-of-order frames are then an error, not reordered); while iterating, ``current`` is the file the last
    frame came from. Frames must come in increasing timestep: a repeated
    timestep, or files whose frames interleave in time, raise
    :class:`DumpFormatError` naming both files.
    """

    def __init__(self, paths, sort: bool = True):
        paths = [Path(p) for p in ([paths] if isinstance(paths, (str, Path)) else paths)]
        if not paths:
            raise DumpFormatError("no dump files given")
        seen = set()
        for p in paths:
            if p.resolve() in seen:
                raise DumpFormatError(f"{p}: given twice")
            seen.add(p.resolve())
        if sort:
            starts = sorted(((first_timestep(p), k, p) for k, p in enumerate(paths)))
            for (step_a, _, a), (step_b, _, b) in zip(starts, starts[1:]):
                if step_a == step_b:
                    raise DumpFormatError(_order_message(a, step_a, b, step_b))
            paths = [p for _, _, p in starts]
        self.paths = paths
        self.current: Path | None = None

    def __iter__(self) -> Iterator[Frame]:
        previous, previous_path = None, None
        for path in self.paths:
            self.current = path
            for frame in iter_frames(path):
                if previous is not None and frame.timestep <= previous.timestep:
                    if frame.timestep == previous.timestep and same_frame(frame, previous):
                        where = str(path) if path == previous_path else f"{previous_path} and {path}"
                        warnings.warn(RepeatedFrameWarning(
                            f"{where}: the frame at step {frame.timestep} is written twice with the same "
                            f"content (a run continued from a restart); read once"), stacklevel=2)
                        continue
                    message = _order_message(previous_path, previous.timestep, path, frame.timestep)
                    if frame.timestep == previous.timestep:
                        message += " with different content"
                    raise DumpFormatError(message)
                previous, previous_path = frame, path
                yield frame


def _order_message(first: Path, first_step: int, second: Path, second_step: int) -> str:
    if first == second:
        where = f"{first}: "
    else:
        where = f"{first} and {second}: " if first_step == second_step else \
            f"{second} overlaps {first} in time: "
    if first_step == second_step:
        return f"{where}two frames at step {first_step}"
    return f"{where}frame at step {second_step} comes after step {first_step} (frames out of time order)"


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
