"""ctypes front end of the native row-checked frame parser (``_native/fastparse.cpp``).

``make setup`` builds ``_native/libgafastparse.so``; the reader needs it.
"""

from __future__ import annotations

import ctypes
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

_LIB_PATH = Path(__file__).resolve().parent / "_native" / "libgafastparse.so"


def _load():
    if not _LIB_PATH.exists():
        raise ImportError(f"{_LIB_PATH} is missing: run `make setup` to build it")
    lib = ctypes.CDLL(str(_LIB_PATH))
    if not hasattr(lib, "ga_parse_frame"):
        raise ImportError(f"{_LIB_PATH} is out of date: run `make setup` to rebuild it")
    lib.ga_parse_frame.restype = ctypes.c_long
    lib.ga_parse_frame.argtypes = [ctypes.c_void_p, ctypes.c_long, ctypes.c_int, ctypes.c_void_p,
                                   ctypes.c_long, ctypes.c_long, ctypes.c_void_p, ctypes.c_int,
                                   ctypes.c_long, ctypes.POINTER(ctypes.c_long), ctypes.c_void_p]
    return lib


_lib = _load()

THREADS = max(1, min(2, os.cpu_count() or 1))    # parser threads per frame
MIN_PART_BYTES = 1 << 16                         # no thread gets less of a frame than this

NOT_A_NUMBER, TOO_FEW, TOO_MANY = 1, 2, 3


@dataclass(frozen=True)
class RowFault:
    """The first faulty row of a frame: what is wrong, where (row, column, byte offset)."""

    kind: int      # NOT_A_NUMBER, TOO_FEW or TOO_MANY
    row: int       # index of the row within the frame
    column: int    # the column at fault (ncols for a surplus value)
    offset: int    # byte offset in the buffer of the value at fault (row start for TOO_FEW)


class NeedMore(Exception):
    """The buffer holds only ``lines`` complete lines of the frame."""

    def __init__(self, lines: int):
        super().__init__(f"{lines} lines")
        self.lines = lines


def parse_frame(buf, start: int, table: np.ndarray, text: np.ndarray, at_eof: bool,
                threads: int | None = None) -> int | RowFault:
    """Parse the frame at ``buf[start:]`` into ``table``, checking every row.

    ``table`` is a C-contiguous float64 (ncols, nrows) array; ``text`` a
    uint8 array of ncols flags marking text columns, which are skipped (their
    slots in ``table`` are left as they were). Returns the offset just past
    the frame's last line, or the first faulty row as a :class:`RowFault`.
    Raises :class:`NeedMore` when the buffer ends before the frame does.
    """
    raw = np.frombuffer(buf, dtype=np.uint8)
    ncols, nrows = table.shape
    used = ctypes.c_long(0)
    fault = np.zeros(4, dtype=np.int64)
    code = _lib.ga_parse_frame(raw.ctypes.data + start, raw.size - start, int(at_eof), table.ctypes.data,
                               nrows, ncols, text.ctypes.data, THREADS if threads is None else threads,
                               MIN_PART_BYTES, ctypes.byref(used), fault.ctypes.data)
    del raw
    if code == -2:
        raise NeedMore(int(fault[1]))
    if code == -1:
        kind, row, column, offset = (int(v) for v in fault)
        return RowFault(kind, row, column, start + offset)
    return start + used.value
