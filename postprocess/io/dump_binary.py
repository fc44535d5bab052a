"""Binary LAMMPS dumps (``dump custom ... binary``), mapped and copied by numpy."""

from __future__ import annotations

import mmap
import struct
from pathlib import Path
from typing import Iterator

import numpy as np

from postprocess.io.dump_frame import DumpFormatError, Frame, _columns_by_id

BOUNDARY_CODES = {0: "p", 1: "f", 2: "s", 3: "m"}
MAGIC = b"DUMPCUSTOM"


def _binary_frames(path: Path) -> Iterator[Frame]:
    with open(path, "rb") as fh:
        data = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ) if path.stat().st_size else b""
    try:
        pos, size = 0, len(data)
        if size == 0:
            raise DumpFormatError(f"{path}: empty file, no frames")

        def take(fmt: str):
            nonlocal pos
            n = struct.calcsize(fmt)
            if pos + n > size:
                raise DumpFormatError(f"{path}: byte {pos}: file ends inside a frame")
            out = struct.unpack_from(fmt, data, pos)
            pos += n
            return out

        while pos < size:
            start = pos
            (marker,) = take("<q")
            names = None
            time = None
            if marker < 0:
                length = -marker
                if length != len(MAGIC) or data[pos:pos + length] != MAGIC:
                    raise DumpFormatError(f"{path}: byte {start}: not a LAMMPS binary dump "
                                          f"(no DUMPCUSTOM header)")
                pos += length
                endian, revision = take("<ii")
                if endian != 1:
                    raise DumpFormatError(f"{path}: byte {start}: written with another byte order")
                if revision > 2:
                    raise DumpFormatError(f"{path}: byte {start}: binary revision {revision} "
                                          f"is newer than this reader (2)")
                (step,) = take("<q")
            else:
                step = marker
            (natoms,) = take("<q")
            (triclinic,) = take("<i")
            if triclinic not in (0, 1):
                raise DumpFormatError(f"{path}: byte {start}: triclinic flag {triclinic} "
                                      f"(general triclinic boxes) is not supported")
            codes = take("<6i")
            box = np.array(take("<6d")).reshape(3, 2)
            tilt = np.array(take("<3d")) if triclinic else None
            (size_one,) = take("<i")
            if marker < 0:
                (unit_len,) = take("<i")
                pos += max(unit_len, 0)
                (time_flag,) = take("<b")
                if time_flag:
                    (time,) = take("<d")
                (col_len,) = take("<i")
                if col_len < 0 or pos + col_len > size:
                    raise DumpFormatError(f"{path}: byte {pos}: bad column-name length {col_len}")
                names = bytes(data[pos:pos + col_len]).decode(errors="replace").split()
                pos += col_len
            (nchunk,) = take("<i")
            if natoms < 0 or size_one < 1 or nchunk < 0:
                raise DumpFormatError(f"{path}: byte {start}: bad frame header "
                                      f"(atoms {natoms}, columns {size_one}, chunks {nchunk})")
            names = names or [f"c{k + 1}" for k in range(size_one)]
            if len(names) != size_one:
                raise DumpFormatError(f"{path}: byte {start}: {len(names)} column names for "
                                      f"{size_one} columns")
            spans = []
            for _ in range(nchunk):
                (n,) = take("<i")
                if n < 0 or pos + 8 * n > size or n % size_one:
                    raise DumpFormatError(f"{path}: byte {pos}: chunk of {n} values runs past "
                                          f"the end of the file or splits a row")
                spans.append((pos, n))
                pos += 8 * n
            count = sum(n for _, n in spans)
            if count != natoms * size_one:
                raise DumpFormatError(f"{path}: byte {start}: frame at step {step} has "
                                      f"{count} values, expected {natoms} x {size_one}")
            table = _binary_table(data, spans, natoms, size_one)
            boundary = " ".join(BOUNDARY_CODES.get(codes[2 * d], "?") + BOUNDARY_CODES.get(codes[2 * d + 1], "?")
                                for d in range(3))
            try:
                columns, _ = _columns_by_id(table, names)
            except ValueError as exc:
                raise DumpFormatError(f"{path}: byte {start}: frame at step {step}: {exc}") from None
            yield Frame(timestep=step, box=box, columns=columns, boundary=boundary, tilt=tilt, time=time)
    finally:
        if isinstance(data, mmap.mmap):
            data.close()


def has_magic(path: Path) -> bool:
    """Whether a file starts as ``dump custom ... binary`` writes one (its DUMPCUSTOM header)."""
    with open(path, "rb") as fh:
        head = fh.read(8 + len(MAGIC))
    return len(head) == 8 + len(MAGIC) and struct.unpack_from("<q", head)[0] == -len(MAGIC) \
        and head[8:] == MAGIC


def first_timestep(path: Path) -> int:
    """The timestep of a binary dump's first frame, from its first bytes."""
    with open(path, "rb") as fh:
        head = fh.read(8 + len(MAGIC) + 16)
    if not head:
        raise DumpFormatError(f"{path}: empty file, no frames")
    if len(head) < 8:
        raise DumpFormatError(f"{path}: byte 0: file ends inside a frame")
    (marker,) = struct.unpack_from("<q", head, 0)
    if marker >= 0:    # the older layout starts with the timestep
        return marker
    at = 8 + len(MAGIC) + 8    # marker, magic, endian and revision words
    if -marker != len(MAGIC) or head[8:8 + len(MAGIC)] != MAGIC or len(head) < at + 8:
        raise DumpFormatError(f"{path}: byte 0: not a LAMMPS binary dump (no DUMPCUSTOM header)")
    return struct.unpack_from("<q", head, at)[0]


def _binary_table(data, spans, natoms: int, ncols: int) -> np.ndarray:
    """Copy the chunks at ``spans`` into a column-major (ncols, natoms) table."""
    table = np.empty((ncols, natoms), dtype=np.float64)
    row = 0
    for offset, n in spans:
        rows = n // ncols
        chunk = np.frombuffer(data, dtype="<f8", count=n, offset=offset)
        table[:, row:row + rows] = chunk.reshape(rows, ncols).T
        row += rows
    return table    # the views die with this frame, so the map can close
