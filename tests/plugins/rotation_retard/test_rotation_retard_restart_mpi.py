"""fix rotation/retard: restart continuity and serial/2-rank agreement (tests/plugins/rotation_retard/retard_flow.in)."""

import numpy as np
import pytest

from dumpfile import read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/rotation_retard/retard_flow.in"
COLUMNS = ("x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz")


def final(out):
    return read_last(out / "final.dump")


def elastic_flow(out, phase, **variables):
    run_deck(FLOW, out, {"model": "elastic", "settle": 300, "steps": 100, "phase": phase,
                         **variables})
    return final(out)


def test_restart_continues_states_and_omega_exactly(out):
    unbroken = elastic_flow(out / "full", "full")
    before = elastic_flow(out / "first", "first")
    resumed = elastic_flow(out / "second", "second",
                           restart_file=out / "first" / "state.restart")
    # the window is not trivial: particles change state between the restart and the end
    changed = np.count_nonzero(before["f_retard[5]"] != unbroken["f_retard[5]"])
    assert changed > 10
    np.testing.assert_array_equal(resumed["f_retard[5]"], unbroken["f_retard[5]"])
    for c in COLUMNS:
        np.testing.assert_allclose(resumed[c], unbroken[c], rtol=1e-12, atol=1e-12 * np.abs(unbroken[c]).max())


def test_restart_under_a_new_fix_id_loses_the_states(out):
    # the same restart read by a fix with another ID starts every particle sliding:
    # proof that the match above comes from the restored per-atom state
    unbroken = elastic_flow(out / "full", "full")
    elastic_flow(out / "first", "first")
    fresh = elastic_flow(out / "second", "second", restart_file=out / "first" / "state.restart",
                         rid="other")
    assert not np.array_equal(fresh["f_other[5]"], unbroken["f_retard[5]"])
    assert np.abs(fresh["omegay"] - unbroken["omegay"]).max() > 1.0


def test_short_frictional_run_matches_on_two_ranks(out):
    runs = {}
    for nprocs in (1, 2):
        run_deck(FLOW, out / f"np{nprocs}", {"settle": 300, "steps": 100}, nprocs)
        runs[nprocs] = final(out / f"np{nprocs}")
    serial, parallel = runs[1], runs[2]
    assert serial["f_retard[1]"].sum() > 20, "the test flow must have contacts"
    assert 0 < serial["f_retard[5]"].sum() < len(serial["id"])
    np.testing.assert_array_equal(parallel["f_retard[5]"], serial["f_retard[5]"])
    np.testing.assert_array_equal(parallel["f_retard[1]"], serial["f_retard[1]"])
    for c in COLUMNS:
        np.testing.assert_allclose(parallel[c], serial[c], rtol=1e-10,
                                   atol=1e-10 * np.abs(serial[c]).max())


def test_long_flow_statistics_match_on_two_ranks(out):
    # after ~10^3 steps round-off differences between decompositions make the
    # trajectories diverge; the flow statistics must not
    stats = {}
    for nprocs in (1, 2):
        run_deck(FLOW, out / f"np{nprocs}",
                 {"stats": 1, "nx": 12, "ny": 12, "nz": 16, "theta": 25, "settle": 2000,
                  "steps": 5000, "seed": 1}, nprocs, timeout=900)
        stats[nprocs] = np.loadtxt(out / f"np{nprocs}" / "stats.txt")
    serial, parallel = stats[1], stats[2]
    rolling = serial[:, 1].mean(), parallel[:, 1].mean()
    mean_omega = serial[:, 3].mean(), parallel[:, 3].mean()
    print(f"rolling count serial {rolling[0]:.1f} 2 ranks {rolling[1]:.1f}; "
          f"mean |omega| serial {mean_omega[0]:.4f} 2 ranks {mean_omega[1]:.4f}")
    assert rolling[1] == pytest.approx(rolling[0], rel=0.02)
    assert mean_omega[1] == pytest.approx(mean_omega[0], rel=0.02)
