"""fix rotation/retard: sliding/rolling hysteresis and the bb/bw parameter-set rule."""

import numpy as np

from dumpfile import read_frames
from workflows.engines.deck_runner import run_deck


def trace(path, *columns):
    frames = read_frames(path)
    return {c: np.array([f[c][0] for _, f in frames]) for c in columns}


def test_dragged_particle_switches_state_at_vstart_and_vstop(out):
    vstart, vstop = 0.2, 0.05
    run_deck("tests/plugins/rotation_retard/retard_drag.in", out, {"vstart": vstart, "vstop": vstop})
    t = trace(out / "trace.dump", "vx", "vy", "vz", "omegax", "omegay", "omegaz",
              "f_retard[2]", "f_retard[5]")
    speed = np.sqrt(t["vx"] ** 2 + t["vy"] ** 2 + t["vz"] ** 2)
    state = t["f_retard[5]"]
    assert np.all(t["f_retard[2]"] == 1), "the sphere must touch the wall throughout"
    switches = np.nonzero(np.diff(state))[0] + 1
    assert len(switches) == 2, f"expected one start and one stop, got steps {switches}"
    start, stop = switches
    # sliding -> rolling exactly when the speed first reaches vstart
    assert state[start] == 1 and speed[start] >= vstart > speed[start - 1]
    assert np.all(speed[1:start] < vstart)
    # rolling -> sliding exactly when it first falls below vstop
    assert state[stop] == 0 and speed[stop] < vstop <= speed[stop - 1]
    assert np.all(speed[start:stop] >= vstop)
    # omega is held at zero in every sliding frame, and wall friction spins it while rolling
    spin = np.sqrt(t["omegax"] ** 2 + t["omegay"] ** 2 + t["omegaz"] ** 2)
    assert np.all(spin[state == 0] == 0.0)
    assert spin[start:stop].min() > 0.0 and spin[start:stop].max() > 10.0


def test_wall_contact_selects_the_ball_wall_set(out):
    dt, lam_bb, lam_bw = 1e-6, 0.01, 0.001
    run_deck("tests/plugins/rotation_retard/retard_wall_switch.in", out, {"lambda_bb": lam_bb, "lambda_bw": lam_bw})
    t = trace(out / "trace.dump", "omegax", "f_floor[1]", "f_retard[1]", "f_retard[2]",
              "f_retard[3]", "f_retard[4]")
    wall = t["f_retard[2]"][1:]
    # the fix's wall count is the wall fix's own contact flag, and c adds the neighbour B
    np.testing.assert_array_equal(wall, t["f_floor[1]"][1:])
    np.testing.assert_array_equal(t["f_retard[1]"][1:], 1 + wall)
    assert np.count_nonzero(wall) > 500 and np.count_nonzero(wall == 0) > 500
    assert np.count_nonzero(np.diff(wall)) >= 3, "must gain and lose the wall contact"
    # per-step factor 1/2^(dt/lambda) with lambda of the set the contact rule picks
    ratio = t["omegax"][1:] / t["omegax"][:-1]
    lam = np.where(wall == 1, lam_bw, lam_bb)
    np.testing.assert_allclose(t["f_retard[4]"][1:], lam, rtol=0, atol=0)
    np.testing.assert_allclose(ratio, 0.5 ** (dt / lam), rtol=1e-13)
    np.testing.assert_array_equal(t["f_retard[3]"][1:], 0.5)
