import numpy as np

import pytest

from postprocess.io.dump import Frame
from postprocess.plots import speed_bands


def test_speed_bands_are_the_studies_five_bands():
    # 0 | (0, .25] | (.25, .5] | (.5, .75] | (.75, 1] x v_max
    speeds = np.array([0.0, 0.1, 0.25, 0.26, 0.5, 0.6, 0.75, 0.9, 1.0])
    np.testing.assert_array_equal(speed_bands(speeds), [0, 1, 1, 2, 2, 3, 3, 4, 4])
    np.testing.assert_array_equal(speed_bands(np.zeros(3)), [0, 0, 0])


def test_mu_against_a_swept_parameter_writes_a_png(tmp_path):
    from postprocess.plots import mu_against

    lines = mu_against([0.1, 0.25, 0.5, 0.1, 0.25], [0.5, 0.4, 0.45, 0.52, 0.47], "v_s", tmp_path / "mu.png",
                       groups=["8.33", "8.33", "8.33", "2", "2"])
    assert (tmp_path / "mu.png").read_bytes()[:4] == b"\x89PNG"
    assert list(lines) == ["8.33", "2"]
    np.testing.assert_allclose(lines["2"][1], [0.52, 0.47])


def test_repeats_at_one_value_are_joined_by_their_mean(tmp_path):
    from postprocess.plots import mu_against

    lines = mu_against([0.2, 0.2, 0.5, 0.5, 0.5], [0.40, 0.44, 0.30, 0.33, 0.36], "v_s", tmp_path / "m.png",
                       quantity="mu_body")
    at, means = lines[""]
    np.testing.assert_allclose(at, [0.2, 0.5])
    np.testing.assert_allclose(means, [0.42, 0.33])


def capture_figure(monkeypatch):
    import postprocess.plots as plots

    saved = []
    monkeypatch.setattr(plots, "save_figure", lambda fig, path: saved.append(fig))
    return saved


def test_force_plot_labels_quantity_and_unit(monkeypatch, tmp_path):
    from postprocess.plots import force_time

    saved = capture_figure(monkeypatch)
    force_time({"dam": {"time": [0, 1], "normal": [0, 2], "shear": [0, 1]}}, tmp_path / "f.png",
               force_unit="N", time_unit="s")
    normal, shear = saved[0].axes
    assert normal.get_ylabel() == "normal force F_n [N]" and shear.get_ylabel() == "shear force F_s [N]"
    assert shear.get_xlabel() == "time t [s]"
    force_time({"dam": {"time": [0, 1], "normal": [0, 2], "shear": [0, 1]}}, tmp_path / "f.png")
    assert saved[1].axes[1].get_xlabel() == "time t (deck units)"


def test_deposit_plan_draws_the_obstacle(monkeypatch, tmp_path):
    from postprocess.plots import deposit_plan

    saved = capture_figure(monkeypatch)
    f = Frame(timestep=0, box=np.zeros((3, 2)),
              columns={"x": np.array([0.0, 1.0]), "y": np.array([0.0, 0.1]), "z": np.array([0.0, 0.2])})
    deposit_plan(f, tmp_path / "d.png", length_unit="m", obstacles=[("dam", 1.2, 1.25, -0.1, 0.1)])
    ax = saved[0].axes[0]
    (dam,) = ax.patches
    assert (dam.get_x(), dam.get_y(), dam.get_width(), dam.get_height()) == pytest.approx((1.2, -0.1, 0.05, 0.2))
    assert ax.get_xlabel() == "x (down the chute) [m]" and [t.get_text() for t in ax.texts] == ["dam"]
