"""The drum cycles' measures (postprocess/drum_cycles.py) on logs whose answer is known."""

import math

import numpy as np
import pytest

from postprocess.drum_cycles import Grid, cycle_measures, rotation_rows, shared_grid
from postprocess.drum_log import DrumLog, Stage


def _log(h, e, t=None):
    n = len(h)
    t = np.arange(n) * 0.005 if t is None else np.asarray(t)
    zeros = np.zeros(n)
    return DrumLog(t, zeros, zeros, np.asarray(h, float), np.asarray(e, float), zeros)


GRID = Grid(np.linspace(0.0, 1.0, 5), np.linspace(1.0, 5.0, 5))    # 4 x 4 cells, e_floor 1


def test_rows_filling_k_cells_equally_occupy_exactly_k_cells():
    h = [0.1, 0.1, 0.6, 0.6, 0.9, 0.9]
    e = [1.5, 1.5, 2.5, 2.5, 4.5, 4.5]
    result = cycle_measures(_log(h, e), np.ones(6, bool), GRID)
    assert result["occupied_cells"] == pytest.approx(3.0, rel=1e-12)


def test_unequal_filling_gives_the_entropy_perplexity():
    h, e = [0.1, 0.1, 0.1, 0.6], [1.5, 1.5, 1.5, 2.5]
    expected = math.exp(-(0.75 * math.log(0.75) + 0.25 * math.log(0.25)))
    assert cycle_measures(_log(h, e), np.ones(4, bool), GRID)["occupied_cells"] == pytest.approx(expected, rel=1e-12)


def test_rows_at_rest_below_the_floor_do_not_count_but_enter_the_ranges():
    h = [0.1, 0.6, 0.2, 0.3]
    e = [1.5, 2.5, 0.1, 0.2]    # the last two at rest (below e_floor 1)
    result = cycle_measures(_log(h, e), np.ones(4, bool), GRID)
    assert result["occupied_cells"] == pytest.approx(2.0, rel=1e-12)
    assert result["avalanching_share"] == 0.5
    assert result["com_y_spread"] == pytest.approx(np.percentile(h, 99) - np.percentile(h, 1))


def test_the_rotation_starts_at_the_rotate_stage():
    log = _log([0.0] * 4, [1.0] * 4, t=[0.0, 1.0, 2.0, 3.0])
    rows = rotation_rows(log, [Stage(1, 0.0, "settle"), Stage(2, 2.0, "rotate")])
    assert rows.tolist() == [False, False, True, True]
    with pytest.raises(ValueError, match="the run has no rotate stage: cycles are measured on -var protocol rotate"):
        rotation_rows(log, [Stage(1, 0.0, "settle"), Stage(2, 1.0, "up")])


def test_the_shared_grid_floor_is_one_percent_of_the_median_top():
    logs = [(_log([0.0, 1.0], [0.0, top]), np.ones(2, bool)) for top in (100.0, 200.0, 400.0)]
    grid = shared_grid(logs, bins=10)
    p99 = sorted(float(np.percentile([0.0, top], 99)) for top in (100.0, 200.0, 400.0))
    assert grid.e_floor == pytest.approx(0.01 * p99[1])
    assert grid.e_edges[-1] == 400.0 and grid.h_edges[0] == 0.0 and grid.h_edges[-1] == 1.0
    with pytest.raises(ValueError, match="the runs' energy is zero: nothing avalanches"):
        shared_grid([(_log([0.0, 1.0], [0.0, 0.0]), np.ones(2, bool))])
