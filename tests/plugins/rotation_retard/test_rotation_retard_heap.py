"""Study 001's claim: rotation control keeps a poured heap of spheres (mu = 0.7) steep."""

from workflows.validation import heap_angles


def test_rotation_control_steepens_the_heap_by_at_least_8_degrees(out):
    angles = heap_angles(out)
    print(f"angle of repose: free rotation {angles['free']:.1f} deg, "
          f"rotation/retard (CS3 bb) {angles['retarded']:.1f} deg")
    assert 5.0 < angles["free"] < 40.0, "the free heap must still be a heap"
    assert angles["retarded"] - angles["free"] >= 8.0
