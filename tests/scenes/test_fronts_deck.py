"""decks/fronts.in (study 000): every model, starter and size at tiny, serial against 2 ranks;
model II stays above its slope and a pile on it comes to rest; hard cases; bad input."""

import math

import numpy as np
import pytest

from postprocess.io.dump import iter_frames
from workflows.engines.deck_runner import run_deck

DECK = "decks/fronts.in"
SETUPS = [(1, "circular"), (1, "linear"), (2, "triangle")]
SIZES = ["small", "medium", "large", "mixed"]
# the deck's material: U0 = F_g / (6 pi mu a) of the medium size
A, RHO_P, RHO_F, MU, G = 1.5e-3, 25.0, 1.2, 1.8e-5, 9.81
U0 = 4 / 3 * math.pi * A**3 * G * (RHO_P - RHO_F) / (6 * math.pi * MU * A)


def frames(out):
    return list(iter_frames(out / "dump.fronts"))


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("model,starter", SETUPS)
def test_tiny_runs_the_same_on_one_and_two_ranks(out, model, starter, size):
    variables = {"model": model, "starter": starter, "size": size}
    last = {}
    for nprocs in (1, 2):
        run_deck(DECK, out / f"np{nprocs}", variables, nprocs)
        last[nprocs] = frames(out / f"np{nprocs}")[-1]
    assert last[1].natoms >= 150 and last[1].time > 0
    for column in ("x", "y", "vx", "vy"):
        # dumped at 12 significant digits
        np.testing.assert_allclose(last[2][column], last[1][column], rtol=1e-10,
                                   atol=1e-10 * np.abs(last[1][column]).max())
    # the flow went downhill: -y in model I, +x in model II
    first = frames(out / "np1")[0]
    moved = (first["y"].mean() - last[1]["y"].mean()) if model == 1 else (last[1]["x"].mean() - first["x"].mean())
    assert moved > 0


def test_model_ii_never_puts_a_particle_below_the_slope(out):
    run_deck(DECK, out, {"model": 2, "starter": "triangle", "size": "mixed", "t_end": 4})
    for frame in frames(out):
        # every centre above the wall; the overlap with it is set by the weight the particle
        # carries: a column of ~10 at k_n a / F_g = 100 gives about 10 % of a radius
        assert np.all(frame["y"] > 0)
        assert np.all(frame["y"] - frame["radius"] > -0.25 * frame["radius"])


def test_a_pile_with_no_force_along_the_wall_settles_and_does_not_drift(out):
    """Gravity normal to the wall only: the pile lands, then (frictionless, it has no angle of
    repose) creeps flat; its mean normal velocity falls by orders, and it never drifts along."""
    # a symmetric pile: the lattice without gap or jitter
    run_deck(DECK, out, {"model": 2, "starter": "triangle", "size": "medium", "theta": 1e-9, "t_end": 30,
                         "frame_tau": 5, "gap": 0, "jitter": 0})
    series = frames(out)
    landing = abs(series[0]["vy"].mean())
    assert landing > 10 * U0                                    # a pile lands as a body
    assert all(abs(f["vy"].mean()) < 0.05 * U0 < 1e-2 * landing for f in series[2:])
    assert all(abs(f["vx"].mean()) < 1e-3 * landing for f in series)


def test_a_dense_pile_with_heavy_overlap_at_the_time_step_bound_stays_finite(out):
    # ten times softer contacts than the default (overlaps near a radius at the bottom), at
    # dtcheck's own bound, in the densest packing the deck makes: the pile on the wall
    run_deck(DECK, out, {"model": 2, "starter": "triangle", "size": "mixed", "stiffness": 10,
                         "dt_factor": 0.15, "theta": 1e-9, "t_end": 20, "frame_tau": 2})
    for frame in frames(out):
        assert all(np.all(np.isfinite(frame[c])) for c in ("x", "y", "vx", "vy"))
        assert np.abs(frame["vy"]).max() < 100 * U0


@pytest.mark.parametrize("variables,message", [
    ({"model": 3}, "fronts: -var model must be 1 (slope surface) or 2 (vertical section), got 3"),
    ({"starter": "square"}, "fronts: -var starter must be circular, linear or triangle, got square"),
    ({"model": 1, "starter": "triangle"},
     "fronts: starter triangle is model 2 (a pile on the wall); model 1 takes circular or linear"),
    ({"model": 2, "starter": "linear"}, "fronts: model 2 takes starter triangle, got linear"),
    ({"size": "huge"}, "fronts: -var size must be small, medium, large or mixed, got huge"),
    ({"hi": "none"}, "fronts: -var hi must be full or self, got none"),
    ({"theta": 0}, "fronts: -var theta must be in (0, 90) degrees, got 0"),
    ({"theta": 90}, "fronts: -var theta must be in (0, 90) degrees, got 90"),
    ({"n": 5}, "fronts: -var n must be at least 10 particles, got 5"),
    ({"method": "fmm"}, "fronts: -var method must be direct or tree, got fmm"),
    ({"stiffness": 0}, "fronts: stiffness, dt_factor, t_end and frame_tau must be > 0"),
    ({"jitter": 0.7}, "fronts: gap must be >= 0 and jitter in [0, 0.5]"),
])
def test_bad_input_stops_before_any_run(refused, variables, message):
    code, output = refused(DECK, variables)
    assert code == 2 and f"ERROR: {message}" in output
    assert "Setting up" not in output


def test_a_time_step_five_times_the_default_is_refused(refused):
    code, output = refused(DECK, {"dt_factor": 0.5})     # five times the default 0.1
    assert "Fix rotne/prager: dt = " in output and "exceeds 0.15 x the explicit-Euler bound" in output
