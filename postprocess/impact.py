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

from postprocess.analysis import REQUIRED, Analysis, Param
from postprocess.io.forcefile import ForceFileError, ForceTable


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


def parse_columns(text: str) -> tuple[str, ...]:
    """Command-line text of ``columns``: names separated by commas."""
    return tuple(c.strip() for c in text.split(","))


class Impact(Analysis):
    """Normal/shear decomposition of one or more obstacles' force series.

    Frames are :class:`ForceTable` objects, one per obstacle (a force file,
    or a dump's per-atom force columns summed frame by frame). Results: the
    first obstacle's scalars at the top level; ``obstacles`` (per obstacle:
    file, force columns, scalars, and its time, normal and shear series);
    ``series`` (every obstacle's samples in turn: obstacle, time, normal,
    shear); ``normal_vector``.
    """

    name = "impact"
    summary = "normal and shear impact force on an obstacle (study 001, eq. 4)"
    params = (
        Param("normal", REQUIRED, "the plate's normal", nargs=3, metavar=("NX", "NY", "NZ")),
        Param("columns", None, "three force columns, comma-separated (default the last three)",
              parse=parse_columns),
        Param("dt", None, "time per TimeStep, for tables without a time column"),
    )
    scalars = ("peak_normal", "peak_shear", "time_of_peak", "impulse_normal")
    series_columns = ("obstacle", "time", "normal", "shear")
    has_plot = True
    # how the command line reads its files: force tables, or dumps with --dump
    input_params = (Param("dump", False, "the files are dumps: sum the per-atom --columns in each frame",
                          parse=None),)

    def _check(self, values):
        decompose(np.zeros((1, 3)), values["normal"])    # validates the normal
        if values["columns"] is not None and len(values["columns"]) != 3:
            raise ValueError(f"columns must name three force components, got {values['columns']!r}")
        if values["dt"] is not None and values["dt"] <= 0:
            raise ValueError(f"dt must be > 0, got {values['dt']}")
        values["normal"] = tuple(float(v) for v in values["normal"])
        return values

    @classmethod
    def open_inputs(cls, paths, options, params):
        from postprocess.io.forcefile import force_table_from_dump, read_force_file

        if options.get("dump"):
            if not params.get("columns"):
                raise ValueError("--dump needs --columns naming three per-atom columns")
            return [force_table_from_dump(paths, list(params["columns"]))]
        return [read_force_file(p) for p in paths]

    def report(self):
        return "\n".join(f"{name}: peak_normal = {o['peak_normal']:.6g} at t = {o['time_of_peak']:.6g}, "
                         f"peak_shear = {o['peak_shear']:.6g}, impulse_normal = {o['impulse_normal']:.6g}"
                         for name, o in self.results["obstacles"].items())

    def plot(self, path, last_frame):
        from postprocess.plots import force_time

        force_time(self.results["obstacles"], path)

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
        first = next(iter(self._obstacles.values()))
        series = [{"obstacle": name, "time": t, "normal": fn, "shear": fs}
                  for name, o in self._obstacles.items()
                  for t, fn, fs in zip(o["time"], o["normal"], o["shear"])]
        return {**{k: first[k] for k in self.scalars}, "normal_vector": list(self.normal),
                "obstacles": self._obstacles, "series": series}
