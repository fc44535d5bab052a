"""compute wall/gran/force (lammps_plugins/helpers/wall_force) against stock LAMMPS's compute reduce sum.

Balls settle on a wall/gran floor between wall/gran/region sides
(tests/plugins/wall_force/wall_force_probe.in); every 200th step the plugin's force on
each wall, and stock ``compute reduce sum`` of the wall's contact forces with
its sign turned, are written side by side at full precision. They must be
equal to the last bit, serial and on two ranks, for the whole group and for
a subgroup; every bad argument stops LAMMPS with a message naming it.
"""

import numpy as np
import pytest

from workflows.engines.deck_runner import DeckError, run_deck

# forces.txt columns after the step: plugin floor xyz, sides xyz | stock floor xyz, sides xyz |
# plugin on `half` sides xyz | stock on `half` sides xyz
PLUGIN, STOCK = slice(0, 6), slice(6, 12)
PLUGIN_HALF, STOCK_HALF = slice(12, 15), slice(15, 18)


def forces(out):
    return np.loadtxt(out / "forces.txt", comments="#")[:, 1:]


# accel opt: the /opt walls' lists of their atoms in contact are summed
@pytest.mark.parametrize("nprocs,accel", [(1, "off"), (2, "off"), (1, "opt"), (2, "opt")])
def test_the_plugin_sums_the_walls_as_stock_compute_reduce_does(tmp_path, nprocs, accel):
    run_deck("tests/plugins/wall_force/wall_force_probe.in", tmp_path, {"accel": accel}, nprocs=nprocs)
    table = forces(tmp_path)
    assert table.shape == (101, 18)    # steps 0, 200, ..., 20000
    # the balls load both walls (the sides through the tilted gravity) for most of the run
    assert np.count_nonzero(table[:, 2]) > 80 and np.count_nonzero(table[:, 3]) > 50
    assert np.array_equal(table[:, PLUGIN], table[:, STOCK])
    assert np.array_equal(table[:, PLUGIN_HALF], table[:, STOCK_HALF])
    assert not np.array_equal(table[:, PLUGIN_HALF], table[:, 3:6])    # the group is honoured


BAD = [
    ("compute bad all wall/gran/force",
     "Compute wall/gran/force needs at least one wall fix: compute ID group wall/gran/force fix-ID [fix-ID ...]"),
    ("compute bad all wall/gran/force floor floor", "Compute wall/gran/force: fix floor is listed twice"),
    ("compute bad all wall/gran/force nowall", "Compute wall/gran/force: no fix with ID nowall"),
    ("compute bad all wall/gran/force integrate",
     "Compute wall/gran/force: fix integrate is nve/sphere, not wall/gran or wall/gran/region (or their /opt)"),
    ("compute bad all wall/gran/force bare",
     "Compute wall/gran/force: fix bare stores no contacts (give it the keyword contacts)"),
]


@pytest.mark.parametrize("command, message", BAD, ids=[m.split(": ")[-1][:30] for _, m in BAD])
def test_bad_arguments_stop_with_a_message_naming_them(tmp_path, command, message):
    deck = tmp_path / "in.bad"
    deck.write_text(
        "units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\nregion box block -1 1 -1 1 -1 1\ncreate_box 1 box\n"
        "pair_style granular\npair_coeff * * hooke 1e3 0.3 tangential linear_history 1e3 0.5 0.5\n"
        "create_atoms 1 single 0 0 0.5\nfix integrate all nve/sphere\n"
        "fix floor all wall/gran granular hooke 1e3 0.3 tangential linear_history 1e3 0.5 0.5 zplane -1 NULL contacts\n"
        "fix bare all wall/gran granular hooke 1e3 0.3 tangential linear_history 1e3 0.5 0.5 zplane -1 NULL\n"
        f"{command}\nthermo_style custom step c_bad[1]\nrun 0\n")
    with pytest.raises(DeckError) as error:
        run_deck(str(deck), tmp_path / "out", {})
    assert f"ERROR: {message}" in error.value.output
