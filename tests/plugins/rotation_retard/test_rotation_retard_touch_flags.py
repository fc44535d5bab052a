"""fix rotation/retard: contacts read from the pair style's touch flags equal the pair-list sweep's.

pair_contacts touch counts the pairs the pair style itself found in contact on
the step's force call; sweep tests r_ij < r_i + r_j over the pair list again.
On the same flow (tests/plugins/rotation_retard/retard_flow.in, frictional, most particles in
contact after the settle) every per-atom output and every coordinate must be
the same to the last bit, serial and on 2 ranks, for both granular pair
styles that keep touch flags in the decks' families.
"""

import numpy as np
import pytest

from dumpfile import read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/rotation_retard/retard_flow.in"
STYLE = {"granular": "granular", "granular_opt": "granular/opt",
         "hooke_history": "gran/hooke/history"}


def flow(out, pair, pair_contacts, nprocs):
    run = run_deck(FLOW, out, {"settle": 3000, "steps": 100, "pair": pair,
                               "pair_contacts": pair_contacts}, nprocs)
    return run.output, read_last(out / "final.dump")


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("pair", sorted(STYLE))
def test_touch_flags_give_the_sweeps_contacts_bit_for_bit(out, pair, nprocs):
    log_touch, touch = flow(out / "touch", pair, "touch", nprocs)
    _, sweep = flow(out / "sweep", pair, "sweep", nprocs)
    assert f"pair contacts from pair style {STYLE[pair]}'s touch flags" in log_touch
    # a flow with contacts, wall contacts and both states, or the match means little
    assert touch["f_retard[1]"].sum() > 100
    assert touch["f_retard[2]"].sum() > 10
    assert 0 < touch["f_retard[5]"].sum() < len(touch["id"])
    assert touch.keys() == sweep.keys()
    for column in touch:
        np.testing.assert_array_equal(touch[column], sweep[column], err_msg=column)


def test_auto_reads_the_touch_flags_of_pair_granular(out):
    log, _ = flow(out, "granular", "auto", 1)
    assert "fix rotation/retard: pair contacts from pair style granular's touch flags" in log


def test_auto_sweeps_where_contacts_outlast_the_overlap(out):
    # pair granular with JKR cohesion keeps contacts beyond overlap: its flags
    # are not the overlap the fix counts, so auto sweeps and says why
    run = run_deck("tests/plugins/rotation_retard/retard_bad_input.in", out, {"pair": "jkr"})
    assert ("fix rotation/retard: pair contacts from a sweep of the pair list (pair style "
            "granular keeps contacts beyond overlap)") in run.output
