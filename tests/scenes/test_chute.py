"""decks/chute.in and decks/psm.in (study 001, sections 3.2-3.3): they run at tiny preset,
write their force files, dumps and snapshots, keep the momentum budget, and refuse bad input."""

import math

import numpy as np
import pytest

from postprocess.impact import Impact
from postprocess.io.dump import iter_frames
from postprocess.io.forcefile import read_force_file
from workflows.engines.deck_runner import run_deck
from workflows.checks.reference import dam_normal, load

CHUTE, PSM = "decks/chute.in", "decks/psm.in"
DENSITY_CS6 = 3030.0
G = 9.81


@pytest.mark.parametrize("nprocs", [1, 2])
def test_tiny_chute_with_dam_produces_forces_dump_and_snapshots(out, nprocs):
    ref = load("chute")
    variables = {"dam": 1, "t_flow": 1.3, "seed": ref["seed"]}
    run = run_deck(CHUTE, out, variables, nprocs)
    forces = read_force_file(out / "forces.txt")
    assert forces.columns == ["TimeStep", "time", "dam_fx", "dam_fy", "dam_fz"]
    assert forces["time"][-1] == pytest.approx(1.3, abs=0.006)
    # the dam's impulse and time of peak are the reference seed's (tests/reference/chute.yaml)
    # within the seeds' scatter, on 2 ranks too; the peak itself is one collision's spike
    # (3.44 N on 2 ranks against 2.81 +- 0.31 N serial), so it is checked serially only
    dam = Impact(normal=dam_normal(40.0)).run([forces]).results
    for name, value in (("impulse", dam["impulse_normal"]), ("time_of_peak", dam["time_of_peak"])):
        q = ref["quantities"][name]
        assert abs(value - q["reference"]) <= q["tolerance"], name
    if nprocs == 1:
        q = ref["quantities"]["peak_dam_force"]
        assert abs(dam["peak_normal"] - q["reference"]) <= q["tolerance"]
    frames = list(iter_frames(out / "dump.flow"))
    assert len(frames) > 20 and all(f.natoms == 600 for f in frames)
    deposit = list(iter_frames(out / "dump.deposit"))
    assert len(deposit) == 1 and deposit[0].natoms == 600
    snaps = sorted(out.glob("snap.*.jpg"))
    assert len(snaps) == 6 and all(p.read_bytes()[:2] == b"\xff\xd8" for p in snaps)
    assert run.record()["nprocs"] == nprocs


def test_tiny_chute_in_the_fixed_box_keeps_the_reference_dam_force(out):
    """-var lost warn keeps the chute's bounding box, not the default box that
    shrink-wraps the balls: the same physics but for round-off, so the
    reference seed's dam force within the seeds' scatter."""
    ref = load("chute")
    run_deck(CHUTE, out, {"dam": 1, "t_flow": 1.3, "seed": ref["seed"], "lost": "warn"})
    dam = Impact(normal=dam_normal(40.0)).run([read_force_file(out / "forces.txt")]).results
    for name, value in (("impulse", dam["impulse_normal"]), ("time_of_peak", dam["time_of_peak"]),
                        ("peak_dam_force", dam["peak_normal"])):
        q = ref["quantities"][name]
        assert abs(value - q["reference"]) <= q["tolerance"], name


def _dump_boundary(path):
    with open(path) as dump:
        return next(line for line in dump if line.startswith("ITEM: BOX BOUNDS")).split()[3:]


@pytest.mark.parametrize("variables,boundary", [
    ({}, ["ss", "ss", "ss"]),                                  # the default: a fitted box
    ({"lost": "warn"}, ["ff", "ff", "fm"]),                    # lost balls kept count of: the fixed box
])
def test_the_box_is_fitted_unless_fixed_or_lost_balls_may_be_kept(out, variables, boundary):
    run_deck(CHUTE, out, {"t_flow": 0.02, "frame_dt": 0.01, **variables})
    assert _dump_boundary(out / "dump.flow") == boundary


@pytest.mark.parametrize("lost,message", [
    ("warn", "ERROR: Lost atoms: original 600 current"),    # the chute's own box; the fill loses them all
    ("error", "ERROR: Fix halt condition for fix-id ball_outside_nominal_box met on step"),
])
def test_balls_through_too_soft_a_bed_stop_the_run_in_either_box(refused, lost, message):
    # walls 2000 times softer than the balls: the fill sinks through the bed
    code, output = refused(CHUTE, {"t_flow": 0.5, "wall_kn_factor": 0.0005, "lost": lost})
    assert code != 0 and message in output


def test_tiny_chute_without_dam_measures_the_end_wall(out):
    run_deck(CHUTE, out, {"t_flow": 0.3})
    forces = read_force_file(out / "forces.txt")
    assert forces.columns == ["TimeStep", "time", "end_fx", "end_fy", "end_fz"]


def momentum(frame):
    m = 4.0 / 3.0 * math.pi * frame["radius"] ** 3 * DENSITY_CS6
    return np.array([np.dot(m, frame[c]) for c in ("vx", "vy", "vz")]), m.sum()


def test_dam_impulse_balances_the_momentum_the_avalanche_loses(out):
    """Newton's second law for all balls, from release to the dam's peak force.

    Gravity is -z, so in x the balls' momentum changes only through the walls:
        P_x(t) - P_x(0) = - J_dam,x(0, t) + sum over the other walls of their impulse on the balls.
    Left: momenta from the dump; right: impulses of the force files. Both are
    sampled on the same force windows, so they agree to the time integration's
    order (velocity Verlet against the window sums): within 1 % of J_dam.
    """
    run_deck(CHUTE, out, {"dam": 1, "t_flow": 1.3, "wall_log": 1, "frame_dt": 0.005})
    dam = read_force_file(out / "forces.txt")
    walls = read_force_file(out / "walls.txt")
    window = dam["time"][1] - dam["time"][0]
    frames = {round(f.time / window): f for f in iter_frames(out / "dump.flow")}
    k_peak = int(np.argmax(dam["dam_fx"]))
    t_peak = dam["time"][k_peak]
    assert dam["dam_fx"][k_peak] > 1.0 and 0.8 < t_peak < 1.3
    end_window = round(t_peak / window)
    p0, _ = momentum(frames[0])
    p1, mass = momentum(frames[end_window])
    rows = slice(0, end_window)   # windows ending at or before the frame at t_peak
    j_dam = window * dam["dam_fx"][rows].sum()
    j_others = window * sum(walls[f"{w}_fx"][rows].sum() for w in ("bed", "sides", "back", "end"))
    assert j_dam > 0.02 * abs(p1[0] - p0[0]) > 0
    assert p1[0] - p0[0] == pytest.approx(-j_dam + j_others, abs=0.01 * j_dam)
    # and in z, with gravity
    j_dam_z = window * dam["dam_fz"][rows].sum()
    j_others_z = window * sum(walls[f"{w}_fz"][rows].sum() for w in ("bed", "sides", "back", "end"))
    gravity = -mass * G * (frames[end_window].time - frames[0].time)
    assert p1[2] - p0[2] == pytest.approx(-j_dam_z + j_others_z + gravity, abs=0.01 * abs(gravity))


def test_tiny_psm_writes_every_building_and_row(out):
    run_deck(PSM, out, {"t_flow": 1.6, "seed": load("psm")["seed"]})
    forces = read_force_file(out / "forces.txt")
    names = ["left", "middle", "right"] + [f"row{k}" for k in range(1, 8)]
    assert forces.columns == ["TimeStep", "time"] + [f"{n}_{c}" for n in names for c in ("fx", "fy", "fz")]
    rows_hit = [forces[f"row{k}_fx"].max() > 0 for k in range(1, 8)]
    assert all(rows_hit), rows_hit
    assert list(iter_frames(out / "dump.deposit"))[0].natoms == 600
    # the report reads the same files: peaks are the force files' own maxima
    from workflows.reports.psm_report import summarise
    summary = summarise(out)
    assert summary["rows"]["row1"] == pytest.approx(
        np.linalg.norm(np.column_stack([forces[f"row1_f{c}"] for c in "xyz"]), axis=1).max())
    assert summary["buildings"]["left"]["peak_normal"] == pytest.approx(forces["left_fx"].max())
    spread = load("psm")["quantities"]["lateral_spread"]
    assert abs(summary["lateral_spread"] - spread["reference"]) <= spread["tolerance"]


def test_tiny_psm_without_matrix_has_zero_row_forces(out):
    run_deck(PSM, out, {"psm": 0, "t_flow": 1.0})
    forces = read_force_file(out / "forces.txt")
    assert all(np.all(forces[f"row{k}_{c}"] == 0) for k in range(1, 8) for c in ("fx", "fy", "fz"))


@pytest.mark.parametrize("deck,variables,message", [
    (CHUTE, {"preset": "huge"}, "chute: -var preset must be tiny, small or paper, got huge"),
    (CHUTE, {"angle": -10}, "chute: -var angle must be between 0 and 90 degrees, got -10"),
    (CHUTE, {"cs": "cs9"}, "chute: no case-study set decks/include/rotation/cs9.in (use cs5..cs8)"),
    (CHUTE, {"dam": 2}, "chute: -var dam must be 0 or 1, got 2"),
    (CHUTE, {"dam_thick": 0}, "chute: -var dam_thick must be > 0, got 0"),
    (CHUTE, {"wall_kn_factor": 0}, "chute: t_flow, kn_factor, wall_kn_factor and dt_factor must be > 0"),
    (CHUTE, {"cap_s": 1.55}, "chute: -var cap_s = 1.55 puts the fill"),
    (CHUTE, {"cap_s": 0.01}, "chute: -var cap_s = 0.01 puts the fill"),
    (CHUTE, {"cap_packing": 0.7}, "chute: only 594 of 600 balls fit in the fill; lower nballs or cap_packing"),
    (CHUTE, {"cap_packing": 0.9}, "chute: -var cap_packing must be in (0, 0.74], got 0.9"),
    (CHUTE, {"retard": 2}, "chute: -var retard must be 0 or 1, got 2"),
    (CHUTE, {"settle_only": 3}, "chute: -var settle_only must be 0 or 1, got 3"),
    (CHUTE, {"damping_model": "tsuji"},
     "chute: -var damping_model must be coeff_restitution or mass_velocity, got tsuji"),
    (CHUTE, {"start_in": "/nonexistent/start.data"}, "chute: -var start_in /nonexistent/start.data: no such file"),
    (CHUTE, {"accel": "fast"}, "chute: -var accel must be opt or off, got fast"),
    (CHUTE, {"ball_pair": "granular"}, "chute: -var ball_pair is no longer read (use -var accel opt|off)"),
    (CHUTE, {"wall_fix": "stock"}, "chute: -var wall_fix is no longer read (use -var accel opt|off)"),
    (CHUTE, {"box": "fixed"}, "chute: -var box is no longer read (-var lost decides it: error shrink-wraps "
     "the box, warn or ignore keep the chute's box)"),
    (CHUTE, {"balance_weight": "time"},
     "chute: -var balance_weight is no longer read (fix balance weighs the balls by their neighbour counts)"),
    (CHUTE, {"bed_style": "union"}, "chute: -var bed_style is no longer read (the bed is region chute/bed)"),
    (CHUTE, {"retard_contacts": "sweep"}, "chute: -var retard_contacts is no longer read"),
    (PSM, {"preset": "huge"}, "psm: -var preset must be tiny, small or paper, got huge"),
    (PSM, {"angle": -5}, "psm: -var angle must be between 0 and 90 degrees, got -5"),
    (PSM, {"cs": "cs0"}, "psm: no case-study set decks/include/rotation/cs0.in (use cs5..cs8)"),
    (PSM, {"attack": 200}, "psm: -var attack must be between 20 and 160 degrees, got 200"),
    (PSM, {"psm": 3}, "psm: -var psm must be 0 or 1, got 3"),
    (PSM, {"psm_s0": 1.2}, "psm: -var psm_s0 = 1.2 m puts the matrix off the incline"),
    (PSM, {"force_sum": "reduce"},
     "psm: -var force_sum is no longer read (compute wall/gran/force sums the walls)"),
    (PSM, {"block_style": "dynamic"},
     "psm: -var block_style is no longer read (the blocks are region block/rotated)"),
    (PSM, {"wall_reach": 0}, "psm: -var wall_reach is no longer read"),
])
def test_bad_input_stops_before_any_run(refused, deck, variables, message):
    code, output = refused(deck, variables)
    assert code == 2 and f"ERROR: {message}" in output
    assert "Setting up Verlet run" not in output
