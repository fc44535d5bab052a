"""postprocess.avalanches on synthetic drum fillings with known answers."""

import math

import numpy as np
import pytest

from postprocess.avalanche_events import attach_angles, find_avalanches, moving_average
from postprocess.avalanches import Avalanches, alpha_shape, surface_angle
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


def frame_of(x, y, vx, vy, r, step, time=None):
    return Frame(timestep=step, box=np.zeros((3, 2)), time=time,
                 columns={"x": x, "y": y, "vx": vx, "vy": vy, "radius": r})


def test_a_known_avalanche_gives_its_start_end_count_and_angles():
    # a pile at 35 deg at rest for 0.5 s, an avalanche of a known patch from
    # t = 0.5 to 0.8 s, then the pile at rest at 25 deg (frames every 0.01 s)
    steep, flat = drum_filling(35.0), drum_filling(25.0)
    frames = []
    for k in range(121):
        t = 0.01 * k
        x, y, r = steep if t < 0.65 else flat
        moving = (x > 0.0) & (y > -0.05) if 0.5 <= t <= 0.8 else np.zeros(len(x), bool)
        vx = np.where(moving, -0.2, 0.0)
        frames.append(frame_of(x, y, vx, np.zeros(len(x)), r, k * 1000, t))
    patch = int(((steep[0] > 0.0) & (steep[1] > -0.05)).sum())
    res = Avalanches(drum_radius=0.2, rest_window=0.2).run(frames).results
    assert len(res.avalanches) == 1
    event = res.avalanches[0]
    assert event["start"] == pytest.approx(0.5) and event["end"] == pytest.approx(0.8)
    assert event["peak_mobile"] == patch
    # the first avalanche has no earlier one whose rest it starts from: phi_R only,
    # so nothing is counted for the angles
    assert event["angle_before"] is None and event["angle_after"] == pytest.approx(25.0, abs=0.5)
    assert res.n_avalanches == 1 and res.angle_of_repose is None and "no avalanche with a slope" in res.note


def test_events_merge_across_short_gaps_and_drop_blips():
    t = np.arange(0, 2.0, 0.01)
    n = np.zeros(len(t), int)
    n[(t >= 0.20) & (t <= 0.40)] = 30
    n[(t >= 0.43) & (t <= 0.60)] = 50         # 0.03 s after: the same avalanche
    n[(t >= 1.00) & (t <= 1.02)] = 40         # 0.02 s: a blip, left out
    n[(t >= 1.50) & (t <= 1.70)] = 2          # under min_mobile
    events = find_avalanches(t, n, min_mobile=5, merge_gap=0.05, min_duration=0.05)
    assert [(round(e.start, 2), round(e.end, 2), e.peak_mobile) for e in events] == [(0.2, 0.6, 50)]


def test_angles_around_events_use_the_slope_before_and_the_rest_after():
    t = np.arange(0, 3.0, 0.01)
    # rising 30 -> 40 before each avalanche, 28 at rest after
    angle = np.where(t < 1.0, 30 + 10 * t, np.where(t < 1.2, 34.0, np.where(t < 2.0, 28 + 12 * (t - 1.2), 30.0)))
    n = np.where(((t >= 1.0) & (t < 1.2)) | ((t >= 2.0) & (t < 2.2)), 20, 0)
    events = attach_angles(find_avalanches(t, n, 5), t, angle, angle, rest_window=0.1)
    assert len(events) == 2
    assert events[0].angle_before is None and events[0].angle_after == pytest.approx(28.0 + 12 * 0.045, abs=1e-9)
    assert events[1].angle_before == pytest.approx(28 + 12 * 0.79, abs=0.02)


def test_moving_average_is_centred_and_skips_missing_frames():
    v = np.array([0.0, 1.0, 2.0, np.nan, 4.0, 5.0])
    assert moving_average(v, 1)[3] != moving_average(v, 1)[3]          # NaN stays NaN at width 1
    assert moving_average(v, 3).tolist() == pytest.approx([0.5, 1.0, 1.5, 3.0, 4.5, 4.5])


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
    # N / N_max of Fig. 10: over all the particles in the drum
    assert res.n_total == len(x) and row["n_over_nmax"] == pytest.approx(patch.sum() / len(x))
    assert row["surface_angle"] == pytest.approx(25.0, abs=0.5)
    # a disc packing's alpha-shape density is below 1 and well above 0.5
    assert 0.5 < row["density"] < 1.0


def test_avalanches_refuse_bad_parameters():
    with pytest.raises(ValueError, match="centre must be two coordinates"):
        Avalanches(centre=(0, 0, 0))
    with pytest.raises(ValueError, match="vthresh must be >= 0"):
        Avalanches(vthresh=-1)
    with pytest.raises(ValueError, match=r"min_mobile must be a share in \(0, 1\], got 2"):
        Avalanches(min_mobile=2)
    with pytest.raises(ValueError, match="give stages or from_time, not both"):
        Avalanches(stages="stages.txt", from_time=3.0)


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
    assert res["series"][2]["n_over_nmax"] == pytest.approx(np.mean(x > 0))
    assert res["series"][0]["surface_angle"] == pytest.approx(30.0, abs=0.5)
