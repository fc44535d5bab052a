"""fix wall/gran/opt, wall/gran/region/opt: stock fix wall/gran's planes and wall/gran/region's regions, to the bit.

The styles compute the walls of the one contact model the decks use (hooke,
coeff_restitution damping, linear_history) inlined, and clear only the
contact rows they set. `suffix opt` builds them for the stock names, as
LAMMPS's OPT package does (its unit tests rerun the stock inputs with the
suffix; these rerun the same decks with -var accel opt and off). On a flow that hits every kind of wall the decks have
(a plane with a NULL side, a plane pair, a region hit from outside, one hit
from inside, and one a ball can touch twice at once), every wall must give
the trajectory, the contact rows and the wall forces that fix wall/gran and
wall/gran/region give, serial and on 2 ranks; so must the study-001 scenes.
"""

import re

import numpy as np
import pytest

from postprocess.io.dump import iter_frames, read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/wall_reach/wall_reach_flow.in"
BAD = "tests/plugins/opt/fix_wall_gran_opt_bad_input.in"
WALLS = ("base", "ends", "sides", "obstacle", "roof", "twins")


def flow(out, accel, nprocs, reach):
    run_deck(FLOW, out, {"accel": accel, "reach": reach, "steps": 12000}, nprocs)
    return read_last(out / "final.dump").columns, (out / "forces.txt").read_text()


@pytest.mark.parametrize("nprocs,reach", [(1, 1), (2, 1), (1, 0)])
def test_walls_give_stock_walls_numbers_bit_for_bit(out, nprocs, reach):
    ours, our_forces = flow(out / "opt", "opt", nprocs, reach)
    stock, stock_forces = flow(out / "off", "off", nprocs, reach)
    assert ours.keys() == stock.keys()
    for column in ours:
        np.testing.assert_array_equal(ours[column], stock[column], err_msg=column)
    assert our_forces == stock_forces
    # the match means something only if every wall was hit
    sums = np.loadtxt(out / "opt" / "forces.txt")[:, 1:]
    for wall, name in enumerate(WALLS):
        assert np.abs(sums[:, 3 * wall:3 * wall + 3]).max() > 0, f"wall {name} never hit"
    assert any(ours[f"f_{name}[1]"].any() for name in WALLS), "no contact row set at the end"


def test_restart_files_keep_the_histories_as_the_stock_walls_keep_theirs(out):
    final = {}
    for accel, base_id in (("opt", "base"), ("off", "base"), ("opt", "fresh_base")):
        run = out / f"{accel}_{base_id}"
        run_deck(FLOW, run, {"accel": accel, "reach": 0, "steps": 15000,
                             "restart_out": str(run / "mid.restart")})
        run_deck("tests/plugins/wall_reach/wall_flow_continue.in", run,
                 {"accel": accel, "steps": 3000, "base_id": base_id, "restart_in": str(run / "mid.restart")})
        final[accel, base_id] = read_last(run / "final.dump").columns
    for column in ("x", "y", "z", "omegax", "f_ends[2]"):
        np.testing.assert_array_equal(final["opt", "base"][column], final["off", "base"][column])
    # the base's springs matter here: a base that lost them moves the balls
    moved = np.abs(final["opt", "fresh_base"]["x"] - final["opt", "base"]["x"]).max()
    assert moved > 1e-4


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_retarder_reads_the_walls_lists_to_the_same_sums(out, nprocs):
    # the flow's ball-wall set reads the speeds, so the lists carry them too
    runs = {}
    for base in ("wall/gran", "wall/gran/opt"):
        run = out / base.replace("/", "_")
        proc = run_deck("tests/plugins/rotation_retard/retard_flow.in", run,
                        {"base": base, "settle": 3000, "steps": 500}, nprocs)
        runs[base] = read_last(run / "final.dump").columns
        listed = "wall contacts from the wall fixes' lists" in proc.output
        assert listed == (base == "wall/gran/opt")
    for column in runs["wall/gran"]:
        np.testing.assert_array_equal(runs["wall/gran/opt"][column], runs["wall/gran"][column],
                                      err_msg=column)
    assert runs["wall/gran"]["f_retard[2]"].max() > 0    # some ball touches the base


@pytest.mark.parametrize("deck,variables,contact", [
    ("tests/plugins/regions/block_rotated_probe.in", {"side": "out"}, "f_block[1]"),
    ("tests/plugins/regions/block_rotated_probe.in", {"side": "in"}, "f_block[1]"),
    ("tests/plugins/regions/block_row_probe.in", {}, "f_row[1]"),
])
def test_the_plugin_regions_walls_skip_match_to_the_same_bits(out, deck, variables, contact):
    """block/rotated's surfaces answer for match() (common/region_contacts.h): wall/gran/region/opt
    calls them alone, stock wall/gran/region calls match() first; the paths must not differ by a bit."""
    frames = {}
    for accel in ("opt", "off"):
        run = run_deck(deck, out / accel, {**variables, "accel": accel})
        built = "wall/gran/region/opt" if accel == "opt" else "wall/gran/region"
        assert re.search(rf"style = {re.escape(built)}, ", run.output)
        frames[accel] = (out / accel / "dump.probe").read_bytes()
    assert frames["opt"] == frames["off"]
    touches = sum(float(f[contact].sum()) for f in iter_frames(out / "opt" / "dump.probe"))
    assert touches > 1000, "the balls must touch the block for the comparison to mean anything"


@pytest.mark.parametrize("scene", ["channel", "chute", "psm"])
def test_study_001_scenes_keep_their_numbers_bit_for_bit(scene_outputs, scene):
    ours, stock = (scene_outputs(scene, accel, {"accel": accel}) for accel in ("opt", "off"))
    assert len(ours["dump.flow"]) > 1000
    assert ours == stock


MODEL = "granular hooke 1e5 0.5 damping coeff_restitution tangential linear_history 2.8e4 1.0 0.5"
PLANE, REGION = "wall/gran/opt", "wall/gran/region/opt"
ACCEL_OFF = "`suffix off` before the fix, or -var accel off"
CASES = [
    (PLANE, "granular hertz 1e5 0.5", {},
     "Fix wall/gran/opt: expects granular hooke kn e damping coeff_restitution|mass_velocity "
     "tangential linear_history kt xt mu, then xplane|yplane|zplane lo hi [contacts]; other models: "
     "(stock fix wall/gran has it: " + ACCEL_OFF + ")"),
    (REGION, "granular hertz 1e5 0.5", {},
     "Fix wall/gran/region/opt: expects granular hooke kn e damping coeff_restitution|mass_velocity "
     "tangential linear_history kt xt mu, then region ID [contacts]"),
    (PLANE, "hooke 1e5 0.5 1 2 3 4", {}, "Fix wall/gran/opt: expects granular hooke kn e"),
    (PLANE, "granular hooke 1e5 0.5 tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL", {},
     "Fix wall/gran/opt: damping coeff_restitution or damping mass_velocity is required"),
    (PLANE, "granular hooke 1e5 0.5 damping tsuji tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL", {},
     "Fix wall/gran/opt: damping must be coeff_restitution or mass_velocity, got 'tsuji'"),
    (PLANE, "granular hooke 1e5 1.5 damping coeff_restitution tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL",
     {}, "Fix wall/gran/opt: the coefficient of restitution must be in (0, 1], got 1.5"),
    (PLANE, "granular hooke stiff 0.5 damping coeff_restitution tangential linear_history 2.8e4 1.0 0.5 zplane 0 NULL",
     {}, "Fix wall/gran/opt: hooke kn expects a number, got 'stiff'"),
    (PLANE, f"{MODEL}", {}, "Fix wall/gran/opt: the wall is missing: xplane|yplane|zplane lo hi"),
    (REGION, f"{MODEL}", {}, "Fix wall/gran/region/opt: the wall is missing: region ID"),
    (PLANE, f"{MODEL} zcylinder 0.4", {},
     "Fix wall/gran/opt: the wall must be xplane, yplane or zplane, got 'zcylinder' (stock fix wall/gran "
     "has it: " + ACCEL_OFF + ")"),
    (PLANE, f"{MODEL} region R", {},
     "Fix wall/gran/opt: the wall must be xplane, yplane or zplane, got 'region' (a region wall is "
     "fix wall/gran/region's)"),
    (REGION, f"{MODEL} zplane 0 NULL", {}, "Fix wall/gran/region/opt: the wall must be region ID, got 'zplane'"),
    (PLANE, f"{MODEL} zplane 0", {}, "Fix wall/gran/opt: zplane needs lo and hi (a number or NULL)"),
    (PLANE, f"{MODEL} zplane NULL NULL", {}, "Fix wall/gran/opt: zplane NULL NULL is no wall"),
    (PLANE, f"{MODEL} xplane 0.6 0.4", {}, "Fix wall/gran/opt: xplane lo must be below hi, got 0.6 0.4"),
    (PLANE, f"{MODEL} yplane low NULL", {}, "Fix wall/gran/opt: yplane lo expects a number, got 'low'"),
    (REGION, f"{MODEL} region", {}, "Fix wall/gran/region/opt: region needs a region ID"),
    (REGION, f"{MODEL} region nowhere", {}, "Fix wall/gran/region/opt: region nowhere does not exist"),
    (REGION, f"{MODEL} region R", {"moving": 1},
     "Fix wall/gran/region/opt: region R moves; this fix takes fixed walls (stock fix wall/gran/region "
     "moves with it: " + ACCEL_OFF + ")"),
    (PLANE, f"{MODEL} zplane 0 NULL wiggle z 0.1 1", {},
     "Fix wall/gran/opt: keyword 'wiggle' is not supported (only contacts; wiggle, shear and temperature: "
     "(stock fix wall/gran has it: " + ACCEL_OFF + "))"),
    (PLANE, f"{MODEL} zplane 0 NULL contacts contacts", {}, "Fix wall/gran/opt: contacts given twice"),
    (PLANE, f"{MODEL} zplane 0 NULL", {"style": "atomic"}, "Fix wall/gran/opt requires atom style sphere"),
    (PLANE, f"{MODEL} zplane 0 NULL", {"extra": "run_style respa 2 2"},
     "Fix wall/gran/opt does not support run_style respa: use the stock style (`suffix off` or -var accel off)"),
    # the stock names under `suffix opt` are the twins, which refuse what they lack
    ("wall/gran", f"{MODEL} zcylinder 0.4", {"suffix": "opt"},
     "Fix wall/gran/opt: the wall must be xplane, yplane or zplane, got 'zcylinder'"),
    ("wall/gran/region", f"{MODEL} region R", {"suffix": "opt", "moving": 1},
     "Fix wall/gran/region/opt: region R moves"),
]


@pytest.mark.parametrize("fix_style,args,variables,message", CASES, ids=[c[3][20:70] for c in CASES])
def test_bad_input_stops_with_its_message(fix_style, args, variables, message, refused):
    code, output = refused(BAD, {"fix_style": fix_style, "args": args, **variables})
    assert code == 1 and f"ERROR: {message}" in output


@pytest.mark.parametrize("fix_style,suffix,built", [
    ("wall/gran", "opt", "wall/gran/opt"), ("wall/gran/region", "opt", "wall/gran/region/opt"),
    ("wall/gran", "off", "wall/gran"), ("wall/gran/region", "off", "wall/gran/region"),
    ("wall/gran/opt", "off", "wall/gran/opt"), ("wall/gran/region/opt", "off", "wall/gran/region/opt")])
def test_the_scaffold_runs_with_good_arguments_and_builds_the_named_or_suffixed_style(out, fix_style, suffix,
                                                                                      built):
    wall = "region R" if "region" in fix_style else "zplane 0 NULL"
    run = run_deck(BAD, out, {"fix_style": fix_style, "suffix": suffix, "args": f"{MODEL} {wall} contacts"})
    assert re.search(rf"wall, +style = {re.escape(built)}, ", run.output), run.output[-2000:]
