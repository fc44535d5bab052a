"""Reader for force time series written by ``fix ave/time`` (or any whitespace table).

The last ``#`` header line names the columns (``# TimeStep v_fx v_fy v_fz``).
Malformed files raise :class:`ForceFileError` naming the file and line.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from postprocess.io.dump_frame import printable


class ForceFileError(ValueError):
    """A force file that is not a numeric table with a named header; one printable line."""

    def __init__(self, message: str):
        super().__init__(printable(" ".join(str(message).split()), limit=10_000))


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


def force_table_from_dump(paths, columns: list[str]) -> ForceTable:
    """Sum per-atom force columns of a dump frame by frame into a force table.

    For example the contact-force columns of ``fix wall/gran ... contacts``
    (``f_ID[2] f_ID[3] f_ID[4]``) give the total force on that wall. ``paths``
    is one dump or several (one file per frame), read in time order as one
    trajectory; a frame with no atoms has zero force. The time is the
    frame's own time, else TimeStep x ``dt`` (the table then keeps a
    TimeStep column for :class:`postprocess.impact.Impact` to scale). The
    table is named after the first file.
    """
    from postprocess.io.dump import Trajectory

    if len(columns) != 3:
        raise ForceFileError(f"--columns must name three per-atom force columns, got {len(columns)}")
    trajectory = Trajectory(paths)
    rows, timed = [], True
    for frame in trajectory:
        missing = [c for c in columns if c not in frame]
        if missing:
            raise ForceFileError(f"{trajectory.current}: frame at step {frame.timestep}: no column "
                                 f"'{missing[0]}'; columns are {', '.join(frame.columns)}")
        timed &= frame.time is not None
        rows.append([frame.time if frame.time is not None else 0.0, frame.timestep]
                    + [float(frame[c].sum()) for c in columns])
    data = np.array(rows)
    path = trajectory.paths[0]
    if timed:
        return ForceTable(path=path, columns=["time", "TimeStep"] + list(columns), data=data)
    return ForceTable(path=path, columns=["TimeStep"] + list(columns), data=data[:, 1:])
