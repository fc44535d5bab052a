"""fix wall/reach: wall fixes on its groups give what the same walls on group all give, to the bit.

The groups hold the atoms within their radius plus a margin (>= half the
skin) of each wall, rebuilt with the neighbour lists; an atom left out cannot
touch the wall before the next build, so leaving it out changes nothing. On
a flow that hits every kind of wall the fix knows (planes with and without a
NULL side, a region hit from outside, a region hit from inside), every wall
fix on its reach group must give the same trajectory and wall forces as on
group all, serial and on 2 ranks, with the stock walls and their /opt twins.
The study-001 decks always put their walls on reach groups.
"""

import numpy as np
import pytest

from postprocess.io.dump import read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/wall_reach/wall_reach_flow.in"
BAD = "tests/plugins/wall_reach/wall_reach_bad_input.in"
NATOMS = 360


def flow(out, reach, nprocs, accel):
    run_deck(FLOW, out, {"reach": reach, "accel": accel}, nprocs)
    return read_last(out / "final.dump").columns, (out / "forces.txt").read_text()


@pytest.mark.parametrize("nprocs,accel", [(1, "opt"), (2, "opt"), (1, "off")])
def test_walls_on_reach_groups_give_the_walls_on_all_bit_for_bit(out, nprocs, accel):
    reached, forces_reached = flow(out / "reach", 1, nprocs, accel)
    everyone, forces_everyone = flow(out / "all", 0, nprocs, accel)
    assert reached.keys() == everyone.keys()
    for column in reached:
        np.testing.assert_array_equal(reached[column], everyone[column], err_msg=column)
    assert forces_reached == forces_everyone
    # the match means something only if every wall was hit and every group
    # left atoms out
    sums = np.loadtxt(out / "reach" / "forces.txt")[:, 1:]
    for wall, name in enumerate(("base", "ends", "sides", "obstacle", "roof")):
        assert np.abs(sums[:, 3 * wall:3 * wall + 3]).max() > 0, f"wall {name} never hit"
    counts = np.loadtxt(out / "reach" / "counts.txt")[:, 1:]
    assert (counts.max(axis=0) > 0).all() and (counts.min(axis=0) < NATOMS).all()
    assert counts.sum(axis=1).max() < 0.8 * NATOMS * counts.shape[1]


BB = "near_base zplane 0 NULL"
CASES = [
    ("", {}, "Fix wall/reach needs at least one wall: fix ID group wall/reach [margin M|skin|inf] "
     "group1 xplane|yplane|zplane lo hi | region region-ID [group2 ...]"),
    ("margin", {}, "Fix wall/reach: margin needs a distance, 'skin' or 'inf'"),
    (f"margin -1 {BB}", {}, "Fix wall/reach: margin must be >= 0, got -1"),
    (f"margin wide {BB}", {}, "Fix wall/reach: margin expects a number or inf, got 'wide'"),
    (f"margin 0.0005 {BB}", {},
     "Fix wall/reach: margin 0.0005 is below half the neighbour skin (0.001)"),
    ("all zplane 0 NULL", {}, "Fix wall/reach: group 'all' cannot be a reach group"),
    (f"{BB} {BB}", {}, "Fix wall/reach: group near_base is given twice (one group per wall)"),
    ("near_base", {}, "Fix wall/reach: group near_base needs a wall: fix ID group wall/reach"),
    ("near_base cylinder 0 1", {},
     "Fix wall/reach: group near_base has wall 'cylinder', expected xplane, yplane, zplane or region"),
    ("near_base zplane 0", {}, "Fix wall/reach: zplane needs lo and hi"),
    ("near_base zplane 1 0.5", {}, "Fix wall/reach: zplane lo must be below hi"),
    ("near_base zplane NULL low", {}, "Fix wall/reach: zplane hi expects a number, got 'low'"),
    ("near_base region", {}, "Fix wall/reach: region needs a region ID"),
    ("near_base region nowhere", {}, "Fix wall/reach: region nowhere does not exist"),
    ("near_base region R", {"moving": 1},
     "Fix wall/reach: region R moves or changes shape; only fixed walls can be prefiltered"),
    (BB, {"every": 2},
     "Fix wall/reach requires neigh_modify every 1 delay 0 check yes (the groups hold only while "
     "no atom has moved more than half the skin since the last build)"),
    (BB, {"check": "no"}, "Fix wall/reach requires neigh_modify every 1 delay 0 check yes"),
    (BB, {"style": "atomic"}, "Fix wall/reach requires per-atom radius (atom_style sphere)"),
]


@pytest.mark.parametrize("args,variables,message", CASES, ids=[c[2][15:60] for c in CASES])
def test_bad_input_stops_with_its_message(args, variables, message, refused):
    code, output = refused(BAD, {"args": args, **variables})
    assert code == 1 and f"ERROR: {message}" in output


def test_a_moving_region_is_accepted_with_margin_inf(out):
    # margin inf reads no geometry (every atom in every group): any region will do
    run_deck(BAD, out, {"args": "margin inf near_base region R", "moving": 1})


def test_the_scaffold_itself_runs_with_good_arguments(out):
    run_deck(BAD, out, {"args": f"margin skin {BB} near_obstacle region R"})
