import numpy as np

from postprocess.plots import speed_bands


def test_speed_bands_are_the_studies_five_bands():
    # 0 | (0, .25] | (.25, .5] | (.5, .75] | (.75, 1] x v_max
    speeds = np.array([0.0, 0.1, 0.25, 0.26, 0.5, 0.6, 0.75, 0.9, 1.0])
    np.testing.assert_array_equal(speed_bands(speeds), [0, 1, 1, 2, 2, 3, 3, 4, 4])
    np.testing.assert_array_equal(speed_bands(np.zeros(3)), [0, 0, 0])
