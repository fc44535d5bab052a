"""postprocess spread: the deposit's width and scatter across the flow, against closed forms."""

import json

import numpy as np
import pytest

from postprocess.cli import main
from postprocess.io.dump import Frame
from postprocess.spread import Spread


def frame(step, y, time=None):
    y = np.asarray(y, dtype=float)
    return Frame(timestep=step, box=np.zeros((3, 2)), time=time,
                 columns={"x": np.zeros_like(y), "y": y, "z": np.zeros_like(y)})


def test_width_between_percentiles_and_sd_of_a_uniform_row():
    y = np.linspace(-1.0, 1.0, 201)    # 201 evenly spaced: the p-th percentile is -1 + 2 p / 100
    res = Spread().run([frame(0, y)]).results
    assert res.lateral_width == pytest.approx(2.0 * 0.98, abs=1e-12)
    assert res.lateral_sd == pytest.approx(np.sqrt(np.mean(y ** 2)), abs=1e-15)
    assert res.lateral_centre == pytest.approx(0.0, abs=1e-15)
    assert res.atoms == 201


def test_a_scattered_ball_moves_the_sd_but_not_the_percentile_width():
    y = np.linspace(-1.0, 1.0, 201)
    base = Spread().run([frame(0, y)]).results
    moved = np.append(y[:-1], 5.0)    # the outermost ball bounced 4 further out
    scattered = Spread().run([frame(0, moved)]).results
    assert scattered.lateral_width == pytest.approx(base.lateral_width, rel=2e-2)
    mean = moved.mean()
    assert scattered.lateral_sd == pytest.approx(np.sqrt(np.mean((moved - mean) ** 2)), abs=1e-15)
    assert scattered.lateral_sd > 1.15 * base.lateral_sd


def test_scalars_are_the_last_frames_and_the_series_has_every_frame():
    res = Spread(lateral_axis="y", lower_percentile=0, upper_percentile=100).run(
        [frame(0, [0.0, 1.0], time=0.0), frame(10, [-2.0, 2.0], time=0.5)]).results
    assert (res.timestep, res.lateral_width, res.lateral_sd) == (10, 4.0, 2.0)
    assert [(r["time"], r["lateral_width"]) for r in res.series] == [(0.0, 1.0), (0.5, 4.0)]


@pytest.mark.parametrize("params,message", [
    ({"lower_percentile": 50, "upper_percentile": 50}, "need 0 <= lower_percentile < upper_percentile <= 100"),
    ({"upper_percentile": 101}, "need 0 <= lower_percentile < upper_percentile <= 100"),
    ({"lateral_axis": "w"}, "lateral_axis must be one of x, y, z, got 'w'"),
])
def test_bad_parameters_name_themselves(params, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        Spread(**params)


def test_spread_cli_on_a_dump(tmp_path):
    lines = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", "5", "ITEM: BOX BOUNDS ff ff ff",
             "0 1", "-1 1", "0 1", "ITEM: ATOMS id x y z"]
    lines += [f"{k + 1} 0 {y} 0" for k, y in enumerate([-0.4, -0.2, 0.0, 0.2, 0.4])]
    path = tmp_path / "dump.deposit"
    path.write_text("\n".join(lines) + "\n")
    out = tmp_path / "s.json"
    assert main(["spread", str(path), "--lower-percentile", "0", "--upper-percentile", "100",
                 "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    assert res["lateral_width"] == pytest.approx(0.8, abs=1e-12)
    assert res["lateral_sd"] == pytest.approx(np.sqrt(0.08), abs=1e-12)
