"""ctypes front end of the native number parser (``_native/fastparse.cpp``).

``make setup`` builds ``_native/libgafastparse.so``; the reader needs it.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

_LIB_PATH = Path(__file__).resolve().parent / "_native" / "libgafastparse.so"


def _load():
    if not _LIB_PATH.exists():
        raise ImportError(f"{_LIB_PATH} is missing: run `make setup` to build it")
    lib = ctypes.CDLL(str(_LIB_PATH))
    lib.ga_parse_doubles.restype = ctypes.c_long
    lib.ga_parse_doubles.argtypes = [ctypes.c_void_p, ctypes.c_long, ctypes.c_void_p,
                                     ctypes.c_long, ctypes.POINTER(ctypes.c_long)]
    return lib


_lib = _load()


class ParseError(ValueError):
    """Text that is not a number, at byte ``offset`` of the buffer."""

    def __init__(self, offset: int):
        super().__init__(f"not a number at byte {offset}")
        self.offset = offset


def parse_doubles(buf, start: int, want: int, stop: int | None = None) -> tuple[np.ndarray, int]:
    """Parse up to ``want`` numbers from ``buf[start:stop]``: (values, offset after the last).

    Fewer values come back when the buffer ends first. ``buf`` is any
    contiguous byte buffer (bytes, bytearray, mmap); it is not copied.
    """
    raw = np.frombuffer(buf, dtype=np.uint8)
    end = raw.size if stop is None else stop
    out = np.empty(want, dtype=np.float64)
    used = ctypes.c_long(0)
    n = _lib.ga_parse_doubles(raw.ctypes.data + start, end - start, out.ctypes.data, want,
                              ctypes.byref(used))
    del raw
    if n < 0:
        raise ParseError(start + (-1 - n))
    return out[:n], start + used.value
