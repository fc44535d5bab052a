"""fix rotation/retard: contacts from pair granular/opt's contact list equal the pair-list sweep's.

pair_contacts list reads the pairs in contact that pair style granular/opt
wrote during the step's force call (common/pair_contact_list.h); sweep tests
r_ij < r_i + r_j over a copy of the pair list. The list is in the pair
loop's order, so the speed sums are added in the same order as by the sweep:
on the same flow (tests/plugins/rotation_retard/retard_flow.in, CS5-like sets, both states,
wall contacts) every per-atom output and every coordinate must be the same
to the last bit, serial and on 2 ranks.
"""

import numpy as np
import pytest

from dumpfile import read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/rotation_retard/retard_flow.in"


def flow(out, pair_contacts, nprocs, pair="granular_opt", newton="on"):
    run = run_deck(FLOW, out, {"settle": 3000, "steps": 100, "pair": pair,
                               "pair_contacts": pair_contacts, "newton": newton}, nprocs)
    return run.output, read_last(out / "final.dump")


# newton off: a pair across ranks is listed on both, and only its owned atom's
# count is kept on each (the list's second atoms are counted by the fix)
@pytest.mark.parametrize("nprocs,newton", [(1, "on"), (2, "on"), (2, "off")])
def test_contact_list_gives_the_sweeps_contacts_bit_for_bit(out, nprocs, newton):
    log_list, listed = flow(out / "list", "list", nprocs, newton=newton)
    _, sweep = flow(out / "sweep", "sweep", nprocs, newton=newton)
    assert "pair contacts from pair style granular/opt's contact list" in log_list
    # a flow with contacts, wall contacts and both states, or the match means little
    assert listed["f_retard[1]"].sum() > 100
    assert listed["f_retard[2]"].sum() > 10
    assert 0 < listed["f_retard[5]"].sum() < len(listed["id"])
    assert listed.keys() == sweep.keys()
    for column in listed:
        np.testing.assert_array_equal(listed[column], sweep[column], err_msg=column)


def test_auto_reads_the_contact_list_of_pair_granular_opt(out):
    log, _ = flow(out, "auto", 1)
    assert "fix rotation/retard: pair contacts from pair style granular/opt's contact list" in log

