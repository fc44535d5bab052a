"""Lateral spread of a deposit across the flow (study 001, sections 3.2-3.3).

Study 001 compares its chute and PSM runs by "the scattering of the
avalanche in the deposition zone" (section 3.2, Fig. 7) and "the lateral
scattering of the deposition" (section 3.3, Fig. 10) without a formula. We
measure it two ways on the last frame: ``lateral_width``, the distance
between the ``lower_percentile`` and ``upper_percentile`` of the coordinate
across the flow (1st to 99th by default, so that a few balls bounced to a
side wall do not set it), and ``lateral_sd``, the standard deviation of that
coordinate over the balls (every ball counts: it grows with the scattered
ones the width leaves out). The series gives both for every frame.
"""

from __future__ import annotations

import numpy as np

from postprocess.analysis import Analysis, Param
from postprocess.params import axis


class Spread(Analysis):
    """Width and standard deviation of the coordinate across the flow, per frame; scalars of the last."""

    name = "spread"
    summary = "lateral spread of a deposit across the flow: percentile width and standard deviation (study 001)"
    params = (
        axis("lateral_axis", "y", "the axis across the flow"),
        Param("lower_percentile", 1.0, "percentile taken as the deposit's one side"),
        Param("upper_percentile", 99.0, "percentile taken as its other side"),
    )
    scalars = ("lateral_width", "lateral_sd", "lateral_centre", "atoms", "timestep")
    series_columns = ("timestep", "time", "lateral_width", "lateral_sd")

    def _check(self, values):
        if not 0.0 <= values["lower_percentile"] < values["upper_percentile"] <= 100.0:
            raise ValueError("need 0 <= lower_percentile < upper_percentile <= 100")
        return values

    def report(self):
        r = self.results
        return (f"lateral_width = {r['lateral_width']:.6g} ({self.lower_percentile:g}th to "
                f"{self.upper_percentile:g}th percentile of {self.lateral_axis}), "
                f"lateral_sd = {r['lateral_sd']:.6g}, {r['atoms']} atoms")

    def _prepare(self):
        self._rows = []

    def _single_frame(self, frame):
        across = np.asarray(frame[self.lateral_axis], dtype=float)
        low, high = np.percentile(across, [self.lower_percentile, self.upper_percentile])
        time = frame.time if getattr(frame, "time", None) is not None else None
        self._rows.append({"timestep": frame.timestep, "time": time,
                           "lateral_width": float(high - low), "lateral_sd": float(np.std(across)),
                           "lateral_centre": float(np.mean(across)), "atoms": int(across.size)})

    def _conclude(self):
        last = self._rows[-1]
        return {**{k: last[k] for k in self.scalars},
                "series": [{c: row[c] for c in self.series_columns} for row in self._rows]}
