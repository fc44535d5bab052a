"""postprocess.flow_snapshot: the deck's five speed bands, the flow's frame, a written picture."""

import numpy as np

from postprocess.flow_snapshot import ChuteOutline, bands_of, flow_bounds, flow_snapshot
from postprocess.io.dump_frame import Frame


def test_bands_are_the_decks_v_band():
    # v_rest 0.01, v_max 4: below v_rest at rest; then 1 + floor(4 v / v_max), the fastest in band 4
    speeds = np.array([0.0, 0.009, 0.01, 0.99, 1.0, 2.5, 3.99, 4.0])
    np.testing.assert_array_equal(bands_of(speeds, 0.01), [0, 0, 1, 1, 2, 3, 4, 4])
    np.testing.assert_array_equal(bands_of(np.zeros(3), 0.01), [0, 0, 0])


def frame(x, y):
    n = len(x)
    cols = {"x": np.asarray(x, float), "y": np.asarray(y, float), "vx": np.linspace(0, 2, n), "vy": np.zeros(n),
            "vz": np.zeros(n), "radius": np.full(n, 0.003)}
    return Frame(timestep=0, box=np.zeros((3, 2)), columns=cols)


def test_the_frame_is_the_flows_extent_over_every_frame_with_a_margin():
    bounds = flow_bounds([frame([0.0, 1.0], [0.0, 0.2]), frame([2.0], [-0.2])], margin=0.05)
    np.testing.assert_allclose(bounds, (-0.1, 2.1, -0.3, 0.3))


def test_a_snapshot_is_a_png(tmp_path):
    f = frame(np.linspace(0.4, 0.9, 50), np.linspace(-0.1, 0.1, 50))
    path = tmp_path / "snap.png"
    flow_snapshot(f, path, 0.25, 0.01, flow_bounds([f]), ChuteOutline(0.0, 1.2, 1.5, 3.6, 0.8),
                  [("dam", 1.2, 1.25, -0.1, 0.1)])
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
