"""region chute/bed and region block/rotated (lammps_plugins/geometry/regions) against stock LAMMPS.

* block/rotated is the static form of ``region block ... rotate``: frictional
  balls on a tilted block (side out) and in one (side in), through
  wall/gran/region with history, follow the same paths as with stock
  LAMMPS's dynamic region, to round-off (tests/plugins/regions/block_rotated_probe.in);
* its ``repeat`` (a row of blocks, as decks/psm.in's matrix rows) gives the
  same paths as stock LAMMPS's intersect of the blocks' exteriors
  (tests/plugins/regions/block_row_probe.in);
* chute/bed is the same surface as the chute's stock three-piece union:
  frictionless balls (no history, which the union restarts on each piece)
  slide over it on the same paths (tests/plugins/regions/chute_bed_probe.in);
* every bad argument stops LAMMPS with a message naming it.
"""

import numpy as np
import pytest

from postprocess.io.dump import iter_frames
from workflows.engines.deck_runner import run_deck


def runs_of(tmp_path, deck, variable, styles, variables=None):
    """dump.probe's frames of one deck run per style of `variable`, in the order given."""
    runs = []
    for style in styles:
        out = tmp_path / style
        run_deck(deck, out, {**(variables or {}), variable: style})
        runs.append(list(iter_frames(out / "dump.probe")))
    return runs


def assert_same_paths(a_frames, b_frames, contact_column, columns, tolerance):
    for a, b in zip(a_frames, b_frames):
        assert np.array_equal(a[contact_column], b[contact_column]), a.timestep
        for column in columns:
            assert np.max(np.abs(a[column] - b[column])) < tolerance, (a.timestep, column)


@pytest.mark.parametrize("side", ["out", "in"])
def test_block_rotated_follows_stock_block_with_rotate(tmp_path, side):
    static, dynamic = runs_of(tmp_path, "tests/plugins/regions/block_rotated_probe.in", "block_style",
                              ("static", "dynamic"), {"side": side})
    assert len(static) == len(dynamic) == 201
    touching = sum(float(f["f_block[1]"].sum()) for f in static)
    assert touching > 1000, "the balls must touch the block for the comparison to mean anything"
    # round-off grows along 20,000 frictional steps; 1e-8 m is 1e-6 of a ball
    assert_same_paths(static, dynamic, "f_block[1]", ("x", "y", "z"), 1e-8)


def test_block_rotated_repeat_follows_the_stock_intersect_of_its_copies(tmp_path):
    row, stock = runs_of(tmp_path, "tests/plugins/regions/block_row_probe.in", "row_style", ("repeat", "intersect"))
    assert len(row) == len(stock) == 201
    # every block of the row is hit (balls rain across all three)
    hit_y = np.concatenate([f["y"][f["f_row[1]"] > 0] for f in row])
    assert hit_y.min() < -0.12 and hit_y.max() > 0.12 and np.any(np.abs(hit_y) < 0.05)
    assert_same_paths(row, stock, "f_row[1]", ("x", "y", "z"), 1e-8)


def test_chute_bed_is_the_stock_union_for_frictionless_balls(tmp_path):
    smooth, union = runs_of(tmp_path, "tests/plugins/regions/chute_bed_probe.in", "bed_style", ("smooth", "union"),
                            {"angle": 40, "s0": 1.2})
    assert len(smooth) == len(union) > 1000
    assert smooth[-1]["x"].min() > 1.6, "the balls must cross both tangent points (x 1.20, 1.54 m) onto the run-out"
    assert_same_paths(smooth, union, "f_bed[1]", ("x", "z", "vx", "vz"), 1e-9)


BAD = [
    ("chute/bed", "0 1 40 1.56", "region chute/bed: expected x0 z0 angle L1 LA, got 4 argument(s)"),
    ("chute/bed", "0 1 95 1.56 0.37", "region chute/bed: angle must be between 0 and 90 degrees, got 95"),
    ("chute/bed", "0 1 0 1.56 0.37", "region chute/bed: angle must be between 0 and 90 degrees, got 0"),
    ("chute/bed", "0 1 40 -1 0.37", "region chute/bed: L1 must be >= 0, got -1"),
    ("chute/bed", "0 1 40 1.56 0", "region chute/bed: LA must be > 0, got 0"),
    ("chute/bed", "0 1 40 1.56 0.37 open 1", "region chute/bed has no faces to open"),
    ("chute/bed", "0 1 40 1.56 0.37 sides in", "Unknown region command argument: sides"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1",
     "region block/rotated: expected xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz, got 12 argument(s)"),
    ("block/rotated", "0 1 2 1 0 1 30 0 0 0 0 1 0", "region block/rotated: ylo 2 is above yhi 1"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 0 0", "region block/rotated: the axis R must not be zero"),
    ("block/rotated", "0 1 0 1 0 1 thirty 0 0 0 0 1 0", "Expected floating point parameter instead of 'thirty'"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 open 2", "region block/rotated does not support open faces"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 repeat 0 0 2 0", "region block/rotated: repeat N must be >= 1, got 0"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 repeat 3 0 0 0", "region block/rotated: repeat shift must not be zero"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 repeat 3 0 0.5 0",
     "region block/rotated: repeat shift 0.5 must exceed the block's extent 1 along it"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 repeat 3 0 2", "region block/rotated: repeat needs N dx dy dz"),
    ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 repeat 2 0 2 0 repeat 2 0 2 0",
     "region block/rotated: repeat given twice"),
]


@pytest.mark.parametrize("style,args,message", BAD, ids=[f"{s}:{a}" for s, a, _ in BAD])
def test_bad_region_arguments_stop_with_a_message(refused, style, args, message):
    code, output = refused("tests/plugins/regions/region_bad_input.in", {"region_style": style, "region_args": args})
    assert code != 0
    assert message in output
    assert "region accepted" not in output


@pytest.mark.parametrize("style,args", [("chute/bed", "0 1 40 1.56 0.37 units box"),
                                        ("block/rotated", "0 1 0 1 0 1 30 0 0 0 0 1 0 side out units box")])
def test_good_region_arguments_are_accepted(out, style, args):
    run_deck("tests/plugins/regions/region_bad_input.in", out, {"region_style": style, "region_args": args})
