"""ctypes front end of the native number parser (``_native/fastparse.cpp``).

``make setup`` builds ``_native/libgafastparse.so``; the reader needs it.
"""

from __future__ import annotations

import ctypes
import os
from pathlib import Path

import numpy as np

_LIB_PATH = Path(__file__).resolve().parent / "_native" / "libgafastparse.so"


def _load():
    if not _LIB_PATH.exists():
        raise ImportError(f"{_LIB_PATH} is missing: run `make setup` to build it")
    lib = ctypes.CDLL(str(_LIB_PATH))
    lib.ga_parse_lines_mt.restype = ctypes.c_long
    lib.ga_parse_lines_mt.argtypes = [ctypes.c_void_p, ctypes.c_long, ctypes.c_void_p, ctypes.c_long,
                                      ctypes.c_long, ctypes.c_int, ctypes.POINTER(ctypes.c_long)]
    lib.ga_parse_table.restype = ctypes.c_long
    lib.ga_parse_table.argtypes = [ctypes.c_void_p, ctypes.c_long, ctypes.c_void_p, ctypes.c_long,
                                   ctypes.c_long, ctypes.c_long, ctypes.c_long,
                                   ctypes.POINTER(ctypes.c_long)]
    return lib


_lib = _load()


class ParseError(ValueError):
    """Text that is not a number, at byte ``offset`` of the buffer."""

    def __init__(self, offset: int):
        super().__init__(f"not a number at byte {offset}")
        self.offset = offset


def parse_into(buf, start: int, stop: int, table: np.ndarray, first: int, want: int) -> tuple[int, int]:
    """Parse up to ``want`` numbers of ``buf[start:stop]`` into ``table``.

    ``table`` is a C-contiguous float64 array of shape (ncols, nrows), filled
    as if the text were its transpose: value ``first + k`` of the row-major
    text lands in ``table[(first + k) % ncols, (first + k) // ncols]``.
    Returns (numbers parsed, offset after the last). ``buf`` is any
    contiguous byte buffer (bytes, bytearray, mmap); it is not copied.
    """
    raw = np.frombuffer(buf, dtype=np.uint8)
    ncols, nrows = table.shape
    used = ctypes.c_long(0)
    n = _lib.ga_parse_table(raw.ctypes.data + start, stop - start, table.ctypes.data, want, first,
                            nrows, ncols, ctypes.byref(used))
    del raw
    if n < 0:
        raise ParseError(start + (-1 - n))
    return n, start + used.value


THREADS = max(1, min(2, os.cpu_count() or 1))


def parse_lines(buf, start: int, table: np.ndarray) -> int | None:
    """Parse ``table.shape[1]`` lines of ``table.shape[0]`` numbers on several threads.

    Returns the offset after the last number, or None when the buffer does
    not hold that many well-formed lines (use :func:`parse_into` then).
    """
    raw = np.frombuffer(buf, dtype=np.uint8)
    ncols, nrows = table.shape
    used = ctypes.c_long(0)
    n = _lib.ga_parse_lines_mt(raw.ctypes.data + start, raw.size - start, table.ctypes.data, nrows,
                               ncols, THREADS, ctypes.byref(used))
    del raw
    return start + used.value if n == nrows * ncols else None


def parse_doubles(buf, start: int, want: int, stop: int | None = None) -> tuple[np.ndarray, int]:
    """Up to ``want`` numbers from ``buf[start:stop]`` as a flat array, and the end offset."""
    out = np.empty((1, want), dtype=np.float64)
    n, end = parse_into(buf, start, len(buf) if stop is None else stop, out, 0, want)
    return out[0, :n], end
