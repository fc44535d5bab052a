"""fix wall/gran/hooke: stock fix wall/gran's planes and wall/gran/region's regions, to the bit.

The style computes the walls of the one contact model the decks use (hooke,
coeff_restitution damping, linear_history) inlined, and clears only the
contact rows it set. On a flow that hits every kind of wall the decks have
(a plane with a NULL side, a plane pair, a region hit from outside, one hit
from inside, and one a ball can touch twice at once), every wall must give
the trajectory, the contact rows and the wall forces that fix wall/gran and
wall/gran/region give, serial and on 2 ranks; so must the study-001 scenes.
"""

import numpy as np
import pytest

from postprocess.io.dump import iter_frames, read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/wall_reach/wall_reach_flow.in"
BAD = "tests/plugins/granular_hooke/wall_gran_hooke_bad_input.in"
WALLS = ("base", "ends", "sides", "obstacle", "roof", "twins")


def flow(out, walls, nprocs, reach):
    run_deck(FLOW, out, {"walls": walls, "reach": reach, "steps": 12000}, nprocs)
    return read_last(out / "final.dump").columns, (out / "forces.txt").read_text()


@pytest.mark.parametrize("nprocs,reach", [(1, 1), (2, 1), (1, 0)])
def test_walls_give_stock_walls_numbers_bit_for_bit(out, nprocs, reach):
    ours, our_forces = flow(out / "hooke", "hooke", nprocs, reach)
    stock, stock_forces = flow(out / "stock", "stock", nprocs, reach)
    assert ours.keys() == stock.keys()
    for column in ours:
        np.testing.assert_array_equal(ours[column], stock[column], err_msg=column)
    assert our_forces == stock_forces
    # the match means something only if every wall was hit
    sums = np.loadtxt(out / "hooke" / "forces.txt")[:, 1:]
    for wall, name in enumerate(WALLS):
        assert np.abs(sums[:, 3 * wall:3 * wall + 3]).max() > 0, f"wall {name} never hit"
    assert any(ours[f"f_{name}[1]"].any() for name in WALLS), "no contact row set at the end"


def test_restart_files_keep_the_histories_as_the_stock_walls_keep_theirs(out):
    final = {}
    for walls, base_id in (("hooke", "base"), ("stock", "base"), ("hooke", "fresh_base")):
        run = out / f"{walls}_{base_id}"
        run_deck(FLOW, run, {"walls": walls, "reach": 0, "steps": 15000,
                             "restart_out": str(run / "mid.restart")})
        run_deck("tests/plugins/wall_reach/wall_flow_continue.in", run,
                 {"walls": walls, "steps": 3000, "base_id": base_id, "restart_in": str(run / "mid.restart")})
        final[walls, base_id] = read_last(run / "final.dump").columns
    for column in ("x", "y", "z", "omegax", "f_ends[2]"):
        np.testing.assert_array_equal(final["hooke", "base"][column], final["stock", "base"][column])
    # the base's springs matter here: a base that lost them moves the balls
    moved = np.abs(final["hooke", "fresh_base"]["x"] - final["hooke", "base"]["x"]).max()
    assert moved > 1e-4


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_retarder_reads_the_walls_lists_to_the_same_sums(out, nprocs):
    # the flow's ball-wall set reads the speeds, so the lists carry them too
    runs = {}
    for base in ("wall/gran", "wall/gran/hooke"):
        run = out / base.replace("/", "_")
        proc = run_deck("tests/plugins/rotation_retard/retard_flow.in", run,
                        {"base": base, "settle": 3000, "steps": 500}, nprocs)
        runs[base] = read_last(run / "final.dump").columns
        listed = "wall contacts from the wall fixes' lists" in proc.output
        assert listed == (base == "wall/gran/hooke")
    for column in runs["wall/gran"]:
        np.testing.assert_array_equal(runs["wall/gran/hooke"][column], runs["wall/gran"][column],
                                      err_msg=column)
    assert runs["wall/gran"]["f_retard[2]"].max() > 0    # some ball touches the base


@pytest.mark.parametrize("deck,variables,contact", [
    ("tests/plugins/regions/block_rotated_probe.in", {"side": "out"}, "f_block[1]"),
    ("tests/plugins/regions/block_rotated_probe.in", {"side": "in"}, "f_block[1]"),
    ("tests/plugins/regions/block_row_probe.in", {}, "f_row[1]"),
])
def test_the_plugin_regions_walls_skip_match_to_the_same_bits(out, deck, variables, contact):
    """block/rotated's surfaces answer for match() (common/region_contacts.h): wall/gran/hooke calls
    them alone, stock wall/gran/region calls match() first; the paths must not differ by a bit."""
    frames = {}
    for wall_fix in ("wall/gran/hooke", "wall/gran/region"):
        label = wall_fix.replace("/", "_")
        run_deck(deck, out / label, {**variables, "wall_fix": wall_fix})
        frames[wall_fix] = (out / label / "dump.probe").read_bytes()
    assert frames["wall/gran/hooke"] == frames["wall/gran/region"]
    touches = sum(float(f[contact].sum()) for f in iter_frames(out / "wall_gran_hooke" / "dump.probe"))
    assert touches > 1000, "the balls must touch the block for the comparison to mean anything"


@pytest.mark.parametrize("scene", ["channel", "chute", "psm"])
def test_study_001_scenes_keep_their_numbers_bit_for_bit(scene_outputs, scene):
    ours, stock = (scene_outputs(scene, walls, {"wall_fix": walls}) for walls in ("hooke", "stock"))
    assert len(ours["dump.flow"]) > 1000
    assert ours == stock


MODEL = "granular hooke 1e5 0.5 damping coeff_restitution tangential linear_history 2.8e4 1.0 0.5"
CASES = [
    ("granular hertz 1e5 0.5", {},
     "Fix wall/gran/hooke: expects granular hooke kn e damping coeff_restitution|mass_velocity "
     "tangential linear_history kt xt mu, then xplane|yplane|zplane lo hi or region ID"),
    ("hooke 1e5 0.5 1 2 3 4", {}, "Fix wall/gran/hooke: expects granular hooke kn e"),
    ("granular hooke 1e5 0.5 tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL", {},
     "Fix wall/gran/hooke: damping coeff_restitution or damping mass_velocity is required"),
    ("granular hooke 1e5 0.5 damping tsuji tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL", {},
     "Fix wall/gran/hooke: damping must be coeff_restitution or mass_velocity, got 'tsuji'"),
    ("granular hooke 1e5 1.5 damping coeff_restitution tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL",
     {}, "Fix wall/gran/hooke: the coefficient of restitution must be in (0, 1], got 1.5"),
    ("granular hooke stiff 0.5 damping coeff_restitution tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL",
     {}, "Fix wall/gran/hooke: hooke kn expects a number, got 'stiff'"),
    (f"{MODEL}", {}, "Fix wall/gran/hooke: the wall is missing: xplane|yplane|zplane lo hi or region ID"),
    (f"{MODEL} zcylinder 0.4", {},
     "Fix wall/gran/hooke: the wall must be xplane, yplane, zplane or region, got 'zcylinder'"),
    (f"{MODEL} zplane 0", {}, "Fix wall/gran/hooke: zplane needs lo and hi (a number or NULL)"),
    (f"{MODEL} zplane NULL NULL", {}, "Fix wall/gran/hooke: zplane NULL NULL is no wall"),
    (f"{MODEL} xplane 0.6 0.4", {}, "Fix wall/gran/hooke: xplane lo must be below hi, got 0.6 0.4"),
    (f"{MODEL} yplane low NULL", {}, "Fix wall/gran/hooke: yplane lo expects a number, got 'low'"),
    (f"{MODEL} region", {}, "Fix wall/gran/hooke: region needs a region ID"),
    (f"{MODEL} region nowhere", {}, "Fix wall/gran/hooke: region nowhere does not exist"),
    (f"{MODEL} region R", {"moving": 1},
     "Fix wall/gran/hooke: region R moves; this fix takes fixed walls (use fix wall/gran/region)"),
    (f"{MODEL} zplane 0 NULL wiggle z 0.1 1", {},
     "Fix wall/gran/hooke: keyword 'wiggle' is not supported (only contacts"),
    (f"{MODEL} zplane 0 NULL contacts contacts", {}, "Fix wall/gran/hooke: contacts given twice"),
    (f"{MODEL} zplane 0 NULL", {"style": "atomic"}, "Fix wall/gran/hooke requires atom style sphere"),
    (f"{MODEL} zplane 0 NULL", {"extra": "run_style respa 2 2"},
     "Fix wall/gran/hooke does not support run_style respa: use fix wall/gran"),
]


@pytest.mark.parametrize("args,variables,message", CASES, ids=[c[2][20:70] for c in CASES])
def test_bad_input_stops_with_its_message(args, variables, message, refused):
    code, output = refused(BAD, {"args": args, **variables})
    assert code == 1 and f"ERROR: {message}" in output


def test_the_scaffold_itself_runs_with_good_arguments(out):
    run_deck(BAD, out, {"args": f"{MODEL} zplane 0 NULL contacts"})
    run_deck(BAD, out, {"args": f"{MODEL} region R contacts"})
