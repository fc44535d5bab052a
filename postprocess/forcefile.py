"""Reader for force time series written by ``fix ave/time`` (or any whitespace table).

The last ``#`` header line names the columns (``# TimeStep v_fx v_fy v_fz``).
Malformed files raise :class:`ForceFileError` naming the file and line.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np


class ForceFileError(ValueError):
    """A force file that is not a numeric table with a named header."""


@dataclass
class ForceTable:
    path: Path
    columns: list[str]
    data: np.ndarray    # (rows, columns)

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.columns:
            raise ForceFileError(f"{self.path}: no column '{name}'; columns are "
                                 f"{', '.join(self.columns)}")
        return self.data[:, self.columns.index(name)]


def read_force_file(path: str | Path) -> ForceTable:
    path = Path(path)
    if not path.is_file():
        raise ForceFileError(f"{path}: no such file")
    header, rows = None, []
    with open(path, errors="replace") as fh:
        for lineno, line in enumerate(fh, 1):
            text = line.strip()
            if not text:
                continue
            if text.startswith("#"):
                header = text.lstrip("#").split()
                continue
            if header is None:
                raise ForceFileError(f"{path}:{lineno}: data before a '#' header naming the columns")
            words = text.split()
            if len(words) != len(header):
                raise ForceFileError(f"{path}:{lineno}: {len(words)} values, the header names "
                                     f"{len(header)} columns")
            try:
                rows.append([float(w) for w in words])
            except ValueError:
                bad = next(w for w in words if not _is_float(w))
                raise ForceFileError(f"{path}:{lineno}: '{bad}' is not a number") from None
    if header is None or not rows:
        raise ForceFileError(f"{path}: no data rows")
    return ForceTable(path=path, columns=header, data=np.array(rows))


def _is_float(word: str) -> bool:
    try:
        float(word)
        return True
    except ValueError:
        return False
