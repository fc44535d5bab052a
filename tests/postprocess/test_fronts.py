"""postprocess.fronts on synthetic avalanches with known fronts and flows."""

import math

import numpy as np
import pytest

from postprocess.io.dump import Frame
from postprocess.fronts import Fronts, dominant_wavelength, front_line


def frame(**cols):
    return Frame(timestep=0, box=np.zeros((3, 2)), columns={k: np.asarray(v, float) for k, v in cols.items()})


def wavy_avalanche(wavelength=10.0, width=75.0, amplitude=3.0, r=0.25):
    """Particles filling y >= -(20 + A sin(2 pi x / lambda)): the front runs toward -y."""
    xs, ys = [], []
    for x in np.arange(r, width, 2 * r):
        tip = -(amplitude * math.sin(2 * math.pi * x / wavelength))
        for y in np.arange(tip + r, 20.0, 2 * r):
            xs.append(x)
            ys.append(y)
    n = len(xs)
    return frame(x=xs, y=ys, z=np.zeros(n), radius=np.full(n, r))


def test_sinusoidal_front_gives_its_wavelength_within_2_percent():
    res = Fronts().run([wavy_avalanche(wavelength=10.0, width=75.0)]).results
    assert res.wavelength == pytest.approx(10.0, rel=0.02)


def test_heads_of_a_sinusoidal_front():
    res = Fronts().run([wavy_avalanche(wavelength=10.0, width=75.0)]).results
    # the front leads most where A sin(2 pi x / 10) peaks: x = 2.5, 12.5, ..., 72.5
    assert res.head_count == 8
    np.testing.assert_allclose([h["position"] for h in res.heads], np.arange(2.5, 75, 10), atol=0.5)
    widths = [h["width"] for h in res.heads[1:-1]]
    np.testing.assert_allclose(widths, 10.0, atol=1.0)
    np.testing.assert_allclose([h["thickness"] for h in res.heads[1:-1]], 6.0, atol=0.6)
    assert all(h["particles"] > 0 for h in res.heads)


def test_wavelength_of_a_sampled_sine_with_fractional_periods():
    x = np.linspace(0, 93.0, 400)
    assert dominant_wavelength(x, np.sin(2 * np.pi * x / 12.0)) == pytest.approx(12.0, rel=0.02)


def test_front_line_takes_the_leading_edge():
    positions, front = front_line(np.array([0.1, 0.2, 1.5]), np.array([1.0, 3.0, 2.0]),
                                  np.array([0.5, 0.5, 0.5]), 1.0)
    np.testing.assert_allclose(positions, [0.6, 1.6])
    np.testing.assert_allclose(front, [3.5, 2.5])


def test_vorticity_of_solid_body_rotation_in_the_moving_frame():
    rng = np.random.default_rng(3)
    n = 20000
    x, y = rng.uniform(-10, 10, n), rng.uniform(-10, 10, n)
    omega, drift = 0.7, (0.4, -2.0)
    vx, vy = drift[0] - omega * y, drift[1] + omega * x
    f = frame(x=x, y=y, z=np.zeros(n), vx=vx, vy=vy, radius=np.full(n, 0.05))
    res = Fronts(downstream=1, grid=(10, 10)).run([f]).results
    field = res.velocity_field
    vort = np.array(field["vorticity"])
    assert np.nanmean(vort[2:-2, 2:-2]) == pytest.approx(2 * omega, rel=0.02)
    np.testing.assert_allclose(field["frame_velocity"], drift, atol=0.05)


def test_fronts_refuse_bad_parameters():
    with pytest.raises(ValueError, match="downstream must be one of -1, 1, got 0"):
        Fronts(downstream=0)
    with pytest.raises(ValueError, match="two different axes"):
        Fronts(across_axis="x", along_axis="x")


def test_fronts_cli(tmp_path):
    import json

    from postprocess.cli import main

    f = wavy_avalanche(wavelength=10.0, width=75.0)
    rows = "\n".join(f"{k + 1} 1 {x} {y} 0 {r}" for k, (x, y, r) in enumerate(zip(f["x"], f["y"], f["radius"])))
    path = tmp_path / "front.txt"
    path.write_text(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{f.natoms}\nITEM: BOX BOUNDS pp pp pp\n"
                    f"0 75\n-5 20\n-1 1\nITEM: ATOMS id type x y z radius\n{rows}\n")
    out = tmp_path / "f.json"
    assert main(["fronts", str(path), "--json", str(out), "--plot", str(tmp_path / "f.png")]) == 0
    res = json.loads(out.read_text())
    assert res["head_count"] == 8 and res["wavelength"] == pytest.approx(10.0, rel=0.02)


# ---- circulation, growth, head fit, head-tail on constructed fields ----------------------

def grid_field(u, v, n=40, half=1.0):
    """A velocity field sampled by particles on a grid over [-half, half]^2."""
    xs = np.linspace(-half, half, n)
    gx, gy = np.meshgrid(xs, xs)
    return gx.ravel(), gy.ravel(), u(gx, gy).ravel(), v(gx, gy).ravel()


def test_a_rigid_translation_has_no_circulation():
    from postprocess.fronts import velocity_field
    from postprocess.vortices import vortex_pair

    x, y, u, v = grid_field(lambda x, y: 0 * x + 3.0, lambda x, y: 0 * x - 2.0)
    pair = vortex_pair(velocity_field(x, y, u, v, (20, 20)), 0.0)
    assert pair["circulation_left"] == pytest.approx(0, abs=1e-9)
    assert pair["circulation_right"] == pytest.approx(0, abs=1e-9)


def test_a_vortex_pair_has_opposite_circulations_and_its_centres():
    """Two Lamb-Oseen vortices, +1 at (-0.5, 0) and -1 at (0.5, 0) (core 0.1): circulations of
    opposite sign, equal size by symmetry, centred on the cores."""
    from postprocess.fronts import velocity_field
    from postprocess.vortices import vortex_pair

    def swirl(x, y, cx, sign):
        r2 = (x - cx) ** 2 + y**2
        g = sign * (1 - np.exp(-r2 / 0.01)) / (2 * np.pi * r2)
        return -g * y, g * (x - cx)

    def u(x, y):
        return swirl(x, y, -0.5, 1)[0] + swirl(x, y, 0.5, -1)[0]

    def v(x, y):
        return swirl(x, y, -0.5, 1)[1] + swirl(x, y, 0.5, -1)[1]

    x, y, uu, vv = grid_field(u, v, n=80)    # an even count: no sample on the axis or a core
    pair = vortex_pair(velocity_field(x, y, uu, vv, (40, 40)), 0.0)
    assert pair["circulation_left"] > 0 > pair["circulation_right"]
    assert pair["circulation_left"] == pytest.approx(-pair["circulation_right"], rel=0.02)
    np.testing.assert_allclose(pair["vortex_left"], [-0.5, 0.0], atol=0.05)
    np.testing.assert_allclose(pair["vortex_right"], [0.5, 0.0], atol=0.05)


def test_growth_rate_of_an_exponential_and_a_line_fit():
    from postprocess.fits import growth_rate, linear_fit

    t = np.linspace(0, 2, 21)
    growth = growth_rate(t, 0.01 * np.exp(1.7 * t), window=0.5)
    assert growth["rate"] == pytest.approx(1.7, rel=1e-12) and growth["points"] == 11
    fit = linear_fit([1, 2, 3, 4], [3, 5, 7, 9])
    assert (fit["slope"], fit["intercept"], fit["r2"]) == pytest.approx((2.0, 1.0, 1.0))
    assert linear_fit([1], [2])["slope"] is None


def test_sinusoidal_front_amplitude_is_its_rms():
    f = wavy_avalanche(wavelength=10.0, amplitude=3.0)
    res = Fronts(bin_width=0.5, prominence=1.0).run([f]).results
    assert res.front_amplitude == pytest.approx(3.0 / math.sqrt(2), rel=0.05)


def test_head_tail_profiles_of_a_constructed_wedge():
    """A wedge thickening downstream, then cut at x = 20: the head is the first bin of the
    wedge's top, the tail's mean that of the thinner part; the speed peaks at x = 15.5. Bins
    are one diameter wide from the rearmost centre (0.5), so bin centres sit at whole x."""
    from postprocess.headtail import HeadTail

    xs, ys, vs = [], [], []
    for x in np.arange(0.5, 20.5, 1.0):
        layers = int(1 + x // 4)
        for k in range(layers):
            xs.append(x)
            ys.append(0.5 + k)
            vs.append(1.0 + np.exp(-((x - 15.5) ** 2)))
    f = Frame(timestep=0, box=np.zeros((3, 2)),
              columns={"x": np.array(xs), "y": np.array(ys), "vx": np.array(vs), "radius": np.full(len(xs), 0.5)})
    res = HeadTail().run([f]).results
    assert res.head_thickness == pytest.approx(5.0)        # five layers of unit discs
    assert res.head_position == pytest.approx(17.0)
    assert res.speed_peak == pytest.approx(16.0) and res.speed_peak_behind_front == pytest.approx(4.0)
    assert res.head_to_tail > 1.5
    assert res.peak_over_front == pytest.approx(2.0, rel=1e-3)      # 1 + e^0 against about 1


def test_detrending_removes_a_bow_and_keeps_the_heads_and_their_particles():
    straight = wavy_avalanche(wavelength=10.0, amplitude=3.0)
    bowed = Frame(timestep=0, box=np.zeros((3, 2)),
                  columns={**straight.columns, "y": straight["y"] + 0.004 * (straight["x"] - 37.5) ** 2})
    plain = Fronts(bin_width=0.5, prominence=1.0).run([straight]).results
    detrended = Fronts(bin_width=0.5, prominence=1.0, detrend=10.0, edge=0.1).run([bowed]).results
    # the edge cut keeps the middle 80 % of the bins, 7.5 <= x <= 67.5
    inner = [h for h in plain["heads"] if 7.5 <= h["position"] <= 67.5]
    assert detrended["head_count"] == len(inner)
    # heads cut by the edge hold fewer; the whole ones hold what the straight front's do
    assert [h["particles"] for h in detrended["heads"][1:-1]] == \
        pytest.approx([h["particles"] for h in inner[1:-1]], rel=0.1)
    assert min(h["particles"] for h in detrended["heads"]) > 0
