"""Impact force on an obstacle, split into normal and shear parts (study 001, eq. 4).

For a plate with unit normal n and contact force F(t):
    F_n = F . n        (signed normal component)
    F_s = |F - F_n n|  (shear magnitude, in the plate's plane)
Results per obstacle: the two series, ``peak_normal`` (largest |F_n|, with
its sign), ``peak_shear``, ``time_of_peak`` (of the normal peak) and
``impulse_normal`` = integral of F_n dt (trapezoid rule).
"""

from __future__ import annotations

import numpy as np

from postprocess.analysis import Analysis
from postprocess.forcefile import ForceFileError, ForceTable


def decompose(force: np.ndarray, normal) -> tuple[np.ndarray, np.ndarray]:
    """(F_n, F_s) for forces of shape (N, 3) against a plate of normal ``normal``."""
    n = np.asarray(normal, dtype=float)
    norm = np.linalg.norm(n)
    if n.shape != (3,) or not np.isfinite(norm) or norm == 0:
        raise ValueError(f"the plate normal must be a non-zero 3-vector, got {normal!r}")
    n = n / norm
    fn = force @ n
    fs = np.linalg.norm(force - np.outer(fn, n), axis=1)
    return fn, fs


class Impact(Analysis):
    """Normal/shear decomposition of one or more obstacles' force series.

    Parameters: ``normal`` (3-vector), ``columns`` (three force column names;
    default the last three), ``dt`` (time per TimeStep when the table has no
    ``time`` column). Frames are :class:`ForceTable` objects, one per obstacle.
    """

    name = "impact"

    def __init__(self, normal, columns=None, dt=None):
        decompose(np.zeros((1, 3)), normal)    # validates the normal
        if columns is not None and len(columns) != 3:
            raise ValueError(f"columns must name three force components, got {columns!r}")
        if dt is not None and dt <= 0:
            raise ValueError(f"dt must be > 0, got {dt}")
        super().__init__(normal=tuple(float(v) for v in normal),
                         columns=tuple(columns) if columns else None, dt=dt)

    def _prepare(self):
        self._obstacles = {}

    def _time(self, table: ForceTable) -> np.ndarray:
        if "time" in table.columns:
            return table["time"]
        step = next((c for c in table.columns if c.lower() == "timestep"), None)
        if step is None:
            raise ForceFileError(f"{table.path}: no 'time' or 'TimeStep' column")
        if self.dt is None:
            raise ForceFileError(f"{table.path}: has TimeStep but no time column; give --dt")
        return table[step] * self.dt

    def _single_frame(self, table: ForceTable):
        names = list(self.columns) if self.columns else table.columns[-3:]
        if len(names) < 3:
            raise ForceFileError(f"{table.path}: needs three force columns, has {table.columns}")
        force = np.column_stack([table[c] for c in names])
        t = self._time(table)
        fn, fs = decompose(force, self.normal)
        k = int(np.argmax(np.abs(fn)))
        key = table.path.stem
        while key in self._obstacles:
            key += "'"
        self._obstacles[key] = {
            "file": str(table.path),
            "force_columns": names,
            "peak_normal": float(fn[k]),
            "peak_shear": float(fs.max()),
            "time_of_peak": float(t[k]),
            "impulse_normal": float(np.trapezoid(fn, t)),
            "time": t.tolist(),
            "normal": fn.tolist(),
            "shear": fs.tolist(),
        }

    def _conclude(self):
        return {"normal_vector": list(self.normal), "obstacles": self._obstacles}
