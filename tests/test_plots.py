import numpy as np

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
