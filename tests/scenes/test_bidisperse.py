"""decks/bidisperse.in (study 003): runs at tiny preset serial and on two ranks, its
deposit sits on the bed, mass is conserved, and bad input stops before any run."""

import math

import numpy as np
import pytest

from postprocess.io.dump import Trajectory, iter_frames, read_last
from postprocess.runout import Runout
from workflows.engines.deck_runner import run_deck
from workflows.checks.reference import load

DECK = "decks/bidisperse.in"
TAN30 = math.tan(math.radians(30))


def bed_gap(frame):
    """Distance from each disc's edge to the nearer bed plane (negative: overlap)."""
    x, y, r = frame["x"], frame["y"], frame["radius"]
    floor = y
    incline = x * math.sin(math.radians(30)) + y * math.cos(math.radians(30))
    return np.minimum(floor, incline) - r


@pytest.mark.parametrize("nprocs", [1, 2])
def test_tiny_bidisperse_runs_and_flows(out, nprocs):
    run = run_deck(DECK, out, {"ratio": 3, "vs": 0.6}, nprocs)
    initial, final = read_last(out / "dump.initial"), read_last(out / "dump.final")
    n_large, n_small = round(0.4 * 25), round(0.6 * 25 * 9)
    assert initial.natoms == final.natoms == n_large + n_small
    # the released deposit is written at step 0, so time order puts it first
    assert initial.timestep == 0 < final.timestep
    assert [f.timestep for f in Trajectory([out / "dump.final", out / "dump.initial"])] == [0, final.timestep]
    assert np.sum(final["type"] == 2) == n_small
    # the deposit rests on the bed, not through it, with wall overlaps under the
    # study's bound of 10 % of d_s (tiny's k_L / 10 gives 2-7 %)
    assert bed_gap(initial).min() > -0.1 and bed_gap(final).min() > -0.1
    assert np.sum(bed_gap(initial) < 0.05) > 5
    runout = Runout(flow_axis="x", vertical_axis="y").run([initial, final]).results
    # the reference (tests/reference/bidisperse.yaml, seed 1, serial); 2 ranks sum in another
    # order and the flow then differs like another seed's: within the seeds' scatter
    mu = load("bidisperse")["quantities"]["mu_global"]
    assert runout.L_cm > 50 and abs(runout.mu_global - mu["reference"]) <= mu["tolerance"]
    frames = list(iter_frames(out / "dump.flow"))
    assert len(frames) == 12 and frames[-1].time == pytest.approx(55, abs=0.05)   # every t* = 5
    energy = np.loadtxt(out / "energy.txt")
    assert energy[:, 2].max() > 0.01 and energy[-1, 1] == pytest.approx(60, abs=0.5)
    assert run.record()["nprocs"] == nprocs


@pytest.mark.parametrize("variables,message", [
    ({"preset": "huge"}, "bidisperse: -var preset must be tiny, small or paper, got huge"),
    ({"ratio": 0.5}, "bidisperse: -var ratio (d_l/d_s) must be >= 1, got 0.5"),
    ({"vs": 1.5}, "bidisperse: -var vs must be in [0, 1], got 1.5"),
    ({"init": "layered"}, "bidisperse: -var init must be mixed, small_bottom or small_top, got layered"),
    ({"contact": "hertz"}, "bidisperse: -var contact must be walton_braun or hooke, got hertz"),
    ({"area": 0}, "bidisperse: area, travel and box_len must be > 0"),
    ({"kL": -1}, "bidisperse: kL, dt_factor and t_end must be > 0"),
    ({"mu_wall": -0.1}, "bidisperse: -var mu_wall must be >= 0, got -0.1"),
    ({"e_wall": 0.1}, "bidisperse: -var e_wall must be in [0.2, 1] (the time step is sized for e = 0.2), got 0.1"),
    ({"roll_mu": -1}, "bidisperse: -var roll_mu must be >= 0, got -1"),
    ({"roll_mu": 0.05}, "bidisperse: -var roll_mu needs -var contact hooke (gran/walton-braun has no rolling"),
    ({"foot_arc": -1}, "bidisperse: -var foot_arc and gate_lift must be >= 0, got -1 and 0"),
    ({"gate_lift": 1, "contact": "hooke"}, "bidisperse: -var foot_arc and gate_lift need -var contact walton_braun"),
    ({"box_len": 1}, "discs fit in the fill box; raise box_len"),
])
def test_bad_input_stops_before_any_run(refused, variables, message):
    code, output = refused(DECK, variables)
    assert code == 2 and message in output
    assert "Setting up Verlet run" not in output


@pytest.mark.parametrize("init,nprocs", [("small_bottom", 1), ("small_top", 1), ("small_top", 2)])
def test_split_inits_put_the_small_discs_where_asked(out, init, nprocs):
    """init small_bottom / small_top (study 003, Appendix): two-stage fill, the lower species first.

    Filled together, small discs fell through the loose large ones (small_top's small
    discs ended 0.6x as high as the large ones); box_len 10 gives the tiny preset's 20
    large discs two layers, so that the small ones have something to lie on or under."""
    run_deck(DECK, out, {"ratio": 5, "vs": 0.2, "init": init, "box_len": 10, "t_end": 1}, nprocs=nprocs)
    deposit = read_last(out / "dump.initial")
    th = math.radians(30)
    height = deposit["x"] * math.sin(th) + deposit["y"] * math.cos(th)
    small, large = height[deposit["type"] == 2], height[deposit["type"] == 1]
    assert (len(large), len(small)) == (20, 125)       # n_l = 0.8 x 25, n_s = 0.2 x 25 x 5^2
    if init == "small_bottom":
        assert small.mean() < 0.5 * large.mean()
    else:
        assert small.mean() > 1.5 * large.mean()
    # Walton-Braun keeps 1 - e^2 = 96 % of a contact's largest overlap once unloaded, so the
    # large discs' landing shows: the study's bound is 10 % of the smaller diameter
    assert (bed_gap(deposit) / (2 * deposit["radius"])).min() > -0.1
