"""pair_style granular/opt: pair granular's hooke + linear_history contact, inlined.

The claim of the style is that it *is* pair granular for its subset, to the
last bit: the same deck run with either pair style must give identical
trajectories (positions, velocities, spins and the retarder's per-atom
output after thousands of steps of a sliding, damped flow), serial and on 2
ranks, through a restart, and for both damping models of the subset. As
LAMMPS's OPT styles, it is chosen for the stock name by `suffix opt`, and
refuses with an ERROR every stock option it does not implement.
"""

import numpy as np
import pytest

from postprocess.io.dump import read_last
from workflows.engines.deck_runner import run_deck

FLOW = "tests/plugins/rotation_retard/retard_flow.in"
BAD = "tests/plugins/opt/pair_granular_opt_bad_input.in"


def final(out):
    return read_last(out / "final.dump").columns


def assert_identical(a, b):
    assert a.keys() == b.keys()
    for column in a:
        np.testing.assert_array_equal(a[column], b[column], err_msg=column)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_flow_trajectory_equals_pair_granulars_bit_for_bit(tmp_path, nprocs):
    runs = {}
    for pair in ("granular", "granular_opt"):
        out = tmp_path / pair
        run = run_deck(FLOW, out, {"settle": 3000, "steps": 100, "pair": pair}, nprocs)
        runs[pair] = final(out)
    flow = runs["granular"]
    # a damped, frictional flow in contact with itself and its base
    assert flow["f_retard[1]"].sum() > 100 and flow["f_retard[2]"].sum() > 10
    assert "pair contacts from pair style granular/opt's contact list" in run.output
    assert_identical(runs["granular_opt"], flow)


def test_restart_continues_an_unbroken_run(tmp_path):
    # phase first writes a restart (the coefficients, and the springs in the
    # history fix); phase second reads it with no pair command and goes on.
    # Model elastic_history: nothing depends on velocity, so the restart must
    # reproduce the unbroken run to round-off (as the retarder's own test).
    # (Stock pair granular cannot be the peer here: after read_restart its
    # ghost cutoff is 0 in LAMMPS 22 Jul 2025, and this periodic flow then
    # loses its contacts across the boundary.)
    flow = {"model": "elastic_history", "pair": "granular_opt", "settle": 300, "steps": 100}
    run_deck(FLOW, tmp_path / "full", {**flow, "phase": "full"})
    run_deck(FLOW, tmp_path / "first", {**flow, "phase": "first"})
    log = run_deck(FLOW, tmp_path / "second", {**flow, "phase": "second",
                   "restart_file": tmp_path / "first" / "state.restart"}).output
    assert "restoring pair style granular/opt from restart" in log
    assert "fix style: NEIGH_HISTORY, fix ID: NEIGH_HISTORY_GRANULAR_OPT" in log
    unbroken, resumed = final(tmp_path / "full"), final(tmp_path / "second")
    np.testing.assert_array_equal(resumed["f_retard[5]"], unbroken["f_retard[5]"])
    for c in ("x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz"):
        np.testing.assert_allclose(resumed[c], unbroken[c], rtol=1e-12,
                                   atol=1e-12 * np.abs(unbroken[c]).max())


@pytest.mark.parametrize("damping_model", ["coeff_restitution", "mass_velocity"])
def test_chute_scene_forces_equal_the_stock_styles(tmp_path, damping_model):
    texts = {}
    for accel in ("off", "opt"):
        out = tmp_path / accel
        run = run_deck("decks/chute.in", out, {"preset": "tiny", "dam": 1, "damping_model": damping_model,
                                               "accel": accel})
        texts[accel] = (out / "forces.txt").read_text(), (out / "dump.deposit").read_text()
        assert ("pair granular/opt, perpetual" in run.output) == (accel == "opt")
    forces = np.loadtxt(tmp_path / "off" / "forces.txt")
    assert np.abs(forces[:, 2:5]).max() > 0.01, "the dam must be hit"
    assert texts["opt"] == texts["off"]


COEFF = "hooke 1e5 0.5 damping coeff_restitution tangential linear_history 1e5 0 0.5"
CASES = [
    ({"settings": "1.0"},
     "Pair granular/opt takes no settings: the model is given by pair_coeff"),
    ({"coeff": "hertz 1e5 0.5 damping coeff_restitution tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: pair_coeff expects I J hooke kn e damping coeff_restitution|"
     "mass_velocity tangential linear_history kt xt mu"),
    ({"coeff": "hooke 1e5 0.5 tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: damping coeff_restitution or damping mass_velocity is required "
     "(pair granular's default, viscoelastic, is not supported)"),
    ({"coeff": "hooke 1e5 0.5 damping tsuji tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: damping must be coeff_restitution or mass_velocity, got 'tsuji' (the "
     "stock style has the others: `suffix off` or -var accel off)"),
    ({"coeff": "hooke 1e5 0.5 damping coeff_restitution"},
     "Pair granular/opt: tangential linear_history kt xt mu is required"),
    ({"coeff": "hooke 1e5 0.5 damping coeff_restitution tangential mindlin NULL 0 0.5"},
     "Pair granular/opt: tangential must be linear_history kt xt mu (the stock style has the "
     "others: `suffix off` or -var accel off)"),
    ({"coeff": f"{COEFF} rolling sds 1e3 0 0.1"},
     "Pair granular/opt: keyword 'rolling' is not supported (only damping and tangential; the "
     "stock style has rolling, twisting, heat, cutoffs and limit_damping: `suffix off` or -var accel off)"),
    ({"coeff": f"{COEFF} damping mass_velocity"}, "Pair granular/opt: damping given twice"),
    ({"coeff": "hooke 1e5 1.5 damping coeff_restitution tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: the coefficient of restitution must be in (0, 1], got 1.5"),
    ({"coeff": "hooke 1e5 -2 damping mass_velocity tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: hooke damping coefficient must be >= 0, got -2"),
    ({"coeff": "hooke -1 0.5 damping coeff_restitution tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: hooke kn must be >= 0, got -1"),
    ({"coeff": "hooke 1e5 0.5 damping coeff_restitution tangential linear_history 0 0 0.5"},
     "Pair granular/opt: linear_history kt must be > 0"),
    ({"coeff": "hooke 1e5 0.5 damping coeff_restitution tangential linear_history 1e5 0 -0.5"},
     "Pair granular/opt: linear_history xt and mu must be >= 0"),
    ({"coeff": "hooke stiff 0.5 damping coeff_restitution tangential linear_history 1e5 0 0.5"},
     "Pair granular/opt: hooke kn expects a number, got 'stiff'"),
    ({"style": "hybrid granular/opt", "prefix": "granular/opt"},
     "Pair granular/opt cannot be a pair_style hybrid sub-style: use the stock style (`suffix off` "
     "before pair_style, or -var accel off)"),
    ({"types": 2},
     "Pair granular/opt: no coefficients for types 1 2 (this style does not mix; give "
     "pair_coeff for every pair of types)"),
    ({"extra": "fix drop all deposit 1 1 100 12345 region box"},
     "Pair granular/opt does not support fix deposit (rigid-body masses and particles inserted "
     "during a run): use the stock style (`suffix off` before pair_style, or -var accel off)"),
    # the stock name under `suffix opt` is the twin, and the twin refuses what it lacks
    ({"suffix": "opt", "style": "granular", "coeff": f"{COEFF} rolling sds 1e3 0 0.1"},
     "Pair granular/opt: keyword 'rolling' is not supported"),
]


@pytest.mark.parametrize("variables,message", CASES, ids=[c[1][20:60] for c in CASES])
def test_bad_input_stops_with_its_message(refused, variables, message):
    code, output = refused(BAD, variables)
    assert code == 1 and f"ERROR: {message}" in output


def test_good_input_runs(out):
    run = run_deck(BAD, out)
    assert "pair granular/opt, perpetual" in run.output


@pytest.mark.parametrize("suffix,built", [("opt", "granular/opt"), ("off", "granular")])
def test_suffix_opt_builds_the_twin_for_the_stock_name(out, suffix, built):
    run = run_deck(BAD, out, {"suffix": suffix, "style": "granular"})
    assert f"pair {built}, perpetual" in run.output
