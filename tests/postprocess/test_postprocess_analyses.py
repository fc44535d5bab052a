"""postprocess analyses against closed-form answers on constructed frames."""

import math

import numpy as np
import pytest

from postprocess.analysis import NotComputedError
from postprocess.io.dump import Frame
from postprocess.io.forcefile import ForceTable
from postprocess.impact import Impact, decompose
from postprocess.runout import Runout
from postprocess.segregation import Segregation


def frame(step, **columns):
    cols = {k: np.asarray(v, dtype=float) for k, v in columns.items()}
    return Frame(timestep=step, box=np.zeros((3, 2)), columns=cols)


# ---- runout -------------------------------------------------------------------------

def test_mu_global_from_constructed_first_and_last_frames():
    r = [0.5, 0.5, 1.0]    # disc masses pi r^2: 1/4, 1/4, 1 (x pi)
    first = frame(0, x=[0, 2, 1], y=[3, 3, 1.5], z=[0, 0, 0], radius=r)
    last = frame(1000, x=[6, 6, 4.5], y=[0.5, 0.5, 0.5], z=[0, 0, 0], radius=r)
    res = Runout(dt=1e-3).run([first, last]).results
    # x_cm: (0.25*0 + 0.25*2 + 1*1)/1.5 = 1 -> (0.25*6*2 + 4.5)/1.5 = 5; y_cm: 2 -> 0.5
    assert res.L_cm == pytest.approx(4.0)
    assert res.H_cm == pytest.approx(1.5)
    assert res.mu_global == pytest.approx(0.375)
    assert res.vertical_axis == "y"
    assert [row["time"] for row in res.series] == [0.0, 1.0]


def test_kinetic_energy_ratio_and_stop_time():
    frames = []
    for k, v in enumerate([0.0, 2.0, 1.0, 1e-4]):
        frames.append(frame(k, x=[0, 1], y=[1, 1], z=[0, 0], vx=[v, v], vy=[0, 0], mass=[1, 1]))
    res = Runout(g=1.0, stop_ratio=1e-4).run(frames).results
    # E_p,i = 2 * 1 * 1 * 1 = 2; E_k = v^2
    assert [row["ek_over_ep_initial"] for row in res.series] == pytest.approx([0.0, 2.0, 0.5, 5e-9])
    assert res.stop_time == 3.0


def test_front_and_deposit_length_use_percentiles():
    x = np.arange(101.0)
    start = frame(0, x=np.zeros(101), y=np.ones(101), z=np.zeros(101), mass=np.ones(101))
    f = frame(10, x=x, y=np.ones(101), z=np.zeros(101), mass=np.ones(101))
    res = Runout(front_percentile=99, rear_percentile=1).run([start, f]).results
    assert res.front == pytest.approx(99.0)
    assert res.deposit_length == pytest.approx(98.0)


def test_runout_refuses_bad_parameters():
    with pytest.raises(ValueError, match="flow_axis must be one of x, y, z, got 'w'"):
        Runout(flow_axis="w")
    with pytest.raises(ValueError, match="need 0 <= rear_percentile < front_percentile <= 100"):
        Runout(front_percentile=5, rear_percentile=50)


def test_results_before_run_raise_and_parameters_are_read_only():
    analysis = Runout(g=1.0)
    with pytest.raises(NotComputedError, match="call run\\(\\) before reading results"):
        analysis.results
    with pytest.raises(AttributeError, match="read-only"):
        analysis.g = 2.0
    assert repr(analysis).startswith("Runout(flow_axis='x', vertical_axis=None, g=1.0")
    assert eval(repr(analysis), {"Runout": Runout}).g == 1.0


# ---- impact --------------------------------------------------------------------------

def test_decomposition_of_a_known_force():
    fn, fs = decompose(np.array([[3.0, 4.0, 0.0], [1.0, 1.0, 1.0]]), [2, 0, 0])
    np.testing.assert_allclose(fn, [3.0, 1.0])
    np.testing.assert_allclose(fs, [4.0, math.sqrt(2)])


def test_inclined_plate_normal():
    n = np.array([math.cos(0.3), 0.0, math.sin(0.3)])
    force = np.array([[5 * n[0] + 2 * (-n[2]), 0.0, 5 * n[2] + 2 * n[0]]])
    fn, fs = decompose(force, n)
    assert fn[0] == pytest.approx(5.0) and fs[0] == pytest.approx(2.0)


def test_peak_and_impulse_of_a_half_sine_pulse(tmp_path):
    amplitude, duration = 120.0, 0.05
    step = np.arange(0, 20001)
    t = step * 1e-5
    fx = np.where(t <= duration, amplitude * np.sin(np.pi * t / duration), 0.0)
    table = ForceTable(path=tmp_path / "plate.txt", columns=["TimeStep", "v_fx", "v_fy", "v_fz"],
                       data=np.column_stack([step, -fx, 0.3 * fx, np.zeros_like(fx)]))
    res = Impact(normal=[-1, 0, 0], dt=1e-5).run([table]).results
    plate = res.obstacles["plate"]
    assert plate["peak_normal"] == pytest.approx(amplitude, rel=1e-8)
    assert plate["time_of_peak"] == pytest.approx(duration / 2, abs=1e-5)
    assert plate["peak_shear"] == pytest.approx(0.3 * amplitude, rel=1e-8)
    assert plate["impulse_normal"] == pytest.approx(2 * amplitude * duration / math.pi, rel=1e-6)


def test_one_series_per_obstacle(tmp_path):
    tables = [ForceTable(path=tmp_path / f"{name}.txt", columns=["time", "fx", "fy", "fz"],
                         data=np.array([[0, s, 0, 0], [1, 2 * s, 0, 0]], dtype=float))
              for name, s in (("left", 1.0), ("right", 3.0))]
    res = Impact(normal=[1, 0, 0]).run(tables).results
    assert set(res.obstacles) == {"left", "right"}
    assert res.obstacles["right"]["peak_normal"] == 6.0
    assert res.obstacles["left"]["impulse_normal"] == pytest.approx(1.5)


def test_impact_refuses_a_zero_normal():
    with pytest.raises(ValueError, match="the plate normal must be a non-zero 3-vector"):
        Impact(normal=[0, 0, 0])


# ---- segregation -----------------------------------------------------------------------

def layered(ds=0.5, dl=2.0, width=40.0, small_height=10.0, large_height=30.0):
    """Square-lattice discs: small ones in [0, small_height], large ones above."""
    xs, ys, rs = [], [], []
    for d, y0, y1 in ((ds, 0.0, small_height), (dl, small_height, small_height + large_height)):
        for y in np.arange(y0 + d / 2, y1, d):
            for x in np.arange(d / 2, width, d):
                xs.append(x)
                ys.append(y)
                rs.append(d / 2)
    n = len(xs)
    return frame(0, x=xs, y=ys, z=np.zeros(n), radius=rs)


def test_fully_segregated_two_layers_give_the_closed_form():
    # small beads fill the bottom quarter: L_s = 0 down to y* = 3/4, then rises
    # linearly, so G_s = 1 - 2 (1/4)/2 = 3/4; large on top: G_l = 1 - 2 (3/8 + 1/4) = -1/4
    res = Segregation().run([layered()]).results
    assert res.gini_small == pytest.approx(0.75, abs=0.01)
    assert res.gini_large == pytest.approx(-0.25, abs=0.01)
    assert res.threshold == pytest.approx(0.625)
    assert res.lorenz_small[0] == 0.0 and res.lorenz_small[-1] == pytest.approx(1.0)


def test_layer_thickness_below_half_ds_does_not_matter():
    f = layered()
    g = [Segregation(layer=h).run([f]).results.gini_small for h in (0.25, 0.1, 0.05)]
    assert max(g) - min(g) < 2e-3


def test_uniform_mixture_gives_zero_within_the_sampling_bound():
    # N small beads uniform in depth: the std of G is 2/sqrt(12 N); allow 5 sigma
    # plus the edge bias r/H of beads whose centres stop one radius short
    rng = np.random.default_rng(11)
    n = 20000
    y = rng.uniform(1.0, 99.0, size=2 * n)
    r = np.r_[np.full(n, 0.25), np.full(n, 1.0)]
    f = frame(0, x=rng.uniform(0, 100, 2 * n), y=y, z=np.zeros(2 * n), radius=r)
    res = Segregation().run([f]).results
    bound = 5 * 2 / math.sqrt(12 * n) + 0.01
    assert abs(res.gini_small) < bound
    assert abs(res.gini_large) < bound


def test_segregation_refuses_a_monodisperse_frame():
    f = frame(0, x=[0, 1, 2], y=[0, 1, 2], z=[0, 0, 0], radius=[1, 1, 1])
    with pytest.raises(ValueError, match="all particles have the same radius"):
        Segregation().run([f])


def test_mu_body_leaves_out_the_discs_that_rolled_away():
    # four touching discs slide as a block by (dx, dh) = (8, -2); two discs roll 100 on
    r = np.full(6, 0.5)
    x0 = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
    first = frame(0, id=np.arange(1, 7), x=x0, y=np.full(6, 2.5), z=np.zeros(6), radius=r)
    middle = frame(1, id=np.arange(1, 7), x=x0 + 4, y=np.full(6, 1.5), z=np.zeros(6), radius=r)
    x1 = np.r_[x0[:4] + 8, 200.0, 300.0]
    last = frame(2, id=np.arange(1, 7), x=x1, y=np.full(6, 0.5), z=np.zeros(6), radius=r)
    res = Runout(g=1.0).run([first, middle, last]).results
    assert res.mu_body == pytest.approx(2 / 8)
    assert (res.body_count, res.runaway_count) == (4, 2)
    assert res.mu_global == pytest.approx(2 / (np.mean(x1) - np.mean(x0)))
    # frame indices pick the snapshots too: first against the middle frame, all linked
    res = Runout(g=1.0, frames=(0, -2)).run([first, middle, last]).results
    assert res.mu_body == pytest.approx(1 / 4) and res.runaway_count == 0
    assert Runout(g=1.0, body_gap=None).run([first, last]).results.mu_body is None
