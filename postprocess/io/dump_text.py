"""Text LAMMPS dumps (plain, gzip, bzip2, xz, zstd): chunked reading, row-checked native parsing.

The compression is found from the file's first bytes, whatever its suffix.
Each frame's rows are parsed and checked by the native parser
(``_native/fastparse.cpp``): every row must hold exactly the ATOMS header's
number of values, and the first row that does not is reported by its line.

Text columns: a column whose values are not all numbers (``element``, or
``type`` under ``dump_modify types labels``) is kept as a str array in
``Frame.text``, unless it is one of the keywords LAMMPS always writes as
numbers (``dump_frame.NUMERIC_KEYWORDS``: id, coordinates, image flags,
velocities, ...), where a non-number is a malformed row. Which columns are
text is fixed by a file's first frame with atoms; a column that is numeric
in one frame and text in another is an error naming it.
"""

from __future__ import annotations

import bz2
import gzip
import lzma
from pathlib import Path
from typing import Iterator

import numpy as np

from postprocess.io import fastparse
from postprocess.io.dump_frame import NUMERIC_KEYWORDS, DumpFormatError, Frame, _columns_by_id, printable

CHUNK = 1 << 22    # bytes read per refill

# first bytes of the compressed formats, and how to open each
_MAGIC = ((b"\x1f\x8b", "gzip"), (b"BZh", "bzip2"), (b"\xfd7zXZ\x00", "xz"), (b"\x28\xb5\x2f\xfd", "zstd"))


def compression(path: Path) -> str | None:
    """The compression of a file, from its first bytes: gzip, bzip2, xz, zstd or None."""
    with open(path, "rb") as fh:
        head = fh.read(6)
    return next((name for magic, name in _MAGIC if head.startswith(magic)), None)


class _ByteSource:
    """Bytes of a text dump, read in chunks, with line and frame access."""

    def __init__(self, path: Path):
        self.path = path
        self.buf = bytearray()
        self.pos = 0
        self.lineno = 0
        self.eof = False
        self.first_bytes = b""    # of the (decompressed) content, for saying what a file is
        self.compression = compression(path)
        self._file = None
        if self.compression == "gzip":
            self._stream = gzip.open(path, "rb")
        elif self.compression == "bzip2":
            self._stream = bz2.open(path, "rb")
        elif self.compression == "xz":
            self._stream = lzma.open(path, "rb")
        elif self.compression == "zstd":
            import zstandard

            self._file = open(path, "rb")
            self._stream = zstandard.ZstdDecompressor().stream_reader(self._file, read_across_frames=True)
        else:
            self._stream = open(path, "rb")

    def close(self):
        for handle in (self._stream, self._file):
            if handle is not None:
                handle.close()

    def refill(self) -> bool:
        if self.eof:
            return False
        if self.pos > 0:    # drop what the frames before have consumed
            del self.buf[:self.pos]
            self.pos = 0
        try:
            data = self._stream.read(CHUNK)
        except Exception as exc:    # OSError, EOFError, lzma.LZMAError, zstandard.ZstdError
            raise DumpFormatError(f"{self.path}: cannot decompress its {self.compression} data "
                                  f"({type(exc).__name__}: {exc})") from None
        if not data:
            self.eof = True
            return False
        if not self.first_bytes:
            self.first_bytes = bytes(data[:8])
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
            if not self.refill():
                if self.pos >= len(self.buf):
                    return None
                line = bytes(self.buf[self.pos:])
                self.pos = len(self.buf)
                self.lineno += 1
                return line

    def head(self) -> bytes:
        """The first bytes of the (decompressed) content, for a message about what the file is."""
        if not self.first_bytes:
            self.refill()
        return self.first_bytes

    def frame_rows(self, nrows: int, ncols: int, text: np.ndarray, threads: int | None = None):
        """Parse the next ``nrows`` rows of ``ncols`` values into a (ncols, nrows) table.

        Returns ``(table, end)`` with the buffer still holding the rows up to
        ``end``, or ``(None, fault)`` where ``fault`` is the first faulty
        row (a fastparse.RowFault); raises :class:`EOFError` (lines found)
        when the file ends first.
        """
        table = np.empty((ncols, nrows), dtype=np.float64)
        first = self.buf.find(b"\n", self.pos)
        line_bytes = (first - self.pos + 1) if first >= 0 else 64
        wanted = int(1.05 * line_bytes * nrows) + 64
        while len(self.buf) - self.pos < wanted and self.refill():
            pass
        while True:
            try:
                end = fastparse.parse_frame(self.buf, self.pos, table, text, self.eof, threads)
            except fastparse.NeedMore as more:
                if self.eof:
                    raise EOFError(more.lines) from None
                have = len(self.buf) - self.pos
                wanted = have + int(1.1 * have / max(more.lines, 1) * (nrows - more.lines)) + 64
                while len(self.buf) - self.pos < wanted and self.refill():
                    pass
                continue
            if isinstance(end, fastparse.RowFault):
                return None, end
            return table, end

    def text_values(self, end: int, nrows: int, columns: list[int]) -> dict[int, np.ndarray]:
        """The str values of the given columns in the rows from the cursor to ``end``."""
        rows = [line.split() for line in bytes(self.buf[self.pos:end]).split(b"\n", nrows)[:nrows]]
        return {k: np.array([row[k].decode(errors="backslashreplace") for row in rows]) for k in columns}

    def advance(self, end: int, lines: int) -> None:
        """Move the cursor past a parsed frame of ``lines`` rows ending at ``end``."""
        self.lineno += lines
        self.pos = end

    def line_at(self, offset: int) -> bytes:
        """The whole line of the buffer that holds byte ``offset``."""
        start = self.buf.rfind(b"\n", 0, offset) + 1
        stop = self.buf.find(b"\n", offset)
        return bytes(self.buf[start:stop if stop >= 0 else len(self.buf)])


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
                              f"'{printable(text.strip())}'") from None


def _expect(source: _ByteSource, prefix: bytes) -> bytes:
    line = _line(source)
    if not line.startswith(prefix):
        raise DumpFormatError(f"{source.path}:{source.lineno}: expected '{prefix.decode()}', "
                              f"found '{printable(line.strip())}'")
    return line


def _binary_content(source: _ByteSource) -> DumpFormatError | None:
    """For content that is not text: an error naming its first bytes, in one printable line."""
    head = source.head()
    if not any(b < 9 or 13 < b < 32 or b > 126 for b in head):
        return None
    inside = f" ({source.compression} data)" if source.compression else ""
    return DumpFormatError(f"{source.path}: not a LAMMPS text dump{inside}; starts with bytes "
                           f"{' '.join(f'{b:02x}' for b in head)}")


def _not_a_dump(source: _ByteSource, found: bytes) -> DumpFormatError:
    """What the file is instead of a dump: its first bytes when they are not text, else its first line."""
    inside = f" ({source.compression} data)" if source.compression else ""
    return _binary_content(source) or DumpFormatError(
        f"{source.path}:{source.lineno}: expected 'ITEM: TIMESTEP'{inside}, found '{printable(found.strip())}'")


class _ColumnKinds:
    """Which columns of a file are text, fixed by its first frame with atoms."""

    def __init__(self):
        self.names: list[str] | None = None
        self.text: set[int] = set()

    def mask(self, names: list[str]) -> np.ndarray:
        if self.names is not None and names != self.names:
            self.names, self.text = None, set()    # new columns: decided afresh
        return np.array([k in self.text for k in range(len(names))], dtype=np.uint8)


def _text_frames(path: Path, threads: int | None = None) -> Iterator[Frame]:
    source = _ByteSource(path)
    kinds = _ColumnKinds()
    previous = None    # (step, natoms) of the frame before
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
            time = None
            # LAMMPS writes UNITS (first frame, dump_modify units yes) and TIME
            # (dump_modify time yes) ahead of TIMESTEP
            if head.startswith(b"ITEM: UNITS"):
                _line(source)
                head = _line(source)
            if head.startswith(b"ITEM: TIME") and not head.startswith(b"ITEM: TIMESTEP"):
                try:
                    time = float(_line(source))
                except ValueError:
                    raise DumpFormatError(f"{path}:{source.lineno}: bad time value") from None
                head = _line(source)
            if not head.startswith(b"ITEM: TIMESTEP"):
                if frames == 0 and source.lineno <= 1:
                    raise _not_a_dump(source, head)
                raise DumpFormatError(_after_frame_message(path, source.lineno, head, previous))
            step = _ints(source, "a timestep")
            if len(step) != 1:
                raise DumpFormatError(f"{path}:{source.lineno}: expected one timestep value")
            item = _expect(source, b"ITEM:")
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
                                          f"'{printable(line.strip())}'")
            bounds = np.array(bounds)
            names = [w.decode(errors="backslashreplace") for w in _expect(source, b"ITEM: ATOMS").split()[2:]]
            if not names:
                raise DumpFormatError(f"{path}:{source.lineno}: 'ITEM: ATOMS' names no columns")
            numeric, text = _read_rows(source, kinds, names, natoms, step[0], threads)
            frames += 1
            previous = (step[0], natoms)
            yield Frame(timestep=step[0], box=bounds[:, :2], columns=numeric, text=text,
                        boundary=" ".join(w.decode(errors="replace") for w in (words[3:] if triclinic else words)),
                        tilt=bounds[:, 2].copy() if triclinic else None, time=time)
    finally:
        source.close()


def _read_rows(source: _ByteSource, kinds: _ColumnKinds, names: list[str], natoms: int, step: int,
               threads: int | None):
    """A frame's numeric and text columns, sorted by id; errors name the first bad row's line."""
    path, first_line = source.path, source.lineno + 1
    mask = kinds.mask(names)
    decided = kinds.names is not None
    while True:
        try:
            table, end = source.frame_rows(natoms, len(names), mask, threads)
        except EOFError as exc:
            raise DumpFormatError(f"{path}:{first_line + exc.args[0]}: file ends inside the frame at "
                                  f"step {step}, after {exc.args[0]} of its {natoms} rows") from None
        if table is not None:
            break
        fault, line = end, first_line + end.row
        row = source.line_at(fault.offset)
        if row.startswith(b"ITEM:"):
            raise DumpFormatError(f"{path}:{line}: the frame at step {step} has {fault.row} rows, "
                                  f"its NUMBER OF ATOMS says {natoms}")
        if fault.kind != fastparse.NOT_A_NUMBER:
            raise DumpFormatError(f"{path}:{line}: row has {len(row.split())} values, the ATOMS "
                                  f"header names {len(names)} ({' '.join(names)}); frame at step {step}")
        value = printable(source.buf[fault.offset:].split(maxsplit=1)[0], limit=40)
        name = names[fault.column]
        if name in NUMERIC_KEYWORDS:
            raise DumpFormatError(f"{path}:{line}: '{value}' is not a number (column '{name}'); "
                                  f"frame at step {step}")
        if decided:
            raise DumpFormatError(f"{path}:{line}: column '{name}' holds numbers in the frames before "
                                  f"and text ('{value}') in the frame at step {step}")
        mask[fault.column] = 1    # a text column: parse the frame again without it
    columns = np.flatnonzero(mask).tolist()
    text = source.text_values(end, natoms, columns) if natoms and columns else {}
    if natoms:
        if kinds.names is None:
            kinds.names, kinds.text = names, set(text)
        else:
            for k, values in text.items():
                if _all_numbers(values):
                    raise DumpFormatError(f"{path}:{first_line}: column '{names[k]}' holds text in "
                                          f"the frames before and numbers in the frame at step {step}")
    source.advance(end, natoms)
    try:
        return _columns_by_id(table, names, text)
    except ValueError as exc:
        raise DumpFormatError(f"{path}:{first_line}: frame at step {step}: {exc}") from None


def _all_numbers(values: np.ndarray) -> bool:
    try:
        values.astype(np.float64)
    except ValueError:
        return False
    return True


def _after_frame_message(path: Path, lineno: int, found: bytes, previous) -> str:
    """The next frame should start here; say when the line looks like a surplus row."""
    message = f"{path}:{lineno}: expected 'ITEM: TIMESTEP', found '{printable(found.strip())}'"
    if previous is not None and found.split()[:1] and not found.startswith(b"ITEM"):
        step, natoms = previous
        message += f" (the frame at step {step} has more rows than its NUMBER OF ATOMS, {natoms})"
    return message


def first_timestep(path: Path) -> int:
    """The TIMESTEP of a text dump's first frame, reading only its first lines."""
    source = _ByteSource(path)
    try:
        for count in range(8):    # UNITS and TIME items may come first
            line = source.readline()
            if line is None:
                if count == 0:
                    raise DumpFormatError(f"{path}: empty file, no frames")
                break
            if line.startswith(b"ITEM: TIMESTEP"):
                step = _ints(source, "a timestep")
                if len(step) == 1:
                    return step[0]
                break
        raise _binary_content(source) or DumpFormatError(f"{path}: no 'ITEM: TIMESTEP' at its start; not a LAMMPS text dump")
    finally:
        source.close()
