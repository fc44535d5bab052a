"""The drum's bulk cycles: translational energy against centre-of-mass height (study 002, Fig. 4).

Study 002 (seeds/002_18fc46d6015d74b0.txt, section 3.2) plots the bulk's
translational kinetic energy E against its centre-of-mass height h over five
turns, and reads the cycles' shape by eye. As the drum turns faster, "the
cycles fray out and expand along the energy axis", and they "stray away from
few discrete paths to a more continuous variation", while "the total range of
energy and height variation is not affected".

To measure that, ``cycle_measures`` takes the rows of the rotation (energy.txt
from the rotate stage on) in which the bulk avalanches, E >= ``e_floor``. It
bins them on a fixed (h, E) grid and reports the grid's perplexity,
exp(-sum p ln p) over the cells. That number is the count of equally filled
cells with the same entropy. Few discrete paths fill few cells, and frayed
cycles fill many. Comparing runs needs one grid and one e_floor for all of
them: ``shared_grid`` makes these from every run of a comparison. The range
the study says is unaffected is given too, as the 99th percentile of E and
the 1-99 % spread of h over all rows of the rotation.

Our choice: the study gives no threshold. e_floor is 1 % of the runs' median
99th percentile of E, so the bulk at rest between avalanches (E near 0, more
of the time at slow turning) does not weigh in. ``bins`` (40) sets the grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from postprocess.drum_log import DrumLog, Stage

E_FLOOR_SHARE = 0.01
BINS = 40


def rotation_rows(log: DrumLog, stages: list[Stage]) -> np.ndarray:
    """The mask of the log's rows from the start of the rotate stage on."""
    starts = [s.start for s in stages if s.name == "rotate"]
    if not starts:
        raise ValueError("the run has no rotate stage: cycles are measured on -var protocol rotate runs")
    return log.time >= starts[0]


@dataclass(frozen=True)
class Grid:
    h_edges: np.ndarray
    e_edges: np.ndarray

    @property
    def e_floor(self) -> float:
        return float(self.e_edges[0])


def shared_grid(logs: list[tuple[DrumLog, np.ndarray]], bins: int = BINS) -> Grid:
    """One (h, E) grid for runs to be compared: h over their whole range, E from e_floor to their top."""
    if not logs:
        raise ValueError("a grid needs at least one run")
    p99 = [float(np.percentile(log.e_trans[rows], 99)) for log, rows in logs]
    e_floor = E_FLOOR_SHARE * float(np.median(p99))
    if not e_floor > 0:
        raise ValueError("the runs' energy is zero: nothing avalanches")
    h = np.concatenate([log.com_y[rows] for log, rows in logs])
    e_top = max(float(log.e_trans[rows].max()) for log, rows in logs)
    return Grid(np.linspace(h.min(), h.max(), bins + 1), np.linspace(e_floor, max(e_top, 2 * e_floor), bins + 1))


def cycle_measures(log: DrumLog, rows: np.ndarray, grid: Grid) -> dict:
    """The cycles' occupied cells (perplexity) over avalanching rows, and the ranges of E and h."""
    e, h = log.e_trans[rows], log.com_y[rows]
    moving = e >= grid.e_floor
    counts, _, _ = np.histogram2d(h[moving], e[moving], bins=(grid.h_edges, grid.e_edges))
    total = counts.sum()
    share = counts[counts > 0] / total if total else np.array([])
    return {"occupied_cells": float(np.exp(-np.sum(share * np.log(share)))) if total else 0.0,
            "avalanching_share": float(moving.mean()),
            "e_trans_p99": float(np.percentile(e, 99)),
            "com_y_spread": float(np.percentile(h, 99) - np.percentile(h, 1)),
            "rows": int(rows.sum()), "e_floor": grid.e_floor, "bins": len(grid.h_edges) - 1}
