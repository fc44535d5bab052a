"""Text LAMMPS dumps (plain, .gz, .zst): chunked reading, native number parsing."""

from __future__ import annotations

import gzip
from pathlib import Path
from typing import Iterator

import numpy as np

from postprocess.io.fastparse import ParseError, parse_into, parse_lines
from postprocess.io.dump_frame import DumpFormatError, Frame, _columns_by_id

CHUNK = 1 << 22    # bytes read per refill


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
                # a last row that runs to the end of the buffer may be cut there: accept
                # it only at the end of the file, else read on and parse the frame again
                if end is not None and end == len(self.buf) and not self.eof and self._refill():
                    continue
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
                raise DumpFormatError(f"{path}:{source.lineno}: expected 'ITEM: TIMESTEP', found "
                                      f"'{head.decode(errors='replace').strip()}'")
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
            if natoms:    # an empty frame's ATOMS line was its last: nothing trails it
                _check_row_ends(source, path, step[0])
            frames += 1
            yield Frame(timestep=step[0], box=bounds[:, :2], columns=_columns_by_id(table, names),
                        boundary=" ".join(w.decode(errors="replace") for w in (words[3:] if triclinic else words)),
                        tilt=bounds[:, 2].copy() if triclinic else None, time=time)
    finally:
        source.close()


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
        raise DumpFormatError(f"{path}: no 'ITEM: TIMESTEP' at its start; not a LAMMPS text dump")
    finally:
        source.close()


def _check_row_ends(source: _ByteSource, path: Path, step: int) -> None:
    """After the last number of a frame only spaces may remain on its line."""
    rest = source.readline()
    if rest is not None and rest.strip():
        raise DumpFormatError(f"{path}:{source.lineno}: frame at step {step} has more values "
                              f"than its atom count and columns allow")
