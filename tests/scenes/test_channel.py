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
    # the plate's force against the reference (tests/reference/channel.yaml). 2 ranks sum in
    # another order and then differ like another seed, a new draw: its peak, a maximum, has a
    # heavy tail (seed 1 on 2 ranks: 74.4 N, against 35-55 N for seeds 11-18 on 1 or 2 ranks),
    # so there the impulse and the time of the peak are compared, as one draw of the seeds'.
    impact = Impact(normal=(1.0, 0.0, 0.0)).run([forces]).results
    measured = {"peak_plate_force": impact["peak_normal"], "impulse": impact["impulse_normal"],
                "time_of_peak": impact["time_of_peak"]}
    for name in (["peak_plate_force"] if nprocs == 1 else ["impulse", "time_of_peak"]):
        q = ref["quantities"][name]
        assert abs(measured[name] - q["reference"]) <= q["tolerance"], name
    frames = list(iter_frames(out / "dump.flow"))
    assert len(frames) > 10 and frames[-1].natoms == 300
    assert run.record()["variables"]["cs"] == "cs4"


@pytest.mark.parametrize("variables,message", [
    ({"preset": "huge"}, "channel: -var preset must be tiny, small or paper, got huge"),
    ({"angle": -10}, "channel: -var angle must be between 0 and 90 degrees, got -10"),
    ({"cs": "cs9"}, "channel: no case-study set decks/include/rotation/cs9.in (use cs1..cs8)"),
    ({"balance_every": -1}, "channel: -var balance_every must be >= 0, got -1"),
    ({"force_sum": "reduce"}, "channel: -var force_sum is no longer read (compute wall/gran/force sums the walls)"),
    ({"ball_pair": "granular"}, "channel: -var ball_pair is no longer read (use -var accel opt|off)"),
    ({"accel": "on"}, "channel: -var accel must be opt or off, got on"),
])
def test_bad_input_stops_before_any_run(refused, variables, message):
    code, output = refused(DECK, variables)
    assert code == 2 and f"ERROR: {message}" in output
    assert "Setting up Verlet run" not in output
