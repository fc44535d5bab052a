"""postprocess.avalanches on synthetic drum fillings with known answers."""

import math

import numpy as np
import pytest

from postprocess.avalanches import Avalanches, alpha_shape, repose_and_stability, surface_angle
from postprocess.io.dump import Frame


def drum_filling(angle_deg, drum_radius=0.2, r=0.004, seed=5):
    """Discs filling a drum below a straight surface through the centre at ``angle_deg``."""
    rng = np.random.default_rng(seed)
    slope = math.tan(math.radians(angle_deg))
    xs, ys = [], []
    # the surface row: discs exactly on the line, 2r apart along it
    step = 2 * r * math.cos(math.radians(angle_deg))
    for x in np.arange(-drum_radius, drum_radius, step):
        y = slope * x
        if math.hypot(x, y) < drum_radius - r:
            xs.append(x)
            ys.append(y)
    # the bulk below: a jittered grid, one diameter under the surface at least
    for x in np.arange(-drum_radius, drum_radius, 2 * r):
        for y in np.arange(-drum_radius, drum_radius, 2 * r):
            px, py = x + rng.uniform(-0.3, 0.3) * r, y + rng.uniform(-0.3, 0.3) * r
            if math.hypot(px, py) < drum_radius - r and py < slope * px - 2.2 * r:
                xs.append(px)
                ys.append(py)
    return np.array(xs), np.array(ys), np.full(len(xs), r)


@pytest.mark.parametrize("angle", [20.0, 35.0])
def test_surface_angle_of_a_synthetic_heap_within_half_a_degree(angle):
    x, y, r = drum_filling(angle)
    assert surface_angle(x, y, r, (0.0, 0.0), 0.2) == pytest.approx(angle, abs=0.5)


def test_alpha_shape_area_of_a_filled_square():
    g = np.arange(0.0, 10.0 + 1e-9, 0.5)
    pts = np.array([(a, b) for a in g for b in g])
    area, boundary = alpha_shape(pts, alpha=1.5)
    assert area == pytest.approx(100.0)
    assert len(boundary) == 4 * 20


def test_repose_and_marginal_stability_from_a_sawtooth():
    # slow rise from 30 to 40 degrees, sudden avalanche back to 30, four cycles
    series = np.concatenate([np.linspace(30, 40, 50)] * 4 + [[30.0]])
    phi_r, phi_ms, _, _ = repose_and_stability(series)
    assert phi_ms == pytest.approx(40.0)
    assert phi_r == pytest.approx(30.0)


def test_mobile_set_is_relative_to_the_rotating_drum():
    omega = math.pi / 30
    x, y, r = drum_filling(25.0)
    vx, vy = -omega * y, omega * x          # rigid rotation with the drum
    patch = (x > 0.05) & (y > 0.0)
    vx = vx + np.where(patch, 0.1, 0.0)     # an avalanche 0.1 m/s faster than the drum
    f = Frame(timestep=0, box=np.zeros((3, 2)),
              columns={"x": x, "y": y, "vx": vx, "vy": vy, "radius": r})
    res = Avalanches(omega=omega, drum_radius=0.2).run([f]).results
    row = res.series[0]
    assert row["mobile"] == int(patch.sum()) > 0
    assert res.n_max == row["mobile"] and row["n_over_nmax"] == 1.0
    assert row["surface_angle"] == pytest.approx(25.0, abs=0.5)
    # a disc packing's alpha-shape density is below 1 and well above 0.5
    assert 0.5 < row["density"] < 1.0


def test_avalanches_refuse_bad_parameters():
    with pytest.raises(ValueError, match="centre must be two coordinates"):
        Avalanches(centre=(0, 0, 0))
    with pytest.raises(ValueError, match="vthresh must be >= 0"):
        Avalanches(vthresh=-1)


def test_avalanches_cli(tmp_path):
    import json

    from postprocess.cli import main

    x, y, r = drum_filling(30.0)
    text = []
    for step in range(3):
        text += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(x)),
                 "ITEM: BOX BOUNDS pp pp pp", "-1 1", "-1 1", "-1 1", "ITEM: ATOMS id x y z vx vy radius"]
        text += [f"{k + 1} {a} {b} 0 {0.2 * step * (a > 0)} 0 {c}" for k, (a, b, c) in enumerate(zip(x, y, r))]
    path = tmp_path / "drum.txt"
    path.write_text("\n".join(text) + "\n")
    out = tmp_path / "a.json"
    assert main(["avalanches", str(path), "--drum-radius", "0.2", "--json", str(out),
                 "--csv", str(tmp_path / "a.csv")]) == 0
    res = json.loads(out.read_text())
    assert [f["mobile"] for f in res["series"]][0] == 0
    assert res["series"][2]["n_over_nmax"] == 1.0
    assert res["series"][0]["surface_angle"] == pytest.approx(30.0, abs=0.5)
