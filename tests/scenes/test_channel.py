"""decks/channel.in (study 001, section 3.1): runs, writes its force file and dump, refuses bad input."""

import pytest

from postprocess.impact import Impact
from postprocess.io.dump import iter_frames
from postprocess.io.forcefile import read_force_file
from workflows.engines.deck_runner import run_deck
from workflows.checks.reference import load

DECK = "decks/channel.in"


@pytest.mark.parametrize("nprocs", [1, 2])
def test_tiny_channel_produces_forces_and_dump(out, nprocs):
    ref = load("channel")
    run = run_deck(DECK, out, {"angle": 50, "cs": "cs4", "seed": ref["seed"]}, nprocs)
    forces = read_force_file(out / "forces.txt")
    assert forces.columns == ["TimeStep", "time", "plate_fx", "plate_fy", "plate_fz"]
    assert forces["time"][-1] == pytest.approx(0.8, abs=0.002)
    # the plate's peak is the reference seed's (tests/reference/channel.yaml); 2 ranks sum in
    # another order and then differ like another seed: within the seeds' scatter
    peak = Impact(normal=(1.0, 0.0, 0.0)).run([forces]).results["peak_normal"]
    q = ref["quantities"]["peak_plate_force"]
    assert abs(peak - q["reference"]) <= q["tolerance"]
    frames = list(iter_frames(out / "dump.flow"))
    assert len(frames) > 10 and frames[-1].natoms == 300
    assert run.record()["variables"]["cs"] == "cs4"


def test_plate_force_sums_agree_to_the_bit(tmp_path):
    """forces.txt from compute wall/gran/force (the default) and from stock compute reduce."""
    for how in ("plugin", "reduce"):
        run_deck(DECK, tmp_path / how, {"angle": 50, "t_flow": 0.7, "force_sum": how})
    plugin, reduce = ((tmp_path / how / "forces.txt").read_bytes() for how in ("plugin", "reduce"))
    assert plugin == reduce
    assert read_force_file(tmp_path / "plugin" / "forces.txt")["plate_fx"].max() > 10.0


@pytest.mark.parametrize("variables,message", [
    ({"preset": "huge"}, "channel: -var preset must be tiny, small or paper, got huge"),
    ({"angle": -10}, "channel: -var angle must be between 0 and 90 degrees, got -10"),
    ({"cs": "cs9"}, "channel: no case-study set decks/include/rotation/cs9.in (use cs1..cs8)"),
    ({"balance_every": -1}, "channel: -var balance_every must be >= 0, got -1"),
    ({"force_sum": "sum"}, "channel: -var force_sum must be plugin or reduce, got sum"),
])
def test_bad_input_stops_before_any_run(refused, variables, message):
    code, output = refused(DECK, variables)
    assert code == 2 and f"ERROR: {message}" in output
    assert "Setting up Verlet run" not in output
