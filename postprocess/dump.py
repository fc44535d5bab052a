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

import gzip
import mmap
import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np

from postprocess._fastparse import ParseError, parse_into, parse_lines

CHUNK = 1 << 22    # bytes read per refill
BOUNDARY_CODES = {0: "p", 1: "f", 2: "s", 3: "m"}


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


# ---------------------------------------------------------------------------
# text dumps

class _ByteSource:
    """Bytes of a text dump, read in chunks, with line and number access."""

    def __init__(self, path: Path):
        self.path = path
        self.buf = bytearray()
        self.pos = 0
        self.lineno = 0
        self.eof = False
        if path.suffix == ".gz":
            self._file = None
            self._stream = gzip.open(path, "rb")
        elif path.suffix == ".zst":
            import zstandard

            self._file = open(path, "rb")
            self._stream = zstandard.ZstdDecompressor().stream_reader(self._file)
        else:
            self._file = None
            self._stream = open(path, "rb")

    def close(self):
        for handle in (self._stream, self._file):
            if handle is not None:
                handle.close()

    def _refill(self) -> bool:
        if self.eof:
            return False
        if self.pos > 0:    # drop what the frames before have consumed
            del self.buf[:self.pos]
            self.pos = 0
        try:
            data = self._stream.read(CHUNK)
        except (OSError, EOFError, ValueError) as exc:
            raise DumpFormatError(f"{self.path}: cannot decompress ({exc})") from None
        if not data:
            self.eof = True
            return False
        self.buf += data
        return True

    def readline(self) -> bytes | None:
        """The next line without its newline; None at the end of the file."""
        while True:
            end = self.buf.find(b"\n", self.pos)
            if end >= 0:
                line = bytes(self.buf[self.pos:end])
                self.pos = end + 1
                self.lineno += 1
                return line
            if not self._refill():
                if self.pos >= len(self.buf):
                    return None
                line = bytes(self.buf[self.pos:])
                self.pos = len(self.buf)
                self.lineno += 1
                return line

    def read_table(self, nrows: int, ncols: int) -> tuple[np.ndarray, int]:
        """A (ncols, nrows) table of the next nrows*ncols numbers, and how many were found."""
        table = np.empty((ncols, nrows), dtype=np.float64)
        # the usual case: the whole frame in the buffer, parsed on two threads;
        # refill while the buffer is shorter than the frame looks (from its first line)
        if nrows:
            first = self.buf.find(b"\n", self.pos)
            line_bytes = (first - self.pos + 1) if first >= 0 else len(self.buf) - self.pos + 1
            expected = int(1.5 * line_bytes * nrows) + 64
            while True:
                end = parse_lines(self.buf, self.pos, table)
                if end is not None:
                    self.lineno += self.buf.count(b"\n", self.pos, end)
                    self.pos = end
                    return table, nrows * ncols
                if len(self.buf) - self.pos >= expected or not self._refill():
                    break
        want, have = nrows * ncols, 0
        while have < want:
            have += self._parse(table, have, want - have, hold_back_cut=not self.eof)
            if have == want:
                break
            if not self._refill():    # the end: parse what was held back
                have += self._parse(table, have, want - have, hold_back_cut=False)
                break
        return table, have

    def _parse(self, table: np.ndarray, first: int, want: int, hold_back_cut: bool) -> int:
        stop = len(self.buf)
        try:
            n, end = parse_into(self.buf, self.pos, stop, table, first, want)
        except ParseError as exc:
            tail = bytes(self.buf[exc.offset:])
            if hold_back_cut and not tail.split(maxsplit=1)[1:]:
                # a number cut by the end of the chunk ("-", "1.5e"): stop before it
                n, end = parse_into(self.buf, self.pos, exc.offset, table, first, want)
            else:
                bad = tail.split()[0][:40].decode(errors="replace")
                line = self.lineno + self.buf.count(b"\n", self.pos, exc.offset) + 1
                raise DumpFormatError(f"{self.path}:{line}: '{bad}' is not a number") from None
        else:
            # a number that touches the end of a chunk may continue in the next one;
            # its slot in the table is parsed again after the refill
            if hold_back_cut and n and end >= stop and self.buf[stop - 1] not in b" \t\n\r":
                n -= 1
                while end > self.pos and self.buf[end - 1] not in b" \t\n\r":
                    end -= 1
        self.lineno += self.buf.count(b"\n", self.pos, end)
        self.pos = end
        return n


def _line(source: _ByteSource) -> bytes:
    line = source.readline()
    if line is None:
        raise DumpFormatError(f"{source.path}:{source.lineno + 1}: file ends inside a frame")
    return line


def _ints(source: _ByteSource, what: str) -> list[int]:
    text = _line(source)
    try:
        return [int(w) for w in text.split()]
    except ValueError:
        raise DumpFormatError(f"{source.path}:{source.lineno}: expected {what}, found "
                              f"'{text.decode(errors='replace').strip()}'") from None


def _expect(source: _ByteSource, prefix: bytes) -> bytes:
    line = _line(source)
    if not line.startswith(prefix):
        raise DumpFormatError(f"{source.path}:{source.lineno}: expected '{prefix.decode(errors='replace')}', "
                              f"found '{line.decode(errors='replace').strip()}'")
    return line


def _text_frames(path: Path) -> Iterator[Frame]:
    source = _ByteSource(path)
    try:
        frames = 0
        while True:
            head = source.readline()
            while head is not None and not head.strip():    # blank lines between frames
                head = source.readline()
            if head is None:
                if frames == 0:
                    raise DumpFormatError(f"{path}: empty file, no frames")
                return
            if not head.startswith(b"ITEM: TIMESTEP"):
                raise DumpFormatError(f"{path}:{source.lineno}: expected 'ITEM: TIMESTEP', found "
                                      f"'{head.decode(errors='replace').strip()}'")
            time = None
            step = _ints(source, "a timestep")
            if len(step) != 1:
                raise DumpFormatError(f"{path}:{source.lineno}: expected one timestep value")
            item = _expect(source, b"ITEM:")
            if item.startswith(b"ITEM: TIME"):
                try:
                    time = float(_line(source))
                except ValueError:
                    raise DumpFormatError(f"{path}:{source.lineno}: bad time value") from None
                item = _line(source)
            if not item.startswith(b"ITEM: NUMBER OF ATOMS"):
                raise DumpFormatError(f"{path}:{source.lineno}: expected 'ITEM: NUMBER OF ATOMS'")
            natoms = _ints(source, "the number of atoms")
            if len(natoms) != 1 or natoms[0] < 0:
                raise DumpFormatError(f"{path}:{source.lineno}: bad number of atoms")
            natoms = natoms[0]
            words = _expect(source, b"ITEM: BOX BOUNDS").split()[3:]
            triclinic = words[:3] == [b"xy", b"xz", b"yz"]
            bounds = []
            for _ in range(3):
                line = _line(source)
                try:
                    bounds.append([float(w) for w in line.split()])
                except ValueError:
                    bounds = None
                if bounds is None or len(bounds[-1]) != (3 if triclinic else 2):
                    raise DumpFormatError(f"{path}:{source.lineno}: bad box bounds line "
                                          f"'{line.decode(errors='replace').strip()}'")
            bounds = np.array(bounds)
            names = [w.decode(errors="replace") for w in _expect(source, b"ITEM: ATOMS").split()[2:]]
            if not names:
                raise DumpFormatError(f"{path}:{source.lineno}: 'ITEM: ATOMS' names no columns")
            first_line = source.lineno + 1
            table, found = source.read_table(natoms, len(names))
            if found != natoms * len(names):
                raise DumpFormatError(f"{path}:{first_line}: frame at step {step[0]} has "
                                      f"{found} values, expected {natoms} x {len(names)} "
                                      f"(truncated file?)")
            _check_row_ends(source, path, step[0])
            frames += 1
            yield Frame(timestep=step[0], box=bounds[:, :2], columns=_columns_by_id(table, names),
                        boundary=" ".join(w.decode(errors="replace") for w in (words[3:] if triclinic else words)),
                        tilt=bounds[:, 2].copy() if triclinic else None, time=time)
    finally:
        source.close()


def _check_row_ends(source: _ByteSource, path: Path, step: int) -> None:
    """After the last number of a frame only spaces may remain on its line."""
    rest = source.readline()
    if rest is not None and rest.strip():
        raise DumpFormatError(f"{path}:{source.lineno}: frame at step {step} has more values "
                              f"than its atom count and columns allow")


# ---------------------------------------------------------------------------
# binary dumps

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
            yield Frame(timestep=step, box=box, columns=_columns_by_id(table, names),
                        boundary=boundary, tilt=tilt, time=time)
    finally:
        if isinstance(data, mmap.mmap):
            data.close()


# ---------------------------------------------------------------------------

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
