"""postprocess.rollers: each roller's departure frame, place and spin, on constructed frames."""

import numpy as np
import pytest

from postprocess.io.dump_frame import Frame
from postprocess.rollers import departures


def frame(t, xs, ys, vx=None, omegaz=None, r=0.5):
    n = len(xs)
    cols = {"id": np.arange(1, n + 1, dtype=float), "x": np.asarray(xs, float), "y": np.asarray(ys, float),
            "vx": np.asarray(vx if vx is not None else np.zeros(n), float), "vy": np.zeros(n),
            "omegaz": np.asarray(omegaz if omegaz is not None else np.zeros(n), float), "radius": np.full(n, r)}
    return Frame(timestep=int(t), box=np.zeros((3, 2)), time=float(t), columns=cols)


ROW = [-20.0, -19.0, -18.0, -17.0, -16.0]    # five touching discs of diameter 1 on the incline's foot side


def test_a_disc_that_leaves_the_front_rolling_is_found_with_its_spin():
    # the last disc of the row moves ahead: in the body at t 0, apart from t 1 on
    f0 = frame(0, ROW, [0.5] * 5)
    f1 = frame(1, ROW[:4] + [-10.0], [0.5] * 5, vx=[0, 0, 0, 0, 2.0], omegaz=[0, 0, 0, 0, -4.0])
    f2 = frame(2, ROW[:4] + [0.0], [0.5] * 5, vx=[0, 0, 0, 0, 2.0], omegaz=[0, 0, 0, 0, -4.0])
    found = departures([f0, f1, f2], foot_x=0.0, near=3.0)
    assert found["rollers"] == 1 and found["by_place"] == {"front": 1, "foot": 0, "surface": 0}
    event = found["events"][0]
    assert (event["id"], event["time"], event["x"]) == (5, 1.0, -10.0)
    assert event["spin_ratio"] == pytest.approx(1.0) and event["spin_ratio_end"] == pytest.approx(1.0)
    assert found["series"]["outside_body"] == [0, 1, 1]


def test_a_disc_launched_from_the_surface_behind_the_front():
    # a sixth disc rests on top of the row's middle, then leaves from there upwards and back
    xs, ys = ROW + [-18.0], [0.5] * 5 + [1.5]
    f0 = frame(0, xs, ys)
    f1 = frame(1, ROW + [-18.0], [0.5] * 5 + [4.0])
    found = departures([f0, f1], foot_x=0.0, near=1.0)
    assert found["by_place"] == {"front": 0, "foot": 0, "surface": 1}


def test_frames_with_other_ids_are_refused():
    f0, f1 = frame(0, ROW, [0.5] * 5), frame(1, ROW[:4], [0.5] * 4)
    with pytest.raises(ValueError, match="holds other ids than the last frame"):
        departures([f0, f1])
    with pytest.raises(ValueError, match="at least 2 frames"):
        departures([f0])
