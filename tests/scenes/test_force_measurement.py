"""Wall-force measurement for the study-001 scenes: a heap at rest against a plate."""

import json
import math

import pytest

from postprocess.cli import main as postprocess
from postprocess.io.forcefile import read_force_file
from workflows.engines.deck_runner import run_deck

DECK = "decks/validation/plate_heap.in"


@pytest.mark.parametrize("theta,nprocs", [(30.0, 1), (20.0, 2)])
def test_plate_carries_the_downslope_weight_within_2_percent(out, theta, nprocs):
    result = run_deck(DECK, out, {"theta": theta}, nprocs).result()
    assert result["ke"] < 1e-12, "the heap must be at rest"
    mass = 6 * 6 * 4 * 4 / 3 * math.pi * 0.005**3 * 2650
    expected = mass * 9.81 * math.sin(math.radians(theta))
    assert result["weight_component"] == pytest.approx(expected, rel=1e-9)
    assert result["plate_normal"] == pytest.approx(expected, rel=0.02)


def test_force_file_is_in_ave_time_style_and_feeds_the_impact_analysis(out, tmp_path):
    run_deck(DECK, out, {"theta": 30.0})
    table = read_force_file(out / "forces.txt")
    assert table.columns == ["TimeStep", "time", "plate_fx", "plate_fy", "plate_fz"]
    summary = tmp_path / "impact.json"
    assert postprocess(["impact", str(out / "forces.txt"), "--normal", "1", "0", "0",
                        "--json", str(summary)]) == 0
    plate = json.loads(summary.read_text())["obstacles"]["forces"]
    assert plate["normal"][-1] == pytest.approx(table["plate_fx"][-1])
